#include <catch2/catch.hpp>

#include "core/number_text.hpp"

#include <cstdio>
#include <limits>

using namespace shm::core;

TEST_CASE("fixed and significant print as printf's %.*f and %.*g", "[core]") {
  CHECK(fixed(0.25, 1) == "0.2");  // round half to even, as printf
  CHECK(fixed(3.14159, 3) == "3.142");
  CHECK(fixed(-2.0, 0) == "-2");
  CHECK(significant(4.8e11, 3) == "4.8e+11");
  CHECK(significant(0.000123456, 2) == "0.00012");
  CHECK(significant(27.78, 9) == "27.78");
  CHECK(significant(1.0 / 3.0, 12) == "0.333333333333");
  CHECK(fixed(1e300, 2).size() == 304);  // long numbers are not cut short
  CHECK(significant(std::numeric_limits<double>::infinity(), 6) == "inf");
}
