// Scale-out and memory benchmarks (issue 8), on child processes started as a user starts the tools.
// train_ranks: a short shm_train run (recorded medium traffic, Canny, rollouts of 1024) at 1 and, in
// an MPI build, 2 ranks; training steps per second are all ranks' steps per wall second of each
// update (learning_curve.csv's sps, mean over the updates), and their 2-rank / 1-rank ratio is the
// data-parallel speed-up (2 on two free cores; less when the machine is shared), next to the ratio of
// steps per CPU second, which the machine's other load does not change, and the summed rate of two
// unconnected trainings run at once (what a second process gets on this machine at all).
// train_traffic: the same short shm_train run (high density, Canny, rollouts of 1024) with recorded
// traffic and with live SUMO (per-episode: a new simulation each episode; continuing: one that runs
// on), the three interleaved over repeats; a live mode's ratio is the median of its per-repeat ratios
// to the recorded run's steps/s (target: at least 0.7).
// peak_memory: the largest resident set (max RSS) of a long shm_cosim run (high density, ten
// lawnmower surveys on the shipped bridge, one live SUMO) and its ratio to a two-survey run (growth
// with run length), and of the training runs, from wait4's rusage, which covers the child and every
// descendant it waited for (each MPI rank under mpiexec).

#include "bench.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kBuffer = 1024, kUpdates = 3;
constexpr int kShortEpisodes = 2, kLongEpisodes = 10;

struct ChildRun {
  double wall_s = 0;
  double cpu_s = 0;       // user + system of the child and its descendants
  double max_rss_mb = 0;  // of the child or its largest descendant
};

// Runs `cmd` through /bin/sh and waits for it; throws when it fails.
ChildRun runChild(const std::string& cmd) {
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("failed: " + cmd);
  const auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return {std::chrono::duration<double>(Clock::now() - t0).count(), sec(ru.ru_utime) + sec(ru.ru_stime),
          double(ru.ru_maxrss) / 1024.0};
}

// The other tools sit next to shm_bench in the build tree.
std::string tool(const std::string& name) { return (fs::read_symlink("/proc/self/exe").parent_path() / name).string(); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("shm-bench-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double ramMb() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  while (in >> key >> kb)
    if (key == "MemTotal:") return kb / 1024.0;
  return 0;
}

// Mean of learning_curve.csv's last column (sps) over its updates.
double meanSps(const fs::path& curve) {
  std::ifstream in(curve);
  std::string line;
  std::getline(in, line);
  double sum = 0;
  int n = 0;
  while (std::getline(in, line)) {
    sum += std::strtod(line.c_str() + line.rfind(',') + 1, nullptr);
    ++n;
  }
  if (n == 0) throw std::runtime_error("no updates in " + curve.string());
  return sum / n;
}

// The launcher prefix for `ranks` processes. OpenMPI's variables let it run as root, share cores,
// and have a rank that waits in a collective yield its core instead of spinning (on a shared machine
// the spinning rank takes the core the slower rank needs).
std::string launcher([[maybe_unused]] int ranks) {
#ifdef SHM_MPIEXEC
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
         "OMPI_MCA_mpi_yield_when_idle=1 " SHM_MPIEXEC
         " -np " + std::to_string(ranks) + " ";
#else
  return "";
#endif
}

struct TrainRun {
  double steps_per_s = 0;
  ChildRun child;
};

std::string trainCommand(const std::string& prefix, int ranks, int seed, const std::string& out) {
  return prefix + tool("shm_train") + " --quiet --seed " + std::to_string(seed) + " --density medium --detector canny" +
         " --traffic-record 300 --eval-episodes 0 --set ppo.buffer=" + std::to_string(kBuffer) +
         " --set ppo.minibatch=256 --steps " + std::to_string(kBuffer * kUpdates * ranks) + " --out " + out +
         " >/dev/null 2>&1";
}

TrainRun train(int ranks, const fs::path& dir) {
  const std::string out = (dir / ("ranks" + std::to_string(ranks))).string();
  TrainRun r;
  r.child = runChild(trainCommand(launcher(ranks), ranks, 1, out));
  r.steps_per_s = meanSps(fs::path(out) / "learning_curve.csv");
  return r;
}

// Two plain one-process trainings at once, not talking to each other: what the machine itself gives
// a second process, the ceiling of any 2-rank speed-up measured on it.
double twoIndependent(const fs::path& dir) {
  const std::string a = (dir / "alone1").string(), b = (dir / "alone2").string();
  runChild(trainCommand("", 1, 1, a) + " & " + trainCommand("", 1, 2, b) + "; wait");
  return meanSps(fs::path(a) / "learning_curve.csv") + meanSps(fs::path(b) / "learning_curve.csv");
}

const std::string kTrainWhat = "\"traffic\":\"recorded medium\",\"detector\":\"canny\",\"buffer_per_rank\":1024,"
                               "\"minibatch\":256,\"epochs\":20,\"updates\":3";

static shm::bench::Register trainRanks("train_ranks", [](shm::bench::Report& rep) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const fs::path dir = scratch("train");
  const TrainRun one = train(1, dir);
  rep.figure("train_steps_per_s_1rank", one.steps_per_s, "steps/s", kTrainWhat);
  rep.figure("train_peak_rss_mb_1rank", one.child.max_rss_mb, "MB", "\"what\":\"largest rank\"");
#ifdef SHM_MPIEXEC
  const TrainRun two = train(2, dir);
  rep.figure("train_steps_per_s_2ranks", two.steps_per_s, "steps/s", kTrainWhat);
  rep.figure("train_2ranks_over_1rank", two.steps_per_s / one.steps_per_s, "ratio",
             "\"what\":\"data-parallel speed-up, ideal 2\",\"cores\":" + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)));
  rep.figure("train_peak_rss_mb_2ranks", two.child.max_rss_mb, "MB", "\"what\":\"largest rank\"");
  // Steps per CPU second (every rank, start-up included) at 2 ranks over 1: the cost of the
  // collectives and of each rank's own start-up, whatever else the machine runs; ideal 1.
  const double per_cpu1 = double(kBuffer * kUpdates) / one.child.cpu_s, per_cpu2 = double(kBuffer * kUpdates * 2) / two.child.cpu_s;
  rep.figure("train_cpu_efficiency_2ranks", per_cpu2 / per_cpu1, "ratio",
             "\"steps_per_cpu_s_1rank\":" + std::to_string(per_cpu1) + ",\"steps_per_cpu_s_2ranks\":" + std::to_string(per_cpu2));
#else
  rep.figure("train_2ranks_unavailable", 1, "flag", "\"why\":\"built without MPI (SHM_WITH_MPI=OFF)\"");
#endif
  const double both = twoIndependent(dir);
  rep.figure("train_2independent_over_1rank", both / one.steps_per_s, "ratio",
             "\"what\":\"two unconnected 1-process trainings at once, summed steps/s over 1 rank: the machine's "
             "own 2-process ceiling\"");
#ifdef SHM_MPIEXEC
  rep.figure("train_2ranks_over_2independent", two.steps_per_s / both, "ratio",
             "\"what\":\"2-rank training over the machine's 2-process ceiling, ideal 1\"");
#endif
  fs::remove_all(dir);
});

constexpr int kTrafficRepeats = 3;

std::string figureName(std::string mode) {
  std::replace(mode.begin(), mode.end(), '-', '_');
  return mode;
}

double trainTraffic(const std::string& mode, int repeat, const fs::path& dir) {
  const std::string out = (dir / (mode + std::to_string(repeat))).string();
  runChild(tool("shm_train") + " --quiet --seed 1 --density high --detector canny --traffic " + mode +
           " --traffic-record 300 --eval-episodes 0 --set ppo.buffer=" + std::to_string(kBuffer) +
           " --set ppo.minibatch=256 --steps " + std::to_string(kBuffer * kUpdates) + " --out " + out + " >/dev/null 2>&1");
  return meanSps(fs::path(out) / "learning_curve.csv");
}

static shm::bench::Register trainTrafficModes("train_traffic", [](shm::bench::Report& rep) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const fs::path dir = scratch("train-traffic");
  const std::vector<std::string> modes{"recorded", "per-episode", "continuing"};
  std::vector<std::vector<double>> sps(modes.size()), ratio(modes.size());
  for (int r = 0; r < kTrafficRepeats; ++r)
    for (size_t m = 0; m < modes.size(); ++m) {
      sps[m].push_back(trainTraffic(modes[m], r, dir));
      ratio[m].push_back(sps[m].back() / sps[0].back());
    }
  const std::string what = "\"traffic\":\"high\",\"detector\":\"canny\",\"buffer\":1024,\"updates\":3,\"repeats\":" +
                           std::to_string(kTrafficRepeats);
  for (size_t m = 0; m < modes.size(); ++m)
    rep.figure("train_steps_per_s_" + figureName(modes[m]), shm::bench::median(sps[m]), "steps/s", what);
  for (size_t m = 1; m < modes.size(); ++m)
    rep.figure("train_" + figureName(modes[m]) + "_over_recorded", shm::bench::median(ratio[m]), "ratio",
               "\"target_min\":0.7,\"what_ratio\":\"median over the repeats of the ratio within each repeat\"");
  fs::remove_all(dir);
});

static shm::bench::Register peakMemory("peak_memory", [](shm::bench::Report& rep) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const fs::path dir = scratch("cosim");
  auto survey = [&](int episodes) {
    return runChild(tool("shm_cosim") + " --quiet --density high --cracks 10 --seed 1 --episodes " +
                    std::to_string(episodes) + " --out " + (dir / std::to_string(episodes)).string() + " >/dev/null 2>&1");
  };
  const ChildRun brief = survey(kShortEpisodes), long_ = survey(kLongEpisodes);
  const double ram = ramMb();
  rep.figure("cosim_peak_rss_mb", long_.max_rss_mb, "MB",
             "\"run\":\"shm_cosim --density high --cracks 10 --episodes " + std::to_string(kLongEpisodes) +
                 " (lawnmower, canny, live SUMO)\",\"wall_s\":" + std::to_string(long_.wall_s) +
                 ",\"ram_mb\":" + std::to_string(ram));
  rep.figure("cosim_peak_rss_fraction_of_ram", ram > 0 ? long_.max_rss_mb / ram : 0.0, "ratio", "");
  // Near 1 when memory does not grow with the length of a run (no leak per episode).
  rep.figure("cosim_peak_rss_long_over_short", long_.max_rss_mb / brief.max_rss_mb, "ratio",
             "\"episodes\":\"" + std::to_string(kLongEpisodes) + " vs " + std::to_string(kShortEpisodes) + "\"");
  fs::remove_all(dir);
});

}  // namespace
