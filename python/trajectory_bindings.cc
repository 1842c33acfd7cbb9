// Table and analyze of the module _rotorlab (python/python_bindings.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "python/python_bindings.h"
#include "python/python_interrupt.h"
#include "trajectory/step_metrics.h"
#include "trajectory/trajectory_table.h"

namespace py = pybind11;

namespace rotorlab {
namespace {

// A table from column names and a (rows x columns) array, as the package's analyze takes a mapping of arrays.
std::shared_ptr<TrajectoryTable> table_from_columns(const std::vector<std::string>& names,
                                                    const py::array_t<double, py::array::c_style | py::array::forcecast>& data) {
  if (data.ndim() != 2 || static_cast<size_t>(data.shape(1)) != names.size()) {
    throw InputError("columns: " + std::to_string(names.size()) + " names for data of shape " +
                     std::to_string(data.ndim() == 2 ? data.shape(1) : -1) + " columns; allowed: one name per column");
  }
  auto table = std::make_shared<TrajectoryTable>(names);
  const auto view = data.unchecked<2>();
  std::vector<double> row(names.size());
  for (py::ssize_t r = 0; r < view.shape(0); ++r) {
    for (size_t c = 0; c < names.size(); ++c) row[c] = view(r, static_cast<py::ssize_t>(c));
    table->append(row);
  }
  return table;
}

py::object optional_number(const std::optional<double>& value) {
  return value ? py::object(py::float_(*value)) : py::object(py::none());
}

}  // namespace

py::dict step_dict(const StepMetrics& s) {
  py::dict d;
  if (!s.run.empty()) d["run"] = s.run;
  d["channel"] = s.channel;
  d["unit"] = s.unit;
  for (const StepFigure& f : step_figures(s)) {
    // The package's names for the step's two ends: start_value and reference (the files' from and to).
    const std::string name = f.name;
    d[py::str(name == "from" ? "start_value" : name == "to" ? "reference" : name)] = optional_number(f.value);
  }
  return d;
}

void bind_trajectory_table(py::module_& m) {
  py::class_<TrajectoryTable, std::shared_ptr<TrajectoryTable>>(m, "Table", "A trajectory table with its schema.")
      .def_property_readonly("columns", &TrajectoryTable::columns)
      .def_property_readonly("rows", &TrajectoryTable::rows)
      .def("write_csv", &TrajectoryTable::write_csv, py::arg("path"),
           "Writes PATH and its schema file beside it (each renamed into place when complete).");
  m.def("read_csv", [](const std::string& path) { return std::make_shared<TrajectoryTable>(TrajectoryTable::read_csv(path)); },
        py::arg("path"));
  m.def("table_from_columns", &table_from_columns, py::arg("names"), py::arg("data"));
}

void bind_analyze(py::module_& m) {
  m.def(
      "analyze",
      [](const TrajectoryTable& table) {
        if (table.rows() == 0) throw InputError("the trajectory has no rows; analyze needs at least one row of numbers");
        if (!table.has("t")) throw InputError("the trajectory has no column 't' (time), needed for step responses");
        py::list steps;
        for (const StepMetrics& s : analyze_steps(table)) steps.append(step_dict(s));
        return steps;
      },
      py::arg("table"));
}

}  // namespace rotorlab
