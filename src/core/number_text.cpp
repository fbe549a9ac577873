#include "core/number_text.hpp"

#include <cstdio>

namespace shm::core {

namespace {

std::string print(const char* format, int digits, double v) {
  char buf[352];  // "%.*f" of the largest double at 17 digits still fits
  const int n = std::snprintf(buf, sizeof buf, format, digits, v);
  return std::string(buf, n > 0 && size_t(n) < sizeof buf ? size_t(n) : 0);
}

}  // namespace

std::string fixed(double v, int digits) { return print("%.*f", digits, v); }

std::string significant(double v, int digits) { return print("%.*g", digits, v); }

}  // namespace shm::core
