#pragma once
// The tables of results/ as Markdown, made from the sweeps' summary.json cells (every figure a
// per-episode mean with its 95 % interval, as summaryJson writes it): the paper's Table III
// (detectors), Tables IV and V (false cracks x cars) and the same over traffic density, policies by
// density, the congestion table (density x incidents x policy) and why real cracks were missed. The
// one place a results table is laid out: shm_cosim's tables.md rows are made here too.

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace shm::experiment {

/// The traffic densities of the tables, in their order, and the two detectors.
const std::vector<std::string>& reportDensities();
const std::vector<std::string>& reportDetectors();

/// Real cracks on the deck in Tables IV/V and the density tables.
inline constexpr int kTableCracks = 10;

/// Sweep cells (summary.json runs[] objects) by setting. A fixed-count cell (cars >= 0) is keyed by
/// density "cars", a live-traffic cell by its density, as the tables label them.
class ReportCells {
public:
  /// (density or "cars", cars, cracks, false cracks, detector, policy)
  using Key = std::tuple<std::string, int, int, int, std::string, std::string>;

  /// Throws core::Error("report", ...) when two cells share a setting (a sweep passed twice).
  explicit ReportCells(const std::vector<nlohmann::json>& runs);

  /// The cell of a setting, or nullptr.
  const nlohmann::json* find(const Key& key) const;
  /// Every cell with its key, in key order.
  const std::vector<std::pair<Key, nlohmann::json>>& all() const { return cells_; }

  static Key keyOf(const nlohmann::json& run);

private:
  std::vector<std::pair<Key, nlohmann::json>> cells_;
};

/// Tables IV/V in the paper's layout over false cracks x `axis` ("cars": 0 and 2, or "density": none
/// .. high) for one detector, 10 real cracks, the PPO policy; completion time also relative to the
/// reference cell (no false cracks, no cars or density none).
std::string schemeTable(const ReportCells& cells, const std::string& detector, const std::string& axis,
                        const std::string& title);

/// Every policy's figures by density and detector (10 cracks, no false cracks).
std::string policiesTable(const ReportCells& cells);

/// Table III: `evaluations` are shm_detect's --dataset lines, `bench` shm_bench's detector lines.
std::string detectorsTable(const std::vector<nlohmann::json>& evaluations, const std::vector<nlohmann::json>& bench);

/// The congestion sweeps' cells by setting (density, incidents) and policy. Settings are in table
/// order: the free-flow densities, then jam, each by incidents; a setting and policy given twice
/// keeps the later cell.
class CongestionCells {
public:
  using Setting = std::pair<std::string, int>;

  explicit CongestionCells(const std::vector<nlohmann::json>& runs);

  const std::vector<Setting>& settings() const { return settings_; }
  /// The cell of a setting and policy, or nullptr.
  const nlohmann::json* find(const Setting& setting, const std::string& policy) const;
  /// Every cell, settings in table order.
  std::vector<nlohmann::json> ordered() const;

private:
  std::vector<Setting> settings_;
  std::map<Setting, std::map<std::string, nlohmann::json>> cells_;
};

/// The policies of the congestion table, in its order.
const std::vector<std::string>& congestionPolicies();

/// The congestion table; "" without cells.
std::string congestionTable(const CongestionCells& cells);

/// The densities of the live-traffic cells (cars < 0) among `runs`, in config::Density order.
std::vector<std::string> liveDensities(const std::vector<nlohmann::json>& runs);

/// README.md's headline tables: every policy and detector of the table cells at the densest live
/// traffic (no false cracks, the tables' real cracks), then the congestion cells' completion times by
/// policy; "" without live-traffic cells.
std::string headlineTables(const std::vector<nlohmann::json>& runs, const ReportCells& cells,
                           const CongestionCells& congestion);

/// Why real cracks were missed in the Tables IV/V cells (fixed cars, PPO): the mean count per
/// reason per survey, which add up to the cracks not found; "" without such cells.
std::string missReasonsTable(const ReportCells& cells);

/// shm_cosim's tables.md: its header lines, then one row per cell with the cell's headline figures.
std::string tablesMarkdownHeader();
std::string tablesMarkdownRow(const nlohmann::json& run);

/// shm_cosim's paired table in tables.md (paired.hpp): its header, then one row per cell that holds
/// paired figures ("" for one that holds none): time over the reference (mean ratio with its 95 %
/// bootstrap interval, interquartile mean, share of episodes faster, whether the interval says
/// faster or slower), over the oracle and over the lower bound.
std::string pairedMarkdownHeader();
std::string pairedMarkdownRow(const nlohmann::json& run);

/// A number of a summary cell, NaN when the key is missing.
double figure(const nlohmann::json& run, const std::string& key);

/// The share of a cell's episodes cut at env.max_steps: an episode ends complete or truncated.
double truncatedShare(const nlohmann::json& run);

}  // namespace shm::experiment
