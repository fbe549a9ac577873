#pragma once
// Labelled patches cut from real photographs with crack masks (e.g. the CrackForest road photos:
// DIR/images/NAME.jpg and DIR/masks/NAME.png, 255 = crack pixel), in the Positive/Negative layout
// the trainer and shm_detect read. The split is by photograph, so no held-out patch shares a photo
// with a training patch: every `heldout_stride`-th photo (sorted by name, the first included) goes
// to OUT/heldout, the rest to OUT/train.
//
// Patches are patch_px squares on a grid of step patch_px / 2 (neighbours overlap by half). A patch is Positive when
// the central half of it (patch_px / 2 square) holds at least patch_px / 4 crack pixels, so the
// crack is in view and not just touching a border; Negative when the patch and a patch_px / 8
// margin round it hold none (a crack's unlabelled fringe stays out); anything between is left out.

#include <string>

namespace shm::detect {

struct PatchCounts {
  int photos = 0;                      ///< photographs read
  int train_positive = 0, train_negative = 0;
  int heldout_positive = 0, heldout_negative = 0;
};

/// Writes OUT/{train,heldout}/{Positive,Negative}/NAME_RR_CC.png (grey patches, RR and CC the
/// patch's grid row and column). Throws core::Error("dataset", ...) naming the folder when
/// DIR/images or DIR/masks is missing or holds no image, naming the photo whose mask is missing
/// or of another size, and naming a path it cannot write. Photos are read within `max_image_mb`.
PatchCounts writePhotoPatches(const std::string& dir, const std::string& out, int patch_px, int heldout_stride,
                              double max_image_mb, bool quiet = true);

}  // namespace shm::detect
