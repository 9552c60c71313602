// run_folder.h — the run's output folder: checked before the run, then claimed for it alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace swarmsim {

// --out, checked before anything is written: an existing one must be an empty directory (or
// --force, which never wipes the folder we stand in or any file the run reads, INPUTS); a new
// one must be creatable: its nearest existing ancestor is a writable directory. Throws
// ConfigError.
void checkOutDir(const std::filesystem::path& dir, bool force,
                 const std::vector<std::filesystem::path>& inputs);

// the run folder, held by this run alone for the claim's life: created if new (its parents
// too), locked with flock on DIR/.swarmsim.lock so that a second run on it is refused at once
// (the kernel drops the lock of a killed run), and checked empty or, with --force, emptied
// under the lock. The lock file goes when the claim does. It holds kReserveBytes of disk for
// the run's life, given back by releaseReserve() so that, on a full disk, run.json can still
// say the run failed.
class RunFolderClaim {
 public:
  // MUST_BE_NEW: the folder must not exist yet (a default runs/ name), else FolderExists.
  // Throws ConfigError when another run holds the folder, it is not a directory, or it is
  // not empty without FORCE; nothing is left behind then.
  RunFolderClaim(const std::filesystem::path& dir, bool force, bool mustBeNew);
  ~RunFolderClaim();
  RunFolderClaim(const RunFolderClaim&) = delete;
  RunFolderClaim& operator=(const RunFolderClaim&) = delete;

  // the folder existed already with MUST_BE_NEW
  struct FolderExists {};

  // frees the reserved disk space (after a failed write, before run.json records it)
  void releaseReserve() const;
  // the lock file's name goes now, the lock itself (the open file) when the claim does:
  // called before the last run.json is written, so that a complete run's folder holds its
  // own files only, however the process ends after it. (A second run on the folder in
  // between finds it not empty, and is refused unless it asks to --force it)
  void unlinkLockFile();
  static constexpr long kReserveBytes = 64 * 1024;

 private:
  std::filesystem::path lock_;
  int fd_ = -1;
  bool named_ = true;  // the lock file still has its name (unlinkLockFile)
};

}  // namespace swarmsim
