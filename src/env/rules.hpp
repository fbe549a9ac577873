#pragma once
// The rules of the inspection MDP as pure functions, so they are tested without rendering:
// the pause/skip rule of Algorithm 1, the time model of a step and of a close-up, and the reward
// of Sec. IV-C.

#include "config/deck.hpp"
#include "config/env.hpp"
#include "env/action.hpp"

#include <vector>

namespace shm::env {

/// What the pause/skip rule sees of the UAV's current cell.
struct CellStatus {
  bool traffic = false;   ///< s_t: a vehicle covers deck area of the cell now
  bool complete = false;  ///< the cell's inspected share reached env.cell_complete_fraction
  int pauses = 0;         ///< consecutive pauses taken at this cell so far (Alg. 1's t_pause)
};

/// The action the UAV really takes.
struct Control {
  Action action = Action::Pause;
  bool forced = false;  ///< the rule turned the requested move into a pause
  bool skip = false;    ///< the UAV leaves the cell incomplete; it is queued for a revisit
  bool refused = false; ///< the requested action was outside the action mask: the UAV held its cell
};

/// Algorithm 1's pause condition: the cell has traffic, is not complete and fewer than
/// `pause_limit` (delta) pauses were taken here. Otherwise Alg. 1 takes a move (a_d), so the env
/// offers the pause action only while this holds: a pause elsewhere would gain nothing and would
/// let a policy wait out an episode at r_p = 0.
bool mustPause(const CellStatus& cell, int pause_limit);

/// Algorithm 1: while mustPause(), the UAV pauses whatever was requested; otherwise the requested
/// action is taken. A move away from an incomplete cell (after delta pauses, or when no traffic
/// hides what is left) is a skip.
Control applyPauseRule(Action requested, const CellStatus& cell, int pause_limit);

/// What an action outside the mask does (a Gymnasium user may send any action of the space): the
/// UAV holds its cell for one traffic step, as a forced pause, and the step is rewarded as a move
/// (stepReward), so sending masked actions can never be a cheaper way to wait than flying.
Control refuseAction();
/// What a skip makes of the cell left. The first skip queues it for a revisit (Alg. 1). A cell
/// skipped again, i.e. still blocked by traffic when it was revisited and waited for delta pauses
/// once more, is given up: the survey ends without it and reports it as not inspected because of
/// traffic (so a standing queue cannot hold a survey until env.max_steps).
enum class SkipOutcome { Queued, GivenUp };
SkipOutcome skipOutcome(bool queued_before);

/// Whether the survey is over: every surveyable cell is complete or given up (per grid index).
bool surveyDone(const std::vector<char>& surveyable, const std::vector<char>& complete, const std::vector<char>& given_up);
/// The share of surveyable cells that are done in that sense, 0-1 (1 with none): progress of a survey.
double surveyShare(const std::vector<char>& surveyable, const std::vector<char>& complete, const std::vector<char>& given_up);

/// Simulated seconds a step takes: a move flies one cell at the UAV's speed (cell_m / speed),
/// a pause waits one traffic step. Traffic is advanced by exactly this.
double stepDuration(Action taken, double cell_m, double speed_mps, double traffic_step_s);

/// The time a close-up of a doubtful spot takes (the second look), split at the moment the
/// close-up is taken: traffic moves on in both parts, so the close-up sees the traffic of its
/// moment. Each part is whole traffic steps, as traffic advances (rounded up).
struct CloseUpTime {
  double in_s = 0.0;   ///< until the close-up: zoom in, or fly over the spot and descend; then settle, s
  double out_s = 0.0;  ///< after it: zoom out, or climb and fly back over the cell, s
  double total_s() const { return in_s + out_s; }
};

/// zoom: (zoom - 1) / zoom_rate_per_s each way, the spot anywhere in the frame (the gimbal aims
/// the camera); descend: `lateral_m` from the cell's centre to the spot at `speed_mps` each way and
/// altitude_m (1 - 1 / zoom) at vertical_speed_mps each way, so the same lens sees zoom times finer.
/// settle_s before the close-up either way. Every speed > 0 (config rules).
CloseUpTime closeUpTime(const config::CloseUpConfig& c, double altitude_m, double speed_mps, double lateral_m,
                        double traffic_step_s);

/// What happened in a step, as the reward sees it.
struct StepEvents {
  bool paused = false;        ///< the action taken was a pause
  bool new_location = false;  ///< entered a cell never visited before
  bool revisit = false;       ///< entered a cell already surveyed (complete)
  int new_cracks = 0;         ///< detections not seen before (deduplicated by location)
  bool completed = false;     ///< the survey became complete with this step
  bool refused = false;       ///< the action requested was outside the mask (refuseAction)
};

/// Sec. IV-C: r_p for a pause, else r_m (a pause is the neutral step, the temporal penalty is
/// for flying; a refused action pays r_m too), plus r_nl for a new location, r_v for a revisit, r_c per new crack and r_e on
/// completion.
double stepReward(const config::RewardConfig& r, const StepEvents& e);

}  // namespace shm::env
