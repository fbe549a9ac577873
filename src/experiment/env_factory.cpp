#include "experiment/env_factory.hpp"

#include "core/error.hpp"
#include "core/seed_mix.hpp"
#include "detect/detector.hpp"
#include "traffic/continuing.hpp"
#include "traffic/traffic.hpp"


namespace shm::experiment {
namespace {

const char* kModes[] = {"per-episode", "recorded", "continuing"};

}  // namespace

TrafficMode parseTrafficMode(const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (name == kModes[i]) return TrafficMode(i);
  throw core::Error("traffic", "mode '" + name + "' must be one of per-episode, recorded, continuing");
}

const char* toString(TrafficMode m) { return kModes[int(m)]; }

EnvBundle makeEnv(const config::Settings& s, const std::string& net, const EnvOptions& opts) {
  EnvBundle b;
  std::shared_ptr<const detect::Detector> detector = detect::makeDetector(s.detect);
  switch (opts.traffic) {
    case TrafficMode::PerEpisode: {
      const core::BridgeGeometry geometry = traffic::readDeck(s.traffic, net);
      const config::TrafficConfig cfg = s.traffic;
      env::TrafficFactory factory = [cfg, net](std::uint64_t seed) {
        return traffic::makeTraffic(cfg, {net, seed, {}}).source;
      };
      b.env = std::make_unique<env::InspectionEnv>(s, geometry, std::move(factory), detector);
      break;
    }
    case TrafficMode::Recorded: {
      if (!opts.mix.empty()) {
        // One SUMO run per variant, one after the other (libsumo runs one simulation per process).
        std::vector<std::shared_ptr<const traffic::TrafficRecording>> recs;
        core::BridgeGeometry geometry;
        for (size_t i = 0; i < opts.mix.size(); ++i) {
          const config::TrafficConfig cfg = applyVariant(s.traffic, opts.mix[i], opts.record_s);
          traffic::Traffic live = traffic::makeTraffic(cfg, {net, core::mixSeed(opts.traffic_seed, 0x313C, i + 1), {}});
          recs.push_back(std::make_shared<const traffic::TrafficRecording>(*live.source, opts.record_s));
          geometry = live.geometry;
        }
        b.recording = recs.front();
        b.traffic_owner = std::make_shared<std::vector<std::shared_ptr<const traffic::TrafficRecording>>>(recs);
        b.env = std::make_unique<env::InspectionEnv>(s, geometry, mixedFactory(std::move(recs)), detector);
        break;
      }
      traffic::Traffic live = traffic::makeTraffic(s.traffic, {net, opts.traffic_seed, {}});
      auto rec = std::make_shared<const traffic::TrafficRecording>(*live.source, opts.record_s);
      live.source.reset();  // the simulation ends here; episodes replay the recording
      b.recording = rec;
      b.traffic_owner = rec;
      b.env = std::make_unique<env::InspectionEnv>(s, live.geometry, traffic::recordedFactory(rec), detector);
      break;
    }
    case TrafficMode::Continuing: {
      traffic::Traffic live = traffic::makeTraffic(s.traffic, {net, opts.traffic_seed, {}});
      std::shared_ptr<traffic::TrafficSource> shared = std::move(live.source);
      b.traffic_owner = shared;
      b.env = std::make_unique<env::InspectionEnv>(s, live.geometry, traffic::continuingFactory(*shared), detector);
      break;
    }
  }
  return b;
}

}  // namespace shm::experiment
