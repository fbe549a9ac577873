#include "core/error.hpp"
#include "experiment/traffic_mix.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace shm;
using namespace shm::experiment;

namespace {

// A scripted source whose every frame holds `vehicles` footprints tagged with the frame's step, so a
// replay tells which recording and which offset it came from.
class Tagged final : public traffic::TrafficSource {
public:
  explicit Tagged(int vehicles) : vehicles_(vehicles) { fill(); }
  void advance(double seconds) override {
    steps_ += long(seconds / 0.5 + 0.5);
    fill();
  }
  double time() const override { return 0.5 * double(steps_); }
  const std::vector<traffic::Footprint>& footprints() const override { return now_; }
  double stepLength() const override { return 0.5; }

private:
  void fill() {
    now_.assign(size_t(vehicles_), traffic::Footprint{});
    for (auto& f : now_) f.id = std::to_string(steps_);
  }
  int vehicles_;
  long steps_ = 0;
  std::vector<traffic::Footprint> now_;
};

}  // namespace

TEST_CASE("a traffic mix names densities, fixed counts and incidents", "[experiment]") {
  const std::vector<TrafficVariant> mix = parseTrafficMix("none,jam,high+i4,c2");
  REQUIRE(mix.size() == 4);
  CHECK(mix[0].density == config::Density::None);
  CHECK(mix[1].density == config::Density::Jam);
  CHECK(mix[2].density == config::Density::High);
  CHECK(mix[2].incidents == 4);
  CHECK(mix[3].fixed_count == 2);
  CHECK(mix[3].incidents == 0);
  CHECK(mix[0].fixed_count == -1);
}

TEST_CASE("a bad traffic mix item is named with what is allowed", "[experiment]") {
  CHECK_THROWS_WITH(parseTrafficMix("high,rush"), Catch::Contains("'rush' must be a density"));
  CHECK_THROWS_WITH(parseTrafficMix("high+ix"), Catch::Contains("'high+ix': 'x' must be a whole number"));
  CHECK_THROWS_WITH(parseTrafficMix("c2+i1"), Catch::Contains("incidents need density flows"));
  CHECK_THROWS_WITH(parseTrafficMix("c-1"), Catch::Contains("must be a whole number in [0, 10000]"));
  CHECK_THROWS_AS(parseTrafficMix(""), core::Error);
}

TEST_CASE("a variant spreads its incidents over the whole recorded loop", "[experiment]") {
  config::TrafficConfig base;
  base.incident_window_s = 300;
  const config::TrafficConfig t = applyVariant(base, parseTrafficMix("low+i3")[0], 1800.0);
  CHECK(t.density == config::Density::Low);
  CHECK(t.incidents == 3);
  CHECK(t.incident_window_s == 1800.0);
  CHECK(applyVariant(base, parseTrafficMix("c6")[0], 1800.0).incident_window_s == 300.0);
}

TEST_CASE("episodes of a mix replay every recording, each fixed by its seed", "[experiment]") {
  std::vector<std::shared_ptr<const traffic::TrafficRecording>> recs;
  for (int vehicles : {1, 2, 3}) {
    Tagged src(vehicles);
    recs.push_back(std::make_shared<traffic::TrafficRecording>(src, 20.0));
  }
  const env::TrafficFactory factory = mixedFactory(recs);
  std::set<size_t> seen;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const auto a = factory(seed), b = factory(seed);
    REQUIRE(a->footprints().size() == b->footprints().size());
    CHECK(a->footprints()[0].id == b->footprints()[0].id);  // same recording, same offset
    CHECK(a->time() == 0.0);
    seen.insert(a->footprints().size());
  }
  CHECK(seen == std::set<size_t>{1, 2, 3});
}
