#pragma once
// shm_report's work: the tables and the claims of results/ from the runs scripts/make_results.sh
// made. Every statistic comes from the sweeps' summary.json (per-episode means with 95 % intervals);
// scripts/results_report.py only draws the figures and lays out results/README.md around what this
// writes.

#include "config/settings.hpp"
#include "deck/deck_model.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shm::experiment {

/// The deck the table cells flew: its extent and the survey grid on it.
struct ReportDeck {
  double length_m = 0.0;   ///< deck extent along its axis, m
  double breadth_m = 0.0;  ///< deck extent across it, m
  deck::Grid grid;         ///< the grid the env surveys (deck::surveyGrid of the settings)
};

struct ReportInputs {
  std::vector<nlohmann::json> cells;       ///< runs[] of the table sweeps (Tables IV/V, density, random cells)
  std::vector<nlohmann::json> congestion;  ///< runs[] of the congestion sweeps
  std::vector<nlohmann::json> detectors;   ///< shm_detect --dataset lines (Table III accuracy)
  std::vector<nlohmann::json> bench;       ///< shm_bench lines of the detector figures (Table III timing)
  config::Settings settings;               ///< the settings the sweeps ran with (their --config)
  std::optional<ReportDeck> deck;          ///< the table cells' deck; none: report.json states no deck
};

/// The net all table cells flew; core::Error("report", ...) naming both nets when two differ, or
/// when there are no cells.
std::string reportNet(const std::vector<nlohmann::json>& cells);

/// The deck and grid of `net` under `settings`, read as the env reads them (starts an embedded SUMO).
ReportDeck readReportDeck(const config::Settings& settings, const std::string& net);

/// report.json's "facts": what results/README.md states about the runs, from the cells and the
/// settings: the net and its deck, the densities of the tables in order with their SUMO flows,
/// the incident durations, the detectors, policies, fixed car counts, false crack counts, the
/// tables' real cracks, the master seeds and the episodes per policy.
nlohmann::json reportFacts(const ReportInputs& in);

/// The runs[] of `dir`/summary.json; core::Error("report", ...) naming the file if it is missing or
/// is not a shm_cosim summary.
std::vector<nlohmann::json> readSummaryRuns(const std::filesystem::path& dir);

/// The JSON objects of a JSON-lines file (other lines, e.g. a tool's notes, skipped);
/// core::Error("report", ...) naming the file and line when one does not parse.
std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& file);

/// Writes into `out` (replaced whole, as every --out): tables/*.md, one file per results table, and
/// report.json {"cells", "congestion", "claims", "facts"}: the cells the tables were made of
/// (congestion cells with their settings in table order), the claims' verdicts and reportFacts, for
/// the figures and the README.
void writeReport(const ReportInputs& in, const std::filesystem::path& out);

}  // namespace shm::experiment
