// shm_train_cnn: writes the synthetic crack image set (--make-dataset) in the public
// "Concrete Crack Images for Classification" layout.

#include "core/error.hpp"
#include "detect/synthetic.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

using namespace shm;

namespace {

int fail(const std::string& msg) {
  std::fprintf(stderr, "shm_train_cnn: %s\n", msg.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shm_train_cnn: synthetic crack image sets for the CNN detector"};
  app.set_version_flag("--version", "shm_train_cnn " SHM_VERSION);
  std::string makeDataset;
  int images = 2000;
  std::uint64_t seed = 1;
  bool quiet = false;
  app.add_option("--make-dataset", makeDataset, "write a synthetic set to DIR/Positive and DIR/Negative")->required();
  app.add_option("--images", images, "images in the set, half of them with cracks")->check(CLI::Range(2, 10000000));
  app.add_option("--seed", seed, "seed: the same seed writes the same images");
  app.add_flag("--quiet", quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }
  try {
    detect::writeSyntheticDataset(makeDataset, images, seed, quiet);
    std::cout << nlohmann::json{{"dataset", makeDataset}, {"images", images}, {"seed", seed}}.dump() << std::endl;
    return 0;
  } catch (const core::Error& e) {
    return fail(e.what());
  }
}
