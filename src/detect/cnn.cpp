#include "detect/cnn.hpp"

#include "core/error.hpp"
#include "detect/cv_view.hpp"
#include "detect/measure.hpp"
#include "nn/param_file.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace shm::detect {

namespace {

constexpr float kScale = 1.0f / 64.0f;  // input scale: a strong crack's contrast maps to ~1
// Dark pieces of a tile group closer than this are one crack (its jags, forks and the gaps a vehicle
// leaves in it); features are at least cracks.min_separation_m (5 m) apart.
constexpr double kJoinM = 2.0;
constexpr int kCropMarginPx = 3;  // frame pixels round a crack's box in its crop

nn::Sequential<float> loadNet(const config::CnnConfig& cfg) {
  const std::string path = cfg.model.empty() ? shippedModelPath() : cfg.model;
  core::Rng rng(0);  // the initial weights are overwritten by the file
  nn::Sequential<float> net = nn::makeCrackNet(crackNetConfig(cfg.tile_px), rng);
  nn::loadParams(path, net);
  return net;
}

// Softmax probability of class 1 (crack) from a column of two logits.
float crackProbability(float no, float yes) { return 1.0f / (1.0f + std::exp(no - yes)); }

// Start of tile k along a side: tiles abut, the last one is shifted to end at the border.
int tileStart(int k, int tile, int side) { return std::max(0, std::min(k * tile, side - tile)); }

// The pixels round `box` (deck coordinates) with kCropMarginPx of margin, within `within`.
deck::PixelBox pixelSpan(const core::OrientedBox& box, const FrameGeometry& where, const deck::PixelBox& within) {
  deck::PixelBox px{within.row1, within.col1, within.row0, within.col0};
  for (const core::Vec2& q : box.corners()) {
    const double col = (q.x() - where.origin.x()) / where.m_per_px - 0.5, row = (q.y() - where.origin.y()) / where.m_per_px - 0.5;
    px = {std::min(px.row0, int(std::floor(row))), std::min(px.col0, int(std::floor(col))),
          std::max(px.row1, int(std::ceil(row)) + 1), std::max(px.col1, int(std::ceil(col)) + 1)};
  }
  return {std::max(within.row0, px.row0 - kCropMarginPx), std::max(within.col0, px.col0 - kCropMarginPx),
          std::min(within.row1, px.row1 + kCropMarginPx), std::min(within.col1, px.col1 + kCropMarginPx)};
}

bool overlap(const deck::PixelBox& a, const deck::PixelBox& b) {
  return a.row0 < b.row1 && b.row0 < a.row1 && a.col0 < b.col1 && b.col0 < a.col1;
}

}  // namespace

nn::CrackNetConfig crackNetConfig(int tile_px) {
  nn::CrackNetConfig c;
  c.input_px = tile_px;
  c.channels = 1;
  return c;
}

void tileInput(const deck::Image& tile, float* column, const std::uint8_t* hidden) {
  const cv::Mat grey = greyView(tile);
  double sum = 0.0;
  int seen = 0;
  for (int r = 0; r < grey.rows; ++r) {
    const std::uint8_t* p = grey.ptr<std::uint8_t>(r);
    for (int c = 0; c < grey.cols; ++c)
      if (!hidden || !hidden[r * grey.cols + c]) sum += p[c], ++seen;
  }
  const float mean = seen > 0 ? float(sum / seen) : 0.0f;
  for (int r = 0; r < grey.rows; ++r) {
    const std::uint8_t* p = grey.ptr<std::uint8_t>(r);
    for (int c = 0; c < grey.cols; ++c) {
      const int i = r * grey.cols + c;
      column[i] = hidden && hidden[i] ? 0.0f : (float(p[c]) - mean) * kScale;
    }
  }
}

std::string shippedModelPath() { return std::string(SHM_SOURCE_DIR) + "/models/crack_cnn.shmnn"; }

CnnDetector::CnnDetector(const config::CnnConfig& cfg) : CnnDetector(cfg, loadNet(cfg)) {}

CnnDetector::CnnDetector(const config::CnnConfig& cfg, nn::Sequential<float> net) : cfg_(cfg), net_(std::move(net)) {
  if (!(net_.inputShape() == nn::Shape{1, cfg.tile_px, cfg.tile_px}))
    throw core::Error("model", "the crack net takes " + net_.inputShape().str() + " tiles, the config asks for 1x" +
                                   std::to_string(cfg.tile_px) + "x" + std::to_string(cfg.tile_px));
  if (cfg.backend == config::CnnBackend::OpenCvDnn) dnn_ = std::make_shared<const DnnForward>(net_);
}

nn::Mat<float> CnnDetector::logits(const nn::Mat<float>& x) const { return dnn_ ? dnn_->predict(x) : net_.predict(x); }

std::vector<float> CnnDetector::tileProbabilities(const deck::Image& frame, const core::Mask* occlusion) const {
  const int t = cfg_.tile_px;
  if (frame.width < t || frame.height < t)
    throw core::Error("detect", "a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                    " frame is smaller than one " + std::to_string(t) + " px tile");
  if (occlusion && (occlusion->width != frame.width || occlusion->height != frame.height))
    throw core::Error("detect", "occlusion mask does not match the frame");
  const int across = tilesAcross(frame.width), down = tilesAcross(frame.height);
  nn::Mat<float> x(t * t, across * down);
  std::vector<char> usable(size_t(across) * down, 1);
  std::vector<std::uint8_t> hidden(size_t(t) * t);
  for (int i = 0; i < down; ++i)
    for (int j = 0; j < across; ++j) {
      const int r0 = tileStart(i, t, frame.height), c0 = tileStart(j, t, frame.width);
      const deck::Image tile = cropImage(frame, r0, c0, r0 + t, c0 + t);
      int nHidden = 0;
      if (occlusion)
        for (int r = 0; r < t; ++r)
          for (int c = 0; c < t; ++c) nHidden += hidden[size_t(r) * t + c] = occlusion->at(r0 + r, c0 + c) != 0;
      usable[size_t(i) * across + j] = nHidden <= t * t / 2;
      tileInput(tile, x.col(i * across + j).data(), occlusion ? hidden.data() : nullptr);
    }
  const nn::Mat<float> y = logits(x);
  std::vector<float> p(usable.size());
  for (size_t k = 0; k < p.size(); ++k) p[k] = usable[k] ? crackProbability(y(0, Eigen::Index(k)), y(1, Eigen::Index(k))) : 0.0f;
  return p;
}

std::vector<Detection> CnnDetector::detect(const deck::Image& frame, const core::Mask* occlusion,
                                           const FrameGeometry& where) const {
  return merged(frame, occlusion, where, [this](float p) { return p >= cfg_.frame_threshold; }, true);
}

std::vector<Detection> CnnDetector::doubtful(const deck::Image& frame, const core::Mask* occlusion,
                                             const FrameGeometry& where) const {
  if (!secondLook()) return {};
  return merged(frame, occlusion, where, [this](float p) { return inDoubt(p, cfg_.frame_threshold, cfg_.doubt_band); }, false);
}

std::vector<Detection> CnnDetector::confirm(const deck::Image& closeup, const core::Mask* occlusion,
                                            const FrameGeometry& where) const {
  return merged(closeup, occlusion, where, [this](float p) { return p >= cfg_.threshold; }, true);
}

template <typename Keep>
std::vector<Detection> CnnDetector::merged(const deck::Image& frame, const core::Mask* occlusion,
                                           const FrameGeometry& where, Keep keeps, bool measure) const {
  const std::vector<float> p = tileProbabilities(frame, occlusion);
  const int t = cfg_.tile_px, across = tilesAcross(frame.width), down = tilesAcross(frame.height);
  const auto tileBox = [&](size_t k) {
    const int tr = tileStart(int(k) / across, t, frame.height), tc = tileStart(int(k) % across, t, frame.width);
    return deck::PixelBox{tr, tc, tr + t, tc + t};
  };
  std::vector<char> taken(p.size(), 0);
  std::vector<Detection> out;
  // One detection of `region` (main axis along `u`) found in the pixels `box`: measured and cropped when asked.
  const auto report = [&](const core::OrientedBox& region, core::Vec2 u, float confidence, int area_px, const deck::PixelBox& box) {
    Detection d;
    d.region = region;
    d.axis = {region.center - u * (0.5 * region.length), region.center + u * (0.5 * region.length)};
    d.confidence = confidence;
    d.area_px = area_px;
    d.m_per_px = where.m_per_px;
    if (measure) {
      const CrackSize size = measureCrack(frame, occlusion, where, d.region);
      d.length_m = size.length_m, d.width_m = size.width_m;
      d.crop = cropImage(frame, box.row0, box.col0, box.row1, box.col1);
    }
    out.push_back(std::move(d));
  };
  for (size_t seed = 0; seed < p.size(); ++seed) {
    if (taken[seed] || !keeps(p[seed])) continue;
    // Flood fill over 4-connected crack tiles: one crack across several tiles is one detection.
    std::vector<size_t> members, stack{seed};
    taken[seed] = 1;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      members.push_back(k);
      const int i = int(k) / across, j = int(k) % across;
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int d = 0; d < 4; ++d) {
        const int ni = i + di[d], nj = j + dj[d];
        if (ni < 0 || nj < 0 || ni >= down || nj >= across) continue;
        const size_t nk = size_t(ni) * across + nj;
        if (!taken[nk] && keeps(p[nk])) taken[nk] = 1, stack.push_back(nk);
      }
    }
    deck::PixelBox all{frame.height, frame.width, 0, 0};
    std::vector<deck::PixelBox> boxes;
    float best = 0.0f;
    for (size_t k : members) {
      const deck::PixelBox b = boxes.emplace_back(tileBox(k));
      all = {std::min(all.row0, b.row0), std::min(all.col0, b.col0), std::max(all.row1, b.row1), std::max(all.col1, b.col1)};
      best = std::max(best, p[k]);
    }
    // Several cracks in the group are reported one by one, each with the best of the tiles it
    // touches, when they account for every tile: a tile no crack touches holds what the net saw and
    // the pieces did not, and the group is then reported whole.
    const std::vector<core::OrientedBox> cracks = measure ? crackPieces(frame, occlusion, where, boxes, kJoinM) : std::vector<core::OrientedBox>{};
    std::vector<deck::PixelBox> spans;
    for (const core::OrientedBox& c : cracks) spans.push_back(pixelSpan(c, where, all));
    const bool accounted = std::all_of(boxes.begin(), boxes.end(), [&](const deck::PixelBox& b) {
      return std::any_of(spans.begin(), spans.end(), [&](const deck::PixelBox& s) { return overlap(b, s); });
    });
    if (cracks.size() >= 2 && accounted) {
      for (size_t c = 0; c < cracks.size(); ++c) {
        float touched = 0.0f;
        for (size_t i = 0; i < members.size(); ++i)
          if (overlap(boxes[i], spans[c])) touched = std::max(touched, p[members[i]]);
        const deck::PixelBox& px = spans[c];
        report(cracks[c], core::direction(cracks[c].heading), touched, (px.row1 - px.row0) * (px.col1 - px.col0), px);
      }
      continue;
    }
    const bool wide = all.col1 - all.col0 >= all.row1 - all.row0;
    const core::Vec2 centre = where.toDeck(0.5 * (all.row0 + all.row1) - 0.5, 0.5 * (all.col0 + all.col1) - 0.5);
    const double along = (wide ? all.col1 - all.col0 : all.row1 - all.row0) * where.m_per_px;
    const double across_m = (wide ? all.row1 - all.row0 : all.col1 - all.col0) * where.m_per_px;
    report(core::OrientedBox{centre, along, across_m, wide ? 0.0 : M_PI / 2}, wide ? core::Vec2(1, 0) : core::Vec2(0, 1), best, int(members.size()) * t * t, all);
  }
  std::sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  return out;
}

Verdict CnnDetector::classify(const deck::Image& image) const {
  const int t = cfg_.tile_px;
  deck::Image tile = image;
  if (image.width != t || image.height != t) {
    cv::Mat small;
    const bool shrink = image.width > t || image.height > t;
    cv::resize(matView(image), small, cv::Size(t, t), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    tile = toImage(small);
  }
  nn::Mat<float> x(t * t, 1);
  tileInput(tile, x.col(0).data());
  const nn::Mat<float> y = logits(x);
  const float p = crackProbability(y(0, 0), y(1, 0));
  return {p >= cfg_.threshold, p};
}

}  // namespace shm::detect
