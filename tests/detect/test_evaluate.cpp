#include "core/error.hpp"
#include "detect/canny.hpp"
#include "detect/evaluate.hpp"
#include "detect/synthetic.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

using namespace shm;
namespace fs = std::filesystem;

TEST_CASE("scores follow the confusion counts", "[detect]") {
  const auto e = detect::scores(8, 2, 6, 4, 1.5);
  CHECK(e.images == 20);
  CHECK(e.accuracy == Approx(0.7));
  CHECK(e.precision == Approx(0.8));
  CHECK(e.recall == Approx(8.0 / 12));
  CHECK(e.f1 == Approx(2 * 0.8 * (8.0 / 12) / (0.8 + 8.0 / 12)));
  // The no-crack class's own figures: 6 of the 10 called clean are clean, 6 of the 8 clean found.
  CHECK(e.negative_precision == Approx(0.6));
  CHECK(e.negative_recall == Approx(0.75));
  CHECK(detect::scores(0, 0, 5, 5, 0).precision == 0.0);
  CHECK(detect::scores(5, 5, 0, 0, 0).negative_precision == 0.0);
  CHECK(detect::toJson(e).find("\"images\":20") != std::string::npos);
  CHECK(detect::toJson(e).find("\"negative_recall\":0.75") != std::string::npos);
}

TEST_CASE("Canny as a classifier beats chance on a synthetic set", "[detect]") {
  const fs::path dir = fs::temp_directory_path() / "shm_detect_eval_test";
  fs::remove_all(dir);
  detect::writeSyntheticDataset(dir.string(), 40, 21);
  const detect::CannyDetector canny(config::CannyConfig{});
  const auto e = detect::evaluate(canny, detect::listDataset(dir.string()));
  CHECK(e.images == 40);
  CHECK(e.accuracy > 0.65);
  CHECK(e.recall > 0.8);
  CHECK(e.ms_per_image > 0.0);
  fs::remove_all(dir);
}

namespace {

// Sees a dark spot only in an image of at most 100 px (as a net input shrinks a large image);
// remembers the largest image it was given.
class SpotDetector final : public detect::Detector {
public:
  mutable int largest = 0;
  std::vector<detect::Detection> detect(const deck::Image&, const core::Mask*, const detect::FrameGeometry&) const override {
    return {};
  }
  detect::Verdict classify(const deck::Image& image) const override {
    largest = std::max(largest, std::max(image.width, image.height));
    const auto lo = *std::min_element(image.data.begin(), image.data.end());
    const bool seen = image.width <= 100 && image.height <= 100 && lo < 50;
    return {seen, seen ? 1.0 : 0.0};
  }
  std::string name() const override { return "spot"; }
};

}  // namespace

TEST_CASE("a large image is classified by tiles when asked, whole otherwise", "[detect]") {
  deck::Image img(300, 220, 1);
  std::fill(img.data.begin(), img.data.end(), std::uint8_t(150));
  img.at(210, 290) = 10;  // in the last row and column of tiles, which end at the border
  const SpotDetector det;
  CHECK_FALSE(detect::classifyTiled(det, img, {}).crack);
  CHECK(det.largest == 300);
  det.largest = 0;
  detect::ClassifyOptions how;
  how.tile_px = 100;
  how.stride_px = 80;
  const auto v = detect::classifyTiled(det, img, how);
  CHECK(v.crack);
  CHECK(v.confidence == 1.0);
  CHECK(det.largest == 100);
  std::fill(img.data.begin(), img.data.end(), std::uint8_t(150));
  CHECK_FALSE(detect::classifyTiled(det, img, how).crack);
}

TEST_CASE("evaluate reads each image within the given size limit", "[detect]") {
  const fs::path dir = fs::temp_directory_path() / "shm_detect_eval_limit_test";
  fs::remove_all(dir);
  detect::writeSyntheticDataset(dir.string(), 2, 5);
  const detect::CannyDetector canny(config::CannyConfig{});
  detect::ClassifyOptions how;
  how.max_image_mb = 0.01;  // a 227 x 227 RGB close-up decodes to 0.15 MB
  try {
    detect::evaluate(canny, detect::listDataset(dir.string()), true, how);
    FAIL("no error");
  } catch (const core::Error& e) {
    CHECK(std::string(e.what()).find("limits.max_image_mb") != std::string::npos);
    CHECK(std::string(e.what()).find("00001.png") != std::string::npos);
  }
  fs::remove_all(dir);
}
