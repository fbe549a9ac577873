#include "rl/env_mix.hpp"

#include "core/error.hpp"
#include "core/seed_mix.hpp"

#include <string>

namespace shm::rl {
namespace {

constexpr std::uint64_t kMemberStream = 0xE1A1;  // the member pick's own stream, apart from the episode's

}  // namespace

EnvMix::EnvMix(std::vector<Env*> members, std::vector<std::uint64_t> weights)
    : members_(std::move(members)), weights_(std::move(weights)) {
  if (members_.empty()) throw core::Error("env mix", "needs at least one member env");
  if (weights_.empty()) weights_.assign(members_.size(), 1);
  if (weights_.size() != members_.size())
    throw core::Error("env mix", std::to_string(weights_.size()) + " weights for " + std::to_string(members_.size()) +
                                     " members: give one per member");
  for (std::size_t i = 0; i < members_.size(); ++i) {
    if (!members_[i]) throw core::Error("env mix", "member " + std::to_string(i) + " is null");
    const Env& m = *members_[i];
    if (m.observationSize() != members_[0]->observationSize())
      throw core::Error("env mix", "member " + std::to_string(i) + " has observations of " +
                                       std::to_string(m.observationSize()) + " values, member 0 of " +
                                       std::to_string(members_[0]->observationSize()) +
                                       " (env.obs_window and env.obs_coarse must agree)");
    if (m.numActions() != members_[0]->numActions())
      throw core::Error("env mix", "member " + std::to_string(i) + " has " + std::to_string(m.numActions()) +
                                       " actions, member 0 " + std::to_string(members_[0]->numActions()));
    if (weights_[i] == 0) throw core::Error("env mix", "member " + std::to_string(i) + " has weight 0: weights are >= 1");
    total_weight_ += weights_[i];
  }
}

std::size_t EnvMix::memberOf(std::uint64_t seed) const {
  std::uint64_t r = core::mixSeed(seed, kMemberStream, 0) % total_weight_;
  std::size_t m = 0;
  while (r >= weights_[m]) r -= weights_[m++];
  return m;
}

Observation EnvMix::reset(std::uint64_t seed) {
  current_ = memberOf(seed);
  return members_[current_]->reset(seed);
}

StepResult EnvMix::step(int action) { return members_[current_]->step(action); }
ActionMask EnvMix::actionMask() const { return members_[current_]->actionMask(); }
int EnvMix::observationSize() const { return members_[0]->observationSize(); }
int EnvMix::numActions() const { return members_[0]->numActions(); }

}  // namespace shm::rl
