#include "traffic/sumo/sumo_source.hpp"

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/fcd_replay.hpp"
#include "traffic/incident.hpp"
#include "traffic/net_file.hpp"
#include "traffic/sumo/fixed_count.hpp"
#include "traffic/sumo/net_reader.hpp"
#include "traffic/sumo/step_watchdog.hpp"
#include "traffic/sumo/sumo_call.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

namespace shm::traffic::sumo {
namespace {

using Clock = std::chrono::steady_clock;

/// A temporary folder removed with its contents when the owner goes.
class TempDir {
public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "shm-traffic-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw core::Error("traffic", "cannot create a temporary folder in " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

class Source final : public SumoSource {
public:
  Source(std::unique_ptr<SumoClient> client, const config::TrafficConfig& cfg, const TrafficRun& run,
         const std::string& binary)
      : client_(std::move(client)), step_(cfg.step_length_s), watchdog_(cfg.step_timeout_s) {
    if (!(step_ > 0.0)) throw core::Error("traffic", "step length must be > 0 s");
    if (client_->running())
      throw core::Error("traffic", std::string("a ") + client_->name() +
                                       " simulation is already running in this process (one at a time)");
    try {
      init(cfg, run, binary);
    } catch (...) {
      close();
      throw;
    }
  }

  ~Source() override { close(); }

  void advance(double seconds) override { stepBy(stepsFor(seconds, step_)); }
  double time() const override { return double(steps_ - warmupSteps_) * step_; }
  const std::vector<Footprint>& footprints() const override { return footprints_; }
  double stepLength() const override { return step_; }
  const core::BridgeGeometry& geometry() const override { return watch_.deck; }
  const SourceTimes& times() const override { return times_; }

private:
  void close() {
    if (!open_) return;
    open_ = false;
    client_->close();
  }

  void init(const config::TrafficConfig& cfg, const TrafficRun& run, const std::string& binary) {
    const std::vector<NetEdge> edges = readNetEdges(run.net);
    std::vector<std::string> cmd{binary, "-n", run.net};
    cmd.insert(cmd.end(), quietOptions().begin(), quietOptions().end());
    // sumo-gui runs without a click on Play and closes with the run.
    if (cfg.gui) cmd.insert(cmd.end(), {"--start", "--quit-on-end"});
    sumoCall("SUMO could not load " + run.net, [&] {
      watchdog_.guard(client_->name(), StepWatchdog::kStart, 0.0, StepWatchdog::kLoadSteps, [&] { client_->start(cmd); });
      return 0;
    });
    open_ = true;
    const BridgeNet net =
        sumoCall("reading " + run.net, [&] { return readLoadedNet(*client_, run.net, edges, cfg.bridge_edges, cfg.shoulder_m); });
    watch_.deck = net.geometry;
    watch_.lane_data = cfg.fixed_count >= 0;

    std::vector<std::string> routeFiles = run.route_files;
    const bool standing = cfg.incidents > 0 || cfg.density == config::Density::Jam;
    if (standing && cfg.fixed_count >= 0)
      throw core::Error("traffic", "traffic.incidents and density jam need flows: traffic.fixed_count must be -1, not " +
                                       std::to_string(cfg.fixed_count));
    if (standing && !routeFiles.empty())
      throw core::Error("traffic", "traffic.incidents and density jam stop vehicles on the generated routes; "
                                   "they cannot be used with route files of one's own");
    if (cfg.fixed_count >= 0 || routeFiles.empty()) {
      std::vector<BridgeRoute> routes = bridgeRoutes(net.roads, net.bridge_edges);
      FlowSpec spec;
      spec.vph_per_lane = cfg.fixed_count >= 0 ? 0.0 : cfg.flow_per_lane_vph[size_t(cfg.density)];
      spec.mix = cfg.mix;
      spec.max_speed_mps = cfg.max_speed_mps;
      spec.exit_routes = cfg.density == config::Density::Jam;
      routeFiles = {tmp_.file("bridge.rou.xml")};
      writeRoutes(routeFiles[0], routes, spec);
      if (standing) stops_.emplace(routes, net.roads, cfg, cfg.warmup_s, run.seed);
      if (stops_ && stops_->empty()) stops_.reset();
      if (cfg.fixed_count >= 0) fixed_.emplace(cfg.fixed_count, std::move(routes));
    }
    std::string joined;
    for (const auto& f : routeFiles) joined += (joined.empty() ? "" : ",") + f;
    std::vector<std::string> args{"-n", run.net, "-r", joined, "--step-length", core::significant(step_, 12),
                                  "--seed", std::to_string(run.seed % 2147483648ULL), "--begin", "0"};
    args.insert(args.end(), quietOptions().begin(), quietOptions().end());
    if (cfg.gui) args.insert(args.end(), {"--start", "--quit-on-end"});
    if (!cfg.fcd_output.empty()) args.insert(args.end(), {"--fcd-output", cfg.fcd_output, "--precision", "6"});
    if (fixed_) args.insert(args.end(), {"--collision.action", "none", "--time-to-teleport", "-1"});
    sumoCall("SUMO could not load the routes", [&] {
      watchdog_.guard(client_->name(), StepWatchdog::kLoad, 0.0, StepWatchdog::kLoadSteps, [&] { client_->load(args); });
      return 0;
    });
    if (!cfg.fcd_output.empty()) writeSizes(vehicleSizesPath(cfg.fcd_output));

    sumoCall("SUMO subscription", [&] {
      client_->watch(watch_);
      return 0;
    });
    if (fixed_) sumoCall("fixed count", [&] {
      fixed_->place(*client_);
      return 0;
    });
    warmupSteps_ = std::lround(cfg.warmup_s / step_);
    if (warmupSteps_ > 0) stepBy(warmupSteps_, false);
    else refresh();
    if (fixed_) fixed_->check(footprints_.size(), "after warm-up");
  }

  void writeSizes(const std::string& path) {
    std::map<std::string, VehicleSize> sizes;
    for (const auto& t : client_->typeIds()) {
      const Size s = client_->typeSize(t);
      sizes[t] = {s.length_m, s.width_m};
    }
    writeVehicleSizes(path, sizes);
  }

  /// `check`: the fixed count is checked after every step, so an advance of n steps and n
  /// advances of one step see the same (run_ahead.hpp mixes both).
  void stepBy(long n, bool check = true) {
    try {
      if (fixed_) {
        const auto length = [this](const VehicleState& v) { return sizeOf(v.type, v.id).length_m; };
        for (long i = 0; i < n; ++i) {
          fixed_->keep(*client_, near_, step_, length);
          ++steps_;
          watchdog_.guard(client_->name(), steps_, double(steps_) * step_, 1, [&] {
            timedStep(1);
            refresh();
          });
          if (check && !fixed_->holds(footprints_.size()))
            fixed_->check(footprints_.size(), "at t = " + core::significant(time(), 12) + " s");
        }
      } else if (stops_) {
        // One step at a time, so each stop is placed at its own step whatever the client.
        for (long i = 0; i < n; ++i) {
          for (const TrafficStop& s : stops_->due(double(steps_) * step_))
            client_->addStoppedVehicle(s.id, s.route, s.edge, s.lane, s.pos_m, s.duration_s);
          ++steps_;
          client_->step(1, double(steps_) * step_);
        }
        refresh();
      } else {
        steps_ += n;
        watchdog_.guard(client_->name(), steps_, double(steps_) * step_, n, [&] {
          timedStep(n);
          refresh();
        });
      }
    } catch (const core::Error&) {
      throw;
    } catch (const std::exception& e) {
      // A SUMO that died or broke the connection: say which client and which step, once.
      throw core::Error("traffic", std::string(client_->name()) + ": SUMO step " + std::to_string(steps_) + " (t = " +
                                       core::significant(double(steps_) * step_, 12) + " s): " + firstLine(e.what()));
    }
  }

  void timedStep(long n) {
    const auto t0 = Clock::now();
    client_->step(n, double(steps_) * step_);
    times_.step_s += std::chrono::duration<double>(Clock::now() - t0).count();
  }

  /// Length and width of a vehicle type, read once per type. A type longer than the current reach
  /// widens the search from the next step on (both clients alike).
  const Size& sizeOf(const std::string& type, const std::string& vehicle) {
    auto it = sizes_.find(type);
    if (it != sizes_.end()) return it->second;
    Size t;
    try {
      t = client_->typeSize(type);
    } catch (const std::exception&) {
      // A vehicle-specific type ("type@vehicle") is not listed with the types; its id is unique.
      t = client_->vehicleSize(vehicle);
    }
    const double needed = std::hypot(t.length_m, t.width_m) + 2.0;
    if (needed > watch_.reach_m) {
      watch_.reach_m = needed;
      widen_ = true;
    }
    return sizes_.emplace(type, t).first->second;
  }

  void refresh() {
    const auto t0 = Clock::now();
    client_->vehicles(near_);
    footprints_.clear();
    for (const VehicleState& v : near_) {
      const Size& size = sizeOf(v.type, v.id);
      Footprint f;
      f.box = footprintFromSumo(v.front.x(), v.front.y(), v.angle_deg, size.length_m, size.width_m, watch_.deck.frame);
      if (!overlapsDeck(f.box, watch_.deck)) continue;
      f.id = v.id;
      f.type = v.type;
      f.speed_mps = v.speed_mps;
      footprints_.push_back(std::move(f));
    }
    if (widen_) {
      widen_ = false;
      client_->watch(watch_);
    }
    times_.read_s += std::chrono::duration<double>(Clock::now() - t0).count();
  }

  std::unique_ptr<SumoClient> client_;
  TempDir tmp_;
  double step_;
  bool open_ = false;
  DeckWatch watch_;                 ///< the deck and how far around it vehicles are read
  std::optional<FixedCount> fixed_;
  std::optional<StopPlan> stops_;   ///< incidents and jam's exit signals
  long steps_ = 0;
  long warmupSteps_ = 0;
  std::vector<VehicleState> near_;  ///< vehicles near the deck after the last step
  std::vector<Footprint> footprints_;
  std::map<std::string, Size> sizes_;
  bool widen_ = false;
  StepWatchdog watchdog_;           ///< ends the run when SUMO stops answering
  SourceTimes times_;               ///< time in SUMO's step and in the vehicle read, s
};

}  // namespace

std::unique_ptr<SumoSource> startEmbedded(const config::TrafficConfig& cfg, const TrafficRun& run) {
  return std::make_unique<Source>(libsumoClient(), cfg, run, "sumo");
}

std::unique_ptr<SumoSource> startTraci(const config::TrafficConfig& cfg, const TrafficRun& run) {
  checkNetFile(run.net);
  checkPortFree(cfg.port);
  // sumo-gui with no display would die at start with X11 noise and leave the socket unanswered.
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if (cfg.gui && (!display || !*display) && (!wayland || !*wayland))
    throw core::Error("traffic", "--gui needs a display: DISPLAY is not set (run without --gui, or under xvfb-run)");
  return std::make_unique<Source>(traciClient(cfg.port), cfg, run, cfg.gui ? "sumo-gui" : "sumo");
}

}  // namespace shm::traffic::sumo
