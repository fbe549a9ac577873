#include "twin/tracking.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace shm;
using twin::SurveyDetection;

TEST_CASE("scripted detections over five surveys keep their identities and growth rates", "[twin]") {
  // Three cracks 20 m apart growing at 0.2, 0.5 and 0.8 per year; the detector jitters the centre
  // by up to 1 m and the heading by a few degrees.
  const double rates[3] = {0.2, 0.5, 0.8};
  const core::Vec2 at[3] = {core::Vec2(10, 10), core::Vec2(30, 10), core::Vec2(10, 30)};
  std::vector<twin::Track> tracks;
  int next = 0;
  std::vector<int> first;
  for (int s = 0; s < 5; ++s) {
    const double day = 90.0 * s, years = day / 365.25;
    std::vector<SurveyDetection> d;
    for (int c = 0; c < 3; ++c) {
      const double jitter = (s % 2 ? 0.8 : -0.6);
      d.push_back({at[c] + core::Vec2(jitter, -jitter), 0.3 + 0.05 * jitter, 8.0 * std::exp(0.1 * years),
                   0.6 * std::exp(rates[c] * years)});
    }
    std::swap(d[0], d[2]);  // order in the survey says nothing
    const std::vector<int> ids = twin::trackSurvey(tracks, d, s, day, next);
    if (s == 0) first = {ids[2], ids[1], ids[0]};
    else CHECK(std::vector<int>{ids[2], ids[1], ids[0]} == first);
  }
  REQUIRE(tracks.size() == 3);
  for (int c = 0; c < 3; ++c) {
    const twin::Track& t = tracks[size_t(first[size_t(c)])];
    CHECK(t.history.size() == 5);
    CHECK(t.width_rate_per_year == Approx(rates[c]).epsilon(1e-6));
    CHECK(t.length_rate_per_year == Approx(0.1).epsilon(1e-6));
    CHECK(t.state == twin::TrackState::Growing);
  }
}

TEST_CASE("pieces and unresolvable widths stay out of the growth fit", "[twin]") {
  std::vector<twin::Track> tracks;
  int next = 0;
  // Full views growing at 0.5 per year, then a 3 m piece of the crack (narrower at its tip).
  for (int s = 0; s < 3; ++s) {
    const double day = 90.0 * s;
    twin::trackSurvey(tracks, {{core::Vec2(50, 50), 0.0, 10.0, 0.6 * std::exp(0.5 * day / 365.25)}}, s, day, next);
  }
  twin::trackSurvey(tracks, {{core::Vec2(53, 50), 0.0, 3.0, 0.5}}, 3, 270, next);
  REQUIRE(tracks.size() == 1);
  CHECK(tracks[0].width_sightings == 3);
  CHECK(tracks[0].width_rate_per_year == Approx(0.5));
  // A crack under the detector's resolution gets no width rate.
  std::vector<twin::Track> narrow;
  next = 0;
  for (int s = 0; s < 3; ++s) twin::trackSurvey(narrow, {{core::Vec2(50, 50), 0.0, 10.0, 0.3 + 0.05 * s}}, s, 90.0 * s, next);
  CHECK(narrow[0].width_sightings == 0);
  CHECK(narrow[0].width_rate_per_year == 0.0);
}

TEST_CASE("a crack appearing later is new; one not seen keeps its identity for the next survey", "[twin]") {
  std::vector<twin::Track> tracks;
  int next = 0;
  const SurveyDetection a{core::Vec2(50, 50), 0.0, 10.0, 0.5}, b{core::Vec2(80, 20), 1.2, 6.0, 0.3};
  auto ids = twin::trackSurvey(tracks, {a}, 0, 0, next);
  CHECK(ids == std::vector<int>{0});
  CHECK(tracks[0].state == twin::TrackState::New);
  ids = twin::trackSurvey(tracks, {b}, 1, 90, next);  // a's cell not inspected this time
  CHECK(ids == std::vector<int>{1});
  CHECK(tracks[0].state == twin::TrackState::NotSeen);
  CHECK(tracks[1].state == twin::TrackState::New);
  ids = twin::trackSurvey(tracks, {b, a}, 2, 180, next);
  CHECK(ids == std::vector<int>{1, 0});
  CHECK(tracks[0].state == twin::TrackState::Stable);
  CHECK(next == 2);
}

TEST_CASE("two pieces of one crack join it; a crossing crack of another heading does not", "[twin]") {
  std::vector<twin::Track> tracks;
  int next = 0;
  twin::trackSurvey(tracks, {{core::Vec2(50, 50), 0.0, 16.0, 0.5}}, 0, 0, next);
  // The crack seen across two frames: two halves, and a crack crossing it at right angles.
  const std::vector<SurveyDetection> d{{core::Vec2(45, 50), 0.0, 7.0, 0.5},
                                       {core::Vec2(54, 50.5), 0.05, 9.0, 0.55},
                                       {core::Vec2(50, 52), M_PI / 2, 8.0, 0.3}};
  const auto ids = twin::trackSurvey(tracks, d, 1, 90, next);
  CHECK(ids[0] == 0);
  CHECK(ids[1] == 0);
  CHECK(ids[2] == 1);
  CHECK(tracks[0].history.back().length_m == 9.0);  // the longer piece is the survey's size
}

TEST_CASE("the axis gap is 0 for crossing segments and the end distance otherwise", "[twin]") {
  CHECK(twin::axisGap(core::Vec2(0, 0), 0.0, 10.0, core::Vec2(0, 0), M_PI / 2, 10.0) == 0.0);
  CHECK(twin::axisGap(core::Vec2(0, 0), 0.0, 10.0, core::Vec2(5.5, 0), 0.0, 2.0) == Approx(0.0));
  CHECK(twin::axisGap(core::Vec2(0, 0), 0.0, 10.0, core::Vec2(9, 0), 0.0, 2.0) == Approx(3.0));
  CHECK(twin::axisGap(core::Vec2(0, 0), 0.0, 10.0, core::Vec2(0, 3), 0.0, 4.0) == Approx(3.0));
  CHECK(twin::logSlope({0, 1, 2}, {1, std::exp(0.5), std::exp(1.0)}) == Approx(0.5));
  CHECK(twin::logSlope({0}, {1}) == 0.0);
}

TEST_CASE("two pieces first seen apart are merged when a later view spans both", "[twin]") {
  std::vector<twin::Track> tracks;
  int next = 0;
  // A 16 m crack along x from 42 to 58, its middle hidden: pieces 42-46 and 54-58, 8 m apart.
  twin::trackSurvey(tracks, {{core::Vec2(44, 50), 0.0, 4.0, 0.5}, {core::Vec2(56, 50), 0.0, 4.0, 0.5}}, 0, 0, next);
  REQUIRE(tracks.size() == 2);
  std::vector<twin::Merge> merges;
  const auto ids = twin::trackSurvey(tracks, {{core::Vec2(50, 50), 0.0, 16.0, 0.55}}, 1, 90, next, {}, &merges);
  REQUIRE(tracks.size() == 1);
  REQUIRE(merges.size() == 1);
  CHECK(merges[0].into == ids[0]);
  CHECK(merges[0].from != ids[0]);
  CHECK(tracks[0].history.size() == 2);
  CHECK(tracks[0].history[0].survey == 0);
}
