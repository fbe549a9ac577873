#include "detect/evaluate.hpp"

#include "core/progress.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace shm::detect {

namespace {

// Starts of tiles of `tile` along a side of `side` pixels, `stride` apart, the last one ending at
// the border.
std::vector<int> tileStarts(int side, int tile, int stride) {
  std::vector<int> out;
  for (int s = 0; s + tile < side; s += stride) out.push_back(s);
  out.push_back(side - tile);
  return out;
}

}  // namespace

Verdict classifyTiled(const Detector& detector, const deck::Image& image, const ClassifyOptions& how) {
  if (how.tile_px < 0 || how.stride_px < 0)
    throw core::Error("--tile", "tile and stride must be >= 0 px, got " + std::to_string(how.tile_px) + " and " +
                                    std::to_string(how.stride_px));
  const int t = how.tile_px;
  if (t == 0 || (image.width <= t && image.height <= t)) return detector.classify(image);
  const int stride = how.stride_px > 0 ? how.stride_px : t;
  Verdict best;
  // A side shorter than the tile is taken whole along that side.
  const int tw = std::min(t, image.width), th = std::min(t, image.height);
  for (int r0 : tileStarts(image.height, th, stride))
    for (int c0 : tileStarts(image.width, tw, stride)) {
      const Verdict v = detector.classify(cropImage(image, r0, c0, r0 + th, c0 + tw));
      best.confidence = std::max(best.confidence, v.confidence);
      best.crack = best.crack || v.crack;
    }
  return best;
}

Evaluation scores(int tp, int fp, int tn, int fn, double ms_per_image) {
  Evaluation e;
  e.tp = tp, e.fp = fp, e.tn = tn, e.fn = fn;
  e.images = tp + fp + tn + fn;
  e.accuracy = e.images > 0 ? double(tp + tn) / e.images : 0.0;
  e.precision = tp + fp > 0 ? double(tp) / (tp + fp) : 0.0;
  e.recall = tp + fn > 0 ? double(tp) / (tp + fn) : 0.0;
  e.negative_precision = tn + fn > 0 ? double(tn) / (tn + fn) : 0.0;
  e.negative_recall = tn + fp > 0 ? double(tn) / (tn + fp) : 0.0;
  e.f1 = e.precision + e.recall > 0.0 ? 2.0 * e.precision * e.recall / (e.precision + e.recall) : 0.0;
  e.ms_per_image = ms_per_image;
  return e;
}

Evaluation evaluate(const Detector& detector, const std::vector<Sample>& samples, bool quiet, const ClassifyOptions& how) {
  int tp = 0, fp = 0, tn = 0, fn = 0;
  double seconds = 0.0;
  core::Progress progress("evaluate " + detector.name(), double(samples.size()), quiet);
  for (size_t i = 0; i < samples.size(); ++i) {
    const deck::Image img = loadSample(samples[i].path, 0, how.max_image_mb);
    const auto t0 = std::chrono::steady_clock::now();
    const bool crack = classifyTiled(detector, img, how).crack;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (samples[i].crack) (crack ? tp : fn)++;
    else (crack ? fp : tn)++;
    if ((i + 1) % 200 == 0) progress.update(double(i + 1));
  }
  progress.finish();
  return scores(tp, fp, tn, fn, samples.empty() ? 0.0 : 1e3 * seconds / double(samples.size()));
}

std::string toJson(const Evaluation& e) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"accuracy\":%.6g,\"precision\":%.6g,\"recall\":%.6g,\"f1\":%.6g,\"negative_precision\":%.6g,"
                "\"negative_recall\":%.6g,\"ms_per_image\":%.6g,\"images\":%d,"
                "\"tp\":%d,\"fp\":%d,\"tn\":%d,\"fn\":%d}",
                e.accuracy, e.precision, e.recall, e.f1, e.negative_precision, e.negative_recall, e.ms_per_image, e.images, e.tp, e.fp, e.tn, e.fn);
  return buf;
}

}  // namespace shm::detect
