// shm_cosim: the main job. Parses the command line into config overrides and sweep axes,
// runs every sweep cell and writes summary.json into --out.

#include "core/error.hpp"
#include "experiment/output_dir.hpp"
#include "experiment/sweep.hpp"
#include "experiment/traffic_run.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace shm;

namespace {

const char* kDefaultNet = SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml";

int fail(const std::string& msg) {
  std::fprintf(stderr, "shm_cosim: %s\n", msg.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shm_cosim: UAV bridge-deck inspection under live SUMO traffic (SHM-Traffic)"};
  app.set_version_flag("--version", "shm_cosim " SHM_VERSION);
  std::string net, density, cars, configPath, bridgeEdges, out = "out";
  std::uint64_t seed = 0;
  double duration = 300.0;
  bool traci = false, gui = false, quiet = false;
  app.add_option("--net", net, "SUMO network (.net.xml); default: the shipped 800 m x 600 m bridge");
  app.add_option("--density", density, "traffic density none|low|medium|high, or a comma list to sweep");
  app.add_option("--cars", cars, "keep exactly N vehicles on the deck (paper: 2); a comma list sweeps");
  app.add_option("--seed", seed, "master seed (default: config seed)");
  app.add_option("--config", configPath, "YAML config (default: built-in paper defaults, see configs/default.yaml)");
  app.add_option("--bridge-edges", bridgeEdges, "comma list of the net's bridge edge ids");
  app.add_option("--duration", duration, "simulated seconds of traffic after warm-up")
      ->check([](const std::string& v) {
        char* end = nullptr;
        const double d = std::strtod(v.c_str(), &end);
        return (*end == '\0' && d > 0) ? std::string() : "'" + v + "' must be a positive number of seconds";
      });
  app.add_option("--out", out, "output directory (summary.json)");
  app.add_flag("--traci", traci, "run SUMO as a separate process over TraCI");
  app.add_flag("--gui", gui, "run sumo-gui over TraCI");
  app.add_flag("--quiet", quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }

  try {
    std::vector<config::Override> base;
    if (app.count("--seed")) base.push_back({"seed", std::to_string(seed), "--seed"});
    if (!bridgeEdges.empty()) base.push_back({"traffic.bridge_edges", "[" + bridgeEdges + "]", "--bridge-edges"});
    if (traci || gui) base.push_back({"traffic.backend", "traci", gui ? "--gui" : "--traci"});
    if (gui) base.push_back({"traffic.gui", "true", "--gui"});

    std::vector<experiment::Axis> axes;
    if (!density.empty()) axes.push_back({"traffic.density", "--density", experiment::splitList(density)});
    if (!cars.empty()) axes.push_back({"traffic.fixed_count", "--cars", experiment::splitList(cars)});
    for (const auto& a : axes)
      if (a.values.empty()) return fail(a.flag + ": needs at least one value");

    // Validate every cell's settings before anything runs, so bad input fails fast.
    std::vector<config::Settings> cells;
    for (const auto& cell : experiment::expand(axes)) {
      std::vector<config::Override> o = base;
      o.insert(o.end(), cell.begin(), cell.end());
      cells.push_back(config::loadSettings(configPath, o));
    }
    if (net.empty()) net = cells.front().net.empty() ? kDefaultNet : cells.front().net;
    if (!std::filesystem::is_regular_file(net)) return fail("--net: cannot read '" + net + "'");

    experiment::OutputDir dir(out);
    nlohmann::json runs = nlohmann::json::array();
    for (size_t i = 0; i < cells.size(); ++i) {
      if (cells.size() > 1 && !quiet)
        std::fprintf(stderr, "run %zu/%zu: density %s, cars %d\n", i + 1, cells.size(),
                     config::toString(cells[i].traffic.density), cells[i].traffic.fixed_count);
      runs.push_back(experiment::toJson(experiment::runTraffic(cells[i], net, duration, !quiet)));
    }
    nlohmann::json summary = {{"tool", "shm_cosim " SHM_VERSION}, {"runs", runs}};
    dir.writeText("summary.json", summary.dump(2) + "\n");
    dir.commit();
    if (!quiet) std::fprintf(stderr, "wrote %s\n", (dir.path() / "summary.json").c_str());
    return 0;
  } catch (const core::Error& e) {
    return fail(e.what());
  }
}
