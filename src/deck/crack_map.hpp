#pragma once
// The survey's report to the base (the paper's UAV "sends the crack images along with their
// locations"): a deck-wide map with the ground truth, the detections and the UAV's path; the
// detections as CSV in deck and SUMO-net coordinates; the detections and the survey (deck
// outline, cells with what became of them, the path) as GeoJSON in WGS84 longitude/latitude
// (RFC 7946), deck and net metres kept as properties; a crop image per detection.
// Detections come from detect/ (which fills this struct or maps its own to it).

#include "core/geometry.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"
#include "deck/image.hpp"
#include "deck/misses.hpp"
#include "deck/surface.hpp"
#include "geo/geo_reference.hpp"

#include <string>
#include <vector>

namespace shm::deck {

struct Detection {
  core::Vec2 centre_deck = core::Vec2::Zero();  ///< m, deck coordinates
  core::Polygon outline;                        ///< region or bounding box, deck coordinates; may be empty
  double confidence = 0.0;                      ///< 0-1
  std::string label = "crack";                  ///< what the detector calls it
  double length_m = 0.0;                        ///< length measured from the frame, m; 0 = not measured
  double width_m = 0.0;                         ///< width measured from the frame, m; 0 = not measured
  double heading_rad = 0.0;                     ///< direction of the main axis, rad CCW from deck +x
};

/// The deck map, RGB, at most `max_px` pixels on its longer side (never finer than the
/// texture): deck texture in grey, survey grid lines, real cracks in green, false cracks in
/// yellow, detections outlined in red, the UAV path in blue from a cyan base marker. Row 0 is
/// deck y = 0.
Image crackMapImage(const DeckModel& model, const DeckTexture& texture, const GroundTruth& truth,
                    const std::vector<Detection>& detections, const core::Polyline& uav_path, int max_px = 2048);

/// Grey crop of the texture around a detection (its outline's bounds, or its centre when it
/// has none, widened by `margin_m` each side), clipped to the texture.
Image detectionCrop(const DeckTexture& texture, const Detection& d, double margin_m = 2.0);

/// CSV, one row per detection: id,label,confidence,deck_x,deck_y,net_x,net_y,min_x,min_y,max_x,
/// max_y,crop,length_m,width_m,heading_deg (bounds, length and width in deck m, heading of the main
/// axis in deg CCW from deck +x; crop = the crop file name). Net
/// coordinates through `frame`.
std::string detectionsCsv(const std::vector<Detection>& detections, const core::Frame2& frame);

/// What became of a surveyable cell by the end of the survey (Alg. 1): Revisited is complete after
/// a skip and a revisit, GivenUp still blocked by traffic on its revisit (not inspected, env/rules.hpp).
enum class CellOutcome { Complete, Skipped, Unfinished, Revisited, GivenUp };
const char* toString(CellOutcome outcome);  ///< "complete", "skipped", "unfinished", "revisited", "given_up"

struct SurveyCell {
  Cell cell;
  CellOutcome outcome = CellOutcome::Unfinished;
  int visits = 0;  ///< separate arrivals over the cell along the path (pauses on it count once); > 1 = revisited
};

/// Per surveyable cell of `model`, in grid order: GivenUp when `given_up`, Skipped while still
/// queued for a revisit (`queued`), else Revisited when complete and `revisited`, Complete when
/// `complete`, else Unfinished (every vector per grid index; empty given_up / revisited: none);
/// visits counted along `path` (the cells flown over, the base first).
std::vector<SurveyCell> surveyCells(const DeckModel& model, const std::vector<char>& complete,
                                    const std::vector<char>& queued, const std::vector<Cell>& path,
                                    const std::vector<char>& given_up = {}, const std::vector<char>& revisited = {});

/// RFC 7946 FeatureCollection "detections" in WGS84 longitude/latitude through `geo` (net
/// coordinates from the deck frame): a Polygon per detection with an outline, else a Point, with
/// kind "detection", id, label, confidence, crop, length_m, width_m, heading_deg and the centre's deck_x, deck_y,
/// net_x, net_y.
std::string detectionsGeoJson(const std::vector<Detection>& detections, const core::Frame2& frame,
                              const geo::GeoReference& geo);

/// RFC 7946 FeatureCollection "survey" like detectionsGeoJson: the deck's extent (kind "deck",
/// length_m, breadth_m), a Polygon per surveyable cell (kind "cell": col, row, state, visits,
/// revisited) and the UAV path as a LineString (kind "survey_path": steps, length_m); centres in
/// deck and net metres as properties.
std::string surveyGeoJson(const DeckModel& model, const std::vector<SurveyCell>& cells, const core::Polyline& uav_path,
                          const geo::GeoReference& geo);

/// File name of detection `i`'s crop inside the crack map directory: "crops/detection_0007.png".
std::string cropName(size_t i);

/// Writes crack_map.png, detections.csv, detections.geojson, survey.geojson, misses.csv (the real
/// cracks not found and why, missesCsv) and crops/ into `dir` (created if missing). Throws
/// core::Error("deck", ...) naming the file that cannot be written.
void writeCrackMap(const std::string& dir, const DeckModel& model, const DeckTexture& texture, const GroundTruth& truth,
                   const std::vector<Detection>& detections, const core::Polyline& uav_path,
                   const std::vector<SurveyCell>& cells, const geo::GeoReference& geo,
                   const std::vector<MissRow>& misses);

}  // namespace shm::deck
