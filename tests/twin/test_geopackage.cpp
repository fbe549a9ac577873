#include "twin/geopackage.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace shm;

TEST_CASE("a polygon blob has the GeoPackage header, envelope and WKB, and reads back", "[twin]") {
  const core::Polygon ring{core::Vec2(1, 2), core::Vec2(3, 2), core::Vec2(3, 5)};
  const std::string b = twin::polygonBlob(ring);
  REQUIRE(b.size() == 8 + 32 + 1 + 4 + 4 + 4 + 4 * 16);
  CHECK(b.substr(0, 2) == "GP");
  CHECK(b[2] == 0);
  CHECK(b[3] == 0x03);
  std::int32_t srs;
  std::memcpy(&srs, b.data() + 4, 4);
  CHECK(srs == 4326);
  double env[4];
  std::memcpy(env, b.data() + 8, 32);
  CHECK(env[0] == 1.0);
  CHECK(env[1] == 3.0);
  CHECK(env[2] == 2.0);
  CHECK(env[3] == 5.0);
  const core::Polyline back = twin::blobPoints(b);
  REQUIRE(back.size() == 4);  // closed
  CHECK(back.front() == back.back());
  CHECK(back[2] == core::Vec2(3, 5));
  CHECK(twin::blobPoints(twin::lineBlob({core::Vec2(0, 0), core::Vec2(1, 1)})).size() == 2);
  CHECK_THROWS_AS(twin::blobPoints("XX123456"), core::Error);
  CHECK_THROWS_AS(twin::blobPoints(b.substr(0, 50)), core::Error);
}
