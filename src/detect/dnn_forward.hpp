#pragma once
// The crack net's inference through OpenCV's dnn module (issue 4: "a net can be built layer by
// layer from your trained weights ... measure both and keep the faster"). A cv::dnn::Net is put
// together from a trained nn::Sequential with LayerParams (Convolution, ReLU, Pooling, Flatten,
// InnerProduct) and the weights copied into its blobs; no model file or importer is involved.
// Measured by shm_bench ("detect_cnn"): the dnn path is the faster one on one core, so
// CnnDetector uses it by default (config::CnnBackend).

#include "nn/sequential.hpp"

#include <memory>

namespace shm::detect {

class DnnForward {
public:
  /// Builds the dnn net from `net`'s layers and weights (CPU, OpenCV's own backend). Throws
  /// core::Error("model", ...) for a layer kind it has no dnn counterpart for.
  explicit DnnForward(const nn::Sequential<float>& net);
  ~DnnForward();
  DnnForward(const DnnForward&) = delete;
  DnnForward& operator=(const DnnForward&) = delete;

  /// The net's outputs for a batch, in nn's layout (one column per sample): net.predict(x) up to
  /// float rounding. A dnn net keeps state between calls, so calls are serialised by a mutex.
  nn::Mat<float> predict(const nn::Mat<float>& x) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shm::detect
