// A user's program against the installed library: loads a shipped scene (argv[1], the installed
// share/rotorlab/scenes/default.yaml), simulates it with the public API and checks the flight against numbers
// that do not come from the simulator. Exit 0 when it flew as the scene says, 1 otherwise.
//   1. default.yaml's last waypoint is home at 1 m, (0, 0, 1), reached at t = 10 s with a minimum-jerk
//      reference and held to the end (12 s): the vehicle ends within 3 cm of it, at rest.
//   2. Hovering there, the rotors carry the weight: each of the 4 vertical rotors turns at
//      sqrt(m g / (4 C_T)), from the scene's airframe (469 rad/s for the Hummingbird), within 1 %.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE.yaml (the installed share/rotorlab/scenes/default.yaml)\n");
    return 2;
  }
  try {
    const rotorlab::Scene scene = rotorlab::load_scene(argv[1]);
    const rotorlab::SimulationResult result = rotorlab::simulate(scene);
    if (result.diverged) {
      std::fprintf(stderr, "FAIL: %s\n", result.message.c_str());
      return 1;
    }
    const rotorlab::TrajectoryTable& t = result.trajectory;
    const size_t last = t.rows() - 1;
    const double end_s = t.column("t")[last];
    const double dx = t.column("x")[last] - 0.0, dy = t.column("y")[last] - 0.0, dz = t.column("z")[last] - 1.0;
    const double miss_m = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double vx = t.column("vx")[last], vy = t.column("vy")[last], vz = t.column("vz")[last];
    const double speed_m_s = std::sqrt(vx * vx + vy * vy + vz * vz);

    const rotorlab::Airframe& a = scene.airframe;
    double thrust_factors = 0.0;
    for (const rotorlab::Rotor& r : a.rotors) thrust_factors += r.thrust_factor_N_s2;
    const double hover_rad_s = std::sqrt(a.mass_kg * a.gravity_m_s2 / thrust_factors);
    double worst_rotor = 0.0;
    for (size_t i = 1; i <= a.rotors.size(); ++i) {
      const double w = t.column("w" + std::to_string(i))[last];
      worst_rotor = std::fmax(worst_rotor, std::fabs(w - hover_rad_s) / hover_rad_s);
    }

    std::printf("simulated %.2f s, %zu rows: ends %.4f m from (0, 0, 1) at %.4f m/s; rotors within %.3f %% of "
                "hover %.1f rad/s\n",
                end_s, t.rows(), miss_m, speed_m_s, 100.0 * worst_rotor, hover_rad_s);
    bool ok = true;
    if (a.rotors.size() != 4 || std::fabs(end_s - 12.0) > 0.011) {
      std::fprintf(stderr, "FAIL: expected default.yaml's quad_x flying 12 s\n");
      ok = false;
    }
    if (miss_m > 0.03 || speed_m_s > 0.05) {
      std::fprintf(stderr, "FAIL: the vehicle is not at rest at its last waypoint\n");
      ok = false;
    }
    if (worst_rotor > 0.01) {
      std::fprintf(stderr, "FAIL: the rotors do not turn at the hover speed\n");
      ok = false;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FAIL: %s\n", e.what());
    return 1;
  }
}
