#pragma once
// Parameter files. Layout (little-endian): magic "SHMNN", u32 version, u32 scalar bytes (4 or 8),
// u32 flags (bit 0: optimiser state follows), u32 network count; per network its input shape and per
// layer kind, config, output shape and tensor shapes; u64 + caller bytes (`extra`, e.g. a trainer's
// counters and Rng state); u64 payload length; payload = all parameters of all networks in
// flatParams() order, then (if flagged) Adam's step count and moments; u64 FNV-1a over everything
// after the magic. Loading checks magic, version, truncation, checksum and then that the file's
// architecture equals the receiving one, each failure a one-line core::Error("model", "'<file>': ...").
// Files are written to a temporary file in the same directory and renamed, so a reader never sees
// half a file and a crash mid-write leaves the old file intact.

#include "nn/adam.hpp"
#include "nn/sequential.hpp"

#include <string>
#include <vector>

namespace shm::nn {

inline constexpr std::uint32_t kParamFileVersion = 1;

/// Writes the networks' parameters, optionally Adam's state and caller bytes, atomically to `path`.
template <class T>
void saveModel(const std::string& path, const std::vector<const Sequential<T>*>& nets,
               const AdamState<T>* adam = nullptr, const std::string& extra = {});

/// Loads `path` into networks of the same architecture (values stored as float or double are both
/// accepted). When `adam` is given the file must hold optimiser state; when `extra` is given it
/// receives the caller bytes. On any error nothing is modified; the file must be a regular file of at
/// most core::kMaxModelBytes (core/input_file.hpp).
template <class T>
void loadModel(const std::string& path, const std::vector<Sequential<T>*>& nets, AdamState<T>* adam = nullptr,
               std::string* extra = nullptr);

/// One network's weights (the shipped-model format).
template <class T>
void saveParams(const std::string& path, const Sequential<T>& net) {
  saveModel<T>(path, {&net});
}
/// Loads one network's weights.
template <class T>
void loadParams(const std::string& path, Sequential<T>& net) {
  loadModel<T>(path, {&net});
}

/// Weights plus optimiser state, for resuming training exactly.
template <class T>
void saveCheckpoint(const std::string& path, const Sequential<T>& net, const Adam<T>& opt) {
  saveModel<T>(path, {&net}, &opt.state());
}
/// Restores weights and optimiser state saved by saveCheckpoint().
template <class T>
void loadCheckpoint(const std::string& path, Sequential<T>& net, Adam<T>& opt) {
  AdamState<T> s;
  loadModel<T>(path, {&net}, &s);
  opt.setState(std::move(s));
}

/// FNV-1a 64-bit hash of a byte range (the file checksum).
std::uint64_t fnv1a(const char* data, std::size_t size);

}  // namespace shm::nn
