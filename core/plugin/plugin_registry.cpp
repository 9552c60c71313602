// plugin_registry.cpp — dlopen-based plugin discovery.
#include "plugin/plugin_registry.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>

#ifndef SWARMSIM_PLUGIN_INSTALL_DIR
#define SWARMSIM_PLUGIN_INSTALL_DIR "/usr/local/lib/swarmsim/plugins"
#endif

namespace swarmsim {

namespace fs = std::filesystem;

namespace {

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::string joinPaths(const std::vector<fs::path>& paths) {
  std::string s;
  for (const auto& p : paths) s += (s.empty() ? "" : ", ") + p.string();
  return s.empty() ? "(none)" : s;
}

}  // namespace

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
  std::vector<fs::path> folders;
  const fs::path exeDir = executableDir();
  if (!exeDir.empty()) {
    folders.push_back(exeDir / "plugins");
    folders.push_back((exeDir.parent_path() / "lib" / "swarmsim" / "plugins").lexically_normal());
  }
  const fs::path installed = SWARMSIM_PLUGIN_INSTALL_DIR;
  if (std::find(folders.begin(), folders.end(), installed) == folders.end()) {
    folders.push_back(installed);
  }
  // $SWARMSIM_PLUGIN_PATH: colon-separated, searched after the built-in folders
  if (const char* env = std::getenv("SWARMSIM_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (!item.empty()) folders.emplace_back(item);
    }
  }
  return folders;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> folders) : folders_(std::move(folders)) {}

PluginInfo openPlugin(const fs::path& file) {
  // plugins stay loaded until the process ends: their objects may outlive any scope here
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = ::dlerror();
    throw ConfigError(file.string() + ": cannot load plugin: " + (err ? err : "dlopen failed"));
  }
  using DescriptorFn = const PluginDescriptor* (*)();
  auto fn = reinterpret_cast<DescriptorFn>(::dlsym(handle, "swarmsim_plugin_descriptor"));
  if (!fn) {
    throw ConfigError(file.string() +
                      ": not a swarmsim plugin (no SWARMSIM_PLUGIN registration found)");
  }
  const PluginDescriptor* d = fn();
  if (!d || d->apiVersion != kPluginApiVersion) {
    throw ConfigError(file.string() + ": plugin API version " +
                      std::to_string(d ? d->apiVersion : -1) + ", this swarmsim expects " +
                      std::to_string(kPluginApiVersion) + ": rebuild the plugin");
  }
  return PluginInfo{d->name, d->description, file, d};
}

std::vector<PluginInfo> PluginRegistry::list() const {
  std::vector<PluginInfo> found;
  std::set<std::string> names;
  for (const auto& folder : folders_) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      try {
        PluginInfo info = openPlugin(file);
        if (names.insert(info.name).second) found.push_back(std::move(info));
      } catch (const ConfigError&) {
        // a foreign .so in a plugin folder is not a plugin; load() reports real problems
      }
    }
  }
  return found;
}

std::string PluginRegistry::namesFound() const {
  std::string names;
  for (const auto& p : list()) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? std::string("none") : names;
}

PluginInfo PluginRegistry::load(const std::string& name, const std::string& where) const {
  // a name, not a path: it only ever picks NAME.so in a folder of the plugin path
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
  if (!plain) {
    throw ConfigError(
        where + ": value '" + name +
        "' is not a plugin name (letters, digits, '_' and '-'; found: " + namesFound() + ")");
  }
  for (const auto& folder : folders_) {
    const fs::path file = folder / (name + ".so");
    std::error_code ec;
    if (!fs::exists(file, ec)) continue;
    PluginInfo info = openPlugin(file);
    if (info.name != name) {
      throw ConfigError(file.string() + ": file registers plugin '" + info.name +
                        "', expected '" + name + "'");
    }
    return info;
  }
  throw ConfigError(where + ": unknown plugin '" + name + "' (found: " + namesFound() +
                    "; searched: " + joinPaths(folders_) + ")");
}

}  // namespace swarmsim
