#include "twin/store.hpp"

#include "core/error.hpp"
#include "twin/geopackage.hpp"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace shm::twin {

namespace {

constexpr int kBusyTimeoutMs = 60000;  // a second ingest waits this long for the first
constexpr double kOutlineToleranceDeg = 1e-6;  // ~0.1 m: the GeoJSON writes 7 decimals

class Stmt {
public:
  Stmt(sqlite3* db, const std::string& sql, const std::string& where) : where_(where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw core::Error(where_, std::string("SQLite: ") + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& bind(int i, int v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(s_, i, v)); }
  Stmt& bind(int i, double v) { return check(std::isfinite(v) ? sqlite3_bind_double(s_, i, v) : sqlite3_bind_null(s_, i)); }
  Stmt& bind(int i, const std::string& v) { return check(sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT)); }
  Stmt& blob(int i, const std::string& v) { return check(sqlite3_bind_blob(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT)); }
  /// True while there is a row.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw core::Error(where_, std::string("SQLite: ") + sqlite3_errmsg(sqlite3_db_handle(s_)));
  }
  void run() {
    step();
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(s_, c); }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? std::string(reinterpret_cast<const char*>(t), size_t(sqlite3_column_bytes(s_, c))) : std::string();
  }
  std::string bytes(int c) const {
    const void* b = sqlite3_column_blob(s_, c);
    return b ? std::string(static_cast<const char*>(b), size_t(sqlite3_column_bytes(s_, c))) : std::string();
  }

private:
  Stmt& check(int rc) {
    if (rc != SQLITE_OK) throw core::Error(where_, std::string("SQLite: ") + sqlite3_errstr(rc));
    return *this;
  }
  sqlite3_stmt* s_ = nullptr;
  std::string where_;
};

class Db {
public:
  Db(const std::string& path, bool write, const std::string& where) : where_(where) {
    const int flags = write ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw core::Error(where_, "cannot open " + path + ": " + msg);
    }
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : sqlite3_errmsg(db_);
      sqlite3_free(err);
      throw core::Error(where_, "SQLite: " + msg);
    }
  }
  Stmt prepare(const std::string& sql) { return Stmt(db_, sql, where_); }
  std::int64_t pragma(const std::string& name) {
    Stmt s = prepare("PRAGMA " + name);
    return s.step() ? s.integer(0) : 0;
  }
  bool hasTable(const std::string& name) {
    Stmt s = prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
    s.bind(1, name);
    return s.step();
  }
  sqlite3* handle() { return db_; }

private:
  sqlite3* db_ = nullptr;
  std::string where_;
};

const char* kTwinSql = R"sql(
CREATE TABLE twin_meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);
CREATE TABLE deck (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom POLYGON, length_m REAL, breadth_m REAL);
CREATE TABLE cells (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom POLYGON, col INTEGER NOT NULL, row INTEGER NOT NULL,
  UNIQUE (col, row));
CREATE TABLE surveys (fid INTEGER PRIMARY KEY NOT NULL, date TEXT NOT NULL, day REAL NOT NULL, density TEXT, cars INTEGER,
  incidents INTEGER, policy TEXT, detector TEXT, seed TEXT, coverage REAL, cells_not_inspected INTEGER, detections INTEGER,
  identity TEXT NOT NULL UNIQUE, source TEXT);
CREATE TABLE cell_surveys (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, survey_id INTEGER NOT NULL, col INTEGER NOT NULL,
  row INTEGER NOT NULL, state TEXT NOT NULL);
CREATE TABLE detections (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom POLYGON, survey_id INTEGER NOT NULL,
  crack_id INTEGER NOT NULL, confidence REAL, deck_x REAL, deck_y REAL, heading_deg REAL, length_m REAL, width_m REAL);
CREATE TABLE cracks (fid INTEGER PRIMARY KEY NOT NULL, geom POLYGON, first_seen TEXT, last_seen TEXT, surveys_seen INTEGER,
  state TEXT, length_m REAL, width_m REAL, width_rate_per_year REAL, width_sightings INTEGER, length_rate_per_year REAL, deck_x REAL, deck_y REAL,
  heading_deg REAL, history TEXT);
)sql";

struct Layer {
  const char* table;
  const char* description;
  bool features;
};
const Layer kLayers[] = {
    {"deck", "the deck's extent", true},
    {"cells", "the survey grid's surveyable cells", true},
    {"detections", "every detection of every survey", true},
    {"cracks", "the tracked cracks with their history", true},
    {"surveys", "one row per survey", false},
    {"cell_surveys", "each cell's state per survey", false},
    {"twin_meta", "the twin's schema version", false},
};

void createSchema(Db& db) {
  db.exec(coreTablesSql());
  db.exec(kTwinSql);
  for (const Layer& l : kLayers) {
    Stmt s = db.prepare("INSERT INTO gpkg_contents (table_name, data_type, identifier, description, srs_id) VALUES (?, ?, ?, ?, ?)");
    s.bind(1, std::string(l.table)).bind(2, std::string(l.features ? "features" : "attributes")).bind(3, std::string(l.table));
    s.bind(4, std::string(l.description));
    if (l.features) s.bind(5, int(kWgs84));
    s.run();
    if (!l.features) continue;
    Stmt g = db.prepare("INSERT INTO gpkg_geometry_columns VALUES (?, 'geom', 'POLYGON', ?, 0, 0)");
    g.bind(1, std::string(l.table)).bind(2, int(kWgs84)).run();
  }
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  db.exec("PRAGMA user_version = " + std::to_string(kUserVersion));
  Stmt m = db.prepare("INSERT INTO twin_meta VALUES ('schema_version', ?)");
  m.bind(1, std::to_string(kSchemaVersion)).run();
}

// Refuses a file that is not a twin of a schema this code reads. `empty` = a new file.
void checkTwin(Db& db, const std::string& path, const std::string& where, bool& empty) {
  empty = db.pragma("schema_version") == 0 || !db.hasTable("gpkg_contents");
  if (empty) {
    Stmt s = db.prepare("SELECT count(*) FROM sqlite_master");
    if (s.step() && s.integer(0) > 0) throw core::Error(where, path + " is an SQLite file but not a GeoPackage twin");
    return;
  }
  if (db.pragma("application_id") != kApplicationId) throw core::Error(where, path + " is not a GeoPackage (application_id)");
  if (!db.hasTable("twin_meta")) throw core::Error(where, path + " is a GeoPackage but not a bridge twin (no twin_meta)");
  Stmt s = db.prepare("SELECT value FROM twin_meta WHERE key = 'schema_version'");
  const int version = s.step() ? std::atoi(s.text(0).c_str()) : 0;
  if (version > kSchemaVersion)
    throw core::Error(where, path + " has twin schema version " + std::to_string(version) +
                                 ", newer than this shm_twin reads (up to " + std::to_string(kSchemaVersion) +
                                 "): use a newer shm_twin");
  if (version < 1) throw core::Error(where, path + " has no valid twin schema_version in twin_meta");
}

bool sameOutline(const core::Polygon& a, const core::Polygon& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] - b[i]).cwiseAbs().maxCoeff() > kOutlineToleranceDeg) return false;
  return true;
}

core::Polygon openRing(core::Polyline pts) {
  if (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  return core::Polygon(pts.begin(), pts.end());
}

nlohmann::json historyJson(const Track& t, const std::vector<std::string>& dates) {
  nlohmann::json h = nlohmann::json::array();
  for (const Sighting& s : t.history)
    h.push_back({{"survey", s.survey},
                 {"date", size_t(s.survey) < dates.size() ? dates[size_t(s.survey)] : ""},
                 {"day", s.day},
                 {"deck_x", s.centre.x()},
                 {"deck_y", s.centre.y()},
                 {"heading_deg", s.heading_rad * 180.0 / M_PI},
                 {"length_m", s.length_m},
                 {"width_m", s.width_m}});
  return h;
}

std::vector<SurveyRow> readSurveys(Db& db) {
  std::vector<SurveyRow> out;
  Stmt s = db.prepare(
      "SELECT fid, date, day, density, cars, incidents, policy, detector, seed, coverage, cells_not_inspected, detections, "
      "identity, source FROM surveys ORDER BY fid");
  while (s.step()) {
    SurveyRow r;
    r.id = int(s.integer(0));
    r.date = s.text(1);
    r.day = s.real(2);
    r.density = s.text(3);
    r.cars = int(s.integer(4));
    r.incidents = int(s.integer(5));
    r.policy = s.text(6);
    r.detector = s.text(7);
    r.seed = std::strtoull(s.text(8).c_str(), nullptr, 10);
    r.coverage = s.real(9);
    r.cells_not_inspected = int(s.integer(10));
    r.detections = int(s.integer(11));
    r.identity = s.text(12);
    r.source = s.text(13);
    out.push_back(std::move(r));
  }
  return out;
}

// The tracked cracks with their geometry blobs, by id.
std::vector<Track> readCracks(Db& db, std::map<int, std::string>* geometry) {
  std::vector<Track> out;
  Stmt s = db.prepare("SELECT fid, state, width_rate_per_year, length_rate_per_year, history, geom, width_sightings FROM cracks ORDER BY fid");
  while (s.step()) {
    Track t;
    t.id = int(s.integer(0));
    t.state = parseTrackState(s.text(1));
    t.width_rate_per_year = s.real(2);
    t.length_rate_per_year = s.real(3);
    for (const auto& h : nlohmann::json::parse(s.text(4)))
      t.history.push_back({h.at("survey").get<int>(), h.at("day").get<double>(),
                           core::Vec2(h.at("deck_x").get<double>(), h.at("deck_y").get<double>()),
                           h.at("heading_deg").get<double>() * M_PI / 180.0, h.at("length_m").get<double>(),
                           h.at("width_m").get<double>()});
    if (geometry) (*geometry)[t.id] = s.bytes(5);
    t.width_sightings = int(s.integer(6));
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

int dayNumber(const std::string& date, const std::string& where) {
  int y = 0, m = 0, d = 0;
  char tail = 0;
  if (date.size() != 10 || std::sscanf(date.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &tail) != 3 || m < 1 || m > 12 || d < 1 ||
      d > 31)
    throw core::Error(where, "'" + date + "' must be a date YYYY-MM-DD");
  // Days from civil (H. Hinnant's algorithm), proleptic Gregorian.
  y -= m <= 2;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const int n = era * 146097 + doe - 719468;
  if (dateOf(n) != date) throw core::Error(where, "'" + date + "' is not a day of the calendar");
  return n;
}

std::string dateOf(int z) {
  z += 719468;
  const int era = (z >= 0 ? z : z - 146096) / 146097;
  const int doe = z - era * 146097;
  const int yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const int doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const int mp = (5 * doy + 2) / 153;
  const int d = doy - (153 * mp + 2) / 5 + 1;
  const int m = mp + (mp < 10 ? 3 : -9);
  const int y = yoe + era * 400 + (m <= 2);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", y, m, d);
  return buf;
}

IngestResult ingest(const std::string& path, const RunFolder& run, const std::string& date, const TrackerConfig& tracker) {
  const std::string where = "ingest";
  const int dayNo = dayNumber(date, "--date");
  Db db(path, true, where);
  // The write lock first: a second ingest waits here (busy timeout) until the first commits.
  {
    char* err = nullptr;
    const int rc = sqlite3_exec(db.handle(), "BEGIN IMMEDIATE", nullptr, nullptr, &err);
    sqlite3_free(err);
    if (rc == SQLITE_BUSY)
      throw core::Error(where, path + " is locked by another ingest that did not finish within " +
                                   std::to_string(kBusyTimeoutMs / 1000) + " s; try again");
    if (rc != SQLITE_OK) throw core::Error(where, "cannot write " + path + ": " + sqlite3_errmsg(db.handle()));
  }
  try {
    bool empty = false;
    checkTwin(db, path, where, empty);
    if (empty) createSchema(db);
    IngestResult result;
    {
      Stmt dup = db.prepare("SELECT fid FROM surveys WHERE identity = ?");
      dup.bind(1, run.identity);
      if (dup.step()) {
        result.survey_id = int(dup.integer(0));
        db.exec("ROLLBACK");
        return result;
      }
    }
    {
      Stmt d = db.prepare("SELECT geom FROM deck");
      if (d.step()) {
        if (!sameOutline(openRing(blobPoints(d.bytes(0))), openRing(core::Polyline(run.deck_ring.begin(), run.deck_ring.end()))))
          throw core::Error(where, run.path + " is a survey of another bridge: its deck outline differs from " + path + "'s");
      } else {
        Stmt in = db.prepare("INSERT INTO deck (geom, length_m, breadth_m) VALUES (?, ?, ?)");
        in.blob(1, polygonBlob(openRing(core::Polyline(run.deck_ring.begin(), run.deck_ring.end()))));
        in.bind(2, run.deck_length_m).bind(3, run.deck_breadth_m).run();
        Stmt c = db.prepare("INSERT INTO cells (geom, col, row) VALUES (?, ?, ?)");
        for (const RunCell& cell : run.cells) c.blob(1, polygonBlob(openRing(core::Polyline(cell.ring.begin(), cell.ring.end())))).bind(2, cell.col).bind(3, cell.row).run();
        // Bounds of every feature layer: the deck's.
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const core::Vec2& p : run.deck_ring)
          x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
        Stmt b = db.prepare("UPDATE gpkg_contents SET min_x = ?, min_y = ?, max_x = ?, max_y = ? WHERE data_type = 'features'");
        b.bind(1, x0).bind(2, y0).bind(3, x1).bind(4, y1).run();
      }
    }
    std::vector<SurveyRow> surveys = readSurveys(db);
    double day = 0.0;
    if (!surveys.empty()) {
      const int first = dayNumber(surveys.front().date, where), last = dayNumber(surveys.back().date, where);
      if (dayNo < last)
        throw core::Error("--date", date + " is before the twin's last survey (" + surveys.back().date +
                                        "): surveys are added in date order");
      day = double(dayNo - first);
    }
    const int surveyId = int(surveys.size());
    std::vector<std::string> dates;
    for (const SurveyRow& s : surveys) dates.push_back(s.date);
    dates.push_back(date);

    std::map<int, std::string> geometry;
    std::vector<Track> tracks = readCracks(db, &geometry);
    int nextId = 0;
    for (const Track& t : tracks) nextId = std::max(nextId, t.id + 1);
    const int before = nextId;
    std::vector<SurveyDetection> dets;
    for (const RunDetection& d : run.detections) dets.push_back({d.centre_deck, d.heading_rad, d.length_m, d.width_m});
    std::vector<Merge> merges;
    result.crack_of_detection = trackSurvey(tracks, dets, surveyId, day, nextId, tracker, &merges);
    for (const Merge& m : merges) {
      Stmt u = db.prepare("UPDATE detections SET crack_id = ? WHERE crack_id = ?");
      u.bind(1, m.into).bind(2, m.from).run();
    }
    result.new_cracks = nextId - before;
    result.survey_id = surveyId;
    result.added = true;

    int blocked = 0;
    for (const RunCell& c : run.cells) blocked += blockedByTraffic(c.state);
    Stmt s = db.prepare(
        "INSERT INTO surveys (fid, date, day, density, cars, incidents, policy, detector, seed, coverage, cells_not_inspected, "
        "detections, identity, source) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, surveyId).bind(2, date).bind(3, day).bind(4, run.density).bind(5, run.cars).bind(6, run.incidents);
    s.bind(7, run.policy).bind(8, run.detector).bind(9, std::to_string(run.seed)).bind(10, run.coverage).bind(11, blocked);
    s.bind(12, int(run.detections.size())).bind(13, run.identity).bind(14, std::filesystem::absolute(run.path).string()).run();
    Stmt cs = db.prepare("INSERT INTO cell_surveys (survey_id, col, row, state) VALUES (?, ?, ?, ?)");
    for (const RunCell& c : run.cells) cs.bind(1, surveyId).bind(2, c.col).bind(3, c.row).bind(4, c.state).run();
    Stmt ds = db.prepare(
        "INSERT INTO detections (geom, survey_id, crack_id, confidence, deck_x, deck_y, heading_deg, length_m, width_m) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (size_t i = 0; i < run.detections.size(); ++i) {
      const RunDetection& d = run.detections[i];
      const std::string blob = d.ring.size() >= 3 ? polygonBlob(d.ring) : polygonBlob({d.ring.front(), d.ring.front(), d.ring.front()});
      ds.blob(1, blob).bind(2, surveyId).bind(3, result.crack_of_detection[i]).bind(4, d.confidence);
      ds.bind(5, d.centre_deck.x()).bind(6, d.centre_deck.y()).bind(7, d.heading_rad * 180.0 / M_PI);
      ds.bind(8, d.length_m).bind(9, d.width_m).run();
      // A crack's geometry is its longest detection of its latest survey.
      const int id = result.crack_of_detection[i];
      const Track& t = *std::find_if(tracks.begin(), tracks.end(), [id](const Track& x) { return x.id == id; });
      if (t.history.back().survey == surveyId && std::abs(t.history.back().length_m - d.length_m) < 1e-9 &&
          (t.history.back().centre - d.centre_deck).norm() < 1e-9)
        geometry[id] = blob;
    }
    db.exec("DELETE FROM cracks");
    Stmt cr = db.prepare(
        "INSERT INTO cracks (fid, geom, first_seen, last_seen, surveys_seen, state, length_m, width_m, width_rate_per_year, "
        "length_rate_per_year, deck_x, deck_y, heading_deg, history, width_sightings) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (const Track& t : tracks) {
      const Sighting& last = t.history.back();
      cr.bind(1, t.id).blob(2, geometry[t.id]).bind(3, dates[size_t(t.history.front().survey)]);
      cr.bind(4, dates[size_t(last.survey)]).bind(5, int(t.history.size())).bind(6, std::string(toString(t.state)));
      cr.bind(7, last.length_m).bind(8, last.width_m).bind(9, t.width_rate_per_year).bind(10, t.length_rate_per_year);
      cr.bind(11, last.centre.x()).bind(12, last.centre.y()).bind(13, last.heading_rad * 180.0 / M_PI);
      cr.bind(14, historyJson(t, dates).dump()).bind(15, t.width_sightings).run();
    }
    db.exec("UPDATE gpkg_contents SET last_change = strftime('%Y-%m-%dT%H:%M:%fZ','now')");
    db.exec("COMMIT");
    return result;
  } catch (...) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

TwinSnapshot readTwin(const std::string& path) {
  const std::string where = "twin";
  if (!std::filesystem::is_regular_file(path)) throw core::Error(where, "twin file " + path + " does not exist");
  Db db(path, false, where);
  db.exec("BEGIN");  // one consistent view while an ingest may be writing
  bool empty = false;
  checkTwin(db, path, where, empty);
  if (empty) throw core::Error(where, path + " holds no twin");
  TwinSnapshot t;
  {
    Stmt d = db.prepare("SELECT geom, length_m, breadth_m FROM deck");
    if (!d.step()) throw core::Error(where, path + " holds no survey yet");
    t.deck_ring = openRing(blobPoints(d.bytes(0)));
    t.deck_length_m = d.real(1);
    t.deck_breadth_m = d.real(2);
  }
  t.surveys = readSurveys(db);
  std::map<std::pair<int, int>, size_t> index;
  {
    Stmt c = db.prepare("SELECT col, row, geom FROM cells ORDER BY row, col");
    while (c.step()) {
      CellHistory h;
      h.col = int(c.integer(0));
      h.row = int(c.integer(1));
      h.ring = openRing(blobPoints(c.bytes(2)));
      h.states.assign(t.surveys.size(), "");
      index[{h.col, h.row}] = t.cells.size();
      t.cells.push_back(std::move(h));
    }
  }
  Stmt cs = db.prepare("SELECT survey_id, col, row, state FROM cell_surveys");
  while (cs.step()) {
    const auto it = index.find({int(cs.integer(1)), int(cs.integer(2))});
    const size_t s = size_t(cs.integer(0));
    if (it != index.end() && s < t.surveys.size()) t.cells[it->second].states[s] = cs.text(3);
  }
  {
    Stmt d = db.prepare("SELECT survey_id, crack_id FROM detections ORDER BY fid");
    t.detection_cracks.assign(t.surveys.size(), {});
    while (d.step())
      if (size_t(d.integer(0)) < t.surveys.size()) t.detection_cracks[size_t(d.integer(0))].push_back(int(d.integer(1)));
  }
  std::map<int, std::string> geometry;
  t.cracks = readCracks(db, &geometry);
  for (const Track& c : t.cracks)
    t.crack_rings.push_back(geometry[c.id].empty() ? core::Polygon{} : openRing(blobPoints(geometry[c.id])));
  db.exec("COMMIT");
  return t;
}

}  // namespace shm::twin
