#include "env/detection_log.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

namespace {

// A detection along x from (x0, y) to (x1, y), 0.5 m wide.
detect::Detection along(double x0, double x1, double y) {
  detect::Detection d;
  d.region = {core::Vec2(0.5 * (x0 + x1), y), x1 - x0, 0.5, 0.0};
  d.axis = {core::Vec2(x0, y), core::Vec2(x1, y)};
  d.confidence = 0.8;
  return d;
}

}  // namespace

TEST_CASE("detection gap: overlapping regions touch - parallel ones are apart by their spacing", "[env]") {
  CHECK(detectionGap(along(0, 10, 0), along(5, 15, 0)) == Approx(0.0));
  CHECK(detectionGap(along(0, 10, 0), along(0, 10, 3)) == Approx(2.5));  // 3 m minus two half-widths
  CHECK(detectionGap(along(0, 10, 0), along(14, 20, 0)) == Approx(3.5));
}

TEST_CASE("the same crack seen again or its other end seen from the next cell is not new", "[env]") {
  DetectionLog log(2.0);
  CHECK(log.fresh({along(0, 10, 0)}) == std::vector<size_t>{0});
  log.add({along(0, 10, 0), {}, 0, 0.0});
  // Every pause re-detects the crack, slightly shifted by noise.
  CHECK(log.fresh({along(0.2, 9.8, 0.1)}).empty());
  // Seen from the neighbouring cell: the far part of the same crack, starting 1 m past the logged end.
  CHECK(log.fresh({along(11, 18, 0)}).empty());
  // A crack 10 m away is new.
  CHECK(log.fresh({along(0, 10, 10)}) == std::vector<size_t>{0});
}

TEST_CASE("duplicates within one frame count once", "[env]") {
  const DetectionLog log(2.0);
  const std::vector<size_t> fresh = log.fresh({along(0, 5, 0), along(5.5, 9, 0), along(0, 5, 30)});
  CHECK(fresh == std::vector<size_t>{0, 2});
}

TEST_CASE("a zero radius keeps every detection that does not overlap", "[env]") {
  DetectionLog log(0.0);
  log.add({along(0, 10, 0), {}, 0, 0.0});
  CHECK(log.fresh({along(0, 10, 1)}).size() == 1);
  CHECK(log.fresh({along(2, 8, 0)}).empty());
  CHECK(log.size() == 1);
}
