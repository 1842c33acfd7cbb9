"""The Python module against numbers worked out by hand: a hover's thrust balance, a free fall, the
motors' first-order step response; errors naming file, line and field. Run by ctest (tests/CMakeLists.txt)
with PYTHONPATH set to the build tree's python/ folder."""
import math
import unittest

import numpy as np

import rotorlab

# A quad_x of 1.2 kg with C_T = 8e-6 N/(rad/s)^2 and g = 9.81 m/s^2.
AIRFRAME = """
airframe:
  preset: quad_x
  mass_kg: 1.2
  thrust_factor: 8.0e-6
  motor_time_constant_s: 0.04
  gravity_m_s2: 9.81
"""


class Constant:
    """A Python controller that always asks for the same rotor speeds."""

    def __init__(self, speeds):
        self.speeds = speeds

    def update(self, state, reference, dt):
        return self.speeds


class LoadScene(unittest.TestCase):
    def test_a_shipped_scene_loads_from_its_path(self):
        scene = rotorlab.load_scene("scenes/student_controller.yaml")
        self.assertEqual(scene.controller_type, "pd_hover")
        self.assertEqual(scene.rotor_count, 4)

    def test_a_planar_scene_names_the_planar_controller_it_flies(self):
        scene = rotorlab.load_scene("scenes/planar_b_pitch.yaml")
        self.assertEqual(scene.controller_type, "planar_pitch")

    def test_bad_text_names_line_and_field(self):
        with self.assertRaises(rotorlab.SceneError) as caught:
            rotorlab.load_scene(AIRFRAME + "  max_speed: 900\n")
        error = caught.exception
        self.assertIsInstance(error, ValueError)
        self.assertEqual((error.file, error.line, error.field), ("<text>", 8, "airframe.max_speed"))
        self.assertIn("did you mean 'max_speed_rad_s'", str(error))

    def test_bad_file_names_the_file(self):
        with self.assertRaises(rotorlab.SceneError) as caught:
            rotorlab.load_scene("no/such/scene.yaml")
        self.assertIn("no/such/scene.yaml", str(caught.exception))

    def test_bad_overrides_are_refused(self):
        scene = rotorlab.load_scene(AIRFRAME)
        for bad in ({"duration": -1.0}, {"log_rate": 0.0}, {"duration": float("nan")}):
            with self.assertRaises(rotorlab.SceneError, msg=str(bad)):
                rotorlab.simulate(scene, **bad)


class Simulate(unittest.TestCase):
    def test_hover_thrust_balances_weight(self):
        scene = rotorlab.load_scene(AIRFRAME + "controller: {type: pd_hover}\ninitial: {position: [0, 0, 1]}\n"
                                    "reference: {waypoints: [{t: 0, position: [0, 0, 1]}]}\n")
        result = rotorlab.simulate(scene, duration=2.0, log_rate=50)
        weight_N = 1.2 * 9.81
        self.assertEqual(result.units["thrust"], "N")
        np.testing.assert_allclose(result["thrust"], weight_N, rtol=1e-9)
        hover_rad_s = math.sqrt(weight_N / (4 * 8.0e-6))  # four rotors share the weight: 4 C_T w^2 = m g
        for i in range(1, 5):
            np.testing.assert_allclose(result[f"w{i}"], hover_rad_s, rtol=1e-9)
        np.testing.assert_allclose(result["z"], 1.0, atol=1e-9)

    def test_free_fall_from_rest(self):
        scene = rotorlab.load_scene(AIRFRAME + "initial: {position: [0, 0, 100], rotor_speeds: [0, 0, 0, 0]}\n")
        result = rotorlab.simulate(scene, duration=2.0, log_rate=10, controller=Constant([0.0] * 4))
        t = result["t"]
        np.testing.assert_allclose(t, np.arange(21) * 0.1, atol=1e-12)
        np.testing.assert_allclose(result["z"], 100.0 - 0.5 * 9.81 * t**2, atol=1e-9)
        np.testing.assert_allclose(result["vz"], -9.81 * t, atol=1e-9)
        self.assertEqual((result.units["z"], result.units["vz"], result.units["t"]), ("m", "m/s", "s"))

    def test_motors_follow_a_first_order_step(self):
        # B(s) = 1 / (tau s + 1) from rest: w(t) = w_cmd (1 - exp(-t / tau)).
        scene = rotorlab.load_scene(AIRFRAME + "initial: {position: [0, 0, 100], rotor_speeds: [0, 0, 0, 0]}\n")
        result = rotorlab.simulate(scene, duration=0.2, log_rate=200, controller=Constant([500.0] * 4))
        expected = 500.0 * (1.0 - np.exp(-result["t"] / 0.04))
        for i in range(1, 5):
            np.testing.assert_allclose(result[f"w{i}"], expected, atol=1e-6)
            np.testing.assert_allclose(result[f"w{i}_cmd"], 500.0)
        self.assertEqual(result.units["w1"], "rad/s")
        # Without a thrust of its own, a Python controller logs what its commanded speeds push: 4 C_T w^2.
        np.testing.assert_allclose(result["thrust"], 4 * 8.0e-6 * 500.0**2, rtol=1e-12)

    def test_structured_array_and_pandas_agree(self):
        result = rotorlab.simulate("scenes/student_controller.yaml", duration=1.0, log_rate=20)
        self.assertEqual(result.trajectory.dtype.names[:4], ("t", "x", "y", "z"))
        self.assertEqual(len(result), 21)
        frame = result.to_pandas()
        self.assertEqual(list(frame.columns), result.columns)
        np.testing.assert_array_equal(frame["x"].to_numpy(), result["x"])
        self.assertEqual(frame.attrs["units"]["roll_d"], "rad")


if __name__ == "__main__":
    unittest.main()
