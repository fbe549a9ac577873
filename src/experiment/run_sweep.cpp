#include "experiment/run_sweep.hpp"

#include "core/error.hpp"
#include "core/progress.hpp"
#include "experiment/failure.hpp"
#include "core/output_dir.hpp"
#include "experiment/paired.hpp"
#include "experiment/plot.hpp"
#include "experiment/recorder.hpp"
#include "experiment/report.hpp"
#include "experiment/traffic_run.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <memory>
#include <optional>

namespace fs = std::filesystem;

namespace shm::experiment {
namespace {

/// The video's file: inside --out it is staged with the rest, so it arrives with them (`inside`).
std::unique_ptr<Recorder> makeRecorder(const std::string& record, const fs::path& out, core::OutputDir& dir,
                                       bool& inside) {
  const fs::path rel = fs::weakly_canonical(fs::absolute(record)).lexically_relative(fs::weakly_canonical(fs::absolute(out)));
  inside = !rel.empty() && *rel.begin() != "..";
  return std::make_unique<Recorder>(inside ? dir.stage(rel.string()).string() : record);
}

/// The staging folder, made by rank 0 and joined by the others; a failure on rank 0 fails all.
core::OutputDir stagingFor(const fs::path& out, const dist::Communicator& comm) {
  std::optional<core::OutputDir> dir;
  std::string staging;
  try {
    if (comm.rank() == 0) staging = dir.emplace(out, "shm_cosim").staging().string();
  } catch (...) {
    staging = "!" + encodeFailure(std::current_exception());
  }
  comm.broadcast(staging);
  if (staging.starts_with("!")) rethrowFailure(staging.substr(1));
  return dir ? std::move(*dir) : core::OutputDir::join(out, staging);
}

/// Whether episodes.csv has the close-up columns: some cell of the sweep takes close-ups.
bool closeupColumns(const SweepPlan& plan) {
  return std::any_of(plan.settings.begin(), plan.settings.end(),
                     [](const config::Settings& s) { return config::secondLook(s.detect); });
}

/// This rank's cells as {"cell", "summary", "csv"} (csv for inspection cells only).
nlohmann::json runMine(const SweepPlan& plan, const dist::Communicator& comm, core::OutputDir& dir,
                       std::unique_ptr<Recorder>& recorder, size_t& cells) {
  const bool root = comm.rank() == 0;
  auto mine = [&](size_t cell) { return int(cell % size_t(comm.size())) == comm.rank(); };
  nlohmann::json local = nlohmann::json::array();
  cells = plan.settings.size();
  if (plan.duration_s > 0) {
    for (size_t i = 0; i < plan.settings.size(); ++i)
      if (mine(i))
        local.push_back({{"cell", i},
                         {"summary", toJson(runTraffic(plan.settings[i], plan.net, plan.duration_s, plan.progress && root))}});
    return local;
  }
  std::vector<CellSpec> specs;
  for (const auto& s : plan.settings)
    for (auto p : plan.policies) specs.push_back({s, plan.net, p, plan.model, plan.episodes, plan.features});
  cells = specs.size();
  size_t localCells = 0;
  for (size_t i = 0; i < specs.size(); ++i) localCells += mine(i);
  core::Progress progress("episodes", double(localCells * size_t(plan.episodes)), !plan.progress || !root);
  size_t done = 0;  // this rank's cells finished
  for (size_t i = 0; i < specs.size(); ++i) {
    if (!mine(i)) continue;
    const std::string name = cellName(specs[i]);
    env::FrameCallback onFrame;
    if (i == 0 && recorder) onFrame = [&](const env::InspectionEnv& e) { recorder->frame(e); };
    auto onEpisode = [&](int n, const env::EpisodeResult& e) {
      progress.update(double(done * size_t(plan.episodes) + size_t(n)),
                      name + "  reward " + std::to_string(int(e.metrics.total_reward)));
    };
    // The crack map of each cell's first episode, as the UAV reports it to the base.
    auto onEnv = [&](const env::InspectionEnv& e, const env::EpisodeResult& r, int index) {
      if (index == 0) writeCrackMap(dir, name + "/crack_map", e, r, specs[i].net, specs[i].settings.geo);
    };
    // A survey of a large deck takes minutes: the line moves with its cells, not only per episode.
    auto onProgress = [&](double episodes) { progress.update(double(done * size_t(plan.episodes)) + episodes, name); };
    const CellResult r = runCell(specs[i], onEpisode, onEnv, onFrame, plan.progress && root ? onProgress : ProgressCallback{});
    nlohmann::json times = nlohmann::json::array(), bounds = nlohmann::json::array();
    for (const env::EpisodeResult& e : r.episodes) {
      times.push_back(e.metrics.completion_time_s);
      bounds.push_back(e.lower_bound_s);
    }
    local.push_back({{"cell", i},
                     {"summary", summaryJson(r)},
                     {"csv", episodesCsvRows(r, closeupColumns(plan))},
                     {"times", times},
                     {"bounds", bounds}});
    ++done;
  }
  progress.finish();
  return local;
}

std::vector<double> numbers(const nlohmann::json& a) { return a.get<std::vector<double>>(); }

}  // namespace

void addPairedFigures(std::vector<nlohmann::json*>& cells, const std::vector<PolicyKind>& policies, PolicyKind reference) {
  const auto cellOf = [&](PolicyKind p) -> const nlohmann::json* {
    for (size_t k = 0; k < policies.size(); ++k)
      if (policies[k] == p) return cells[k];
    return nullptr;
  };
  const nlohmann::json* ref = cellOf(reference);
  const nlohmann::json* oracle = cellOf(PolicyKind::Oracle);
  for (nlohmann::json* c : cells) {
    const std::vector<double> times = numbers((*c)["times"]), bounds = numbers((*c)["bounds"]);
    nlohmann::json& summary = (*c)["summary"];
    if (ref) summary["paired"] = pairedJson(pairedRatios(times, numbers((*ref)["times"])), toString(reference));
    if (oracle) summary["over_oracle"] = pairedJson(pairedRatios(times, numbers((*oracle)["times"])), "oracle");
    if (!bounds.empty() && std::all_of(bounds.begin(), bounds.end(), [](double b) { return b > 0.0; }))
      summary["over_bound"] = pairedJson(pairedRatios(times, bounds), "lower_bound");
  }
}

std::string cellName(const CellSpec& c) {
  const config::Settings& s = c.settings;
  std::string n = std::string("density-") + config::toString(s.traffic.density);
  if (s.traffic.fixed_count >= 0) n += "_cars-" + std::to_string(s.traffic.fixed_count);
  if (s.traffic.incidents > 0) n += "_incidents-" + std::to_string(s.traffic.incidents);
  n += "_cracks-" + std::to_string(s.cracks.count) + "_false-" + std::to_string(s.cracks.false_count) + "_" +
       config::toString(s.detect.kind) + "_" + toString(c.policy);
  return n;
}

void runSweep(const SweepPlan& plan, const dist::Communicator& comm, const fs::path& out) {
  const bool root = comm.rank() == 0;
  core::OutputDir dir = stagingFor(out, comm);
  // A failure is kept so that every rank still reaches the gather below instead of leaving the
  // others waiting.
  nlohmann::json local;
  std::string error;
  size_t cells = 0;
  std::unique_ptr<Recorder> recorder;
  bool videoInside = false;
  try {
    // The video's folder is checked before anything runs.
    if (!plan.record.empty() && root && plan.duration_s <= 0) recorder = makeRecorder(plan.record, out, dir, videoInside);
    local = runMine(plan, comm, dir, recorder, cells);
  } catch (...) {
    error = encodeFailure(std::current_exception());
  }

  // Rank 0 puts the cells back in sweep order; the first failure (in rank order) fails every rank.
  const std::vector<std::string> parts = comm.gather(error.empty() ? local.dump() : "!" + error);
  std::vector<nlohmann::json> byCell(cells);
  for (const std::string& part : parts) {
    if (part.starts_with("!")) {
      if (error.empty()) error = part.substr(1);
      continue;
    }
    for (nlohmann::json& c : nlohmann::json::parse(part)) {
      const size_t cell = c["cell"].get<size_t>();
      byCell[cell] = std::move(c);
    }
  }
  comm.broadcast(error);
  if (!error.empty()) rethrowFailure(error);
  if (!root) return;  // its crack maps are in the staging folder, written before the gather

  // Cells of a setting are flown by every policy in turn, over the same episode seeds.
  if (plan.duration_s <= 0)
    for (size_t first = 0; first < byCell.size(); first += plan.policies.size()) {
      std::vector<nlohmann::json*> setting;
      for (size_t k = 0; k < plan.policies.size(); ++k) setting.push_back(&byCell[first + k]);
      addPairedFigures(setting, plan.policies, plan.reference);
    }
  nlohmann::json runs = nlohmann::json::array();
  std::string csv = episodesCsvHeader(closeupColumns(plan)), tables = tablesMarkdownHeader(), paired;
  for (const nlohmann::json& c : byCell) {
    runs.push_back(c["summary"]);
    if (c.contains("csv")) {
      csv += c["csv"].get<std::string>();
      tables += tablesMarkdownRow(c["summary"]);
      paired += pairedMarkdownRow(c["summary"]);
    }
  }
  if (!paired.empty()) tables += "\n" + pairedMarkdownHeader() + paired;
  // The video is finished first and moved to its name last, beside the rest of the results: a
  // failure anywhere leaves neither it nor --out.
  if (recorder) recorder->finish();
  if (plan.duration_s <= 0) {
    dir.writeText("episodes.csv", csv);
    dir.writeText("tables.md", tables);
    writePlots(dir, runs);
  }
  nlohmann::json summary = {{"tool", "shm_cosim " SHM_VERSION}, {"runs", runs}};
  dir.writeText("summary.json", summary.dump(2) + "\n");
  if (recorder && videoInside) recorder->commit();
  dir.commit();
  if (recorder && !videoInside) recorder->commit();
}

}  // namespace shm::experiment
