#include "detect/canny.hpp"
#include "detect/evaluate.hpp"
#include "detect/synthetic.hpp"

#include <catch2/catch.hpp>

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
  CHECK(detect::scores(0, 0, 5, 5, 0).precision == 0.0);
  CHECK(detect::toJson(e).find("\"images\":20") != std::string::npos);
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
