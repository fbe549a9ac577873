// shm_cosim: the main job. Parses the command line into config overrides and sweep axes, runs
// every sweep cell (inspection episodes, or with --duration traffic only) and writes the results
// into --out: summary.json, episodes.csv, tables.md, plots/*.png, a crack map per cell, optionally a video.
// `mpirun -np N shm_cosim <sweep>` deals the cells round-robin over the ranks; rank 0 gathers their
// results and writes the same files as one process does.

#include "core/error.hpp"
#include "core/progress.hpp"
#include "dist/communicator.hpp"
#include "experiment/failure.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/output_dir.hpp"
#include "experiment/plot.hpp"
#include "experiment/recorder.hpp"
#include "experiment/sweep.hpp"
#include "experiment/traffic_run.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>

using namespace shm;

namespace {

const char* kDefaultNet = SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml";


/// Folder name of a sweep cell inside --out: "density-high_cars-2_false-0_canny_lawnmower".
std::string cellName(const experiment::CellSpec& c) {
  const config::Settings& s = c.settings;
  std::string n = std::string("density-") + config::toString(s.traffic.density);
  if (s.traffic.fixed_count >= 0) n += "_cars-" + std::to_string(s.traffic.fixed_count);
  n += "_cracks-" + std::to_string(s.cracks.count) + "_false-" + std::to_string(s.cracks.false_count) + "_" +
       config::toString(s.detect.kind) + "_" + experiment::toString(c.policy);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  dist::Communicator comm(argc, argv);
  const bool root = comm.rank() == 0;
  return apps::guard("shm_cosim", [&] {
  auto mine = [&](size_t cell) { return int(cell % size_t(comm.size())) == comm.rank(); };
  CLI::App app{"shm_cosim: UAV bridge-deck inspection under live SUMO traffic (SHM-Traffic)"};
  app.set_version_flag("--version", "shm_cosim " SHM_VERSION);
  std::string net, density, cars, cracks, falseCracks, detector, policy = "lawnmower", model, configPath,
      bridgeEdges, record, out = "out";
  std::uint64_t seed = 0;
  int episodes = 1;
  double duration = 0.0;
  bool traci = false, gui = false, quiet = false;
  app.add_option("--net", net, "SUMO network (.net.xml); default: the shipped 800 m x 600 m bridge");
  app.add_option("--density", density, "traffic density none|low|medium|high, or a comma list to sweep");
  app.add_option("--cars", cars, "keep exactly N vehicles on the deck (paper: 2); a comma list sweeps");
  app.add_option("--cracks", cracks, "real cracks per episode (paper: 5 or 10); a comma list sweeps");
  app.add_option("--false-cracks", falseCracks, "false cracks per episode (paper: 0,1,2,5); a comma list sweeps");
  app.add_option("--detector", detector, "canny|cnn, or a comma list");
  app.add_option("--policy", policy, "random|lawnmower|ppo, or a comma list (default lawnmower)");
  app.add_option("--model", model, "PPO policy file for --policy ppo (default: the shipped policy)");
  app.add_option("--episodes", episodes, "episodes per sweep cell")->check(CLI::Range(1, 1000000));
  app.add_option("--seed", seed, "master seed (default: config seed)")->check(apps::kNonNegativeInteger);
  app.add_option("--config", configPath, "YAML config (default: built-in paper defaults, see configs/default.yaml)")
      ->check(apps::kNotADirectory);
  app.add_option("--bridge-edges", bridgeEdges, "comma list of the net's bridge edge ids");
  app.add_option("--out", out, "output directory (default: out)");
  app.add_option("--record", record, "write a video (.mp4) of the first episode of the first cell");
  app.add_option("--duration", duration, "traffic only: simulated seconds after warm-up, no inspection")
      ->check(apps::kPositiveSeconds);
  app.add_flag("--traci", traci, "run SUMO as a separate process over TraCI");
  app.add_flag("--gui", gui, "run sumo-gui over TraCI");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (auto code = apps::parse(app, argc, argv, "shm_cosim")) return *code;

  {
    std::vector<config::Override> base;
    if (app.count("--seed")) base.push_back({"seed", std::to_string(seed), "--seed"});
    if (!bridgeEdges.empty()) base.push_back({"traffic.bridge_edges", "[" + bridgeEdges + "]", "--bridge-edges"});
    if (traci || gui) base.push_back({"traffic.backend", "traci", gui ? "--gui" : "--traci"});
    if (gui) base.push_back({"traffic.gui", "true", "--gui"});

    std::vector<experiment::Axis> axes;
    auto axis = [&](const std::string& text, const std::string& key, const std::string& flag) {
      if (!app.count(flag)) return;
      axes.push_back({key, flag, experiment::splitList(text)});
      if (axes.back().values.empty()) throw core::Error(flag, "needs at least one value");
    };
    axis(density, "traffic.density", "--density");
    axis(cars, "traffic.fixed_count", "--cars");
    axis(cracks, "cracks.count", "--cracks");
    axis(falseCracks, "cracks.false_count", "--false-cracks");
    axis(detector, "detect.detector", "--detector");
    std::vector<experiment::PolicyKind> policies;
    for (const std::string& p : experiment::splitList(policy)) policies.push_back(experiment::parsePolicy(p));
    if (policies.empty()) throw core::Error("--policy", "needs at least one value");

    // Validate every cell before anything runs, so bad input fails fast and writes nothing.
    std::vector<config::Settings> settings;
    for (const auto& cell : experiment::expand(axes)) {
      std::vector<config::Override> o = base;
      o.insert(o.end(), cell.begin(), cell.end());
      settings.push_back(config::loadSettings(configPath, o));
    }
    if (net.empty()) net = settings.front().net.empty() ? kDefaultNet : settings.front().net;
    if (!std::filesystem::is_regular_file(net)) throw core::Error("--net", "cannot read '" + net + "'");
    if (!record.empty() && std::filesystem::path(record).extension() != ".mp4")
      throw core::Error("--record", "'" + record + "' must end in .mp4");

    // Every rank writes into rank 0's staging folder, which rank 0 alone commits or removes.
    std::string staging;
    std::optional<experiment::OutputDir> dir;
    try {
      if (root) staging = dir.emplace(out).staging().string();
    } catch (...) {
      staging = "!" + experiment::encodeFailure(std::current_exception());
    }
    comm.broadcast(staging);
    if (staging.starts_with("!")) experiment::rethrowFailure(staging.substr(1));
    if (!root) dir.emplace(experiment::OutputDir::join(out, staging));
    // This rank's cells as {"cell", "summary", "csv"}; a failure is kept so that every rank
    // still reaches the gather below instead of leaving the others waiting.
    nlohmann::json local = nlohmann::json::array();
    std::string error;
    size_t cells = settings.size();
    std::unique_ptr<experiment::Recorder> recorder;
    try {
      // The video is checked before anything runs; a video inside --out is staged with the rest.
      if (!record.empty() && root && duration <= 0) {
        namespace fs = std::filesystem;
        const fs::path rel = fs::weakly_canonical(fs::absolute(record)).lexically_relative(fs::weakly_canonical(fs::absolute(out)));
        const bool inside = !rel.empty() && *rel.begin() != "..";
        recorder = std::make_unique<experiment::Recorder>(inside ? dir->stage(rel.string()).string() : record);
      }
      if (duration > 0) {
        for (size_t i = 0; i < settings.size(); ++i)
          if (mine(i))
            local.push_back({{"cell", i},
                             {"summary", experiment::toJson(experiment::runTraffic(settings[i], net, duration, !quiet && root))}});
      } else {
        std::vector<experiment::CellSpec> specs;
        for (const auto& s : settings)
          for (auto p : policies) specs.push_back({s, net, p, model, episodes});
        cells = specs.size();
        size_t localCells = 0;
        for (size_t i = 0; i < specs.size(); ++i) localCells += mine(i);
        core::Progress progress("episodes", double(localCells * size_t(episodes)), quiet || !root);
        size_t done = 0;  // this rank's cells finished
        for (size_t i = 0; i < specs.size(); ++i) {
          if (!mine(i)) continue;
          const std::string name = cellName(specs[i]);
          env::FrameCallback onFrame;
          if (i == 0 && recorder) {
            onFrame = [&](const env::InspectionEnv& e) { recorder->frame(e); };
          }
          auto onEpisode = [&](int n, const env::EpisodeResult& e) {
            progress.update(double(done * size_t(episodes) + size_t(n)),
                            name + "  reward " + std::to_string(int(e.metrics.total_reward)));
          };
          // The crack map of each cell's first episode, as the UAV reports it to the base.
          auto onEnv = [&](const env::InspectionEnv& e, const env::EpisodeResult& r, int index) {
            if (index == 0) experiment::writeCrackMap(*dir, name + "/crack_map", e, r, specs[i].net);
          };
          const experiment::CellResult r = experiment::runCell(specs[i], onEpisode, onEnv, onFrame);
          local.push_back({{"cell", i},
                           {"summary", experiment::summaryJson(r)},
                           {"csv", experiment::episodesCsvRows(r)}});
          ++done;
        }
        progress.finish();
      }
    } catch (...) {
      error = experiment::encodeFailure(std::current_exception());
    }

    // Rank 0 puts the cells back in sweep order; the first failure (in rank order) fails every rank.
    const std::vector<std::string> parts = comm.gather(error.empty() ? local.dump() : "!" + error);
    std::vector<nlohmann::json> byCell(cells);
    for (const std::string& part : parts) {
      if (part.starts_with("!")) {
        if (error.empty()) error = part.substr(1);
        continue;
      }
      for (nlohmann::json& c : nlohmann::json::parse(part)) {
        const size_t cell = c["cell"].get<size_t>();
        byCell[cell] = std::move(c);
      }
    }
    comm.broadcast(error);
    if (!error.empty()) experiment::rethrowFailure(error);
    if (!root) return 0;  // its crack maps are in the staging folder, written before the gather

    nlohmann::json runs = nlohmann::json::array();
    std::string csv = experiment::episodesCsvHeader(), tables = experiment::tablesMarkdownHeader();
    for (const nlohmann::json& c : byCell) {
      runs.push_back(c["summary"]);
      if (c.contains("csv")) {
        csv += c["csv"].get<std::string>();
        tables += experiment::tablesMarkdownRow(c["summary"]);
      }
    }
    if (duration <= 0) {
      dir->writeText("episodes.csv", csv);
      dir->writeText("tables.md", tables);
      experiment::writePlots(*dir, runs);
      if (recorder) recorder->commit();
    }
    nlohmann::json summary = {{"tool", "shm_cosim " SHM_VERSION}, {"runs", runs}};
    dir->writeText("summary.json", summary.dump(2) + "\n");
    dir->commit();
    if (!quiet) std::fprintf(stderr, "wrote %s\n", dir->path().c_str());
    return 0;
  }
  }, root);
}
