#include "experiment/results_report.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "experiment/claims.hpp"
#include "experiment/inspection_run.hpp"
#include "core/output_dir.hpp"
#include "experiment/report.hpp"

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
  const nlohmann::json report = {{"cells", cellList}, {"congestion", congestion.ordered()}, {"claims", toJson(claims)}};
  dir.writeText("report.json", report.dump(1) + "\n");
  dir.commit();
}

}  // namespace shm::experiment
