// logging.h — sets up the Boost.Log sinks of a run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "swarmsim/log.h"

namespace swarmsim {

// parses "trace|debug|info|warning|error"; nullopt when the text is none of them
std::optional<LogLevel> parseLogLevel(const std::string& text);

// stderr at or above CONSOLE (nothing when quiet is set, but errors); and, when FILE is
// non-empty, every record at debug or above into FILE. The sinks are process-wide: a second
// call (a second Simulation open in Python) takes them over. Returns this set-up's number
uint64_t setupLogging(LogLevel console, bool quiet, const std::filesystem::path& file);
// flushes and removes the file sink (before the run directory is renamed or deleted); with
// SETUP, only if that set-up's sink is still the current one
void shutdownLogging(uint64_t setup = 0);

}  // namespace swarmsim
