#pragma once
// Crack detectors (Sec. III-B, Table III).

#include <string>

namespace shm::config {

enum class DetectorKind { Canny, Cnn };

struct CannyConfig {
  double gaussian_sigma_px = 1.4;   ///< smoothing before Canny, pixels
  double low_threshold = 40.0;      ///< hysteresis low gradient threshold (0-255 scale)
  double high_threshold = 100.0;    ///< hysteresis high gradient threshold
  int close_px = 3;                 ///< morphological closing kernel, pixels
  int min_area_px = 30;             ///< smallest connected component kept, pixels
  double score_threshold = 0.6;     ///< edge evaluation score to keep a candidate (Sec. III-B-1: >= 0.6)
};

struct CnnConfig {
  std::string model;                ///< weights file; empty = the shipped model
  int tile_px = 64;                 ///< input tile side, pixels
  double threshold = 0.5;           ///< crack probability to report a tile
};

struct DetectConfig {
  DetectorKind kind = DetectorKind::Canny;
  double match_tolerance_m = 2.0;   ///< detection-to-ground-truth match distance, m
  CannyConfig canny;
  CnnConfig cnn;
};

const char* toString(DetectorKind k);

}  // namespace shm::config
