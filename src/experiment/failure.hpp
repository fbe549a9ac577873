#pragma once
// A failure on one rank of an MPI run, as text that can cross to the others, so that every rank ends
// the same way: bad input or a failed backend (std::exception), out of memory (std::bad_alloc), or an
// internal fault (std::logic_error, or no std::exception at all). The tools turn the first two into
// exit code 2 and the last into 3 (apps/cli.hpp).

#include <exception>
#include <string>

namespace shm::experiment {

/// `e` as "<family>:<message>", family one of error, memory, internal.
std::string encodeFailure(std::exception_ptr e);

/// Throws `encoded` (from encodeFailure) again as its family's type: std::runtime_error,
/// std::bad_alloc or std::logic_error, with the original message.
[[noreturn]] void rethrowFailure(const std::string& encoded);

}  // namespace shm::experiment
