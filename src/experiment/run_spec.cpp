#include "experiment/run_spec.hpp"

#include "config/reader.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/quote.hpp"

#include <algorithm>

namespace shm::experiment {

const std::vector<RunSetting>& runSettings() {
  static const std::vector<RunSetting> spec = {
      {"--density", "density", "traffic.density", "traffic density (jam: a signal at every deck exit)",
       &config::densityNames(), [](const config::Settings& s) { return std::string(config::toString(s.traffic.density)); }},
      {"--incidents", "incidents", "traffic.incidents",
       "vehicles stopped in a deck lane per episode, traffic.incident_duration_s each", nullptr,
       [](const config::Settings& s) { return std::to_string(s.traffic.incidents); }},
      {"--cars", "cars", "traffic.fixed_count", "keep exactly N vehicles on the deck (paper: 2), -1: use the density",
       nullptr, [](const config::Settings& s) { return std::to_string(s.traffic.fixed_count); }},
      {"--cracks", "cracks", "cracks.count", "real cracks per episode (paper: 5 or 10)", nullptr,
       [](const config::Settings& s) { return std::to_string(s.cracks.count); }},
      {"--false-cracks", "false_cracks", "cracks.false_count", "false cracks per episode (paper: 0, 1, 2, 5)", nullptr,
       [](const config::Settings& s) { return std::to_string(s.cracks.false_count); }},
      {"--detector", "detector", "detect.detector", "crack detector", &config::detectorNames(),
       [](const config::Settings& s) { return std::string(config::toString(s.detect.kind)); }},
  };
  return spec;
}

const RunSetting* findRunSetting(const std::string& flagOrKeyword) {
  for (const RunSetting& s : runSettings())
    if (flagOrKeyword == s.flag || flagOrKeyword == s.keyword) return &s;
  return nullptr;
}

std::string helpText(const RunSetting& s) {
  std::string help = s.meaning;
  if (s.names) {
    help += ": ";
    for (size_t i = 0; i < s.names->size(); ++i) help += (i ? "|" : "") + (*s.names)[i];
  }
  return help + " (" + s.key + ", default " + s.value(config::Settings{}) + ")";
}

std::vector<config::Override> keywordOverrides(const std::vector<std::pair<std::string, std::string>>& keywords) {
  std::vector<config::Override> o;
  for (const auto& [keyword, value] : keywords) {
    if (const RunSetting* s = findRunSetting(keyword)) {
      o.push_back({s->key, value, keyword + "="});
      continue;
    }
    // A near miss of a run setting (densty=) is named as one; any other keyword is a config key,
    // which the loader checks and, if unknown, answers with the closest config key.
    if (keyword.find("__") == std::string::npos) {
      const RunSetting* closest = &runSettings().front();
      for (const RunSetting& s : runSettings())
        if (config::editDistance(keyword, s.keyword) < config::editDistance(keyword, closest->keyword)) closest = &s;
      if (config::editDistance(keyword, closest->keyword) <= 2)
        throw core::Error(keyword, core::quoted(keyword) + " is not a setting of the run; did you mean '" +
                                       closest->keyword + "'? (a config key is written with __ for its dots: "
                                       "env__max_steps=500 sets env.max_steps)");
    }
    std::string key = keyword;
    for (size_t at; (at = key.find("__")) != std::string::npos;) key.replace(at, 2, ".");
    o.push_back({key, value, core::clipped(keyword) + "="});
  }
  return o;
}

std::string shippedNet() { return SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml"; }

std::string resolveNet(const std::string& given, const config::Settings& settings, const std::string& where) {
  const std::string net = !given.empty() ? given : !settings.net.empty() ? settings.net : shippedNet();
  core::checkInputFile(net, where);
  return net;
}

}  // namespace shm::experiment
