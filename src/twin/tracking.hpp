#pragma once
// Tracking: each survey's detections associated with the twin's cracks, so that a crack keeps one
// identity from survey to survey, and its growth estimated from the sizes the detector measured.
// Works in deck metres (the deck frame is the bridge's, the same in every survey of it).
//
// Association (greedy, nearest first): a detection and a tracked crack are candidates when the
// gap between the detection's main axis and that of one of the crack's sightings (segments:
// centre +- half the length along the heading; every sighting counts, since each may be another
// piece of the crack) is at most gate_m, for a sighting whose heading differs from the
// detection's by at most max_angle_deg (mod 180) when both are longer than short_m (the pieces of
// a curved crack differ by tens of degrees, crossing cracks by more). Candidate pairs are taken in order of increasing gap, each crack and each detection at
// most once. A detection left over that is still within the gate of a crack taken in this survey is
// another piece of that crack (a crack across two frames) and joins it; its longer piece is the
// crack's size for the survey. Any other detection starts a new crack. A crack not seen in this
// survey that is within the gate of a detection taken by another crack was a piece of that crack
// all along (two pieces first seen apart, an occluded middle between them): it is merged into it,
// its sightings with it, and its id is reported so that its detections can be relabelled. Greedy equals the optimal
// (Hungarian) assignment whenever the gates do not overlap, which holds for cracks kept apart by
// more than the gate (the simulator's min_separation_m is 5 m, the gate 3 m).
//
// Growth: width and length rates are least-squares slopes of ln(size) over years through a crack's
// surveys (the exponential law of growth.hpp; a constant bias of the measurement cancels in the
// log). Only full views count: a sighting shorter than partial_share of the crack's longest is a
// piece of it (a crack cut by a frame's border, its other piece deduplicated away) and is left out
// of both fits; a sighting narrower than resolvable_width_m is left out of the width fit, since the
// detector cannot measure a width below ~2 px (detect/measure.hpp): a crack under 2 px wide reads
// as 2-2.5 px whatever its width, so 2.5 px at the paper's GSD (100 m / 512 px) is the bound. State per survey: new (first seen now), not_seen (not in this survey's detections),
// growing (seen, width rate at least growing_rate_per_year over 3 or more surveys, or width up by
// growing_step since its last survey), else stable.

#include "core/geometry.hpp"

#include <string>
#include <vector>

namespace shm::twin {

/// The tracker's parameters: config section `twin` (configs/default.yaml).
struct TrackerConfig {
  double gate_m = 3.0;                  ///< largest axis gap of a match, m
  double max_angle_deg = 50.0;          ///< largest heading difference of a match, deg
  double short_m = 3.0;                 ///< a crack this short has no reliable heading, m
  double growing_rate_per_year = 0.1;   ///< width rate that makes a crack "growing", 1/year
  double growing_step = 0.15;           ///< relative width increase since the last sighting that does, -
  double partial_share = 0.6;           ///< a sighting shorter than this share of the longest is a piece, -
  double resolvable_width_m = 0.49;     ///< narrowest width the detector measures (2.5 px at 0.195 m/px), m
};

/// Every field of `cfg` with its key and allowed range, through `r` (as GrowthLaw's).
template <typename Reader>
void visitFields(Reader& r, TrackerConfig& cfg) {
  r.number("gate_m", cfg.gate_m, 0.0, 1000.0, true);
  r.number("max_angle_deg", cfg.max_angle_deg, 0.0, 90.0);
  r.number("short_m", cfg.short_m, 0.0, 1000.0);
  r.number("growing_rate_per_year", cfg.growing_rate_per_year, 0.0, 100.0);
  r.number("growing_step", cfg.growing_step, 0.0, 100.0);
  r.number("partial_share", cfg.partial_share, 0.0, 1.0);
  r.number("resolvable_width_m", cfg.resolvable_width_m, 0.0, 100.0);
}

/// What a survey saw of one crack.
struct Sighting {
  int survey = 0;           ///< survey index in the twin, from 0
  double day = 0.0;         ///< days since the twin's first survey
  core::Vec2 centre = core::Vec2::Zero();  ///< deck m
  double heading_rad = 0.0; ///< main axis, rad
  double length_m = 0.0;
  double width_m = 0.0;
};

enum class TrackState { New, Growing, Stable, NotSeen };
const char* toString(TrackState s);  ///< "new", "growing", "stable", "not_seen"
TrackState parseTrackState(const std::string& s);

struct Track {
  int id = 0;                       ///< the twin's crack id
  std::vector<Sighting> history;    ///< one per survey it was seen in, in survey order
  TrackState state = TrackState::New;
  double width_rate_per_year = 0.0; ///< ln-slope of width, 1/year (0 with fewer than 2 sightings)
  double length_rate_per_year = 0.0;
  int width_sightings = 0;          ///< sightings the width rate was fitted through (full, resolvable)
};

/// One detection of the survey being tracked.
struct SurveyDetection {
  core::Vec2 centre = core::Vec2::Zero();  ///< deck m
  double heading_rad = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
};

/// Gap between the main axes of two sightings (segments), m.
double axisGap(const core::Vec2& a, double heading_a, double length_a, const core::Vec2& b, double heading_b,
               double length_b);

/// Least-squares slope of ln(y) over x, 0 with fewer than 2 points or no spread in x; y <= 0 is skipped.
double logSlope(const std::vector<double>& x, const std::vector<double>& y);

/// A crack merged into another by trackSurvey.
struct Merge {
  int from = 0;  ///< id that is gone
  int into = 0;  ///< id that holds its sightings now
};

/// Associates survey `survey` (day `day`) with `tracks` (updated in place: sightings appended,
/// merged tracks removed, rates and states refreshed, new tracks appended with ids from `next_id`,
/// which advances). Returns the track id of each detection, in order; `merges` (optional) gets
/// the merges made.
std::vector<int> trackSurvey(std::vector<Track>& tracks, const std::vector<SurveyDetection>& detections, int survey,
                             double day, int& next_id, const TrackerConfig& cfg = {}, std::vector<Merge>* merges = nullptr);

}  // namespace shm::twin
