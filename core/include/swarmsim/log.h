// swarmsim/log.h — the run's log (Boost.Log underneath): log.txt in the run directory, and the
// same records on stderr at or above the level chosen with --log-level.
#pragma once

#include <string>

namespace swarmsim {

enum class LogLevel { Trace, Debug, Info, Warning, Error };

void logMessage(LogLevel level, const std::string& message);

inline void logInfo(const std::string& m) { logMessage(LogLevel::Info, m); }
inline void logWarning(const std::string& m) { logMessage(LogLevel::Warning, m); }
inline void logDebug(const std::string& m) { logMessage(LogLevel::Debug, m); }

}  // namespace swarmsim
