#pragma once
// What every tool does with its command line and its failures: --help and --version exit 0; bad
// input, a missing file or a failed backend is one line "tool: what was wrong" and exit code 2; an
// internal fault (a broken invariant, an unknown exception) is one line asking for a report and exit
// code 3. No exception ends a tool by a signal, and a closed pipe or socket (SIGPIPE) is an error
// like any other instead of a silent death.

#include "config/settings.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shm::apps {

constexpr int kExitBadInput = 2;  ///< bad input, unreadable file, failed backend
constexpr int kExitInternal = 3;  ///< a fault in the tool itself: please report it

/// Prints "tool: msg" on stderr as one line (newlines inside `msg` become spaces, a message past
/// 2000 bytes is cut) and returns 2.
int fail(const char* tool, const std::string& msg);

/// Parses the command line; returns the exit code when the tool should stop (help, version, error).
/// Under mpirun a bad flag is said by rank 0 alone: every rank parses the same command line.
std::optional<int> parse(CLI::App& app, int argc, char** argv, const char* tool);

/// Runs a tool's work: ignores SIGPIPE, makes std::terminate print one line and exit 3, and turns
/// every exception escaping `body` into one line and exit 2 (std::exception) or 3 (std::logic_error,
/// anything else). Results on stdout that cannot all be written (a full disk) are exit 2 too. `speak`
/// false keeps the line to itself (MPI ranks other than 0: rank 0 reports).
int guard(const char* tool, const std::function<int()>& body, bool speak = true);
/// guard, asking `speak` at the failure whether this process reports it (an MPI rank that failed
/// alone, past the checks every rank makes alike, reports its own failure).
int guard(const char* tool, const std::function<int()>& body, const std::function<bool()>& speak);

/// Validator: a whole number >= 0 (a seed), so "-1" is refused instead of wrapping to 2^64 - 1.
extern const CLI::Validator kNonNegativeInteger;
/// Validator: a positive number of seconds, at most one year (not inf, not nan, not 1e300).
extern const CLI::Validator kPositiveSeconds;
/// Validator: a path that is not a directory (a YAML config); a missing file is the loader's to report.
extern const CLI::Validator kNotADirectory;

/// The overrides of the run-wide flags: --seed (if `seed` is not empty), --bridge-edges (a comma
/// list, if not empty), --traci and --gui (both select the TraCI backend; --gui also sumo-gui).
std::vector<config::Override> runOverrides(const std::string& seed, const std::string& bridgeEdges, bool traci,
                                           bool gui);

}  // namespace shm::apps
