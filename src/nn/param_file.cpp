#include "nn/param_file.hpp"

#include "core/atomic_file.hpp"
#include "core/bytes.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"

#include <cstring>
#include <sstream>

namespace shm::nn {
namespace {

constexpr char kMagic[5] = {'S', 'H', 'M', 'N', 'N'};

core::Error fileError(const std::string& path, const std::string& what) {
  return core::Error("model", "'" + path + "': " + what);
}

using Writer = core::ByteWriter;

// The file's reader: a truncated file names the file and its size.
class Reader : public core::ByteReader {
public:
  Reader(const std::string& bytes, const std::string& path)
      : core::ByteReader(bytes, "model", "'" + path + "': truncated (" + std::to_string(bytes.size()) + " bytes)") {}
  // Reads n stored scalars of `bytes` width each, converting to T.
  template <class T>
  Vec<T> getValues(Eigen::Index n, std::uint32_t bytes) {
    need(std::uint64_t(n) * bytes);
    const char* p = take(std::size_t(n) * bytes);
    Vec<T> v(n);
    if (bytes == 4) {
      Eigen::VectorXf f(n);
      std::memcpy(f.data(), p, std::size_t(n) * 4);
      v = f.cast<T>();
    } else {
      Eigen::VectorXd d(n);
      std::memcpy(d.data(), p, std::size_t(n) * 8);
      v = d.cast<T>();
    }
    return v;
  }
};

template <class T>
void putValues(Writer& w, const Vec<T>& v) {
  w.append(v.data(), std::size_t(v.size()) * sizeof(T));
}

// One layer as the file describes it; compared field by field against the receiving network.
struct LayerDesc {
  std::string kind;
  std::vector<std::int64_t> config;
  Shape in, out;
  std::vector<std::pair<std::int64_t, std::int64_t>> tensors;
  bool operator==(const LayerDesc&) const = default;
  std::string str() const {
    std::ostringstream os;
    os << kind << '(';
    for (std::size_t i = 0; i < config.size(); ++i) os << (i ? "," : "") << config[i];
    os << ") " << in.str() << " -> " << out.str();
    return os.str();
  }
};

struct NetDesc {
  Shape input;
  std::vector<LayerDesc> layers;
};

template <class T>
NetDesc describe(const Sequential<T>& net) {
  NetDesc d{net.inputShape(), {}};
  for (int i = 0; i < net.size(); ++i) {
    const Layer<T>& l = net.layer(i);
    LayerDesc ld{l.kind(), l.config(), l.inShape(), l.outShape(), {}};
    for (const Param<T>* p : l.params()) ld.tensors.emplace_back(p->value.rows(), p->value.cols());
    d.layers.push_back(std::move(ld));
  }
  return d;
}

void putShape(Writer& w, Shape s) {
  w.put<std::int32_t>(s.c);
  w.put<std::int32_t>(s.h);
  w.put<std::int32_t>(s.w);
}

Shape getShape(Reader& r) {
  Shape s;
  s.c = r.get<std::int32_t>();
  s.h = r.get<std::int32_t>();
  s.w = r.get<std::int32_t>();
  return s;
}

// Bounds a count read from the file before it sizes a container, so a corrupt count is reported as
// truncation instead of an allocation failure.
std::uint32_t getCount(Reader& r, std::uint32_t per_item_bytes) {
  const auto n = r.get<std::uint32_t>();
  r.need(std::uint64_t(n) * per_item_bytes);
  return n;
}

NetDesc readDesc(Reader& r) {
  NetDesc d{getShape(r), {}};
  const std::uint32_t layers = getCount(r, 4);
  for (std::uint32_t i = 0; i < layers; ++i) {
    LayerDesc l;
    const std::uint32_t len = getCount(r, 1);
    for (std::uint32_t k = 0; k < len; ++k) l.kind += r.get<char>();
    const std::uint32_t nc = getCount(r, 8);
    for (std::uint32_t k = 0; k < nc; ++k) l.config.push_back(r.get<std::int64_t>());
    l.in = getShape(r);
    l.out = getShape(r);
    const std::uint32_t nt = getCount(r, 16);
    for (std::uint32_t k = 0; k < nt; ++k) {
      const auto rows = r.get<std::int64_t>();
      l.tensors.emplace_back(rows, r.get<std::int64_t>());
    }
    d.layers.push_back(std::move(l));
  }
  return d;
}

void writeDesc(Writer& w, const NetDesc& d) {
  putShape(w, d.input);
  w.put<std::uint32_t>(std::uint32_t(d.layers.size()));
  for (const LayerDesc& l : d.layers) {
    w.put<std::uint32_t>(std::uint32_t(l.kind.size()));
    for (char c : l.kind) w.put<char>(c);
    w.put<std::uint32_t>(std::uint32_t(l.config.size()));
    for (auto v : l.config) w.put<std::int64_t>(v);
    putShape(w, l.in);
    putShape(w, l.out);
    w.put<std::uint32_t>(std::uint32_t(l.tensors.size()));
    for (auto [rows, cols] : l.tensors) {
      w.put<std::int64_t>(rows);
      w.put<std::int64_t>(cols);
    }
  }
}

// The first difference between the file's and the network's architecture, or "" if none.
std::string firstDifference(const NetDesc& file, const NetDesc& net, std::size_t index) {
  const std::string which = "network " + std::to_string(index) + ": ";
  if (!(file.input == net.input))
    return which + "input " + file.input.str() + " in the file, " + net.input.str() + " expected";
  if (file.layers.size() != net.layers.size())
    return which + std::to_string(file.layers.size()) + " layers in the file, " + std::to_string(net.layers.size()) +
           " expected";
  for (std::size_t i = 0; i < file.layers.size(); ++i)
    if (!(file.layers[i] == net.layers[i]))
      return which + "layer " + std::to_string(i) + " is " + file.layers[i].str() + " in the file, " +
             net.layers[i].str() + " expected";
  return "";
}

}  // namespace

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= std::uint8_t(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <class T>
void saveModel(const std::string& path, const std::vector<const Sequential<T>*>& nets, const AdamState<T>* adam,
               const std::string& extra) {
  Eigen::Index total = 0;
  for (const Sequential<T>* n : nets) total += n->numParams();
  if (adam && (adam->m.size() != total || adam->v.size() != total))
    throw fileError(path, "optimiser state has " + std::to_string(adam->m.size()) + " moments for " +
                              std::to_string(total) + " parameters");
  Writer w;
  w.append(kMagic, sizeof kMagic);
  w.put<std::uint32_t>(kParamFileVersion);
  w.put<std::uint32_t>(sizeof(T));
  w.put<std::uint32_t>(adam ? 1u : 0u);
  w.put<std::uint32_t>(std::uint32_t(nets.size()));
  for (const Sequential<T>* n : nets) writeDesc(w, describe(*n));
  w.putString(extra);
  const std::uint64_t payload = std::uint64_t(total) * sizeof(T) * (adam ? 3 : 1) + (adam ? 8 : 0);
  w.put<std::uint64_t>(payload);
  for (const Sequential<T>* n : nets) putValues(w, n->flatParams());
  if (adam) {
    w.put<std::int64_t>(adam->step);
    putValues(w, adam->m);
    putValues(w, adam->v);
  }
  const std::string& b = w.bytes();
  w.put<std::uint64_t>(fnv1a(b.data() + sizeof kMagic, b.size() - sizeof kMagic));
  core::writeFileAtomic(path, w.bytes());
}

template <class T>
void loadModel(const std::string& path, const std::vector<Sequential<T>*>& nets, AdamState<T>* adam,
               std::string* extra) {
  const std::string bytes = core::readInputFile(path, "model", core::kMaxModelBytes);
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw fileError(path, "not an SHMNN parameter file (bad magic)");
  Reader r(bytes, path);
  for (std::size_t i = 0; i < sizeof kMagic; ++i) r.get<char>();
  const auto version = r.get<std::uint32_t>();
  if (version != kParamFileVersion)
    throw fileError(path, "unsupported version " + std::to_string(version) + " (this build reads " +
                              std::to_string(kParamFileVersion) + ")");
  const auto scalar = r.get<std::uint32_t>();
  const auto flags = r.get<std::uint32_t>();
  if (scalar != 4 && scalar != 8) throw fileError(path, "bad scalar size " + std::to_string(scalar));
  const std::uint32_t count = getCount(r, 16);
  std::vector<NetDesc> descs;
  for (std::uint32_t i = 0; i < count; ++i) descs.push_back(readDesc(r));
  std::string extra_bytes = r.getString();
  const auto payload = r.get<std::uint64_t>();
  r.need(payload);
  if (bytes.size() - r.pos() - payload < 8) throw fileError(path, "truncated (no checksum)");
  const std::size_t end = r.pos() + payload;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + end, 8);
  if (bytes.size() > end + 8) throw fileError(path, "unexpected bytes after the checksum");
  if (stored != fnv1a(bytes.data() + sizeof kMagic, end - sizeof kMagic))
    throw fileError(path, "checksum mismatch (the file is corrupt)");

  // The file is intact; now it must fit the receiving networks.
  if (descs.size() != nets.size())
    throw fileError(path, "holds " + std::to_string(descs.size()) + " networks, " + std::to_string(nets.size()) +
                              " expected");
  Eigen::Index total = 0;
  for (std::size_t i = 0; i < nets.size(); ++i) {
    const std::string diff = firstDifference(descs[i], describe(*nets[i]), i);
    if (!diff.empty()) throw fileError(path, "architecture mismatch: " + diff);
    total += nets[i]->numParams();
  }
  const bool has_adam = flags & 1u;
  const std::uint64_t expect = std::uint64_t(total) * scalar * (has_adam ? 3 : 1) + (has_adam ? 8 : 0);
  if (payload != expect)
    throw fileError(path, "payload of " + std::to_string(payload) + " bytes, " + std::to_string(expect) + " expected");
  if (adam && !has_adam) throw fileError(path, "holds no optimiser state (a model file, not a checkpoint)");

  std::vector<Vec<T>> values;
  for (Sequential<T>* n : nets) values.push_back(r.getValues<T>(n->numParams(), scalar));
  AdamState<T> state;
  if (has_adam) {
    state.step = r.get<std::int64_t>();
    state.m = r.getValues<T>(total, scalar);
    state.v = r.getValues<T>(total, scalar);
  }
  for (std::size_t i = 0; i < nets.size(); ++i) nets[i]->setFlatParams(values[i]);
  if (adam) *adam = std::move(state);
  if (extra) *extra = std::move(extra_bytes);
}

template void saveModel<float>(const std::string&, const std::vector<const Sequential<float>*>&,
                               const AdamState<float>*, const std::string&);
template void saveModel<double>(const std::string&, const std::vector<const Sequential<double>*>&,
                                const AdamState<double>*, const std::string&);
template void loadModel<float>(const std::string&, const std::vector<Sequential<float>*>&, AdamState<float>*,
                               std::string*);
template void loadModel<double>(const std::string&, const std::vector<Sequential<double>*>&, AdamState<double>*,
                                std::string*);

}  // namespace shm::nn
