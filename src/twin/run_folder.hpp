#pragma once
// A finished survey run as the twin ingests it: a shm_cosim --out folder with one sweep cell
// (summary.json; <cell>/crack_map/ with detections.csv, detections.geojson and survey.geojson).
// The detections' labels against the simulator's truth are not read: the twin sees what a real
// survey would report.

#include "core/geometry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::twin {

struct RunCell {
  int col = 0, row = 0;
  std::string state;    ///< deck::CellOutcome's name: complete, revisited, skipped, given_up, unfinished
  core::Polygon ring;   ///< lon, lat
};

struct RunDetection {
  core::Vec2 centre_deck = core::Vec2::Zero();  ///< m
  double heading_rad = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  double confidence = 0.0;
  core::Polygon ring;   ///< lon, lat; a point detection's is one position
};

struct RunFolder {
  std::string path;              ///< as given
  std::string identity;          ///< hex hash of summary.json, detections.csv and survey.geojson
  std::string density;
  int cars = -1;
  int incidents = 0;
  std::string policy, detector;
  std::uint64_t seed = 0;
  double coverage = 0.0;         ///< 0-1
  double completion_time_s = 0.0;
  double deck_length_m = 0.0, deck_breadth_m = 0.0;
  core::Polygon deck_ring;       ///< lon, lat
  std::vector<RunCell> cells;
  std::vector<RunDetection> detections;
};

/// True for a cell state that leaves the cell not inspected because of traffic (skipped, given_up).
bool blockedByTraffic(const std::string& state);
/// True for a cell state of an inspected cell (complete, revisited).
bool inspected(const std::string& state);

/// Reads the run folder `dir`. Throws core::Error("ingest", ...) naming the file and what is wrong
/// (no summary.json, more than one sweep cell, a missing or malformed crack map file).
RunFolder readRunFolder(const std::string& dir);

}  // namespace shm::twin
