#include "env/run_episode.hpp"

#include "rl/seeds.hpp"

namespace shm::env {

EpisodeResult runEpisode(InspectionEnv& env, rl::Policy& policy, std::uint64_t seed, const FrameCallback& onFrame) {
  core::Rng rng(rl::deriveSeed(seed, rl::Stream::Rollout, 0));
  rl::Observation obs = env.reset(seed);
  if (onFrame) onFrame(env);
  while (!env.done()) {
    obs = env.step(policy.act(obs, env.actionMask(), rng)).observation;
    if (onFrame) onFrame(env);
  }
  EpisodeResult out;
  out.seed = seed;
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
