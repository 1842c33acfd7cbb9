#include "render/data_paths.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rotorlab {
namespace {
namespace fs = std::filesystem;

TEST(DataPaths, TheBuildTreeFindsTheShippedMeshesWithoutSourcePaths) {
  // The test binary sits in build/tests/: <exe>/../share/rotorlab is the build tree's link to meshes/.
  const fs::path dir = data_dir();
  EXPECT_TRUE(fs::equivalent(dir / "meshes", fs::path(ROTORLAB_SOURCE_DIR) / "meshes"));
  EXPECT_TRUE(fs::is_regular_file(shipped_mesh_path("body.obj")));
}

TEST(DataPaths, RotorlabDataDirOverridesTheLookup) {
  const fs::path tmp = fs::temp_directory_path() / "rotorlab_data_paths_test";
  fs::create_directories(tmp / "meshes");
  ::setenv("ROTORLAB_DATA_DIR", tmp.c_str(), 1);
  const std::string found = data_dir();
  ::unsetenv("ROTORLAB_DATA_DIR");
  EXPECT_TRUE(fs::equivalent(found, tmp));
  fs::remove_all(tmp);
}

TEST(DataPaths, FontconfigFindsDejaVuAndItsBoldFace) {
  const std::string regular = font_file("DejaVu Sans", false), bold = font_file("DejaVu Sans", true);
  EXPECT_TRUE(fs::is_regular_file(regular)) << regular;
  EXPECT_TRUE(fs::is_regular_file(bold)) << bold;
  EXPECT_NE(regular, bold);
  EXPECT_NE(bold.find("Bold"), std::string::npos) << bold;
}

TEST(DataPaths, AFontFamilyNobodyInstalledIsAnErrorNotASubstitute) {
  EXPECT_THROW(font_file("No Such Font Family 12345", false), std::runtime_error);
}

}  // namespace
}  // namespace rotorlab
