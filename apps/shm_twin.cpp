// shm_twin: the bridge's digital twin in one GeoPackage file (src/twin, docs/twin.md).
//   campaign TWIN.gpkg --surveys K --interval-days D --out DIR [survey flags of shm_cosim]
//            flies K surveys of one deck over its life (cracks growing between them), ingests each
//            and scores the twin against the kept ground truth (DIR/tracking.json);
//   ingest   TWIN.gpkg RUN_DIR [--date YYYY-MM-DD]   adds a finished one-cell shm_cosim run;
//   report   TWIN.gpkg --out DIR                     writes the change report.

#include "core/error.hpp"
#include "dist/communicator.hpp"
#include "core/number_text.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/twin_campaign.hpp"
#include "experiment/twin_report.hpp"
#include "twin/run_folder.hpp"
#include "twin/store.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <map>

using namespace shm;

namespace {

std::string today() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return twin::dateOf(int(std::chrono::duration_cast<std::chrono::hours>(now).count() / 24));
}

}  // namespace

int main(int argc, char** argv) {
  dist::Communicator comm(argc, argv);
  return apps::guard("shm_twin", [&] {
    CLI::App app{"shm_twin: the bridge's digital twin (crack tracking over surveys) in one GeoPackage"};
    app.set_version_flag("--version", "shm_twin " SHM_VERSION);
    app.require_subcommand(1);
    app.fallthrough();  // --quiet after the subcommand too
    bool quiet = false;
    app.add_flag("--quiet", quiet, "no progress lines");

    CLI::App* campaign = app.add_subcommand("campaign", "fly K surveys of one deck over its life, ingest and score them");
    std::string twinPath, out, net, policy = "lawnmower", model, configPath, bridgeEdges, start = "2026-01-05";
    std::map<std::string, std::string> values;
    std::uint64_t seed = 0;
    experiment::CampaignPlan plan;
    campaign->add_option("twin", twinPath, "twin file (.gpkg); created if missing")->required();
    campaign->add_option("--surveys", plan.surveys, "surveys in the campaign")->required()->check(CLI::Range(1, 1000));
    campaign->add_option("--interval-days", plan.interval_days, "days between surveys")->required()->check(CLI::Range(1, 36525));
    campaign->add_option("--out", out, "output directory (survey runs, tracking.json, truth.json)")->required();
    campaign->add_option("--start", start, "date of the first survey, YYYY-MM-DD (default 2026-01-05)");
    campaign->add_option("--net", net, "SUMO network (.net.xml); default: the shipped bridge, " + experiment::shippedNet());
    for (const experiment::RunSetting& f : experiment::runSettings())
      campaign->add_option(f.flag, values[f.flag], experiment::helpText(f));
    campaign->add_option("--policy", policy, experiment::policyNames("|") + " (default lawnmower)");
    campaign->add_option("--model", model, "PPO policy file for --policy ppo (default: the shipped policy)");
    campaign->add_option("--seed", seed, "master seed of the campaign (default: config seed)")->check(apps::kNonNegativeInteger);
    campaign->add_option("--config", configPath, "YAML config (default: built-in paper defaults)")->check(apps::kNotADirectory);
    campaign->add_option("--bridge-edges", bridgeEdges, "comma list of the net's bridge edge ids");
    // Growth flags set config keys of the twin section (configs/default.yaml), checked by its rules.
    const twin::GrowthLaw law;
    const std::vector<std::array<std::string, 3>> growthFlags = {
        {"--width-rate", "twin.width_rate_per_year",
         "median width growth rate of a crack, 1/year (default " + core::significant(law.width_rate_per_year, 3) + ")"},
        {"--length-rate", "twin.length_rate_per_year",
         "median length growth rate, 1/year (default " + core::significant(law.length_rate_per_year, 3) + ")"},
        {"--new-cracks-per-year", "twin.new_cracks_per_year",
         "new cracks on the deck per year (default " + core::significant(law.new_cracks_per_year, 3) + ")"}};
    for (const auto& [flag, key, help] : growthFlags) campaign->add_option(flag, values[flag], help);

    CLI::App* ingest = app.add_subcommand("ingest", "add a finished survey run (a one-cell shm_cosim --out folder)");
    std::string runDir, date;
    ingest->add_option("twin", twinPath, "twin file (.gpkg); created if missing")->required();
    ingest->add_option("run", runDir, "the run's --out folder")->required();
    ingest->add_option("--date", date, "date the survey was flown, YYYY-MM-DD (default: today, UTC)");
    std::string ingestConfig;
    ingest->add_option("--config", ingestConfig, "YAML config whose twin section sets the tracking (default: built-in)")
        ->check(apps::kNotADirectory);

    CLI::App* report = app.add_subcommand("report", "write the change report of the last survey");
    report->add_option("twin", twinPath, "twin file (.gpkg)")->required();
    report->add_option("--out", out, "output directory")->required();

    if (auto code = apps::parse(app, argc, argv, "shm_twin")) return *code;

    if (*campaign) {
      if (comm.size() > 1) throw core::Error("campaign", "runs on one process: its surveys follow one another");
      std::vector<config::Override> o = apps::runOverrides(campaign->count("--seed") ? std::to_string(seed) : "", bridgeEdges,
                                                           false, false);
      for (const experiment::RunSetting& f : experiment::runSettings()) {
        if (!campaign->count(f.flag)) continue;
        if (values[f.flag].find(',') != std::string::npos)
          throw core::Error(f.flag, "'" + values[f.flag] + "': a campaign flies one setting, not a list");
        o.push_back({f.key, values[f.flag], f.flag});
      }
      for (const auto& [flag, key, help] : growthFlags)
        if (campaign->count(flag)) o.push_back({key, values[flag], flag});
      plan.settings = experiment::loadSettings(configPath, o);
      plan.net = experiment::resolveNet(net, plan.settings, "--net");
      plan.policy = experiment::parsePolicy(policy);
      plan.model = model;
      plan.start_date = start;
      plan.progress = !quiet;
      experiment::runCampaign(plan, comm, twinPath, out);
      if (!quiet) std::fprintf(stderr, "wrote %s and %s\n", twinPath.c_str(), out.c_str());
      return 0;
    }
    if (*ingest) {
      const std::string when = date.empty() ? today() : date;
      twin::dayNumber(when, "--date");
      const twin::RunFolder run = twin::readRunFolder(runDir);
      const twin::IngestResult r = twin::ingest(twinPath, run, when, experiment::loadSettings(ingestConfig).twin_tracker);
      if (r.added)
        std::printf("ingested %s into %s as survey %d on %s: %zu detections, %d new cracks\n", runDir.c_str(),
                    twinPath.c_str(), r.survey_id + 1, when.c_str(), run.detections.size(), r.new_cracks);
      else
        std::printf("%s is in %s already (survey %d): nothing to do\n", runDir.c_str(), twinPath.c_str(), r.survey_id + 1);
      return 0;
    }
    experiment::writeTwinReport(twinPath, out);
    if (!quiet) std::fprintf(stderr, "wrote %s\n", out.c_str());
    return 0;
  }, comm.rank() == 0);
}
