// output.cpp — atomic file writes and CSV logs for the run directory.
#include "swarmsim/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "swarmsim/config.h"

namespace swarmsim {

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  // a temporary name unique to this process and call, in the same folder as the target
  static std::atomic<unsigned> counter{0};
  std::string name = ".";
  name.append(path.filename().string()).append(".tmp.").append(std::to_string(getpid()));
  name.append(".").append(std::to_string(counter++));
  const std::filesystem::path tmp = path.parent_path() / name;
  const auto fail = [&](const char* doing, int error) {
    return OutputError("cannot write " + escapeText(path.string()) + " (" + doing + "): " +
                       std::strerror(error));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw fail("create", errno);
  // write everything, flush it to disk and close, each checked; the temporary file goes on
  // any failure, and the rename, last, makes the whole file visible at once
  const auto abandon = [&](const char* doing, int error, bool open) {
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    return fail(doing, error);
  };
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw abandon("write", errno, true);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) throw abandon("fsync", errno, true);
  if (::close(fd) != 0) throw abandon("close", errno, false);
  if (::rename(tmp.c_str(), path.c_str()) != 0) throw abandon("rename", errno, false);
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "";
  if (value == 0) return "0";  // also folds -0
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

CsvFile::CsvFile(std::filesystem::path path, std::vector<std::string> header)
    : path_(std::move(path)), columns_(header.size()) {
  for (size_t i = 0; i < header.size(); ++i) {
    if (i) text_ += ',';
    text_ += header[i];
  }
  text_ += '\n';
}

void CsvFile::addRow(const std::vector<std::string>& cells) {
  if (cells.size() != columns_) {
    throw std::logic_error(path_.filename().string() + ": row has " +
                           std::to_string(cells.size()) + " cells, header has " +
                           std::to_string(columns_));
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) text_ += ',';
    text_ += cells[i];
  }
  text_ += '\n';
  ++rows_;
}

void CsvFile::flush() const { writeFileAtomic(path_, text_); }

}  // namespace swarmsim
