#pragma once
// Reading a crack image set in the public layout: DIR/Positive and DIR/Negative, images of any
// size, png or jpg. The real "Concrete Crack Images for Classification" set drops in unchanged.

#include "config/limits.hpp"
#include "deck/image.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shm::detect {

struct Sample {
  std::string path;
  bool crack = false;  ///< from Positive/
};

/// Whether `path` names an image a set may hold: extension png, jpg or jpeg, in any case.
bool isImageName(const std::filesystem::path& path);

/// Creates DIR/Positive and DIR/Negative (and DIR) for a set about to be written. Throws
/// core::Error("dataset", ...) naming the folder and the system's reason when one cannot be made.
void createClassFolders(const std::string& dir);

/// Every image of DIR/Positive and DIR/Negative (extensions png, jpg, jpeg, any case), sorted by
/// path within each class, positives first. Throws core::Error("dataset", ...) naming the folder
/// when DIR, Positive/ or Negative/ is missing (listing what DIR holds instead) or holds no image,
/// and naming the entry when an image name is a symbolic link or not a regular file (a link can
/// lead out of the set, a pipe or device never ends): the set is refused, not silently thinned.
std::vector<Sample> listDataset(const std::string& dir);

/// The image at `path` as RGB, resized to side x side (area averaging when shrinking) when
/// side > 0, else at its own size. Throws core::Error("dataset", ...) naming the file when it is
/// not a regular file, cannot be read or decoded, or when the file or the RGB image its PNG/JPEG
/// header announces exceeds `max_image_mb` (limits.max_image_mb), checked before decoding.
deck::Image loadSample(const std::string& path, int side = 0, double max_image_mb = config::LimitsConfig{}.max_image_mb);

/// Every `stride`-th sample starting at `offset` of each class (e.g. stride 5, offset 0 = a 20 %
/// held-out split, interleaved so both parts cover the whole set).
std::vector<Sample> splitEvery(const std::vector<Sample>& all, int stride, int offset);

/// The complement of splitEvery(all, stride, offset).
std::vector<Sample> splitRest(const std::vector<Sample>& all, int stride, int offset);

}  // namespace shm::detect
