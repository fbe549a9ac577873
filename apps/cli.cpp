#include "cli.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <stdexcept>

#include <unistd.h>

namespace shm::apps {
namespace {

const char* g_tool = "tool";

// Past this a message is cut (values in messages are cut to core::kQuoteMaxBytes where they are
// quoted; this holds for text from libraries too, CLI11's echo of a flag's value among them).
constexpr std::size_t kLineMaxBytes = 2000;

std::string oneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return core::clipped(s, kLineMaxBytes);
}

// Under mpirun every rank parses the same command line and fails alike: rank 0 says it once. The
// launchers' variables tell the rank before (and without) MPI_Init, which a tool may not reach.
bool quietRank() {
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* rank = std::getenv(var); rank && *rank) return std::string(rank) != "0";
  return false;
}

int internalFault(const char* tool, const std::string& what) {
  std::fprintf(stderr, "%s: internal fault: %s (please report it with the command line that caused it)\n", tool,
               oneLine(what).c_str());
  return kExitInternal;
}

/// An exception that escaped everything (a destructor, a noexcept function, another thread).
[[noreturn]] void onTerminate() {
  std::string what = "unhandled exception";
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      what = x.what();
    } catch (...) {
    }
  }
  internalFault(g_tool, what);
  std::fflush(stderr);
  _exit(kExitInternal);
}

}  // namespace

int fail(const char* tool, const std::string& msg) {
  std::fprintf(stderr, "%s: %s\n", tool, oneLine(msg).c_str());
  return kExitBadInput;
}

std::optional<int> parse(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return quietRank() ? kExitBadInput : fail(tool, e.what());
  }
  return std::nullopt;
}

namespace {

/// Results on stdout that did not all arrive (a full disk, a closed pipe) fail the run: core::Error.
void flushStdout() {
  errno = 0;
  std::cout.flush();
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && std::cout.good()) return;
  throw core::Error("stdout", std::string("cannot write the results: ") + (errno != 0 ? std::strerror(errno) : "a write failed"));
}

}  // namespace

int guard(const char* tool, const std::function<int()>& body, const std::function<bool()>& speak) {
  g_tool = tool;
  std::signal(SIGPIPE, SIG_IGN);
  std::set_terminate(onTerminate);
  try {
    const int code = body();
    if (code == 0) flushStdout();
    return code;
  } catch (const core::Error& e) {
    return speak() ? fail(tool, e.what()) : kExitBadInput;
  } catch (const std::bad_alloc&) {
    return speak() ? fail(tool, "out of memory (a setting asks for more than this machine has)") : kExitBadInput;
  } catch (const std::logic_error& e) {
    return speak() ? internalFault(tool, e.what()) : kExitInternal;
  } catch (const std::exception& e) {
    return speak() ? fail(tool, e.what()) : kExitBadInput;
  } catch (...) {
    return speak() ? internalFault(tool, "unknown exception") : kExitInternal;
  }
}

int guard(const char* tool, const std::function<int()>& body, bool speak) {
  return guard(tool, body, [speak] { return speak; });
}

const CLI::Validator kNonNegativeInteger(
    [](std::string& v) {
      errno = 0;
      const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
      if (!digits) return core::quoted(v) + " must be a whole number >= 0";
      std::strtoull(v.c_str(), nullptr, 10);
      if (errno == ERANGE)
        return core::clipped(v) + " is over " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
               " (2^64 - 1), the largest whole number it may be";
      return std::string();
    },
    "UINT");

const CLI::Validator kPositiveSeconds(
    [](std::string& v) {
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      // A year bounds it: longer is no study of a bridge's traffic, and 1e300 s would never end.
      constexpr double kYear_s = 365.0 * 86400.0;
      if (!v.empty() && *end == '\0' && std::isfinite(d) && d > 0 && d <= kYear_s) return std::string();
      return core::quoted(v) + " must be a positive number of seconds, at most 31536000 (one year)";
    },
    "SECONDS");

const CLI::Validator kNotADirectory(
    [](std::string& v) {
      std::error_code ec;
      if (!std::filesystem::is_directory(v, ec)) return std::string();
      return core::quoted(v) + " is a directory; give a YAML file";
    },
    "FILE");

std::vector<config::Override> runOverrides(const std::string& seed, const std::string& bridgeEdges, bool traci,
                                           bool gui) {
  std::vector<config::Override> o;
  if (!seed.empty()) o.push_back({"seed", seed, "--seed"});
  if (!bridgeEdges.empty()) o.push_back({"traffic.bridge_edges", "[" + bridgeEdges + "]", "--bridge-edges"});
  if (traci || gui) o.push_back({"traffic.backend", "traci", gui ? "--gui" : "--traci"});
  if (gui) o.push_back({"traffic.gui", "true", "--gui"});
  return o;
}

}  // namespace shm::apps
