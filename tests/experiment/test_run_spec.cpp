#include "core/error.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/settings.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace shm;
using namespace shm::experiment;

TEST_CASE("every run setting has one flag, one keyword and a key the config loader reads", "[experiment]") {
  std::set<std::string> flags, keywords, keys;
  const config::Settings defaults;
  for (const RunSetting& s : runSettings()) {
    CHECK(flags.insert(s.flag).second);
    CHECK(keywords.insert(s.keyword).second);
    CHECK(keys.insert(s.key).second);
    CHECK(std::string(s.flag) == "--" + [&] {
      std::string k = s.keyword;
      for (char& c : k) c = c == '_' ? '-' : c;
      return k;
    }());
    // Its default, given back as an override of its key, loads and changes nothing.
    const Settings loaded = experiment::loadSettings("", {{s.key, s.value(defaults), s.flag}});
    CHECK(s.value(loaded) == s.value(defaults));
    CHECK(findRunSetting(s.flag) == &s);
    CHECK(findRunSetting(s.keyword) == &s);
  }
  CHECK(findRunSetting("--seed") == nullptr);
}

TEST_CASE("a run setting's help names its allowed values, its key and the built-in default", "[experiment]") {
  const std::string density = helpText(*findRunSetting("--density"));
  CHECK_THAT(density, Catch::Contains("none|low|medium|high|jam"));
  CHECK_THAT(density, Catch::Contains("traffic.density, default high"));
  CHECK_THAT(helpText(*findRunSetting("--cars")), Catch::Contains("traffic.fixed_count, default -1"));
}

TEST_CASE("Python keywords become config overrides named by their keyword", "[experiment]") {
  const auto o = keywordOverrides({{"density", "jam"}, {"env__max_steps", "50"}, {"seed", "7"}});
  REQUIRE(o.size() == 3);
  CHECK((o[0].key == "traffic.density" && o[0].value == "jam" && o[0].flag == "density="));
  CHECK(o[1].key == "env.max_steps");
  CHECK(o[2].key == "seed");
  const Settings s = experiment::loadSettings("", o);
  CHECK(s.traffic.density == config::Density::Jam);
  CHECK(s.env.max_steps == 50);
  CHECK(s.seed == 7);
  CHECK_THROWS_WITH(keywordOverrides({{"densty", "jam"}}), Catch::Contains("did you mean 'density'"));
  CHECK_THROWS_WITH(experiment::loadSettings("", keywordOverrides({{"density", "rush"}})),
                    Catch::Contains("traffic.density") && Catch::Contains("rush"));
}

TEST_CASE("a run's net: the given one, else the config's, else the shipped bridge", "[experiment]") {
  config::Settings s;
  CHECK(resolveNet("", s, "--net") == shippedNet());
  s.net = "/nonexistent/a.net.xml";
  CHECK_THROWS_WITH(resolveNet("", s, "--net"), Catch::Contains("--net") && Catch::Contains("/nonexistent/a.net.xml"));
  CHECK(resolveNet(shippedNet(), s, "--net") == shippedNet());
}
