// logging.cpp — Boost.Log sinks: stderr above the chosen level, log.txt for the run.
#include "sim/logging.h"

#include <boost/core/null_deleter.hpp>
#include <boost/log/core.hpp>
#include <boost/log/expressions.hpp>
#include <boost/log/sinks/sync_frontend.hpp>
#include <boost/log/sinks/text_ostream_backend.hpp>
#include <boost/log/sources/record_ostream.hpp>
#include <boost/log/sources/severity_logger.hpp>
#include <boost/log/utility/setup/common_attributes.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

namespace swarmsim {

namespace logging = boost::log;
namespace sinks = boost::log::sinks;
namespace expr = boost::log::expressions;

namespace {

using TextSink = sinks::synchronous_sink<sinks::text_ostream_backend>;

BOOST_LOG_ATTRIBUTE_KEYWORD(severity, "Severity", LogLevel)

const char* levelName(LogLevel l) {
  switch (l) {
    case LogLevel::Trace: return "trace";
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}

// the formatter shared by both sinks: "[level] message" (the file also gets a timestamp)
void formatRecord(const logging::record_view& rec, logging::formatting_ostream& out) {
  if (auto level = rec[severity]) out << '[' << levelName(*level) << "] ";
  out << rec[expr::smessage];
}

struct Sinks {
  std::mutex mutex;
  boost::shared_ptr<TextSink> console;
  boost::shared_ptr<TextSink> file;
  uint64_t setups = 0;  // set-ups so far: the current one's number
};

Sinks& sinksState() {
  static Sinks state;  // the logging core itself is process-wide; so are its sinks
  return state;
}

}  // namespace

std::optional<LogLevel> parseLogLevel(const std::string& text) {
  for (LogLevel l : {LogLevel::Trace, LogLevel::Debug, LogLevel::Info, LogLevel::Warning,
                     LogLevel::Error}) {
    if (text == levelName(l)) return l;
  }
  return std::nullopt;
}

uint64_t setupLogging(LogLevel console, bool quiet, const std::filesystem::path& file) {
  auto& state = sinksState();
  std::lock_guard lock(state.mutex);
  const uint64_t setup = ++state.setups;
  auto core = logging::core::get();
  // stderr: the chosen level and above (errors only when quiet)
  if (state.console) core->remove_sink(state.console);
  state.console = boost::make_shared<TextSink>();
  state.console->locked_backend()->add_stream(
      boost::shared_ptr<std::ostream>(&std::clog, boost::null_deleter()));
  state.console->locked_backend()->auto_flush(true);
  const LogLevel consoleLevel = quiet ? LogLevel::Error : console;
  state.console->set_filter(severity >= consoleLevel);
  state.console->set_formatter(&formatRecord);
  core->add_sink(state.console);
  // log.txt: debug and above
  if (state.file) core->remove_sink(state.file);
  state.file.reset();
  if (!file.empty()) {
    auto stream = boost::make_shared<std::ofstream>(file);
    if (!*stream) throw std::runtime_error("cannot write " + file.string());
    state.file = boost::make_shared<TextSink>();
    state.file->locked_backend()->add_stream(stream);
    state.file->locked_backend()->auto_flush(true);
    state.file->set_filter(severity >= LogLevel::Debug);
    state.file->set_formatter(&formatRecord);
    core->add_sink(state.file);
  }
  return setup;
}

void shutdownLogging(uint64_t setup) {
  auto& state = sinksState();
  std::lock_guard lock(state.mutex);
  if (setup != 0 && setup != state.setups) return;  // a later set-up owns the sinks
  auto core = logging::core::get();
  if (state.file) {
    state.file->flush();
    core->remove_sink(state.file);
    state.file.reset();
  }
}

void logMessage(LogLevel level, const std::string& message) {
  static thread_local logging::sources::severity_logger<LogLevel> logger;
  BOOST_LOG_SEV(logger, level) << message;
}

}  // namespace swarmsim
