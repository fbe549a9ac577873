#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/image.hpp"

#include <filesystem>

using namespace shm;
using namespace shm::deck;

TEST_CASE("images round-trip through PNG, grey and RGB", "[deck]") {
  const auto dir = std::filesystem::temp_directory_path() / "shm_deck_test_image";
  std::filesystem::create_directories(dir);
  Image grey(7, 5, 1);
  for (size_t i = 0; i < grey.data.size(); ++i) grey.data[i] = std::uint8_t(i * 7);
  writePng((dir / "g.png").string(), grey);
  CHECK(readImage((dir / "g.png").string(), 1).data == grey.data);
  Image rgb(4, 3, 3);
  rgb.at(1, 2, 0) = 255;  // pure red stays red: channels are not swapped
  writePng((dir / "c.png").string(), rgb);
  const Image back = readImage((dir / "c.png").string(), 3);
  CHECK(back.at(1, 2, 0) == 255);
  CHECK(back.at(1, 2, 2) == 0);
  CHECK_THROWS_AS(writePng((dir / "missing" / "x.png").string(), grey), core::Error);
  CHECK_THROWS_AS(readImage((dir / "none.png").string(), 1), core::Error);
  std::filesystem::remove_all(dir);
}
