#pragma once
// Per-episode figures for summary.json and episodes.csv. The reward side uses what the detector
// reported; the crack figures use the truth (each logged detection's match), which the UAV never
// sees. Accumulated step by step by MetricsTracker, read at any time as a snapshot. Frame by
// frame the tracker also gathers, per real crack, the evidence that explains a miss
// (deck/misses.hpp).

#include "deck/misses.hpp"
#include "deck/renderer.hpp"
#include "detect/matching.hpp"
#include "env/rules.hpp"
#include "traffic/occupancy.hpp"

#include <functional>
#include <vector>

namespace shm::env {

struct EpisodeMetrics {
  double total_reward = 0.0;
  double completion_time_s = 0.0;  ///< simulated seconds from reset to completion (or to the end)
  long steps = 0;
  long moves = 0;
  long pauses = 0;                 ///< steps spent pausing, forced or chosen
  long forced_pauses = 0;          ///< pauses the rule imposed on a requested move
  long skips = 0;                  ///< cells left incomplete and queued for a revisit
  long revisits = 0;               ///< moves into a cell visited before
  int cracks_total = 0;            ///< real cracks on the deck
  int cracks_detected = 0;         ///< real cracks some logged detection matched
  int detections = 0;              ///< logged (deduplicated) detections
  int false_detections = 0;        ///< logged detections matching no real crack
  int false_on_false_cracks = 0;   ///< of false_detections: on a false-crack feature (detect::MatchKind)
  int false_on_vehicles = 0;       ///< of false_detections: on a vehicle
  int false_other = 0;             ///< of false_detections: on neither (texture, markings)
  double coverage = 0.0;           ///< inspected share of the deck area
  double mean_vehicles_on_deck = 0.0;
  double mean_occupancy = 0.0;     ///< mean share of the deck area under vehicles
  deck::MissCounts miss_reasons{}; ///< real cracks not found, per reason (deck::MissReason); they add up to
                                   ///< cracks_total - cracks_detected once misses are tracked
  int closeups = 0;                ///< close-ups of doubtful spots taken (the second look)
  double closeup_time_s = 0.0;     ///< simulated seconds they took, part of completion_time_s
  int widths_measured = 0;         ///< logged detections of real cracks wider than 2 px at the GSD they were seen at
  double width_error_sum = 0.0;    ///< of those, the sum of |measured width - true width| / true width
  int widths_within_30pct = 0;     ///< of those, the ones measured within 30 % of the true width
  int cells_given_up = 0;          ///< cells still blocked on their revisit: not inspected because of traffic
  int cells_revisited = 0;         ///< cells skipped, then completed on a revisit
  bool completed = false;          ///< every surveyable cell complete or given up (env/rules.hpp)
  bool truncated = false;          ///< cut at env.max_steps
};

class MetricsTracker {
public:
  /// Starts an episode on a deck with `cracks_total` real cracks.
  void begin(int cracks_total);
  /// Counts one step: what was taken and the reward it earned.
  void step(const Control& control, bool revisit, double reward);
  /// Samples the traffic on the deck (once per observed frame, the reset's included).
  void traffic(const traffic::Occupancy& occ) { traffic_.add(occ); }
  /// Counts one logged detection by its match against the truth; of a real crack `true_width_m`
  /// wide (0 when it matched none), its measured width enters the width figures when the crack is
  /// wider than 2 px at the detection's GSD.
  void detection(const detect::Match& match, const detect::Detection& d = {}, double true_width_m = 0.0);
  /// Counts one close-up that took `time_s`, and for every crack not yet found that `closeup`
  /// shows unoccluded (under `hidden`, as frame()), the close-up in its evidence.
  void closeUp(const deck::Frame& closeup, const core::Mask& hidden, double time_s);

  /// Tracks why each of `cracks` (the episode's real cracks, deck coordinates) may be missed:
  /// frames are `gsd_m` per pixel with `noise_sigma` grey levels of noise, and a report within
  /// `tolerance_m` of a crack's spine is one of it (detect.match_tolerance_m).
  void trackMisses(const std::vector<deck::Crack>& cracks, double gsd_m, double noise_sigma, double tolerance_m);
  /// The evidence of one frame, before its detections are logged: for every crack not yet found
  /// that the frame shows, how much of it is in view and not under `hidden` (frame-sized, non-zero
  /// where the detector was blind), and the `reported` detections near it. `candidates` gives every
  /// region the detector scored, reported or not; it is called at most once, only when a crack in
  /// view has no report within the tolerance.
  void frame(const deck::Frame& frame, const core::Mask& hidden, const std::vector<detect::Detection>& reported,
             const std::function<std::vector<detect::Detection>()>& candidates);
  /// Simulated seconds the close-ups took so far.
  double closeupTime() const { return m_.closeup_time_s; }
  /// One row per tracked real crack not found so far, with its reason.
  std::vector<deck::MissRow> misses() const;

  /// The figures so far, with the episode's current time, coverage and end flags.
  EpisodeMetrics snapshot(double time_s, double coverage, bool completed, bool truncated) const;

private:
  struct Tracked;
  // How much of `t` the frame `f` shows, and not under `hidden`.
  static deck::CrackView viewOf(const Tracked& t, const deck::Frame& f, const core::Mask& hidden);

  struct Tracked {
    std::vector<core::Polyline> spine;
    std::vector<core::Vec2> samples;  // along the spine
    core::Vec2 lo, hi;                // bounds of the samples
    deck::MissRow row;                // the crack's figures and its evidence so far
    bool resolvable = true;
  };

  EpisodeMetrics m_;
  std::vector<char> found_;
  std::vector<Tracked> tracked_;      // per real crack once trackMisses is called
  double tolerance_m_ = 0.0;
  traffic::TrafficStats traffic_;
};

}  // namespace shm::env
