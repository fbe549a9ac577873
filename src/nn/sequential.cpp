#include "nn/sequential.hpp"

#include "core/error.hpp"

#include <sstream>
#include <utility>

namespace shm::nn {

template <class T>
Sequential<T>::Sequential(const Sequential& other) : input_(other.input_), frozen_(other.frozen_), lr_scale_(other.lr_scale_) {
  for (const auto& l : other.layers_) layers_.push_back(l->clone());
}

template <class T>
Sequential<T>& Sequential<T>::operator=(const Sequential& other) {
  if (this != &other) *this = Sequential(other);
  return *this;
}

template <class T>
void Sequential<T>::push(std::unique_ptr<Layer<T>> layer) {
  if (!(layer->inShape() == outputShape()))
    throw core::Error("nn", "layer " + std::to_string(size()) + " (" + layer->kind() + ") takes " +
                                layer->inShape().str() + " but the network gives " + outputShape().str());
  layers_.push_back(std::move(layer));
  frozen_.push_back(false);
  lr_scale_.push_back(1.0);
}

template <class T>
const Mat<T>& Sequential<T>::forward(const Mat<T>& x) {
  if (x.rows() != input_.size())
    throw core::Error("nn", "input has " + std::to_string(x.rows()) + " rows, network takes " + input_.str());
  acts_.resize(layers_.size() + 1);
  acts_[0] = x;
  for (std::size_t i = 0; i < layers_.size(); ++i) layers_[i]->forward(acts_[i], acts_[i + 1]);
  return acts_.back();
}

template <class T>
Mat<T> Sequential<T>::predict(const Mat<T>& x) const {
  if (x.rows() != input_.size())
    throw core::Error("nn", "input has " + std::to_string(x.rows()) + " rows, network takes " + input_.str());
  if (layers_.empty()) return x;
  // One buffer per layer position, kept per thread: repeated calls with the same batch size then
  // reuse their memory instead of faulting in fresh pages (see scratch.hpp), and const predict()
  // stays safe to call from several threads.
  thread_local std::vector<Mat<T>> acts;
  if (acts.size() < layers_.size()) acts.resize(layers_.size());
  layers_[0]->forward(x, acts[0]);
  for (std::size_t i = 1; i < layers_.size(); ++i) layers_[i]->forward(acts[i - 1], acts[i]);
  return acts[layers_.size() - 1];
}

template <class T>
void Sequential<T>::backward(const Mat<T>& dy, Mat<T>* dx) {
  if (acts_.size() != layers_.size() + 1 || dy.rows() != acts_.back().rows() || dy.cols() != acts_.back().cols())
    throw core::Error("nn", "backward() needs a gradient shaped like the output of the last forward()");
  // The lowest layer that wants parameter gradients: below it no input gradient is needed.
  int lowest = size();
  for (int i = 0; i < size(); ++i)
    if (!frozen_[std::size_t(i)] && !layers_[std::size_t(i)]->params().empty()) {
      lowest = i;
      break;
    }
  grad_ = dy;
  for (int i = size() - 1; i >= 0; --i) {
    const bool wants_dx = dx != nullptr || i > lowest;
    if (i < lowest && !wants_dx) break;
    Layer<T>& l = *layers_[std::size_t(i)];
    l.backward(acts_[std::size_t(i)], acts_[std::size_t(i) + 1], grad_, wants_dx ? &next_ : nullptr,
               !frozen_[std::size_t(i)]);
    if (!wants_dx) break;
    grad_.swap(next_);
  }
  if (dx) *dx = grad_;
}

template <class T>
void Sequential<T>::zeroGrads() {
  for (auto& l : layers_)
    for (Param<T>* p : l->params()) p->grad.setZero();
}

template <class T>
std::vector<ParamRef<T>> Sequential<T>::params() {
  std::vector<ParamRef<T>> out;
  for (std::size_t i = 0; i < layers_.size(); ++i)
    for (Param<T>* p : layers_[i]->params()) out.push_back({p, frozen_[i], lr_scale_[i]});
  return out;
}

template <class T>
Eigen::Index Sequential<T>::numParams() const {
  Eigen::Index n = 0;
  for (const auto& l : layers_)
    for (const Param<T>* p : std::as_const(*l).params()) n += p->value.size();
  return n;
}

template <class T>
Vec<T> Sequential<T>::flatParams() const {
  Vec<T> flat(numParams());
  Eigen::Index o = 0;
  for (const auto& l : layers_)
    for (const Param<T>* p : std::as_const(*l).params()) {
      flat.segment(o, p->value.size()) = p->value.reshaped();
      o += p->value.size();
    }
  return flat;
}

template <class T>
Vec<T> Sequential<T>::flatGrads() const {
  Vec<T> flat(numParams());
  Eigen::Index o = 0;
  for (const auto& l : layers_)
    for (const Param<T>* p : std::as_const(*l).params()) {
      flat.segment(o, p->grad.size()) = p->grad.reshaped();
      o += p->grad.size();
    }
  return flat;
}

template <class T>
void Sequential<T>::setFlatParams(const Vec<T>& flat) {
  if (flat.size() != numParams())
    throw core::Error("nn", "setFlatParams: " + std::to_string(flat.size()) + " values for " +
                                std::to_string(numParams()) + " parameters");
  Eigen::Index o = 0;
  for (auto& l : layers_)
    for (Param<T>* p : l->params()) {
      p->value.reshaped() = flat.segment(o, p->value.size());
      o += p->value.size();
    }
}

template <class T>
void Sequential<T>::setFlatGrads(const Vec<T>& flat) {
  if (flat.size() != numParams())
    throw core::Error("nn", "setFlatGrads: " + std::to_string(flat.size()) + " values for " +
                                std::to_string(numParams()) + " parameters");
  Eigen::Index o = 0;
  for (auto& l : layers_)
    for (Param<T>* p : l->params()) {
      p->grad.reshaped() = flat.segment(o, p->grad.size());
      o += p->grad.size();
    }
}

template <class T>
void Sequential<T>::freeze(int first, int last, bool frozen) {
  if (first < 0 || last > size() || first > last)
    throw core::Error("nn", "freeze: layer range [" + std::to_string(first) + ", " + std::to_string(last) +
                                ") outside a network of " + std::to_string(size()) + " layers");
  for (int i = first; i < last; ++i) frozen_[std::size_t(i)] = frozen;
}

template <class T>
void Sequential<T>::setLearningRateScale(int first, int last, double scale) {
  if (first < 0 || last > size() || first > last)
    throw core::Error("nn", "learning-rate scale: layer range [" + std::to_string(first) + ", " + std::to_string(last) +
                                ") outside a network of " + std::to_string(size()) + " layers");
  if (!(scale >= 0.0)) throw core::Error("nn", "learning-rate scale must be >= 0, got " + std::to_string(scale));
  for (int i = first; i < last; ++i) lr_scale_[std::size_t(i)] = scale;
}

template <class T>
void Sequential<T>::copyLayersFrom(const Sequential& other, int first, int last) {
  if (first < 0 || first > last || last > size() || last > other.size())
    throw core::Error("nn", "copyLayersFrom: layer range [" + std::to_string(first) + ", " + std::to_string(last) +
                                ") outside the networks");
  for (int i = first; i < last; ++i) {
    const Layer<T>& src = other.layer(i);
    Layer<T>& dst = layer(i);
    if (src.kind() != dst.kind() || !(src.inShape() == dst.inShape()) || !(src.outShape() == dst.outShape()) ||
        src.config() != dst.config())
      throw core::Error("nn", "copyLayersFrom: layer " + std::to_string(i) + " differs (" + src.kind() + " " +
                                  src.inShape().str() + " vs " + dst.kind() + " " + dst.inShape().str() + ")");
    auto from = src.params();
    auto to = dst.params();
    for (std::size_t k = 0; k < to.size(); ++k) to[k]->value = from[k]->value;
  }
}

template <class T>
std::string Sequential<T>::describe() const {
  std::ostringstream os;
  for (int i = 0; i < size(); ++i) {
    const Layer<T>& l = layer(i);
    os << i << ' ' << l.kind();
    for (auto v : l.config()) os << ' ' << v;
    Eigen::Index n = 0;
    for (const Param<T>* p : l.params()) n += p->value.size();
    os << "  " << l.inShape().str() << " -> " << l.outShape().str() << "  " << n << " params"
       << (frozen(i) ? "  frozen" : "") << '\n';
  }
  return os.str();
}

template class Sequential<float>;
template class Sequential<double>;

}  // namespace shm::nn
