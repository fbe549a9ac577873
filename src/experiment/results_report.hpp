#pragma once
// shm_report's work: the tables and the claims of results/ from the runs scripts/make_results.sh
// made. Every statistic comes from the sweeps' summary.json (per-episode means with 95 % intervals);
// scripts/results_report.py only draws the figures and lays out results/README.md around what this
// writes.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace shm::experiment {

struct ReportInputs {
  std::vector<nlohmann::json> cells;       ///< runs[] of the table sweeps (Tables IV/V, density, random cells)
  std::vector<nlohmann::json> congestion;  ///< runs[] of the congestion sweeps
  std::vector<nlohmann::json> detectors;   ///< shm_detect --dataset lines (Table III accuracy)
  std::vector<nlohmann::json> bench;       ///< shm_bench lines of the detector figures (Table III timing)
};

/// The runs[] of `dir`/summary.json; core::Error("report", ...) naming the file if it is missing or
/// is not a shm_cosim summary.
std::vector<nlohmann::json> readSummaryRuns(const std::filesystem::path& dir);

/// The JSON objects of a JSON-lines file (other lines, e.g. a tool's notes, skipped);
/// core::Error("report", ...) naming the file and line when one does not parse.
std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& file);

/// Writes into `out` (replaced whole, as every --out): tables/*.md, one file per results table, and
/// report.json {"cells", "congestion", "claims"}: the cells the tables were made of (congestion cells
/// with their settings in table order) and the claims' verdicts, for the figures and the README.
void writeReport(const ReportInputs& in, const std::filesystem::path& out);

}  // namespace shm::experiment
