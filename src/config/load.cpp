// YAML -> Settings. Each section's rules list its keys with the allowed range once, over a
// template reader: Reader applies them while reading YAML (errors name file:line or the flag),
// Checker to settings built in code (config::validate). Downstream code trusts the structs.

#include "core/checker.hpp"
#include "core/input_file.hpp"
#include "core/quote.hpp"
#include "config/reader.hpp"
#include "config/settings.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

namespace shm::config {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxInt = std::numeric_limits<int>::max();

const std::vector<std::string> kDensities = {"none", "low", "medium", "high", "jam"};
const std::vector<std::string> kBackends = {"libsumo", "traci", "fcd", "none"};
const std::vector<std::string> kRunAhead = {"auto", "on", "off"};
const std::vector<std::string> kDetectors = {"canny", "cnn"};
const std::vector<std::string> kCloseUpMethods = {"zoom", "descend"};

template <typename R>
void read(R r, TrafficConfig& t) {
  r.choice("density", t.density, kDensities);
  auto flow = r.child("flow_per_lane_vph");
  for (size_t i = 0; i < kDensities.size(); ++i) flow.number(kDensities[i], t.flow_per_lane_vph[i], 0, 3600);
  flow.finish();
  // Jam is a bottleneck, not more demand: its flow is not ordered against the free-flow levels.
  for (size_t i = 1; i < size_t(Density::Jam); ++i)
    if (t.flow_per_lane_vph[i] < t.flow_per_lane_vph[i - 1])
      flow.fail(kDensities[i], "must not be below " + kDensities[i - 1] + "'s flow");
  auto mix = r.child("vehicle_mix");
  mix.number("passenger", t.mix.passenger, 0, 1);
  mix.number("van", t.mix.van, 0, 1);
  mix.number("truck", t.mix.truck, 0, 1);
  mix.number("bus", t.mix.bus, 0, 1);
  if (t.mix.passenger + t.mix.van + t.mix.truck + t.mix.bus <= 0) mix.fail("", "shares must not all be 0");
  mix.finish();
  r.integer("fixed_count", t.fixed_count, -1, 10000);
  r.number("step_length_s", t.step_length_s, 0.0, 10.0, true);
  r.number("warmup_s", t.warmup_s, 0.0, 86400.0);
  r.number("max_speed_mps", t.max_speed_mps, 0.0, 100.0, true);
  r.choice("backend", t.backend, kBackends);
  r.boolean("gui", t.gui);
  if (t.gui && t.backend != TrafficBackend::Traci) r.fail("gui", "needs backend traci");
  r.string("fcd_input", t.fcd_input);
  if (t.backend == TrafficBackend::Fcd && t.fcd_input.empty()) r.fail("fcd_input", "must name a file when backend is fcd");
  r.string("fcd_output", t.fcd_output);
  r.strings("bridge_edges", t.bridge_edges);
  r.number("shoulder_m", t.shoulder_m, 0.0, 50.0);
  r.number("occupancy_resolution_m", t.occupancy_resolution_m, 0.0, 10.0, true);
  r.integer("port", t.port, 0, 65535);
  r.number("step_timeout_s", t.step_timeout_s, 0.0, 86400.0);
  r.number("jam_cycle_s", t.jam_cycle_s, 0.0, 86400.0, true);
  r.number("jam_red_s", t.jam_red_s, 0.0, t.jam_cycle_s, false, true);
  r.integer("incidents", t.incidents, 0, 100);
  auto incident = r.child("incident_duration_s");
  incident.number("min", t.incident_min_s, 0.0, 86400.0, true);
  incident.number("max", t.incident_max_s, t.incident_min_s, 86400.0);
  incident.finish();
  r.number("incident_window_s", t.incident_window_s, 0.0, 86400.0);
  r.choice("run_ahead", t.run_ahead, kRunAhead);
  if (t.run_ahead == RunAheadMode::On && t.gui) r.fail("run_ahead", "on needs SUMO out of the loop: not with gui (use auto or off)");
  if (t.run_ahead == RunAheadMode::On && !t.fcd_output.empty())
    r.fail("run_ahead", "on would let SUMO write FCD output past the survey's end: not with fcd_output (use auto or off)");
  r.integer("run_ahead_steps", t.run_ahead_steps, 1, 100000);
  r.finish();
}

template <typename R>
void read(R r, DeckConfig& d) {
  r.number("cell_size_m", d.cell_size_m, 0.0, 10000.0);
  r.number("resolution_m", d.resolution_m, 0.0, 10.0);
  r.number("coverage_resolution_m", d.coverage_resolution_m, 0.0, 10.0, true);
  r.number("paper_length_m", d.paper_length_m, 0.0, kInf, true);
  r.number("paper_breadth_m", d.paper_breadth_m, 0.0, kInf, true);
  r.finish();
}

template <typename R>
void read(R r, UavConfig& u) {
  r.number("altitude_m", u.altitude_m, 0.0, 1000.0, true);
  r.number("scan_range_m", u.scan_range_m, 0.0, 10000.0, true);
  r.number("max_speed_mps", u.max_speed_mps, 0.0, 200.0, true);
  r.integer("count", u.count, 1, 1);
  r.finish();
}

template <typename R>
void read(R r, CameraConfig& c) {
  r.integer("frame_px", c.frame_px, 16, 4096);
  r.number("noise_sigma", c.noise_sigma, 0.0, 100.0);
  r.number("motion_blur_px", c.motion_blur_px, 0.0, 100.0);
  r.number("fov_deg", c.fov_deg, 0.0, 180.0, false, true);
  r.finish();
}

template <typename R>
void read(R r, CloseUpConfig& c) {
  r.choice("method", c.method, kCloseUpMethods);
  r.number("zoom", c.zoom, 1.0, 50.0, true);
  r.number("margin_m", c.margin_m, 0.0, 100.0);
  r.number("zoom_rate_per_s", c.zoom_rate_per_s, 0.0, 1000.0, true);
  r.number("vertical_speed_mps", c.vertical_speed_mps, 0.0, 100.0, true);
  r.number("settle_s", c.settle_s, 0.0, 60.0);
  r.integer("max_per_frame", c.max_per_frame, 1, 100);
  r.finish();
}

template <typename R>
void read(R r, CrackConfig& c) {
  r.integer("count", c.count, 0, 1000);
  r.number("max_length_m", c.max_length_m, 0.0, 1000.0, true);
  r.number("min_length_m", c.min_length_m, 0.0, 1000.0, true);
  if (c.min_length_m > c.max_length_m) r.fail("min_length_m", "must not exceed cracks.max_length_m");
  r.number("max_width_m", c.max_width_m, 0.0, 10.0, true);
  r.number("min_width_m", c.min_width_m, 0.0, 10.0, true);
  if (c.min_width_m > c.max_width_m) r.fail("min_width_m", "must not exceed cracks.max_width_m");
  r.number("fork_min_deg", c.fork_min_deg, 0.0, 180.0);
  r.number("fork_max_deg", c.fork_max_deg, 0.0, 180.0);
  if (c.fork_min_deg > c.fork_max_deg) r.fail("fork_min_deg", "must not exceed cracks.fork_max_deg");
  r.number("min_separation_m", c.min_separation_m, 0.0, 1000.0);
  r.integer("false_count", c.false_count, 0, 1000);
  r.integer("count_max", c.count_max, -1, 1000);
  r.integer("false_count_max", c.false_count_max, -1, 1000);
  r.finish();
}

template <typename R>
void read(R r, EnvConfig& e) {
  auto w = r.child("reward");
  w.number("move", e.reward.move, -kInf, kInf);
  w.number("pause", e.reward.pause, -kInf, kInf);
  w.number("revisit", e.reward.revisit, -kInf, kInf);
  w.number("crack", e.reward.crack, -kInf, kInf);
  w.number("new_location", e.reward.new_location, -kInf, kInf);
  w.number("end", e.reward.end, -kInf, kInf);
  w.number("scale", e.reward.scale, 0.0, kInf, true);
  w.finish();
  r.integer("pause_limit", e.pause_limit, 0, kMaxInt);
  r.number("cell_complete_fraction", e.cell_complete_fraction, 0.0, 1.0, true);
  r.number("max_unseen_patch_m2", e.max_unseen_patch_m2, 0.0, kInf);
  r.number("standing_speed_mps", e.standing_speed_mps, 0.0, 1000.0);
  r.integer("max_steps", e.max_steps, 1, kMaxInt);
  r.number("oracle_horizon_s", e.oracle_horizon_s, 0.0, 86400.0, true);
  r.boolean("mask_vehicles", e.mask_vehicles);
  r.number("vehicle_mask_margin_m", e.vehicle_mask_margin_m, 0.0, 10.0);
  r.number("dedupe_radius_m", e.dedupe_radius_m, 0.0, 1000.0);
  r.integer("obs_window", e.obs_window, 1, 99);
  if (e.obs_window % 2 == 0) r.fail("obs_window", "= " + std::to_string(e.obs_window) + " must be odd");
  r.integer("obs_coarse", e.obs_coarse, 1, 64);
  r.finish();
}

template <typename R>
void read(R r, DetectConfig& d) {
  r.choice("detector", d.kind, kDetectors);
  r.number("match_tolerance_m", d.match_tolerance_m, 0.0, 1000.0, true);
  auto c = r.child("canny");
  c.number("gaussian_sigma_px", d.canny.gaussian_sigma_px, 0.0, 20.0);
  c.number("low_threshold", d.canny.low_threshold, 0.0, 1000.0);
  c.number("high_threshold", d.canny.high_threshold, 0.0, 1000.0);
  if (d.canny.low_threshold > d.canny.high_threshold) c.fail("low_threshold", "must not exceed high_threshold");
  c.integer("close_px", d.canny.close_px, 0, 64);
  c.integer("min_area_px", d.canny.min_area_px, 0, kMaxInt);
  c.number("score_threshold", d.canny.score_threshold, 0.0, 1.0);
  c.number("doubt_band", d.canny.doubt_band, 0.0, d.canny.score_threshold);
  c.number("doubt_edge_scale", d.canny.doubt_edge_scale, 0.0, 1.0, true);
  c.integer("blackhat_px", d.canny.blackhat_px, 3, 101);
  c.number("reference_contrast", d.canny.reference_contrast, 0.0, 255.0, true);
  c.number("reference_length_px", d.canny.reference_length_px, 0.0, 100000.0, true);
  c.integer("continuity_bins", d.canny.continuity_bins, 1, 1000);
  c.number("weight_elongation", d.canny.weight_elongation, 0.0, 100.0);
  c.number("weight_length", d.canny.weight_length, 0.0, 100.0);
  c.number("weight_contrast", d.canny.weight_contrast, 0.0, 100.0);
  c.number("weight_continuity", d.canny.weight_continuity, 0.0, 100.0);
  c.finish();
  auto n = r.child("cnn");
  n.string("model", d.cnn.model);
  n.integer("tile_px", d.cnn.tile_px, 8, 1024);
  n.number("threshold", d.cnn.threshold, 0.0, 1.0, true, true);
  n.number("frame_threshold", d.cnn.frame_threshold, 0.0, 1.0, true, true);
  n.number("doubt_band", d.cnn.doubt_band, 0.0, d.cnn.frame_threshold);
  n.choice("backend", d.cnn.backend, {"opencv_dnn", "eigen"});
  n.finish();
  r.finish();
}

/// A Reader behind the SectionReader interface, for a section another module's rules read.
class YamlSection final : public SectionReader {
public:
  explicit YamlSection(Reader& r) : r_(r) {}
  void number(const std::string& key, double& v, double lo, double hi, bool loOpen, bool hiOpen) override {
    r_.number(key, v, lo, hi, loOpen, hiOpen);
  }
  void integer(const std::string& key, int& v, int lo, int hi) override { r_.integer(key, v, lo, hi); }
  void integers(const std::string& key, std::vector<int>& v, int lo, int hi) override { r_.integers(key, v, lo, hi); }
  void boolean(const std::string& key, bool& v) override { r_.boolean(key, v); }
  void string(const std::string& key, std::string& v) override { r_.string(key, v); }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const override { r_.fail(key, what); }

private:
  Reader& r_;
};

template <typename R>
void read(R r, LimitsConfig& l) {
  r.number("max_raster_mb", l.max_raster_mb, 0.0, kInf, true);
  r.number("max_grid_cells", l.max_grid_cells, 1.0, double(kMaxInt));
  r.number("max_image_mb", l.max_image_mb, 0.0, kInf, true);
  r.finish();
}

void read(Reader r, GeoConfig& g) {
  r.number("origin_lon_deg", g.origin_lon_deg, -180.0, 180.0);
  r.number("origin_lat_deg", g.origin_lat_deg, -89.0, 89.0);
  r.number("heading_deg", g.heading_deg, -360.0, 360.0);
  r.finish();
}

Settings parseNode(YAML::Node root, const std::string& origin, const OverrideOrigins& flags,
                   const std::vector<Section>& sections) {
  Settings s;
  Reader r(root, "", origin, &flags);
  r.unsigned64("seed", s.seed);
  r.string("net", s.net);
  read(r.child("traffic"), s.traffic);
  read(r.child("deck"), s.deck);
  read(r.child("uav"), s.uav);
  read(r.child("camera"), s.camera);
  read(r.child("closeup"), s.closeup);
  read(r.child("cracks"), s.cracks);
  read(r.child("env"), s.env);
  read(r.child("detect"), s.detect);
  read(r.child("limits"), s.limits);
  read(r.child("geo"), s.geo);
  for (const Section& section : sections) {
    Reader child = r.child(section.key);
    YamlSection reader(child);
    section.read(reader);
    child.finish();
  }
  r.finish();
  return s;
}

// configs/default.yaml is 134 nodes nested 3 levels; these bounds are far past any real config. The
// node count is taken with aliases expanded: each alias repeats its anchor's nodes, so nine levels
// of ten aliases each ("billion laughs") are 10^9 nodes to walk from a file of a few hundred bytes.
constexpr long kMaxYamlNodes = 100000;
constexpr int kMaxYamlDepth = 64;

/// The walk over a parsed document that refuses duplicate keys, alias bombs and deep nesting.
class DocumentCheck {
public:
  explicit DocumentCheck(const std::string& origin) : origin_(origin) {}

  void walk(const YAML::Node& node, const std::string& path, int depth) {
    if (++nodes_ > kMaxYamlNodes)
      throw core::Error("config", origin_ + ": more than " + std::to_string(kMaxYamlNodes) +
                                      " YAML nodes with its aliases expanded (every shipped config has fewer than 200): an alias "
                                      "bomb, or anchors repeated far too often");
    if (depth > kMaxYamlDepth)
      throw core::Error("config", at(node) + ": YAML nested more than " + std::to_string(kMaxYamlDepth) +
                                      " levels deep" + (path.empty() ? "" : " under " + core::quoted(path)) +
                                      " (a config nests 3 levels)");
    if (node.IsSequence())
      for (const auto& item : node) walk(item, path, depth + 1);
    if (!node.IsMap()) return;
    // yaml-cpp would keep the first of a key given twice in one mapping, silently.
    std::map<std::string, int> lines;
    for (const auto& kv : node) {
      const std::string key = path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      if (auto [it, fresh] = lines.emplace(key, line); !fresh)
        throw core::Error("config", origin_ + ":" + std::to_string(line) + ": duplicate key " + core::quoted(key) +
                                        " (first given at line " + std::to_string(it->second) + ")");
      walk(kv.second, key, depth + 1);
    }
  }

private:
  std::string at(const YAML::Node& n) const {
    return n.Mark().line >= 0 ? origin_ + ":" + std::to_string(n.Mark().line + 1) : origin_;
  }

  const std::string& origin_;
  long nodes_ = 0;
};

/// Throws for a duplicate key, an alias bomb or nesting past kMaxYamlDepth in `node`.
void checkDocument(const YAML::Node& node, const std::string& origin) { DocumentCheck(origin).walk(node, "", 0); }

// YAML ends a plain key at 1024 characters, so a longer one reads as a syntax error ("illegal map
// value"): the real cause, when the error's line starts with such a key.
std::string longKeyHint(const std::string& yaml, int line) {
  std::size_t begin = 0;
  for (int i = 0; i < line; ++i) {
    begin = yaml.find('\n', begin);
    if (begin == std::string::npos) return "";
    ++begin;
  }
  const std::size_t eol = std::min(yaml.find('\n', begin), yaml.size());
  const std::size_t start = yaml.find_first_not_of(' ', begin);
  const std::size_t colon = yaml.find(':', start);
  if (start >= eol || colon >= eol || colon - start <= 1024) return "";
  return " (the key there is " + std::to_string(colon - start) + " bytes; a YAML key ends at 1024)";
}

/// `yaml` parsed; a syntax error or nesting past the parser's own depth limit names origin:line.
YAML::Node parseYaml(const std::string& yaml, const std::string& origin) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {
    throw core::Error("config", origin + ":" + std::to_string(e.mark.line + 1) + ": YAML nested " +
                                    std::to_string(e.depth()) + " levels deep, past the parser's limit (a config nests 3 levels)");
  } catch (const YAML::ParserException& e) {
    throw core::Error("config", origin + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg +
                                    longKeyHint(yaml, e.mark.line));
  }
}

/// Writes each override into the document at its dotted key path.
void applyOverrides(YAML::Node& root, const std::vector<Override>& overrides, OverrideOrigins& flags) {
  for (const auto& o : overrides) {
    std::vector<std::string> parts;
    std::stringstream ss(o.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::DeepRecursion& e) {
      throw core::Error("config", o.flag + ": YAML nested " + std::to_string(e.depth()) +
                                      " levels deep, past the parser's limit, in " + core::quoted(o.value));
    } catch (const YAML::Exception&) {
      throw core::Error("config", o.flag + ": cannot parse " + core::quoted(o.value));
    }
    checkDocument(value, o.flag);
    // yaml-cpp's operator= assigns through a handle; reset() rebinds it to walk down the path.
    YAML::Node cur = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cur[parts[i]].IsMap()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      cur.reset(cur[parts[i]]);
    }
    cur[parts.back()] = value;
    flags[o.key] = o.flag;
  }
}

/// Appends one override per leaf of `node` (a scalar or a sequence), keys prefixed by `path`.
void collectLeaves(const YAML::Node& node, const std::string& path, const std::string& file,
                   std::vector<Override>& out) {
  for (const auto& kv : node) {
    const std::string key = path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collectLeaves(kv.second, key, file, out);
      continue;
    }
    YAML::Emitter text;
    text << YAML::Flow << kv.second;
    out.push_back({key, text.c_str(), file + ":" + std::to_string(kv.first.Mark().line + 1)});
  }
}

/// The text of `path`; core::Error("config") when it is no regular file or over the config cap.
std::string readText(const std::string& path) { return core::readInputFile(path, "config", core::kMaxConfigBytes); }

/// `yaml` parsed as a top-level mapping (null as an empty one) and passed by checkDocument.
YAML::Node parseRoot(const std::string& yaml, const std::string& origin) {
  YAML::Node root = parseYaml(yaml, origin);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw core::Error("config", origin + ": must be a YAML mapping at the top level");
  checkDocument(root, origin);
  return root;
}

}  // namespace

std::vector<Override> fileOverrides(const std::string& path) {
  std::vector<Override> out;
  collectLeaves(parseRoot(readText(path), path), "", path, out);
  return out;
}

Settings parseSettings(const std::string& yaml, const std::string& origin, const std::vector<Override>& overrides,
                       const std::vector<Section>& sections) {
  YAML::Node root = parseRoot(yaml, origin);
  OverrideOrigins flags;
  applyOverrides(root, overrides, flags);
  return parseNode(root, origin, flags, sections);
}

Settings loadSettings(const std::string& path, const std::vector<Override>& overrides,
                      const std::vector<Section>& sections) {
  if (path.empty()) return parseSettings("", "<defaults>", overrides, sections);
  return parseSettings(readText(path), path, overrides, sections);
}

namespace {

template <typename Section>
void check(const Section& section, const char* key, const std::string& origin) {
  Section copy = section;  // the rules take the reader's out-parameters; checking changes nothing
  read(core::Checker(key, origin), copy);
}

}  // namespace

void validate(const TrafficConfig& t, const std::string& origin) { check(t, "traffic", origin); }
void validate(const DeckConfig& d, const std::string& origin) { check(d, "deck", origin); }
void validate(const UavConfig& u, const std::string& origin) { check(u, "uav", origin); }
void validate(const CameraConfig& c, const std::string& origin) { check(c, "camera", origin); }
void validate(const CloseUpConfig& c, const std::string& origin) { check(c, "closeup", origin); }
void validate(const CrackConfig& c, const std::string& origin) { check(c, "cracks", origin); }
void validate(const EnvConfig& e, const std::string& origin) { check(e, "env", origin); }
void validate(const DetectConfig& d, const std::string& origin) { check(d, "detect", origin); }
void validate(const LimitsConfig& l, const std::string& origin) { check(l, "limits", origin); }

const char* toString(Density d) { return kDensities[size_t(d)].c_str(); }
const char* toString(TrafficBackend b) { return kBackends[size_t(b)].c_str(); }
const char* toString(RunAheadMode m) { return kRunAhead[size_t(m)].c_str(); }
const char* toString(DetectorKind k) { return kDetectors[size_t(k)].c_str(); }
const std::vector<std::string>& densityNames() { return kDensities; }
const std::vector<std::string>& detectorNames() { return kDetectors; }

double doubtBand(const DetectConfig& d) { return d.kind == DetectorKind::Cnn ? d.cnn.doubt_band : d.canny.doubt_band; }
bool secondLook(const DetectConfig& d) { return doubtBand(d) > 0.0; }

}  // namespace shm::config
