#include "twin/run_folder.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace shm::twin {

namespace {

std::string slurp(const fs::path& p) { return core::readInputFile(p.string(), "ingest", core::kMaxResultBytes); }

nlohmann::json parseJson(const fs::path& p) {
  try {
    return nlohmann::json::parse(slurp(p));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error("ingest", p.string() + " is not JSON: " + e.what());
  }
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h) {
  for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ULL;
  return h;
}

// A CSV line split on commas, honouring double quotes.
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

core::Polygon ringOf(const nlohmann::json& geometry, const fs::path& file) {
  core::Polygon ring;
  const std::string type = geometry.value("type", "");
  if (type == "Point") return {core::Vec2(geometry["coordinates"][0].get<double>(), geometry["coordinates"][1].get<double>())};
  if (type != "Polygon") throw core::Error("ingest", file.string() + ": a feature's geometry is " + type + ", not a Polygon");
  for (const auto& p : geometry["coordinates"][0]) ring.emplace_back(p[0].get<double>(), p[1].get<double>());
  return ring;
}

fs::path crackMapOf(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && fs::exists(e.path() / "crack_map" / "detections.csv")) found.push_back(e.path() / "crack_map");
  if (found.size() != 1)
    throw core::Error("ingest", dir.string() + " holds " + std::to_string(found.size()) +
                                    " crack maps (<cell>/crack_map/detections.csv); a survey run has exactly one");
  return found.front();
}

}  // namespace

bool blockedByTraffic(const std::string& state) { return state == "skipped" || state == "given_up"; }
bool inspected(const std::string& state) { return state == "complete" || state == "revisited"; }

RunFolder readRunFolder(const std::string& dirName) {
  const fs::path dir(dirName);
  if (!fs::is_directory(dir)) throw core::Error("ingest", "run folder " + dirName + " does not exist");
  RunFolder r;
  r.path = dirName;
  const fs::path summaryPath = dir / "summary.json";
  const std::string summaryText = slurp(summaryPath);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(summaryText);
  } catch (const nlohmann::json::exception& e) {
    throw core::Error("ingest", summaryPath.string() + " is not JSON: " + e.what());
  }
  if (!summary.contains("runs") || summary["runs"].size() != 1)
    throw core::Error("ingest", summaryPath.string() + " must hold exactly one sweep cell in \"runs\" (one survey)");
  const nlohmann::json& run = summary["runs"][0];
  try {
    r.density = run.at("density").get<std::string>();
    r.cars = run.at("cars").get<int>();
    r.incidents = run.value("incidents", 0);
    r.policy = run.at("policy").get<std::string>();
    r.detector = run.at("detector").get<std::string>();
    r.seed = run.at("seed").get<std::uint64_t>();
    r.coverage = run.at("coverage").get<double>();
    r.completion_time_s = run.at("mean_completion_time_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw core::Error("ingest", summaryPath.string() + ": " + e.what());
  }

  const fs::path map = crackMapOf(dir);
  const std::string csv = slurp(map / "detections.csv");
  const std::string surveyText = slurp(map / "survey.geojson");
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const std::string* s : {&summaryText, &csv, &surveyText}) h = fnv1a(*s + '\0', h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  r.identity = hex;

  // Detections: deck metres and sizes from the CSV, outlines from the GeoJSON, matched by id.
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> head = csvFields(line);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  for (const char* need : {"id", "deck_x", "deck_y", "confidence", "length_m", "width_m", "heading_deg"})
    if (!col.count(need))
      throw core::Error("ingest", (map / "detections.csv").string() + " has no column " + need +
                                      " (a run of an older shm_cosim: fly it again)");
  int lineNo = 1;
  while (std::getline(lines, line)) {
    ++lineNo;
    if (line.empty()) continue;
    const std::vector<std::string> f = csvFields(line);
    if (f.size() != head.size())
      throw core::Error("ingest", (map / "detections.csv").string() + ":" + std::to_string(lineNo) + " has " +
                                      std::to_string(f.size()) + " fields, the header " + std::to_string(head.size()));
    RunDetection d;
    try {
      d.centre_deck = core::Vec2(std::stod(f[col["deck_x"]]), std::stod(f[col["deck_y"]]));
      d.confidence = std::stod(f[col["confidence"]]);
      d.length_m = std::stod(f[col["length_m"]]);
      d.width_m = std::stod(f[col["width_m"]]);
      d.heading_rad = std::stod(f[col["heading_deg"]]) * M_PI / 180.0;
    } catch (const std::exception&) {
      throw core::Error("ingest", (map / "detections.csv").string() + ":" + std::to_string(lineNo) + " has a field that is not a number");
    }
    r.detections.push_back(d);
  }
  const nlohmann::json dets = parseJson(map / "detections.geojson");
  for (const auto& feature : dets.at("features")) {
    const size_t id = feature.at("properties").at("id").get<size_t>();
    if (id >= r.detections.size())
      throw core::Error("ingest", (map / "detections.geojson").string() + " has detection " + std::to_string(id) +
                                      ", which detections.csv does not");
    r.detections[id].ring = ringOf(feature.at("geometry"), map / "detections.geojson");
  }
  for (size_t i = 0; i < r.detections.size(); ++i)
    if (r.detections[i].ring.empty())
      throw core::Error("ingest", (map / "detections.geojson").string() + " has no feature for detection " + std::to_string(i) +
                                      " of detections.csv");

  nlohmann::json survey;
  try {
    survey = nlohmann::json::parse(surveyText);
  } catch (const nlohmann::json::exception& e) {
    throw core::Error("ingest", (map / "survey.geojson").string() + " is not JSON: " + e.what());
  }
  for (const auto& feature : survey.at("features")) {
    const auto& p = feature.at("properties");
    const std::string kind = p.at("kind").get<std::string>();
    if (kind == "deck") {
      r.deck_ring = ringOf(feature.at("geometry"), map / "survey.geojson");
      r.deck_length_m = p.at("length_m").get<double>();
      r.deck_breadth_m = p.at("breadth_m").get<double>();
    } else if (kind == "cell") {
      r.cells.push_back({p.at("col").get<int>(), p.at("row").get<int>(), p.at("state").get<std::string>(),
                         ringOf(feature.at("geometry"), map / "survey.geojson")});
    }
  }
  if (r.deck_ring.empty()) throw core::Error("ingest", (map / "survey.geojson").string() + " has no deck feature");
  return r;
}

}  // namespace shm::twin
