#pragma once
// Little-endian byte packing for the learner's checkpoint state (counters, the current episode's
// actions, recent episode figures). The state travels as the `extra` bytes of an SHMNN checkpoint,
// whose checksum already guards it; the reader still checks every length so a malformed state fails
// with one clear core::Error("rl") instead of reading past the end.

#include "core/error.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace shm::rl {

class ByteWriter {
public:
  /// Appends the raw bytes of a trivially copyable value.
  template <class V>
  void put(V v) {
    static_assert(std::is_trivially_copyable_v<V>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  /// Appends a length-prefixed string.
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  const std::string& bytes() const { return bytes_; }

private:
  std::string bytes_;
};

class ByteReader {
public:
  explicit ByteReader(const std::string& bytes) : b_(bytes) {}
  /// Reads a value written by ByteWriter::put.
  template <class V>
  V get() {
    static_assert(std::is_trivially_copyable_v<V>);
    need(sizeof(V));
    V v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  /// Reads a string written by ByteWriter::putString.
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  /// True when every byte was consumed.
  bool atEnd() const { return pos_ == b_.size(); }

private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) throw core::Error("rl", "checkpoint state is truncated");
  }
  const std::string& b_;
  std::size_t pos_ = 0;
};

}  // namespace shm::rl
