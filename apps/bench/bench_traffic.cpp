// Traffic benchmarks, measured in one run at high density on the shipped 800 m x 600 m bridge
// (issue 2): SUMO's own step (stand-alone `sumo` on the same generated routes), the co-simulation
// step with occupancy embedded (libsumo) and over TraCI, and the occupancy raster alone.
// Targets: occupancy adds at most 25 % to SUMO's step; embedded at least 5x faster than TraCI.

#include "bench.hpp"

#include "traffic/occupancy.hpp"
#include "traffic/sumo/sumo_source.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

using namespace shm;
using Clock = std::chrono::steady_clock;

constexpr double kWarmup = 300.0;   // s, the default warm-up: the deck is at steady-state density
constexpr double kMeasured = 300.0; // s simulated per measurement (600 steps of 0.5 s)
constexpr std::uint64_t kSeed = 42;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Wall time of a stand-alone `sumo` run to `end` s; startup and warm-up cancel in a difference.
double sumoWall(const std::string& net, const std::string& routes, double end) {
  const std::string cmd = "sumo -n " + net + " -r " + routes + " --step-length 0.5 --seed " + std::to_string(kSeed) +
                          " --begin 0 --end " + std::to_string(end) +
                          " --no-step-log --no-warnings --duration-log.disable > /dev/null 2>&1";
  const auto t0 = Clock::now();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("sumo failed: " + cmd);
  return secondsSince(t0);
}

struct CosimTiming {
  double step_ms = 0.0;       // per step: SUMO step + vehicle data + footprints + occupancy
  double occupancy_ms = 0.0;  // per step: occupancy raster update alone
  double vehicles = 0.0;      // mean vehicles on the deck
};

CosimTiming cosim(bool traci, const config::TrafficConfig& cfg, const std::string& net) {
  auto src = traci ? traffic::sumo::startTraci(cfg, {net, kSeed, {}}) : traffic::sumo::startEmbedded(cfg, {net, kSeed, {}});
  traffic::Occupancy occ(src->geometry(), cfg.occupancy_resolution_m);
  traffic::TrafficStats stats;
  double occSeconds = 0.0;
  long steps = 0;
  const auto t0 = Clock::now();
  while (src->time() < kMeasured) {
    src->advance(cfg.step_length_s);
    const auto o0 = Clock::now();
    occ.update(src->footprints());
    occSeconds += secondsSince(o0);
    stats.add(occ);
    ++steps;
  }
  const double total = secondsSince(t0);
  return {1e3 * total / double(steps), 1e3 * occSeconds / double(steps), stats.meanVehicles()};
}

static bench::Register traffic("traffic", [](bench::Report& rep) {
  const std::string net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
  config::TrafficConfig cfg;
  cfg.density = config::Density::High;
  cfg.warmup_s = kWarmup;
  const auto dir = std::filesystem::temp_directory_path() / ("shm-bench-traffic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string routes = (dir / "bridge.high.rou.xml").string();
  traffic::sumo::writeBridgeRoutes(net, cfg, cfg.flow_per_lane_vph[size_t(config::Density::High)], routes);

  const double steps = kMeasured / cfg.step_length_s;
  const double sumoStepMs = 1e3 * (sumoWall(net, routes, kWarmup + kMeasured) - sumoWall(net, routes, kWarmup)) / steps;
  const CosimTiming embedded = cosim(false, cfg, net);
  const CosimTiming traci = cosim(true, cfg, net);
  std::filesystem::remove_all(dir);

  const std::string where = "\"net\":\"sumo_scenarios/bridge\",\"density\":\"high\"";
  rep.figure("traffic.sumo_step_ms", sumoStepMs, "ms", where + ",\"what\":\"stand-alone sumo, same routes\"");
  rep.figure("traffic.embedded_step_ms", embedded.step_ms, "ms",
             where + ",\"mean_vehicles_on_deck\":" + std::to_string(embedded.vehicles));
  rep.figure("traffic.traci_step_ms", traci.step_ms, "ms", where);
  rep.figure("traffic.occupancy_ms", embedded.occupancy_ms, "ms", where);
  rep.figure("traffic.occupancy_overhead", embedded.occupancy_ms / sumoStepMs, "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":0.25");
  rep.figure("traffic.cosim_overhead", (embedded.step_ms - sumoStepMs) / sumoStepMs, "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"what\":\"embedded co-sim step (SUMO + vehicle data + occupancy) over SUMO alone, minus 1\"");
  rep.figure("traffic.embedded_speedup_vs_traci", traci.step_ms / embedded.step_ms, "x", "\"target_min\":5");
});

}  // namespace
