// input_file.cpp — bounded reads of regular files, and what a file is when it is not one.
#include "config/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace swarmsim::input_file {

namespace {

// what a file of this mode is, for "it is ..."
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "it is a character device";
  if (S_ISBLK(mode)) return "it is a block device";
  if (S_ISSOCK(mode)) return "it is a socket";
  return "it is not a regular file";
}

std::string reasonOf(int error) {
  if (error == ENOENT) return "no such file";
  if (error == ENOTDIR) return "no such file (a part of the path is not a directory)";
  if (error == EACCES) return "permission denied";
  if (error == ELOOP) return "too many symbolic links";
  if (error == ENAMETOOLONG) return "the name is too long";
  return std::strerror(error);
}

// closes a descriptor when it goes out of scope
struct FileCloser {
  void operator()(const int* fd) const {
    ::close(*fd);
    delete fd;
  }
};
using OpenFile = std::unique_ptr<const int, FileCloser>;

// the file opened for reading, if it is a regular file; else "" and REASON says why.
// (O_NONBLOCK: opening a FIFO never waits for a writer; fstat then refuses it)
OpenFile openRegular(const std::filesystem::path& file, std::string& reason) {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) {
    reason = reasonOf(errno);
    return nullptr;
  }
  if (!S_ISREG(info.st_mode)) {
    reason = kindOf(info.st_mode);
    return nullptr;
  }
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    reason = reasonOf(errno);
    return nullptr;
  }
  OpenFile open(new int(fd));
  // (it may have been replaced between stat and open)
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    reason = kindOf(info.st_mode);
    return nullptr;
  }
  return open;
}

}  // namespace

std::string sizeText(size_t bytes) {
  if (bytes >= (size_t{1} << 20) && bytes % (size_t{1} << 20) == 0) {
    return std::to_string(bytes >> 20) + " MiB";
  }
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::optional<std::string> read(const std::filesystem::path& file, size_t maxBytes,
                                std::string& reason) {
  const OpenFile fd = openRegular(file, reason);
  if (!fd) return std::nullopt;
  // read at most one byte past the limit (a file in /proc says it is empty but is not)
  std::string content;
  char buffer[1 << 16];
  while (content.size() <= maxBytes) {
    const ssize_t n = ::read(*fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      reason = std::string("cannot read it: ") + std::strerror(errno);
      return std::nullopt;
    }
    if (n == 0) return content;
    content.append(buffer, static_cast<size_t>(n));
  }
  reason = "it is larger than " + sizeText(maxBytes);
  return std::nullopt;
}

}  // namespace swarmsim::input_file
