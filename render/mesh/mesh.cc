#include "render/mesh/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>

#include "core/angles.h"
#include "core/data_dir.h"
#include "core/input_error.h"
#include "core/input_file.h"
#include "core/input_limits.h"
#include "render/mesh/mesh_format.h"
#include "render/mesh/mesh_input.h"

namespace rotorlab {

void MeshData::add_vertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  bounds.extend(p);
}

namespace {

// What one import may add (InputLimits): counted over every reference to a mesh, since assimp nodes may
// instance one mesh many times, and the node tree's depth (walked recursively).
struct MeshBudget {
  const std::string& path;
  long max_vertices, max_faces;
  long vertices = 0;
  long faces = 0;
};
constexpr int kMaxNodeDepth = 256;

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw InputError("mesh file '" + path + "': " + what + " (docs/reference/limits-and-exit-codes.md \"Input limits\")");
}

void append_mesh(const aiMesh& mesh, const aiMatrix4x4& transform, const aiMatrix3x3& normal_matrix,
                 MeshBudget& budget, MeshData& out) {
  budget.vertices += mesh.mNumVertices;
  budget.faces += mesh.mNumFaces;
  if (budget.vertices > budget.max_vertices) {
    refuse(budget.path, "more than " + std::to_string(budget.max_vertices) + " vertices, the limit");
  }
  if (budget.faces > budget.max_faces) {
    refuse(budget.path, "more than " + std::to_string(budget.max_faces) + " faces, the limit");
  }
  const auto base = static_cast<uint32_t>(out.vertex_count());
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D p = transform * mesh.mVertices[v];
    aiVector3D n = mesh.HasNormals() ? normal_matrix * mesh.mNormals[v] : aiVector3D(0, 0, 1);
    n.Normalize();
    out.add_vertex({p.x, p.y, p.z}, {n.x, n.y, n.z});
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= mesh.mNumVertices) refuse(budget.path, "a face indexes a vertex it does not have");
      out.indices.push_back(base + face.mIndices[k]);
    }
  }
}

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, int depth,
                 MeshBudget& budget, MeshData& out) {
  if (depth > kMaxNodeDepth) refuse(budget.path, "nodes nest more than " + std::to_string(kMaxNodeDepth) + " deep, the limit");
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes) refuse(budget.path, "a node names a mesh it does not have");
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines are not drawn
    append_mesh(mesh, transform, normal_matrix, budget, out);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    append_node(scene, *node.mChildren[c], transform, depth + 1, budget, out);
  }
}

}  // namespace

MeshData load_mesh(const std::string& path) {
  return load_mesh_within(path, InputLimits::kMaxMeshVertices, InputLimits::kMaxMeshFaces);
}

MeshData load_mesh_within(const std::string& path, long max_vertices, long max_faces) {
  if (path_kind(path).empty()) {
    throw InputError("mesh file '" + path + "': not found (allowed formats: " + mesh_formats_allowed() + ")");
  }
  const std::string ext = checked_mesh_extension(path);
  InputFile file(path, "mesh file", InputLimits::kMaxMeshFileBytes);
  if (ext == ".gltf" || ext == ".glb") {
    const std::string bytes = file.read_all();
    check_gltf_container(path, ext, bytes);
    check_gltf_node_instances(path, bytes, InputLimits::kMaxMeshNodeInstances);
  }
  Assimp::Importer importer;
  auto* input = new MeshInputSystem;  // the importer owns it
  importer.SetIOHandler(input);
  keep_importers_for(importer, ext);
  // ValidateDataStructure: assimp checks what its importer built (indices in range, no null arrays)
  // before the other steps and we read it.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr && !input->first_error().empty()) throw InputError(input->first_error());
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError("mesh file '" + path + "': cannot be read as " + ext + ": " + importer.GetErrorString());
  }
  MeshData out;
  MeshBudget budget{path, max_vertices, max_faces};
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), 0, budget, out);
  if (out.indices.empty()) throw InputError("mesh file '" + path + "': contains no triangles");
  return out;
}

std::string part_mesh_path(const std::string& name) { return shipped_mesh_path(name); }

MeshData make_tube(const std::vector<Eigen::Vector3f>& points, float radius_m, int sides) {
  MeshData out;
  if (points.size() < 2) return out;
  // Parallel transport: carry a normal along the polyline, turning it with each tangent change. Coincident
  // points (a hover's path, a held reference) have no direction of their own: they keep the last one (the
  // first that exists, or x when every point is the same), so no vertex is ever NaN.
  constexpr float kMinStep_m = 1e-6f;
  Eigen::Vector3f tangent = Eigen::Vector3f::UnitX();
  for (size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - points[0]).norm() > kMinStep_m) {
      tangent = (points[i] - points[0]).normalized();
      break;
    }
  }
  Eigen::Vector3f normal = tangent.unitOrthogonal();
  for (size_t i = 0; i < points.size(); ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, points.size() - 1);
    const Eigen::Vector3f step = points[b] - points[a];
    if (step.norm() > kMinStep_m) {
      const Eigen::Vector3f t = step.normalized();
      normal = Eigen::Quaternionf::FromTwoVectors(tangent, t) * normal;
      normal = (normal - normal.dot(t) * t).normalized();
      tangent = t;
    }
    const Eigen::Vector3f binormal = tangent.cross(normal);
    for (int k = 0; k < sides; ++k) {
      const float angle = 2.0f * static_cast<float>(kPi) * static_cast<float>(k) / static_cast<float>(sides);
      const Eigen::Vector3f n = std::cos(angle) * normal + std::sin(angle) * binormal;
      out.add_vertex(points[i] + radius_m * n, n);
    }
  }
  const auto s = static_cast<uint32_t>(sides);
  for (uint32_t i = 0; i + 1 < points.size(); ++i) {
    for (uint32_t k = 0; k < s; ++k) {
      const uint32_t k1 = (k + 1) % s;
      const uint32_t a = i * s + k, b = i * s + k1, c = (i + 1) * s + k1, d = (i + 1) * s + k;
      out.indices.insert(out.indices.end(), {a, b, c, a, c, d});
    }
  }
  return out;
}

namespace {

// Whether every point of path (first, last) lies within tolerance_m of the chord from first to last.
bool chord_fits(const std::vector<Eigen::Vector3d>& path, size_t first, size_t last, double tolerance_m) {
  const Eigen::Vector3d a = path[first], ab = path[last] - a;
  const double length2 = ab.squaredNorm();
  for (size_t k = first + 1; k < last; ++k) {
    const double f = length2 > 0.0 ? std::clamp((path[k] - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    if ((path[k] - (a + f * ab)).norm() > tolerance_m) return false;
  }
  return true;
}

// The point decimate_path keeps after `from`.
size_t next_kept(const std::vector<Eigen::Vector3d>& path, size_t from, double min_spacing_m, double max_spacing_m,
                 double tolerance_m) {
  const size_t last = path.size() - 1;
  size_t best = last;
  bool found = false;
  for (size_t j = from + 1; j <= last; ++j) {
    const double d = (path[j] - path[from]).norm();
    if (d < min_spacing_m && j < last) continue;
    if (found && (d > max_spacing_m || !chord_fits(path, from, j, tolerance_m))) break;
    best = j;
    found = true;
    if (max_spacing_m <= min_spacing_m) break;
  }
  return best;
}

}  // namespace

void decimate_path(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& times_s,
                   double min_spacing_m, std::vector<Eigen::Vector3f>& kept_points,
                   std::vector<double>& kept_times_s, double max_spacing_m, double tolerance_m) {
  kept_points.clear();
  kept_times_s.clear();
  if (path.empty()) return;
  for (size_t i = 0;;) {
    kept_points.push_back(path[i].cast<float>());
    kept_times_s.push_back(times_s[i]);
    if (i + 1 >= path.size()) break;
    i = next_kept(path, i, min_spacing_m, max_spacing_m, tolerance_m);
  }
}

}  // namespace rotorlab
