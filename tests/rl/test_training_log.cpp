#include <catch2/catch.hpp>

#include "rl/training_log.hpp"
#include "train_fixture.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace shm;
using namespace shm::rl;
namespace fs = std::filesystem;

namespace {

UpdateLog logOf(std::int64_t update) {
  UpdateLog l;
  l.update = update;
  l.steps = 96 * update;
  l.mean_reward = update == 1 ? std::nan("") : 1.0 / 3;
  l.mean_length = 12;
  l.info["steps"] = 12.5;
  l.stats.policy_loss = -0.25;
  l.stats.epochs = 2;
  l.steps_per_second = 1000;
  l.eval.mean_reward = 2;
  l.eval.mean_length = 7;
  return l;
}

}  // namespace

TEST_CASE("the training log lays out one curve row per update and one evaluation row per evaluation", "[rl]") {
  const fs::path d = test::freshDir("shm_rl_test", "training_log");
  fs::create_directories(d);
  {
    TrainingLog log(d, {"steps"}, false, 0);
    log.update(logOf(1));
    log.evaluation(logOf(2), 3);
    log.update(logOf(2));
  }
  CHECK(test::slurp(TrainingLog::curvePath(d)) ==
        "update,steps,mean_reward,mean_length,mean_steps,policy_loss,value_loss,entropy_loss,approx_kl,clip_frac,"
        "explained_var,learning_rate,epochs,kickstart_coef,kickstart_loss,sps\n"
        "1,96,nan,12,12.5,-0.25,0,0,0,0,0,0,2,0,0,1000\n"
        "2,192,0.333333333,12,12.5,-0.25,0,0,0,0,0,0,2,0,0,1000\n");
  CHECK(test::slurp(TrainingLog::evalPath(d)) == "update,steps,episodes,mean_reward,mean_length\n2,192,3,2,7\n");

  // On resume only the rows the checkpoint covers stay; a half-written line goes too.
  { std::ofstream(TrainingLog::curvePath(d), std::ios::app) << "3,288,half"; }
  TrainingLog resumed(d, {"steps"}, true, 1);
  CHECK(test::slurp(TrainingLog::curvePath(d)).find("\n2,192") == std::string::npos);
  CHECK(test::slurp(TrainingLog::curvePath(d)).find("\n1,96,nan") != std::string::npos);
  CHECK(test::slurp(TrainingLog::curvePath(d)).find("half") == std::string::npos);
  CHECK(test::slurp(TrainingLog::evalPath(d)) == "update,steps,episodes,mean_reward,mean_length\n");
  TrainingLog fresh(d, {"steps"}, false, 0);
  CHECK(test::slurp(TrainingLog::curvePath(d)).find("\n1,") == std::string::npos);
  fs::remove_all(d);
}
