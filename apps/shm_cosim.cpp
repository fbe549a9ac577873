// shm_cosim: the main job. Parses the command line into config overrides and sweep axes and hands
// them to experiment::runSweep, which runs every sweep cell (inspection episodes, or with --duration
// traffic only) and writes the results into --out: summary.json, episodes.csv, tables.md,
// plots/*.png, a crack map per cell, optionally a video. `mpirun -np N shm_cosim <sweep>` deals the
// cells round-robin over the ranks; rank 0 gathers their results and writes the same files as one
// process does.

#include "core/error.hpp"
#include "dist/communicator.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/run_sweep.hpp"
#include "experiment/sweep.hpp"
#include "rl/seeds.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

using namespace shm;

int main(int argc, char** argv) {
  dist::Communicator comm(argc, argv);
  const bool root = comm.rank() == 0;
  return apps::guard("shm_cosim", [&] {
    CLI::App app{"shm_cosim: UAV bridge-deck inspection under live SUMO traffic (SHM-Traffic)"};
    app.set_version_flag("--version", "shm_cosim " SHM_VERSION);
    std::map<std::string, std::string> swept;  // flag -> its value list, for the run spec's settings
    std::string net, policy = "ppo", configPath, bridgeEdges, out = "out", split, reference = "lawnmower";
    std::uint64_t seed = 0;
    experiment::SweepPlan plan;
    bool traci = false, gui = false, quiet = false;
    app.add_option("--net", net, "SUMO network (.net.xml); default: the shipped bridge, " + experiment::shippedNet());
    for (const experiment::RunSetting& f : experiment::runSettings())
      app.add_option(f.flag, swept[f.flag], experiment::helpText(f) + "; a comma list sweeps");
    app.add_option("--policy", policy, experiment::policyNames("|") + ", or a comma list (default ppo: the shipped policy)");
    app.add_option("--reference", reference,
                   "the policy the others are paired against, episode by episode (default lawnmower; it must be "
                   "among --policy, or with the default, the paired figures are left out)");
    app.add_option("--model", plan.model, "PPO policy file for --policy ppo (default: the shipped policy)");
    app.add_option("--episodes", plan.episodes, "episodes per sweep cell")->check(CLI::Range(1, 1000000));
    app.add_option("--seed", seed, "master seed (default: config seed, or --split's first seed)")
        ->check(apps::kNonNegativeInteger);
    app.add_option("--split", split,
                   "training|validation|test: the master seed range (src/rl/seeds.hpp, docs/evaluation.md); "
                   "--seed must lie in it, and defaults to its first seed");
    app.add_option("--config", configPath, "YAML config (default: built-in paper defaults, see configs/default.yaml)")
        ->check(apps::kNotADirectory);
    app.add_option("--bridge-edges", bridgeEdges, "comma list of the net's bridge edge ids");
    app.add_option("--out", out, "output directory (default: out)");
    app.add_option("--record", plan.record, "write a video (.mp4) of the first episode of the first cell");
    app.add_option("--duration", plan.duration_s, "traffic only: simulated seconds after warm-up, no inspection")
        ->check(apps::kPositiveSeconds);
    app.add_flag("--traci", traci, "run SUMO as a separate process over TraCI");
    app.add_flag("--gui", gui, "run sumo-gui over TraCI");
    app.add_flag("--quiet", quiet, "no progress lines");
    if (auto code = apps::parse(app, argc, argv, "shm_cosim")) return *code;

    if (app.count("--split")) {
      const rl::SeedRange* range = rl::seedRange(split);
      if (!range) throw core::Error("--split", "'" + split + "' must be one of training, validation, test");
      const std::string span = std::to_string(range->first) + "-" + std::to_string(range->last);
      if (app.count("--seed") && !range->contains(seed))
        throw core::Error("--seed", std::to_string(seed) + " lies outside the " + split + " seeds " + span);
      if (!app.count("--seed")) seed = range->first;
    }
    const bool seeded = app.count("--seed") || app.count("--split");
    const std::vector<config::Override> base = apps::runOverrides(seeded ? std::to_string(seed) : "", bridgeEdges, traci, gui);
    std::vector<experiment::Axis> axes;
    for (const experiment::RunSetting& f : experiment::runSettings()) {
      if (!app.count(f.flag)) continue;
      axes.push_back({f.key, f.flag, experiment::splitList(swept[f.flag])});
      if (axes.back().values.empty()) throw core::Error(f.flag, "needs at least one value");
    }
    for (const std::string& p : experiment::splitList(policy)) plan.policies.push_back(experiment::parsePolicy(p));
    if (plan.policies.empty()) throw core::Error("--policy", "needs at least one value");
    try {
      plan.reference = experiment::parsePolicy(reference);
    } catch (const core::Error& e) {
      throw core::Error("--reference", std::string(e.what()).substr(e.where().size() + 2));
    }
    if (app.count("--reference") &&
        std::find(plan.policies.begin(), plan.policies.end(), plan.reference) == plan.policies.end())
      throw core::Error("--reference", "'" + reference + "' is not among --policy " + policy + ": fly it too");

    // Validate every cell before anything runs, so bad input fails fast and writes nothing.
    for (const auto& cell : experiment::expand(axes)) {
      std::vector<config::Override> o = base;
      o.insert(o.end(), cell.begin(), cell.end());
      plan.settings.push_back(experiment::loadSettings(configPath, o));
    }
    plan.net = experiment::resolveNet(net, plan.settings.front(), "--net");
    if (!plan.record.empty() && std::filesystem::path(plan.record).extension() != ".mp4")
      throw core::Error("--record", "'" + plan.record + "' must end in .mp4");
    plan.progress = !quiet;
    if (!app.count("--policy") && plan.model.empty() && !quiet && root)
      std::fprintf(stderr, "shm_cosim: flying the shipped PPO policy %s (--policy lawnmower flies the planned serpentine survey)\n",
                   experiment::shippedPolicy().c_str());

    experiment::runSweep(plan, comm, out);
    if (!quiet && root) std::fprintf(stderr, "wrote %s\n", out.c_str());
    return 0;
  }, root);
}
