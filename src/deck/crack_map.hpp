#pragma once
// The survey's report to the base (the paper's UAV "sends the crack images along with their
// locations"): a deck-wide map with the ground truth, the detections and the UAV's path; the
// detections as CSV and GeoJSON in deck and SUMO-net coordinates; a crop image per detection.
// Detections come from detect/ (which fills this struct or maps its own to it).

#include "core/geometry.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"
#include "deck/image.hpp"
#include "deck/surface.hpp"

#include <string>
#include <vector>

namespace shm::deck {

struct Detection {
  core::Vec2 centre_deck = core::Vec2::Zero();  ///< m, deck coordinates
  core::Polygon outline;                        ///< region or bounding box, deck coordinates; may be empty
  double confidence = 0.0;                      ///< 0-1
  std::string label = "crack";                  ///< what the detector calls it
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
/// max_y,crop (bounds in deck m; crop = the crop file name). Net coordinates through `frame`.
std::string detectionsCsv(const std::vector<Detection>& detections, const core::Frame2& frame);

/// GeoJSON FeatureCollection in SUMO-net coordinates (projected metres, not WGS84): a Polygon
/// per detection with an outline, else a Point, with id, label, confidence, deck_x, deck_y and
/// crop as properties.
std::string detectionsGeoJson(const std::vector<Detection>& detections, const core::Frame2& frame);

/// File name of detection `i`'s crop inside the crack map directory: "crops/detection_0007.png".
std::string cropName(size_t i);

/// Writes crack_map.png, detections.csv, detections.geojson and crops/ into `dir` (created if
/// missing). Throws core::Error("deck", ...) naming the file that cannot be written.
void writeCrackMap(const std::string& dir, const DeckModel& model, const DeckTexture& texture, const GroundTruth& truth,
                   const std::vector<Detection>& detections, const core::Polyline& uav_path);

}  // namespace shm::deck
