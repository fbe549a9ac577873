#include "detect/dataset.hpp"
#include "detect/synthetic.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace shm;
namespace fs = std::filesystem;

TEST_CASE("close-ups are deterministic per seed and differ between seeds and classes", "[detect]") {
  const deck::Image a = detect::makeCloseUp(true, 5, 3), b = detect::makeCloseUp(true, 5, 3);
  CHECK(a.width == detect::kCloseUpPx);
  CHECK(a.height == detect::kCloseUpPx);
  CHECK(a.channels == 3);
  CHECK(a.data == b.data);
  CHECK(a.data != detect::makeCloseUp(true, 6, 3).data);
  CHECK(a.data != detect::makeCloseUp(false, 5, 3).data);
  CHECK(a.data != detect::makeCloseUp(true, 5, 4).data);
}

TEST_CASE("a positive close-up is darker somewhere than a crack-free one of the same surface", "[detect]") {
  // Every positive has an open crack: its darkest pixels are far below the concrete's.
  int darker = 0;
  for (int i = 0; i < 20; ++i) {
    const deck::Image pos = detect::makeCloseUp(true, 1, std::uint64_t(i));
    int dark = 0;
    for (size_t k = 0; k < pos.data.size(); k += 3) dark += pos.data[k] < 90;
    darker += dark > 100;
  }
  CHECK(darker >= 18);
}

TEST_CASE("the synthetic set is written in the public layout and reads back", "[detect]") {
  const fs::path dir = fs::temp_directory_path() / "shm_detect_synthetic_test";
  fs::remove_all(dir);
  detect::writeSyntheticDataset(dir.string(), 7, 3);
  const auto samples = detect::listDataset(dir.string());
  REQUIRE(samples.size() == 7);
  CHECK(std::count_if(samples.begin(), samples.end(), [](const auto& s) { return s.crack; }) == 4);
  CHECK(fs::exists(dir / "Positive" / "00001.png"));
  CHECK(fs::exists(dir / "Negative" / "00003.png"));
  // The file holds exactly the generated image.
  CHECK(detect::loadSample((dir / "Negative" / "00002.png").string()).data == detect::makeCloseUp(false, 3, 1).data);
  fs::remove_all(dir);
}
