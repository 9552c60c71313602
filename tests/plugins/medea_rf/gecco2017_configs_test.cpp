// gecco2017_configs_test.cpp — the 36 experiment files parse and differ in exactly 4 keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "swarmsim/config.h"

namespace swarmsim::medea {
namespace {

const std::filesystem::path kDir = std::filesystem::path(SWARMSIM_SOURCE_DIR) / "config/gecco2017";

std::map<std::string, std::string> entries(const std::filesystem::path& file) {
  std::map<std::string, std::string> out;
  for (const RawEntry& e : parsePropertiesFile(file).entries) out[e.key] = e.value;
  return out;
}

TEST(Gecco2017Configs, ThirtySixExperimentsDifferInFourKeys) {
  const std::map<std::string, std::pair<std::string, std::string>> environments = {
      {"scarce", {"300", "1150"}}, {"balanced", {"625", "625"}}, {"abundant", {"1150", "425"}}};
  const std::set<std::string> own = {"gTokenCount", "gTokenValue", "gSeasonLength",
                                     "gLearningMode"};
  const auto base = entries(kDir / "base.properties");
  for (const auto& key : own) EXPECT_EQ(base.count(key), 0u) << key;
  EXPECT_EQ(base.at("gController"), "medea_rf");
  EXPECT_EQ(base.at("gMaxIt"), "1000000");
  EXPECT_EQ(base.at("gInitialNumberOfRobots"), "100");

  std::set<std::string> seen;
  int files = 0;
  for (const auto& [environment, tokens] : environments) {
    for (const std::string season : {"0", "5000", "15000"}) {
      for (const std::string variant : {"baseline", "il", "evo", "evo_il"}) {
        const std::string name = environment + "-s" + season + "-" + variant + ".properties";
        SCOPED_TRACE(name);
        const auto e = entries(kDir / name);
        // the four keys of the experiment
        EXPECT_EQ(e.at("gTokenCount"), tokens.first);
        EXPECT_EQ(e.at("gTokenValue"), tokens.second);
        EXPECT_EQ(e.at("gSeasonLength"), season);
        EXPECT_EQ(e.at("gLearningMode"), variant);
        // everything else exactly as in base.properties
        EXPECT_EQ(e.size(), base.size() + 4);
        for (const auto& [key, value] : base) EXPECT_EQ(e.at(key), value) << key;
        seen.insert(e.at("gTokenCount") + e.at("gSeasonLength") + e.at("gLearningMode"));
        ++files;
      }
    }
  }
  EXPECT_EQ(files, 36);
  EXPECT_EQ(seen.size(), 36u);
  // nothing else in the folder
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    found += entry.path().extension() == ".properties" ? 1 : 0;
  }
  EXPECT_EQ(found, 37);
}

}  // namespace
}  // namespace swarmsim::medea
