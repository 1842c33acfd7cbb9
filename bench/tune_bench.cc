// `rotorlab tune` speed: a full 6-DoF tune (rate, attitude, position, yaw_rate, yaw, z: every loop chain,
// inner loops first) of scenes/quad_x.yaml and scenes/hexa_x.yaml, and the three planar exercises
// B-D. Prints wall-clock and this process's CPU seconds and the step experiments flown (target: a full
// 6-DoF tune <= 20 s on the 2-core machine). One core: the experiments run one after another.
// Run from the project root (it reads scenes/).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "sim/loader/load_scene.h"
#include "sim/loader/scene_tuned_gains.h"
#include "sim/tune/gain_tuner.h"

namespace {

double cpu_s() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void bench(const std::string& file, const std::vector<rotorlab::TuneTarget>& targets) {
  const rotorlab::Scene scene = rotorlab::load_scene(file);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_s();
  const rotorlab::TuneResult r = rotorlab::tune_gains(scene, rotorlab::read_tunable_gains(scene), targets);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int simulations = 0;
  for (const rotorlab::LoopTune& l : r.loops) simulations += l.simulations;  // besides: before, final, inner loop
  std::printf("%-40s %zu loops  %3d search simulations  %6.2f s wall  %6.2f s CPU\n", file.c_str(), r.loops.size(),
              simulations, wall, cpu_s() - c0);
}

}  // namespace

int main() {
  using T = rotorlab::TuneTarget;
  const std::vector<T> full = {{"rate", 0.03, "rate"},     {"attitude", 0.2, "attitude"}, {"position", 1.5, "position"},
                               {"yaw_rate", 0.1, "yaw_rate"}, {"yaw", 0.5, "yaw"},          {"z", 1.0, "z"}};
  std::printf("full 6-DoF tune (rate 0.03, attitude 0.2, position 1.5, yaw_rate 0.1, yaw 0.5, z 1.0 s):\n");
  bench("scenes/quad_x.yaml", full);
  bench("scenes/hexa_x.yaml", full);
  std::printf("planar exercises (hand-outs, every gain 0):\n");
  bench("scenes/exercises/planar_b_pitch.yaml", {{"pitch", 0.2, "pitch"}});
  bench("scenes/exercises/planar_c_position.yaml", {{"pitch", 0.2, "pitch"}, {"x", 1.5, "x"}});
  bench("scenes/exercises/planar_d_height.yaml", {{"pitch", 0.2, "pitch"}, {"x", 1.5, "x"}, {"height", 1.0, "height"}});
  return 0;
}
