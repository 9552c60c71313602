// main.cpp — the swarmsim command line.
//
//   swarmsim -l FILE.properties [--set KEY=VALUE]... [--seed N] [--iterations N] [--out DIR]
//            [--force] [--log-level LEVEL] [--quiet]
//   swarmsim --help | --version | --list-plugins | --query PLUGIN | --core-keys
//   swarmsim -l FILE.properties --print-config
//
// Exit codes: 0 success, 2 bad usage or bad input (one line on stderr, nothing written),
// 1 internal error or output that cannot be written (stdout included), 130 interrupted.
#include <boost/program_options.hpp>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "plugin/plugin_registry.h"
#include "sim/build_info.h"
#include "sim/core_keys.h"
#include "sim/experiment.h"
#include "sim/logging.h"

namespace po = boost::program_options;
using namespace swarmsim;

namespace {

void printKeys(const std::vector<KeyDecl>& keys) {
  for (const KeyDecl& k : keys) {
    std::string range;
    if (k.type == ValueType::Int || k.type == ValueType::Real) {
      range = " in [" + formatNumber(k.min) + ", " + formatNumber(k.max) + "]";
    } else if (k.type == ValueType::Choice) {
      for (const auto& c : k.choices) range += (range.empty() ? " one of: " : ", ") + c;
    }
    std::cout << "  " << k.name << " (" << valueTypeName(k.type) << range << ", default "
              << (k.defaultText ? "'" + *k.defaultText + "'" : std::string("required"))
              << ")\n      " << k.doc << "\n";
  }
}

// the exit code of an informational command: 0 once all of stdout is written, else 1 and why
int finishStdout(int code) {
  const std::string problem = flushStdout();
  if (problem.empty()) return code;
  std::cerr << "swarmsim: " << problem << "\n";
  return 1;
}

int queryPlugin(const PluginRegistry& registry, const std::string& name) {
  const PluginInfo info = registry.load(name, "--query");
  std::cout << info.name << ": " << info.description << "\n  file: " << info.file.string()
            << "\nkeys:\n";
  printKeys(info.descriptor->keys());
  return finishStdout(0);
}

int listPlugins(const PluginRegistry& registry) {
  const auto plugins = registry.list();
  for (const auto& p : plugins) {
    std::cout << p.name << "\t" << p.description << "\t" << p.file.string() << "\n";
  }
  if (plugins.empty()) std::cout << "no plugins found\n";
  std::cout << "searched:";
  for (const auto& f : registry.folders()) std::cout << " " << f.string();
  std::cout << "\n";
  return finishStdout(0);
}

}  // namespace

int main(int argc, char** argv) {
  // a closed stdout pipe is a write error to report (exit 1), never a death by SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);
  po::options_description options("swarmsim options");
  std::string properties, out, logLevel = "info", query;
  std::vector<std::string> sets;
  // (as text: they are read by the same rules as gRandomSeed and gMaxIt in a file)
  std::string seed, iterations;
  options.add_options()
      ("help,h", "print this help")
      ("version", "print the version")
      ("properties,l", po::value(&properties), "the experiment's .properties file")
      ("set", po::value(&sets)->composing(), "override a key: --set KEY=VALUE (repeatable)")
      ("seed", po::value(&seed), "master random seed (overrides gRandomSeed)")
      ("iterations", po::value(&iterations), "iterations to run (overrides gMaxIt)")
      ("out", po::value(&out), "output directory (default: a new folder under runs/)")
      ("force", "replace the contents of a non-empty --out directory")
      ("log-level", po::value(&logLevel), "trace|debug|info|warning|error (stderr)")
      ("quiet,q", "no progress line, only errors on stderr")
      ("list-plugins", "list the controller plugins found on the plugin path")
      ("query", po::value(&query), "print a plugin's keys with type, default and doc")
      ("core-keys", "print the engine's own keys with type, default and doc")
      ("print-config", "print the resolved configuration (defaults included) and exit");
  po::variables_map vm;
  try {
    // (no positional arguments: a stray word is an error, not silently dropped)
    std::vector<std::string> stray;
    po::options_description parsed;
    parsed.add(options).add_options()("stray", po::value(&stray));
    po::positional_options_description rest;
    rest.add("stray", -1);
    po::store(po::command_line_parser(argc, argv).options(parsed).positional(rest).run(), vm);
    po::notify(vm);
    if (!stray.empty()) {
      std::cerr << "swarmsim: unexpected argument " << quoteText(stray.front())
                << " (options start with - or --; see swarmsim --help)\n";
      return 2;
    }
  } catch (const po::error& err) {
    std::cerr << "swarmsim: " << escapeText(err.what()) << " (see swarmsim --help)\n";
    return 2;
  }

  try {
    // informational commands
    if (vm.count("help")) {
      std::cout << "swarmsim " SWARMSIM_VERSION " — evolutionary swarm robotics simulator\n\n"
                << options
                << "\nexit codes: 0 ok, 2 bad usage or input (one line on stderr, nothing "
                   "written),\n  1 internal error or output that cannot be written, 130 "
                   "interrupted (SIGINT or SIGTERM)\n";
      return finishStdout(0);
    }
    if (vm.count("version")) {
      std::cout << "swarmsim " SWARMSIM_VERSION " (" << gitCommit() << "), ray kernels "
                << kernelsInUse() << "\n";
      return finishStdout(0);
    }
    const PluginRegistry registry(PluginRegistry::defaultSearchPath());
    if (vm.count("list-plugins")) return listPlugins(registry);
    if (vm.count("query")) return queryPlugin(registry, query);
    if (vm.count("core-keys")) {
      printKeys(coreKeys());
      return finishStdout(0);
    }

    // an experiment: -l is required; --seed and --iterations are overrides like --set
    if (properties.empty()) {
      std::cerr << "swarmsim: no experiment given: use -l FILE.properties (see --help)\n";
      return 2;
    }
    if (vm.count("out") && out.empty()) {
      std::cerr << "swarmsim: --out '' is empty; expected a folder path (leave --out out for a "
                   "new folder under runs/)\n";
      return 2;
    }
    const auto level = parseLogLevel(logLevel);
    if (!level) {
      std::cerr << "swarmsim: --log-level " << quoteText(logLevel)
                << " is not one of: trace, debug, info, warning, error\n";
      return 2;
    }
    if (vm.count("seed")) sets.push_back("gRandomSeed=" + seed);
    if (vm.count("iterations")) sets.push_back("gMaxIt=" + iterations);
    if (vm.count("print-config")) {
      const Experiment e = loadExperiment(properties, sets, registry);
      std::cout << e.config.toProperties(e.schema);
      return finishStdout(0);
    }
    RunRequest request;
    request.properties = properties;
    request.overrides = sets;
    request.outDir = out;
    request.force = vm.count("force") > 0;
    request.quiet = vm.count("quiet") > 0;
    request.logLevel = *level;
    return runExperiment(request, registry);
  } catch (const ConfigError& err) {
    std::cerr << "swarmsim: " << escapeText(err.what()) << "\n";
    return 2;
  } catch (const std::exception& err) {
    std::cerr << "swarmsim: internal error: " << escapeText(err.what()) << "\n";
    return 1;
  }
}
