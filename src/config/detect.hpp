#pragma once
// Crack detectors (Sec. III-B, Table III).

#include <string>
#include <vector>

namespace shm::config {

enum class DetectorKind { Canny, Cnn };

struct CannyConfig {
  double gaussian_sigma_px = 1.4;   ///< smoothing before Canny, pixels
  double low_threshold = 40.0;      ///< hysteresis low gradient threshold (0-255 scale)
  double high_threshold = 100.0;    ///< hysteresis high gradient threshold
  int close_px = 3;                 ///< morphological closing kernel, pixels
  int min_area_px = 30;             ///< smallest connected component kept, pixels
  double score_threshold = 0.6;     ///< edge evaluation score to keep a candidate (Sec. III-B-1: >= 0.6)
  double doubt_band = 0.1;          ///< a candidate scoring in [score_threshold - doubt_band, score_threshold) is in
                                    ///< doubt and gets a close-up; 0 = no second look
  double doubt_edge_scale = 0.8;    ///< the doubt pass finds edges with both hysteresis thresholds times this, so a
                                    ///< faint crack the report pass finds no edge of gets a score (project choice)
  // Edge evaluation (project choices; the paper names the threshold only). The score is a
  // weighted geometric mean of four factors in [0, 1], so a candidate failing any one badly
  // (a round stain, a bright paint line, a one-sided step edge) scores low whatever the rest.
  int blackhat_px = 15;             ///< black-hat window, pixels: dark structures narrower than this count as contrast
  double reference_contrast = 20.0; ///< mean black-hat grey level (0-255) at which the contrast factor saturates
  double reference_length_px = 40.0;///< major-axis extent, pixels, at which the length factor saturates
  int continuity_bins = 8;          ///< pieces along the major axis checked for darkness (continuity factor)
  double weight_elongation = 0.3;   ///< exponent of the elongation factor 1 - sqrt(l_min / l_max)
  double weight_length = 0.2;       ///< exponent of the length factor
  double weight_contrast = 0.3;     ///< exponent of the contrast factor
  double weight_continuity = 0.2;   ///< exponent of the continuity factor (share of dark pieces)
};

/// How the crack net's forward pass runs: OpenCV's dnn module with the trained weights (measured
/// faster on one core, the default) or the nn module's own Eigen forward pass.
enum class CnnBackend { OpenCvDnn, Eigen };

struct CnnConfig {
  std::string model;                ///< weights file; empty = the shipped model
  int tile_px = 64;                 ///< input tile side, pixels
  double threshold = 0.5;           ///< crack probability to call a whole image (a close-up, a photo) a crack
  double frame_threshold = 0.9;     ///< crack probability to report a tile of a flight frame (scripts/calibrate_cnn.sh)
  double doubt_band = 0.3;          ///< a frame tile scoring in [frame_threshold - doubt_band, frame_threshold) is in
                                    ///< doubt and gets a close-up; 0 = no second look
  CnnBackend backend = CnnBackend::OpenCvDnn;  ///< inference path (both give the same probabilities)
};

struct DetectConfig {
  DetectorKind kind = DetectorKind::Canny;
  double match_tolerance_m = 2.0;   ///< detection-to-ground-truth match distance, m
  CannyConfig canny;
  CnnConfig cnn;
};

const char* toString(DetectorKind k);
/// Every detector's name, in DetectorKind order: the allowed values of detect.detector.
const std::vector<std::string>& detectorNames();

/// The doubt band of the configured detector (canny.doubt_band or cnn.doubt_band).
double doubtBand(const DetectConfig& d);
/// Whether the configured detector takes close-ups: its doubt band is not empty.
bool secondLook(const DetectConfig& d);

}  // namespace shm::config
