#include "experiment/settings.hpp"

namespace shm::experiment {
namespace {

template <typename Load>
Settings withPpo(Load load) {
  Settings s;
  const config::Section ppo{"ppo", [&s](config::SectionReader& r) { rl::visitFields(r, s.ppo); }};
  static_cast<config::Settings&>(s) = load({ppo});
  return s;
}

}  // namespace

Settings loadSettings(const std::string& path, const std::vector<config::Override>& overrides) {
  return withPpo([&](const std::vector<config::Section>& sections) { return config::loadSettings(path, overrides, sections); });
}

Settings parseSettings(const std::string& yaml, const std::string& origin, const std::vector<config::Override>& overrides) {
  return withPpo(
      [&](const std::vector<config::Section>& sections) { return config::parseSettings(yaml, origin, overrides, sections); });
}

}  // namespace shm::experiment
