#pragma once
// The run spec: every user-facing setting of a run in one table (flag, Python keyword, config key,
// meaning, allowed names, default), from which shm_cosim's, shm_train's and shm_twin's flags and
// their --help, the Python env's keyword arguments and their errors are made. A setting's value is
// checked where every config value is, by the config loader; the allowed names and defaults come
// from config itself, so none is written twice. Also the shipped files a run falls back on.

#include "config/settings.hpp"

#include <string>
#include <utility>
#include <vector>

namespace shm::experiment {

/// One setting of the run spec.
struct RunSetting {
  const char* flag;      ///< command-line flag, e.g. "--density"
  const char* keyword;   ///< Python keyword argument, e.g. "density"
  const char* key;       ///< config key path, e.g. "traffic.density"
  const char* meaning;   ///< what one value means
  const std::vector<std::string>* names;          ///< allowed names; null for a number (its range is the loader's)
  std::string (*value)(const config::Settings&);  ///< the key's value in settings, as config text
};

/// The run spec, in a sweep's axis order: density, incidents, cars, cracks, false cracks, detector.
const std::vector<RunSetting>& runSettings();

/// The setting with this flag ("--density") or Python keyword ("density"); null if none.
const RunSetting* findRunSetting(const std::string& flagOrKeyword);

/// --help text of a setting: its meaning, allowed names and default (the built-in one).
std::string helpText(const RunSetting& s);

/// Python keyword arguments as config overrides: a run-spec keyword sets its key, any other
/// keyword is a config key with "__" for the dots (env__max_steps, seed). core::Error naming the
/// keyword and the run-spec keyword it nearly spells (densty=).
std::vector<config::Override> keywordOverrides(const std::vector<std::pair<std::string, std::string>>& keywords);

/// The shipped 800 m x 600 m bridge's SUMO net: the net of a run that names none.
std::string shippedNet();

/// A run's net: `given` (a flag or keyword) if not empty, else the config's `net`, else the shipped
/// bridge; core::Error(where, ...) if that file cannot be read.
std::string resolveNet(const std::string& given, const config::Settings& settings, const std::string& where);

}  // namespace shm::experiment
