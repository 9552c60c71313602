// logging.h — sets up the Boost.Log sinks of a run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "swarmsim/log.h"

namespace swarmsim {

// parses "trace|debug|info|warning|error"; nullopt when the text is none of them
std::optional<LogLevel> parseLogLevel(const std::string& text);

// stderr at or above CONSOLE (nothing when quiet is set, but errors); and, when FILE is
// non-empty, every record at debug or above into FILE
void setupLogging(LogLevel console, bool quiet, const std::filesystem::path& file);
// flushes and removes the sinks (before the run directory is renamed or deleted)
void shutdownLogging();

}  // namespace swarmsim
