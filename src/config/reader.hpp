#pragma once
// Typed, validated reading of one YAML mapping. Private to the config module (it exposes
// yaml-cpp): every read names the full key path, the source line and the allowed values in
// its error, and finish() rejects keys nobody read, suggesting the closest known one.

#include "core/error.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace shm::config {

/// Where each overridden key came from (key path -> "--flag"), so errors name the flag.
using OverrideOrigins = std::map<std::string, std::string>;

class Reader {
public:
  Reader(YAML::Node node, std::string path, std::string origin, const OverrideOrigins* overrides);

  /// A nested mapping; absent key gives an empty reader (defaults stay).
  Reader child(const std::string& key);

  /// Reads a number in [lo, hi] (open ends when the flags say so) if the key is present.
  void number(const std::string& key, double& out, double lo, double hi, bool loOpen = false, bool hiOpen = false);
  /// Reads an integer in [lo, hi] if present.
  void integer(const std::string& key, int& out, int lo, int hi);
  /// Reads an unsigned 64-bit integer if present.
  void unsigned64(const std::string& key, std::uint64_t& out);
  void boolean(const std::string& key, bool& out);
  void string(const std::string& key, std::string& out);
  /// Reads a list of strings if present (a scalar "a,b" is split at commas).
  void strings(const std::string& key, std::vector<std::string>& out);
  /// Reads a list of integers, each in [lo, hi].
  void integers(const std::string& key, std::vector<int>& out, int lo, int hi);
  /// Reads one of `names` and stores its index.
  template <typename Enum>
  void choice(const std::string& key, Enum& out, const std::vector<std::string>& names) {
    int i = static_cast<int>(out);
    choiceIndex(key, i, names);
    out = static_cast<Enum>(i);
  }

  /// Throws for every present key that was not read, naming the closest known key.
  void finish() const;

  /// Error naming the key's origin (file:line or --flag) and the full key path.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
  void choiceIndex(const std::string& key, int& out, const std::vector<std::string>& names);
  YAML::Node scalar(const std::string& key);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string where(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  std::string origin_;
  const OverrideOrigins* overrides_;
  std::set<std::string> known_;
};

/// Levenshtein distance, for "did you mean" suggestions.
size_t editDistance(const std::string& a, const std::string& b);

}  // namespace shm::config
