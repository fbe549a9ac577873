#include "core/checker.hpp"

#include <cmath>
#include <sstream>

namespace shm::core {

bool inRange(double v, double lo, double hi, bool loOpen, bool hiOpen) {
  return std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
}

std::string rangeText(double lo, double hi, bool loOpen, bool hiOpen) {
  std::ostringstream s;
  s << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
  return s.str();
}

void Checker::fail(const std::string& key, const std::string& what) const {
  throw core::Error("config", origin_ + ": " + (key.empty() ? path_ : full(key)) + " " + what);
}

void Checker::number(const std::string& key, double& v, double lo, double hi, bool loOpen, bool hiOpen) const {
  if (inRange(v, lo, hi, loOpen, hiOpen)) return;
  std::ostringstream s;
  s << "= " << v << " is out of range " << rangeText(lo, hi, loOpen, hiOpen);
  fail(key, s.str());
}

void Checker::integer(const std::string& key, int& v, int lo, int hi) const {
  if (v < lo || v > hi)
    fail(key, "= " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void Checker::integers(const std::string& key, std::vector<int>& v, int lo, int hi) const {
  if (v.empty()) fail(key, "must not be empty");
  for (int x : v)
    if (x < lo || x > hi)
      fail(key, "has " + std::to_string(x) + ", out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace shm::core
