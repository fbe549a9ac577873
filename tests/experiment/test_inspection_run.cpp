#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/inspection_run.hpp"
#include "../env/fixture.hpp"
#include "deck/crack_map.hpp"
#include "env/lawnmower.hpp"
#include "geo/geo_reference.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

using namespace shm;

namespace {
const std::string kBridge = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";

experiment::CellSpec emptyRoadCell(experiment::PolicyKind policy, int episodes) {
  experiment::CellSpec c;
  c.settings.traffic.backend = config::TrafficBackend::None;
  c.settings.traffic.density = config::Density::None;
  c.settings.cracks.count = 3;
  c.net = kBridge;
  c.policy = policy;
  c.episodes = episodes;
  return c;
}
}  // namespace

TEST_CASE("95 % intervals follow Student's t", "[experiment]") {
  auto m = experiment::meanCi({1.0, 2.0, 3.0});
  CHECK(m.mean == Approx(2.0));
  CHECK(m.half == Approx(4.303 * 1.0 / std::sqrt(3.0)).epsilon(1e-3));
  CHECK(experiment::meanCi({5.0}).half == 0.0);
}

TEST_CASE("episode seeds are shared by cells and differ by episode", "[experiment]") {
  CHECK(experiment::episodeSeed(1, 0) == experiment::episodeSeed(1, 0));
  CHECK(experiment::episodeSeed(1, 0) != experiment::episodeSeed(1, 1));
  CHECK(experiment::episodeSeed(1, 0) != experiment::episodeSeed(2, 0));
}

TEST_CASE("policies parse by name", "[experiment]") {
  CHECK(experiment::parsePolicy("lawnmower") == experiment::PolicyKind::Lawnmower);
  CHECK(experiment::parsePolicy("greedy") == experiment::PolicyKind::Greedy);
  CHECK_THROWS_WITH(experiment::parsePolicy("sweep"), Catch::Matchers::Contains("'sweep' must be one of random, lawnmower, ppo, greedy"));
}

TEST_CASE("progress moves within an episode, with the surveyed share of its cells", "[experiment]") {
  std::vector<double> seen;
  const auto r = experiment::runCell(emptyRoadCell(experiment::PolicyKind::Lawnmower, 2), {}, {}, {},
                                     [&](double episodes) { seen.push_back(episodes); });
  REQUIRE(seen.size() == size_t(r.episodes[0].metrics.steps + r.episodes[1].metrics.steps + 2));  // resets too
  CHECK(std::is_sorted(seen.begin(), seen.begin() + r.episodes[0].metrics.steps + 1));
  CHECK(seen.front() > 0.0);  // the base cell is complete after the reset's frame
  CHECK(seen.front() < 0.1);  // of the shipped bridge's 48 cells
  size_t within = 0;
  for (double x : seen) within += x > 0.3 && x < 0.7;
  CHECK(within > 10);  // not only the ends: the line moves during the survey
  CHECK(seen[size_t(r.episodes[0].metrics.steps)] == 1.0);  // the first survey done
  CHECK(seen.back() == 2.0);
}

TEST_CASE("a cell's summary holds the contract's fields and the episodes' figures", "[experiment]") {
  auto r = experiment::runCell(emptyRoadCell(experiment::PolicyKind::Lawnmower, 2));
  REQUIRE(r.episodes.size() == 2);
  auto j = experiment::summaryJson(r);
  for (const char* key : {"density", "cars", "false_cracks", "detector", "policy", "episodes", "mean_reward",
                          "mean_completion_time_s", "cracks_total", "cracks_detected", "false_detections", "coverage",
                          "pauses", "skips", "mean_vehicles_on_deck", "mean_occupancy"})
    CHECK(j.contains(key));
  CHECK(j["policy"] == "lawnmower");
  CHECK(j["episodes"] == 2);
  // Every count is a per-episode mean with its 95 % interval beside it.
  CHECK(j["cracks_total"].get<double>() == 3.0);
  CHECK(j["cracks_total_ci95"].get<double>() == 0.0);
  const auto& e0 = r.episodes[0].metrics;
  const auto& e1 = r.episodes[1].metrics;
  CHECK(j["false_detections"].get<double>() == Approx((e0.false_detections + e1.false_detections) / 2.0));
  CHECK(j["cracks_detected"].get<double>() == Approx((e0.cracks_detected + e1.cracks_detected) / 2.0));
  for (const char* key : {"cracks_detected", "false_detections", "pauses", "skips", "revisits", "coverage", "detection_recall"})
    CHECK(j.contains(std::string(key) + "_ci95"));
  CHECK(j["pauses"].get<double>() == 0.0);
  CHECK(j["mean_vehicles_on_deck"].get<double>() == 0.0);
  CHECK(j["completed_fraction"].get<double>() == 1.0);
  // Recall and the per-episode mean miss count per reason add up: found + missed = total.
  double missed = 0;
  for (const auto& [reason, n] : j["miss_reasons"].items()) missed += n.get<double>();
  CHECK(j["miss_reasons"].size() == size_t(deck::kMissReasonCount));
  CHECK(j["detection_recall"].get<double>() * 3.0 + missed == Approx(3.0));
  // The kinds of false report add up to the false reports.
  double falseReports = 0;
  for (const auto& [kind, n] : j["false_detection_kinds"].items()) falseReports += n.get<double>();
  CHECK(j["false_detection_kinds"].size() == 3);
  CHECK(falseReports == Approx(j["false_detections"].get<double>()));
  const double meanReward = (r.episodes[0].metrics.total_reward + r.episodes[1].metrics.total_reward) / 2;
  CHECK(j["mean_reward"].get<double>() == Approx(meanReward));
  // One CSV row per episode, as many columns as the header.
  const std::string rows = experiment::episodesCsvRows(r);
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 2);
  const std::string header = experiment::episodesCsvHeader();
  CHECK(std::count(header.begin(), header.end(), ',') == std::count(rows.begin(), rows.begin() + long(rows.find('\n')), ','));
}

TEST_CASE("the random policy takes longer than the lawnmower on the same decks", "[experiment][slow]") {
  auto lawn = experiment::runCell(emptyRoadCell(experiment::PolicyKind::Lawnmower, 2));
  auto rnd = experiment::runCell(emptyRoadCell(experiment::PolicyKind::Random, 2));
  CHECK(experiment::summaryJson(rnd)["mean_completion_time_s"].get<double>() >
        2.0 * experiment::summaryJson(lawn)["mean_completion_time_s"].get<double>());
}

namespace {

// FNV-1a, 64 bit: a fingerprint of an output's bytes.
std::uint64_t fingerprint(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

TEST_CASE("with the doubt band empty a survey under scripted traffic writes the outputs it wrote before close-ups", "[experiment]") {
  const auto deck = env::test::rectangleDeck(100, 60);
  experiment::CellSpec spec;
  static_cast<config::Settings&>(spec.settings) = env::test::smallSettings();
  // Every crack at least a pixel wide: how a sub-pixel crack's miss is named changed with close-ups.
  spec.settings.cracks.min_width_m = 0.16;
  spec.settings.cracks.max_width_m = 0.25;
  spec.settings.cracks.count = 6;
  spec.settings.cracks.false_count = 2;
  spec.settings.detect.canny.doubt_band = 0.0;
  spec.policy = experiment::PolicyKind::Lawnmower;
  env::InspectionEnv e(spec.settings, deck, env::test::laneTraffic(deck, 8),
                       std::make_shared<detect::CannyDetector>(spec.settings.detect.canny));
  env::LawnmowerPolicy mower(e);
  experiment::CellResult r{spec, {}};
  std::string misses, detections;
  const geo::GeoReference geo = geo::GeoReference::tangentPlane(spec.settings.geo);
  for (std::uint64_t seed : {5, 6, 7}) {
    r.episodes.push_back(env::runEpisode(e, mower, seed));
    misses += deck::missesCsv(e.misses());
    const std::vector<deck::Detection> map = env::crackMapDetections(r.episodes.back().detections);
    detections += deck::detectionsCsv(map, deck.frame) + deck::detectionsGeoJson(map, deck.frame, geo);
  }
  spec.episodes = 3;
  r.spec = spec;
  CHECK(r.episodes[0].metrics.pauses + r.episodes[1].metrics.pauses > 0);  // the traffic held the UAV
  CHECK(r.episodes[0].metrics.closeups == 0);
  // The fingerprints of these outputs as the code wrote them before it could take close-ups.
  CHECK(fingerprint(experiment::episodesCsvHeader() + experiment::episodesCsvRows(r)) == 0x0ac4cf499a247c3cULL);
  CHECK(fingerprint(experiment::summaryJson(r).dump(2)) == 0x0f4384046ae15ceeULL);
  CHECK(fingerprint(misses) == 0xeef59401f7044124ULL);
  CHECK(fingerprint(detections) == 0xf319582d461af471ULL);
}

TEST_CASE("a cell that takes close-ups writes their figures; summaries without them still read", "[experiment]") {
  experiment::CellResult r;
  r.spec.policy = experiment::PolicyKind::Lawnmower;
  REQUIRE(config::secondLook(r.spec.settings.detect));  // on by default
  env::EpisodeResult e;
  e.metrics.closeups = 2;
  e.metrics.closeup_time_s = 3.0;
  e.metrics.completion_time_s = 100.0;
  e.metrics.widths_measured = 4;
  e.metrics.width_error_sum = 0.8;
  e.metrics.widths_within_30pct = 3;
  r.episodes = {e};
  nlohmann::json j = experiment::summaryJson(r);
  CHECK(j["closeups"].get<double>() == 2.0);
  CHECK(j["closeup_time_s"].get<double>() == 3.0);
  CHECK(j["closeup_time_share"].get<double>() == Approx(0.03));
  CHECK(j["width_error"]["detections"] == 4);
  CHECK(j["width_error"]["mean_relative_error"].get<double>() == Approx(0.2));
  CHECK(j["width_error"]["within_30pct"].get<double>() == Approx(0.75));
  CHECK(j["miss_reasons"].contains("rejected_at_closeup"));
  CHECK_NOTHROW(experiment::checkSummary(j, "run 0"));
  const std::string row = experiment::episodesCsvRows(r, true);
  CHECK(row.substr(row.size() - 5) == ",2,3\n");
  CHECK(experiment::episodesCsvHeader(true).ends_with(",closeups,closeup_time_s\n"));
  // A summary from before close-ups: none of their figures, no rejected_at_closeup.
  nlohmann::json old = j;
  for (const char* k : {"closeups", "closeups_ci95", "closeup_time_s", "closeup_time_s_ci95", "closeup_time_share",
                        "closeup_time_share_ci95", "width_error"})
    old.erase(k);
  old["miss_reasons"].erase("rejected_at_closeup");
  CHECK_NOTHROW(experiment::checkSummary(old, "run 0"));
  j.erase("closeup_time_s");
  CHECK_THROWS_WITH(experiment::checkSummary(j, "run 0"), Catch::Matchers::Contains("'closeup_time_s' is missing"));
  // Without a band: none of them.
  r.spec.settings.detect.canny.doubt_band = 0.0;
  CHECK_FALSE(experiment::summaryJson(r).contains("closeups"));
  CHECK_FALSE(experiment::summaryJson(r)["miss_reasons"].contains("rejected_at_closeup"));
}
