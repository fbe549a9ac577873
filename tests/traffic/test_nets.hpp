#pragma once
// Small SUMO nets for the traffic tests, built by netconvert from inline plain XML into a fresh
// temporary folder, so the tests depend on no shipped scenario.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace shm::traffic::test {

/// A new empty folder under the system temp dir.
inline std::filesystem::path freshDir(const std::string& name) {
  std::string tmpl = (std::filesystem::temp_directory_path() / ("shm-test-" + name + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

inline void writeFile(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

/// Runs netconvert on <nodes>/<edges> bodies (and optional <types>) and returns the net path.
inline std::string netconvert(const std::filesystem::path& dir, const std::string& nodes, const std::string& edges,
                              const std::string& types = "") {
  writeFile(dir / "n.nod.xml", "<nodes>" + nodes + "</nodes>");
  writeFile(dir / "n.edg.xml", "<edges>" + edges + "</edges>");
  std::string cmd = "netconvert --offset.disable-normalization true --no-turnarounds true -n " + (dir / "n.nod.xml").string() +
                    " -e " + (dir / "n.edg.xml").string();
  if (!types.empty()) {
    writeFile(dir / "n.typ.xml", "<types>" + types + "</types>");
    cmd += " -t " + (dir / "n.typ.xml").string();
  }
  const std::string net = (dir / "n.net.xml").string();
  cmd += " -o " + net + " > " + (dir / "netconvert.log").string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netconvert failed: see " + (dir / "netconvert.log").string());
  return net;
}

/// A two-way road: 300 m approach, 400 m bridge (x 0..400, typed "bridge"), 300 m approach;
/// two 3.2 m lanes per direction, 100 km/h.
inline std::string straightBridgeNet(const std::filesystem::path& dir) {
  return netconvert(dir,
                    "<node id='a' x='-300' y='0'/><node id='b' x='0' y='0'/><node id='c' x='400' y='0'/>"
                    "<node id='d' x='700' y='0'/>",
                    "<edge id='ab' from='a' to='b' type='approach'/><edge id='bc' from='b' to='c' type='bridge'/>"
                    "<edge id='cd' from='c' to='d' type='approach'/><edge id='dc' from='d' to='c' type='approach'/>"
                    "<edge id='cb' from='c' to='b' type='bridge'/><edge id='ba' from='b' to='a' type='approach'/>",
                    "<type id='bridge' numLanes='2' speed='27.78'/><type id='approach' numLanes='2' speed='27.78'/>");
}

}  // namespace shm::traffic::test
