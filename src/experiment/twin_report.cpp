#include "experiment/twin_report.hpp"

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/output_dir.hpp"
#include "experiment/plot.hpp"
#include "twin/run_folder.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace shm::experiment {

namespace {

nlohmann::json crackJson(const twin::Track& t, const std::vector<twin::SurveyRow>& surveys) {
  const twin::Sighting& last = t.history.back();
  return {{"id", t.id},
          {"state", twin::toString(t.state)},
          {"first_seen", surveys[size_t(t.history.front().survey)].date},
          {"last_seen", surveys[size_t(last.survey)].date},
          {"surveys_seen", t.history.size()},
          {"deck_x", last.centre.x()},
          {"deck_y", last.centre.y()},
          {"length_m", last.length_m},
          {"width_m", last.width_m},
          {"width_rate_per_year", t.width_rate_per_year}};
}

// The change map: lon/lat drawn on a local plane (x scaled by cos(lat)), deck along the image.
deck::Image changeMap(const twin::TwinSnapshot& twin, const nlohmann::json& changes) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const core::Vec2& p : twin.deck_ring) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  const double k = std::cos(0.5 * (y0 + y1) * M_PI / 180.0);
  const double w = std::max(1e-12, (x1 - x0) * k), h = std::max(1e-12, y1 - y0);
  const int side = 1200, margin = 20;
  const double scale = (side - 2 * margin) / std::max(w, h);
  const int W = int(w * scale) + 2 * margin, H = int(h * scale) + 2 * margin;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto px = [&](const core::Vec2& p) {
    return cv::Point(margin + int(std::lround((p.x() - x0) * k * scale)), H - margin - int(std::lround((p.y() - y0) * scale)));
  };
  const auto poly = [&](const core::Polygon& ring) {
    std::vector<cv::Point> pts;
    for (const core::Vec2& p : ring) pts.push_back(px(p));
    return pts;
  };
  std::vector<std::vector<cv::Point>> deckPoly{poly(twin.deck_ring)};
  cv::fillPoly(img, deckPoly, cv::Scalar(215, 215, 215));
  std::set<std::pair<int, int>> overdue;
  for (const auto& c : changes.at("overdue_cells")) overdue.insert({c.at("col").get<int>(), c.at("row").get<int>()});
  for (const twin::CellHistory& c : twin.cells) {
    std::vector<std::vector<cv::Point>> p{poly(c.ring)};
    if (overdue.count({c.col, c.row})) cv::fillPoly(img, p, cv::Scalar(250, 170, 170));
    cv::polylines(img, p, true, cv::Scalar(120, 120, 140), 1);
  }
  for (size_t i = 0; i < twin.cracks.size(); ++i) {
    if (twin.crack_rings[i].size() < 3) continue;
    cv::Scalar colour(150, 150, 150);
    switch (twin.cracks[i].state) {
      case twin::TrackState::New: colour = cv::Scalar(220, 20, 20); break;
      case twin::TrackState::Growing: colour = cv::Scalar(245, 140, 0); break;
      case twin::TrackState::Stable: colour = cv::Scalar(30, 160, 60); break;
      case twin::TrackState::NotSeen: break;
    }
    std::vector<std::vector<cv::Point>> p{poly(twin.crack_rings[i])};
    cv::polylines(img, p, true, colour, 3, cv::LINE_AA);
    const cv::Rect r = cv::boundingRect(p.front());
    cv::putText(img, std::to_string(twin.cracks[i].id), {r.x + r.width + 3, r.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  }
  deck::Image out(W, H, 3);
  std::copy(img.data, img.data + out.data.size(), out.data.begin());
  return out;
}

}  // namespace

nlohmann::json twinChanges(const twin::TwinSnapshot& twin, const twin::TrackerConfig& tracker) {
  if (twin.surveys.empty()) throw core::Error("twin", "the twin holds no survey");
  const int last = int(twin.surveys.size()) - 1;
  nlohmann::json fresh = nlohmann::json::array(), grown = nlohmann::json::array(), all = nlohmann::json::array();
  for (const twin::Track& t : twin.cracks) {
    all.push_back(crackJson(t, twin.surveys));
    if (t.history.back().survey != last) continue;
    if (t.history.size() == 1) {
      if (last > 0) fresh.push_back(crackJson(t, twin.surveys));
      continue;
    }
    const twin::Sighting& before = t.history[t.history.size() - 2];
    if (before.width_m > 0 && t.history.back().width_m >= (1.0 + tracker.growing_step) * before.width_m) {
      nlohmann::json j = crackJson(t, twin.surveys);
      j["previous_width_m"] = before.width_m;
      j["previous_date"] = twin.surveys[size_t(before.survey)].date;
      grown.push_back(j);
    }
  }
  nlohmann::json overdue = nlohmann::json::array();
  const int today = twin::dayNumber(twin.surveys.back().date, "twin");
  for (const twin::CellHistory& c : twin.cells) {
    if (twin::inspected(c.states[size_t(last)])) continue;
    int lastInspected = -1;
    for (int s = last; s >= 0 && lastInspected < 0; --s)
      if (twin::inspected(c.states[size_t(s)])) lastInspected = s;
    nlohmann::json j = {{"col", c.col}, {"row", c.row}, {"state", c.states[size_t(last)]}};
    if (lastInspected >= 0) {
      j["last_inspected"] = twin.surveys[size_t(lastInspected)].date;
      j["days_since_inspection"] = today - twin::dayNumber(twin.surveys[size_t(lastInspected)].date, "twin");
    } else {
      j["last_inspected"] = nullptr;
    }
    overdue.push_back(j);
  }
  const twin::SurveyRow& s = twin.surveys.back();
  return {{"surveys", twin.surveys.size()},
          {"last_survey", {{"date", s.date}, {"density", s.density}, {"cars", s.cars}, {"policy", s.policy},
                           {"detector", s.detector}, {"coverage", s.coverage}, {"cells_not_inspected", s.cells_not_inspected},
                           {"detections", s.detections}}},
          {"previous_survey", last > 0 ? nlohmann::json(twin.surveys[size_t(last - 1)].date) : nlohmann::json(nullptr)},
          {"new_cracks", fresh},
          {"grown_cracks", grown},
          {"overdue_cells", overdue},
          {"cracks", all}};
}

void writeTwinReport(const std::string& twin_path, const std::filesystem::path& out) {
  const twin::TwinSnapshot twin = twin::readTwin(twin_path);
  const nlohmann::json changes = twinChanges(twin);
  core::OutputDir dir(out, "shm_twin report");

  std::ostringstream md;
  const nlohmann::json& last = changes.at("last_survey");
  md << "# Change report: " << twin_path << "\n\n"
     << "Survey " << changes.at("surveys").get<size_t>() << " on " << last.at("date").get<std::string>();
  if (!changes.at("previous_survey").is_null()) md << " (previous: " << changes.at("previous_survey").get<std::string>() << ")";
  md << ": traffic " << last.at("density").get<std::string>() << ", policy " << last.at("policy").get<std::string>()
     << ", detector " << last.at("detector").get<std::string>() << ", coverage "
     << core::fixed(100.0 * last.at("coverage").get<double>(), 1) << " %, " << last.at("cells_not_inspected").get<int>()
     << " cells not inspected because of traffic.\n\n";
  const auto table = [&](const char* title, const nlohmann::json& rows, bool previous) {
    md << "## " << title << " (" << rows.size() << ")\n\n";
    if (rows.empty()) {
      md << "None.\n\n";
      return;
    }
    md << "| crack | deck x (m) | deck y (m) | length (m) | width (m) |" << (previous ? " previous width (m) |" : "")
       << " width rate (1/year) | first seen |\n|---|---|---|---|---|" << (previous ? "---|" : "") << "---|---|\n";
    for (const auto& r : rows) {
      md << "| " << r.at("id").get<int>() << " | " << core::fixed(r.at("deck_x").get<double>(), 1) << " | "
         << core::fixed(r.at("deck_y").get<double>(), 1) << " | " << core::fixed(r.at("length_m").get<double>(), 2) << " | "
         << core::fixed(r.at("width_m").get<double>(), 3) << " | ";
      if (previous) md << core::fixed(r.at("previous_width_m").get<double>(), 3) << " | ";
      md << core::fixed(r.at("width_rate_per_year").get<double>(), 2) << " | " << r.at("first_seen").get<std::string>() << " |\n";
    }
    md << "\n";
  };
  table("New cracks since the last survey", changes.at("new_cracks"), false);
  table("Cracks grown since their previous sighting", changes.at("grown_cracks"), true);
  md << "## Cells overdue for inspection (" << changes.at("overdue_cells").size() << ")\n\n";
  if (changes.at("overdue_cells").empty()) md << "None.\n\n";
  else {
    md << "| col | row | state at the last survey | last inspected |\n|---|---|---|---|\n";
    for (const auto& c : changes.at("overdue_cells"))
      md << "| " << c.at("col").get<int>() << " | " << c.at("row").get<int>() << " | " << c.at("state").get<std::string>()
         << " | " << (c.at("last_inspected").is_null() ? std::string("never") : c.at("last_inspected").get<std::string>()) << " |\n";
    md << "\n";
  }
  md << "Plots: plots/crack_widths.png (measured width of each tracked crack over time), change_map.png (overdue cells red; "
        "cracks: new red, growing orange, stable green, not seen grey).\n";

  std::vector<Series> series;
  for (const twin::Track& t : twin.cracks) {
    Series s{"crack " + std::to_string(t.id), {}, {}};
    for (const twin::Sighting& h : t.history) s.x.push_back(h.day), s.y.push_back(h.width_m);
    series.push_back(std::move(s));
  }
  deck::writePng(dir.stage("plots/crack_widths.png").string(),
                 lineChart("Measured crack width over time", "days since the first survey", "width (m)", series));
  deck::writePng(dir.stage("change_map.png").string(), changeMap(twin, changes));
  dir.writeText("report.md", md.str());
  dir.writeText("report.json", changes.dump(2) + "\n");
  dir.commit();
}

}  // namespace shm::experiment
