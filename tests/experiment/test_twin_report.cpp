#include "experiment/twin_report.hpp"

#include <catch2/catch.hpp>

using namespace shm;

TEST_CASE("the change report lists new and grown cracks and the cells overdue", "[experiment]") {
  twin::TwinSnapshot t;
  for (int k = 0; k < 3; ++k) {
    twin::SurveyRow s;
    s.id = k;
    s.date = twin::dateOf(twin::dayNumber("2026-01-01", "t") + 90 * k);
    s.day = 90.0 * k;
    t.surveys.push_back(s);
  }
  t.cells = {{0, 0, {}, {"complete", "complete", "complete"}},
             {1, 0, {}, {"complete", "given_up", "skipped"}},
             {2, 0, {}, {"given_up", "given_up", "unfinished"}}};
  twin::Track grown, fresh, old;
  grown.id = 0;
  grown.history = {{0, 0, core::Vec2(5, 5), 0, 8, 0.4}, {2, 180, core::Vec2(5, 5), 0, 8, 0.6}};
  fresh.id = 1;
  fresh.history = {{2, 180, core::Vec2(50, 5), 0, 5, 0.3}};
  old.id = 2;
  old.history = {{0, 0, core::Vec2(150, 5), 0, 5, 0.3}};
  old.state = twin::TrackState::NotSeen;
  t.cracks = {grown, fresh, old};
  const nlohmann::json j = experiment::twinChanges(t);
  REQUIRE(j["new_cracks"].size() == 1);
  CHECK(j["new_cracks"][0]["id"] == 1);
  REQUIRE(j["grown_cracks"].size() == 1);
  CHECK(j["grown_cracks"][0]["id"] == 0);
  CHECK(j["grown_cracks"][0]["previous_date"] == "2026-01-01");
  REQUIRE(j["overdue_cells"].size() == 2);
  CHECK(j["overdue_cells"][0]["col"] == 1);
  CHECK(j["overdue_cells"][0]["last_inspected"] == "2026-01-01");
  CHECK(j["overdue_cells"][0]["days_since_inspection"] == 180);
  CHECK(j["overdue_cells"][1]["last_inspected"].is_null());
  CHECK(j["cracks"].size() == 3);
}
