#pragma once
// Little-endian byte packing for the project's binary files (SHMNN parameter files, the trainer's
// checkpoint state): trivially copyable values as their raw bytes, strings with a u64 length
// prefix. The reader checks every length against what is left, so a malformed or truncated input
// fails with one core::Error (its `where` and message chosen by the caller) instead of reading past
// the end. x86-64 and AArch64 are little-endian, the only targets the files are written on.

#include "core/error.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace shm::core {

class ByteWriter {
public:
  /// Appends the raw bytes of a trivially copyable value.
  template <class V>
  void put(V v) {
    static_assert(std::is_trivially_copyable_v<V>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  /// Appends `size` raw bytes.
  void append(const void* data, std::size_t size) { bytes_.append(static_cast<const char*>(data), size); }
  /// Appends a u64 length, then the string's bytes.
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
  /// Reads `bytes` (which must outlive the reader); running short throws core::Error(where, truncated).
  ByteReader(const std::string& bytes, std::string where, std::string truncated)
      : b_(bytes), where_(std::move(where)), truncated_(std::move(truncated)) {}
  /// Reads a value written by ByteWriter::put.
  template <class V>
  V get() {
    static_assert(std::is_trivially_copyable_v<V>);
    V v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  /// Reads a string written by ByteWriter::putString.
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    return std::string(take(std::size_t(n)), std::size_t(n));
  }
  /// The next `n` bytes (valid while the input lives), moving past them.
  const char* take(std::size_t n) {
    need(n);
    const char* p = b_.data() + pos_;
    pos_ += n;
    return p;
  }
  /// Throws unless at least `n` bytes are left.
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) throw core::Error(where_, truncated_);
  }
  std::size_t pos() const { return pos_; }
  /// True when every byte was consumed.
  bool atEnd() const { return pos_ == b_.size(); }

private:
  const std::string& b_;
  std::string where_, truncated_;
  std::size_t pos_ = 0;
};

}  // namespace shm::core
