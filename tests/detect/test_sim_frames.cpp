#include "detect/dataset.hpp"
#include "detect/sim_frames.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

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

TEST_CASE("simulator decks have one-way and two-way carriageways, lanes numbered as SUMO does", "[detect]") {
  int oneWay = 0, twoWay = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    core::Rng rng(seed);
    const core::BridgeGeometry g = detect::simDeckLayout(rng);
    std::set<std::string> ids;
    bool opposing = false;
    for (const core::LaneShape& l : g.lanes) {
      CHECK(ids.insert(l.id).second);
      const bool backward = l.edge.front() == '-';
      opposing |= backward;
      // Travel direction follows the edge; lane 0 is the rightmost in that direction.
      CHECK((l.shape.back().x() < l.shape.front().x()) == backward);
      if (l.id.back() == '0') {
        const std::string next = l.edge + "_1";
        for (const core::LaneShape& m : g.lanes)
          if (m.id == next) CHECK((m.shape[0].y() > l.shape[0].y()) == !backward);
      }
    }
    ++(opposing ? twoWay : oneWay);
  }
  CHECK(oneWay >= 8);
  CHECK(twoWay >= 8);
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
