#pragma once
// The twin store: one GeoPackage file per bridge (geopackage.hpp), which QGIS, GDAL and spatialite
// read. Layers, in WGS84 longitude/latitude:
//   deck        the deck's extent (one polygon), length_m, breadth_m
//   cells       the survey grid's surveyable cells (col, row)
//   detections  every detection of every survey: survey_id, crack_id, confidence, deck_x, deck_y,
//               heading_deg, length_m, width_m
//   cracks      one row per tracked crack: first_seen, last_seen, surveys_seen, state, the latest
//               length_m and width_m, width_rate_per_year (and width_sightings, the sightings it
//               was fitted through), length_rate_per_year, the last sighting's
//               deck_x, deck_y, heading_deg, and history (JSON: survey, date, length_m, width_m)
// and attribute tables: surveys (date, traffic setting, policy, detector, seed, coverage, cells not
// inspected because of traffic, the run's identity and folder), cell_surveys (each cell's state
// per survey) and twin_meta (schema_version).
//
// Safety: every ingest is one SQLite transaction (BEGIN IMMEDIATE), so a killed ingest leaves the
// file as it was (the rollback journal); a second ingest at once waits for the first (busy
// timeout) or fails with a clear message, never both writing. A run already in the twin (same
// identity) is a no-op; a run of another bridge (deck outline differs) and a file of a newer schema
// are refused.

#include "twin/run_folder.hpp"
#include "twin/tracking.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::twin {

inline constexpr int kSchemaVersion = 1;  ///< twin_meta.schema_version this code writes and reads

struct SurveyRow {
  int id = 0;               ///< 0.. in date order
  std::string date;         ///< YYYY-MM-DD
  double day = 0.0;         ///< days since the first survey
  std::string density, policy, detector, source, identity;
  int cars = -1, incidents = 0;
  std::uint64_t seed = 0;
  double coverage = 0.0;
  int cells_not_inspected = 0;  ///< skipped or given up because of traffic
  int detections = 0;
};

struct CellHistory {
  int col = 0, row = 0;
  core::Polygon ring;                 ///< lon, lat
  std::vector<std::string> states;    ///< per survey, in survey order ("" = no row)
};

/// Everything the change report needs.
struct TwinSnapshot {
  core::Polygon deck_ring;            ///< lon, lat
  double deck_length_m = 0.0, deck_breadth_m = 0.0;
  std::vector<SurveyRow> surveys;
  std::vector<CellHistory> cells;
  std::vector<Track> cracks;
  std::vector<core::Polygon> crack_rings;  ///< per crack: its latest outline, lon, lat
  std::vector<std::vector<int>> detection_cracks;  ///< per survey: the crack id of each detection, in the run's order
};

/// What an ingest did.
struct IngestResult {
  bool added = false;              ///< false: the run was in the twin already (a no-op)
  int survey_id = -1;
  std::vector<int> crack_of_detection;  ///< crack id per detection of the run, in its order (a later
                                        ///< survey may merge a crack into another: TwinSnapshot has the final ids)
  int new_cracks = 0;
};

/// Days from 1970-01-01 of a date "YYYY-MM-DD"; throws core::Error(`where`, ...) for another form.
int dayNumber(const std::string& date, const std::string& where);
/// "YYYY-MM-DD" of a day number.
std::string dateOf(int day_number);

/// Adds the run `run`, flown on `date` (YYYY-MM-DD, not before the twin's last survey), to the twin
/// file `path` (created if missing) in one transaction. Throws core::Error("ingest", ...) for another
/// bridge, an earlier date, a newer schema, a file that is not a twin, or a busy file.
IngestResult ingest(const std::string& path, const RunFolder& run, const std::string& date,
                    const TrackerConfig& tracker = {});

/// Reads the twin file `path`; throws core::Error("twin", ...) for a missing, foreign or newer file.
TwinSnapshot readTwin(const std::string& path);

}  // namespace shm::twin
