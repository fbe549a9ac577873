#include "traffic/traffic.hpp"

#include "traffic/fcd_replay.hpp"
#include "traffic/run_ahead.hpp"
#include "traffic/sumo/net_reader.hpp"
#include "traffic/sumo/sumo_source.hpp"

#include <cstdlib>

namespace shm::traffic {
namespace {

/// SUMO looks up its XML schemas under SUMO_HOME and otherwise tries the web, which this tool
/// must never need: default it to the data directory of the SUMO it was built against.
void ensureSumoHome() { setenv("SUMO_HOME", SHM_SUMO_HOME, 0); }

}  // namespace

core::BridgeGeometry readDeck(const config::TrafficConfig& cfg, const std::string& net) {
  ensureSumoHome();
  return sumo::readBridgeNet(net, cfg.bridge_edges, cfg.shoulder_m).geometry;
}

Traffic makeTraffic(const config::TrafficConfig& cfg, const TrafficRun& run) {
  ensureSumoHome();
  Traffic t;
  switch (cfg.backend) {
    case config::TrafficBackend::Libsumo:
    case config::TrafficBackend::Traci: {
      const bool traci = cfg.backend == config::TrafficBackend::Traci || cfg.gui;
      auto start = [cfg, run, traci] { return traci ? sumo::startTraci(cfg, run) : sumo::startEmbedded(cfg, run); };
      if (runAheadWanted(cfg)) {
        // SUMO starts on the producer thread, which makes every call to it.
        t.source = std::make_unique<RunAhead>(start, std::size_t(cfg.run_ahead_steps), [&t](TrafficSource& s) {
          t.geometry = static_cast<sumo::SumoSource&>(s).geometry();
        });
      } else {
        auto s = start();
        t.geometry = s->geometry();
        t.source = std::move(s);
      }
      break;
    }
    case config::TrafficBackend::Fcd:
      t.geometry = readDeck(cfg, run.net);
      t.source = std::make_unique<FcdReplay>(cfg.fcd_input, t.geometry, cfg.warmup_s, run.route_files);
      break;
    case config::TrafficBackend::None:
      t.geometry = readDeck(cfg, run.net);
      t.source = std::make_unique<NoTraffic>(cfg.step_length_s);
      break;
  }
  return t;
}

}  // namespace shm::traffic
