#include "env/rules.hpp"

namespace shm::env {

bool mustPause(const CellStatus& cell, int pause_limit) {
  return cell.traffic && !cell.complete && cell.pauses < pause_limit;
}

Control applyPauseRule(Action requested, const CellStatus& cell, int pause_limit) {
  if (mustPause(cell, pause_limit))
    return {Action::Pause, requested != Action::Pause, false};
  return {requested, false, requested != Action::Pause && !cell.complete};
}

SkipOutcome skipOutcome(bool queued_before) { return queued_before ? SkipOutcome::GivenUp : SkipOutcome::Queued; }

bool surveyDone(const std::vector<char>& surveyable, const std::vector<char>& complete, const std::vector<char>& given_up) {
  for (size_t i = 0; i < surveyable.size(); ++i)
    if (surveyable[i] && !complete[i] && !given_up[i]) return false;
  return true;
}

double surveyShare(const std::vector<char>& surveyable, const std::vector<char>& complete, const std::vector<char>& given_up) {
  size_t cells = 0, done = 0;
  for (size_t i = 0; i < surveyable.size(); ++i) {
    if (!surveyable[i]) continue;
    ++cells;
    done += complete[i] || given_up[i];
  }
  return cells > 0 ? double(done) / double(cells) : 1.0;
}

double stepDuration(Action taken, double cell_m, double speed_mps, double traffic_step_s) {
  return taken == Action::Pause ? traffic_step_s : cell_m / speed_mps;
}

Control refuseAction() { return {Action::Pause, true, false, true}; }

double stepReward(const config::RewardConfig& r, const StepEvents& e) {
  double total = e.paused && !e.refused ? r.pause : r.move;
  if (e.new_location) total += r.new_location;
  if (e.revisit) total += r.revisit;
  total += r.crack * e.new_cracks;
  if (e.completed) total += r.end;
  return total;
}

}  // namespace shm::env
