#pragma once
// What every tool does with its command line: --help and --version exit 0, and any bad input is
// one line "tool: what was wrong" with exit code 2.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace shm::apps {

/// Prints "tool: msg" on stderr and returns the bad-input exit code, 2.
inline int fail(const char* tool, const std::string& msg) {
  std::fprintf(stderr, "%s: %s\n", tool, msg.c_str());
  return 2;
}

/// Parses the command line; returns the exit code when the tool should stop (help, version, error).
inline std::optional<int> parse(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(tool, e.what());
  }
  return std::nullopt;
}

}  // namespace shm::apps
