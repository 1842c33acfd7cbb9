#include "render/mesh/mesh_file_cache.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace rotorlab {
namespace {

const std::string kSphere = ROTORLAB_SOURCE_DIR "/meshes/sphere.obj";
const std::string kBox = ROTORLAB_SOURCE_DIR "/meshes/box.obj";

void expect_same(const MeshData& a, const MeshData& b) {
  EXPECT_FALSE(a.indices.empty());
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.vertices, b.vertices);
}

TEST(MeshFileCache, ReadAheadFilesAreTheFilesAndOthersAreReadWhenAsked) {
  MeshFileCache cache({kSphere, kSphere});
  expect_same(cache.get(kSphere), load_mesh(kSphere));
  expect_same(cache.get(kBox), load_mesh(kBox));  // not read ahead
  EXPECT_EQ(&cache.get(kSphere), &cache.get(kSphere));  // once
}

TEST(MeshFileCache, AFileThatCannotBeReadFailsWhenAskedForAndNamesIt) {
  MeshFileCache cache({"/no/such/part.obj", kSphere});
  EXPECT_FALSE(cache.get(kSphere).indices.empty());
  try {
    cache.get("/no/such/part.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/part.obj"), std::string::npos) << e.what();
  }
}

TEST(MeshFileCache, DestroyedWhileReadingWaitsForTheReader) {
  { MeshFileCache cache({kSphere, kBox}); }  // no get(): the destructor joins the reading thread
  SUCCEED();
}

}  // namespace
}  // namespace rotorlab
