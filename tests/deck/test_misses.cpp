#include "deck/misses.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::deck;

TEST_CASE("a miss gets the first reason that applies", "[deck]") {
  CrackEvidence e;
  CHECK(missReason(e, true) == MissReason::NeverSeen);
  e.frames_unoccluded = 2;
  CHECK(missReason(e, false) == MissReason::TooNarrow);
  CHECK(missReason(e, true) == MissReason::FrameBorder);  // seen, never whole
  e.frames_whole = 1;
  CHECK(missReason(e, true) == MissReason::UnderThreshold);
  e.reported_near = true;
  CHECK(missReason(e, true) == MissReason::OutsideTolerance);
  e.reported_in_tolerance = true;
  CHECK(missReason(e, true) == MissReason::Merged);
  e.closeups = 1;  // a close-up showed it and did not confirm it: that says more than the rest
  CHECK(missReason(e, true) == MissReason::RejectedAtCloseup);
  CHECK(missReason(e, false) == MissReason::RejectedAtCloseup);
  e.frames_unoccluded = 0;
  CHECK(missReason(e, true) == MissReason::NeverSeen);
  CHECK(toString(MissReason::RejectedAtCloseup) == "rejected_at_closeup");
}

TEST_CASE("a crack under a pixel wide is narrower than resolved even when the detector scored it", "[deck]") {
  CrackEvidence e{3, 2, 0.55, false, false, 0};  // seen whole, scored 0.55, nothing reported near
  const double gsd = 100.0 / 512;
  CHECK(missReason(e, cameraResolves(0.105, gsd, 2.0)) == MissReason::TooNarrow);  // 0.54 px
  CHECK(missReason(e, cameraResolves(0.25, gsd, 2.0)) == MissReason::UnderThreshold);
}

TEST_CASE("a frame sees a crack unoccluded when most of the part in view is unhidden", "[deck]") {
  CHECK_FALSE(seesUnoccluded({0.0, 0.0}));
  CHECK(seesUnoccluded({0.4, 0.2}));
  CHECK_FALSE(seesUnoccluded({0.4, 0.1}));
  CHECK_FALSE(seesWhole({0.4, 0.4}));  // cut by the frame border
  CHECK(seesWhole({1.0, 0.6}));
  CHECK_FALSE(seesWhole({1.0, 0.3}));
}

TEST_CASE("the camera resolves a line a pixel wide or wider that darkens a pixel over the noise", "[deck]") {
  const double gsd = 100.0 / 512;
  CHECK(cameraResolves(0.2, gsd, 2.0));          // a pixel: ~110 grey levels darker
  CHECK(cameraResolves(gsd, gsd, 2.0));
  CHECK_FALSE(cameraResolves(0.1, gsd, 2.0));    // half a pixel, though ~56 grey levels darker
  CHECK_FALSE(cameraResolves(0.1, gsd, 0.0));
  CHECK(cameraResolves(0.1, gsd / 3, 2.0));      // the same line in a close-up three times finer
  CHECK(cameraResolves(0.5, gsd, 30.0));         // ~110 > 3 sigma = 90
  CHECK_FALSE(cameraResolves(0.5, gsd, 40.0));   // ~110 < 120
}

TEST_CASE("spine samples cover every line of a crack at the step", "[deck]") {
  Crack c;
  c.spine = {{core::Vec2(0, 0), core::Vec2(1, 0)}, {core::Vec2(0.5, 0), core::Vec2(0.5, 0.5)}};
  const std::vector<core::Vec2> s = spineSamples(c, 0.25);
  REQUIRE(s.size() == 5 + 3);
  CHECK(s.front() == core::Vec2(0, 0));
  CHECK(s[4] == core::Vec2(1, 0));
  CHECK(s[5] == core::Vec2(0.5, 0));
  CHECK(s.back() == core::Vec2(0.5, 0.5));
}

TEST_CASE("misses.csv has one row per miss with its reason", "[deck]") {
  const std::vector<MissRow> rows{{3, CrackKind::SShaped, 12.5, 0.05, 0.256, {4, 2, 0.41, false, false, 0}, MissReason::UnderThreshold},
                                  {7, CrackKind::Straight, 3.0, 0.6, 3.072, {}, MissReason::NeverSeen}};
  CHECK(missesCsv(rows) ==
        "id,kind,length_m,width_m,width_px,frames_unoccluded,best_score,reason\n"
        "3,s_shaped,12.500,0.050,0.256,4,0.4100,scored_under_threshold\n"
        "7,straight,3.000,0.600,3.072,0,0.0000,never_seen_unoccluded\n");
  CHECK(missesCsv({}) == "id,kind,length_m,width_m,width_px,frames_unoccluded,best_score,reason\n");
  for (int k = 0; k < kMissReasonCount; ++k) CHECK(toString(MissReason(k)) != "unknown");
}
