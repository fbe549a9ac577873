#include <catch2/catch.hpp>

#include "config/settings.hpp"
#include "core/error.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using namespace shm::config;
using Catch::Matchers::Contains;

namespace {
std::string errorOf(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    parseSettings(yaml, "test.yaml", o);
  } catch (const shm::core::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("values are read over defaults", "[config]") {
  Settings s = parseSettings("seed: 42\ntraffic:\n  density: low\n  bridge_edges: [a, b]\n");
  CHECK(s.seed == 42);
  CHECK(s.traffic.density == Density::Low);
  CHECK(s.traffic.bridge_edges == std::vector<std::string>{"a", "b"});
  CHECK(s.cracks.count == 5);
}

TEST_CASE("an unknown key names the closest known key and the line", "[config]") {
  std::string e = errorOf("traffic:\n  densty: high\n");
  CHECK_THAT(e, Contains("test.yaml:2"));
  CHECK_THAT(e, Contains("unknown key 'traffic.densty'"));
  CHECK_THAT(e, Contains("did you mean 'traffic.density'"));
  CHECK_THAT(errorOf("sed: 3\n"), Contains("did you mean 'seed'"));
}

TEST_CASE("out-of-range and mistyped values name key, value and range", "[config]") {
  std::string e = errorOf("uav:\n  max_speed_mps: -3\n");
  CHECK_THAT(e, Contains("uav.max_speed_mps = -3 is out of range (0, 200]"));
  CHECK_THAT(e, Contains("test.yaml:2"));
  CHECK_THAT(errorOf("deck:\n  cell_size_m: fast\n"), Contains("deck.cell_size_m = 'fast' is not a number"));
  CHECK_THAT(errorOf("traffic:\n  occupancy_resolution_m: 0\n"), Contains("out of range (0, 10]"));
  CHECK_THAT(errorOf("traffic:\n  density: rush\n"), Contains("must be one of none, low, medium, high"));
  CHECK_THAT(errorOf("traffic: 3\n"), Contains("traffic must be a mapping"));
  CHECK_THAT(errorOf("env:\n  reward:\n    scale: 0\n"), Contains("env.reward.scale = 0 is out of range"));
}

TEST_CASE("a key given twice is refused naming both lines", "[config]") {
  const std::string msg = errorOf("seed: 1\ntraffic:\n  density: low\n  warmup_s: 10\n  density: high\n");
  CHECK_THAT(msg, Contains("test.yaml:5"));
  CHECK_THAT(msg, Contains("duplicate key 'traffic.density'"));
  CHECK_THAT(msg, Contains("line 3"));
  CHECK_THAT(errorOf("seed: 1\nseed: 2\n"), Contains("test.yaml:2: duplicate key 'seed'"));
  CHECK(errorOf("traffic:\n  max_speed_mps: 20\nuav:\n  max_speed_mps: 20\n").empty());  // one name, two sections
}

TEST_CASE("size limits are read and must be positive", "[config]") {
  const Settings s = parseSettings("limits:\n  max_raster_mb: 512\n  max_grid_cells: 100\n  max_image_mb: 1.5\n");
  CHECK(s.limits.max_raster_mb == 512.0);
  CHECK(s.limits.max_grid_cells == 100.0);
  CHECK(s.limits.max_image_mb == 1.5);
  CHECK_THAT(errorOf("limits:\n  max_raster_mb: 0\n"), Contains("limits.max_raster_mb"));
  CHECK_THAT(errorOf("limits:\n  max_grid_cells: 1e12\n"), Contains("limits.max_grid_cells"));
}

TEST_CASE("validate applies the load rules to settings built in code", "[config]") {
  auto errorOfCheck = [](const auto& section) {
    try {
      validate(section, "test");
    } catch (const shm::core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(errorOfCheck(Settings{}.env).empty());
  // Observation windows: odd and > 0, a pooled map of at least one block.
  EnvConfig e;
  e.obs_window = 4;
  CHECK(errorOfCheck(e) == "config: test: env.obs_window = 4 must be odd");
  e.obs_window = 0;
  CHECK_THAT(errorOfCheck(e), Contains("env.obs_window = 0 is out of range [1, 99]"));
  e = {};
  e.obs_coarse = 0;
  CHECK_THAT(errorOfCheck(e), Contains("env.obs_coarse"));
  e = {};
  e.cell_complete_fraction = 1.5;
  CHECK_THAT(errorOfCheck(e), Contains("env.cell_complete_fraction = 1.5 is out of range (0, 1]"));
  // Cameras: a field of view below 180 deg, a positive altitude.
  CameraConfig cam;
  cam.fov_deg = 180.0;
  CHECK_THAT(errorOfCheck(cam), Contains("camera.fov_deg = 180 is out of range [0, 180)"));
  UavConfig uav;
  uav.altitude_m = 0.0;
  CHECK_THAT(errorOfCheck(uav), Contains("uav.altitude_m"));
  uav = {};
  uav.scan_range_m = std::numeric_limits<double>::infinity();
  CHECK_THAT(errorOfCheck(uav), Contains("uav.scan_range_m = inf"));
  // Rules across keys hold as at load.
  CrackConfig c;
  c.min_length_m = 30.0;
  CHECK_THAT(errorOfCheck(c), Contains("cracks.min_length_m must not exceed cracks.max_length_m"));
  TrafficConfig t;
  t.backend = TrafficBackend::Fcd;
  CHECK_THAT(errorOfCheck(t), Contains("traffic.fcd_input must name a file"));
  t.fcd_input = "a.xml";
  CHECK(errorOfCheck(t).empty());
  // The same condition gives the same words from a file, apart from where it was found.
  CHECK_THAT(errorOf("env:\n  obs_window: 4\n"), Contains("env.obs_window = 4 must be odd"));
}

TEST_CASE("a YAML syntax error names the line", "[config]") {
  std::string e = errorOf("seed: 1\ntraffic:\n  density: [high\n");
  CHECK_THAT(e, Contains("YAML syntax error"));
  CHECK_THAT(e, Contains("test.yaml:"));
}

TEST_CASE("overrides apply over the file and errors name the flag", "[config]") {
  Settings s = parseSettings("traffic:\n  density: low\n", "test.yaml",
                             {{"traffic.density", "medium", "--density"}, {"cracks.count", "10", "--cracks"}});
  CHECK(s.traffic.density == Density::Medium);
  CHECK(s.cracks.count == 10);
  std::string e = errorOf("", {{"traffic.fixed_count", "-5", "--cars"}});
  CHECK_THAT(e, Contains("--cars: traffic.fixed_count = -5 is out of range"));
}

TEST_CASE("a missing config file is named", "[config]") {
  CHECK_THROWS_WITH(loadSettings("/nonexistent/x.yaml"), Contains("cannot read '/nonexistent/x.yaml'"));
}

TEST_CASE("a section another module owns is read by its rules, its errors named like config's own", "[config]") {
  double rate = 0.5;
  const std::vector<Section> extra = {{"extra", [&rate](SectionReader& r) { r.number("rate", rate, 0.0, 1.0, true); }}};
  parseSettings("extra:\n  rate: 0.25\n", "test.yaml", {}, extra);
  CHECK(rate == 0.25);
  auto errorWith = [&](const std::string& yaml, const std::vector<Override>& o = {}) {
    try {
      parseSettings(yaml, "test.yaml", o, extra);
    } catch (const shm::core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(errorWith("seed: 1\nextra:\n  rate: 2\n"), Contains("test.yaml:3: extra.rate = 2 is out of range (0, 1]"));
  CHECK_THAT(errorWith("", {{"extra.rate", "0", "--rate"}}), Contains("--rate: extra.rate = 0 is out of range"));
  CHECK_THAT(errorWith("extra:\n  rte: 1\n"), Contains("did you mean 'extra.rate'"));
  CHECK_THAT(errorOf("extra:\n  rate: 0.25\n"), Contains("unknown key 'extra'"));
}

TEST_CASE("rules across keys of a section name both keys", "[config]") {
  CHECK_THAT(errorOf("env:\n  obs_window: 4\n"), Contains("env.obs_window = 4 must be odd"));
  CHECK_THAT(errorOf("detect:\n  canny:\n    blackhat_px: 1\n"), Contains("detect.canny.blackhat_px = 1 is out of range [3, 101]"));
}

TEST_CASE("a file's keys become overrides laid over another file, each named by its line", "[config]") {
  const std::string top = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/shm_top_" +
                          std::to_string(::getpid()) + ".yaml";
  std::ofstream(top) << "net: x.net.xml\ntraffic:\n  bridge_edges: [a, b]\n  density: low\nuav:\n  altitude_m: 5.5\n";
  const std::vector<Override> o = fileOverrides(top);
  REQUIRE(o.size() == 4);
  CHECK(o[0].key == "net");
  CHECK(o[1].key == "traffic.bridge_edges");
  CHECK(o[1].flag == top + ":3");
  CHECK(o[3].key == "uav.altitude_m");
  CHECK(o[3].value == "5.5");
  const Settings s = parseSettings("seed: 4\ntraffic:\n  density: high\n  fixed_count: 2\n", "base.yaml", o);
  CHECK(s.net == "x.net.xml");
  CHECK(s.seed == 4);                                  // the base's own keys stay
  CHECK(s.traffic.fixed_count == 2);
  CHECK(s.traffic.density == Density::Low);           // the top file's win
  CHECK(s.traffic.bridge_edges == std::vector<std::string>{"a", "b"});
  CHECK(s.uav.altitude_m == 5.5);

  std::ofstream(top) << "uav:\n  altitude_m: -1\n";
  CHECK_THROWS_WITH(parseSettings("", "base.yaml", fileOverrides(top)), Contains(top + ":2: uav.altitude_m"));
  std::ofstream(top) << "uav:\n  altitude_m: 1\n  altitude_m: 2\n";
  CHECK_THROWS_WITH(fileOverrides(top), Contains("duplicate key 'uav.altitude_m'"));
  std::remove(top.c_str());
  CHECK_THROWS_WITH(fileOverrides(top), Contains("cannot read"));
}

TEST_CASE("an alias bomb is refused fast, naming the file", "[config]") {
  // Nine levels of nine aliases: 9^9 = 3.9e8 nodes once expanded, from a few hundred bytes.
  std::string yaml = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    yaml += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 9; ++j) yaml += std::string(j ? ", " : "") + "*a" + std::to_string(i - 1);
    yaml += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = errorOf(yaml);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
  CHECK_THAT(e, Contains("config: test.yaml: more than 100000 YAML nodes with its aliases expanded"));
  // A few aliases, as a config may use them, are fine.
  CHECK(parseSettings("uav:\n  max_speed_mps: &v 10\ncamera:\n  noise_sigma: *v\n").camera.noise_sigma == 10.0);
}

TEST_CASE("deep nesting names the file, the line and the depth", "[config]") {
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += std::string(size_t(2 * i), ' ') + "k" + std::to_string(i) + ":\n";
  CHECK_THAT(errorOf(deep), Contains("test.yaml:66: YAML nested more than 64 levels deep under 'k0.k1."));
  // Past the parser's own limit the parser stops: its depth is named, not a syntax error.
  const std::string e = errorOf(std::string(5000, '['));
  CHECK_THAT(e, Contains("test.yaml:1: YAML nested 500 levels deep, past the parser's limit"));
  CHECK_THAT(errorOf("", {{"seed", std::string(5000, '['), "--seed"}}), Contains("--seed: YAML nested 500 levels deep"));
}

TEST_CASE("a seed takes every 64-bit value, and one past it names the range", "[config]") {
  CHECK(parseSettings("seed: 18446744073709551615\n").seed == 18446744073709551615ULL);
  CHECK_THAT(errorOf("seed: 18446744073709551616\n"),
             Contains("seed = 18446744073709551616 is out of range [0, 18446744073709551615]"));
  CHECK_THAT(errorOf("seed: -1\n"), Contains("seed = '-1' is not a non-negative integer"));
}

TEST_CASE("a huge value or key is quoted cut, with its size and key", "[config]") {
  const std::string big(3'000'000, 'x');
  const std::string e = errorOf("traffic:\n  density: " + big + "\n");
  CHECK_THAT(e, Contains("test.yaml:2: traffic.density = '" + std::string(200, 'x') + "...' (3000000 bytes) must be one of"));
  CHECK(e.size() < 500);
  const std::string k = errorOf("traffic:\n  " + std::string(1000, 'x') + ": 1\n");
  CHECK_THAT(k, Contains("unknown key 'traffic." + std::string(192, 'x') + "...' (1008 bytes)"));
  CHECK(k.size() < 800);
  // Past 1024 characters YAML reads no key at all: the syntax error names the length.
  CHECK_THAT(errorOf("traffic:\n  " + big + ": 1\n"),
             Contains("test.yaml:2: YAML syntax error: illegal map value (the key there is 3000000 bytes; a YAML key ends at 1024)"));
}

TEST_CASE("a config that is a FIFO or a device is refused without reading it", "[config]") {
  const std::string fifo = "/tmp/shm_config_fifo.yaml";
  std::remove(fifo.c_str());
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(loadSettings(fifo), Contains("config: cannot read '" + fifo + "': a FIFO (named pipe), not a regular file"));
  std::remove(fifo.c_str());
  CHECK_THROWS_WITH(loadSettings("/dev/zero"), Contains("a character device, not a regular file"));
  CHECK_THROWS_WITH(fileOverrides("/dev/urandom"), Contains("a character device, not a regular file"));
}

TEST_CASE("traffic.run_ahead is auto, on or off, never on with SUMO in the loop", "[config]") {
  CHECK(parseSettings("").traffic.run_ahead == RunAheadMode::Auto);
  CHECK(parseSettings("").traffic.run_ahead_steps == 32);
  const Settings s = parseSettings("traffic:\n  run_ahead: off\n  run_ahead_steps: 8\n");
  CHECK(s.traffic.run_ahead == RunAheadMode::Off);
  CHECK(s.traffic.run_ahead_steps == 8);
  CHECK_THAT(errorOf("traffic:\n  run_ahead: yes\n"), Contains("traffic.run_ahead = 'yes' must be one of auto, on, off"));
  CHECK_THAT(errorOf("traffic:\n  run_ahead_steps: 0\n"), Contains("traffic.run_ahead_steps = 0 is out of range [1, 100000]"));
  CHECK_THAT(errorOf("traffic:\n  backend: traci\n  gui: true\n  run_ahead: on\n"), Contains("not with gui"));
  CHECK_THAT(errorOf("traffic:\n  fcd_output: x.xml\n  run_ahead: on\n"), Contains("not with fcd_output"));
  CHECK(parseSettings("traffic:\n  backend: traci\n  gui: true\n").traffic.run_ahead == RunAheadMode::Auto);
}

TEST_CASE("the second look's keys are read and range-checked, the bands below their thresholds", "[config]") {
  const Settings d = parseSettings("");
  CHECK(d.closeup.method == CloseUpMethod::Zoom);
  CHECK(secondLook(d.detect));  // on by default
  const Settings s = parseSettings(
      "closeup:\n  method: descend\n  zoom: 4\n  vertical_speed_mps: 5\n  max_per_frame: 3\n"
      "detect:\n  detector: cnn\n  cnn:\n    doubt_band: 0\n  canny:\n    doubt_band: 0.2\n");
  CHECK(s.closeup.method == CloseUpMethod::Descend);
  CHECK(s.closeup.zoom == 4.0);
  CHECK(s.closeup.vertical_speed_mps == 5.0);
  CHECK(s.closeup.max_per_frame == 3);
  CHECK(doubtBand(s.detect) == 0.0);  // the CNN's band, empty
  CHECK_FALSE(secondLook(s.detect));
  CHECK(s.detect.canny.doubt_band == 0.2);
  CHECK_THAT(errorOf("closeup:\n  zoom: 1\n"), Contains("closeup.zoom = 1 is out of range (1, 50]"));
  CHECK_THAT(errorOf("closeup:\n  method: fly\n"), Contains("must be one of zoom, descend"));
  CHECK_THAT(errorOf("closeup:\n  zoom_rate_per_s: 0\n"), Contains("closeup.zoom_rate_per_s = 0 is out of range"));
  CHECK_THAT(errorOf("detect:\n  cnn:\n    doubt_band: 0.95\n"), Contains("detect.cnn.doubt_band = 0.95 is out of range [0, 0.9]"));
  CHECK_THAT(errorOf("detect:\n  canny:\n    doubt_band: -0.1\n"), Contains("detect.canny.doubt_band = -0.1 is out of range"));
  CHECK_THAT(errorOf("detect:\n  canny:\n    doubt_edge_scale: 0\n"), Contains("detect.canny.doubt_edge_scale = 0 is out of range (0, 1]"));
  CloseUpConfig bad;
  bad.settle_s = -1;
  CHECK_THROWS_WITH(validate(bad), Contains("closeup.settle_s = -1"));
}
