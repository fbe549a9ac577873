#pragma once
// The check half of the settings rules, for settings built in code. Each section's rules are written
// once over a template reader (config/load.cpp, rl/ppo_config.hpp): config's Reader applies them to
// YAML as it reads, naming file and line; Checker applies the same calls to values already in a
// struct, naming `origin`. Its interface mirrors the Reader's.

#include "core/error.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::core {

/// True when v lies in [lo, hi], each end open when its flag says so (NaN and infinities never).
bool inRange(double v, double lo, double hi, bool loOpen, bool hiOpen);
/// "[lo, hi]", "(lo, hi]", ... as range errors print it.
std::string rangeText(double lo, double hi, bool loOpen, bool hiOpen);

class Checker {
public:
  Checker(std::string path, std::string origin) : path_(std::move(path)), origin_(std::move(origin)) {}

  Checker child(const std::string& key) const { return Checker(full(key), origin_); }
  void number(const std::string& key, double& v, double lo, double hi, bool loOpen = false, bool hiOpen = false) const;
  void integer(const std::string& key, int& v, int lo, int hi) const;
  void integers(const std::string& key, std::vector<int>& v, int lo, int hi) const;
  template <typename Enum>
  void choice(const std::string& key, Enum& v, const std::vector<std::string>& names) const {
    if (int(v) < 0 || size_t(v) >= names.size()) fail(key, "= " + std::to_string(int(v)) + " is not a known choice");
  }
  // Any value of these types is allowed; they exist so the rules read the same for both.
  void unsigned64(const std::string&, std::uint64_t&) const {}
  void boolean(const std::string&, bool&) const {}
  void string(const std::string&, std::string&) const {}
  void strings(const std::string&, std::vector<std::string>&) const {}
  void finish() const {}

  /// Error naming the origin and the full key path, worded like Reader::fail.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  std::string path_;
  std::string origin_;
};

}  // namespace shm::core
