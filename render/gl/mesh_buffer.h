#pragma once
// MeshBuffer: every static mesh of a renderer in one vertex and one index buffer (uploaded once), plus one
// instance buffer rewritten each frame. A frame is a list of batches (one mesh, many instances), drawn with
// one instanced call each, so a hexacopter's six arms, motors and propellers cost three draw calls.
#include <glad/gl.h>

#include <Eigen/Core>
#include <vector>

#include "render/mesh/mesh.h"
#include "render/view/draw_batch.h"

namespace rotorlab {

class MeshBuffer {
 public:
  MeshBuffer();
  ~MeshBuffer();
  MeshBuffer(const MeshBuffer&) = delete;
  MeshBuffer& operator=(const MeshBuffer&) = delete;

  // Adds a mesh (before upload()); returns its id.
  int add(const MeshData& mesh);
  int index_count(int mesh) const { return entries_[static_cast<size_t>(mesh)].index_count; }
  const Eigen::AlignedBox3f& bounds(int mesh) const { return entries_[static_cast<size_t>(mesh)].bounds; }
  // Sends the vertex and index data to GL once; frees the CPU copy.
  void upload();

  // Writes the instances of all batches into the instance buffer (one upload per frame).
  void set_batches(const std::vector<Batch>& batches);
  // Replaces one instance of the last set_batches (e.g. the ground patch drawn before the whole ground).
  void set_instance(size_t batch, size_t instance, const Instance& value);
  // Draws batches [begin, end) of the last set_batches.
  void draw(size_t begin, size_t end) const;

 private:
  struct Entry {
    GLint base_vertex = 0;
    size_t first_index = 0;
    int index_count = 0;
    Eigen::AlignedBox3f bounds;
  };
  std::vector<Entry> entries_;
  std::vector<float> vertices_;
  std::vector<uint32_t> indices_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0, instance_vbo_ = 0;
  size_t instance_capacity_ = 0;
  struct Drawn {  // one batch of the last set_batches, its instances at first_instance in the buffer
    int mesh = 0;
    int index_count = -1;
    int first_index = 0;
    size_t first_instance = 0;
    size_t instance_count = 0;
  };
  std::vector<Drawn> drawn_;
  std::vector<float> staging_;
};

}  // namespace rotorlab
