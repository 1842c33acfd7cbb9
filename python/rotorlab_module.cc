// _rotorlab: the compiled half of the Python package rotorlab (python/rotorlab/__init__.py is the other).
// Thin: the scene loader, the simulator and the inverse mixer of the C++ libraries, the controller's State
// and Reference as read-only objects, and a Python controller plugged into the scene's control slot. The
// trajectory comes back as one (rows x columns) float64 array with its column names, units and kinds; the
// package views it as a numpy structured array without copying.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "python/python_bindings.h"
#include "python/python_controller.h"
#include "python/python_interrupt.h"
#include "sim/loader/load_scene.h"
#include "sim/loader/scene_document.h"
#include "sim/model/mixer.h"
#include "sim/run/simulator.h"

namespace py = pybind11;

namespace rotorlab {
namespace {

Eigen::Vector4d quaternion_wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

void bind_state(py::module_& m) {
  py::class_<State>(m, "State", "What a controller measures (SI units, world z up, body -> world attitude).")
      .def_readonly("t_s", &State::t_s)
      .def_readonly("position_m", &State::position_m)
      .def_readonly("velocity_m_s", &State::velocity_m_s)
      .def_property_readonly("attitude_wxyz", [](const State& s) { return quaternion_wxyz(s.attitude); })
      .def_readonly("roll_pitch_yaw_rad", &State::roll_pitch_yaw_rad)
      .def_readonly("body_rates_rad_s", &State::body_rates_rad_s)
      .def_property_readonly("rotor_speeds_rad_s", [](const State& s) { return Eigen::VectorXd(s.rotor_speeds_rad_s); })
      .def_readonly("on_ground", &State::on_ground);
  py::class_<ReferenceSample>(m, "Reference", "The reference at this tick (SI units, world frame).")
      .def_readonly("position_m", &ReferenceSample::position_m)
      .def_readonly("velocity_m_s", &ReferenceSample::velocity_m_s)
      .def_readonly("acceleration_m_s2", &ReferenceSample::acceleration_m_s2)
      .def_readonly("jerk_m_s3", &ReferenceSample::jerk_m_s3)
      .def_readonly("snap_m_s4", &ReferenceSample::snap_m_s4)
      .def_readonly("yaw_rad", &ReferenceSample::yaw_rad)
      .def_readonly("yaw_rate_rad_s", &ReferenceSample::yaw_rate_rad_s)
      .def_readonly("yaw_acceleration_rad_s2", &ReferenceSample::yaw_acceleration_rad_s2)
      .def_readonly("roll_rad", &ReferenceSample::roll_rad)
      .def_readonly("pitch_rad", &ReferenceSample::pitch_rad);
}

// The scene's render.title ("" when it sets none): the HUD's title, else the render command uses the file's name.
std::string render_title(const Scene& scene) {
  const YamlSection root = scene_root(scene);
  if (!root.has("render") || !root.child("render").has("title")) return "";
  return root.child("render").text("title");
}

void bind_scene(py::module_& m) {
  // dynamic_attr: the package keeps a scene's YAML text and the name its messages show beside it.
  py::class_<Scene>(m, "Scene", "A loaded scene (rotorlab.load_scene).", py::dynamic_attr())
      .def_readonly("file", &Scene::file)
      .def_property_readonly("controller_type", [](const Scene& s) { return s.controller.type; })
      .def_property_readonly("render_title", &render_title)
      .def_property_readonly("rotor_count", [](const Scene& s) { return s.airframe.rotors.size(); })
      .def_property_readonly("mass_kg", [](const Scene& s) { return s.airframe.mass_kg; })
      .def_property_readonly("gravity_m_s2", [](const Scene& s) { return s.airframe.gravity_m_s2; })
      .def_property_readonly("inertia_kg_m2", [](const Scene& s) { return Eigen::Matrix3d(s.airframe.inertia_kg_m2); })
      .def_property_readonly("duration_s", [](const Scene& s) { return s.simulation.duration_s; })
      .def_property_readonly("log_period_s", [](const Scene& s) { return s.simulation.log_period_s; })
      .def_property_readonly("controller_period_s", [](const Scene& s) { return s.simulation.controller_period_s; })
      .def_property_readonly("dynamics_step_s", [](const Scene& s) { return s.simulation.dynamics_step_s; })
      .def(
          "mix",
          [](const Scene& s, double thrust_N, const Eigen::Vector3d& torque_N_m) {
            return Eigen::VectorXd(InverseMixer(s.airframe.rotors).speeds(thrust_N, torque_N_m));
          },
          py::arg("thrust_N"), py::arg("torque_N_m"),
          "Rotor speeds [rad/s] for a thrust [N] and body torques [N m]: the inverse mixer the C++ controllers use.");
}

// The run's overrides, checked as the command line checks --duration and --log-rate.
void apply_overrides(Scene& scene, const py::object& duration_s, const py::object& log_rate_hz) {
  if (!duration_s.is_none()) {
    const double d = duration_s.cast<double>();
    if (!(std::isfinite(d) && d > 0.0)) throw InputError("duration: " + std::to_string(d) + " s; allowed: a finite time > 0 s");
    scene.simulation.duration_s = d;
  }
  if (!log_rate_hz.is_none()) {
    const double r = log_rate_hz.cast<double>();
    if (!(std::isfinite(r) && r > 0.0)) throw InputError("log_rate: " + std::to_string(r) + " Hz; allowed: a finite rate > 0 Hz");
    scene.simulation.log_period_s = 1.0 / r;
  }
  if (!duration_s.is_none() || !log_rate_hz.is_none()) scene.simulation.log_rows_where = scene.file + ": simulate(duration_s, log_rate_hz)";
}

py::dict table_dict(const TrajectoryTable& table) {
  const size_t rows = table.rows(), cols = table.columns().size();
  py::array_t<double> data({rows, cols});
  auto view = data.mutable_unchecked<2>();
  for (size_t c = 0; c < cols; ++c) {
    const std::vector<double>& column = table.column(c);
    for (size_t r = 0; r < rows; ++r) view(r, c) = column[r];
  }
  py::list units, kinds;
  for (size_t c = 0; c < cols; ++c) {
    units.append(table.channel(c).unit);
    kinds.append(kind_name(table.channel(c).kind));
  }
  py::dict out;
  out["columns"] = table.columns();
  out["units"] = units;
  out["kinds"] = kinds;
  out["data"] = data;
  return out;
}

py::dict run(const Scene& loaded, const py::object& duration_s, const py::object& log_rate_hz,
             const py::object& controller) {
  Scene scene = loaded;
  apply_overrides(scene, duration_s, log_rate_hz);
  if (!controller.is_none()) {
    const std::vector<Rotor> rotors = scene.airframe.rotors;
    PythonController probe(controller, rotors);  // checks update() and channels() before the run
    scene.controller.type = "python";
    scene.controller.make = [controller, rotors](const Scene&) {
      return std::make_unique<PythonController>(controller, rotors);
    };
  }
  SimulationResult result;
  try {
    const ScopedInterruptHandler interrupt;
    SimulateOptions options;
    options.stop = &interrupt_request();
    result = simulate(scene, options);
  } catch (const Interrupted&) {
    raise_keyboard_interrupt("simulate");
  }
  py::dict out = table_dict(result.trajectory);
  out["table"] = std::make_shared<TrajectoryTable>(std::move(result.trajectory));
  out["diverged"] = result.diverged;
  out["diverged_at_s"] = result.diverged_at_s;
  out["message"] = result.message;
  return out;
}

}  // namespace
}  // namespace rotorlab

PYBIND11_MODULE(_rotorlab, m) {
  using namespace rotorlab;
  m.doc() = "rotorlab's simulator (compiled part; use the package rotorlab)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  controller_error_type() = py::reinterpret_steal<py::object>(
      PyErr_NewException("rotorlab.ControllerError", PyExc_RuntimeError, nullptr));
  m.attr("ControllerError") = controller_error_type();
  bind_state(m);
  bind_scene(m);
  bind_trajectory_table(m);
  bind_analyze(m);
  bind_tune(m);
  m.def("load_scene", &load_scene, py::arg("path"));
  m.def("simulate", &run, py::arg("scene"), py::arg("duration_s") = py::none(), py::arg("log_rate_hz") = py::none(),
        py::arg("controller") = py::none());
}
