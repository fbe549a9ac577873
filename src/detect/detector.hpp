#pragma once
// The interface both detectors (Canny, CNN) implement, so env/ and the apps can fly either.

#include "config/detect.hpp"
#include "core/raster.hpp"
#include "detect/detection.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::detect {

/// The doubt band's rule, for both detectors: a score in [threshold - band, threshold) is in doubt
/// (a close-up decides); an empty band (0) holds none.
bool inDoubt(double score, double threshold, double band);

class Detector {
public:
  virtual ~Detector() = default;

  /// Cracks found in `frame` (grey or RGB) as regions in deck coordinates. Pixels where
  /// `occlusion` (same size as the frame, optional) is non-zero hide the deck and yield nothing.
  virtual std::vector<Detection> detect(const deck::Image& frame, const core::Mask* occlusion,
                                        const FrameGeometry& where) const = 0;

  /// Every region the detector scored in `frame`, reported or not, with its score as confidence
  /// and no crop, to explain what it missed. By default the regions detect() reports.
  virtual std::vector<Detection> candidates(const deck::Image& frame, const core::Mask* occlusion,
                                            const FrameGeometry& where) const {
    return detect(frame, occlusion, where);
  }

  /// Whether the detector has a doubt band (config canny.doubt_band, cnn.doubt_band): the UAV
  /// takes a close-up of each doubtful region. False by default.
  virtual bool secondLook() const { return false; }

  /// The regions of `frame` the detector is in doubt about (their score inDoubt), best first, with
  /// their score as confidence; none by default or when the band is empty.
  virtual std::vector<Detection> doubtful(const deck::Image& /*frame*/, const core::Mask* /*occlusion*/,
                                          const FrameGeometry& /*where*/) const {
    return {};
  }

  /// The close-up detector: the cracks confirmed in `closeup`, an image of a doubtful spot at a
  /// finer ground sample distance (`where`), measured from it. By default what detect() reports.
  virtual std::vector<Detection> confirm(const deck::Image& closeup, const core::Mask* occlusion,
                                         const FrameGeometry& where) const {
    return detect(closeup, occlusion, where);
  }

  /// Whole-image answer: does this image (any size, grey or RGB) show a crack?
  virtual Verdict classify(const deck::Image& image) const = 0;

  /// "canny" or "cnn", as in the config and the CLI.
  virtual std::string name() const = 0;
};

/// The detector named by cfg.kind: Canny from cfg.canny, or the CNN loading cfg.cnn.model (the
/// shipped model when empty; core::Error("model", ...) naming a missing or bad file).
std::unique_ptr<Detector> makeDetector(const config::DetectConfig& cfg);

/// Sets how many worker threads OpenCV may use for the detectors' image work (1 = one core, the
/// way the speed targets are measured; 0 = OpenCV's default).
void setImageThreads(int threads);

/// `image` cut to rows [r0, r1) x cols [c0, c1), clipped to the image.
deck::Image cropImage(const deck::Image& image, int r0, int c0, int r1, int c1);

}  // namespace shm::detect
