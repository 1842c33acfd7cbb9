// AtomicFile / AtomicFolder (core/atomic_file.h): unique temporaries next to the target, published whole or
// not at all. The write failure runs in a child under a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored):
// its writes fail with EFBIG as on a full disk.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  return test::make_scratch_dir("atomic_file_" + name);
}

size_t entries(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, TemporariesAreUniqueAndSitNextToTheTargetKeepingTheExtension) {
  const fs::path dir = fresh("unique");
  const std::string path = (dir / "video.mp4").string();
  AtomicFile a(path), b(path);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  EXPECT_EQ(fs::path(a.temporary_path()).parent_path(), dir);
  EXPECT_EQ(fs::path(a.temporary_path()).extension(), ".mp4");
  EXPECT_EQ(fs::path(a.temporary_path()).filename().string().rfind("video.tmp." + std::to_string(getpid()) + ".", 0), 0u);
  EXPECT_EQ(entries(dir), 2u);
}

TEST(AtomicFile, CommitPublishesTheWholeFileWithTheUsualModeAndNothingElse) {
  const fs::path dir = fresh("commit");
  const std::string path = (dir / "a.csv").string();
  write_file_atomically(path, "t,x\n0,1\n");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "t,x\n0,1\n");
  EXPECT_EQ(entries(dir), 1u);
  struct stat st = {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  const mode_t mask = umask(0);
  umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask) << "not mkstemp's 0600";
}

TEST(AtomicFile, AnUncommittedFileLeavesNothing) {
  const fs::path dir = fresh("dropped");
  {
    AtomicFile f((dir / "a.csv").string());
    std::fputs("half", f.stream());
  }
  EXPECT_EQ(entries(dir), 0u);
}

TEST(AtomicFile, AFullDiskIsReportedNamingTheFileAndLeavesNothing) {
  const fs::path dir = fresh("full");
  const std::string path = (dir / "big.csv").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit = {4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(path, std::string(100000, 'x'));
      _exit(10);  // reported success
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      _exit(what.rfind(path + ": cannot write it: ", 0) == 0 && what.find("disk full") != std::string::npos ? 0 : 11);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: success reported; 11: wrong message";
  EXPECT_EQ(entries(dir), 0u) << "neither the final file nor the temporary";
}

TEST(AtomicFolder, ReplacesAnOlderFolderOnlyOnCommit) {
  const fs::path dir = fresh("folder");
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "frames" / "old.png") << "old";
  {
    AtomicFolder dropped((dir / "frames").string());
    std::ofstream(fs::path(dropped.temporary_path()) / "new.png") << "new";
  }
  EXPECT_TRUE(fs::exists(dir / "frames" / "old.png"));
  EXPECT_EQ(entries(dir), 1u);
  AtomicFolder kept((dir / "frames").string());
  std::ofstream(fs::path(kept.temporary_path()) / "new.png") << "new";
  kept.commit();
  EXPECT_FALSE(fs::exists(dir / "frames" / "old.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "new.png"));
  EXPECT_EQ(entries(dir), 1u);
}

}  // namespace
}  // namespace rotorlab
