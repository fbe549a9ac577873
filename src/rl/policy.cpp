#include "rl/policy.hpp"

#include "core/error.hpp"

namespace shm::rl {

int RandomPolicy::act(const Observation& /*obs*/, const ActionMask& mask, core::Rng& rng) {
  std::uint64_t valid = 0;
  for (bool m : mask) valid += m ? 1 : 0;
  if (valid == 0) throw core::Error("rl", "random policy: the action mask allows no action");
  std::uint64_t k = rng.index(valid);
  for (std::size_t a = 0; a < mask.size(); ++a)
    if (mask[a] && k-- == 0) return int(a);
  return -1;  // unreachable: k < valid
}

}  // namespace shm::rl
