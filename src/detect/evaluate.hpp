#pragma once
// A detector used as an image classifier over a labelled set (the paper's Table III): Canny says
// "crack" when any candidate passes the edge evaluation threshold, the CNN when the crack
// probability reaches its threshold.

#include "detect/dataset.hpp"
#include "detect/detector.hpp"

#include <string>
#include <vector>

namespace shm::detect {

struct Evaluation {
  int images = 0;
  int tp = 0, fp = 0, tn = 0, fn = 0;
  double accuracy = 0.0;      ///< (tp + tn) / images
  double precision = 0.0;     ///< tp / (tp + fp); 0 when nothing was called a crack
  double recall = 0.0;        ///< tp / (tp + fn)
  double f1 = 0.0;            ///< harmonic mean of precision and recall
  double negative_precision = 0.0;  ///< the "no crack" class's precision: tn / (tn + fn); 0 when nothing was called clean
  double negative_recall = 0.0;     ///< the "no crack" class's recall (specificity): tn / (tn + fp)
  double ms_per_image = 0.0;  ///< classification time per image (decoding excluded), ms
};

/// How an image is put to a classifier: whole (tile_px 0: resized to the net input, the way the
/// public crack set is fed) or cut into tile_px squares `stride_px` apart (the last row and column
/// shifted to end at the border), crack when any tile is; an image no larger than one tile is
/// classified whole.
struct ClassifyOptions {
  int tile_px = 0;    ///< tile side, pixels; 0 = the whole image
  int stride_px = 0;  ///< step between tiles, pixels; 0 = tile_px (tiles abut)
  double max_image_mb = config::LimitsConfig{}.max_image_mb;  ///< limits.max_image_mb for reading each image
};

/// The detector's verdict on `image` under `how` (confidence: the best tile's).
Verdict classifyTiled(const Detector& detector, const deck::Image& image, const ClassifyOptions& how);

/// The scores from the confusion counts (ms_per_image left as given).
Evaluation scores(int tp, int fp, int tn, int fn, double ms_per_image);

/// Classifies every sample (loaded at its own size within how.max_image_mb, tiled as `how` says)
/// and scores the verdicts. Image files that cannot be read or exceed the limit throw core::Error
/// naming the file. Progress on stderr unless quiet.
Evaluation evaluate(const Detector& detector, const std::vector<Sample>& samples, bool quiet = true,
                    const ClassifyOptions& how = {});

/// One JSON object on one line: accuracy, precision, recall, f1 (of the crack class),
/// negative_precision and negative_recall (of the no-crack class), ms_per_image, images and the
/// confusion counts.
std::string toJson(const Evaluation& e);

}  // namespace shm::detect
