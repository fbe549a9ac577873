// shm_report: the tables and the claims of results/ from the runs of scripts/make_results.sh.
//   --cells DIR...       shm_cosim --out folders of the table sweeps (Tables IV/V, density, random)
//   --congestion DIR...  shm_cosim --out folders of the congestion sweeps
//   --detectors FILE     shm_detect --dataset lines (Table III accuracy)
//   --bench FILE         shm_bench lines of the detector figures (Table III timing)
//   --config PATH        the YAML config the sweeps ran with (its densities' flows, incidents, deck grid)
//   --out DIR            tables/*.md and report.json (cells, congestion cells, claims with verdicts, the
//                        headline tables and the facts of the runs)

#include "experiment/results_report.hpp"
#include "experiment/settings.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

using namespace shm;

int main(int argc, char** argv) {
  CLI::App app{"shm_report: the results tables (paper Tables III-V, density, policies, congestion, miss reasons) and "
               "the paper's claims checked against them, from shm_cosim summaries"};
  app.set_version_flag("--version", "shm_report " SHM_VERSION);
  std::vector<std::string> cells, congestion;
  std::string detectors, bench, configPath, out;
  app.add_option("--cells", cells, "shm_cosim --out folders of the table sweeps")->required()->check(CLI::ExistingDirectory);
  app.add_option("--congestion", congestion, "shm_cosim --out folders of the congestion sweeps")->check(CLI::ExistingDirectory);
  app.add_option("--detectors", detectors, "shm_detect --dataset output (JSON lines)")->check(CLI::ExistingFile);
  app.add_option("--bench", bench, "shm_bench output of the detector figures (JSON lines)")->check(CLI::ExistingFile);
  app.add_option("--config", configPath, "YAML config the sweeps ran with (default: built-in paper defaults)");
  app.add_option("--out", out, "folder for tables/ and report.json (replaced whole)")->required();
  if (auto code = apps::parse(app, argc, argv, "shm_report")) return *code;

  return apps::guard("shm_report", [&] {
    experiment::ReportInputs in;
    for (const std::string& d : cells)
      for (auto& run : experiment::readSummaryRuns(d)) in.cells.push_back(std::move(run));
    for (const std::string& d : congestion)
      for (auto& run : experiment::readSummaryRuns(d)) in.congestion.push_back(std::move(run));
    if (!detectors.empty()) in.detectors = experiment::readJsonLines(detectors);
    if (!bench.empty()) in.bench = experiment::readJsonLines(bench);
    in.settings = experiment::loadSettings(configPath);
    in.deck = experiment::readReportDeck(in.settings, experiment::reportNet(in.cells));
    experiment::writeReport(in, out);
    return 0;
  });
}
