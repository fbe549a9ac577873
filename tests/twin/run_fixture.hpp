#pragma once
// Inline survey runs for the twin tests: a shm_cosim --out folder with one cell, written by hand
// (summary.json, crack_map/detections.csv, detections.geojson, survey.geojson) on a 200 m x 100 m
// deck at lon/lat (0, 0) with 1e-5 deg per metre.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace shm::twin::test {

struct FakeDetection {
  double x, y, heading_deg, length_m, width_m;
};

inline nlohmann::json ring(double x0, double y0, double x1, double y1, double shift) {
  const double k = 1e-5;
  return {{{x0 * k + shift, y0 * k}, {x1 * k + shift, y0 * k}, {x1 * k + shift, y1 * k}, {x0 * k + shift, y1 * k},
           {x0 * k + shift, y0 * k}}};
}

/// Writes a run folder `dir` with `dets`; `seed` makes runs distinct; `shift_deg` moves the deck
/// (another bridge); `blocked` cells (col 1, row 0) is given up because of traffic.
inline void writeRun(const std::filesystem::path& dir, const std::vector<FakeDetection>& dets, int seed,
                     double shift_deg = 0.0, bool blocked = false) {
  namespace fs = std::filesystem;
  const fs::path map = dir / "density-none_cracks-5_false-0_canny_lawnmower" / "crack_map";
  fs::create_directories(map);
  nlohmann::json run = {{"density", "none"}, {"cars", -1}, {"incidents", 0}, {"policy", "lawnmower"},
                        {"detector", "canny"}, {"seed", seed}, {"coverage", blocked ? 0.5 : 1.0},
                        {"mean_completion_time_s", 100.0}};
  std::ofstream(dir / "summary.json") << nlohmann::json{{"runs", {run}}}.dump(2);
  std::ofstream csv(map / "detections.csv");
  csv << "id,label,confidence,deck_x,deck_y,net_x,net_y,min_x,min_y,max_x,max_y,crop,length_m,width_m,heading_deg\n";
  nlohmann::json features = nlohmann::json::array();
  for (size_t i = 0; i < dets.size(); ++i) {
    const FakeDetection& d = dets[i];
    csv << i << ",true_crack,0.9," << d.x << ',' << d.y << ",0,0," << d.x - 1 << ',' << d.y - 1 << ',' << d.x + 1 << ','
        << d.y + 1 << ",crops/x.png," << d.length_m << ',' << d.width_m << ',' << d.heading_deg << '\n';
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", ring(d.x - 1, d.y - 1, d.x + 1, d.y + 1, shift_deg)}}},
                        {"properties", {{"kind", "detection"}, {"id", i}}}});
  }
  std::ofstream(map / "detections.geojson") << nlohmann::json{{"type", "FeatureCollection"}, {"features", features}}.dump();
  nlohmann::json survey = nlohmann::json::array();
  survey.push_back({{"type", "Feature"},
                    {"geometry", {{"type", "Polygon"}, {"coordinates", ring(0, 0, 200, 100, shift_deg)}}},
                    {"properties", {{"kind", "deck"}, {"length_m", 200.0}, {"breadth_m", 100.0}}}});
  for (int c = 0; c < 2; ++c)
    survey.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", ring(100 * c, 0, 100 * c + 100, 100, shift_deg)}}},
                      {"properties", {{"kind", "cell"}, {"col", c}, {"row", 0},
                                      {"state", blocked && c == 1 ? "given_up" : "complete"}}}});
  std::ofstream(map / "survey.geojson") << nlohmann::json{{"type", "FeatureCollection"}, {"features", survey}}.dump();
}

}  // namespace shm::twin::test
