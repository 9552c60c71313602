// experiment.h — from a properties file to a validated experiment, and running it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plugin/plugin_registry.h"
#include "swarmsim/config.h"
#include "swarmsim/log.h"
#include "swarmsim/world_params.h"

namespace swarmsim {

// everything known before anything is written: the schema (core + plugin keys), the typed
// configuration, the world description and the plugin
struct Experiment {
  Schema schema;
  Config config;
  WorldParams params;
  PluginInfo plugin;
  bool seedDrawn = false;  // gRandomSeed was -1: a seed was drawn and recorded
  // every file the run reads: the properties and their imports, the images, the plugin
  std::vector<std::filesystem::path> inputs;
};

// reads FILE, applies OVERRIDES (KEY=VALUE), loads the plugin named by gController and
// validates every key; throws ConfigError on any bad input
Experiment loadExperiment(const std::filesystem::path& file,
                          const std::vector<std::string>& overrides,
                          const PluginRegistry& plugins);

// gRandomSeed = -1: draws a seed and records it in the configuration (as "drawn at start")
void drawSeedIfUnset(Experiment& e);

struct RunRequest {
  std::filesystem::path properties;
  std::vector<std::string> overrides;  // --set, --seed and --iterations as KEY=VALUE
  std::filesystem::path outDir;        // empty: a new folder under runs/
  bool force = false;
  bool quiet = false;
  LogLevel logLevel = LogLevel::Info;
  // false (the Python module without out=): no run folder, run.json or log.txt
  bool writeFolder = true;
};

// runs one experiment end to end; returns the exit code (0 ok, 2 bad input, 1 internal error
// or a file that cannot be written, 130 interrupted, also during set-up). Errors are one
// line on stderr. SIGINT and SIGTERM are caught from the start.
int runExperiment(const RunRequest& request, const PluginRegistry& plugins);

// flushes stdout: "" when everything written reached it, else why not (a full device, a
// closed pipe: SIGPIPE is ignored by main)
std::string flushStdout();

}  // namespace swarmsim
