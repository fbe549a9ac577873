// Env benchmark (issue 5): inspection steps per second with live SUMO (embedded libsumo, the
// shipped 800 m x 600 m bridge at high density) and Canny in the loop, on the paper's camera
// (100 m footprint, 512 x 512 frames), with the wall time split between SUMO, occupancy and
// footprints, rendering, detection and bookkeeping. The lawnmower flies, so the mix of moves
// (8 SUMO steps each) and pauses (1 step) is the one a survey at rush hour really has.
// Episodes run back to back through one SUMO run (warm-up paid once). Target: >= 500 steps/s.

#include "bench.hpp"

#include "config/settings.hpp"
#include "detect/canny.hpp"
#include "env/inspection_env.hpp"
#include "env/lawnmower.hpp"
#include "traffic/continuing.hpp"
#include "traffic/traffic.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>

namespace {

using namespace shm;
using Clock = std::chrono::steady_clock;

constexpr long kSteps = 3000;  // measured steps (over as many episodes as that takes)

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of this process: libsumo runs inside it, so this is the one-core cost even when
// other work on the machine stretches the wall time.
double processCpu() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

static bench::Register envSteps("env_steps", [](bench::Report& rep) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);  // libsumo finds its data files through it
  config::Settings s;
  s.traffic.density = config::Density::High;
  s.cracks.count = 10;
  s.cracks.false_count = 0;  // expansion joints find no room on the 16 m strips of this deck (deck issue)
  const std::string net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
  traffic::Traffic live = traffic::makeTraffic(s.traffic, {net, 42, {}});
  env::InspectionEnv env(s, live.geometry, traffic::continuingFactory(*live.source),
                         std::make_shared<detect::CannyDetector>(s.detect.canny));
  env::LawnmowerPolicy mower(env);
  core::Rng rng(1);

  double reset_s = 0.0, reset_cpu = 0.0, policy_s = 0.0;
  long steps = 0, moves = 0, episodes = 0;
  double vehicles = 0.0;
  rl::Observation obs;
  const auto start = Clock::now();
  const double cpu0 = processCpu();
  while (steps < kSteps) {
    const auto r0 = Clock::now();
    const double c0 = processCpu();
    obs = env.reset(std::uint64_t(episodes + 1));
    reset_s += secondsSince(r0);
    reset_cpu += processCpu() - c0;
    ++episodes;
    while (!env.done() && steps < kSteps) {
      const auto p0 = Clock::now();
      const int a = mower.act(obs, env.actionMask(), rng);
      policy_s += secondsSince(p0);
      obs = env.step(a).observation;
      ++steps;
      moves += env.lastStep().control.action != env::Action::Pause;
      vehicles += double(env.traffic().footprints().size());
    }
  }
  const double total = secondsSince(start) - reset_s;
  const double cpu = processCpu() - cpu0 - reset_cpu;
  const env::PhaseTimes& t = env.phaseTimes();
  // The phase times also hold the reset frames; per-step shares use the step count alone.
  const double per = 1000.0 / double(steps);
  const std::string where = "\"net\":\"bridge\",\"density\":\"high\",\"detector\":\"canny\",\"frame_px\":512,\"steps\":" +
                            std::to_string(steps) + ",\"moves\":" + std::to_string(moves) +
                            ",\"mean_vehicles_on_deck\":" + std::to_string(vehicles / double(steps));
  rep.figure("env_steps_per_s", double(steps) / total, "steps/s", where + ",\"target\":500");
  rep.figure("env_steps_per_cpu_s", double(steps) / cpu, "steps/s", "\"what\":\"per CPU second of this process\"");
  rep.figure("env_step_ms", 1000.0 * total / double(steps), "ms", where);
  const long per_move = traffic::stepsFor(env.deck().grid.cell_m / s.uav.max_speed_mps, live.source->stepLength());
  rep.figure("env_sumo_steps_per_step", double(moves * per_move + (steps - moves)) / double(steps), "steps",
             "\"what\":\"SUMO steps per env step: a move flies one cell (100 m at 25 m/s = 8 steps), a pause 1\"");
  rep.figure("env_sumo_ms", t.traffic * per, "ms", "\"what\":\"TrafficSource::advance per step (libsumo)\"");
  rep.figure("env_occupancy_ms", t.occupancy * per, "ms", "\"what\":\"occupancy raster, cells, vehicles in view\"");
  rep.figure("env_render_ms", t.render * per, "ms", "\"what\":\"512 x 512 frame\"");
  rep.figure("env_detect_ms", t.detect * per, "ms", "\"what\":\"Canny on the frame\"");
  rep.figure("env_bookkeeping_ms", (t.bookkeeping + policy_s) * per, "ms",
             "\"what\":\"rule, coverage, dedupe, matching, reward, observation, lawnmower\"");
  rep.figure("env_reset_ms", 1000.0 * reset_s / double(episodes), "ms",
             "\"what\":\"features, 4096 x 3072 texture, first frame\",\"episodes\":" + std::to_string(episodes));
});

}  // namespace
