#include "rl/actor_critic.hpp"

#include "core/error.hpp"
#include "nn/models.hpp"
#include "rl/categorical.hpp"

#include <cmath>

namespace shm::rl {

template <class T>
ActorCritic<T>::ActorCritic(int obs_size, int num_actions, const std::vector<int>& hidden, core::Rng& rng)
    : actor_(nn::makeMlp<T>(obs_size, hidden, num_actions, 0.01, rng)),
      critic_(nn::makeMlp<T>(obs_size, hidden, 1, 1.0, rng)) {}

template <class T>
std::vector<nn::ParamRef<T>> ActorCritic<T>::params() {
  std::vector<nn::ParamRef<T>> p = actor_.params();
  for (const nn::ParamRef<T>& r : critic_.params()) p.push_back(r);
  return p;
}

template <class T>
nn::Vec<T> ActorCritic<T>::flatParams() const {
  nn::Vec<T> f(numParams());
  f << actor_.flatParams(), critic_.flatParams();
  return f;
}

template <class T>
void ActorCritic<T>::setFlatParams(const nn::Vec<T>& flat) {
  if (flat.size() != numParams())
    throw core::Error("nn", "actor-critic: " + std::to_string(flat.size()) + " values for " +
                                std::to_string(numParams()) + " parameters");
  actor_.setFlatParams(flat.head(actor_.numParams()));
  critic_.setFlatParams(flat.tail(critic_.numParams()));
}

template <class T>
nn::Vec<T> ActorCritic<T>::flatGrads() const {
  nn::Vec<T> f(numParams());
  f << actor_.flatGrads(), critic_.flatGrads();
  return f;
}

template <class T>
void ActorCritic<T>::setFlatGrads(const nn::Vec<T>& flat) {
  if (flat.size() != numParams())
    throw core::Error("nn", "actor-critic: " + std::to_string(flat.size()) + " gradients for " +
                                std::to_string(numParams()) + " parameters");
  actor_.setFlatGrads(flat.head(actor_.numParams()));
  critic_.setFlatGrads(flat.tail(critic_.numParams()));
}

template <class T>
void ActorCritic<T>::zeroGrads() {
  actor_.zeroGrads();
  critic_.zeroGrads();
}

template <class T>
ActStep ActorCritic<T>::act(const Observation& obs, const ActionMask& mask, core::Rng& rng, bool greedy) const {
  if (obs.size() != observationSize() || int(mask.size()) != numActions())
    throw core::Error("rl", "policy: observation of " + std::to_string(obs.size()) + " values / mask of " +
                                std::to_string(mask.size()) + " flags, the networks take " +
                                std::to_string(observationSize()) + " / " + std::to_string(numActions()));
  const nn::Mat<T> x = obs.cast<T>();
  MaskMatrix m(numActions(), 1);
  for (int a = 0; a < numActions(); ++a) m(a, 0) = mask[std::size_t(a)];
  const nn::Mat<T> logp = maskedLogSoftmax<T>(actor_.predict(x), m);
  int chosen = -1;
  if (greedy) {
    for (int a = 0; a < numActions(); ++a)
      if (m(a, 0) && (chosen < 0 || logp(a, 0) > logp(chosen, 0))) chosen = a;
  } else {
    // Inverse CDF in double; the last valid action absorbs rounding so a draw always lands.
    const double u = rng.uniform();
    double cum = 0;
    for (int a = 0; a < numActions(); ++a) {
      if (!m(a, 0)) continue;
      chosen = a;
      cum += std::exp(double(logp(a, 0)));
      if (u < cum) break;
    }
  }
  return {chosen, float(logp(chosen, 0)), float(critic_.predict(x)(0, 0))};
}

template <class T>
float ActorCritic<T>::value(const Observation& obs) const {
  if (obs.size() != observationSize())
    throw core::Error("rl", "critic: observation of " + std::to_string(obs.size()) + " values, the network takes " +
                                std::to_string(observationSize()));
  return float(critic_.predict(obs.cast<T>())(0, 0));
}

template class ActorCritic<float>;
template class ActorCritic<double>;

}  // namespace shm::rl
