#pragma once
// Every setting of a run, parsed once from YAML (see configs/default.yaml) and validated at load.

#include "config/deck.hpp"
#include "config/detect.hpp"
#include "config/env.hpp"
#include "config/ppo.hpp"
#include "config/traffic.hpp"

#include <cstdint>
#include <string>

namespace shm::config {

struct Settings {
  std::uint64_t seed = 1;       ///< master seed; every Rng derives from it
  std::string net;              ///< SUMO net; empty = the shipped bridge
  TrafficConfig traffic;
  DeckConfig deck;
  UavConfig uav;
  CameraConfig camera;
  CrackConfig cracks;
  EnvConfig env;
  DetectConfig detect;
  PpoConfig ppo;
};

/// Parses a YAML file over the defaults. Throws core::Error("config", ...) naming the file,
/// line, key and value on a syntax error, an unknown key (with the closest known key),
/// a wrong type or an out-of-range value.
Settings loadSettings(const std::string& path);

/// Parses YAML text (for tests and inline configs); `origin` names it in messages.
Settings parseSettings(const std::string& yaml, const std::string& origin = "<inline>");

}  // namespace shm::config
