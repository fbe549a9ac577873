// shm_cosim as a user runs it: exit codes, one-line errors, nothing half-written in --out.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using shm::test::Result;

Result run(const std::string& args) { return shm::test::runTool(SHM_COSIM, args); }
fs::path scratch(const std::string& name) { return shm::test::scratch("shm_cosim", name); }

size_t lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

const std::string kSrc = SHM_SOURCE_DIR;

}  // namespace

TEST_CASE("bad input fails with one line naming it, exit 2, nothing in --out", "[apps]") {
  fs::path dir = scratch("bad");
  fs::path out = dir / "out";
  std::ofstream(dir / "not_a_net.xml") << "<routes><vehicle id='a'/></routes>\n";
  std::ofstream(dir / "syntax.yaml") << "traffic:\n  density: [high\n";
  std::ofstream(dir / "unknown.yaml") << "trafic:\n  density: high\n";
  std::ofstream(dir / "speed.yaml") << "uav:\n  max_speed_mps: -4\n";
  std::ofstream(dir / "cell.yaml") << "deck:\n  coverage_resolution_m: 0\n";
  std::ofstream(dir / "file") << "x";
  REQUIRE(::mkfifo((dir / "fifo.yaml").c_str(), 0600) == 0);  // no writer: reading it would never return
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"--net " + (dir / "missing.net.xml").string(), "missing.net.xml"},
      {"--net " + (dir / "not_a_net.xml").string(), "is not a SUMO network"},
      {"--bridge-edges no_such_edge", "bridge edge 'no_such_edge'"},
      {"--density rush", "--density: traffic.density = 'rush' must be one of none, low, medium, high"},
      {"--density low,rush", "'rush'"},
      {"--cars -3", "--cars"},
      {"--config " + (dir / "syntax.yaml").string(), "syntax.yaml:3: YAML syntax error"},
      {"--config " + (dir / "unknown.yaml").string(), "unknown key 'trafic' (did you mean 'traffic'?)"},
      {"--config " + (dir / "speed.yaml").string(), "uav.max_speed_mps = -4 is out of range"},
      {"--config " + (dir / "cell.yaml").string(), "deck.coverage_resolution_m = 0 is out of range"},
      {"--config " + (dir / "missing.yaml").string(), "cannot read"},
      {"--config " + (dir / "fifo.yaml").string(), "config: cannot read '" + (dir / "fifo.yaml").string() + "': a FIFO"},
      {"--config /dev/zero", "config: cannot read '/dev/zero': a character device, not a regular file"},
      {"--net /dev/urandom", "--net: cannot read '/dev/urandom': a character device, not a regular file"},
      {"--seed 99999999999999999999", "--seed: 99999999999999999999 is over 18446744073709551615 (2^64 - 1)"},
      {"--duration -1", "--duration"},
      {"--no-such-flag", "--no-such-flag"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    Result r = run(c.args + " --duration 1 --out " + out.string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Matchers::Contains(c.expect));
    CHECK_FALSE(fs::exists(out));
  }
  Result r = run("--duration 1 --out " + (dir / "file" / "sub").string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("--out"));
  fs::remove_all(dir);
}

TEST_CASE("a density sweep writes one run per cell into summary.json", "[apps][slow]") {
  fs::path out = scratch("sweep") / "out";
  fs::path cfg = out.parent_path() / "short.yaml";
  std::ofstream(cfg) << "traffic:\n  warmup_s: 60\n";
  Result r = run("--config " + cfg.string() + " --density none,low,high --duration 20 --seed 3 --out " + out.string());
  REQUIRE(r.code == 0);
  std::ifstream f(out / "summary.json");
  auto j = nlohmann::json::parse(f);
  REQUIRE(j.at("runs").size() == 3);
  CHECK(j["runs"][0]["density"] == "none");
  CHECK(j["runs"][0]["mean_vehicles_on_deck"] == 0.0);
  CHECK(j["runs"][1]["mean_vehicles_on_deck"].get<double>() > 0.0);
  CHECK(j["runs"][2]["mean_vehicles_on_deck"].get<double>() > j["runs"][1]["mean_vehicles_on_deck"].get<double>());
  CHECK(j["runs"][2]["mean_occupancy"].get<double>() > j["runs"][1]["mean_occupancy"].get<double>());
  fs::remove_all(out.parent_path());
}

namespace {

/// The bytes of a file, "" when it is missing.
std::string bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("traffic run ahead writes the sequential run's summary, episodes and crack maps byte for byte", "[apps][slow]") {
  fs::path dir = scratch("run_ahead");
  const std::string flags[] = {"--density high --incidents 0,1 --policy lawnmower --cracks 3 --episodes 2 --seed 5",
                               "--cars 2 --policy greedy --cracks 3 --episodes 1 --seed 6"};
  for (const std::string& f : flags) {
    INFO(f);
    for (const char* mode : {"on", "off"}) {
      std::ofstream(dir / (std::string(mode) + ".yaml")) << "traffic:\n  warmup_s: 60\n  run_ahead: " << mode << "\n";
      Result r = run("--quiet --config " + (dir / (std::string(mode) + ".yaml")).string() + " " + f + " --out " +
                     (dir / mode).string());
      REQUIRE(r.code == 0);
    }
    size_t maps = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir / "off")) {
      const fs::path rel = fs::relative(e.path(), dir / "off");
      const bool compared = rel == "summary.json" || rel == "episodes.csv" || rel.parent_path().filename() == "crack_map";
      if (!e.is_regular_file() || !compared) continue;
      INFO(rel.string());
      maps += rel.parent_path().filename() == "crack_map";
      CHECK(fs::exists(dir / "on" / rel));
      CHECK(bytes(dir / "on" / rel) == bytes(e.path()));
    }
    CHECK(maps > 0);
    fs::remove_all(dir / "on");
    fs::remove_all(dir / "off");
  }
  fs::remove_all(dir);
}

TEST_CASE("--help and --version exit 0", "[apps]") {
  CHECK(std::system((std::string(SHM_COSIM) + " --help >/dev/null").c_str()) == 0);
  CHECK(std::system((std::string(SHM_COSIM) + " --version >/dev/null").c_str()) == 0);
}

TEST_CASE("an episode sweep writes summary, episodes.csv, tables, crack maps and a video", "[apps]") {
  fs::path dir = scratch("episodes");
  fs::path out = dir / "out";
  std::ofstream(dir / "empty_road.yaml") << "traffic:\n  backend: none\n  density: none\n";
  Result r = run("--config " + (dir / "empty_road.yaml").string() +
                 " --policy lawnmower,random --cracks 3 --false-cracks 0,2 --episodes 1 --record " +
                 (dir / "video.mp4").string() + " --out " + out.string());
  REQUIRE(r.code == 0);
  std::ifstream f(out / "summary.json");
  auto j = nlohmann::json::parse(f);
  REQUIRE(j.at("runs").size() == 4);
  CHECK(j["runs"][0]["policy"] == "lawnmower");
  CHECK(j["runs"][1]["policy"] == "random");
  CHECK(j["runs"][2]["false_cracks"] == 2);
  std::ifstream csv(out / "episodes.csv");
  std::string line;
  size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == 5);
  CHECK(fs::exists(out / "tables.md"));
  CHECK(fs::exists(out / "density-none_cracks-3_false-2_canny_random" / "crack_map" / "crack_map.png"));
  CHECK(fs::exists(out / "density-none_cracks-3_false-0_canny_lawnmower" / "crack_map" / "detections.geojson"));
  REQUIRE(fs::exists(dir / "video.mp4"));
  CHECK(fs::file_size(dir / "video.mp4") > 10000);
  fs::remove_all(dir);
}

TEST_CASE("bad episode flags fail with one line and exit 2", "[apps]") {
  fs::path dir = scratch("badep");
  const std::pair<std::string, std::string> cases[] = {
      {"--policy sweep", "'sweep' must be one of random, lawnmower, ppo, greedy"},
      {"--detector sobel", "--detector: detect.detector = 'sobel' must be one of canny, cnn"},
      {"--false-cracks 1,x", "--false-cracks"},
      {"--episodes 0", "--episodes"},
      {"--record " + (dir / "v.avi").string(), "must end in .mp4"},
      {"--policy ppo --model " + (dir / "missing.shmnn").string(), "missing.shmnn"},
      {"--split holdout", "--split: 'holdout' must be one of training, validation, test"},
      {"--split test --seed 1001", "--seed: 1001 lies outside the test seeds 10000-19999"},
      {"--policy lawnmower --reference mower", "--reference: 'mower' must be one of random, lawnmower"},
      {"--policy lawnmower,greedy --reference oracle", "--reference: 'oracle' is not among --policy lawnmower,greedy"},
  };
  for (const auto& [args, expect] : cases) {
    INFO(args);
    Result r = run(args + " --density none --out " + (dir / "out").string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Matchers::Contains(expect));
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST_CASE("flags that would run forever, ignore the config or wrap around fail with one line", "[apps]") {
  fs::path dir = scratch("flags");
  fs::create_directories(dir / "configs");
  fs::create_directories(dir / "readonly");
  const std::pair<std::string, std::string> cases[] = {
      {"--config " + (dir / "configs").string(), "--config: '" + (dir / "configs").string() + "' is a directory"},
      {"--seed -1", "--seed: '-1' must be a whole number >= 0"},
      {"--duration inf", "--duration: 'inf' must be a positive number of seconds, at most 31536000 (one year)"},
      {"--duration 1e300", "--duration: '1e300' must be a positive number of seconds"},
      {"--duration nan", "--duration: 'nan'"},
      {"--record " + (dir / "missing" / "v.mp4").string(), "--record: cannot write"},
      {"--record /proc/self/v.mp4", "--record: cannot write"},
  };
  for (const auto& [args, expect] : cases) {
    INFO(args);
    Result r = run(args + " --density none --cracks 1 --out " + (dir / "out").string());
    CHECK(r.code == 2);
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Matchers::Contains(expect));
    CHECK_FALSE(r.err.find("18446744073709551615") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST_CASE("a setting too large for memory, or sumo-gui without a display, ends as one line and exit 2", "[apps]") {
  fs::path dir = scratch("faults");
  std::ofstream(dir / "huge.yaml") << "traffic:\n  backend: none\n  density: none\ndeck:\n  coverage_resolution_m: 1e-6\n";
  Result r = run("--config " + (dir / "huge.yaml").string() + " --cracks 1 --out " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  r = shm::test::runTool("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SHM_COSIM),
                         "--gui --duration 1 --out " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

namespace {

/// Entries of `dir` whose name starts with `prefix`.
size_t entriesStarting(const fs::path& dir, const std::string& prefix) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().starts_with(prefix);
  return n;
}

}  // namespace

TEST_CASE("SIGINT, SIGTERM and SIGHUP leave no staging folder and no --out", "[apps]") {
  fs::path dir = scratch("signals");
  std::ofstream(dir / "empty_road.yaml") << "traffic:\n  backend: none\n  density: none\n";
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << sig);
    const pid_t pid = shm::test::spawnTool(
        SHM_COSIM, "--config " + (dir / "empty_road.yaml").string() + " --episodes 100000 --out " + (dir / "out").string());
    // Wait (without a time limit: a slow machine is not a failure) for the run to stage its results.
    while (entriesStarting(dir, ".out.staging-") == 0) usleep(20000);
    usleep(200000);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(entriesStarting(dir, ".out.staging-") == 0);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST_CASE("a rerun replaces --out whole and removes what killed runs left", "[apps]") {
  fs::path dir = scratch("rerun");
  fs::path out = dir / "out";
  std::ofstream(dir / "empty_road.yaml") << "traffic:\n  backend: none\n  density: none\n";
  const std::string common =
      "--policy lawnmower --config " + (dir / "empty_road.yaml").string() + " --cracks 1 --out " + out.string();
  REQUIRE(run("--false-cracks 0,1 " + common).code == 0);
  CHECK(fs::exists(out / "density-none_cracks-1_false-1_canny_lawnmower"));

  // A staging folder of a dead process is removed; one of a live process (this test) is not.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale = dir / (".out.staging-" + std::to_string(dead));
  const fs::path live = dir / (".out.staging-" + std::to_string(getpid()));
  fs::create_directories(stale / "cell");
  fs::create_directories(live);
  REQUIRE(run("--false-cracks 0 " + common).code == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(out / "density-none_cracks-1_false-0_canny_lawnmower"));
  CHECK_FALSE(fs::exists(out / "density-none_cracks-1_false-1_canny_lawnmower"));
  std::ifstream f(out / "summary.json");
  CHECK(nlohmann::json::parse(f).at("runs").size() == 1);

  // A folder that holds something else is not replaced.
  fs::path mine = dir / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "keep\n";
  Result r = run("--false-cracks 0 --config " + (dir / "empty_road.yaml").string() + " --cracks 1 --out " + mine.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("--out"));
  CHECK(fs::exists(mine / "notes.txt"));
  fs::remove_all(dir);
}

TEST_CASE("without --policy the shipped PPO policy flies, and settings it does not fit suggest the lawnmower", "[apps]") {
  fs::path dir = scratch("default_policy");
  std::ofstream(dir / "empty_road.yaml") << "traffic:\n  backend: none\n  density: none\n";
  std::ofstream(dir / "window.yaml") << "traffic:\n  backend: none\n  density: none\nenv:\n  obs_window: 3\n";
  REQUIRE(run("--config " + (dir / "empty_road.yaml").string() + " --cracks 1 --out " + (dir / "out").string()).code == 0);
  std::ifstream f(dir / "out" / "summary.json");
  CHECK(nlohmann::json::parse(f).at("runs").at(0).at("policy") == "ppo");
  Result r = run("--config " + (dir / "window.yaml").string() + " --cracks 1 --out " + (dir / "out2").string());
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("ppo_bridge.shmnn"));
  CHECK_THAT(r.err, Catch::Matchers::Contains("--policy lawnmower"));
  CHECK_FALSE(fs::exists(dir / "out2"));
  fs::remove_all(dir);
}

TEST_CASE("the shipped PPO policy completes the 2-car decks an earlier policy circled on", "[apps]") {
  // Episodes 3 and 7 of this cell ran to env.max_steps with the policy shipped before the way to work
  // entered the observation (results/ of that time: 20000 s, truncated).
  fs::path out = scratch("two_cars") / "out";
  Result r = run("--policy ppo --detector canny --cars 2 --cracks 10 --false-cracks 0 --episodes 8 --seed 1001 --quiet --out " +
                 out.string());
  REQUIRE(r.code == 0);
  std::ifstream f(out / "summary.json");
  const auto run0 = nlohmann::json::parse(f).at("runs").at(0);
  CHECK(run0.at("completed_fraction").get<double>() == 1.0);
  CHECK(run0.at("mean_completion_time_s").get<double>() < 400.0);
  fs::remove_all(out.parent_path());
}

namespace {

/// Whether process `pid` has ended (gone, or a zombie its new parent has not reaped yet), within 5 s.
bool gone(int pid) {
  for (int i = 0; i < 500; ++i) {
    std::string stat;
    std::getline(std::ifstream("/proc/" + std::to_string(pid) + "/stat"), stat);
    const size_t paren = stat.rfind(')');
    if (stat.empty() || (paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z')) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// A fake `sumo` in DIR/bin: a python script that runs `before`, opens the TraCI port it is given,
/// accepts one client and then runs `after`. Returns DIR/bin, for PATH.
fs::path fakeSumo(const fs::path& dir, const std::string& before, const std::string& after) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sumo") << "#!/usr/bin/python3\n"
                                 "import os, socket, sys, time\n"
                              << before
                              << "port = int(sys.argv[sys.argv.index('--remote-port') + 1])\n"
                                 "s = socket.socket()\n"
                                 "s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)\n"
                                 "s.bind(('127.0.0.1', port))\n"
                                 "s.listen(1)\n"
                                 "c, _ = s.accept()\n"
                              << after;
  fs::permissions(bin / "sumo", fs::perms::owner_all);
  return bin;
}

/// shm_cosim with `bin` first on PATH, so its `sumo` is the one started.
Result cosimWithSumo(const fs::path& bin, const std::string& args) {
  return shm::test::runTool("env PATH=" + bin.string() + ":$PATH " + std::string(SHM_COSIM), args);
}

}  // namespace

TEST_CASE("a TraCI SUMO that never answers or never listens, or a taken port, ends as one line, exit 2, no --out",
          "[apps]") {
  fs::path dir = scratch("traci_faults");
  // A `sumo` that accepts, reads and never answers; it ends when the client goes.
  const fs::path bin = fakeSumo(dir / "silent", "", "while c.recv(4096):\n    pass\n");
  std::ofstream(dir / "timeout.yaml") << "traffic:\n  step_timeout_s: 0.2\n";
  const std::string timedOut = "--traci --config " + (dir / "timeout.yaml").string() + " --duration 5 --out " +
                               (dir / "out").string();
  Result r = cosimWithSumo(bin, timedOut);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("TraCI: SUMO gave no answer while starting within 2 s (traffic.step_timeout_s: 0.2 s per step)"));
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(entriesStarting(dir, ".out.staging-") == 0);

  // A `sumo` that ends before it opens its port: nothing listening.
  fs::create_directories(dir / "bin_dead");
  std::ofstream(dir / "bin_dead" / "sumo") << "#!/bin/sh\nexit 1\n";
  fs::permissions(dir / "bin_dead" / "sumo", fs::perms::owner_all);
  r = cosimWithSumo(dir / "bin_dead", "--traci --duration 5 --out " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("SUMO could not load"));
  CHECK_THAT(r.err, Catch::Matchers::Contains("sumo ended (exit status 1) before it accepted a connection"));
  CHECK_FALSE(fs::exists(dir / "out"));

  // A `sumo` that hangs for good, also after its client has gone: the run ends and kills it.
  const fs::path hungBin = fakeSumo(dir / "hung", "open('" + (dir / "hung.pid").string() + "', 'w').write(str(os.getpid()))\n",
                                    "while True:\n    time.sleep(1)\n");
  r = cosimWithSumo(hungBin, timedOut);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("TraCI: SUMO gave no answer while starting"));
  int hung = 0;
  std::ifstream(dir / "hung.pid") >> hung;
  REQUIRE(hung > 0);
  CHECK(gone(hung));

  // A port something else holds.
  const int taker = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(bind(taker, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0);
  REQUIRE(listen(taker, 1) == 0);
  socklen_t len = sizeof addr;
  getsockname(taker, reinterpret_cast<sockaddr*>(&addr), &len);
  const std::string port = std::to_string(ntohs(addr.sin_port));
  std::ofstream(dir / "port.yaml") << "traffic:\n  port: " << port << "\n";
  r = run("--traci --config " + (dir / "port.yaml").string() + " --duration 5 --out " + (dir / "out").string());
  close(taker);
  CHECK(r.code == 2);
  CHECK(lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("traffic.port = " + port + " cannot be opened"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}
