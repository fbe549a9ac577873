#pragma once
// The clairvoyant reference (--policy oracle): the yardstick of what is achievable, not a policy a
// UAV could fly. Before each episode the episode's traffic is run once on its own and every cell's
// traffic (s_t: standing and passing vehicles alike) recorded at every traffic step; the traffic
// does not depend on the UAV, so the episode then meets exactly that traffic. At each step the
// planner knows the future: a time-dependent search gives, for every cell, the earliest traffic
// step the UAV can be done there (flying round or through cells, with the pauses Alg. 1 forces on
// an unfinished cell under traffic until doneStep's model says it is seen, and the skip after delta
// of them), and a rollout of that
// earliest-first rule from each of the first few candidates picks the next cell by the whole
// survey's finish. The survey is flown through the normal env, so Alg. 1, coverage and the
// detector apply as for any policy. It is not optimal: the rollouts are greedy, and its model of
// when a cell is seen (doneStep) is a rule over cell bits, not the pixel coverage the env keeps;
// each step it replans from the env's real state, so a cell done sooner or later than the model
// said is taken as it comes.

#include "env/inspection_env.hpp"
#include "rl/policy.hpp"

#include <cstdint>
#include <vector>

namespace shm::env {

/// What the oracle's planner knows of an episode.
struct OracleWorld {
  const deck::Grid* grid = nullptr;
  const std::vector<char>* flyable = nullptr;     ///< per grid index
  const std::vector<char>* surveyable = nullptr;  ///< per grid index
  const TrafficForecast* forecast = nullptr;
  long move_steps = 1;  ///< traffic steps a move takes
  int pause_limit = 0;  ///< Alg. 1's delta
};

/// The cell statuses a plan changes: per grid index.
struct OracleSurvey {
  deck::Cell uav;
  long step = 0;                ///< traffic steps since the survey started
  std::vector<char> done;       ///< complete or given up (or not surveyable)
  std::vector<char> queued;     ///< skipped once
};

/// The oracle's model of when an unfinished cell the UAV reaches at traffic step `arrive` is done,
/// pausing there up to step `last`: at the first step with no traffic in it (the frame sees it
/// whole), or after two pauses at the first step whose frame and the one before have no vehicle
/// standing in it (passing traffic has uncovered what it hid; a standing vehicle holds its patch).
/// -1 when neither comes by `last`.
long doneStep(const TrafficForecast& forecast, int cell, long arrive, long last);

/// The planner's view of `state` at traffic step `step`.
OracleSurvey oracleSurvey(const OracleWorld& world, const EpisodeState& state, long step);

/// The earliest-done search from the survey's UAV: per grid index the traffic step at which the
/// UAV can leave the cell (after its forced pauses), whether it is done there by then, and the
/// previous cell of that way.
struct OracleSearch {
  std::vector<long> ready;     ///< -1 unreached
  std::vector<char> finishes;  ///< an unfinished cell is completed on arrival or by its forced pauses
  std::vector<int> parent;     ///< -1 for the start and unreached cells
};
OracleSearch oracleSearch(const OracleWorld& world, const OracleSurvey& survey);

/// The unfinished cells reachable from the UAV (its own aside) in the order the earliest-first rule
/// takes them: cells finished on arrival by their step, then those that would be skipped (not yet
/// queued first), by step; ties by grid index.
std::vector<int> oracleCandidates(const OracleWorld& world, const OracleSurvey& survey, const OracleSearch& search);

/// The survey after flying the search's way to `cell`: every unfinished cell on it done where it
/// finishes, skipped (queued, or given up when queued already) where it does not; the UAV at `cell`
/// at its ready step.
OracleSurvey oracleFly(const OracleWorld& world, const OracleSurvey& survey, const OracleSearch& search, int cell);

/// What a rollout of the earliest-first rule reaches: cells given up and the survey's last step.
struct OracleOutcome {
  int given_up = 0;
  long finish_step = 0;
  bool operator<(const OracleOutcome& o) const {
    return given_up != o.given_up ? given_up < o.given_up : finish_step < o.finish_step;
  }
};
OracleOutcome oracleRollout(const OracleWorld& world, OracleSurvey survey);

/// The oracle's way from `survey`: of the first `candidates` cells of oracleCandidates, the one
/// whose rollout ends best (fewest cells given up, then earliest), both ends included; empty when
/// no unfinished cell is reachable.
std::vector<deck::Cell> oraclePath(const OracleWorld& world, const OracleSurvey& survey, int candidates);

class OraclePolicy final : public rl::Policy {
public:
  /// Candidates whose rollouts are compared at each move (project choice: the rollouts of the first
  /// four earliest cells cost a few ms a move on a 48-cell deck).
  static constexpr int kCandidates = 4;

  /// Flies the deck of `env`, whose traffic it records before each episode (env.oracle_horizon_s).
  explicit OraclePolicy(InspectionEnv& env) : env_(env) {}

  /// Records the traffic of the episode reset(seed) starts; call it right before that reset.
  void prepare(std::uint64_t seed);

  /// A pause where Alg. 1 forces one (the env would take it anyway), else the first move of
  /// oraclePath(). core::Error("oracle", ...) when the episode was not prepared. Ignores `obs`, `rng`.
  int act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) override;

  const TrafficForecast& forecast() const { return forecast_; }
  /// Steps of the episode at which the env's traffic differed from the recording's (0 when the
  /// traffic replayed exactly, as it should).
  long forecastMisses() const { return misses_; }

private:
  InspectionEnv& env_;
  TrafficForecast forecast_;
  std::uint64_t prepared_ = 0;
  bool ready_ = false;
  long misses_ = 0;
};

}  // namespace shm::env
