#include "render/gl/fog_reach.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

// 1 / view depth of the ground plane seen through NDC (x, y) (negative where the ray meets it behind the
// eye). The ray's ends unprojected, a and b (clip (x, y, -1, 1) and (x, y, 1, 1)), meet the plane at
// a + s (b - a), whose clip coordinates are (x, y, 2 s - 1, 1): its view depth is 1 over its w.
double inverse_depth(const Eigen::Matrix4d& inverse_view_proj, double ground_z, double x, double y) {
  const Eigen::Vector4d a = inverse_view_proj * Eigen::Vector4d(x, y, -1.0, 1.0);
  const Eigen::Vector4d b = inverse_view_proj * Eigen::Vector4d(x, y, 1.0, 1.0);
  const double pa = a.z() - ground_z * a.w(), pb = b.z() - ground_z * b.w();
  if (std::abs(pb - pa) < 1e-12 * (std::abs(pa) + std::abs(pb))) return 0.0;  // the ray runs in the plane
  const double s = -pa / (pb - pa);
  return a.w() + s * (b.w() - a.w());
}

}  // namespace

PixelRect rows_before_fog(const Eigen::Matrix4f& view_proj, float ground_z, float fog_start_m, int width_px,
                          int height_px) {
  const Eigen::Matrix4d inverse = view_proj.cast<double>().inverse();
  if (!inverse.allFinite() || fog_start_m <= 0.0f) return {0, 0, 0, 0};
  // At the frame's four corners; linear in between.
  const double q00 = inverse_depth(inverse, ground_z, -1, -1), q10 = inverse_depth(inverse, ground_z, 1, -1);
  const double q01 = inverse_depth(inverse, ground_z, -1, 1), q11 = inverse_depth(inverse, ground_z, 1, 1);
  const double least = 1.001 / double(fog_start_m);
  int lo = height_px, hi = -1;
  for (int row = 0; row < height_px; ++row) {
    const double t = (row + 0.5) / height_px;  // NDC y = 2 t - 1
    const double left = q00 + t * (q01 - q00), right = q10 + t * (q11 - q10);
    if (std::min(left, right) >= least) {
      lo = std::min(lo, row);
      hi = std::max(hi, row);
    }
  }
  // The rows found are one run (the smaller of two linear functions is above a level on an interval).
  lo += 1;
  hi -= 1;
  if (hi < lo) return {0, 0, 0, 0};
  return {0, lo, width_px, hi - lo + 1};
}

bool all_before_fog(const std::vector<Eigen::Vector3f>& corners, const Eigen::Vector3f& eye_m, float fog_start_m) {
  const float limit_m = 0.999f * fog_start_m;
  return std::all_of(corners.begin(), corners.end(),
                     [&](const Eigen::Vector3f& c) { return (c - eye_m).norm() < limit_m; });
}

}  // namespace rotorlab
