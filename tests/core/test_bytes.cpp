#include <catch2/catch.hpp>

#include "core/bytes.hpp"

using namespace shm::core;

TEST_CASE("bytes written are read back in order; reading past the end is the caller's error", "[core]") {
  ByteWriter w;
  w.put<std::uint32_t>(7);
  w.putString("abc");
  w.put<double>(0.5);
  const char raw[2] = {'x', 'y'};
  w.append(raw, 2);
  CHECK(w.bytes().size() == 4 + 8 + 3 + 8 + 2);
  CHECK(w.bytes().substr(0, 4) == std::string("\x07\0\0\0", 4));  // little-endian
  ByteReader r(w.bytes(), "test", "ran short");
  CHECK(r.get<std::uint32_t>() == 7);
  CHECK(r.getString() == "abc");
  CHECK(r.get<double>() == 0.5);
  CHECK(std::string(r.take(2), 2) == "xy");
  CHECK(r.atEnd());
  CHECK_THROWS_WITH(r.get<char>(), "test: ran short");

  ByteWriter lying;
  lying.put<std::uint64_t>(1000);  // a string length longer than what follows
  ByteReader s(lying.bytes(), "model", "'f': truncated");
  CHECK_THROWS_WITH(s.getString(), "model: 'f': truncated");
}
