// Traffic benchmarks, measured in one run at high density on the shipped 800 m x 600 m bridge
// (issue 2): SUMO's own step (stand-alone `sumo` on the same generated routes), the co-simulation
// step with occupancy embedded (libsumo) and over TraCI, and the occupancy raster alone.
// Targets: occupancy adds at most 25 % to SUMO's step; embedded at least 5x faster than TraCI.

#include "bench.hpp"

#include "traffic/occupancy.hpp"
#include "traffic/sumo/net_reader.hpp"
#include "traffic/sumo/sumo_source.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace {

using namespace shm;
using Clock = std::chrono::steady_clock;

constexpr double kWarmup = 300.0;   // s, the default warm-up: the deck is at steady-state density
constexpr double kMeasured = 300.0; // s simulated per measurement (600 steps of 0.5 s)
constexpr std::uint64_t kSeed = 42;
constexpr int kRepeats = 3;          // stand-alone and embedded runs alternate; each figure is the best of these

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of this process (all threads).
double processCpu() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// CPU seconds of the waited-for children (user + system).
double childrenCpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Pids of the running `sumo` processes serving TraCI (libtraci starts them detached, so they
// are not our children).
std::set<std::string> traciServers() {
  std::set<std::string> out;
  for (const auto& proc : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(proc.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmd.rfind("sumo", 0) == 0 && cmd.find("--remote-port") != std::string::npos) out.insert(pid);
  }
  return out;
}

// CPU seconds (user + system) of process `pid` so far, from /proc/<pid>/stat.
double pidCpu(const std::string& pid) {
  std::ifstream stat("/proc/" + pid + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; rest >> field && i <= 15; ++i)  // fields 14 and 15: utime, stime (clock ticks)
    if (i >= 14) ticks += std::stod(field);
  return ticks / double(sysconf(_SC_CLK_TCK));
}

struct Timing {
  double wall = 0.0, cpu = 0.0;  // s
};

// A stand-alone `sumo` run to `end` s: wall and CPU time. Start-up and warm-up cancel in a difference.
Timing sumoRun(const std::string& net, const std::string& routes, double end) {
  const std::string cmd = "sumo -n " + net + " -r " + routes + " --step-length 0.5 --seed " + std::to_string(kSeed) +
                          " --begin 0 --end " + std::to_string(end) +
                          " --no-step-log --no-warnings --duration-log.disable > /dev/null 2>&1";
  const auto t0 = Clock::now();
  const double c0 = childrenCpu();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("sumo failed: " + cmd);
  return {secondsSince(t0), childrenCpu() - c0};
}

struct CosimTiming {
  double step_ms = 0.0;       // per step, wall: SUMO step + vehicle data + footprints + occupancy
  double cpu_ms = 0.0;        // per step, CPU of this process (+ the TraCI server's)
  double occupancy_ms = 0.0;  // per step: occupancy raster update alone
  double vehicles = 0.0;      // mean vehicles on the deck
};

CosimTiming cosim(bool traci, const config::TrafficConfig& cfg, const std::string& net) {
  const std::set<std::string> before = traciServers();
  auto src = traci ? traffic::sumo::startTraci(cfg, {net, kSeed, {}}) : traffic::sumo::startEmbedded(cfg, {net, kSeed, {}});
  traffic::Occupancy occ(src->geometry(), cfg.occupancy_resolution_m);
  traffic::TrafficStats stats;
  double occSeconds = 0.0;
  long steps = 0;
  std::string server;  // our TraCI server: the one that was not there before
  for (const auto& pid : traci ? traciServers() : std::set<std::string>{})
    if (!before.count(pid)) server = pid;
  if (traci && server.empty()) throw std::runtime_error("cannot find the TraCI sumo process");
  const double s0 = traci ? pidCpu(server) : 0.0;
  const double c0 = processCpu();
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
  const double cpu = processCpu() - c0 + (traci ? pidCpu(server) - s0 : 0.0);
  return {1e3 * total / double(steps), 1e3 * cpu / double(steps), 1e3 * occSeconds / double(steps), stats.meanVehicles()};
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
  // Best of kRepeats, alternating stand-alone and embedded runs so both see the same machine load.
  double sumoStepMs = 1e300, sumoCpuMs = 1e300;
  CosimTiming embedded{1e300, 1e300, 0.0, 0.0};
  for (int r = 0; r < kRepeats; ++r) {
    const Timing full = sumoRun(net, routes, kWarmup + kMeasured), warm = sumoRun(net, routes, kWarmup);
    sumoStepMs = std::min(sumoStepMs, 1e3 * (full.wall - warm.wall) / steps);
    sumoCpuMs = std::min(sumoCpuMs, 1e3 * (full.cpu - warm.cpu) / steps);
    const CosimTiming e = cosim(false, cfg, net);
    if (e.step_ms < embedded.step_ms) embedded = {e.step_ms, embedded.cpu_ms, e.occupancy_ms, e.vehicles};
    embedded.cpu_ms = std::min(embedded.cpu_ms, e.cpu_ms);
  }
  const CosimTiming traci = cosim(true, cfg, net);
  std::filesystem::remove_all(dir);

  const std::string where = "\"net\":\"sumo_scenarios/bridge\",\"density\":\"high\"";
  // Wall time is what a user waits for; CPU time is the same work without the share other
  // processes take of a busy machine (TraCI: client + server process).
  rep.figure("traffic.sumo_step_ms", sumoStepMs, "ms", where + ",\"what\":\"stand-alone sumo, same routes, wall\"");
  rep.figure("traffic.sumo_step_cpu_ms", sumoCpuMs, "ms", where + ",\"what\":\"stand-alone sumo, same routes, CPU\"");
  rep.figure("traffic.embedded_step_ms", embedded.step_ms, "ms",
             where + ",\"mean_vehicles_on_deck\":" + std::to_string(embedded.vehicles));
  rep.figure("traffic.embedded_step_cpu_ms", embedded.cpu_ms, "ms", where);
  rep.figure("traffic.traci_step_ms", traci.step_ms, "ms", where + ",\"mean_vehicles_on_deck\":" + std::to_string(traci.vehicles));
  rep.figure("traffic.traci_step_cpu_ms", traci.cpu_ms, "ms", where + ",\"what\":\"client + sumo server\"");
  rep.figure("traffic.occupancy_ms", embedded.occupancy_ms, "ms", where);
  rep.figure("traffic.occupancy_overhead", embedded.occupancy_ms / sumoStepMs, "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":0.25");
  rep.figure("traffic.cosim_overhead", (embedded.step_ms - sumoStepMs) / sumoStepMs, "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":0.25,\"what\":\"embedded co-sim step (SUMO + vehicle data + occupancy) over SUMO alone, minus 1, wall\"");
  rep.figure("traffic.cosim_overhead_cpu", (embedded.cpu_ms - sumoCpuMs) / sumoCpuMs, "ratio",
             "\"ratio_to\":\"traffic.sumo_step_cpu_ms\",\"target_max\":0.25,\"what\":\"as cosim_overhead, CPU time\"");
  rep.figure("traffic.embedded_speedup_vs_traci", traci.step_ms / embedded.step_ms, "x", "\"target_min\":5,\"what\":\"wall\"");
  rep.figure("traffic.embedded_speedup_vs_traci_cpu", traci.cpu_ms / embedded.cpu_ms, "x", "\"target_min\":5,\"what\":\"CPU\"");
});

}  // namespace
