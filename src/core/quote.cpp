#include "core/quote.hpp"

namespace shm::core {

namespace {

std::string cut(std::string_view value, std::size_t max_bytes, const char* quote) {
  if (value.size() <= max_bytes) return quote + std::string(value) + quote;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(value[end]) & 0xC0) == 0x80) --end;
  return quote + std::string(value.substr(0, end)) + "..." + quote + " (" + std::to_string(value.size()) + " bytes)";
}

}  // namespace

std::string quoted(std::string_view value, std::size_t max_bytes) { return cut(value, max_bytes, "'"); }

std::string clipped(std::string_view value, std::size_t max_bytes) { return cut(value, max_bytes, ""); }

}  // namespace shm::core
