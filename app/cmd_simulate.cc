// rotorlab simulate SCENE.yaml -o DIR [--log-rate HZ] [--duration S]
// Simulates a scene and writes DIR/trajectory.csv (via tmp+rename). Exit codes: 0 done, 2 bad input,
// 3 the state diverged (the rows up to then are still written, so the student can see what happened).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/simulation_overrides.h"
#include "sim/input_error.h"
#include "sim/scene.h"
#include "sim/simulator.h"

namespace rotorlab {
namespace {

constexpr int kExitDiverged = 3;
constexpr const char* kUsage = "simulate SCENE.yaml -o DIR [--log-rate HZ] [--duration S]";
const std::vector<std::string> kValued = {"-o", "--log-rate", "--duration"};
constexpr const char* kHelp =
    "Simulates the scene and writes DIR/trajectory.csv (the folder is created; README \"Trajectory CSV\").\n"
    "Exit codes: 0 done, 2 bad input, 3 the state diverged (the rows up to then are written), 1 other failure.\n"
    "  -o DIR                 output folder (required)\n"
    "  --log-rate HZ          trajectory rows per second, Hz, > 0 (default: 1 / the scene's simulation.log_period_s)\n"
    "  --duration S           simulated time, seconds, at least one dynamics step (default: the scene's\n"
    "                         simulation.duration_s)\n";

int run_simulate(const std::vector<std::string>& args) {
  const std::vector<std::string> scenes = positionals(args, kValued);
  if (scenes.size() != 1) {
    throw InputError("expected one scene file, got " + std::to_string(scenes.size()) + "; usage: rotorlab " + kUsage);
  }
  const std::string out_dir = flag_value(args, "-o", "");
  if (out_dir.empty()) throw InputError("option -o DIR is required (the folder for trajectory.csv)");

  Scene scene = load_scene(scenes[0]);
  apply_simulation_overrides(args, scene);
  const SimulationResult result = simulate(scene);

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw InputError("-o " + out_dir + ": cannot create the folder: " + error.message());
  const std::string csv = (std::filesystem::path(out_dir) / "trajectory.csv").string();
  result.trajectory.write_csv(csv);

  if (result.diverged) {
    // "simulation diverged at t = T s: REASON" (sim/simulator.h).
    std::fprintf(stderr, "rotorlab simulate: %s\n", result.message.c_str());
    std::fprintf(stderr, "rotorlab simulate: wrote the %zu rows up to then to %s\n", result.trajectory.rows(),
                 csv.c_str());
    return kExitDiverged;
  }
  std::printf("wrote %s (%zu rows, %.6g s)\n", csv.c_str(), result.trajectory.rows(), scene.simulation.duration_s);
  return 0;
}

const bool kRegistered = register_command({"simulate", kUsage, kValued, {}, kHelp, &run_simulate});

}  // namespace
}  // namespace rotorlab
