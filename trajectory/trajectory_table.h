#pragma once
// TrajectoryTable: the CSV file that joins sim/ and render/ (and plot/). A header row of column names,
// then one row of numbers per sample. The renderer and the plots read tables from any source.
// Column contract (SI, rad): t, x, y, z, vx, vy, vz, qw, qx, qy, qz, roll, pitch, yaw, p, q, r,
// w1..wN, w1_cmd..wN_cmd, x_ref, y_ref, z_ref, yaw_ref, thrust, tau_x, tau_y, tau_z, and any extra
// columns (joint angles, planar states, student signals).
#include <optional>
#include <string>
#include <vector>

namespace rotorlab {

class TrajectoryTable {
 public:
  TrajectoryTable() = default;
  explicit TrajectoryTable(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  size_t rows() const { return columns_.empty() ? 0 : data_[0].size(); }
  bool has(const std::string& column) const { return index(column).has_value(); }
  std::optional<size_t> index(const std::string& column) const;
  // Column values; throws InputError naming the column if absent.
  const std::vector<double>& column(const std::string& name) const;
  const std::vector<double>& column(size_t i) const { return data_[i]; }

  // Appends one row; `values` must have columns().size() entries.
  void append(const std::vector<double>& values);

  // Reads a CSV: header row, numbers only, same count per row, t strictly increasing when present.
  // Separator ',' or ';' (chosen by the header; ';' files may use decimal commas); cells may be "quoted".
  // Header aliases other tools write become rotorlab's names (time -> t, q0..q3 -> qw..qz, README lists
  // them); a column given twice is refused. Errors name "FILE:LINE: column 'name': ..." and throw
  // InputError. Empty cells are not allowed.
  static TrajectoryTable read_csv(const std::string& path);
  // Writes to PATH.tmp then renames to PATH, so a failed write never leaves a half file at PATH.
  void write_csv(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;  // column-major: data_[column][row]
};

}  // namespace rotorlab
