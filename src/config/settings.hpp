#pragma once
// Every setting of a run, parsed once from YAML (see configs/default.yaml) and validated at load.

#include "config/deck.hpp"
#include "config/detect.hpp"
#include "config/env.hpp"
#include "config/limits.hpp"
#include "config/geo.hpp"
#include "config/section.hpp"
#include "config/traffic.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::config {

struct Settings {
  std::uint64_t seed = 1;       ///< master seed; every Rng derives from it
  std::string net;              ///< SUMO net; empty = the shipped bridge
  TrafficConfig traffic;
  DeckConfig deck;
  UavConfig uav;
  CameraConfig camera;
  CloseUpConfig closeup;        ///< the second look at a doubtful spot
  CrackConfig cracks;
  EnvConfig env;
  DetectConfig detect;
  LimitsConfig limits;
  GeoConfig geo;                ///< geo-reference of a net without a projection
};

/// One command-line value applied over the file: key path ("traffic.density"), YAML value text
/// ("high", "[a, b]"), and the flag it came from, which errors name instead of a file line.
struct Override {
  std::string key;
  std::string value;
  std::string flag;
};

/// Parses a YAML file over the defaults, then the overrides; `sections` read the top-level keys other
/// modules own (experiment::loadSettings passes rl's `ppo`). Throws core::Error("config", ...)
/// naming the file and line (or flag), key and value on a syntax error, an unknown key (with
/// the closest known key), a wrong type or an out-of-range value. An empty path means defaults.
Settings loadSettings(const std::string& path, const std::vector<Override>& overrides = {},
                      const std::vector<Section>& sections = {});

/// The keys of the YAML file `path` as overrides, in file order: the dotted key, its value as YAML
/// text and, as the flag, "path:line", so a value out of range is reported where the file gives it.
/// loadSettings(base, fileOverrides(top)) reads `base` with `top`'s keys laid over it (a bridge's
/// config over a training config). Throws core::Error("config", ...) naming the file on a read or
/// syntax error, a key given twice, or a top level that is not a mapping.
std::vector<Override> fileOverrides(const std::string& path);

/// The rules loading applies to one section, for settings built or changed in code: throws
/// core::Error("config", "<origin>: <full key> = <value> ...") for the first value out of its
/// range or against a rule with another key of the section, worded as at load. (PPO settings are
/// rl's: rl::validate.)
void validate(const TrafficConfig& traffic, const std::string& origin = "settings");
void validate(const DeckConfig& deck, const std::string& origin = "settings");
void validate(const UavConfig& uav, const std::string& origin = "settings");
void validate(const CameraConfig& camera, const std::string& origin = "settings");
void validate(const CloseUpConfig& closeup, const std::string& origin = "settings");
void validate(const CrackConfig& cracks, const std::string& origin = "settings");
void validate(const EnvConfig& env, const std::string& origin = "settings");
void validate(const DetectConfig& detect, const std::string& origin = "settings");
void validate(const LimitsConfig& limits, const std::string& origin = "settings");

/// Parses YAML text (for tests and inline configs); `origin` names it in messages.
Settings parseSettings(const std::string& yaml, const std::string& origin = "<inline>",
                       const std::vector<Override>& overrides = {}, const std::vector<Section>& sections = {});

}  // namespace shm::config
