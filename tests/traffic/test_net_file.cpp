#include "traffic/net_file.hpp"

#include "core/error.hpp"
#include "test_nets.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace shm;
namespace tt = shm::traffic::test;

TEST_CASE("net file check: a netconvert net passes, others fail with one line", "[traffic]") {
  const auto dir = tt::freshDir("netfile");
  const std::string net = tt::straightBridgeNet(dir);
  CHECK_NOTHROW(traffic::checkNetFile(net));
  const auto edges = traffic::readNetEdges(net);
  REQUIRE(edges.size() == 6);
  const auto bc = std::find_if(edges.begin(), edges.end(), [](const auto& e) { return e.id == "bc"; });
  REQUIRE(bc != edges.end());
  CHECK(bc->type == "bridge");
  CHECK(bc->from == "b");
  CHECK(bc->to == "c");
  CHECK(edges[0].type == "approach");
  const std::string other = (dir / "x.xml").string();
  tt::writeFile(other, "<?xml version='1.0'?><routes/>");
  CHECK_THROWS_WITH(traffic::checkNetFile(other), "net: '" + other + "' is not a SUMO network");
  tt::writeFile(other, "plain text");
  CHECK_THROWS_WITH(traffic::checkNetFile(other), "net: '" + other + "' is not a SUMO network");
  CHECK_THROWS_WITH(traffic::checkNetFile((dir / "none.xml").string()), "net: cannot read '" + (dir / "none.xml").string() + "': No such file or directory");
}
