#include "config/reader.hpp"

#include "core/checker.hpp"
#include "core/quote.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace shm::config {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

Reader::Reader(YAML::Node node, std::string path, std::string origin, const OverrideOrigins* overrides)
    : node_(std::move(node)), path_(std::move(path)), origin_(std::move(origin)), overrides_(overrides) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    fail("", "must be a mapping of keys to values");
}

std::string Reader::where(const YAML::Node& n, const std::string& key) const {
  if (overrides_) {
    auto it = overrides_->find(full(key));
    if (it != overrides_->end()) return it->second;
  }
  if (n && n.Mark().line >= 0) return origin_ + ":" + std::to_string(n.Mark().line + 1);
  if (node_ && node_.Mark().line >= 0) return origin_ + ":" + std::to_string(node_.Mark().line + 1);
  return origin_;
}

void Reader::fail(const std::string& key, const std::string& what) const {
  YAML::Node n = (node_ && node_.IsMap() && !key.empty()) ? node_[key] : node_;
  const std::string name = key.empty() ? path_ : full(key);
  throw core::Error("config", where(n, key) + ": " + name + " " + what);
}

YAML::Node Reader::scalar(const std::string& key) {
  known_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  YAML::Node n = node_[key];
  if (n && !n.IsScalar() && !n.IsNull()) fail(key, "must be a single value");
  return n;
}

Reader Reader::child(const std::string& key) {
  known_.insert(key);
  YAML::Node n = (node_ && node_.IsMap()) ? node_[key] : YAML::Node();
  return Reader(n, full(key), origin_, overrides_);
}

void Reader::number(const std::string& key, double& out, double lo, double hi, bool loOpen, bool hiOpen) {
  YAML::Node n = scalar(key);
  if (!n || n.IsNull()) return;
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "= " + core::quoted(n.Scalar()) + " is not a number");
  }
  if (!core::inRange(v, lo, hi, loOpen, hiOpen)) fail(key, "= " + core::clipped(n.Scalar()) + " is out of range " + core::rangeText(lo, hi, loOpen, hiOpen));
  out = v;
}

void Reader::integer(const std::string& key, int& out, int lo, int hi) {
  YAML::Node n = scalar(key);
  if (!n || n.IsNull()) return;
  long long v;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "= " + core::quoted(n.Scalar()) + " is not an integer");
  }
  if (v < lo || v > hi)
    fail(key, "= " + core::clipped(n.Scalar()) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  out = int(v);
}

void Reader::unsigned64(const std::string& key, std::uint64_t& out) {
  YAML::Node n = scalar(key);
  if (!n || n.IsNull()) return;
  const std::string& s = n.Scalar();
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    fail(key, "= " + core::quoted(s) + " is not a non-negative integer");
  // Digits only, so no sign or space: a value past the type is the one way strtoull can fail.
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE)
    fail(key, "= " + core::clipped(s) + " is out of range [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                  "] (2^64 - 1 is the largest)");
  out = v;
}

void Reader::boolean(const std::string& key, bool& out) {
  YAML::Node n = scalar(key);
  if (!n || n.IsNull()) return;
  try {
    out = n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "= " + core::quoted(n.Scalar()) + " is not true or false");
  }
}

void Reader::string(const std::string& key, std::string& out) {
  YAML::Node n = scalar(key);
  if (n && !n.IsNull()) out = n.Scalar();
}

void Reader::strings(const std::string& key, std::vector<std::string>& out) {
  known_.insert(key);
  if (!node_ || !node_.IsMap()) return;
  YAML::Node n = node_[key];
  if (!n || n.IsNull()) return;
  out.clear();
  if (n.IsScalar()) {
    std::stringstream ss(n.Scalar());
    for (std::string item; std::getline(ss, item, ',');)
      if (!item.empty()) out.push_back(item);
    return;
  }
  if (!n.IsSequence()) fail(key, "must be a list");
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(key, "must be a list of single values");
    out.push_back(item.Scalar());
  }
}

void Reader::integers(const std::string& key, std::vector<int>& out, int lo, int hi) {
  std::vector<std::string> items;
  strings(key, items);
  if (items.empty() && !(node_ && node_.IsMap() && node_[key])) return;
  if (items.empty()) fail(key, "must not be empty");
  out.clear();
  for (const auto& s : items) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0') fail(key, "has " + core::quoted(s) + ", not an integer");
    if (v < lo || v > hi)
      fail(key, "has " + core::clipped(s) + ", out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out.push_back(int(v));
  }
}

void Reader::choiceIndex(const std::string& key, int& out, const std::vector<std::string>& names) {
  YAML::Node n = scalar(key);
  if (!n || n.IsNull()) return;
  auto it = std::find(names.begin(), names.end(), n.Scalar());
  if (it == names.end()) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
    fail(key, "= " + core::quoted(n.Scalar()) + " must be one of " + list);
  }
  out = int(it - names.begin());
}

void Reader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (known_.count(key)) continue;
    std::string best;
    size_t bestD = SIZE_MAX;
    const size_t near = std::max<size_t>(3, key.size() / 2);
    for (const auto& k : known_) {
      // The length difference bounds the distance from below: a key far longer than every known
      // one (a pasted blob) suggests nothing, and is not compared letter by letter.
      const size_t gap = key.size() > k.size() ? key.size() - k.size() : k.size() - key.size();
      const size_t d = gap > near ? gap : editDistance(key, k);
      if (d < bestD) bestD = d, best = k;
    }
    std::string msg = "unknown key " + core::quoted(full(key));
    if (!best.empty() && bestD <= near) msg += " (did you mean '" + full(best) + "'?)";
    else if (!best.empty()) msg += " (known here: " + [&] {
      std::string l;
      for (const auto& k : known_) l += (l.empty() ? "" : ", ") + k;
      return l;
    }() + ")";
    std::string at = where(kv.first, key);
    throw core::Error("config", at + ": " + msg);
  }
}

}  // namespace shm::config
