#pragma once
// A settings section another module owns (rl's PPO settings): its struct and rules live in that
// module, which config must not include; config reads the section from the same YAML file and
// overrides as its own, through this interface, so its errors name file:line or the flag like
// every other key's, and the file's top level knows the key.

#include <functional>
#include <string>
#include <vector>

namespace shm::config {

/// The calls a section's rules make while reading (core::Checker has the same ones).
class SectionReader {
public:
  virtual ~SectionReader() = default;
  /// A number in [lo, hi] (open ends when the flags say so), stored if the key is present.
  virtual void number(const std::string& key, double& v, double lo, double hi, bool loOpen = false,
                      bool hiOpen = false) = 0;
  /// An integer in [lo, hi], stored if present.
  virtual void integer(const std::string& key, int& v, int lo, int hi) = 0;
  /// A non-empty list of integers, each in [lo, hi], stored if present.
  virtual void integers(const std::string& key, std::vector<int>& v, int lo, int hi) = 0;
  virtual void boolean(const std::string& key, bool& v) = 0;
  /// A string, stored if present.
  virtual void string(const std::string& key, std::string& v) = 0;
  /// Error naming the key's origin (file:line or --flag) and its full path.
  [[noreturn]] virtual void fail(const std::string& key, const std::string& what) const = 0;
};

/// The top-level key of a section read elsewhere, and the rules that read it.
struct Section {
  std::string key;                            ///< e.g. "ppo"
  std::function<void(SectionReader&)> read;   ///< reads every field; unknown keys are rejected after
};

}  // namespace shm::config
