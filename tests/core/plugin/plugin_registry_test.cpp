// loading real plugins with dlopen, and every way that can go wrong.
#include "plugin/plugin_registry.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginRegistry, LoadsWanderWithItsKeys) {
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  const PluginInfo info = registry.load("wander", "test");
  EXPECT_EQ(info.name, "wander");
  EXPECT_FALSE(info.description.empty());
  EXPECT_EQ(info.file, fs::path(SWARMSIM_PLUGIN_DIR) / "wander.so");
  bool hasSpeed = false;
  for (const KeyDecl& k : info.descriptor->keys()) hasSpeed |= k.name == "gWanderSpeed";
  EXPECT_TRUE(hasSpeed);
}

TEST(PluginRegistry, ListFindsTheBuiltPlugins) {
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  bool wander = false;
  for (const auto& p : registry.list()) wander |= p.name == "wander";
  EXPECT_TRUE(wander);
}

TEST(PluginRegistry, UnknownPluginListsWhatWasFoundAndWhere) {
  const PluginRegistry registry({"/nonexistent/folder", SWARMSIM_PLUGIN_DIR});
  const std::string msg = errorOf([&] { registry.load("wandr", "x.properties:3"); });
  EXPECT_NE(msg.find("x.properties:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown plugin 'wandr'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("found: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("wander"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nonexistent/folder"), std::string::npos) << msg;
  EXPECT_NE(msg.find(SWARMSIM_PLUGIN_DIR), std::string::npos) << msg;
}

TEST(PluginRegistry, AFileThatIsNotALibraryIsReported) {
  const fs::path dir = fs::temp_directory_path() / ("swarmsim-plug-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "broken.so") << "not an ELF file";
  const PluginRegistry registry({dir});
  const std::string msg = errorOf([&] { registry.load("broken", "test"); });
  EXPECT_NE(msg.find("broken.so: cannot load plugin"), std::string::npos) << msg;
  fs::remove_all(dir);
}

TEST(PluginRegistry, ALibraryWithoutRegistrationIsNotAPlugin) {
  // the engine library itself is a real shared object without SWARMSIM_PLUGIN
  const fs::path dir = fs::temp_directory_path() / ("swarmsim-plug2-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(SWARMSIM_BINARY_DIR) / "libswarmsim.so", dir / "core.so");
  const PluginRegistry registry({dir});
  const std::string msg = errorOf([&] { registry.load("core", "test"); });
  EXPECT_NE(msg.find("not a swarmsim plugin"), std::string::npos) << msg;
  fs::remove_all(dir);
}

TEST(PluginRegistry, APluginBuiltAgainstAnOlderApiNamesBothVersions) {
  // (a real library: tests/core/plugin/old_api_plugin.cpp, registered as of plugin API 2)
  const fs::path dir = fs::temp_directory_path() / ("swarmsim-plug4-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(SWARMSIM_OLD_API_PLUGIN, dir / "old_api.so");
  const PluginRegistry registry({dir});
  const std::string msg = errorOf([&] { registry.load("old_api", "test"); });
  EXPECT_EQ(msg, (dir / "old_api.so").string() +
                     ": plugin API version 2, this swarmsim expects 4: rebuild the plugin");
  EXPECT_EQ(kPluginApiVersion, 4);
  // (and list() skips it, as any foreign library)
  EXPECT_TRUE(registry.list().empty());
  fs::remove_all(dir);
}

TEST(PluginRegistry, AFileNamedForAnotherPluginIsRejected) {
  const fs::path dir = fs::temp_directory_path() / ("swarmsim-plug3-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(SWARMSIM_PLUGIN_DIR) / "wander.so", dir / "other.so");
  const PluginRegistry registry({dir});
  const std::string msg = errorOf([&] { registry.load("other", "test"); });
  EXPECT_NE(msg.find("registers plugin 'wander', expected 'other'"), std::string::npos) << msg;
  fs::remove_all(dir);
}

TEST(PluginRegistry, SearchPathEndsWithTheEnvironmentFolders) {
  ::setenv("SWARMSIM_PLUGIN_PATH", "/a/b::/c", 1);
  const auto folders = PluginRegistry::defaultSearchPath();
  ::unsetenv("SWARMSIM_PLUGIN_PATH");
  ASSERT_GE(folders.size(), 3u);
  EXPECT_EQ(folders[folders.size() - 2], fs::path("/a/b"));
  EXPECT_EQ(folders.back(), fs::path("/c"));
  // the build's own plugin folder comes first
  EXPECT_EQ(folders.front().filename(), "plugins");
}

}  // namespace
}  // namespace swarmsim
