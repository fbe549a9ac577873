#include "detect/evaluate.hpp"

#include "core/progress.hpp"

#include <chrono>
#include <cstdio>

namespace shm::detect {

Evaluation scores(int tp, int fp, int tn, int fn, double ms_per_image) {
  Evaluation e;
  e.tp = tp, e.fp = fp, e.tn = tn, e.fn = fn;
  e.images = tp + fp + tn + fn;
  e.accuracy = e.images > 0 ? double(tp + tn) / e.images : 0.0;
  e.precision = tp + fp > 0 ? double(tp) / (tp + fp) : 0.0;
  e.recall = tp + fn > 0 ? double(tp) / (tp + fn) : 0.0;
  e.f1 = e.precision + e.recall > 0.0 ? 2.0 * e.precision * e.recall / (e.precision + e.recall) : 0.0;
  e.ms_per_image = ms_per_image;
  return e;
}

Evaluation evaluate(const Detector& detector, const std::vector<Sample>& samples, bool quiet) {
  int tp = 0, fp = 0, tn = 0, fn = 0;
  double seconds = 0.0;
  core::Progress progress("evaluate " + detector.name(), double(samples.size()), quiet);
  for (size_t i = 0; i < samples.size(); ++i) {
    const deck::Image img = loadSample(samples[i].path);
    const auto t0 = std::chrono::steady_clock::now();
    const bool crack = detector.classify(img).crack;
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
                "{\"accuracy\":%.6g,\"precision\":%.6g,\"recall\":%.6g,\"f1\":%.6g,\"ms_per_image\":%.6g,\"images\":%d,"
                "\"tp\":%d,\"fp\":%d,\"tn\":%d,\"fn\":%d}",
                e.accuracy, e.precision, e.recall, e.f1, e.ms_per_image, e.images, e.tp, e.fp, e.tn, e.fn);
  return buf;
}

}  // namespace shm::detect
