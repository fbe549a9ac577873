#include "detect/detector.hpp"

#include "detect/canny.hpp"
#include "detect/cnn.hpp"

#include <opencv2/core.hpp>

#include <algorithm>

namespace shm::detect {

bool inDoubt(double score, double threshold, double band) { return band > 0.0 && score >= threshold - band && score < threshold; }

std::unique_ptr<Detector> makeDetector(const config::DetectConfig& cfg) {
  if (cfg.kind == config::DetectorKind::Cnn) return std::make_unique<CnnDetector>(cfg.cnn);
  return std::make_unique<CannyDetector>(cfg.canny);
}

void setImageThreads(int threads) { cv::setNumThreads(threads > 0 ? threads : -1); }

deck::Image cropImage(const deck::Image& image, int r0, int c0, int r1, int c1) {
  r0 = std::clamp(r0, 0, image.height), r1 = std::clamp(r1, r0, image.height);
  c0 = std::clamp(c0, 0, image.width), c1 = std::clamp(c1, c0, image.width);
  deck::Image out(c1 - c0, r1 - r0, image.channels);
  for (int r = r0; r < r1; ++r)
    std::copy(image.row(r) + size_t(c0) * image.channels, image.row(r) + size_t(c1) * image.channels, out.row(r - r0));
  return out;
}

}  // namespace shm::detect
