#pragma once
// Detections against the truth, for the metrics only (the reward never sees this): a detection
// within the tolerance of a real crack's spine is a true positive; otherwise it is labelled by
// what fooled the detector: a false-crack feature, a vehicle, or other (texture, markings).

#include "core/geometry.hpp"
#include "deck/ground_truth.hpp"
#include "detect/detection.hpp"

#include <string>
#include <vector>

namespace shm::detect {

enum class MatchKind { TrueCrack, FalseCrack, Vehicle, Other };

/// "true_crack", "false_crack", "vehicle", "other".
std::string toString(MatchKind kind);

struct Match {
  MatchKind kind = MatchKind::Other;
  int index = -1;           ///< crack, false crack or vehicle index in the inputs; -1 for Other
  double distance_m = 0.0;  ///< gap between the detected region and the matched feature, m
};

struct MatchResult {
  std::vector<Match> matches;      ///< one per detection, same order
  std::vector<char> crack_found;   ///< one per real crack: some detection matched it
  int true_positives = 0;          ///< detections on a real crack
  int false_detections = 0;        ///< every other detection
  int cracks_detected = 0;         ///< distinct real cracks found
};

/// Gap between a detection's region (its main axis thickened to the region's width) and a
/// polyline, m; 0 when they touch.
double distanceToRegion(const Detection& d, const core::Polyline& line);

/// Labels each detection: the nearest real crack within `tolerance_m`, else the nearest false
/// crack within it, else a vehicle whose footprint (grown by the tolerance) holds the region's
/// centre, else Other.
MatchResult matchDetections(const std::vector<Detection>& detections, const deck::GroundTruth& truth,
                            const std::vector<core::OrientedBox>& vehicles, double tolerance_m);

}  // namespace shm::detect
