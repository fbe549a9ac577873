#include "experiment/results_report.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "experiment/claims.hpp"
#include "experiment/inspection_run.hpp"
#include "core/output_dir.hpp"
#include "experiment/report.hpp"
#include "traffic/traffic.hpp"

#include <algorithm>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace shm::experiment {

std::vector<nlohmann::json> readSummaryRuns(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw core::Error("report", "cannot read " + file.string() + ": give a folder a shm_cosim run wrote (--out)");
  const nlohmann::json j = nlohmann::json::parse(core::readInputFile(file.string(), "report", core::kMaxResultBytes), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("runs") || !j["runs"].is_array())
    throw core::Error("report", file.string() + " is not a shm_cosim summary (an object with a \"runs\" array)");
  std::vector<nlohmann::json> runs = j["runs"].get<std::vector<nlohmann::json>>();
  for (std::size_t i = 0; i < runs.size(); ++i) checkSummary(runs[i], file.string() + ": runs[" + std::to_string(i) + "]");
  return runs;
}

std::vector<nlohmann::json> readJsonLines(const fs::path& file) {
  std::istringstream in(core::readInputFile(file.string(), "report", core::kMaxResultBytes));
  std::vector<nlohmann::json> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] != '{') continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) throw core::Error("report", file.string() + ":" + std::to_string(n) + ": not a JSON object");
    out.push_back(std::move(j));
  }
  return out;
}

std::string reportNet(const std::vector<nlohmann::json>& cells) {
  if (cells.empty()) throw core::Error("report", "no table cells: give the table sweeps' folders (--cells)");
  const std::string net = cells.front().value("net", "");
  for (const nlohmann::json& c : cells)
    if (c.value("net", "") != net)
      throw core::Error("report", "the table cells flew two nets, " + net + " and " + c.value("net", "") +
                                      ": the tables describe one bridge");
  return net;
}

ReportDeck readReportDeck(const config::Settings& settings, const std::string& net) {
  const core::BridgeGeometry geometry = traffic::readDeck(settings.traffic, net);
  return {geometry.length, geometry.breadth,
          deck::surveyGrid(geometry, settings.deck, settings.uav, settings.camera, settings.limits)};
}

nlohmann::json reportFacts(const ReportInputs& in) {
  using nlohmann::json;
  const config::TrafficConfig& t = in.settings.traffic;
  // Every value a key takes over `runs`, sorted.
  auto values = [](const std::vector<json>& runs, const char* key, auto&& keep) {
    std::set<json> out;
    for (const json& r : runs)
      if (keep(r)) out.insert(r.at(key));
    return json(std::vector<json>(out.begin(), out.end()));
  };
  auto all = [](const json&) { return true; };
  std::vector<json> every = in.cells;
  every.insert(every.end(), in.congestion.begin(), in.congestion.end());
  json flows = json::object();
  for (const std::string& name : liveDensities(every))
    for (std::size_t d = 0; d < t.flow_per_lane_vph.size(); ++d)
      if (name == config::toString(config::Density(d))) flows[name] = t.flow_per_lane_vph[d];
  json episodes = json::object();
  for (const json& policy : values(in.cells, "policy", all))
    episodes[policy.get<std::string>()] =
        values(in.cells, "episodes", [&](const json& r) { return r.at("policy") == policy; });
  json facts = {{"net", reportNet(in.cells)},
                {"densities", liveDensities(in.cells)},
                {"flow_per_lane_vph", flows},
                {"incident_duration_s", {{"min", t.incident_min_s}, {"max", t.incident_max_s}}},
                {"detectors", values(in.cells, "detector", all)},
                {"policies", values(in.cells, "policy", all)},
                {"fixed_cars", values(in.cells, "cars", [](const json& r) { return r.at("cars").get<int>() >= 0; })},
                {"false_cracks", values(in.cells, "false_cracks", all)},
                {"table_cracks", kTableCracks},
                {"seeds", values(every, "seed", all)},
                {"episodes", episodes}};
  if (in.deck)
    facts["deck"] = {{"length_m", in.deck->length_m}, {"breadth_m", in.deck->breadth_m},
                     {"cell_m", in.deck->grid.cell_m}, {"cols", in.deck->grid.cols}, {"rows", in.deck->grid.rows}};
  return facts;
}

void writeReport(const ReportInputs& in, const fs::path& out) {
  const ReportCells cells(in.cells);
  core::OutputDir dir(out, "shm_report");
  dir.writeText("tables/table3_detectors.md", detectorsTable(in.detectors, in.bench));
  for (const std::string& d : reportDetectors()) {
    const std::string name = d == "cnn" ? "CNN" : "Canny";
    dir.writeText(std::string("tables/") + (d == "cnn" ? "table5" : "table4") + "_" + d + "_false_cracks_x_cars.md",
                  schemeTable(cells, d, "cars", std::string("Table ") + (d == "cnn" ? "V" : "IV") + ": " + name +
                                                     ", 10 cracks, PPO policy"));
    dir.writeText("tables/density_" + d + "_false_cracks_x_density.md",
                  schemeTable(cells, d, "density", name + ", 10 cracks, PPO policy, live traffic"));
  }
  dir.writeText("tables/policies_by_density.md", policiesTable(cells));
  dir.writeText("tables/miss_reasons.md", missReasonsTable(cells));
  const CongestionCells congestion(in.congestion);
  const std::string congestionMd = congestionTable(congestion);
  if (!congestionMd.empty()) dir.writeText("tables/congestion.md", congestionMd);

  std::vector<Claim> claims = tableClaims(cells);
  for (Claim& c : congestionClaims(congestion)) claims.push_back(std::move(c));
  nlohmann::json cellList = nlohmann::json::array();
  for (const auto& [key, run] : cells.all()) cellList.push_back(run);
  const nlohmann::json report = {{"cells", cellList},
                                 {"congestion", congestion.ordered()},
                                 {"claims", toJson(claims)},
                                 {"facts", reportFacts(in)},
                                 {"headline", headlineTables(in.cells, cells, congestion)}};
  dir.writeText("report.json", report.dump(1) + "\n");
  dir.commit();
}

}  // namespace shm::experiment
