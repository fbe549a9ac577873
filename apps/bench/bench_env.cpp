// Env benchmark (issues 5 and 16): inspection steps per second with live SUMO (embedded libsumo,
// the shipped 800 m x 600 m bridge at high density) and Canny in the loop, on the paper's camera
// (100 m footprint, 512 x 512 frames), with the wall time split between SUMO, occupancy and
// footprints, rendering, detection and bookkeeping. The lawnmower flies, so the mix of moves
// (8 SUMO steps each) and pauses (1 step) is the one a survey at rush hour really has.
// Episodes run back to back through one SUMO run (warm-up paid once, outside the timing).
//
// Each repeat runs the env, then stand-alone `sumo` on the same routes and seed over the same
// simulated seconds, back to back; a ratio is the median over the repeats of its value within
// each. env_sumo_over_standalone: TrafficSource::advance per env step over stand-alone SUMO for
// the same simulated time (target <= 1.15). env_steps_fraction_of_bound: env steps/s over the
// bound 1 / (stand-alone SUMO + render + detect + occupancy per step) (target >= 0.9).
//
// Run-ahead (traffic.run_ahead, traffic/run_ahead.hpp): each repeat also runs the env with SUMO
// stepping ahead in its own thread, interleaved with the sequential run on the same seeds.
// env_run_ahead_speedup: its steps/s over the sequential env's; env_steps_fraction_of_sumo_bound:
// its steps/s over 1 / (stand-alone SUMO per env step), the most SUMO allows (target >= 0.85);
// env_run_ahead_same_traffic: 1 when both runs saw the same SUMO steps and vehicles.

#include "bench.hpp"

#include "config/settings.hpp"
#include "detect/canny.hpp"
#include "env/inspection_env.hpp"
#include "env/lawnmower.hpp"
#include "experiment/run_spec.hpp"
#include "traffic/continuing.hpp"
#include "traffic/run_ahead.hpp"
#include "traffic/sumo/net_reader.hpp"
#include "traffic/sumo/sumo_source.hpp"
#include "traffic/traffic.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace shm;
using bench::median;
using Clock = std::chrono::steady_clock;

constexpr long kSteps = 1000;  // measured steps per repeat (over as many episodes as that takes)
constexpr int kRepeats = 3;
constexpr std::uint64_t kSeed = 42;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of this process: libsumo runs inside it, so this is the one-core cost even when
// other work on the machine stretches the wall time.
double processCpu() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

env::PhaseTimes minus(const env::PhaseTimes& a, const env::PhaseTimes& b) {
  return {a.traffic - b.traffic, a.occupancy - b.occupancy, a.render - b.render, a.detect - b.detect,
          a.closeup - b.closeup, a.bookkeeping - b.bookkeeping, a.steps - b.steps};
}

struct EnvRun {
  double wall_s = 0.0, cpu_s = 0.0, policy_s = 0.0;  // over the measured steps, resets left out
  env::PhaseTimes phases;                          // over the measured steps
  traffic::sumo::SourceTimes source;               // inside the SUMO source, over the measured steps
  traffic::RunAhead::Times ahead;                  // run-ahead: the env waiting, SUMO's thread working
  long steps = 0, moves = 0, sumo_steps = 0, episodes = 0;
  double vehicles = 0.0, reset_s = 0.0;
};

// `ahead`: SUMO runs ahead in its own thread; its source's own times are then not read (they
// belong to that thread).
EnvRun runEnv(config::Settings s, const std::string& net, bool ahead) {
  s.traffic.run_ahead = ahead ? config::RunAheadMode::On : config::RunAheadMode::Off;
  traffic::Traffic live = traffic::makeTraffic(s.traffic, {net, kSeed, {}});
  const auto* sumo = dynamic_cast<const traffic::sumo::SumoSource*>(live.source.get());
  if (!sumo && !ahead) throw std::runtime_error("the env benchmark needs the embedded SUMO source");
  const traffic::sumo::SourceTimes none;
  env::InspectionEnv env(s, live.geometry, traffic::continuingFactory(*live.source),
                         std::make_shared<detect::CannyDetector>(s.detect.canny));
  env::LawnmowerPolicy mower(env);
  core::Rng rng(1);
  EnvRun r;
  env::PhaseTimes inResets;
  rl::Observation obs;
  const traffic::sumo::SourceTimes src0 = sumo ? sumo->times() : none;
  const auto* runAhead = dynamic_cast<const traffic::RunAhead*>(live.source.get());
  const traffic::RunAhead::Times ahead0 = runAhead ? runAhead->times() : traffic::RunAhead::Times{};
  const auto start = Clock::now();
  const double cpu0 = processCpu();
  double resetCpu = 0.0;
  while (r.steps < kSteps) {
    const env::PhaseTimes p0 = env.phaseTimes();
    const auto r0 = Clock::now();
    const double c0 = processCpu();
    obs = env.reset(std::uint64_t(r.episodes + 1));
    r.reset_s += secondsSince(r0);
    resetCpu += processCpu() - c0;
    inResets = minus(env.phaseTimes(), minus(p0, inResets));
    ++r.episodes;
    while (!env.done() && r.steps < kSteps) {
      const auto a0 = Clock::now();
      const int a = mower.act(obs, env.actionMask(), rng);
      r.policy_s += secondsSince(a0);
      const double t0 = live.source->time();
      obs = env.step(a).observation;
      r.sumo_steps += std::lround((live.source->time() - t0) / live.source->stepLength());
      ++r.steps;
      r.moves += env.lastStep().control.action != env::Action::Pause;
      r.vehicles += double(env.traffic().footprints().size());
    }
  }
  r.wall_s = secondsSince(start) - r.reset_s;
  r.cpu_s = processCpu() - cpu0 - resetCpu;
  r.phases = minus(env.phaseTimes(), inResets);
  const traffic::sumo::SourceTimes src1 = sumo ? sumo->times() : none;
  r.source = {src1.step_s - src0.step_s, src1.read_s - src0.read_s};
  if (runAhead) r.ahead = {runAhead->times().wait_s - ahead0.wait_s, runAhead->times().produce_s - ahead0.produce_s};
  return r;
}

static bench::Register envSteps("env_steps", [](bench::Report& rep) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);  // libsumo finds its data files through it
  config::Settings s;
  s.traffic.density = config::Density::High;
  s.cracks.count = 10;
  s.cracks.false_count = 0;  // expansion joints find no room on the 16 m strips of this deck (deck issue)
  const std::string net = experiment::shippedNet();
  const auto dir = std::filesystem::temp_directory_path() / ("shm-bench-env-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string routes = (dir / "bridge.high.rou.xml").string();
  traffic::sumo::writeBridgeRoutes(net, s.traffic, s.traffic.flow_per_lane_vph[size_t(s.traffic.density)], routes);

  std::vector<double> perS, perCpuS, stepMs, sumoStepsPer, sumoMs, clientMs, readMs, occMs, renderMs, detectMs, bookMs,
      resetMs, standaloneMs, overStandalone, fractionOfBound, vehicles, aheadPerS, speedup, fractionOfSumo,
      aheadCpuPerS, waitMs, produceMs;
  long steps = 0, moves = 0, episodes = 0;
  bool same = true;
  for (int k = 0; k < kRepeats; ++k) {
    const EnvRun r = runEnv(s, net, false);
    const EnvRun a = runEnv(s, net, true);
    same = same && a.steps == r.steps && a.sumo_steps == r.sumo_steps && a.vehicles == r.vehicles && a.moves == r.moves;
    // The env's traffic ran from the end of warm-up for r.sumo_steps steps: SUMO alone over the same span.
    const double warm = s.traffic.warmup_s, step = s.traffic.step_length_s;
    const bench::Timing full = bench::sumoRun(net, routes, step, kSeed, warm + double(r.sumo_steps) * step),
                        before = bench::sumoRun(net, routes, step, kSeed, warm);
    const double standalone = full.wall - before.wall;
    const double n = double(r.steps), per = 1000.0 / n;
    const env::PhaseTimes& t = r.phases;
    perS.push_back(n / r.wall_s), perCpuS.push_back(n / r.cpu_s), stepMs.push_back(r.wall_s * per);
    sumoStepsPer.push_back(double(r.sumo_steps) / n);
    sumoMs.push_back(t.traffic * per), clientMs.push_back(r.source.step_s * per), readMs.push_back(r.source.read_s * per);
    occMs.push_back(t.occupancy * per), renderMs.push_back(t.render * per), detectMs.push_back(t.detect * per);
    bookMs.push_back((t.bookkeeping + r.policy_s) * per), resetMs.push_back(1000.0 * r.reset_s / double(r.episodes));
    standaloneMs.push_back(standalone * per);
    overStandalone.push_back(t.traffic / standalone);
    fractionOfBound.push_back((n / r.wall_s) / (n / (standalone + t.render + t.detect + t.occupancy)));
    vehicles.push_back(r.vehicles / n);
    aheadPerS.push_back(double(a.steps) / a.wall_s);
    speedup.push_back((double(a.steps) / a.wall_s) / (n / r.wall_s));
    fractionOfSumo.push_back((double(a.steps) / a.wall_s) / (n / standalone));
    aheadCpuPerS.push_back(double(a.steps) / a.cpu_s);
    waitMs.push_back(1000.0 * a.ahead.wait_s / double(a.steps)), produceMs.push_back(1000.0 * a.ahead.produce_s / double(a.steps));
    steps += r.steps, moves += r.moves, episodes += r.episodes;
  }
  std::filesystem::remove_all(dir);

  const std::string where = "\"net\":\"bridge\",\"density\":\"high\",\"detector\":\"canny\",\"frame_px\":512,\"repeats\":" +
                            std::to_string(kRepeats) + ",\"steps\":" + std::to_string(steps) + ",\"moves\":" +
                            std::to_string(moves) + ",\"mean_vehicles_on_deck\":" + std::to_string(median(vehicles));
  const std::string ratio = ",\"what_ratio\":\"median over the repeats of the ratio within each repeat\"";
  rep.figure("env_steps_per_s", median(perS), "steps/s", where + ",\"target\":500");
  rep.figure("env_steps_per_cpu_s", median(perCpuS), "steps/s", "\"what\":\"per CPU second of this process\"");
  rep.figure("env_step_ms", median(stepMs), "ms", where);
  rep.figure("env_sumo_steps_per_step", median(sumoStepsPer), "steps",
             "\"what\":\"SUMO steps per env step: a move flies one cell (100 m at 25 m/s = 8 steps), a pause 1\"");
  rep.figure("env_sumo_ms", median(sumoMs), "ms", "\"what\":\"TrafficSource::advance per step (libsumo)\"");
  rep.figure("env_sumo_client_ms", median(clientMs), "ms", "\"what\":\"of env_sumo_ms: SumoClient::step, SUMO itself\"");
  rep.figure("env_sumo_read_ms", median(readMs), "ms", "\"what\":\"of env_sumo_ms: vehicle data and footprints\"");
  rep.figure("env_standalone_sumo_ms", median(standaloneMs), "ms",
             "\"what\":\"stand-alone sumo per env step, same routes, seed and simulated seconds\"");
  rep.figure("env_occupancy_ms", median(occMs), "ms", "\"what\":\"occupancy raster, cells, vehicles in view\"");
  rep.figure("env_render_ms", median(renderMs), "ms", "\"what\":\"512 x 512 frame\"");
  rep.figure("env_detect_ms", median(detectMs), "ms", "\"what\":\"Canny on the frame\"");
  rep.figure("env_bookkeeping_ms", median(bookMs), "ms",
             "\"what\":\"rule, coverage, dedupe, matching, reward, observation, lawnmower\"");
  rep.figure("env_reset_ms", median(resetMs), "ms",
             "\"what\":\"features, 4096 x 3072 texture, first frame\",\"episodes\":" + std::to_string(episodes));
  rep.figure("env_sumo_over_standalone", median(overStandalone), "ratio",
             "\"target_max\":1.15,\"what\":\"env_sumo_ms over env_standalone_sumo_ms\"" + ratio);
  rep.figure("env_steps_fraction_of_bound", median(fractionOfBound), "ratio",
             "\"target_min\":0.9,\"what\":\"env steps/s over 1 / (stand-alone sumo + render + detect + occupancy per step)\"" + ratio);
  rep.figure("env_steps_per_s_run_ahead", median(aheadPerS), "steps/s",
             where + ",\"what\":\"traffic.run_ahead on, " + std::to_string(s.traffic.run_ahead_steps) + " steps ahead at most\"");
  rep.figure("env_steps_per_cpu_s_run_ahead", median(aheadCpuPerS), "steps/s",
             "\"what\":\"run-ahead, per CPU second of this process (both threads)\"");
  rep.figure("env_run_ahead_wait_ms", median(waitMs), "ms", "\"what\":\"run-ahead: the env waiting for SUMO's thread per step\"");
  rep.figure("env_run_ahead_produce_ms", median(produceMs), "ms",
             "\"what\":\"run-ahead: SUMO's thread per env step, stepping one step at a time and copying each step's footprints\"");
  rep.figure("env_run_ahead_speedup", median(speedup), "ratio",
             "\"target_min\":1.5,\"what\":\"env_steps_per_s_run_ahead over env_steps_per_s\"" + ratio);
  rep.figure("env_steps_fraction_of_sumo_bound", median(fractionOfSumo), "ratio",
             "\"target_min\":0.85,\"what\":\"run-ahead env steps/s over 1 / (stand-alone sumo per env step)\"" + ratio);
  rep.figure("env_run_ahead_same_traffic", same ? 1.0 : 0.0, "bool",
             "\"what\":\"1 when the run-ahead runs saw the sequential runs' steps, moves, SUMO steps and vehicles\"");
});

}  // namespace
