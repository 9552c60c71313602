// run_folder_test.cpp — the run folder claimed by one run at a time.
#include "sim/run_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../config/config_test_util.h"
#include "sim/run.h"
#include "swarmsim/config.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

using testing_config::configErrorOf;
// (a fresh folder, made at start and removed at the end)
using Dir = testing_config::TempDir;

TEST(RunFolderClaim, ASecondClaimIsRefusedWhileTheFirstHolds) {
  const Dir dir;
  const fs::path out = dir.path() / "a" / "out";
  {
    const RunFolderClaim first(out, false, false);
    EXPECT_TRUE(fs::exists(out / ".swarmsim.lock"));
    // (a second open of the lock file, as another process would: flock refuses it)
    EXPECT_NE(configErrorOf([&] { RunFolderClaim(out, true, false); })
                  .find("--out folder is in use by another swarmsim run"),
              std::string::npos);
  }
  // released: the lock file is gone and the empty folder can be claimed again
  EXPECT_FALSE(fs::exists(out / ".swarmsim.lock"));
  EXPECT_NO_THROW(RunFolderClaim(out, false, false));
}

TEST(RunFolderClaim, NotEmptyIsRefusedAndLeftAsItWas) {
  const Dir dir;
  fs::create_directories(dir.path());
  std::ofstream(dir.path() / "run.json") << "{}";
  EXPECT_NE(configErrorOf([&] { RunFolderClaim(dir.path(), false, false); })
                .find("--out directory is not empty"),
            std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
  // with --force it is emptied under the lock
  { const RunFolderClaim forced(dir.path(), true, false); }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(RunFolderClaim, ALockFileLeftByAKilledRunIsFree) {
  const Dir dir;
  fs::create_directories(dir.path());
  std::ofstream(dir.path() / ".swarmsim.lock") << "";
  std::ofstream(dir.path() / "log.txt") << "half a run";
  { const RunFolderClaim forced(dir.path(), true, false); }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(RunFolderClaim, TheLockFileCanGoBeforeTheClaim) {
  const Dir dir;
  const fs::path out = dir.path() / "out";
  {
    RunFolderClaim claim(out, false, false);
    std::ofstream(out / "run.json") << "{}";
    claim.unlinkLockFile();
    EXPECT_FALSE(fs::exists(out / ".swarmsim.lock"));
    // a second run in between finds the run's files (its own lock file goes with it)
    EXPECT_NE(configErrorOf([&] { RunFolderClaim(out, false, false); })
                  .find("--out directory is not empty"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(out / ".swarmsim.lock"));
    claim.unlinkLockFile();  // (once is enough)
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

// the last run.json is written with no lock file left to go: a run killed after it (a
// campaign's child taken down with its runner) leaves a folder of its own files only
TEST(RunFolderClaim, ACompleteRunsFolderHasNoLockFileOnceRecorded) {
  const Dir dir;
  RunRequest request;
  request.properties = SWARMSIM_SOURCE_DIR "/tests/scenarios/common/tiny.properties";
  request.overrides = {"gMaxIt=5"};
  request.outDir = dir.path() / "out";
  request.quiet = true;
  request.logLevel = LogLevel::Error;
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  swarmsim::Run run(request, registry);
  run.open();
  EXPECT_TRUE(fs::exists(request.outDir / ".swarmsim.lock"));
  run.sim().start();
  for (int i = 0; i < 5; ++i) run.sim().step();
  run.sim().finish();
  run.record(5, 0.1, "");
  // (the run still holds its folder here, as a process about to end would)
  EXPECT_FALSE(fs::exists(request.outDir / ".swarmsim.lock"));
  std::ifstream in(request.outDir / "run.json");
  const std::string json(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(json.find("\"status\": \"complete\""), std::string::npos) << json;
}

TEST(RunFolderClaim, ANewFolderMustNotExistYet) {
  const Dir dir;
  fs::create_directories(dir.path());
  EXPECT_THROW(RunFolderClaim(dir.path(), false, true), RunFolderClaim::FolderExists);
  EXPECT_NO_THROW(RunFolderClaim(dir.path() / "fresh", false, true));
}

}  // namespace
}  // namespace swarmsim
