#include "experiment/report.hpp"

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "config/detect.hpp"
#include "config/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace shm::experiment {
namespace {

using core::fixed;
using nlohmann::json;

const std::vector<int> kFalseCracks = {0, 1, 2, 5};

/// "mean ± half" of a summary key and its _ci95 partner; "-" where the mean is not a number.
std::string plusMinus(double mean, double half, int digits = 1) {
  if (std::isnan(mean)) return "-";
  return fixed(mean, digits) + " ± " + fixed(half, digits);
}

std::string plusMinus(const json& run, const std::string& key, int digits = 1) {
  return plusMinus(figure(run, key), figure(run, key + "_ci95"), digits);
}

std::string detectedOfTotal(const json& run) {
  return fixed(figure(run, "cracks_detected"), 1) + " / " + fixed(figure(run, "cracks_total"), 0);
}

std::string text(const json& run, const char* key) {
  return run.contains(key) && run[key].is_string() ? run[key].get<std::string>() : std::string("?");
}

int whole(const json& run, const char* key) { return run.contains(key) ? run[key].get<int>() : 0; }

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
  return out + "\n";
}

}  // namespace

double truncatedShare(const json& run) { return 1.0 - figure(run, "completed_fraction"); }

const std::vector<std::string>& reportDensities() {
  // The free-flow densities: jam is reported in the congestion tables, not as a column of these.
  static const std::vector<std::string> d = [] {
    std::vector<std::string> names = config::densityNames();
    names.erase(names.begin() + int(config::Density::Jam), names.end());
    return names;
  }();
  return d;
}

const std::vector<std::string>& reportDetectors() { return config::detectorNames(); }

std::string pairedMarkdownHeader() {
  return "| density | incidents | cars | false cracks | detector | policy | episodes | reference | time / reference "
         "(95 % bootstrap CI) | IQM | share faster | verdict | time / oracle (95 % CI) | time / lower bound (95 % CI) |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string pairedMarkdownRow(const json& j) {
  if (!j.contains("paired") && !j.contains("over_oracle") && !j.contains("over_bound")) return "";
  const auto ratio = [&](const char* key) {
    if (!j.contains(key)) return std::string("-");
    const json& p = j[key];
    return fixed(figure(p, "mean_ratio"), 3) + " [" + fixed(figure(p, "ci95_low"), 3) + ", " +
           fixed(figure(p, "ci95_high"), 3) + "]";
  };
  const bool paired = j.contains("paired");
  const json p = paired ? j["paired"] : json::object();
  const std::string verdict = !paired                     ? "-"
                              : p.value("faster_holds", false) ? "faster"
                              : p.value("slower_holds", false) ? "slower"
                                                               : "no difference shown";
  const int cars = whole(j, "cars");
  return "| " + text(j, "density") + " | " + std::to_string(whole(j, "incidents")) + " | " +
         (cars < 0 ? std::string("-") : std::to_string(cars)) + " | " + std::to_string(whole(j, "false_cracks")) + " | " +
         text(j, "detector") + " | " + text(j, "policy") + " | " + std::to_string(whole(j, "episodes")) + " | " +
         (paired ? text(p, "reference") : std::string("-")) + " | " + ratio("paired") + " | " +
         (paired ? fixed(figure(p, "iqm_ratio"), 3) : std::string("-")) + " | " +
         (paired ? fixed(figure(p, "share_faster"), 2) : std::string("-")) + " | " + verdict + " | " + ratio("over_oracle") +
         " | " + ratio("over_bound") + " |\n";
}

double figure(const json& run, const std::string& key) {
  const auto it = run.find(key);
  return it != run.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

ReportCells::Key ReportCells::keyOf(const json& run) {
  const int cars = whole(run, "cars");
  return {cars >= 0 ? std::string("cars") : text(run, "density"), cars, whole(run, "cracks"), whole(run, "false_cracks"),
          text(run, "detector"), text(run, "policy")};
}

ReportCells::ReportCells(const std::vector<json>& runs) {
  std::map<Key, json> byKey;
  for (const json& run : runs) {
    const Key key = keyOf(run);
    if (!byKey.emplace(key, run).second)
      throw core::Error("report", "two cells with the setting density " + std::get<0>(key) + ", cars " +
                                      std::to_string(std::get<1>(key)) + ", cracks " + std::to_string(std::get<2>(key)) +
                                      ", false cracks " + std::to_string(std::get<3>(key)) + ", detector " +
                                      std::get<4>(key) + ", policy " + std::get<5>(key) +
                                      ": give each sweep folder once, and the congestion sweeps apart");
  }
  cells_.assign(byKey.begin(), byKey.end());
}

const json* ReportCells::find(const Key& key) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), key,
                                   [](const std::pair<Key, json>& c, const Key& k) { return c.first < k; });
  return it != cells_.end() && it->first == key ? &it->second : nullptr;
}

std::string schemeTable(const ReportCells& cells, const std::string& detector, const std::string& axis,
                        const std::string& title) {
  const bool byCars = axis == "cars";
  auto cell = [&](const std::string& v, int false_cracks) {
    return byCars ? cells.find({"cars", std::stoi(v), kTableCracks, false_cracks, detector, "ppo"})
                  : cells.find({v, -1, kTableCracks, false_cracks, detector, "ppo"});
  };
  std::vector<std::string> lines = {
      "**" + title + "**", "",
      std::string("| false cracks | ") + (byCars ? "cars" : "density") +
          " | episodes | average reward | completion time (% of reference) | completion time s | "
          "cracks detected / total | false detections | pauses | skips |",
      "|---|---|---|---|---|---|---|---|---|---|"};
  const json* ref = cell(byCars ? "0" : "none", 0);
  const double refTime = ref ? figure(*ref, "mean_completion_time_s") : std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::string> values = byCars ? std::vector<std::string>{"0", "2"} : reportDensities();
  for (int false_cracks : kFalseCracks)
    for (const std::string& v : values) {
      const json* c = cell(v, false_cracks);
      if (!c) continue;
      const double t = figure(*c, "mean_completion_time_s"), half = figure(*c, "mean_completion_time_s_ci95");
      lines.push_back("| " + std::to_string(false_cracks) + " | " + v + " | " + std::to_string(whole(*c, "episodes")) +
                      " | " + plusMinus(*c, "mean_reward") + " | " + plusMinus(100 * t / refTime, 100 * half / refTime) +
                      " | " + plusMinus(t, half) + " | " + detectedOfTotal(*c) + " | " + plusMinus(*c, "false_detections") +
                      " | " + plusMinus(*c, "pauses") + " | " + plusMinus(*c, "skips") + " |");
    }
  lines.push_back("");
  lines.push_back(std::string("Reference (100 %): false cracks 0, ") + (byCars ? "cars 0" : "density none") + ", " +
                  fixed(refTime, 1) +
                  " s. Intervals are 95 % Student t over episodes; the relative time's interval treats the reference "
                  "as exact.");
  return joinLines(lines);
}

std::string policiesTable(const ReportCells& cells) {
  std::vector<std::string> lines = {
      "| density | detector | policy | episodes | reward | completion time s | cracks detected / total | "
      "false detections | coverage | pauses | skips | vehicles on deck |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|"};
  for (const std::string& density : reportDensities())
    for (const std::string& detector : reportDetectors())
      for (const char* policy : {"ppo", "lawnmower", "random"}) {
        const json* c = cells.find({density, -1, kTableCracks, 0, detector, policy});
        if (!c) continue;
        lines.push_back("| " + density + " | " + detector + " | " + policy + " | " + std::to_string(whole(*c, "episodes")) +
                        " | " + plusMinus(*c, "mean_reward") + " | " + plusMinus(*c, "mean_completion_time_s") + " | " +
                        detectedOfTotal(*c) + " | " + plusMinus(*c, "false_detections") + " | " +
                        fixed(figure(*c, "coverage"), 3) + " | " + plusMinus(*c, "pauses") + " | " + plusMinus(*c, "skips") +
                        " | " + fixed(figure(*c, "mean_vehicles_on_deck"), 0) + " |");
      }
  return joinLines(lines);
}

std::string detectorsTable(const std::vector<json>& evaluations, const std::vector<json>& bench) {
  std::map<std::string, json> byDetector, byName;
  for (const json& e : evaluations) byDetector[text(e, "detector")] = e;
  for (const json& b : bench) byName[text(b, "name")] = b;
  // The paper's Table III: ms per image and accuracy of each detector.
  const std::map<std::string, std::pair<std::string, std::string>> paper = {{"canny", {"22", "0.87"}},
                                                                            {"cnn", {"60", "0.996"}}};
  std::vector<std::string> lines = {
      "| detector | ms per 512 x 512 frame (1 core) | paper ms per image | close-up accuracy | precision | recall | "
      "F1 | paper accuracy | held-out images | crack recall on rendered frames | false detections per frame |",
      "|---|---|---|---|---|---|---|---|---|---|---|"};
  for (const std::string& d : reportDetectors()) {
    const json e = byDetector.count(d) ? byDetector[d] : json::object();
    auto benchValue = [&](const std::string& suffix) {
      const auto it = byName.find(d + suffix);
      return it == byName.end() ? std::numeric_limits<double>::quiet_NaN() : figure(it->second, "value");
    };
    lines.push_back("| " + d + " | " + fixed(benchValue("_frame_ms"), 2) + " | " + paper.at(d).first + " | " +
                    fixed(figure(e, "accuracy"), 3) + " | " + fixed(figure(e, "precision"), 3) + " | " +
                    fixed(figure(e, "recall"), 3) + " | " + fixed(figure(e, "f1"), 3) + " | " + paper.at(d).second +
                    " | " + std::to_string(whole(e, "images")) + " | " + fixed(benchValue("_frame_crack_recall"), 3) +
                    " | " + fixed(benchValue("_frame_false_detections"), 2) + " |");
  }
  return joinLines(lines);
}

const std::vector<std::string>& congestionPolicies() {
  static const std::vector<std::string> p = {"lawnmower", "greedy", "queue-aware", "ppo", "oracle"};
  return p;
}

CongestionCells::CongestionCells(const std::vector<json>& runs) {
  for (const json& r : runs) {
    const Setting s{text(r, "density"), whole(r, "incidents")};
    if (!cells_.count(s)) settings_.push_back(s);
    cells_[s][text(r, "policy")] = r;
  }
  auto rank = [](const Setting& s) {
    const auto& d = reportDensities();
    return int(std::find(d.begin(), d.end(), s.first) - d.begin()) * 100 + s.second;  // jam after the free-flow levels
  };
  std::stable_sort(settings_.begin(), settings_.end(), [&](const Setting& a, const Setting& b) { return rank(a) < rank(b); });
}

const json* CongestionCells::find(const Setting& setting, const std::string& policy) const {
  const auto s = cells_.find(setting);
  if (s == cells_.end()) return nullptr;
  const auto p = s->second.find(policy);
  return p == s->second.end() ? nullptr : &p->second;
}

std::vector<json> CongestionCells::ordered() const {
  std::vector<json> out;
  for (const Setting& s : settings_)
    for (const auto& [policy, run] : cells_.at(s)) out.push_back(run);
  return out;
}

std::vector<std::string> liveDensities(const std::vector<json>& runs) {
  std::vector<std::string> out;
  for (int d = 0; d <= int(config::Density::Jam); ++d) {
    const std::string name = config::toString(config::Density(d));
    if (std::any_of(runs.begin(), runs.end(), [&](const json& r) { return whole(r, "cars") < 0 && text(r, "density") == name; }))
      out.push_back(name);
  }
  return out;
}

std::string headlineTables(const std::vector<json>& runs, const ReportCells& cells, const CongestionCells& congestion) {
  const std::vector<std::string> densities = liveDensities(runs);
  if (densities.empty()) return "";
  std::set<std::string> detectors, policies;
  for (const json& r : runs) {
    detectors.insert(text(r, "detector"));
    policies.insert(text(r, "policy"));
  }
  std::vector<const json*> rows;
  for (const std::string& d : detectors)
    for (const std::string& p : policies)
      if (const json* c = cells.find({densities.back(), -1, kTableCracks, 0, d, p})) rows.push_back(c);
  if (rows.empty()) return "";
  double fewest = figure(*rows[0], "mean_vehicles_on_deck"), most = fewest;
  for (const json* r : rows) {
    fewest = std::min(fewest, figure(*r, "mean_vehicles_on_deck"));
    most = std::max(most, figure(*r, "mean_vehicles_on_deck"));
  }
  const std::string net = text(*rows[0], "net");
  std::vector<std::string> lines = {
      "Surveys of `" + net.substr(net.find_last_of('/') + 1) + "` at " + densities.back() + " traffic density (" +
          fixed(fewest, 0) + "-" + fixed(most, 0) + " vehicles on the deck), " + std::to_string(kTableCracks) +
          " real cracks, no false cracks, master seed " + std::to_string(rows[0]->at("seed").get<std::uint64_t>()) +
          "; per-episode means ± the half-width of their 95 % interval:",
      "",
      "| detector | policy | episodes | completion time s | reward | cracks found / real | false detections | pauses | skips |",
      "|---|---|---|---|---|---|---|---|---|"};
  for (const json* r : rows)
    lines.push_back("| " + text(*r, "detector") + " | " + text(*r, "policy") + " | " + std::to_string(whole(*r, "episodes")) +
                    " | " + plusMinus(*r, "mean_completion_time_s") + " | " + plusMinus(*r, "mean_reward") + " | " +
                    detectedOfTotal(*r) + " | " + plusMinus(*r, "false_detections") + " | " + plusMinus(*r, "pauses") +
                    " | " + plusMinus(*r, "skips") + " |");
  const std::vector<json> jams = congestion.ordered();
  if (!jams.empty()) {
    // Each value as it first appears over the cells, in table order.
    auto firsts = [&](const char* key) {
      std::vector<std::string> out;
      for (const json& r : jams) {
        const std::string v = r.at(key).is_string() ? r.at(key).get<std::string>() : r.at(key).dump();
        if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
      }
      return out;
    };
    auto joined = [](const std::vector<std::string>& vs, const std::string& sep) {
      std::string out;
      for (const std::string& v : vs) out += (out.empty() ? "" : sep) + v;
      return out;
    };
    const std::vector<std::string> order = firsts("policy");
    std::string rule = "|---|---|";
    for (size_t i = 0; i < order.size(); ++i) rule += "---|";
    lines.insert(lines.end(), {"", "Standing traffic, completion time s by policy (cracks " + joined(firsts("cracks"), ", ") +
                                       "; detector " + joined(firsts("detector"), ", ") + "; episodes " +
                                       joined(firsts("episodes"), ", ") + "):",
                               "", "| density | incidents | " + joined(order, " | ") + " |", rule});
    for (const CongestionCells::Setting& s : congestion.settings()) {
      std::string line = "| " + s.first + " | " + std::to_string(s.second) + " | ";
      for (size_t i = 0; i < order.size(); ++i) {
        const json* c = congestion.find(s, order[i]);
        line += (i ? " | " : "") + (c ? plusMinus(*c, "mean_completion_time_s") : std::string("-"));
      }
      lines.push_back(line + " |");
    }
  }
  return joinLines(lines);
}

std::string congestionTable(const CongestionCells& cells) {
  if (cells.settings().empty()) return "";
  std::vector<std::string> lines = {
      "| density | incidents | policy | episodes | completion time s (95 % CI) | x lawnmower | pauses | skips | revisits "
      "| cells revisited | cells given up | cracks found | truncated |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|"};
  for (const CongestionCells::Setting& s : cells.settings()) {
    const json* base = cells.find(s, "lawnmower");
    for (const std::string& policy : congestionPolicies()) {
      const json* found = cells.find(s, policy);
      if (!found) continue;
      const json& r = *found;
      const std::string ratio =
          base ? fixed(figure(r, "mean_completion_time_s") / figure(*base, "mean_completion_time_s"), 2) : "-";
      lines.push_back("| " + s.first + " | " + std::to_string(s.second) + " | " + policy + " | " +
                      std::to_string(whole(r, "episodes")) + " | " + plusMinus(r, "mean_completion_time_s") + " | " + ratio +
                      " | " + fixed(figure(r, "pauses"), 1) + " | " + fixed(figure(r, "skips"), 1) + " | " +
                      fixed(figure(r, "revisits"), 1) + " | " + fixed(figure(r, "cells_revisited"), 1) + " | " +
                      fixed(figure(r, "cells_given_up"), 1) + " | " + detectedOfTotal(r) + " | " +
                      fixed(truncatedShare(r), 2) + " |");
    }
  }
  return joinLines(lines);
}

std::string missReasonsTable(const ReportCells& cells) {
  std::vector<const json*> rows;
  for (const auto& [key, run] : cells.all())
    if (std::get<1>(key) >= 0 && std::get<5>(key) == "ppo" && run.contains("miss_reasons")) rows.push_back(&run);
  if (rows.empty()) return "";
  std::stable_sort(rows.begin(), rows.end(), [](const json* a, const json* b) {
    return std::make_tuple(text(*a, "detector"), whole(*a, "cars"), whole(*a, "false_cracks")) <
           std::make_tuple(text(*b, "detector"), whole(*b, "cars"), whole(*b, "false_cracks"));
  });
  // Every reason any row has, sorted: a survey without close-ups has no rejected_at_closeup.
  std::vector<std::string> reasons;
  for (const json* r : rows)
    for (const auto& [reason, count] : (*r)["miss_reasons"].items())
      if (std::find(reasons.begin(), reasons.end(), reason) == reasons.end()) reasons.push_back(reason);
  std::sort(reasons.begin(), reasons.end());
  std::string header = "| detector | cars | false cracks | found / real | recall | ", rule = "|---|---|---|---|---|";
  for (size_t i = 0; i < reasons.size(); ++i) {
    std::string label = reasons[i];
    std::replace(label.begin(), label.end(), '_', ' ');
    header += (i ? " | " : "") + label;
    rule += "---|";
  }
  std::vector<std::string> lines = {header + " |", rule};
  for (const json* r : rows) {
    std::string line = "| " + text(*r, "detector") + " | " + std::to_string(whole(*r, "cars")) + " | " +
                       std::to_string(whole(*r, "false_cracks")) + " | " + detectedOfTotal(*r) + " | " +
                       plusMinus(*r, "detection_recall", 2) + " | ";
    for (size_t i = 0; i < reasons.size(); ++i)
      line += (i ? " | " : "") +
              ((*r)["miss_reasons"].contains(reasons[i]) ? fixed(figure((*r)["miss_reasons"], reasons[i]), 1) : std::string("-"));
    lines.push_back(line + " |");
  }
  return joinLines(lines);
}

std::string tablesMarkdownHeader() {
  return "| density | cars | false cracks | detector | policy | episodes | reward (95 % CI) | completion time s (95 % CI) "
         "| cracks detected / total | false detections | coverage | pauses | skips | vehicles on deck |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string tablesMarkdownRow(const json& j) {
  const int cars = whole(j, "cars");
  return "| " + text(j, "density") + " | " + (cars < 0 ? std::string("-") : std::to_string(cars)) + " | " +
         std::to_string(whole(j, "false_cracks")) + " | " + text(j, "detector") + " | " + text(j, "policy") + " | " +
         std::to_string(whole(j, "episodes")) + " | " + plusMinus(j, "mean_reward", 2) + " | " +
         plusMinus(j, "mean_completion_time_s") + " | " + fixed(figure(j, "cracks_detected"), 1) + " / " +
         fixed(figure(j, "cracks_total"), 1) + " | " + fixed(figure(j, "false_detections"), 1) + " | " +
         fixed(figure(j, "coverage"), 3) + " | " + fixed(figure(j, "pauses"), 1) + " | " + fixed(figure(j, "skips"), 1) +
         " | " + fixed(figure(j, "mean_vehicles_on_deck"), 1) + " |\n";
}

}  // namespace shm::experiment
