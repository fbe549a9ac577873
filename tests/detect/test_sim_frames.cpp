#include "detect/dataset.hpp"
#include "detect/sim_frames.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace shm;

TEST_CASE("simulator frames carry their truth, labels and vehicles, deterministically", "[detect]") {
  const auto a = detect::renderSimFrame(7, 2, 3, 2), b = detect::renderSimFrame(7, 2, 3, 2);
  CHECK(a.frame.image.width == 512);
  CHECK(a.frame.image.data == b.frame.image.data);
  CHECK(a.truth.cracks.size() == 2);
  CHECK(a.truth.false_cracks.size() == 3);
  CHECK(a.vehicles.size() == 2);
  CHECK(core::countSet(a.frame.occlusion) > 0);
  size_t crackPx = 0;
  for (auto v : a.labels.data) crackPx += v == deck::kMaskCrack;
  CHECK(crackPx > 20);
}

TEST_CASE("the tile set is written in the Positive/Negative layout", "[detect]") {
  const auto dir = std::filesystem::temp_directory_path() / "shm_detect_tiles_test";
  std::filesystem::remove_all(dir);
  const auto [pos, neg] = detect::writeTileDataset(dir.string(), 2, 3);
  CHECK(pos > 0);
  CHECK(neg > 0);
  CHECK(neg <= pos + 4);
  const auto samples = detect::listDataset(dir.string());
  CHECK(int(samples.size()) == pos + neg);
  CHECK(detect::loadSample(samples.front().path).width == 64);
  std::filesystem::remove_all(dir);
}
