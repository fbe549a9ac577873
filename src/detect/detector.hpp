#pragma once
// The interface both detectors (Canny, CNN) implement, so env/ and the apps can fly either.

#include "config/detect.hpp"
#include "core/raster.hpp"
#include "detect/detection.hpp"

#include <string>
#include <vector>

namespace shm::detect {

class Detector {
public:
  virtual ~Detector() = default;

  /// Cracks found in `frame` (grey or RGB) as regions in deck coordinates. Pixels where
  /// `occlusion` (same size as the frame, optional) is non-zero hide the deck and yield nothing.
  virtual std::vector<Detection> detect(const deck::Image& frame, const core::Mask* occlusion,
                                        const FrameGeometry& where) const = 0;

  /// Whole-image answer: does this image (any size, grey or RGB) show a crack?
  virtual Verdict classify(const deck::Image& image) const = 0;

  /// "canny" or "cnn", as in the config and the CLI.
  virtual std::string name() const = 0;
};

/// `image` cut to rows [r0, r1) x cols [c0, c1), clipped to the image.
deck::Image cropImage(const deck::Image& image, int r0, int c0, int r1, int c1);

}  // namespace shm::detect
