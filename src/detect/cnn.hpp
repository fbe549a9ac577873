#pragma once
// The paper's learned detector (Sec. III-B-2): the nn module's six-convolution crack net applied
// to square grey tiles. A frame is cut into tiles (the last row and column shifted to end at the
// border), every tile becomes a crack probability in one batched forward pass, and 4-connected
// tiles at or above the threshold merge into one detection; a group holding several separate cracks
// (measure.hpp's crackPieces) reports each of them. A close-up classified as a whole is
// resized to one tile, the way the public crack set is fed to a classifier.
//
// Tiles enter the net as (grey - tile mean) / 64: removing the mean makes the net blind to the
// slow illumination changes across a deck while keeping the contrast a crack makes.
//
// The forward pass runs through OpenCV's dnn module built from the same weights (cfg.backend,
// measured faster on one core; see dnn_forward.hpp) or through the nn module's own Eigen code.

#include "config/detect.hpp"
#include "detect/detector.hpp"
#include "detect/dnn_forward.hpp"
#include "nn/models.hpp"
#include "nn/sequential.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::detect {

/// The crack net's sizes for grey tiles of `tile_px` (the nn module's measured defaults).
nn::CrackNetConfig crackNetConfig(int tile_px);

/// Writes a grey or RGB image of exactly side x side into `column` (side * side floats) in the
/// net's input layout and normalisation; `hidden` (optional, same size) marks pixels to replace
/// by the mean of the visible ones, so a vehicle body cannot look like a crack.
void tileInput(const deck::Image& tile, float* column, const std::uint8_t* hidden = nullptr);

/// models/crack_cnn.shmnn in the source tree: the shipped weights.
std::string shippedModelPath();

class CnnDetector final : public Detector {
public:
  /// Loads weights from `path` (cfg.model, or the shipped model when that is empty). Throws
  /// core::Error("model", ...) naming the file when it is missing, corrupt or of another shape.
  explicit CnnDetector(const config::CnnConfig& cfg);
  /// Uses a trained net directly (its input must be 1 x tile_px x tile_px).
  CnnDetector(const config::CnnConfig& cfg, nn::Sequential<float> net);

  /// Merged groups of tiles with crack probability >= cfg.frame_threshold, one detection per separate
  /// crack in a group; confidence = the best of the group's tiles (of those a crack touches).
  std::vector<Detection> detect(const deck::Image& frame, const core::Mask* occlusion,
                                const FrameGeometry& where) const override;
  /// cfg.doubt_band > 0.
  bool secondLook() const override { return cfg_.doubt_band > 0.0; }
  /// Merged groups of tiles whose probability is in doubt below cfg.frame_threshold (inDoubt).
  std::vector<Detection> doubtful(const deck::Image& frame, const core::Mask* occlusion,
                                  const FrameGeometry& where) const override;
  /// The close-up's tiles (tile_px at the close-up's finer pixel) merged as detect() merges a
  /// frame's, at cfg.threshold (the whole close-up's threshold) instead of cfg.frame_threshold.
  std::vector<Detection> confirm(const deck::Image& closeup, const core::Mask* occlusion,
                                 const FrameGeometry& where) const override;
  /// The image resized to one tile; crack when its probability reaches the threshold.
  Verdict classify(const deck::Image& image) const override;
  std::string name() const override { return "cnn"; }

  /// Crack probability of every tile of the frame, row-major over the tile grid (tilesAcross()
  /// per row); tiles more than half hidden by `occlusion` get 0.
  std::vector<float> tileProbabilities(const deck::Image& frame, const core::Mask* occlusion) const;
  /// Tiles per row (and per column) for a frame `side` pixels wide.
  int tilesAcross(int side) const { return (side + cfg_.tile_px - 1) / cfg_.tile_px; }

  /// The net's logits (2 x batch) for tile inputs laid out as tileInput writes them, through the
  /// configured backend.
  nn::Mat<float> logits(const nn::Mat<float>& x) const;
  const nn::Sequential<float>& net() const { return net_; }

private:
  // 4-connected tiles whose probability `keeps` merged into detections, best first; measured and
  // cropped when `measure`.
  template <typename Keep>
  std::vector<Detection> merged(const deck::Image& frame, const core::Mask* occlusion, const FrameGeometry& where,
                                Keep keeps, bool measure) const;

  config::CnnConfig cfg_;
  nn::Sequential<float> net_;
  std::shared_ptr<const DnnForward> dnn_;  // null with the Eigen backend
};

}  // namespace shm::detect
