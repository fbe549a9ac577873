#include "traffic/sumo/sumo_call.hpp"

namespace shm::traffic::sumo {

const std::vector<std::string>& quietOptions() {
  static const std::vector<std::string> quiet = {"--no-step-log", "--no-warnings", "--duration-log.disable"};
  return quiet;
}

std::string firstLine(const std::string& message) {
  std::string t = message.substr(0, message.find('\n'));
  for (const char* prefix : {"Process Error", "Error: "})
    if (t.rfind(prefix, 0) == 0) t = t.substr(std::string(prefix).size());
  return t;
}

}  // namespace shm::traffic::sumo
