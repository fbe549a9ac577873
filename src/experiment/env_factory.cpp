#include "experiment/env_factory.hpp"

#include "core/error.hpp"
#include "core/seed_mix.hpp"
#include "detect/detector.hpp"
#include "traffic/continuing.hpp"
#include "traffic/traffic.hpp"

#include <algorithm>
#include <numeric>

namespace shm::experiment {
namespace {

const char* kModes[] = {"per-episode", "recorded", "continuing"};

/// What an env's episodes take their traffic from, and what keeps it alive.
struct Feed {
  core::BridgeGeometry geometry;
  env::TrafficFactory factory;
  std::shared_ptr<const void> owner;
  std::shared_ptr<const traffic::TrafficRecording> recording;
};

Feed feed(const config::TrafficConfig& t, const std::string& net, const EnvOptions& opts) {
  Feed f;
  switch (opts.traffic) {
    case TrafficMode::PerEpisode:
      f.geometry = traffic::readDeck(t, net);
      f.factory = [t, net](std::uint64_t seed) { return traffic::makeTraffic(t, {net, seed, {}}).source; };
      break;
    case TrafficMode::Recorded: {
      if (!opts.mix.empty()) {
        // One SUMO run per variant, one after the other (libsumo runs one simulation per process).
        std::vector<std::shared_ptr<const traffic::TrafficRecording>> recs;
        for (size_t i = 0; i < opts.mix.size(); ++i) {
          const config::TrafficConfig cfg = applyVariant(t, opts.mix[i], opts.record_s);
          traffic::Traffic live = traffic::makeTraffic(cfg, {net, core::mixSeed(opts.traffic_seed, 0x313C, i + 1), {}});
          recs.push_back(std::make_shared<const traffic::TrafficRecording>(*live.source, opts.record_s));
          f.geometry = live.geometry;
        }
        f.recording = recs.front();
        f.owner = std::make_shared<std::vector<std::shared_ptr<const traffic::TrafficRecording>>>(recs);
        f.factory = mixedFactory(std::move(recs));
        break;
      }
      traffic::Traffic live = traffic::makeTraffic(t, {net, opts.traffic_seed, {}});
      auto rec = std::make_shared<const traffic::TrafficRecording>(*live.source, opts.record_s);
      live.source.reset();  // the simulation ends here; episodes replay the recording
      f.geometry = live.geometry;
      f.recording = rec;
      f.owner = rec;
      f.factory = traffic::recordedFactory(rec);
      break;
    }
    case TrafficMode::Continuing: {
      traffic::Traffic live = traffic::makeTraffic(t, {net, opts.traffic_seed, {}});
      std::shared_ptr<traffic::TrafficSource> shared = std::move(live.source);
      f.geometry = live.geometry;
      f.owner = shared;
      f.factory = traffic::continuingFactory(*shared);
      break;
    }
  }
  return f;
}

EnvBundle bundle(const config::Settings& s, const Feed& f) {
  EnvBundle b;
  b.traffic_owner = f.owner;
  b.recording = f.recording;
  b.env = std::make_unique<env::InspectionEnv>(s, f.geometry, f.factory, detect::makeDetector(s.detect));
  return b;
}

}  // namespace

TrafficMode parseTrafficMode(const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (name == kModes[i]) return TrafficMode(i);
  throw core::Error("traffic", "mode '" + name + "' must be one of per-episode, recorded, continuing");
}

const char* toString(TrafficMode m) { return kModes[int(m)]; }

EnvBundle makeEnv(const config::Settings& s, const std::string& net, const EnvOptions& opts) {
  return bundle(s, feed(s.traffic, net, opts));
}

MixBundle makeEnvMix(const std::vector<MixBridge>& bridges, const EnvOptions& opts) {
  if (bridges.size() > 1 && opts.traffic == TrafficMode::Continuing)
    throw core::Error("--bridge", "'continuing' traffic shares one live simulation, and libsumo runs one per process: "
                                  "train several bridges with --traffic recorded or per-episode");
  MixBundle m;
  std::vector<rl::Env*> envs;
  std::vector<std::uint64_t> cells;  // per member: its deck's surveyable cells
  for (const MixBridge& b : bridges) {
    if (b.by_detector.empty()) throw core::Error("--bridge", "'" + b.net + "' has no detector to train with");
    const Feed f = feed(b.by_detector.front().traffic, b.net, opts);
    m.first.push_back(m.members.size());
    for (const config::Settings& s : b.by_detector) {
      m.members.push_back(bundle(s, f));
      envs.push_back(m.members.back().env.get());
      cells.push_back(std::uint64_t(std::max(1, m.members.back().env->deck().surveyableCount())));
      const int size = envs.back()->observationSize(), first = envs.front()->observationSize();
      if (size != first)
        throw core::Error("--bridge", "'" + b.net + "' has observations of " + std::to_string(size) + " values, '" +
                                          bridges.front().net + "' of " + std::to_string(first) +
                                          ": env.obs_window and env.obs_coarse must agree across bridges");
    }
  }
  // An episode's steps grow with the deck's cells, so a member plays episodes in inverse proportion
  // to its cells: each bridge gets about the same share of the training steps, not of the episodes.
  std::uint64_t common = 1;
  for (std::uint64_t c : cells) common = std::lcm(common, c);
  std::vector<std::uint64_t> weights;
  for (std::uint64_t c : cells) weights.push_back(common / c);
  m.env = std::make_unique<rl::EnvMix>(std::move(envs), std::move(weights));
  return m;
}

}  // namespace shm::experiment
