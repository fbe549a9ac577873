#include "experiment/teacher.hpp"

#include "core/error.hpp"
#include "experiment/inspection_run.hpp"

namespace shm::experiment {
namespace {

PolicyKind teacherKind(const std::string& name) {
  for (PolicyKind k : {PolicyKind::Lawnmower, PolicyKind::Greedy, PolicyKind::QueueAware})
    if (name == toString(k)) return k;
  throw core::Error("config", "ppo.teacher = '" + name + "' must be empty (no teacher) or one of lawnmower, greedy, "
                              "queue-aware");
}

}  // namespace

void checkTeacher(const std::string& name) {
  if (!name.empty()) teacherKind(name);
}

MixTeacher::MixTeacher(const std::string& name, const MixBundle& mix) : mix_(*mix.env) {
  const PolicyKind kind = teacherKind(name);
  for (const EnvBundle& m : mix.members) rules_.push_back(makeRulePolicy(kind, *m.env));
}

int MixTeacher::act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) {
  return rules_.at(mix_.current())->act(obs, mask, rng);
}

}  // namespace shm::experiment
