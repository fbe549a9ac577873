#pragma once
// The layer interface. Layers hold only their parameters and gradients; activations live in the
// Sequential container, which hands each layer its own input and output back in backward(). That keeps
// forward() const (one network can serve inference from several places) and makes gradient checks of a
// single layer a matter of calling two functions.

#include "nn/tensor.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::nn {

template <class T>
class Layer {
public:
  virtual ~Layer() = default;

  /// Short kind name ("dense", "conv2d", ...), written to parameter files.
  virtual std::string kind() const = 0;
  /// Hyper-parameters that fix the layer's shapes (kernel, stride, ...), compared when loading weights.
  virtual std::vector<std::int64_t> config() const { return {}; }
  /// Shape of one input sample.
  Shape inShape() const { return in_; }
  /// Shape of one output sample.
  Shape outShape() const { return out_; }

  /// y = f(x) for a batch (x has inShape().size() rows); y is resized as needed.
  virtual void forward(const Mat<T>& x, Mat<T>& y) const = 0;
  /// Given x, y = f(x) and dL/dy: adds dL/dparams to the gradients when `param_grads`, and writes
  /// dL/dx to *dx when dx is not null.
  virtual void backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool param_grads) = 0;
  /// The layer's trainable tensors (empty for parameter-free layers).
  virtual std::vector<Param<T>*> params() { return {}; }
  /// Read-only view of the same tensors.
  std::vector<const Param<T>*> params() const {
    std::vector<const Param<T>*> out;
    for (Param<T>* p : const_cast<Layer*>(this)->params()) out.push_back(p);
    return out;
  }
  /// A deep copy (parameters and gradients included).
  virtual std::unique_ptr<Layer<T>> clone() const = 0;

protected:
  Layer(Shape in, Shape out) : in_(in), out_(out) {}

private:
  Shape in_, out_;
};

}  // namespace shm::nn
