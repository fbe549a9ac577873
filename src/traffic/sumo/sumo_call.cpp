#include "traffic/sumo/sumo_call.hpp"

#include <cerrno>
#include <cstring>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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

void checkPortFree(int port) {
  if (port <= 0) return;
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;  // no socket to test with: SUMO will report it
  const int on = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // as SUMO binds: a closed run's TIME_WAIT is no conflict
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool bound = bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  const int err = errno;
  close(fd);
  if (!bound)
    throw core::Error("traffic", "TraCI: traffic.port = " + std::to_string(port) + " cannot be opened (" +
                                     std::strerror(err) + "); 0 picks a free port");
}

}  // namespace shm::traffic::sumo
