// plugin_registry.h — finding controller plugins on the plugin path and loading them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "swarmsim/plugin.h"

namespace swarmsim {

struct PluginInfo {
  std::string name;
  std::string description;
  std::filesystem::path file;
  const PluginDescriptor* descriptor = nullptr;
};

class PluginRegistry {
 public:
  // the default search path: the build's plugins folder (beside the binary), the install
  // folder (<prefix>/lib/swarmsim/plugins), then each folder of $SWARMSIM_PLUGIN_PATH
  static std::vector<std::filesystem::path> defaultSearchPath();

  explicit PluginRegistry(std::vector<std::filesystem::path> folders);

  const std::vector<std::filesystem::path>& folders() const { return folders_; }
  // every plugin found, first folder first; a name found twice keeps the first
  std::vector<PluginInfo> list() const;
  // the names list() finds, as "a, b" ("none" when there are none)
  std::string namesFound() const;
  // the plugin NAME (file NAME.so in the first folder holding it); throws ConfigError
  // "CONTEXT: unknown plugin 'x' (found: a, b; searched: /p, /q)" when there is none
  PluginInfo load(const std::string& name, const std::string& context) const;

 private:
  std::vector<std::filesystem::path> folders_;
};

// dlopens FILE and reads its descriptor; throws ConfigError naming the file on failure
PluginInfo openPlugin(const std::filesystem::path& file);

}  // namespace swarmsim
