#pragma once
// The project's single exception type. Every message starts with the subsystem it comes from
// ("config", "net", "traffic", ...), so a user sees one line naming what was wrong.

#include <stdexcept>
#include <string>

namespace shm::core {

class Error : public std::runtime_error {
public:
  /// `where` names the subsystem, `what` the offending thing and value: Error("config", "ppo.clip ...").
  Error(std::string where, const std::string& what)
      : std::runtime_error(where + ": " + what), where_(std::move(where)) {}

  /// The subsystem prefix the error was raised with.
  const std::string& where() const noexcept { return where_; }

private:
  std::string where_;
};

}  // namespace shm::core
