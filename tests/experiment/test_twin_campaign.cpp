#include "experiment/twin_campaign.hpp"

#include <catch2/catch.hpp>

using namespace shm;

namespace {

twin::TrueCrack straight(int id, core::Vec2 from, double width_rate, double born_day) {
  twin::TrueCrack c;
  c.id = id;
  c.crack.spine = {{from, from + core::Vec2(10, 0)}};
  c.crack.length_m = 10;
  c.crack.width_m = 0.5;
  c.width_rate_per_year = width_rate;
  c.born_day = born_day;
  return c;
}

twin::Track track(int id, std::vector<int> surveys, double rate) {
  twin::Track t;
  t.id = id;
  for (int s : surveys) t.history.push_back({s, 90.0 * s, core::Vec2::Zero(), 0, 10, 0.5});
  t.width_rate_per_year = rate;
  t.width_sightings = int(surveys.size());
  return t;
}

}  // namespace

TEST_CASE("the campaign's score: identities kept and switched, new cracks, growth error", "[experiment]") {
  // Real cracks 0 and 1 from the start, 2 born at survey 2; the twin keeps 0 as one crack (id 10),
  // splits 1 over ids 11 and 12 (a switch), finds 2 as new (13) and makes a false new crack (14).
  const twin::TrueCrack a = straight(0, core::Vec2(0, 0), 0.5, 0), b = straight(1, core::Vec2(0, 50), 0.4, 0),
                        c = straight(2, core::Vec2(0, 100), 0.8, 180);
  std::vector<experiment::ScoredSurvey> surveys(3);
  for (int k = 0; k < 3; ++k) {
    surveys[size_t(k)].truth.day = 90.0 * k;
    surveys[size_t(k)].truth.cracks = {a, b};
  }
  surveys[2].truth.cracks.push_back(c);
  const auto add = [&](int k, core::Vec2 at, int id) {
    surveys[size_t(k)].centres.push_back(at);
    surveys[size_t(k)].lengths_m.push_back(10);
    surveys[size_t(k)].crack_ids.push_back(id);
  };
  for (int k = 0; k < 3; ++k) add(k, core::Vec2(5, 0.5), 10);
  add(0, core::Vec2(5, 50), 11);
  add(1, core::Vec2(5, 50), 12);
  add(2, core::Vec2(5, 100), 13);
  add(2, core::Vec2(300, 300), 14);
  const std::vector<twin::Track> tracks{track(10, {0, 1, 2}, 0.55), track(11, {0}, 0), track(12, {1}, 0),
                                        track(13, {2}, 0), track(14, {2}, 0)};
  const nlohmann::json j = experiment::trackingScore(surveys, tracks, 2.0);
  CHECK(j["real_cracks_found_in_2_or_more_surveys"] == 2);
  CHECK(j["identity_switch_fraction"].get<double>() == 0.5);
  CHECK(j["new_cracks_found"] == 1);
  CHECK(j["new_crack_recall"].get<double>() == 1.0);
  // Survey 1's id 12 is crack 1 seen before (not new), survey 2's id 14 is no crack.
  CHECK(j["false_new_cracks"] == 2);
  CHECK(j["false_new_cracks_per_survey"].get<double>() == 1.0);
  CHECK(j["growth_cracks"] == 1);
  CHECK(j["growth_rate_error"].get<double>() == Approx(0.1));
  CHECK(j["false_detections"] == 1);
}
