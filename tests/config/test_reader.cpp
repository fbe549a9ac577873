#include <catch2/catch.hpp>

#include "config/reader.hpp"

using shm::config::editDistance;

TEST_CASE("edit distance counts single-character edits", "[config]") {
  CHECK(editDistance("density", "density") == 0);
  CHECK(editDistance("densty", "density") == 1);
  CHECK(editDistance("", "abc") == 3);
  CHECK(editDistance("kitten", "sitting") == 3);
}
