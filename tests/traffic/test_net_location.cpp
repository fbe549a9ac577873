#include "traffic/net_location.hpp"

#include "core/error.hpp"
#include "test_nets.hpp"

#include <catch2/catch.hpp>

using namespace shm;
namespace tt = shm::traffic::test;

TEST_CASE("net location: an OSM net's projection and offset, a hand-made net's none", "[traffic]") {
  // As netconvert writes it for an OpenStreetMap import (UTM zone 14, Austin, TX).
  const traffic::NetLocation osm = traffic::parseNetLocation(
      "<?xml version=\"1.0\"?>\n<!-- netconvert options -->\n<net version=\"1.16\">\n"
      "  <location netOffset=\"-620123.50,-3348456.25\" convBoundary=\"0.00,0.00,900.00,700.00\" "
      "origBoundary=\"-97.75,30.26,-97.74,30.27\" projParameter=\"+proj=utm +zone=14 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"/>\n"
      "  <edge id=\"a\" from=\"x\" to=\"y\"/>\n</net>\n",
      "osm.net.xml");
  CHECK(osm.projected());
  CHECK(osm.proj_parameter == "+proj=utm +zone=14 +ellps=WGS84 +datum=WGS84 +units=m +no_defs");
  CHECK(osm.net_offset_m.x() == -620123.5);
  CHECK(osm.net_offset_m.y() == -3348456.25);

  const traffic::NetLocation shipped = traffic::readNetLocation(std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml");
  CHECK_FALSE(shipped.projected());
  CHECK(shipped.proj_parameter == "!");

  const traffic::NetLocation none = traffic::parseNetLocation("<net><edge id=\"a\"/><location projParameter=\"+proj=utm\"/></net>", "n");
  CHECK_FALSE(none.projected());
}

TEST_CASE("net location: a malformed netOffset or a non-net is named", "[traffic]") {
  CHECK_THROWS_WITH(traffic::parseNetLocation("<net>\n<location netOffset=\"12\" projParameter=\"!\"/></net>", "bad.net.xml"),
                    "net: 'bad.net.xml' line 2: netOffset '12' is not two numbers 'x,y'");
  CHECK_THROWS_WITH(traffic::parseNetLocation("<routes/>", "r.xml"), "net: 'r.xml' is not a SUMO network");
  const auto dir = tt::freshDir("netlocation");
  CHECK_THROWS_WITH(traffic::readNetLocation((dir / "none.xml").string()),
                    "net: cannot read '" + (dir / "none.xml").string() + "': No such file or directory");
}
