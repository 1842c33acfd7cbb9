#include "core/data_dir.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rotorlab {
namespace {
namespace fs = std::filesystem;

TEST(DataDir, TheBuildTreeFindsTheShippedMeshesWithoutSourcePaths) {
  // The test binary sits in build/tests/: <exe>/../share/rotorlab is the build tree's link to meshes/.
  const fs::path dir = data_dir();
  EXPECT_TRUE(fs::equivalent(dir / "meshes", fs::path(ROTORLAB_SOURCE_DIR) / "meshes"));
  EXPECT_TRUE(fs::is_regular_file(shipped_mesh_path("body.obj")));
}

TEST(DataDir, RotorlabDataDirOverridesTheLookup) {
  const fs::path tmp = fs::temp_directory_path() / "rotorlab_data_paths_test";
  fs::create_directories(tmp / "meshes");
  ::setenv("ROTORLAB_DATA_DIR", tmp.c_str(), 1);
  const std::string found = data_dir();
  ::unsetenv("ROTORLAB_DATA_DIR");
  EXPECT_TRUE(fs::equivalent(found, tmp));
  fs::remove_all(tmp);
}

TEST(DataDir, MeshFilesAreFoundBesideTheSceneFirstThenAmongTheShippedOnes) {
  std::vector<std::string> tried;
  const std::string shipped = find_mesh_file("box.obj", "/nonexistent", tried);
  EXPECT_TRUE(fs::equivalent(shipped, fs::path(ROTORLAB_SOURCE_DIR) / "meshes" / "box.obj"));
  const std::string beside = find_mesh_file("box.obj", std::string(ROTORLAB_SOURCE_DIR) + "/meshes/examples", tried);
  EXPECT_TRUE(fs::equivalent(beside, shipped)) << "no box.obj in examples/: falls back to meshes/";
  EXPECT_EQ(find_mesh_file("no_such_mesh.obj", "/nonexistent", tried), "");
  ASSERT_EQ(tried.size(), 2u);  // beside the scene, then meshes/
  EXPECT_EQ(tried[0], "/nonexistent/no_such_mesh.obj");
}

}  // namespace
}  // namespace rotorlab
