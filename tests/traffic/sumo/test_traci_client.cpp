#include "traffic/sumo/sumo_source.hpp"

#include "core/error.hpp"

#include "../test_nets.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

using namespace shm;
namespace tt = shm::traffic::test;

namespace {
// Footprints at every second of a 60 s run after a 30 s warm-up.
std::vector<std::vector<traffic::Footprint>> record(traffic::TrafficSource& src) {
  std::vector<std::vector<traffic::Footprint>> out;
  while (src.time() < 60.0) {
    src.advance(1.0);
    out.push_back(src.footprints());
  }
  return out;
}

// Embedded and TraCI runs of `net` with the same seed; returns the number of footprints compared.
size_t compareSources(const std::string& net, const config::TrafficConfig& cfg, std::uint64_t seed) {
  std::vector<std::vector<traffic::Footprint>> embedded, traci;
  {
    auto src = traffic::sumo::startEmbedded(cfg, {net, seed, {}});
    embedded = record(*src);
  }
  {
    auto src = traffic::sumo::startTraci(cfg, {net, seed, {}});
    traci = record(*src);
  }
  REQUIRE(embedded.size() == traci.size());
  size_t vehicles = 0;
  for (size_t t = 0; t < embedded.size(); ++t) {
    REQUIRE(embedded[t].size() == traci[t].size());
    for (size_t i = 0; i < embedded[t].size(); ++i) {
      const auto &a = embedded[t][i], &b = traci[t][i];
      CHECK(a.id == b.id);
      CHECK(a.type == b.type);
      CHECK(a.box.center.x() == b.box.center.x());
      CHECK(a.box.center.y() == b.box.center.y());
      CHECK(a.box.heading == b.box.heading);
      CHECK(a.box.length == b.box.length);
      CHECK(a.box.width == b.box.width);
      CHECK(a.speed_mps == b.speed_mps);
      ++vehicles;
    }
  }
  return vehicles;
}
}  // namespace

TEST_CASE("TraCI gives the same footprints as embedded SUMO for the same seed", "[traffic]") {
  const auto dir = tt::freshDir("traci");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 30.0;
  cfg.density = config::Density::Medium;
  CHECK(compareSources(net, cfg, 11) > 100);
}

// The embedded source finds vehicles by the lanes near the deck, TraCI by a radius around it; on
// a diagonal deck between approaches, with vehicles entering and leaving, both find the same.
TEST_CASE("TraCI and embedded agree on a diagonal deck between approaches", "[traffic]") {
  const auto dir = tt::freshDir("traci-diagonal");
  const double s = 200 * std::sqrt(0.5);
  std::string nodes, edges;
  for (int i = 0; i < 4; ++i)
    nodes += "<node id='n" + std::to_string(i) + "' x='" + std::to_string(i * s) + "' y='" + std::to_string(i * s) + "'/>";
  for (int i = 0; i < 3; ++i) {
    const std::string a = "n" + std::to_string(i), b = "n" + std::to_string(i + 1);
    const std::string param = i == 1 ? "<param key='bridge' value='true'/>" : "";
    edges += "<edge id='f" + std::to_string(i) + "' from='" + a + "' to='" + b + "' numLanes='2'>" + param + "</edge>";
    edges += "<edge id='r" + std::to_string(i) + "' from='" + b + "' to='" + a + "' numLanes='2'>" + param + "</edge>";
  }
  const std::string net = tt::netconvert(dir, nodes, edges);
  config::TrafficConfig cfg;
  cfg.warmup_s = 40.0;
  cfg.density = config::Density::High;
  CHECK(compareSources(net, cfg, 5) > 100);
}

TEST_CASE("incidents are the same through TraCI and embedded SUMO for a seed", "[traffic]") {
  const auto dir = tt::freshDir("traci-incidents");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 10.0;
  cfg.density = config::Density::High;
  cfg.incidents = 3;
  cfg.incident_window_s = 20.0;  // all three stand within the 60 s compared
  cfg.incident_min_s = 30.0;
  cfg.incident_max_s = 60.0;
  CHECK(compareSources(net, cfg, 4) > 100);
}

namespace {
// The pid of the running `sumo` whose command line mentions `text`, or 0 (libtraci starts SUMO
// detached from this process, so it is found by its arguments).
pid_t sumoRunning(const std::string& text) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline");
    const std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmd.rfind("sumo", 0) == 0 && cmd.find(text) != std::string::npos) return pid_t(std::stol(pid));
  }
  return 0;
}
}  // namespace

TEST_CASE("a TraCI SUMO killed mid-run gives one error naming the client and the step, no SIGPIPE", "[traffic]") {
  const auto dir = tt::freshDir("killed");
  config::TrafficConfig cfg;
  cfg.warmup_s = 5.0;
  auto src = traffic::sumo::startTraci(cfg, {tt::straightBridgeNet(dir), 1, {}});
  src->advance(1.0);
  const pid_t sumo = sumoRunning(dir.string());
  REQUIRE(sumo > 0);
  REQUIRE(kill(sumo, SIGKILL) == 0);
  try {
    for (int i = 0; i < 3; ++i) src->advance(1.0);  // the first write may still land in the socket buffer
    FAIL("no error");
  } catch (const core::Error& e) {
    const std::string msg = e.what();
    CHECK(msg.rfind("traffic: TraCI: SUMO step ", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
  }
}

TEST_CASE("sumo-gui with no display fails before sumo-gui starts, in one line", "[traffic]") {
  const auto dir = tt::freshDir("nogui");
  config::TrafficConfig cfg;
  cfg.gui = true;
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  CHECK_THROWS_WITH(traffic::sumo::startTraci(cfg, {tt::straightBridgeNet(dir), 1, {}}),
                    "traffic: --gui needs a display: DISPLAY is not set (run without --gui, or under xvfb-run)");
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}
