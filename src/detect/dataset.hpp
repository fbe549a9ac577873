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

/// The number a file name starts with (00123.jpg and 00123_1.jpg: 123), or -1 when it does not
/// start with a digit.
long fileNumber(const std::string& path);

/// A set split by blocks of file numbers, for sets whose patches are numbered in the order they
/// were cut from their photos (concrete-metu): neighbouring numbers may show the same wall, so an
/// interleaved split would leak views of one wall into the held-out part.
struct NumberBlocks {
  std::vector<Sample> train;       ///< numbers below validation_from
  std::vector<Sample> validation;  ///< numbers from validation_from to test_from - 1
  std::vector<Sample> test;        ///< numbers from test_from on
};

/// The blocks of `all`. Throws core::Error("dataset", ...) naming the file when a name carries no
/// number, and naming both bounds unless 0 < validation_from <= test_from.
NumberBlocks splitByNumber(const std::vector<Sample>& all, long validation_from, long test_from);

/// Copies the blocks of the set DIR into OUT/train, OUT/validation and OUT/test (each with
/// Positive/ and Negative/, file names kept) for the tools that read a folder, and returns them
/// as they lie in OUT. Throws core::Error("dataset", ...) as listDataset and splitByNumber do, and
/// naming a file it cannot copy.
NumberBlocks writeNumberBlocks(const std::string& dir, const std::string& out, long validation_from, long test_from);

}  // namespace shm::detect
