// disk_full_test.cpp — a full disk, real: a small tmpfs mounted for the test (root only, else
// skipped). Every file is whole or absent, no temporary file stays, the run stops with exit 1.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image/png_file.h"
#include "sim/experiment.h"
#include "swarmsim/output.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

class DiskFull : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
    mount_ = fs::temp_directory_path() / ("swarmsim_disk_full_" + std::to_string(getpid()));
    fs::create_directories(mount_);
    if (::mount("tmpfs", mount_.c_str(), "tmpfs", 0, "size=96k") != 0) {
      const std::string why = std::strerror(errno);
      fs::remove(mount_);
      mount_.clear();
      GTEST_SKIP() << "cannot mount a tmpfs here: " << why;
    }
  }
  void TearDown() override {
    if (mount_.empty()) return;
    ::umount2(mount_.c_str(), MNT_DETACH);
    std::error_code ec;
    fs::remove(mount_, ec);
  }
  // the names below DIR that are temporary files
  static std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp") != std::string::npos) names.push_back(name);
    }
    return names;
  }
  fs::path mount_;
};

TEST_F(DiskFull, AFileTooBigForTheDiskLeavesNothing) {
  const std::string big(1 << 20, 'x');
  EXPECT_THROW(writeFileAtomic(mount_ / "big.csv", big), OutputError);
  EXPECT_TRUE(fs::is_empty(mount_));
  // a file that fits is written whole
  writeFileAtomic(mount_ / "small.csv", "a,b\n");
  std::ifstream in(mount_ / "small.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "a,b\n");
}

TEST_F(DiskFull, ARunWithSnapshotsStopsAtTheFirstFailedWrite) {
  RunRequest request;
  request.properties = SWARMSIM_SOURCE_DIR "/tests/scenarios/common/tiny.properties";
  request.overrides = {"gSnapshots=true", "gSnapshotsFrequency=1", "gMaxIt=2000"};
  request.outDir = mount_ / "out";
  request.quiet = true;
  request.logLevel = LogLevel::Error;
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  EXPECT_EQ(runExperiment(request, registry), 1);
  // stopped early, every snapshot a whole PNG, no temporary file, no lock
  size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(request.outDir / "snapshots")) {
    ++snapshots;
    EXPECT_NO_THROW(readPngAnySize(entry.path())) << entry.path();
  }
  EXPECT_GT(snapshots, 0u);
  EXPECT_LT(snapshots, 2001u);
  EXPECT_EQ(temporaries(mount_), std::vector<std::string>());
  EXPECT_FALSE(fs::exists(request.outDir / ".swarmsim.lock"));
  // run.json is whole: the failure (its pages came free with the failed file), or running
  std::ifstream in(request.outDir / "run.json");
  const std::string json(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_NE(json.find("No space left on device"), std::string::npos) << json;
}

}  // namespace
}  // namespace swarmsim
