#include "env/rules.hpp"

#include <cmath>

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

namespace {

double wholeSteps(double seconds, double step) { return std::ceil(seconds / step - 1e-9) * step; }

}  // namespace

CloseUpTime closeUpTime(const config::CloseUpConfig& c, double altitude_m, double speed_mps, double lateral_m,
                        double traffic_step_s) {
  double way = 0.0;  // each way, s
  if (c.method == config::CloseUpMethod::Zoom)
    way = (c.zoom - 1.0) / c.zoom_rate_per_s;
  else
    way = lateral_m / speed_mps + altitude_m * (1.0 - 1.0 / c.zoom) / c.vertical_speed_mps;
  return {wholeSteps(way + c.settle_s, traffic_step_s), wholeSteps(way, traffic_step_s)};
}

}  // namespace shm::env
