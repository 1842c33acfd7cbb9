#pragma once
// A deterministic trajectory with every CSV column, built from closed-form signals (first-order steps,
// damped sines), for the plot and panel tests: no simulator involved, so images are reproducible.
#include <cmath>
#include <string>
#include <vector>

#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace testing {

inline TrajectoryTable analytic_trajectory(const std::vector<std::string>& drop = {}) {
  std::vector<std::string> all = {"t",     "x",     "y",      "z",      "vx",     "vy",     "vz",    "roll",
                                  "pitch", "yaw",   "p",      "q",      "r",      "w1",     "w2",    "w3",
                                  "w4",    "w1_cmd", "w2_cmd", "w3_cmd", "w4_cmd", "x_ref", "y_ref", "z_ref",
                                  "yaw_ref", "thrust", "tau_x", "tau_y", "tau_z"};
  std::vector<std::string> cols;
  for (const auto& c : all) {
    bool dropped = false;
    for (const auto& d : drop) dropped = dropped || d == c;
    if (!dropped) cols.push_back(c);
  }
  TrajectoryTable table(cols);
  for (int i = 0; i <= 500; ++i) {
    const double t = i * 0.01;
    auto step = [t](double t0, double tau) { return t < t0 ? 0.0 : 1 - std::exp(-(t - t0) / tau); };
    auto ring = [t](double t0) { return t < t0 ? 0.0 : std::exp(-2 * (t - t0)) * std::sin(6 * (t - t0)); };
    const double v[] = {t, step(1, 0.4), 0.5 * step(2.5, 0.4), 1 + 0.5 * step(0.5, 0.3), 0.3 * ring(1),
                        0.2 * ring(2.5), 0.4 * ring(0.5), 0.2 * ring(2.5), 0.25 * ring(1), 0.6 * step(3, 0.2),
                        ring(2.5), ring(1), 0.8 * ring(3), 450 + 80 * ring(1), 450 - 80 * ring(1),
                        450 + 60 * ring(2.5), 450 - 60 * ring(2.5), 450 + 100 * ring(0.95), 450 - 100 * ring(0.95),
                        450 + 75 * ring(2.45), 450 - 75 * ring(2.45), t >= 1 ? 1.0 : 0.0, t >= 2.5 ? 0.5 : 0.0,
                        t >= 0.5 ? 1.5 : 1.0, t >= 3 ? 0.6 : 0.0, 4.9 + ring(0.5), 0.05 * ring(2.5),
                        0.05 * ring(1), 0.02 * ring(3)};
    std::vector<double> row;
    for (size_t k = 0; k < all.size(); ++k) {
      bool dropped = false;
      for (const auto& d : drop) dropped = dropped || d == all[k];
      if (!dropped) row.push_back(v[k]);
    }
    table.append(row);
  }
  return table;
}

}  // namespace testing
}  // namespace rotorlab
