#pragma once
// A value quoted in an error message, cut to a length a terminal line can hold: a 50 MB string in a
// config comes back as its first 200 bytes and its size, not as a 50 MB line.

#include <cstddef>
#include <string>
#include <string_view>

namespace shm::core {

/// Bytes of a value an error message quotes whole; longer values are cut.
constexpr std::size_t kQuoteMaxBytes = 200;

/// "'value'", or for a value over `max_bytes` "'<its first max_bytes bytes>...' (N bytes)", cut
/// before a UTF-8 continuation byte so no character is split.
std::string quoted(std::string_view value, std::size_t max_bytes = kQuoteMaxBytes);

/// As quoted() without the quotes, for a number: "123", or "<first max_bytes bytes>... (N bytes)".
std::string clipped(std::string_view value, std::size_t max_bytes = kQuoteMaxBytes);

}  // namespace shm::core
