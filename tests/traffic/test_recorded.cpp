#include "traffic/recorded.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::traffic;

namespace {

// One vehicle more on the deck every step; after `frames` frames it ends as `End` says.
template <class End>
class Scripted final : public TrafficSource {
public:
  explicit Scripted(int frames) : frames_(frames) {}
  void advance(double) override {
    if (++step_ >= frames_) throw End("fcd", "the script ran out");
    now_.push_back({"v" + std::to_string(step_), "car", {}, 1.0});
  }
  double time() const override { return 0.5 * step_; }
  const std::vector<Footprint>& footprints() const override { return now_; }
  double stepLength() const override { return 0.5; }

private:
  int frames_;
  int step_ = 0;
  std::vector<Footprint> now_;
};

}  // namespace

TEST_CASE("a recording keeps every step and loops from the seeded start frame", "[traffic]") {
  Scripted<RecordingEnded> src(100);
  auto rec = std::make_shared<const TrafficRecording>(src, 2.0);  // 4 frames: 0..3 vehicles
  REQUIRE(rec->frames() == 4);
  CHECK(rec->meanVehicles() == Approx(1.5));
  auto view = recordedFactory(rec)(6);  // starts at frame 6 % 4 = 2
  CHECK(view->time() == 0.0);
  CHECK(view->footprints().size() == 2);
  view->advance(1.0);  // two steps: frame 4 = frame 0
  CHECK(view->footprints().empty());
  CHECK(view->time() == Approx(1.0));
}

TEST_CASE("a recording ends where its source's recording ends, and only there", "[traffic]") {
  Scripted<RecordingEnded> replay(3);
  CHECK(TrafficRecording(replay, 60.0).frames() == 3);
  // Any other error of the same subsystem is a fault to report, not an end of data.
  Scripted<core::Error> broken(3);
  CHECK_THROWS_AS(TrafficRecording(broken, 60.0), core::Error);
}
