// run_folder.cpp — checking --out, and claiming the run folder with a lock file.
#include "sim/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "swarmsim/config.h"

namespace swarmsim {

namespace fs = std::filesystem;

namespace {
constexpr const char* kLockName = ".swarmsim.lock";

// a path as messages show it
std::string shown(const fs::path& path) {
  return escapeText(path.string());
}
}  // namespace

void checkOutDir(const fs::path& dir, bool force, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw ConfigError(shown(dir) + ": --out exists and is not a directory");
    }
    if (!fs::is_empty(dir, ec) && !force) {
      throw ConfigError(shown(dir) +
                        ": --out directory is not empty (use --force to replace its contents)");
    }
  }
  const fs::path absolute = fs::absolute(dir).lexically_normal();
  fs::path ancestor = absolute;
  while (!ancestor.empty() && !fs::exists(ancestor, ec)) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec)) {
    throw ConfigError(shown(dir) + ": --out cannot be created: " + shown(ancestor) +
                      " is not a directory");
  }
  if (::access(ancestor.c_str(), W_OK) != 0) {
    throw ConfigError(shown(dir) + ": --out cannot be created: " + shown(ancestor) +
                      " is not writable");
  }
  if (force && fs::exists(absolute, ec)) {
    // (compared as real paths, so that a link or a '..' cannot hide a file inside)
    const auto real = [](const fs::path& p) {
      std::error_code error;
      const fs::path canonical = fs::weakly_canonical(fs::absolute(p), error);
      return error ? fs::absolute(p).lexically_normal() : canonical;
    };
    const fs::path folder = real(absolute);
    const auto inside = [&](const fs::path& p) {
      const auto rel = real(p).lexically_relative(folder);
      return !rel.empty() && *rel.begin() != "..";
    };
    if (inside(fs::current_path())) {
      throw ConfigError(shown(dir) +
                        ": --force refuses to empty a folder holding the current directory");
    }
    for (const fs::path& input : inputs) {
      if (inside(input)) {
        throw ConfigError(shown(dir) + ": --force refuses to empty a folder holding " +
                          shown(input) + ", which this run reads");
      }
    }
  }
}

RunFolderClaim::RunFolderClaim(const fs::path& dir, bool force, bool mustBeNew)
    : lock_(dir / kLockName) {
  const auto cannot = [&](const std::string& why) {
    return ConfigError(shown(dir) + ": --out cannot be created: " + why);
  };
  // the folder: made here, or there already (then a directory)
  std::error_code ec;
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (ec) throw cannot(ec.message());
  if (::mkdir(dir.c_str(), 0777) != 0) {
    if (errno != EEXIST) throw cannot(std::strerror(errno));
    if (mustBeNew) throw FolderExists{};
    if (!fs::is_directory(dir, ec)) {
      throw ConfigError(shown(dir) + ": --out exists and is not a directory");
    }
  }
  // the lock: whoever holds it owns the folder; a lock file left by a killed run is unlocked
  // (the same file must still be there once locked: a run that just ended removes its own)
  bool created = false;
  for (int attempt = 0; fd_ < 0; ++attempt) {
    int fd = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    created = fd >= 0;
    if (fd < 0 && errno == EEXIST) fd = ::open(lock_.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
      if (errno == ENOENT && attempt < 10) continue;
      throw cannot(std::string("cannot open its lock file: ") + std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      if (error == EWOULDBLOCK) {
        throw ConfigError(shown(dir) +
                          ": --out folder is in use by another swarmsim run (it holds " +
                          shown(lock_) + "); expected a folder no other run writes");
      }
      throw cannot(std::string("cannot lock it: ") + std::strerror(error));
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      fd_ = fd;
    } else {
      ::close(fd);
      if (attempt >= 10) throw cannot("its lock file keeps changing");
    }
  }
  // space kept for the last run.json (a file system without fallocate keeps none)
  ::posix_fallocate(fd_, 0, kReserveBytes);
  // under the lock: empty but for the lock, or emptied with --force
  bool empty = true;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename() == kLockName) continue;
    if (!force) {
      empty = false;
      break;
    }
    fs::remove_all(entry.path());
  }
  if (!empty) {
    if (created) ::unlink(lock_.c_str());
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(shown(dir) +
                      ": --out directory is not empty (use --force to replace its contents)");
  }
}

void RunFolderClaim::releaseReserve() const {
  if (fd_ >= 0 && ::ftruncate(fd_, 0) != 0) return;  // (nothing more to free)
}

void RunFolderClaim::unlinkLockFile() {
  if (fd_ < 0 || !named_) return;
  ::unlink(lock_.c_str());
  named_ = false;
}

RunFolderClaim::~RunFolderClaim() {
  if (fd_ < 0) return;
  unlinkLockFile();
  ::close(fd_);
}

}  // namespace swarmsim
