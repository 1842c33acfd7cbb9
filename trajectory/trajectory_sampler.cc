#include "trajectory/trajectory_sampler.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/input_error.h"
#include "core/rotations.h"

namespace rotorlab {
namespace {

const char* const kAllowedColumns =
    "required: t, x, y, z and either qw, qx, qy, qz (unit quaternion, body to world) or roll, pitch, yaw "
    "(ZYX Euler angles, rad); optional: vx, vy, vz, w1..wN (rotor speeds, rad/s), x_ref, y_ref, z_ref, "
    "joint angle columns; other columns are ignored";

void require(const TrajectoryTable& table, const std::string& source, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    if (!table.has(n)) throw InputError(source + ": missing column '" + n + "'; " + kAllowedColumns);
  }
}

// Interpolation between rows lo and hi (lo == hi at and beyond the ends).
struct Segment {
  size_t lo = 0, hi = 0;
  double fraction = 0.0;
};

Segment find_segment(const std::vector<double>& t, double t_s) {
  if (t.size() == 1 || !(t_s > t.front())) return {0, 0, 0.0};  // also catches NaN
  if (t_s >= t.back()) return {t.size() - 1, t.size() - 1, 0.0};
  // First row with t > t_s: O(log n), any (irregular) spacing.
  const size_t hi = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin());
  const size_t lo = hi - 1;
  return {lo, hi, (t_s - t[lo]) / (t[hi] - t[lo])};
}

double lerp(const std::vector<double>& c, const Segment& s) { return c[s.lo] + s.fraction * (c[s.hi] - c[s.lo]); }

bool has_all(const TrajectoryTable& table, const std::vector<std::string>& names) {
  return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return table.has(n); });
}

// A waypoint is where the reference arrives and holds still (step references, the end of each move)
// or turns a corner (linear references), plus the first and last reference; repeats within 1 mm merge.
std::vector<Eigen::Vector3d> find_waypoints(const std::vector<Eigen::Vector3d>& reference) {
  std::vector<Eigen::Vector3d> out;
  if (reference.empty()) return out;
  constexpr double kStill_m = 1e-6;                  // per row: the reference holds still
  const double kTurnCos = std::cos(20.0 * kRadPerDeg);  // a corner in a linear reference
  auto add = [&](const Eigen::Vector3d& p) {
    if (out.empty() || (out.back() - p).norm() > 1e-3) out.push_back(p);
  };
  add(reference.front());
  for (size_t i = 1; i + 1 < reference.size(); ++i) {
    const Eigen::Vector3d in = reference[i] - reference[i - 1];
    const Eigen::Vector3d next = reference[i + 1] - reference[i];
    const bool arrives = in.norm() > kStill_m && next.norm() <= kStill_m;  // step or end of a move
    const bool turns = in.norm() > kStill_m && next.norm() > kStill_m && in.normalized().dot(next.normalized()) < kTurnCos;
    if (arrives || turns) add(reference[i]);
  }
  add(reference.back());
  return out;
}

}  // namespace

TrajectorySampler::TrajectorySampler(TrajectoryTable table, std::string source)
    : table_(std::move(table)), source_(std::move(source)) {
  require(table_, source_, {"t", "x", "y", "z"});
  const bool quaternion = table_.has("qw") || table_.has("qx") || table_.has("qy") || table_.has("qz");
  if (quaternion) {
    require(table_, source_, {"qw", "qx", "qy", "qz"});
  } else if (table_.has("roll") || table_.has("pitch") || table_.has("yaw")) {
    require(table_, source_, {"roll", "pitch", "yaw"});
  } else {
    throw InputError(source_ + ": no attitude columns (missing 'qw','qx','qy','qz' or 'roll','pitch','yaw'); " +
                     kAllowedColumns);
  }
  const size_t n = table_.rows();
  if (n == 0) throw InputError(source_ + ": the trajectory has a header but no rows");
  const auto& t = table_.column("t");
  for (size_t i = 1; i < n; ++i) {
    if (!(t[i] > t[i - 1])) {  // read_csv checks this too; tables built in memory may not have
      throw InputError(source_ + ": row " + std::to_string(i + 1) + ": column 't' must increase strictly");
    }
  }
  const auto& x = table_.column("x");
  const auto& y = table_.column("y");
  const auto& z = table_.column("z");
  path_m_.reserve(n);
  attitude_.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    path_m_.emplace_back(x[i], y[i], z[i]);
    Eigen::Quaterniond q = quaternion
        ? Eigen::Quaterniond(table_.column("qw")[i], table_.column("qx")[i], table_.column("qy")[i], table_.column("qz")[i])
        : quaternion_from_roll_pitch_yaw(
              {table_.column("roll")[i], table_.column("pitch")[i], table_.column("yaw")[i]});
    if (!(q.norm() > 1e-9)) {
      throw InputError(source_ + ": row " + std::to_string(i + 1) + ": quaternion qw,qx,qy,qz is zero");
    }
    q.normalize();
    // q and -q are the same attitude; keep neighbours in the same hemisphere so slerp takes the short way.
    if (!attitude_.empty() && attitude_.back().dot(q) < 0.0) q.coeffs() = -q.coeffs();
    attitude_.push_back(q);
  }
}

double TrajectorySampler::start_s() const { return table_.column("t").front(); }
double TrajectorySampler::end_s() const { return table_.column("t").back(); }

PoseSample TrajectorySampler::at(double t_s) const {
  const auto& t = table_.column("t");
  const Segment s = find_segment(t, t_s);
  PoseSample p;
  p.t_s = std::clamp(t_s, start_s(), end_s());
  p.position_m = path_m_[s.lo] + s.fraction * (path_m_[s.hi] - path_m_[s.lo]);
  p.attitude = attitude_[s.lo].slerp(s.fraction, attitude_[s.hi]).normalized();
  if (has_all(table_, {"vx", "vy", "vz"})) {
    p.velocity_m_s = {lerp(table_.column("vx"), s), lerp(table_.column("vy"), s), lerp(table_.column("vz"), s)};
  } else if (path_m_.size() > 1) {
    // Slope of the segment holding t (before the start / after the end: the first / last segment).
    const size_t hi = s.lo != s.hi ? s.hi : std::max<size_t>(s.lo, 1);
    const size_t lo = hi - 1;
    p.velocity_m_s = (path_m_[hi] - path_m_[lo]) / (t[hi] - t[lo]);
  }
  for (int i = 1; table_.has("w" + std::to_string(i)); ++i) {
    p.rotor_speeds_rad_s.push_back(lerp(table_.column("w" + std::to_string(i)), s));
  }
  if (has_all(table_, {"x_ref", "y_ref", "z_ref"})) {
    p.reference_m = Eigen::Vector3d(lerp(table_.column("x_ref"), s), lerp(table_.column("y_ref"), s),
                                    lerp(table_.column("z_ref"), s));
  }
  return p;
}

double TrajectorySampler::value(const std::string& column, double t_s) const {
  const auto i = table_.index(column);
  if (!i) throw InputError(source_ + ": no column '" + column + "' (needed by the scene); the file has " +
                           std::to_string(table_.columns().size()) + " columns");
  return lerp(table_.column(*i), find_segment(table_.column("t"), t_s));
}

std::vector<Eigen::Vector3d> TrajectorySampler::reference_path_m() const {
  std::vector<Eigen::Vector3d> path;
  if (!has_all(table_, {"x_ref", "y_ref", "z_ref"})) return path;
  const auto& x = table_.column("x_ref");
  const auto& y = table_.column("y_ref");
  const auto& z = table_.column("z_ref");
  path.reserve(x.size());
  for (size_t i = 0; i < x.size(); ++i) path.emplace_back(x[i], y[i], z[i]);
  return path;
}

std::vector<Eigen::Vector3d> TrajectorySampler::waypoints_m() const {
  return find_waypoints(reference_path_m());
}

}  // namespace rotorlab
