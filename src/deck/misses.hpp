#pragma once
// Why a real crack was not found (issue: a survey that finds the cracks). Over a survey the env
// gathers, per real crack, what the camera and the detector made of it (CrackEvidence); a crack
// left unfound gets exactly one reason from a fixed list, the first that applies:
// 1. never seen unoccluded: no frame showed the part of it in view mostly unhidden;
// 2. rejected at close-up: the frame was in doubt about it, and the close-up taken of it (the
//    second look) showed it but the close-up detector did not confirm it;
// 3. narrower than the camera resolves: its widest opening is under one pixel at the frame's
//    ground sample distance, or, spread over one pixel, darkens the concrete by less than the
//    sensor noise lets a pixel tell (cameraResolves), whatever the detector scored there;
// 4. merged into another report: the detector reported it within the match tolerance, but the
//    report was deduplicated into, or matched to, another feature;
// 5. matched outside tolerance: a report lay near it (within twice the tolerance), none within it;
// 6. at frame border only: every frame that saw it cut it at the frame's edge;
// 7. scored under threshold: seen whole and resolvable, nothing reported near it.
// misses.csv in every crack map folder has one row per unfound crack.

#include "core/geometry.hpp"
#include "deck/crack.hpp"

#include <array>
#include <string>
#include <vector>

namespace shm::deck {

// RejectedAtCloseup last: the reasons of surveys without close-ups keep their indices.
enum class MissReason { NeverSeen, TooNarrow, Merged, OutsideTolerance, FrameBorder, UnderThreshold, RejectedAtCloseup };

inline constexpr int kMissReasonCount = 7;

/// "never_seen_unoccluded", "narrower_than_resolved", "merged_into_other_report",
/// "matched_outside_tolerance", "at_frame_border_only", "scored_under_threshold",
/// "rejected_at_closeup".
std::string toString(MissReason reason);

/// Per-reason counts, indexed by MissReason.
using MissCounts = std::array<int, kMissReasonCount>;

/// Share of a crack's spine points one frame shows.
struct CrackView {
  double in_frame = 0.0;  ///< inside the frame, 0-1
  double visible = 0.0;   ///< inside the frame and not hidden, 0-1
};

/// A frame shows the crack unoccluded when some of it is in view and at least half of that is
/// not hidden; it shows it whole when moreover (nearly) all of it is in the frame.
bool seesUnoccluded(const CrackView& v);
bool seesWhole(const CrackView& v);

/// What the survey made of one real crack, gathered frame by frame.
struct CrackEvidence {
  int frames_unoccluded = 0;        ///< frames that showed it unoccluded (seesUnoccluded)
  int frames_whole = 0;             ///< of those, frames that held all of it (seesWhole)
  double best_score = 0.0;          ///< best detector score of a region within the tolerance, reported or not
  bool reported_in_tolerance = false;  ///< some reported detection lay within the match tolerance
  bool reported_near = false;       ///< some reported detection lay within twice the tolerance
  int closeups = 0;                 ///< close-ups that showed it unoccluded (none confirmed it, if it was missed)
};

/// The spine sampled every `step_m` along each line (end points included), m.
std::vector<core::Vec2> spineSamples(const Crack& crack, double step_m);

/// Whether a line `width_m` wide is resolved at `gsd_m`: at least one pixel wide, and painted at
/// the crack's tone on concrete it darkens a pixel by at least three times the sensor noise
/// (`noise_sigma` grey levels) and by at least one grey level.
bool cameraResolves(double width_m, double gsd_m, double noise_sigma);

/// The reason an unfound crack was missed (the header's list, first that applies).
MissReason missReason(const CrackEvidence& e, bool resolvable);

/// One row of misses.csv.
struct MissRow {
  int id = 0;                 ///< index of the crack in the ground truth
  CrackKind kind = CrackKind::Straight;
  double length_m = 0.0;
  double width_m = 0.0;       ///< widest opening, m
  double width_px = 0.0;      ///< the same in pixels at the frame's GSD
  CrackEvidence evidence;
  MissReason reason = MissReason::NeverSeen;
};

/// CSV, one row per miss: id,kind,length_m,width_m,width_px,frames_unoccluded,best_score,reason.
std::string missesCsv(const std::vector<MissRow>& rows);

}  // namespace shm::deck
