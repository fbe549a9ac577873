#include "traffic/xml_scan.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

using namespace shm;

TEST_CASE("the XML scanner returns elements and attributes and skips comments", "[traffic]") {
  const std::string text = "<?xml version=\"1.0\"?>\n<!-- a <fake> tag -->\n<net a='1' b=\"x &amp; y\">\n"
                           "  <edge id=\"e\"/>\n</net>";
  traffic::XmlScanner scan(text);
  traffic::XmlTag tag;
  REQUIRE(scan.next(tag));
  CHECK(tag.name == "net");
  CHECK(tag.attr("a").value() == "1");
  CHECK(traffic::xmlUnescape(tag.attr("b").value()) == "x & y");
  CHECK(scan.line() == 3);
  REQUIRE(scan.next(tag));
  CHECK(tag.name == "edge");
  CHECK(tag.self_closing);
  REQUIRE(scan.next(tag));
  CHECK(tag.closing);
  CHECK_FALSE(scan.next(tag));
}

TEST_CASE("malformed XML names the line", "[traffic]") {
  traffic::XmlScanner scan("<a>\n<b x=1/>");
  traffic::XmlTag tag;
  REQUIRE(scan.next(tag));
  CHECK_THROWS_WITH(scan.next(tag), "xml: line 2: attribute 'x' is not quoted");
  CHECK(traffic::xmlEscape("a<\"&") == "a&lt;&quot;&amp;");
  CHECK_THROWS_AS(traffic::parseNumber("1.5x", "x", "fcd"), core::Error);
  CHECK(traffic::parseNumber("-2.25", "x", "fcd") == -2.25);
}
