#include "core/error.hpp"
#include "env/action.hpp"
#include "env/observation.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

namespace {

// A grid and per-cell state vectors the encoder points into.
struct World {
  deck::Grid grid;
  std::vector<char> surveyable, complete, crack, queued, given_up;
  std::vector<std::uint8_t> traffic;

  World(int cols, int rows) : grid{10.0, cols, rows} {
    const size_t n = size_t(cols * rows);
    surveyable.assign(n, 1);
    complete.assign(n, 0);
    crack.assign(n, 0);
    queued.assign(n, 0);
    given_up.assign(n, 0);
    traffic.assign(n, 0);
  }
  GridState at(deck::Cell uav, int pauses = 0) const {
    return {&grid, &surveyable, &complete, &crack, &traffic, &queued, &given_up, uav, pauses, 200, 0.25, -1};
  }
};

}  // namespace

TEST_CASE("observation size is fixed whatever the grid size", "[env]") {
  const ObservationLayout layout{5, 4};
  CHECK(layout.size() == 5 * 25 + 5 + 4 + 16);
  for (auto [cols, rows] : {std::pair{1, 1}, {3, 2}, {8, 6}, {40, 3}}) {
    const World w(cols, rows);
    const Eigen::VectorXf o = encodeObservation(layout, w.at({0, 0}));
    CHECK(o.size() == layout.size());
    CHECK(o.minCoeff() >= 0.f);
    CHECK(o.maxCoeff() <= 1.f);
  }
}

TEST_CASE("the window is egocentric: channels land at the neighbour's offset", "[env]") {
  World w(8, 6);
  const deck::Cell uav{3, 2};
  w.complete[size_t(w.grid.index({2, 2}))] = 1;  // left
  w.crack[size_t(w.grid.index({3, 3}))] = 1;     // up
  w.traffic[size_t(w.grid.index({5, 0}))] = 1;   // two right, two down: the window corner
  w.queued[size_t(w.grid.index({3, 2}))] = 1;    // the UAV's cell
  w.surveyable[size_t(w.grid.index({1, 4}))] = 0;
  const ObservationLayout layout{5, 4};
  const Eigen::VectorXf o = encodeObservation(layout, w.at(uav));
  const auto at = [&](int channel, int dx, int dy) { return o[channel * 25 + (dy + 2) * 5 + (dx + 2)]; };
  CHECK(at(1, -1, 0) == 1.f);
  CHECK(at(1, 0, 0) == 0.f);
  CHECK(at(2, 0, 1) == 1.f);
  CHECK(at(3, 2, -2) == 1.f);
  CHECK(at(4, 0, 0) == 1.f);
  CHECK(at(0, -2, 2) == 0.f);  // (1, 4) is off the deck
  CHECK(at(0, 2, 2) == 1.f);
  CHECK(o.segment(0, 125).sum() == Approx(24 + 1 + 1 + 1 + 1));
}

TEST_CASE("cells outside the grid read as zero in every channel", "[env]") {
  const World w(3, 2);
  const Eigen::VectorXf o = encodeObservation({5, 4}, w.at({0, 0}));
  const auto onDeck = [&](int dx, int dy) { return o[(dy + 2) * 5 + (dx + 2)]; };
  CHECK(onDeck(0, 0) == 1.f);
  CHECK(onDeck(2, 1) == 1.f);
  CHECK(onDeck(-1, 0) == 0.f);
  CHECK(onDeck(0, -1) == 0.f);
  CHECK(onDeck(0, 2) == 0.f);
  CHECK(o.segment(0, 25).sum() == Approx(6));
}

TEST_CASE("scalars: position s_t pause counter and coverage", "[env]") {
  World w(5, 3);
  w.traffic[size_t(w.grid.index({4, 1}))] = 1;
  const Eigen::VectorXf o = encodeObservation({3, 2}, w.at({4, 1}, 50));
  const int s = kWindowChannels * 9;
  CHECK(o[s + 0] == Approx(1.0));   // col 4 of 0..4
  CHECK(o[s + 1] == Approx(0.5));   // row 1 of 0..2
  CHECK(o[s + 2] == 1.f);           // traffic under the UAV
  CHECK(o[s + 3] == Approx(0.25));  // 50 / 200
  CHECK(o[s + 4] == Approx(0.25));
  CHECK(encodeObservation({3, 2}, w.at({0, 0}, 999))[s + 3] == 1.f);  // capped
}

TEST_CASE("the way to work is one flag for its first move, none without a way", "[env]") {
  World w(5, 3);
  GridState s = w.at({2, 1});
  const ObservationLayout layout{3, 2};
  const int way = kWindowChannels * 9 + kScalarFeatures;
  CHECK(encodeObservation(layout, s).segment(way, kWayFeatures).sum() == 0.f);
  s.way = int(Action::Left);
  const Eigen::VectorXf o = encodeObservation(layout, s);
  CHECK(o.segment(way, kWayFeatures).sum() == 1.f);
  CHECK(o[way + int(Action::Left)] == 1.f);
}

TEST_CASE("the coarse map pools unfinished work so far cells can be found", "[env]") {
  World w(8, 6);
  for (size_t i = 0; i < w.complete.size(); ++i) w.complete[i] = 1;
  w.complete[size_t(w.grid.index({7, 5}))] = 0;  // the far corner
  w.complete[size_t(w.grid.index({0, 0}))] = 0;
  w.complete[size_t(w.grid.index({1, 0}))] = 0;
  w.surveyable[size_t(w.grid.index({1, 1}))] = 0;  // block (0, 0) holds cols 0-1, rows 0-1: 3 on deck
  const ObservationLayout layout{3, 4};
  const Eigen::VectorXf o = encodeObservation(layout, w.at({0, 0}));
  const Eigen::VectorXf map = o.tail(16);
  CHECK(map[15] == Approx(0.5));  // block (3, 3): row 5 (5 * 4 / 6 = 3), cols 6-7
  CHECK(map[0] == Approx(2.0 / 3.0));
  CHECK(map.sum() == Approx(0.5 + 2.0 / 3.0));
}

TEST_CASE("a coarse map larger than the grid leaves empty blocks at zero", "[env]") {
  const World w(2, 1);
  const Eigen::VectorXf map = encodeObservation({1, 4}, w.at({0, 0})).tail(16);
  CHECK(map.sum() == Approx(2.0));  // two blocks hold one unfinished cell each
}

TEST_CASE("a cell given up for traffic reads as done in the window and the pooled map", "[env]") {
  const ObservationLayout layout{5, 4};
  World w(8, 6);
  const deck::Cell uav{3, 2};
  const size_t lost = size_t(w.grid.index({3, 3}));  // up
  w.given_up[lost] = 1;
  const int plane = 25, up = 3 * 5 + 2;
  CHECK(encodeObservation(layout, w.at(uav))[1 * plane + up] == 1.f);
  // With every other cell complete, the given-up one leaves no work at all.
  std::fill(w.complete.begin(), w.complete.end(), 1);
  w.complete[lost] = 0;
  const int coarse = kWindowChannels * plane + kScalarFeatures + kWayFeatures;
  CHECK(encodeObservation(layout, w.at(uav)).segment(coarse, 16).maxCoeff() == 0.f);
  w.given_up[lost] = 0;
  CHECK(encodeObservation(layout, w.at(uav)).segment(coarse, 16).maxCoeff() > 0.f);
}
