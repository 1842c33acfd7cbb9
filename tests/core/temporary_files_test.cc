#include "core/temporary_files.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  return test::scratch_path("temporary_files_" + name);
}

// A library that calls exit() mid-write (PLplot's plexit) runs no destructors: the registered temporaries
// must still go.
TEST(TemporaryPath, ExitRemovesWhatIsStillRegistered) {
  const fs::path file = fresh("video.tmp.mp4"), folder = fresh("frames.tmp");
  EXPECT_EXIT(
      {
        std::ofstream(file) << "half a video";
        fs::create_directories(folder / "sub");
        std::ofstream(folder / "sub" / "00000.png") << "png";
        // Never destroyed, like the render's locals when a library exit()s under them.
        new TemporaryPath(file.string());
        new TemporaryPath(folder.string());
        std::exit(1);
      },
      ::testing::ExitedWithCode(1), "");
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(folder));
}

// A process ended at once removes the folders it created once its temporaries are gone, innermost first,
// but only those left empty: one holding anything, and every folder it did not register, stays.
TEST(CreatedFolders, OnlyEmptyRegisteredFoldersGoInnermostFirst) {
  const fs::path outer = fresh("made"), inner = outer / "plots", full = fresh("made_full"), had = fresh("had");
  fs::create_directories(inner);
  fs::create_directories(full);
  fs::create_directories(had);
  std::ofstream(full / "trajectory.csv") << "t\n0\n";
  std::ofstream(inner / "position.tmp.png") << "half a figure";
  EXPECT_EXIT(
      {
        new CreatedFolders({outer.string(), inner.string(), full.string()});  // any order
        new TemporaryPath((inner / "position.tmp.png").string());
        std::exit(1);
      },
      ::testing::ExitedWithCode(1), "");
  EXPECT_FALSE(fs::exists(outer));
  EXPECT_TRUE(fs::is_regular_file(full / "trajectory.csv"));
  EXPECT_TRUE(fs::is_directory(had));
}

TEST(TemporaryPath, UnregisteredPathsAreLeftAlone) {
  const fs::path kept = fresh("video.mp4");
  EXPECT_EXIT(
      {
        std::ofstream(kept) << "a finished video";
        { const TemporaryPath done(kept.string()); }  // renamed into place: no longer a temporary
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
  EXPECT_TRUE(fs::exists(kept));
  const int before = registered_temporary_paths();
  {
    const TemporaryPath a("x"), b("x");
    EXPECT_EQ(registered_temporary_paths(), before + 2);
  }
  EXPECT_EQ(registered_temporary_paths(), before);
}

}  // namespace
}  // namespace rotorlab
