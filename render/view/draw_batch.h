#pragma once
// What one frame draws: batches of instances of one mesh each (GL-free, so scene assembly is testable).
#include <Eigen/Core>
#include <vector>

namespace rotorlab {

// Per-instance vertex attributes (locations 2..5: model matrix columns, 6: colour RGBA).
struct Instance {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  Eigen::Vector4f color_rgba{1, 1, 1, 1};
};

struct Batch {
  int mesh = 0;
  int index_count = -1;  // -1: the whole mesh; fewer draws a prefix (the trail up to now)
  std::vector<Instance> instances;
  // Moves with the airframe (its parts, arrows at it): redrawn every frame. The rest (world objects, axes,
  // waypoints, the reference, the trail, which only grows) a still camera keeps between frames.
  bool moving = false;
  // Indices skipped at the start: draws [first_index, index_count) (a stretch of the trail between two
  // parts left out); 0 for every other batch.
  int first_index = 0;
};

}  // namespace rotorlab
