#include "sim/trajectory_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "sim/input_error.h"

namespace rotorlab {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

TrajectoryTable::TrajectoryTable(std::vector<std::string> columns)
    : columns_(std::move(columns)), data_(columns_.size()) {}

std::optional<size_t> TrajectoryTable::index(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  return std::nullopt;
}

const std::vector<double>& TrajectoryTable::column(const std::string& name) const {
  const auto i = index(name);
  if (!i) throw InputError("trajectory has no column '" + name + "'");
  return data_[*i];
}

void TrajectoryTable::append(const std::vector<double>& values) {
  for (size_t i = 0; i < columns_.size(); ++i) data_[i].push_back(values[i]);
}

TrajectoryTable TrajectoryTable::read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open trajectory file");
  std::string line;
  size_t line_no = 0;
  while (std::getline(in, line)) {  // header: first non-empty line
    ++line_no;
    if (!trim(line).empty()) break;
  }
  if (trim(line).empty()) throw InputError(path + ": empty file; expected a header row like t,x,y,z,...");
  std::vector<std::string> header = split_cells(line);
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty()) {
      throw InputError(path + ":" + std::to_string(line_no) + ": header column " +
                       std::to_string(c + 1) + " has no name");
    }
  }
  TrajectoryTable table(header);
  const auto t_index = table.index("t");
  std::vector<double> row(header.size());
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split_cells(line);
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (cells.size() != header.size()) {
      throw InputError(where + "expected " + std::to_string(header.size()) + " values (one per header column), got " +
                       std::to_string(cells.size()));
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      double value = 0.0;
      const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (cell.empty() || result.ec != std::errc() || result.ptr != cell.data() + cell.size() ||
          !std::isfinite(value)) {
        throw InputError(where + "column '" + header[c] + "': '" + cell + "' is not a finite number");
      }
      row[c] = value;
    }
    if (t_index && table.rows() > 0 && !(row[*t_index] > table.data_[*t_index].back())) {
      throw InputError(where + "column 't': time " + cells[*t_index] +
                       " must be greater than the previous row's");
    }
    table.append(row);
  }
  return table;
}

void TrajectoryTable::write_csv(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(tmp.c_str(), "w"), &std::fclose);
  if (!file) throw InputError(path + ": cannot create file (does the folder exist and is it writable?)");
  for (size_t c = 0; c < columns_.size(); ++c) {
    std::fprintf(file.get(), c ? ",%s" : "%s", columns_[c].c_str());
  }
  std::fputc('\n', file.get());
  for (size_t r = 0; r < rows(); ++r) {
    for (size_t c = 0; c < columns_.size(); ++c) {
      std::fprintf(file.get(), c ? ",%.10g" : "%.10g", data_[c][r]);
    }
    std::fputc('\n', file.get());
  }
  const bool ok = std::ferror(file.get()) == 0;
  if (std::fclose(file.release()) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed (disk full?); nothing was written");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " into place");
  }
}

}  // namespace rotorlab
