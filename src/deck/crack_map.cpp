#include "deck/crack_map.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shm::deck {

using core::Polyline;
using core::Vec2;

namespace {

struct Rgb {
  std::uint8_t r, g, b;
};

constexpr Rgb kTruth{40, 220, 60}, kFalse{240, 210, 30}, kDetection{230, 30, 30}, kPath{40, 90, 255}, kBase{0, 230, 230},
    kGridLine{120, 120, 140};

void set(Image& img, int r, int c, Rgb col) {
  std::uint8_t* p = &img.at(r, c, 0);
  p[0] = col.r, p[1] = col.g, p[2] = col.b;
}

// Draws a polyline `width_px` map pixels wide (map resolution `res` m/px).
void drawLine(Image& img, const Polyline& line, double res, double width_px, Rgb col) {
  for (const core::Polygon& q : core::thickenPolyline(line, width_px * res))
    core::forEachPixelIn(q, img.width, img.height, res, [&](int r, int c) { set(img, r, c, col); });
}

std::array<Vec2, 2> boundsOf(const Detection& d) {
  if (d.outline.empty()) return {d.centre_deck, d.centre_deck};
  return core::bounds(d.outline);
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\', out += ch;
    else if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else
      out += ch;
  }
  return out + "\"";
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string num(double v, int digits = 3) { return core::fixed(v, digits); }

void writeText(const std::filesystem::path& path, const std::string& text) { core::writeFile(path.string(), text); }

}  // namespace

std::string cropName(size_t i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "crops/detection_%04zu.png", i);
  return buf;
}

Image crackMapImage(const DeckModel& model, const DeckTexture& texture, const GroundTruth& truth,
                    const std::vector<Detection>& detections, const Polyline& uav_path, int max_px) {
  const auto& tex = texture.grey();
  const double res = std::max(tex.resolution, std::max(model.length(), model.breadth()) / std::max(1, max_px));
  const int w = std::max(1, int(std::ceil(model.length() / res))), h = std::max(1, int(std::ceil(model.breadth() / res)));
  Image img(w, h, 3);
  for (int r = 0; r < h; ++r) {
    const int tr = std::min(tex.height - 1, int((r + 0.5) * res / tex.resolution));
    for (int c = 0; c < w; ++c) {
      const std::uint8_t v = tex.at(tr, std::min(tex.width - 1, int((c + 0.5) * res / tex.resolution)));
      set(img, r, c, {v, v, v});
    }
  }
  const Grid& g = model.grid;
  for (int c = 1; c < g.cols; ++c) drawLine(img, {Vec2(c * g.cell_m, 0), Vec2(c * g.cell_m, model.breadth())}, res, 1.0, kGridLine);
  for (int r = 1; r < g.rows; ++r) drawLine(img, {Vec2(0, r * g.cell_m), Vec2(model.length(), r * g.cell_m)}, res, 1.0, kGridLine);
  // Features are a few metres on a deck of hundreds: drawn at least 3 map pixels wide.
  for (const FalseCrack& f : truth.false_cracks)
    for (const Polyline& l : f.lines) drawLine(img, l, res, 3.0, kFalse);
  for (const Crack& c : truth.cracks)
    for (const Polyline& l : c.spine) drawLine(img, l, res, 3.0, kTruth);
  for (const Detection& d : detections) {
    const auto [lo, hi] = boundsOf(d);
    const Vec2 pad(2.0 * res, 2.0 * res);  // a point detection still shows as a small box
    drawLine(img, {lo - pad, Vec2(hi.x(), lo.y()) + Vec2(pad.x(), -pad.y()), hi + pad, Vec2(lo.x(), hi.y()) + Vec2(-pad.x(), pad.y()), lo - pad},
             res, 2.0, kDetection);
  }
  if (uav_path.size() >= 2) drawLine(img, uav_path, res, 2.0, kPath);
  const Vec2 base = g.centre(model.base);
  const double b = 6.0 * res;
  core::forEachPixelIn({base + Vec2(-b, -b), base + Vec2(b, -b), base + Vec2(b, b), base + Vec2(-b, b)}, w, h, res,
                       [&](int r, int c) { set(img, r, c, kBase); });
  return img;
}

Image detectionCrop(const DeckTexture& texture, const Detection& d, double margin_m) {
  const double res = texture.resolution();
  const int w = texture.width(), h = texture.height();
  const auto [lo, hi] = boundsOf(d);
  const int c0 = std::clamp(int(std::floor((lo.x() - margin_m) / res)), 0, w - 1);
  const int r0 = std::clamp(int(std::floor((lo.y() - margin_m) / res)), 0, h - 1);
  const int c1 = std::clamp(int(std::ceil((hi.x() + margin_m) / res)), c0 + 1, w);
  const int r1 = std::clamp(int(std::ceil((hi.y() + margin_m) / res)), r0 + 1, h);
  const auto& tex = texture.grey(PixelBox{r0, c0, r1, c1});
  Image img(c1 - c0, r1 - r0, 1);
  for (int r = r0; r < r1; ++r) std::copy(&tex.at(r, c0), &tex.at(r, c0) + (c1 - c0), img.row(r - r0));
  return img;
}

std::string detectionsCsv(const std::vector<Detection>& detections, const core::Frame2& frame) {
  std::ostringstream s;
  s << "id,label,confidence,deck_x,deck_y,net_x,net_y,min_x,min_y,max_x,max_y,crop\n";
  for (size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    const Vec2 net = frame.toParent(d.centre_deck);
    const auto [lo, hi] = boundsOf(d);
    s << i << ',' << csvField(d.label) << ',' << num(d.confidence, 4) << ',' << num(d.centre_deck.x()) << ','
      << num(d.centre_deck.y()) << ',' << num(net.x()) << ',' << num(net.y()) << ',' << num(lo.x()) << ',' << num(lo.y())
      << ',' << num(hi.x()) << ',' << num(hi.y()) << ',' << cropName(i) << '\n';
  }
  return s.str();
}

const char* toString(CellOutcome outcome) {
  switch (outcome) {
    case CellOutcome::Complete: return "complete";
    case CellOutcome::Skipped: return "skipped";
    case CellOutcome::Revisited: return "revisited";
    case CellOutcome::GivenUp: return "given_up";
    case CellOutcome::Unfinished: break;
  }
  return "unfinished";
}

std::vector<SurveyCell> surveyCells(const DeckModel& model, const std::vector<char>& complete,
                                    const std::vector<char>& queued, const std::vector<Cell>& path,
                                    const std::vector<char>& given_up, const std::vector<char>& revisited) {
  const auto has = [](const std::vector<char>& v, int i) { return !v.empty() && v[size_t(i)]; };
  const Grid& g = model.grid;
  std::vector<int> visits(size_t(g.count()), 0);
  for (size_t i = 0; i < path.size(); ++i)
    if (g.inside(path[i]) && (i == 0 || !(path[i] == path[i - 1]))) ++visits[size_t(g.index(path[i]))];
  std::vector<SurveyCell> out;
  for (int i = 0; i < g.count(); ++i) {
    if (!model.surveyable[size_t(i)]) continue;
    const CellOutcome o = has(given_up, i)                           ? CellOutcome::GivenUp
                          : queued[size_t(i)]                          ? CellOutcome::Skipped
                          : complete[size_t(i)] && has(revisited, i) ? CellOutcome::Revisited
                          : complete[size_t(i)]                        ? CellOutcome::Complete
                                                                       : CellOutcome::Unfinished;
    out.push_back({g.cell(i), o, visits[size_t(i)]});
  }
  return out;
}

namespace {

// Writes GeoJSON features in longitude/latitude: deck points -> net (frame) -> WGS84 (geo).
class FeatureWriter {
public:
  FeatureWriter(const core::Frame2& frame, const geo::GeoReference& geo) : frame_(frame), geo_(geo) {}

  void polygon(const core::Polygon& deck) {
    Polyline ring;
    for (const Vec2& p : deck) ring.push_back(lonLat(p));
    // RFC 7946 Sec. 3.1.6: exterior rings counter-clockwise, first position repeated at the end.
    if (core::signedArea(core::Polygon(ring.begin(), ring.end())) < 0) std::reverse(ring.begin(), ring.end());
    ring.push_back(ring.front());
    begin("Polygon") << '[';
    positions(ring);
    s_ << "]}";
  }
  void lineString(const Polyline& deck) {
    Polyline line;
    for (const Vec2& p : deck) line.push_back(lonLat(p));
    begin("LineString");
    positions(line);
    s_ << '}';
  }
  void point(const Vec2& deck) {
    begin("Point");
    position(lonLat(deck));
    s_ << '}';
  }
  /// Ends the feature opened by a geometry: `kind`, the centre in deck and net metres, then `extra`
  /// (",\"key\":value..." or empty).
  void properties(const std::string& kind, const Vec2& centre_deck, const std::string& extra) {
    const Vec2 net = frame_.toParent(centre_deck);
    s_ << ",\"properties\":{\"kind\":" << jsonString(kind) << extra << ",\"deck_x\":" << num(centre_deck.x())
       << ",\"deck_y\":" << num(centre_deck.y()) << ",\"net_x\":" << num(net.x()) << ",\"net_y\":" << num(net.y())
       << "}}";
  }
  std::string collection(const std::string& name) const {
    return "{\"type\":\"FeatureCollection\",\"name\":" + jsonString(name) + ",\"georeference\":" +
           jsonString(geo_.description()) + ",\"features\":[" + s_.str() + "\n]}\n";
  }

private:
  Vec2 lonLat(const Vec2& deck) const { return geo_.lonLat(frame_.toParent(deck)); }
  std::ostringstream& begin(const char* type) {
    s_ << (features_++ ? "," : "") << "\n{\"type\":\"Feature\",\"geometry\":{\"type\":\"" << type
       << "\",\"coordinates\":";
    return s_;
  }
  // 7 decimals of a degree: about 1 cm, finer than the deck's texture.
  void position(const Vec2& ll) { s_ << '[' << num(ll.x(), 7) << ',' << num(ll.y(), 7) << ']'; }
  void positions(const Polyline& line) {
    s_ << '[';
    for (size_t k = 0; k < line.size(); ++k) {
      if (k) s_ << ',';
      position(line[k]);
    }
    s_ << ']';
  }

  const core::Frame2& frame_;
  const geo::GeoReference& geo_;
  std::ostringstream s_;
  int features_ = 0;
};

}  // namespace

std::string detectionsGeoJson(const std::vector<Detection>& detections, const core::Frame2& frame,
                              const geo::GeoReference& geo) {
  FeatureWriter w(frame, geo);
  for (size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    if (d.outline.size() >= 3) w.polygon(d.outline);
    else w.point(d.centre_deck);
    w.properties("detection", d.centre_deck,
                 ",\"id\":" + std::to_string(i) + ",\"label\":" + jsonString(d.label) +
                     ",\"confidence\":" + num(d.confidence, 4) + ",\"crop\":" + jsonString(cropName(i)));
  }
  return w.collection("detections");
}

std::string surveyGeoJson(const DeckModel& model, const std::vector<SurveyCell>& cells, const Polyline& uav_path,
                          const geo::GeoReference& geo) {
  FeatureWriter w(model.geometry.frame, geo);
  const double L = model.length(), B = model.breadth();
  w.polygon({Vec2(0, 0), Vec2(L, 0), Vec2(L, B), Vec2(0, B)});
  w.properties("deck", Vec2(L / 2, B / 2), ",\"length_m\":" + num(L) + ",\"breadth_m\":" + num(B));
  const Grid& g = model.grid;
  for (const SurveyCell& c : cells) {
    const Vec2 lo(c.cell.col * g.cell_m, c.cell.row * g.cell_m), hi = lo + Vec2(g.cell_m, g.cell_m);
    w.polygon({lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())});
    w.properties("cell", g.centre(c.cell),
                 ",\"col\":" + std::to_string(c.cell.col) + ",\"row\":" + std::to_string(c.cell.row) +
                     ",\"state\":" + jsonString(toString(c.outcome)) + ",\"visits\":" + std::to_string(c.visits) +
                     ",\"revisited\":" + (c.visits > 1 ? "true" : "false"));
  }
  if (uav_path.size() >= 2) {
    double length = 0;
    for (size_t i = 1; i < uav_path.size(); ++i) length += (uav_path[i] - uav_path[i - 1]).norm();
    w.lineString(uav_path);
    w.properties("survey_path", uav_path.front(),
                 ",\"steps\":" + std::to_string(uav_path.size() - 1) + ",\"length_m\":" + num(length));
  }
  return w.collection("survey");
}

void writeCrackMap(const std::string& dir, const DeckModel& model, const DeckTexture& texture, const GroundTruth& truth,
                   const std::vector<Detection>& detections, const Polyline& uav_path,
                   const std::vector<SurveyCell>& cells, const geo::GeoReference& geo,
                   const std::vector<MissRow>& misses) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "crops", ec);
  if (ec) throw core::Error("deck", "cannot create " + (fs::path(dir) / "crops").string() + ": " + ec.message());
  writePng((fs::path(dir) / "crack_map.png").string(), crackMapImage(model, texture, truth, detections, uav_path));
  writeText(fs::path(dir) / "detections.csv", detectionsCsv(detections, model.geometry.frame));
  writeText(fs::path(dir) / "detections.geojson", detectionsGeoJson(detections, model.geometry.frame, geo));
  writeText(fs::path(dir) / "survey.geojson", surveyGeoJson(model, cells, uav_path, geo));
  writeText(fs::path(dir) / "misses.csv", missesCsv(misses));
  for (size_t i = 0; i < detections.size(); ++i)
    writePng((fs::path(dir) / cropName(i)).string(), detectionCrop(texture, detections[i]));
}

}  // namespace shm::deck
