#include "env/run_episode.hpp"

#include "rl/seeds.hpp"

#include <cmath>

namespace shm::env {

double surveyLowerBound_s(const InspectionEnv& env) {
  const deck::Grid& g = env.deck().grid;
  const EpisodeState& s = env.state();
  int left = 0;
  for (int i = 0; i < g.count(); ++i)
    left += env.deck().surveyable[size_t(i)] && !s.complete[size_t(i)] && g.cell(i) != s.uav;
  // A footprint centred on a cell overlaps 1 + 2 ceil((f - c) / 2c) cells along each axis.
  const double over = std::max(0.0, env.camera().footprint_m - g.cell_m) / (2.0 * g.cell_m);
  const int side = 1 + 2 * int(std::ceil(over - 1e-9));
  const int moves = (left + side * side - 1) / (side * side);
  const double step = env.traffic().stepLength();
  const double move_s = double(traffic::stepsFor(stepDuration(Action::Up, g.cell_m, env.spec().uav.max_speed_mps, step), step)) * step;
  return double(moves) * move_s;
}

EpisodeResult runEpisode(InspectionEnv& env, rl::Policy& policy, std::uint64_t seed, const FrameCallback& onFrame) {
  core::Rng rng(rl::deriveSeed(seed, rl::Stream::Rollout, 0));
  rl::Observation obs = env.reset(seed);
  const double bound_s = surveyLowerBound_s(env);
  if (onFrame) onFrame(env);
  while (!env.done()) {
    obs = env.step(policy.act(obs, env.actionMask(), rng)).observation;
    if (onFrame) onFrame(env);
  }
  EpisodeResult out;
  out.seed = seed;
  out.lower_bound_s = bound_s;
  out.metrics = env.metrics();
  out.cells = env.state().path;
  for (const deck::Cell& c : out.cells) out.path.push_back(env.deck().grid.centre(c));
  out.detections = env.state().detections.all();
  return out;
}

std::vector<deck::Detection> crackMapDetections(const std::vector<LoggedDetection>& detections) {
  std::vector<deck::Detection> out;
  out.reserve(detections.size());
  for (const LoggedDetection& l : detections) {
    const auto c = l.detection.region.corners();
    out.push_back({l.detection.region.center, core::Polygon(c.begin(), c.end()), l.detection.confidence,
                   detect::toString(l.match.kind), l.detection.length_m, l.detection.width_m,
                   l.detection.region.heading});
  }
  return out;
}

}  // namespace shm::env
