#include <catch2/catch.hpp>

#include "nn/scratch.hpp"

#include <thread>

using namespace shm::nn;

TEST_CASE("scratch slots are separate, reuse their memory and are per thread", "[nn]") {
  auto a = detail::scratch<float>(0, 100, 10);
  auto b = detail::scratch<float>(1, 100, 10);
  a.setConstant(1.0f);
  b.setConstant(2.0f);
  CHECK(a.sum() == 1000.0f);
  // A smaller request reuses the same block rather than allocating a new one.
  const float* first = a.data();
  CHECK(detail::scratch<float>(0, 10, 10).data() == first);
  const float* other = nullptr;
  std::thread([&] { other = detail::scratch<float>(0, 100, 10).data(); }).join();
  CHECK(other != first);
}
