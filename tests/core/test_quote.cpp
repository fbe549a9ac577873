#include <catch2/catch.hpp>

#include "core/quote.hpp"

using namespace shm::core;

TEST_CASE("a short value is quoted whole, a long one cut with its size", "[core]") {
  CHECK(quoted("high") == "'high'");
  CHECK(quoted("") == "''");
  CHECK(quoted(std::string(200, 'x')) == "'" + std::string(200, 'x') + "'");
  CHECK(quoted(std::string(50'000'000, 'x')) == "'" + std::string(200, 'x') + "...' (50000000 bytes)");
  CHECK(clipped("12345", 3) == "123... (5 bytes)");
  CHECK(clipped("123") == "123");
}

TEST_CASE("a cut does not split a UTF-8 character", "[core]") {
  // "aé" is 61 C3 A9: a cut after 2 bytes would leave C3 alone, so it falls before it.
  CHECK(quoted("a\xC3\xA9z", 2) == "'a...' (4 bytes)");
  CHECK(quoted("a\xC3\xA9z", 3) == "'a\xC3\xA9...' (4 bytes)");
}
