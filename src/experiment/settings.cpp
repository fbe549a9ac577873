#include "experiment/settings.hpp"

namespace shm::experiment {
namespace {

template <typename Load>
Settings withPpo(Load load) {
  Settings s;
  static_cast<config::Settings&>(s) = load(ownedSections(s));
  return s;
}

}  // namespace

std::vector<config::Section> ownedSections(Settings& s) {
  return {{"ppo", [&s](config::SectionReader& r) { rl::visitFields(r, s.ppo); }},
          {"twin", [&s](config::SectionReader& r) {
             twin::visitFields(r, s.twin_growth);
             twin::visitFields(r, s.twin_tracker);
           }}};
}

Settings loadSettings(const std::string& path, const std::vector<config::Override>& overrides) {
  return withPpo([&](const std::vector<config::Section>& sections) { return config::loadSettings(path, overrides, sections); });
}

Settings parseSettings(const std::string& yaml, const std::string& origin, const std::vector<config::Override>& overrides) {
  return withPpo(
      [&](const std::vector<config::Section>& sections) { return config::parseSettings(yaml, origin, overrides, sections); });
}

}  // namespace shm::experiment
