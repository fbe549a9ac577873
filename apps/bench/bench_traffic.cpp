// Traffic benchmarks, measured in one run at high density on the shipped 800 m x 600 m bridge
// (issue 2): SUMO's own step (stand-alone `sumo` on the same generated routes), the co-simulation
// step with occupancy embedded (libsumo) and over TraCI, and the occupancy raster alone.
// Targets: occupancy adds at most 25 % to SUMO's step (issue 2); embedded at least 5x faster than
// TraCI; the whole embedded step at most 15 % over SUMO's, TraCI's at most 1.8x (issue 16).

#include "bench.hpp"

#include "core/number_text.hpp"
#include "experiment/run_spec.hpp"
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
#include <vector>
#include <sys/resource.h>
#include <unistd.h>

namespace {

using namespace shm;
using bench::median;
using Clock = std::chrono::steady_clock;

constexpr double kWarmup = 300.0;   // s, the default warm-up: the deck is at steady-state density
constexpr double kMeasured = 300.0; // s simulated per measurement (600 steps of 0.5 s)
constexpr std::uint64_t kSeed = 42;
constexpr int kRepeats = 5;          // interleaved repeats; every figure is the median of its repeats

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of this process (all threads).
double processCpu() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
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

struct CosimTiming {
  double step_ms = 0.0;       // per step, wall: SUMO step + vehicle data + footprints + occupancy
  double cpu_ms = 0.0;        // per step, CPU of this process (+ the TraCI server's)
  double sumo_ms = 0.0;       // per step, wall: SumoClient::step alone
  double read_ms = 0.0;       // per step, wall: vehicle data and footprints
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
  const traffic::sumo::SourceTimes in0 = src->times();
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
  const double per = 1e3 / double(steps);
  return {total * per, cpu * per, (src->times().step_s - in0.step_s) * per, (src->times().read_s - in0.read_s) * per,
          occSeconds * per, stats.meanVehicles()};
}

static bench::Register traffic("traffic", [](bench::Report& rep) {
  const std::string net = experiment::shippedNet();
  config::TrafficConfig cfg;
  cfg.density = config::Density::High;
  cfg.warmup_s = kWarmup;
  const auto dir = std::filesystem::temp_directory_path() / ("shm-bench-traffic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string routes = (dir / "bridge.high.rou.xml").string();
  traffic::sumo::writeBridgeRoutes(net, cfg, cfg.flow_per_lane_vph[size_t(config::Density::High)], routes);

  const double steps = kMeasured / cfg.step_length_s;
  // Each repeat runs stand-alone SUMO, the embedded co-sim and the TraCI co-sim back to back, so
  // the three sides of a ratio see the same machine load; a ratio is the median of its repeats.
  std::vector<double> sumoMs, sumoCpu, embMs, embCpu, embSumo, embRead, occMs, traciMs, traciCpu;
  std::vector<double> overhead, overheadCpu, traciRatio, traciRatioCpu, speedup, speedupCpu, vehicles;
  for (int r = 0; r < kRepeats; ++r) {
    const bench::Timing full = bench::sumoRun(net, routes, cfg.step_length_s, kSeed, kWarmup + kMeasured),
                       warm = bench::sumoRun(net, routes, cfg.step_length_s, kSeed, kWarmup);
    const double s = 1e3 * (full.wall - warm.wall) / steps, sc = 1e3 * (full.cpu - warm.cpu) / steps;
    const CosimTiming e = cosim(false, cfg, net);
    const CosimTiming t = cosim(true, cfg, net);
    sumoMs.push_back(s), sumoCpu.push_back(sc);
    embMs.push_back(e.step_ms), embCpu.push_back(e.cpu_ms), embSumo.push_back(e.sumo_ms), embRead.push_back(e.read_ms);
    occMs.push_back(e.occupancy_ms), vehicles.push_back(e.vehicles);
    traciMs.push_back(t.step_ms), traciCpu.push_back(t.cpu_ms);
    overhead.push_back(e.step_ms / s - 1.0), overheadCpu.push_back(e.cpu_ms / sc - 1.0);
    traciRatio.push_back(t.step_ms / s), traciRatioCpu.push_back(t.cpu_ms / sc);
    speedup.push_back(t.step_ms / e.step_ms), speedupCpu.push_back(t.cpu_ms / e.cpu_ms);
  }
  std::filesystem::remove_all(dir);

  const std::string where = "\"net\":\"sumo_scenarios/bridge\",\"density\":\"high\",\"repeats\":" + std::to_string(kRepeats);
  const std::string ratio = ",\"what_ratio\":\"median over the repeats of the ratio within each repeat\"";
  // Wall time is what a user waits for; CPU time is the same work without the share other
  // processes take of a busy machine (TraCI: client + server process). Medians of the repeats.
  rep.figure("traffic.sumo_step_ms", median(sumoMs), "ms", where + ",\"what\":\"stand-alone sumo, same routes, wall\"");
  rep.figure("traffic.sumo_step_cpu_ms", median(sumoCpu), "ms", where + ",\"what\":\"stand-alone sumo, same routes, CPU\"");
  rep.figure("traffic.embedded_step_ms", median(embMs), "ms",
             where + ",\"mean_vehicles_on_deck\":" + std::to_string(median(vehicles)));
  rep.figure("traffic.embedded_step_cpu_ms", median(embCpu), "ms", where);
  rep.figure("traffic.embedded_sumo_ms", median(embSumo), "ms", where + ",\"what\":\"of the embedded step: SumoClient::step (libsumo)\"");
  rep.figure("traffic.embedded_read_ms", median(embRead), "ms", where + ",\"what\":\"of the embedded step: vehicle data and footprints\"");
  rep.figure("traffic.traci_step_ms", median(traciMs), "ms", where);
  rep.figure("traffic.traci_step_cpu_ms", median(traciCpu), "ms", where + ",\"what\":\"client + sumo server\"");
  rep.figure("traffic.occupancy_ms", median(occMs), "ms", where);
  rep.figure("traffic.occupancy_overhead", median(occMs) / median(sumoMs), "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":0.25");
  rep.figure("traffic.cosim_overhead", median(overhead), "ratio",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":0.15,\"what\":\"embedded co-sim step (SUMO + vehicle data + occupancy) over SUMO alone, minus 1, wall\"" + ratio);
  rep.figure("traffic.cosim_overhead_cpu", median(overheadCpu), "ratio",
             "\"ratio_to\":\"traffic.sumo_step_cpu_ms\",\"target_max\":0.15,\"what\":\"as cosim_overhead, CPU time\"" + ratio);
  rep.figure("traffic.traci_over_sumo", median(traciRatio), "x",
             "\"ratio_to\":\"traffic.sumo_step_ms\",\"target_max\":1.8,\"what\":\"TraCI co-sim step over SUMO alone, wall\"" + ratio);
  rep.figure("traffic.traci_over_sumo_cpu", median(traciRatioCpu), "x",
             "\"ratio_to\":\"traffic.sumo_step_cpu_ms\",\"target_max\":1.8,\"what\":\"as traci_over_sumo, CPU of client + server\"" + ratio);
  rep.figure("traffic.embedded_speedup_vs_traci", median(speedup), "x", "\"target_min\":5,\"what\":\"wall\"" + ratio);
  rep.figure("traffic.embedded_speedup_vs_traci_cpu", median(speedupCpu), "x", "\"target_min\":5,\"what\":\"CPU\"" + ratio);
});

}  // namespace

namespace shm::bench {

namespace {

// CPU seconds of the waited-for children (user + system).
double childrenCpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

Timing sumoRun(const std::string& net, const std::string& routes, double step_s, std::uint64_t seed, double end_s) {
  const std::string cmd = "sumo -n " + net + " -r " + routes + " --step-length " + core::significant(step_s, 12) +
                          " --seed " + std::to_string(seed % 2147483648ULL) + " --begin 0 --end " +
                          core::significant(end_s, 12) + " --no-step-log --no-warnings --duration-log.disable > /dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = childrenCpu();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("sumo failed: " + cmd);
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), childrenCpu() - c0};
}

}  // namespace shm::bench
