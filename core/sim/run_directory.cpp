// run_directory.cpp — run.json and the default run folder name.
#include "sim/run_directory.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "sim/build_info.h"

namespace swarmsim {

namespace {

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return "null";
  return formatNumber(*v);
}

std::string hostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string formatUtc(std::time_t t, const char* format) {
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

}  // namespace

std::string isoTimeNow() {
  return formatUtc(std::time(nullptr), "%Y-%m-%dT%H:%M:%SZ");
}

std::string runRecordJson(const RunRecord& r) {
  std::string j = "{\n";
  auto field = [&j](const std::string& key, const std::string& value, bool last = false) {
    j += "  " + jsonString(key) + ": " + value + (last ? "\n" : ",\n");
  };
  field("status", jsonString(r.status));
  field("error", r.error.empty() ? "null" : jsonString(r.error));
  field("seed", std::to_string(r.seed));
  field("version", jsonString(SWARMSIM_VERSION));
  field("git_commit", jsonString(gitCommit()));
  field("kernels", jsonString(kernelsInUse()));
  field("host", jsonString(hostName()));
  field("controller", jsonString(r.controller));
  field("properties", jsonString(r.properties));
  field("start_time", jsonString(r.startTime));
  field("end_time", r.endTime.empty() ? "null" : jsonString(r.endTime));
  field("iterations", std::to_string(r.iterations));
  field("iterations_done", std::to_string(r.iterationsDone));
  field("stopped_by", r.stoppedBy.empty() ? "null" : jsonString(r.stoppedBy));
  field("robots", std::to_string(r.robots));
  field("wall_seconds", jsonNumber(r.wallSeconds));
  field("robot_steps_per_second", jsonNumber(r.robotStepsPerSecond));
  field("threads", std::to_string(r.threads));
  // (with more than one thread: how many iterations ran on all of them, the rest having run
  // on one where the trials found that faster)
  field("steps_on_all_threads", r.threads > 1 ? std::to_string(r.stepsOnAllThreads) : "null");
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.stateHash));
  field("state_hash", jsonString(hash));
  std::string results = "{";
  bool first = true;
  for (const auto& [key, value] : r.results) {
    results += (first ? "" : ", ") + jsonString(key) + ": " + jsonNumber(value);
    first = false;
  }
  field("results", results + "}", true);
  return j + "}\n";
}

void RunDirectory::writeRunJson() const { writeFileAtomic(dir_ / "run.json", runRecordJson(record)); }

std::filesystem::path defaultRunDir(const std::string& controller, uint64_t seed) {
  const std::string stamp = formatUtc(std::time(nullptr), "%Y%m%d-%H%M%S");
  const std::filesystem::path base =
      std::filesystem::path("runs") / (stamp + "-" + controller + "-seed" + std::to_string(seed));
  std::filesystem::path dir = base;
  for (int k = 2; std::filesystem::exists(dir); ++k) dir = base.string() + "-" + std::to_string(k);
  return dir;
}

}  // namespace swarmsim
