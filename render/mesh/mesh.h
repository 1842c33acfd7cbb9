#pragma once
// MeshData: triangle geometry on the CPU (positions and normals in metres), ready for upload to GL.
// load_mesh reads an OBJ, STL or glTF file (render/mesh/mesh_format.h) into one MeshData.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace rotorlab {

struct MeshData {
  std::vector<float> vertices;    // interleaved x, y, z, nx, ny, nz
  std::vector<uint32_t> indices;  // triangles
  Eigen::AlignedBox3f bounds;     // of the positions

  size_t vertex_count() const { return vertices.size() / 6; }
  void add_vertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n);
};

// All meshes of the file, with node transforms applied, triangulated, with smooth normals where the file
// has none. Throws InputError naming the file (missing, unreadable, no triangles).
MeshData load_mesh(const std::string& path);
// load_mesh with the vertex and face limits given (load_mesh uses InputLimits'; tests give small ones).
// Throws InputError naming the file and the limit when the file (every mesh of it as often as its nodes
// use it) has more; the file's size is checked before assimp reads it.
MeshData load_mesh_within(const std::string& path, long max_vertices, long max_faces);

// The part mesh meshes/NAME in the data folder (core/data_dir.h).
std::string part_mesh_path(const std::string& name);

// A tube of `radius_m` along a polyline, `sides` vertices per ring (one ring per point, parallel-transport
// frames so the tube does not twist). Segment i (points i..i+1) is indices [i*6*sides, (i+1)*6*sides).
MeshData make_tube(const std::vector<Eigen::Vector3f>& points, float radius_m, int sides);
constexpr int kTubeSides = 6;

// Keeps the points of `path` (and their `times_s`) that are at least `min_spacing_m` from the previously
// kept one, plus the last point: the trail geometry stays small however fine the logging. With
// `max_spacing_m` above the minimum, a kept point is the farthest one on (up to that far) whose chord from
// the previous kept point passes within `tolerance_m` of every point it skips: straight stretches in few
// segments, curves in as many as they need.
void decimate_path(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& times_s,
                   double min_spacing_m, std::vector<Eigen::Vector3f>& kept_points,
                   std::vector<double>& kept_times_s, double max_spacing_m = 0.0, double tolerance_m = 0.0);

}  // namespace rotorlab
