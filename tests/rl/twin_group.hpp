#pragma once
// A fake rl::Collective for the data-parallel code paths in one process: rank 0 of two ranks that
// hold the very same data, so a sum over the group is twice the local value. With `drift` the
// parameters it receives from "rank 0" after the start differ from its own, as if a rank had
// computed otherwise.

#include "rl/collective.hpp"

#include <span>
#include <string>
#include <vector>

namespace shm::rl::test {

class TwinGroup final : public Collective {
public:
  explicit TwinGroup(bool drift = false) : drift_(drift) {}
  int rank() const override { return 0; }
  int size() const override { return 2; }
  void allreduceSum(std::span<float> v) const override {
    for (float& x : v) x *= 2;
  }
  void allreduceSum(std::span<double> v) const override {
    for (double& x : v) x *= 2;
    ++double_sums;
  }
  void broadcast(std::span<float> v) const override {
    if (v.size() > 1 && broadcasts_++ > 0 && drift_) v[0] += 1e-3f;  // the first is the start's
  }
  std::vector<std::string> gather(const std::string& b) const override { return {b, b}; }

  mutable int double_sums = 0;  ///< allreduceSum calls on doubles (statistics, not gradients)

private:
  bool drift_;
  mutable int broadcasts_ = 0;
};

}  // namespace shm::rl::test
