#pragma once
// The paper's classical detector (Sec. III-B-1): grey, Gaussian smoothing, Canny with hysteresis,
// morphological closing, connected components, then an "edge evaluation" score per candidate,
// kept when at least the threshold (0.6).
//
// The score is a weighted geometric mean of four factors in [0, 1]:
// - elongation 1 - sqrt(l_min / l_max) of the component's second moments: cracks are lines,
//   stains and blobs are not;
// - length: major-axis extent over a reference, saturating at 1: texture edges are short;
// - contrast: the mean black-hat (closing minus image) over the component, over a reference:
//   only structures darker than their surroundings and narrower than the window count, so a
//   bright paint line or the one-sided step edge of a patch or a shadow's border gives ~0;
// - continuity: the share of pieces along the major axis that are dark (black-hat above half the
//   reference): an open crack is dark all along, while chance texture edges are dark in spots.
// A geometric mean means one failing factor sinks the candidate, as a human inspector would.

#include "config/detect.hpp"
#include "detect/detector.hpp"

#include <vector>

namespace shm::detect {

/// One connected component of the closed edge map and its edge evaluation.
struct Candidate {
  int row0 = 0, col0 = 0, row1 = 0, col1 = 0;  ///< bounding box in pixels, [row0, row1) x [col0, col1)
  int area_px = 0;
  double centre_row = 0.0, centre_col = 0.0;   ///< centre of the oriented box, pixels
  double angle = 0.0;                          ///< major-axis direction, rad, CCW from +col (row axis down)
  double length_px = 0.0;                      ///< extent along the major axis
  double width_px = 0.0;                       ///< extent across it
  double elongation = 0.0, length = 0.0, contrast = 0.0, continuity = 0.0;  ///< factors in [0, 1]
  double score = 0.0;                          ///< edge evaluation in [0, 1]
};

/// Every candidate of at least cfg.min_area_px pixels with its score, kept or not, best first.
/// Pixels under a non-zero `occlusion` (frame-sized, optional) give no edges.
std::vector<Candidate> cannyCandidates(const deck::Image& image, const core::Mask* occlusion,
                                       const config::CannyConfig& cfg);

class CannyDetector final : public Detector {
public:
  explicit CannyDetector(const config::CannyConfig& cfg) : cfg_(cfg) {}

  /// Candidates scoring at least cfg.score_threshold, as deck regions with confidence = score.
  std::vector<Detection> detect(const deck::Image& frame, const core::Mask* occlusion,
                                const FrameGeometry& where) const override;
  /// Every candidate of cannyCandidates as a deck region, scored under the threshold or not.
  std::vector<Detection> candidates(const deck::Image& frame, const core::Mask* occlusion,
                                    const FrameGeometry& where) const override;
  /// cfg.doubt_band > 0.
  bool secondLook() const override { return cfg_.doubt_band > 0.0; }
  /// The doubt pass: the candidates of the frame with both hysteresis thresholds scaled by
  /// cfg.doubt_edge_scale, so that a faint crack the report pass has no edge of gets a score, and
  /// those scoring at least score_threshold - doubt_band kept, as deck regions, best first. A
  /// candidate the report pass reports is among them; the env takes no close-up of a reported spot.
  std::vector<Detection> doubtful(const deck::Image& frame, const core::Mask* occlusion,
                                  const FrameGeometry& where) const override;
  /// A crack when any candidate reaches the threshold; confidence = best score.
  Verdict classify(const deck::Image& image) const override;
  std::string name() const override { return "canny"; }

private:
  config::CannyConfig cfg_;
};

}  // namespace shm::detect
