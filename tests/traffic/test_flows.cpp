#include "traffic/flows.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

using namespace shm;

namespace {
traffic::RoadEdge edge(std::string id, std::string from, std::string to, std::vector<std::string> succ, int lanes = 2) {
  return traffic::RoadEdge{std::move(id), std::move(from), std::move(to), lanes, 100.0, std::move(succ), {}};
}
// Two-way road a-b-c-d with the bridge between b and c, U-turn connections at b and c.
std::vector<traffic::RoadEdge> twoWay() {
  return {edge("ab", "a", "b", {"bc", "ba"}), edge("bc", "b", "c", {"cd", "cb"}), edge("cd", "c", "d", {}),
          edge("dc", "d", "c", {"cb"}),        edge("cb", "c", "b", {"ba", "bc"}), edge("ba", "b", "a", {})};
}
}  // namespace

TEST_CASE("bridge routes run through every bridge direction from an approach to an approach", "[traffic]") {
  const auto routes = traffic::bridgeRoutes(twoWay(), {"bc", "cb"});
  REQUIRE(routes.size() == 2);
  CHECK(routes[0].edges == std::vector<std::string>{"ab", "bc", "cd"});
  CHECK(routes[1].edges == std::vector<std::string>{"dc", "cb", "ba"});
  CHECK(routes[0].first_bridge == 1);
  CHECK(routes[0].last_bridge == 1);
  CHECK(routes[0].lanes == 2);
}

TEST_CASE("a corridor follows a chain of bridge edges and skips U-turns", "[traffic]") {
  const std::vector<traffic::RoadEdge> net = {edge("in", "a", "b", {"b1"}), edge("b1", "b", "c", {"b2", "b1r"}),
                                              edge("b2", "c", "d", {"out"}),  edge("out", "d", "e", {}),
                                              edge("b1r", "c", "b", {})};
  const auto routes = traffic::bridgeRoutes(net, {"b1", "b2", "b1r"});
  REQUIRE(routes.size() == 2);
  CHECK(routes[0].edges == std::vector<std::string>{"in", "b1", "b2", "out"});
  CHECK(routes[1].edges == std::vector<std::string>{"b1r"});  // reached only by a U-turn: a corridor of its own
}

TEST_CASE("route XML has the type mix, deck routes and one flow per lane", "[traffic]") {
  traffic::FlowSpec spec;
  spec.vph_per_lane = 900;
  const std::string xml = traffic::routesXml(traffic::bridgeRoutes(twoWay(), {"bc", "cb"}), spec);
  CHECK(xml.find("<vType id=\"bus\" vClass=\"bus\" length=\"12\" width=\"2.5\"") != std::string::npos);
  CHECK(xml.find("<route id=\"shm.r0\" edges=\"ab bc cd\"/>") != std::string::npos);
  CHECK(xml.find("<route id=\"shm.r0.deck\" edges=\"bc\"/>") != std::string::npos);
  CHECK(xml.find("id=\"shm.r1.l1\"") != std::string::npos);
  CHECK(xml.find("probability=\"0.25\" departLane=\"0\"") != std::string::npos);
  spec.vph_per_lane = 0;
  CHECK(traffic::routesXml(traffic::bridgeRoutes(twoWay(), {"bc"}), spec).find("<flow") == std::string::npos);
  spec.vph_per_lane = 4000;
  CHECK_THROWS_AS(traffic::routesXml({}, spec), core::Error);
  spec.vph_per_lane = 100;
  spec.mix = {0, 0, 0, 0};
  CHECK_THROWS_AS(traffic::routesXml({}, spec), core::Error);
}

TEST_CASE("no flow starts on a lane closed to the mix: shoulders and emergency lanes", "[traffic]") {
  // A highway carriageway: hard shoulder 0 and inner shoulder 3 admit only emergency vehicles,
  // lane 2 of the approach is a bus lane.
  auto net = twoWay();
  const std::vector<std::vector<std::string>> shoulders{{"emergency", "authority"}, {}, {}, {"emergency"}};
  for (auto& e : net) {
    e.lanes = 4;
    e.lane_classes = shoulders;
  }
  net[0].lane_classes[2] = {"bus"};
  traffic::FlowSpec spec;
  spec.vph_per_lane = 900;
  const auto routes = traffic::bridgeRoutes(net, {"bc", "cb"});
  CHECK(traffic::openLanes(routes[0], spec.mix) == std::vector<int>{1, 2});
  const std::string xml = traffic::routesXml(routes, spec);
  CHECK(xml.find("id=\"shm.r0.l0\"") == std::string::npos);
  CHECK(xml.find("id=\"shm.r0.l3\"") == std::string::npos);
  const auto departLane = [&](const std::string& flow) {
    const size_t at = xml.find("<flow id=\"" + flow + "\"");
    if (at == std::string::npos) return std::string("none");
    const size_t from = xml.find("departLane=\"", at) + 12;
    return xml.substr(from, xml.find('"', from) - from);
  };
  CHECK(departLane("shm.r0.l1") == "1");
  CHECK(departLane("shm.r0.l2") == "free");  // the entry edge's lane 2 is a bus lane
  CHECK(departLane("shm.r1.l2") == "2");
  config::VehicleMix busesOnly{0, 0, 0, 1};
  CHECK(traffic::laneOpen(net[0].lane_classes, 2, busesOnly));
  CHECK_FALSE(traffic::laneOpen(net[0].lane_classes, 2, spec.mix));
  CHECK(traffic::laneOpen({}, 2, spec.mix));  // no permissions known: open
}

TEST_CASE("exit routes, the edge after the deck alone, only when asked for", "[traffic]") {
  traffic::FlowSpec spec;
  spec.vph_per_lane = 900;
  const auto routes = traffic::bridgeRoutes(twoWay(), {"bc", "cb"});
  CHECK(traffic::routesXml(routes, spec).find(".exit") == std::string::npos);
  spec.exit_routes = true;
  const std::string xml = traffic::routesXml(routes, spec);
  CHECK(xml.find("<route id=\"shm.r0.exit\" edges=\"cd\"/>") != std::string::npos);
  CHECK(xml.find("<route id=\"shm.r1.exit\" edges=\"ba\"/>") != std::string::npos);
}
