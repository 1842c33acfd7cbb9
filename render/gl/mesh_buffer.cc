#include "render/gl/mesh_buffer.h"

#include <algorithm>

namespace rotorlab {

namespace {
constexpr GLsizei kVertexStride = 6 * sizeof(float);
constexpr GLsizei kInstanceStride = sizeof(float) * 20;
static_assert(sizeof(Instance) == sizeof(float) * 20, "Instance is 20 tightly packed floats");

// The instance's 20 floats in attribute order: model matrix (column-major), then colour.
void pack(const Instance& i, float* out) {
  std::copy(i.model.data(), i.model.data() + 16, out);
  std::copy(i.color_rgba.data(), i.color_rgba.data() + 4, out + 16);
}
}  // namespace

MeshBuffer::MeshBuffer() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ibo_);
  glGenBuffers(1, &instance_vbo_);
}

MeshBuffer::~MeshBuffer() {
  glDeleteBuffers(1, &instance_vbo_);
  glDeleteBuffers(1, &ibo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

int MeshBuffer::add(const MeshData& mesh) {
  Entry e;
  e.base_vertex = static_cast<GLint>(vertices_.size() / 6);
  e.first_index = indices_.size();
  e.index_count = static_cast<int>(mesh.indices.size());
  e.bounds = mesh.bounds;
  vertices_.insert(vertices_.end(), mesh.vertices.begin(), mesh.vertices.end());
  indices_.insert(indices_.end(), mesh.indices.begin(), mesh.indices.end());
  entries_.push_back(e);
  return static_cast<int>(entries_.size()) - 1;
}

void MeshBuffer::upload() {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)), vertices_.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kVertexStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kVertexStride, reinterpret_cast<void*>(3 * sizeof(float)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices_.size() * sizeof(uint32_t)),
               indices_.data(), GL_STATIC_DRAW);
  for (GLuint a = 2; a <= 6; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribDivisor(a, 1);
  }
  vertices_ = {};
  indices_ = {};
}

void MeshBuffer::set_batches(const std::vector<Batch>& batches) {
  drawn_.clear();
  size_t count = 0;
  for (const Batch& b : batches) {
    drawn_.push_back({b.mesh, b.index_count, b.first_index, count, b.instances.size()});
    count += b.instances.size();
  }
  staging_.resize(count * 20);
  float* out = staging_.data();
  for (const Batch& b : batches) {
    for (const Instance& i : b.instances) {
      pack(i, out);
      out += 20;
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  const auto bytes = static_cast<GLsizeiptr>(staging_.size() * sizeof(float));
  if (count > instance_capacity_) {
    instance_capacity_ = std::max<size_t>(count, 2 * instance_capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_capacity_ * kInstanceStride), nullptr,
                 GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, staging_.data());
}

void MeshBuffer::set_instance(size_t batch, size_t instance, const Instance& value) {
  float data[20];
  pack(value, data);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>((drawn_[batch].first_instance + instance) * kInstanceStride),
                  sizeof data, data);
}

void MeshBuffer::draw(size_t begin, size_t end) const {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  for (size_t b = begin; b < end && b < drawn_.size(); ++b) {
    const Drawn& batch = drawn_[b];
    const Entry& e = entries_[static_cast<size_t>(batch.mesh)];
    const int last = batch.index_count < 0 ? e.index_count : std::min(batch.index_count, e.index_count);
    const int first = std::clamp(batch.first_index, 0, last);
    const int count = last - first;
    if (batch.instance_count == 0 || count <= 0) continue;
    // GL 3.3 has no base instance: point the instance attributes at this batch's first instance.
    const size_t offset = batch.first_instance * kInstanceStride;
    for (GLuint c = 0; c < 5; ++c) {
      glVertexAttribPointer(2 + c, 4, GL_FLOAT, GL_FALSE, kInstanceStride,
                            reinterpret_cast<void*>(offset + c * 4 * sizeof(float)));
    }
    glDrawElementsInstancedBaseVertex(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                                      reinterpret_cast<void*>((e.first_index + size_t(first)) * sizeof(uint32_t)),
                                      static_cast<GLsizei>(batch.instance_count), e.base_vertex);
  }
}

}  // namespace rotorlab
