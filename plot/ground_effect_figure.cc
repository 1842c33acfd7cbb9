#include "plot/ground_effect_figure.h"

#include <plplot.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "core/format_number.h"
#include "plot/plplot_stream.h"
#include "sim/forces/ground_effect.h"
#include "sim/model/model.h"

namespace rotorlab {

// The scene's ground-effect config, or the default one (model none) when the scene has no ground effect.
GroundEffectConfig ground_effect_of(const Scene& scene) {
  const GroundEffectConfig* config = find_force_element<GroundEffectConfig>(scene);
  return config ? *config : GroundEffectConfig{};
}
namespace {

std::string fixed(double v, int decimals) { return format_number(v, ("%." + std::to_string(decimals) + "f").c_str()); }

double rotor_radius_m(const Scene& scene) { return scene.airframe.rotors.front().propeller_radius_m; }

double total_mass_kg(const Model& model) {
  double m = 0.0;
  for (const Body& b : model.bodies()) m += b.mass_kg;
  return m;
}

std::vector<std::string> rotor_columns(size_t rotors) {
  std::vector<std::string> w;
  for (size_t i = 1; i <= rotors; ++i) w.push_back("w" + std::to_string(i));
  return w;
}

bool has_columns(const TrajectoryTable& table, const std::vector<std::string>& columns) {
  return std::all_of(columns.begin(), columns.end(), [&](const std::string& c) { return table.has(c); });
}

// Whether any contact shape touches at row k (its c_<name>_on column is not 0).
bool in_contact(const std::vector<const std::vector<double>*>& on, size_t k) {
  return std::any_of(on.begin(), on.end(), [k](const std::vector<double>* c) { return (*c)[k] != 0.0; });
}

std::vector<const std::vector<double>*> contact_flags(const TrajectoryTable& table) {
  std::vector<const std::vector<double>*> on;
  for (const std::string& c : table.columns()) {
    if (c.size() > 5 && c.compare(0, 2, "c_") == 0 && c.compare(c.size() - 3, 3, "_on") == 0) on.push_back(&table.column(c));
  }
  return on;
}

}  // namespace

std::vector<MeasuredRatio> measured_ground_effect(const Scene& scene, const TrajectoryTable& table) {
  const size_t n_rotors = scene.airframe.rotors.size();
  std::vector<std::string> needed = {"t", "x", "y", "z", "vz", "roll", "pitch", "yaw"};
  const std::vector<std::string> w = rotor_columns(n_rotors);
  needed.insert(needed.end(), w.begin(), w.end());
  if (n_rotors == 0 || !has_columns(table, needed) || table.rows() < 3) return {};

  const Model model(scene.airframe, scene.world, scene.arm);
  GroundEffectConfig probe = ground_effect_of(scene);  // only its distances are used
  const GroundEffect ge(probe, scene.world, model.rotors());
  const double mass_kg = total_mass_kg(model), g = model.gravity_m_s2(), radius_m = rotor_radius_m(scene);
  const std::vector<const std::vector<double>*> on = contact_flags(table);
  const std::vector<double>& t = table.column("t");
  const std::vector<double>& vz = table.column("vz");

  std::map<long, MeasuredRatio> bins;
  PlantVector x = PlantVector::Zero(model.layout().size());
  for (size_t k = 1; k + 1 < table.rows(); ++k) {
    if (in_contact(on, k)) continue;
    const double az = (vz[k + 1] - vz[k - 1]) / (t[k + 1] - t[k - 1]);
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(table.column("yaw")[k], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(table.column("pitch")[k], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(table.column("roll")[k], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    StateLayout::position(x) = Eigen::Vector3d(table.column("x")[k], table.column("y")[k], table.column("z")[k]);
    StateLayout::set_quaternion(x, Eigen::Quaterniond(r));
    const ForceInput in{model, t[k], x};
    double free_air_N = 0.0, lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
    for (size_t i = 0; i < n_rotors; ++i) {
      const Rotor& rotor = model.rotors()[i];
      const double speed = table.column(w[i])[k];
      free_air_N += rotor.thrust_factor_N_s2 * speed * speed * (r * rotor.axis).z();
      const double h = ge.height_m(in, r, i);
      lowest = std::min(lowest, h);
      highest = std::max(highest, h);
    }
    const double z_over_r = lowest / radius_m;
    if (!(free_air_N > 0.0) || !std::isfinite(highest) || highest - lowest > 0.02 * lowest ||
        z_over_r > kFigureMaxHeightOverRadius) {
      continue;
    }
    MeasuredRatio& bin = bins[static_cast<long>(std::floor(z_over_r / kGroundEffectBinWidth))];
    bin.height_over_radius += z_over_r;
    bin.ratio += mass_kg * (g + az) / free_air_N;
    ++bin.samples;
  }
  std::vector<MeasuredRatio> points;
  for (auto& [index, bin] : bins) {
    if (bin.samples < kMinSamplesPerBin) continue;
    bin.height_over_radius /= static_cast<double>(bin.samples);
    bin.ratio /= static_cast<double>(bin.samples);
    points.push_back(bin);
  }
  return points;
}

ScopeData ground_effect_model_curves(const Scene& scene) {
  const double radius_m = rotor_radius_m(scene);
  const GroundEffectGeometry geometry = ground_effect_geometry(scene.airframe.rotors);
  const GroundEffect model(ground_effect_of(scene), scene.world, scene.airframe.rotors);
  const double kb = ground_effect_of(scene).body_lift_coefficient;
  ScopeData d;
  d.name = "ground_effect_model";
  d.title = "Ground effect";  // short: the legend's note shares the title's line
  d.y_label = "T#dIGE#u / T#dOGE#u";
  d.x_label = "z / R (rotor hub height over the surface, in propeller radii; R = " + fixed(radius_m, 3) + " m)";
  d.dashed_label = "as simulated (held below z/R = " + fixed(ground_effect_of(scene).min_height_over_radius, 2) +
                   ");  ● measured from the run";
  d.series = {{"Cheeseman-Bennett", {}, 0, LineKind::kSolid},
              {"Sanchez-Cuevas (K#db#u = " + fixed(kb, 2) + ")", {}, 1, LineKind::kSolid},
              {"", {}, ground_effect_of(scene).model == GroundEffectModel::kCheesemanBennett ? 0 : 1, LineKind::kDashed}};
  constexpr int kSamples = 400;
  constexpr double kFirst = 0.3, kMaxRatio = 2.5;
  for (int s = 0; s <= kSamples; ++s) {
    const double zr = kFirst + (kFigureMaxHeightOverRadius - kFirst) * s / kSamples;
    const double cb = cheeseman_bennett_ratio(zr * radius_m, radius_m);
    const double sc = sanchez_cuevas_ratio(zr * radius_m, radius_m, geometry, kb);
    const bool drawable = std::isfinite(cb) && std::isfinite(sc) && cb > 0 && sc > 0 && cb <= kMaxRatio && sc <= kMaxRatio;
    if (!drawable) {
      d.t_s.clear();
      for (Series& series : d.series) series.y.clear();
      continue;
    }
    d.t_s.push_back(zr);
    d.series[0].y.push_back(cb);
    d.series[1].y.push_back(sc);
    d.series[2].y.push_back(model.ratio(0, zr * radius_m));
  }
  return d;
}

std::vector<std::string> write_ground_effect_figure(const Scene& scene, const TrajectoryTable& table,
                                                    const PlotOptions& options, const std::string& out_dir) {
  if (ground_effect_of(scene).model == GroundEffectModel::kNone || scene.airframe.rotors.empty()) return {};
  const ScopeData d = ground_effect_model_curves(scene);
  const std::vector<MeasuredRatio> points = measured_ground_effect(scene, table);
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> files;
  for (const FigureOutput& out : figure_outputs(options.vector_format)) {
    const std::string path = (std::filesystem::path(out_dir) / (d.name + out.extension)).string();
    throw_if_stopped(options.stop);
    const int w = options.figure_width_px, h = options.figure_height_px;
    PlplotStream stream(out.driver, path, w, h, figure_style(h));
    draw_scope(stream, d, {0, 0, w, h}, d.t_s.front(), d.t_s.back(), true);  // leaves the data window
    plcol0(kColorInk);
    for (const MeasuredRatio& p : points) {
      const PLFLT px = p.height_over_radius, py = p.ratio;
      plstring(1, &px, &py, "●");
    }
    stream.finish();
    files.push_back(path);
  }
  return files;
}

}  // namespace rotorlab
