// shm_traffic._core: the C++ inspection env, the PPO trainer and trained policies for Python
// (pybind11). The Gymnasium-facing classes live in shm_traffic/*.py; this module only moves data:
// observations leave as numpy arrays that own the env's own buffer (no copy), actions and masks
// as plain ints and int8 arrays. The GIL is released while C++ steps, trains or acts, so Python
// threads can run envs side by side (each env is used by one thread at a time).

#include "experiment/settings.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "detect/detector.hpp"
#include "experiment/env_factory.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/training_run.hpp"
#include "rl/policy.hpp"
#include "rl/policy_file.hpp"
#include "rl/trainer.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace py = pybind11;
using namespace shm;

namespace {

// A float vector handed to numpy without a copy: the array keeps the moved Eigen buffer alive.
py::array_t<float> toNumpy(rl::Observation&& v) {
  auto* owned = new rl::Observation(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<rl::Observation*>(p); });
  return py::array_t<float>({owned->size()}, {sizeof(float)}, owned->data(), free);
}

py::array_t<std::int8_t> maskArray(const rl::ActionMask& mask) {
  py::array_t<std::int8_t> a(py::ssize_t(mask.size()));
  auto m = a.mutable_unchecked<1>();
  for (size_t i = 0; i < mask.size(); ++i) m(py::ssize_t(i)) = mask[i] ? 1 : 0;
  return a;
}

// Keyword arguments as (keyword, YAML value text): run-spec keywords and config keys with "__".
using Keywords = std::vector<std::pair<std::string, std::string>>;

// Settings from a YAML file (empty: defaults) and keyword arguments, each named in errors.
experiment::Settings settingsOf(const std::string& config, const Keywords& kv) {
  return experiment::loadSettings(config, experiment::keywordOverrides(kv));
}

py::dict metricsDict(const env::EpisodeMetrics& m) {
  py::dict d;
  d["episode_reward"] = m.total_reward;
  d["completion_time_s"] = m.completion_time_s;
  d["steps"] = m.steps;
  d["moves"] = m.moves;
  d["pauses"] = m.pauses;
  d["forced_pauses"] = m.forced_pauses;
  d["skips"] = m.skips;
  d["revisits"] = m.revisits;
  d["cracks_total"] = m.cracks_total;
  d["cracks_detected"] = m.cracks_detected;
  d["detections"] = m.detections;
  d["false_detections"] = m.false_detections;
  d["coverage"] = m.coverage;
  d["mean_vehicles_on_deck"] = m.mean_vehicles_on_deck;
  d["mean_occupancy"] = m.mean_occupancy;
  d["completed"] = m.completed;
  d["truncated"] = m.truncated;
  return d;
}

// One inspection env built as the apps build theirs (experiment::makeEnv).
class CoreEnv {
public:
  CoreEnv(const std::string& net, const std::string& config, const Keywords& kv,
          const std::string& traffic_mode, std::uint64_t traffic_seed) {
    settings_ = settingsOf(config, kv);
    net_ = experiment::resolveNet(net, settings_, "net");
    experiment::EnvOptions opts;
    opts.traffic = experiment::parseTrafficMode(traffic_mode);
    opts.traffic_seed = traffic_seed;
    py::gil_scoped_release release;
    bundle_ = experiment::makeEnv(settings_, net_, opts);
  }

  py::array_t<float> reset(std::uint64_t seed) {
    rl::Observation o;
    {
      py::gil_scoped_release release;
      o = env().reset(seed);
    }
    started_ = true;
    return toNumpy(std::move(o));
  }

  py::tuple step(int action) {
    episode("step");
    if (env().done()) throw std::runtime_error("step() after the episode ended: call reset()");
    checkAction(action);
    rl::StepResult r;
    {
      py::gil_scoped_release release;
      r = env().step(action);
    }
    py::dict info;
    for (const auto& [k, v] : r.info) info[py::str(k)] = v;
    return py::make_tuple(toNumpy(std::move(r.observation)), r.reward, r.terminated, r.truncated, info);
  }

  py::array_t<std::int8_t> actionMask() const {
    episode("action_mask");
    return maskArray(env().actionMask());
  }

  // The camera frame under the UAV as RGB (the camera is grey: the level in all three channels).
  py::array_t<std::uint8_t> frame() const {
    episode("frame");
    const deck::Image& img = env().frame().image;
    py::array_t<std::uint8_t> a({img.height, img.width, 3});
    auto m = a.mutable_unchecked<3>();
    for (int r = 0; r < img.height; ++r)
      for (int c = 0; c < img.width; ++c)
        for (int ch = 0; ch < 3; ++ch) m(r, c, ch) = img.at(r, c, img.channels == 3 ? ch : 0);
    return a;
  }

  // The trajectory a Python loop flew, flown again in C++ alone, for measuring what the binding
  // costs on the same work: reset(seeds[0]) outside the clock, then `actions` in order, each episode
  // end resetting with the next seed inside it (as the Python loop does). Wall seconds.
  double replay(const std::vector<std::uint64_t>& seeds, const std::vector<int>& actions) {
    if (seeds.empty()) throw core::Error("env", "replay needs at least one episode seed");
    for (const int a : actions) checkAction(a);
    py::gil_scoped_release release;
    size_t episode = 0;
    env().reset(seeds[0]);
    const auto t0 = std::chrono::steady_clock::now();
    for (const int a : actions) {
      const rl::StepResult r = env().step(a);
      if ((r.terminated || r.truncated) && episode + 1 < seeds.size()) env().reset(seeds[++episode]);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  py::dict metrics() const {
    episode("metrics");
    return metricsDict(env().metrics());
  }
  py::dict describe() const {
    py::dict d;
    const deck::DeckModel& deck = env().deck();
    d["net"] = net_;
    d["grid_cols"] = deck.grid.cols;
    d["grid_rows"] = deck.grid.rows;
    d["cell_m"] = deck.grid.cell_m;
    d["surveyable_cells"] = deck.surveyableCount();
    d["max_steps"] = settings_.env.max_steps;
    d["frame_px"] = settings_.camera.frame_px;
    d["hidden"] = settings_.ppo.hidden;
    return d;
  }
  int observationSize() const { return env().observationSize(); }
  int numActions() const { return env().numActions(); }
  env::InspectionEnv& env() const { return *bundle_.env; }

private:
  // The calls that read an episode's state have none to read before the first reset: Python's
  // RuntimeError (a call out of order), never a read of state that is not there.
  void episode(const char* method) const {
    if (!started_) throw std::runtime_error(std::string(method) + "() before reset(): call reset() first");
  }

  void checkAction(int action) const {
    if (action < 0 || action >= env().numActions())
      throw core::Error("env", "action " + std::to_string(action) + " is outside [0, " +
                                   std::to_string(env().numActions() - 1) + "]");
  }

  bool started_ = false;
  experiment::Settings settings_;
  std::string net_;
  experiment::EnvBundle bundle_;
};

// A trained actor-critic flying greedily (the shm_cosim --policy ppo way) or sampling.
class CorePolicy {
public:
  CorePolicy(const std::string& path, int obs_size, int num_actions, const std::vector<int>& hidden, bool greedy,
             std::uint64_t seed)
      : policy_(rl::loadPolicy(path.empty() ? experiment::shippedPolicy() : path, obs_size, num_actions, hidden), greedy),
        rng_(seed) {}

  int act(py::array_t<float, py::array::c_style | py::array::forcecast> obs,
          py::array_t<std::int8_t, py::array::c_style | py::array::forcecast> mask) {
    if (obs.ndim() != 1) throw core::Error("policy", "observation must be one-dimensional");
    if (mask.ndim() != 1) throw core::Error("policy", "action mask must be one-dimensional");
    const Eigen::Map<const rl::Observation> o(obs.data(), obs.shape(0));
    rl::ActionMask m(size_t(mask.size()));
    for (py::ssize_t i = 0; i < mask.size(); ++i) m[size_t(i)] = mask.data()[i] != 0;
    py::gil_scoped_release release;
    return policy_.act(o, m, rng_);
  }

private:
  rl::PpoPolicy policy_;
  core::Rng rng_;
};

// shm_train's arguments for the keyword arguments: run-spec settings as its flags, the seed as
// --seed, every other config key as --set KEY=VALUE, so a run from Python follows shm_train's rules.
experiment::TrainingArgs trainingArgs(const std::string& net, const std::string& config, const Keywords& kv,
                                      std::int64_t steps, const std::string& traffic_mode, int eval_episodes) {
  experiment::TrainingArgs a;
  a.net = net;
  a.config = config;
  a.steps = std::to_string(steps);
  a.traffic = traffic_mode;
  a.eval_episodes = std::to_string(eval_episodes);
  const experiment::RunSetting* detector = experiment::findRunSetting("--detector");
  for (const config::Override& o : experiment::keywordOverrides(kv)) {
    const auto& spec = experiment::runSettings();
    const auto s = std::find_if(spec.begin(), spec.end(), [&](const experiment::RunSetting& x) { return o.key == x.key; });
    if (o.key == "seed")
      a.seed = o.value;
    else if (s == spec.end())
      a.set.push_back(o.key + "=" + o.value);
    else if (&*s == detector)
      a.detector = o.value;
    else
      a.settings[s->flag] = o.value;
  }
  return a;
}

py::dict train(const std::string& net, const std::string& config, const Keywords& kv, std::int64_t steps,
               const std::string& out_dir, const std::string& traffic_mode, int eval_episodes, bool resume,
               const std::function<bool(py::dict)>& callback) {
  experiment::RunPlace place{resume ? "" : out_dir, resume ? out_dir : "", "out_dir", "out_dir"};
  experiment::TrainingRun run(trainingArgs(net, config, kv, steps, traffic_mode, eval_episodes), place,
                              rl::TrainOptions{}.checkpoint_every_s, 1, 0);
  rl::TrainCallback cb;
  if (callback)
    cb = [&](const rl::UpdateLog& log) {
      py::gil_scoped_acquire gil;
      py::dict d;
      d["update"] = log.update;
      d["total_updates"] = log.total_updates;
      d["steps"] = log.steps;
      d["mean_reward"] = log.mean_reward;
      d["mean_length"] = log.mean_length;
      d["steps_per_second"] = log.steps_per_second;
      if (log.evaluated) d["eval_mean_reward"] = log.eval.mean_reward;
      return callback(d);
    };
  rl::TrainResult r;
  {
    py::gil_scoped_release release;
    // shm_train's run: a user's folder is refused, a run's folder locked while in use.
    experiment::MixBundle mix = experiment::makeEnvMix(run.bridges(), run.envOptions());
    run.store();
    r = rl::train(*mix.env, run.settings().ppo, run.trainOptions(), cb);
  }
  py::dict d;
  d["steps"] = r.steps;
  d["updates"] = r.updates;
  d["stopped"] = r.stopped;
  d["policy_path"] = r.policy_path;
  d["checkpoint_path"] = r.checkpoint_path;
  d["curve_path"] = r.curve_path;
  if (!r.last_eval.episodes.empty()) d["eval_mean_reward"] = r.last_eval.mean_reward;
  return d;
}

// Observation and action sizes of the env `config` and `kv` describe, without building it (no SUMO).
std::pair<int, int> spaceSizes(const std::string& config, const Keywords& kv) {
  const experiment::Settings s = settingsOf(config, kv);
  return {env::ObservationLayout{s.env.obs_window, s.env.obs_coarse}.size(), env::kNumActions};
}

// The traffic backend ("libsumo", "traci", "fcd", "none") `config` and `kv` select.
std::string trafficBackend(const std::string& config, const Keywords& kv) {
  return config::toString(settingsOf(config, kv).traffic.backend);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "C++ core of shm_traffic: the inspection env, the PPO trainer, trained policies";
  // core::Error is bad input (a key, value, file or action): Python's ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("shipped_policy") = experiment::shippedPolicy();
  m.attr("default_net") = experiment::shippedNet();
  m.def("run_settings", [] {
    py::list out;
    for (const experiment::RunSetting& s : experiment::runSettings()) {
      py::dict d;
      d["keyword"] = s.keyword;
      d["flag"] = s.flag;
      d["key"] = s.key;
      d["default"] = s.value(config::Settings{});
      d["help"] = experiment::helpText(s);
      out.append(d);
    }
    return out;
  }, "The run spec: every run setting's keyword, flag, config key, default and help, as shm_cosim --help");
  m.def("set_image_threads", &detect::setImageThreads, py::arg("threads"),
        "Threads OpenCV may use per image (1 = one core per env, as shm_train uses)");
  py::class_<CoreEnv>(m, "CoreEnv")
      .def(py::init<const std::string&, const std::string&, const Keywords&,
                    const std::string&, std::uint64_t>(),
           py::arg("net"), py::arg("config"), py::arg("overrides"), py::arg("traffic_mode"), py::arg("traffic_seed"))
      .def("reset", &CoreEnv::reset, py::arg("seed"))
      .def("step", &CoreEnv::step, py::arg("action"))
      .def("action_mask", &CoreEnv::actionMask)
      .def("frame", &CoreEnv::frame)
      .def("metrics", &CoreEnv::metrics)
      .def("replay", &CoreEnv::replay, py::arg("seeds"), py::arg("actions"))
      .def("describe", &CoreEnv::describe)
      .def_property_readonly("observation_size", &CoreEnv::observationSize)
      .def_property_readonly("num_actions", &CoreEnv::numActions);
  py::class_<CorePolicy>(m, "CorePolicy")
      .def(py::init<const std::string&, int, int, const std::vector<int>&, bool, std::uint64_t>(), py::arg("path"),
           py::arg("observation_size"), py::arg("num_actions"), py::arg("hidden"), py::arg("greedy"), py::arg("seed"))
      .def("act", &CorePolicy::act, py::arg("obs"), py::arg("mask"));
  m.def("space_sizes", &spaceSizes, py::arg("config"), py::arg("overrides"));
  m.def("traffic_backend", &trafficBackend, py::arg("config"), py::arg("overrides"));
  m.def("train", &train, py::arg("net"), py::arg("config"), py::arg("overrides"), py::arg("steps"), py::arg("out_dir"),
        py::arg("traffic_mode"), py::arg("eval_episodes"), py::arg("resume"), py::arg("callback"));
}
