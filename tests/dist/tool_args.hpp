#pragma once
// The argc / argv a tool's main() hands to dist::Communicator, for tests that make one.

#include <array>
#include <string>

namespace shm::dist::test {

struct Args {
  std::string name = "test_dist";
  std::array<char*, 2> argv{name.data(), nullptr};
  int argc = 1;
  char** ptr = argv.data();
};

}  // namespace shm::dist::test
