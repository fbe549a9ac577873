// Fuzz target: the YAML config loader (config::parseSettings with rl's `ppo` section, as
// experiment::loadSettings passes it), as shm_cosim --config reads a file and then applies
// command-line values over it. Input: the YAML text, optionally followed by a NUL,
// one byte choosing the flag and that flag's value text. A config error is the expected outcome;
// any other exception or a sanitizer report is a finding.

#include "config/settings.hpp"
#include "core/error.hpp"
#include "fuzz_util.hpp"
#include "rl/ppo_config.hpp"

#include <array>

namespace {

// The keys the apps' flags write (apps/shm_cosim.cpp, apps/shm_train.cpp); their values are user text.
constexpr std::array<const char*, 8> kFlagKeys{"traffic.bridge_edges", "traffic.backend", "traffic.density",
                                               "traffic.fixed_count",  "cracks.count",    "cracks.false_count",
                                               "detect.detector",      "seed"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shm;
  const auto [yaml, flag] = fuzz::splitAtNul(data, size);
  std::vector<config::Override> overrides;
  if (!flag.empty())
    overrides.push_back({kFlagKeys[std::uint8_t(flag[0]) % kFlagKeys.size()], std::string(flag.substr(1)), "--flag"});
  try {
    rl::PpoConfig ppo;
    config::parseSettings(std::string(yaml), "fuzz.yaml", overrides,
                          {{"ppo", [&ppo](config::SectionReader& r) { rl::visitFields(r, ppo); }}});
  } catch (const core::Error&) {
  }
  return 0;
}
