#include "core/error.hpp"
#include "detect/dataset.hpp"
#include "detect/photo_patches.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace shm;
namespace fs = std::filesystem;

namespace {

// Six 96 x 64 photos with masks: a dark crack down column 20 (masked 255), the rest plain.
void writePhotos(const fs::path& dir) {
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "masks");
  for (int k = 0; k < 6; ++k) {
    deck::Image photo(96, 64, 3), mask(96, 64, 1);
    std::fill(photo.data.begin(), photo.data.end(), std::uint8_t(120 + k));
    for (int r = 0; r < 64; ++r) {
      for (int ch = 0; ch < 3; ++ch) photo.at(r, 20, ch) = 30;
      mask.at(r, 20) = 255;
    }
    const std::string name = "p" + std::to_string(k);
    deck::writePng((dir / "images" / (name + ".png")).string(), photo);
    deck::writePng((dir / "masks" / (name + ".png")).string(), mask);
  }
}

}  // namespace

TEST_CASE("photo patches are labelled from the mask and split by photo", "[detect]") {
  const fs::path dir = fs::temp_directory_path() / "shm_detect_photos_test", out = dir / "out";
  fs::remove_all(dir);
  writePhotos(dir);
  // 32 px patches every 16 px: columns 0, 16, 32, 48, 64 and rows 0, 16, 32 per photo. The crack at
  // column 20 is in the centre half (columns 8-23) of the column-0 patches: positives; the column-16
  // ones hold it off their centre: left out; columns 32, 48 and 64 are clear of it with their 4 px
  // margin: negatives.
  const detect::PatchCounts n = detect::writePhotoPatches(dir.string(), out.string(), 32, 5, 100.0);
  CHECK(n.photos == 6);
  CHECK(n.heldout_positive == 2 * 3);  // photos p0 and p5
  CHECK(n.heldout_negative == 2 * 9);
  CHECK(n.train_positive == 4 * 3);
  CHECK(n.train_negative == 4 * 9);
  const auto held = detect::listDataset((out / "heldout").string());
  CHECK(int(held.size()) == n.heldout_positive + n.heldout_negative);
  for (const auto& s : held) {
    const std::string name = fs::path(s.path).filename().string();
    CHECK((name.rfind("p0_", 0) == 0 || name.rfind("p5_", 0) == 0));
  }
  CHECK(detect::loadSample(held.front().path).width == 32);
  fs::remove(dir / "masks" / "p3.png");
  try {
    detect::writePhotoPatches(dir.string(), out.string(), 32, 5, 100.0);
    FAIL("no error");
  } catch (const core::Error& e) {
    CHECK(std::string(e.what()).find("p3") != std::string::npos);
  }
  fs::remove_all(dir);
}
