#pragma once
// What the training tests of rl and dist share: a scratch folder, whole-file reads for byte
// comparisons, and the small PPO setting they train the gridworld with.

#include "rl/ppo_config.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace shm::rl::test {

/// An empty folder under the temp directory, unique per process: "<prefix>_<name>_<pid>".
inline std::filesystem::path freshDir(const std::string& prefix, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

/// The bytes of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// 2 x 16 hidden units, rollouts of 96 in minibatches of 32, 2 epochs at 1e-3: a gridworld run of a
/// few hundred steps takes milliseconds. Tests set what they exercise on top.
inline rl::PpoConfig smallPpoConfig() {
  rl::PpoConfig cfg;
  cfg.hidden = {16, 16};
  cfg.buffer = 96;
  cfg.minibatch = 32;
  cfg.epochs = 2;
  cfg.learning_rate = 1e-3;
  return cfg;
}

}  // namespace shm::rl::test
