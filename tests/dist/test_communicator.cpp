// The communicator outside an MPI launch: a group of one in which every operation keeps its data.

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "dist/communicator.hpp"
#include "tool_args.hpp"

#include <array>
#include <string>
#include <vector>

using namespace shm;

using dist::test::Args;

TEST_CASE("without a launcher the communicator is one rank", "[dist]") {
  REQUIRE_FALSE(dist::Communicator::launched());
  Args a;
  dist::Communicator comm(a.argc, a.ptr);
  CHECK(comm.rank() == 0);
  CHECK(comm.size() == 1);
  CHECK(a.argc == 1);
  comm.barrier();
}

TEST_CASE("single-process reductions, broadcasts and gathers leave the data as it is", "[dist]") {
  Args a;
  dist::Communicator comm(a.argc, a.ptr);
  std::vector<float> f{1.5f, -2.0f, 3.25f};
  comm.allreduceSum(f);
  CHECK(f == std::vector<float>{1.5f, -2.0f, 3.25f});
  std::vector<double> d{1e300, -0.0, 7.0};
  comm.allreduceSum(d);
  CHECK(d == std::vector<double>{1e300, -0.0, 7.0});
  comm.broadcast(std::span<float>(f));
  CHECK(f[2] == 3.25f);
  std::string bytes("a\0b", 3);
  comm.broadcast(bytes);
  CHECK(bytes == std::string("a\0b", 3));
  CHECK(comm.gather("rank zero") == std::vector<std::string>{"rank zero"});
  CHECK(comm.gather("").size() == 1);
}

TEST_CASE("a broadcast from a rank outside the group is an error", "[dist]") {
  Args a;
  dist::Communicator comm(a.argc, a.ptr);
  std::vector<float> f{1.0f};
  CHECK_THROWS_AS(comm.broadcast(std::span<float>(f), 1), core::Error);
  std::string s = "x";
  CHECK_THROWS_WITH(comm.broadcast(s, -1), Catch::Contains("dist"));
}

TEST_CASE("two communicators in one process may coexist (nested tools, tests)", "[dist]") {
  Args a, b;
  dist::Communicator outer(a.argc, a.ptr);
  {
    dist::Communicator inner(b.argc, b.ptr);
    CHECK(inner.size() == outer.size());
  }
  CHECK(outer.size() == 1);
}
