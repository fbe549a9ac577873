#include "detect/dnn_forward.hpp"

#include "core/error.hpp"

#include <opencv2/dnn.hpp>

#include <mutex>
#include <string>

namespace shm::detect {

struct DnnForward::Impl {
  cv::dnn::Net net;
  nn::Shape input;
  int outputs = 0;
  std::mutex mutex;
};

namespace {

// A dense nn matrix (rows x cols, column-major) as a row-major blob of the given dims.
cv::Mat blobOf(const nn::Mat<float>& m, std::vector<int> dims) {
  cv::Mat b(int(dims.size()), dims.data(), CV_32F);
  float* p = b.ptr<float>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) *p++ = m(r, c);
  return b;
}

}  // namespace

DnnForward::DnnForward(const nn::Sequential<float>& net) : impl_(std::make_unique<Impl>()) {
  impl_->input = net.inputShape();
  impl_->outputs = net.outputShape().size();
  for (int i = 0; i < net.size(); ++i) {
    const nn::Layer<float>& layer = net.layer(i);
    const std::string kind = layer.kind();
    const std::vector<std::int64_t> c = layer.config();
    cv::dnn::LayerParams lp;
    lp.name = kind + "_" + std::to_string(i);
    if (kind == "conv2d") {
      // nn keeps weights as out x (in * k * k), each row laid out c, ky, kx: dnn's OIHW.
      const auto p = layer.params();
      const nn::Mat<float>& w = p[0]->value;
      const int out = int(c[0]), k = int(c[1]);
      lp.type = "Convolution";
      lp.set("num_output", out);
      lp.set("kernel_size", k);
      lp.set("stride", int(c[2]));
      lp.set("pad", int(c[3]));
      lp.set("bias_term", true);
      lp.blobs = {blobOf(w, {out, int(w.cols()) / (k * k), k, k}), blobOf(p[1]->value.transpose(), {1, out})};
    } else if (kind == "relu") {
      lp.type = "ReLU";
    } else if (kind == "maxpool2d") {
      lp.type = "Pooling";
      lp.set("pool", "max");
      lp.set("kernel_size", int(c[0]));
      lp.set("stride", int(c[1]));
      lp.set("ceil_mode", false);  // nn's floor output size
    } else if (kind == "globalavgpool") {
      lp.type = "Pooling";
      lp.set("pool", "ave");
      lp.set("global_pooling", true);
    } else if (kind == "flatten") {
      lp.type = "Flatten";  // nn's C x H x W order is dnn's NCHW order
    } else if (kind == "dense") {
      const auto p = layer.params();
      const nn::Mat<float>& w = p[0]->value;
      lp.type = "InnerProduct";
      lp.set("num_output", int(w.rows()));
      lp.set("bias_term", true);
      lp.set("axis", 1);
      lp.blobs = {blobOf(w, {int(w.rows()), int(w.cols())}), blobOf(p[1]->value.transpose(), {1, int(w.rows())})};
    } else {
      throw core::Error("model", "OpenCV dnn: no counterpart for a '" + kind + "' layer");
    }
    impl_->net.addLayerToPrev(lp.name, lp.type, lp);
  }
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

DnnForward::~DnnForward() = default;

nn::Mat<float> DnnForward::predict(const nn::Mat<float>& x) const {
  const nn::Shape s = impl_->input;
  if (x.rows() != s.size()) throw core::Error("nn", "dnn forward: input rows do not match the net's input " + s.str());
  // Each column of x is one sample in C x H x W order, so the matrix is already an NCHW blob.
  const int dims[4] = {int(x.cols()), s.c, s.h, s.w};
  const cv::Mat blob(4, dims, CV_32F, const_cast<float*>(x.data()));
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->net.setInput(blob);
  const cv::Mat out = impl_->net.forward();  // N x outputs, row-major
  if (out.total() != size_t(x.cols()) * size_t(impl_->outputs) || out.type() != CV_32F)
    throw core::Error("nn", "dnn forward: unexpected output of " + std::to_string(out.total()) + " values");
  nn::Mat<float> y(impl_->outputs, x.cols());
  const float* p = out.ptr<float>();
  for (Eigen::Index n = 0; n < x.cols(); ++n)
    for (int o = 0; o < impl_->outputs; ++o) y(o, n) = *p++;
  return y;
}

}  // namespace shm::detect
