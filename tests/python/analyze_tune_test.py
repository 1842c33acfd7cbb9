"""rotorlab.analyze and rotorlab.tune from Python. analyze against responses worked out by hand: a first-order
step (tau, rise tau ln 9, settling tau ln 50, no overshoot) and a second-order one with damping 0.5 (overshoot
100 exp(-pi zeta / sqrt(1 - zeta^2)) = 16.30 %, its rise and settling times found on the formula); on a
simulated run, the same numbers as `rotorlab analyze --json` of its CSV. tune: the tuned text the command
line writes, and a fresh simulation of the tuned scene whose steps `analyze` measures at the target
(within the course's 10 %, as tests/app/tune_cli_test.cc checks the command); refusals as exceptions.
Run by ctest with PYTHONPATH set to the build tree's python/ folder and ROTORLAB_PROGRAM to the program."""
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import rotorlab

PLANAR_B = "scenes/exercises/planar_b_pitch.yaml"


def step_table(response, t_step=1.0, rate_hz=1000.0, end_s=6.0):
    """Columns t, z, z_ref: z_ref steps 0 -> 1 m at t_step, z follows response(time since the step)."""
    t = np.arange(0.0, end_s + 0.5 / rate_hz, 1.0 / rate_hz)
    since = np.clip(t - t_step, 0.0, None)
    return {"t": t, "z": np.where(t >= t_step, response(since), 0.0), "z_ref": np.where(t >= t_step, 1.0, 0.0)}


def first_crossing(f, level, hi):
    """The first time f(s) reaches level on (0, hi), by bisection of a dense bracket."""
    s = np.linspace(0.0, hi, 200001)
    i = int(np.argmax(f(s) >= level))
    lo, up = s[i - 1], s[i]
    for _ in range(60):
        mid = 0.5 * (lo + up)
        lo, up = (mid, up) if f(mid) < level else (lo, mid)
    return 0.5 * (lo + up)


class AnalyzeKnownResponses(unittest.TestCase):
    def test_first_order_step(self):
        tau = 0.4
        (step,) = rotorlab.analyze(step_table(lambda s: 1.0 - np.exp(-s / tau)))
        self.assertEqual((step["channel"], step["unit"], step["t_step_s"], step["reference"]), ("z", "m", 1.0, 1.0))
        self.assertEqual(list(step), ["channel", "unit", "t_step_s", "t_end_s", "start_value", "reference", "rise_time_s",
                                      "time_constant_s", "overshoot_percent", "settling_time_s", "steady_state_error"])
        self.assertEqual(step["start_value"], 0.0)
        self.assertAlmostEqual(step["time_constant_s"], tau, delta=1e-5)
        self.assertAlmostEqual(step["rise_time_s"], tau * math.log(9.0), delta=1e-5)   # 10 % -> 90 %
        self.assertAlmostEqual(step["settling_time_s"], tau * math.log(50.0), delta=1e-3)  # last exit of the 2 % band
        self.assertEqual(step["overshoot_percent"], 0.0)

    def test_second_order_step_with_damping_one_half(self):
        zeta, wn = 0.5, 4.0
        wd = wn * math.sqrt(1.0 - zeta**2)

        def z(s):
            return 1.0 - np.exp(-zeta * wn * s) * (np.cos(wd * s) + zeta / math.sqrt(1.0 - zeta**2) * np.sin(wd * s))

        (step,) = rotorlab.analyze(step_table(z))
        overshoot = 100.0 * math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta**2))
        self.assertAlmostEqual(overshoot, 16.303, places=3)
        self.assertAlmostEqual(step["overshoot_percent"], overshoot, delta=0.005)  # the peak between 1 ms samples
        rise = first_crossing(z, 0.9, 2.0) - first_crossing(z, 0.1, 2.0)
        self.assertAlmostEqual(step["rise_time_s"], rise, delta=1e-5)
        self.assertAlmostEqual(step["time_constant_s"], first_crossing(z, 1.0 - math.exp(-1.0), 2.0), delta=1e-5)
        s = np.linspace(0.0, 5.0, 5000001)  # the last time |error| >= 2 %, on a 1 us grid
        settling = s[np.nonzero(np.abs(1.0 - z(s)) >= 0.02)[0][-1]]
        self.assertAlmostEqual(step["settling_time_s"], settling, delta=1e-3)
        self.assertAlmostEqual(step["steady_state_error"], 1.0 - z(5.0), delta=1e-9)  # at the run's end, t = 6 s

    def test_a_frame_gives_the_same_numbers_and_to_pandas(self):
        import pandas as pd

        table = step_table(lambda s: 1.0 - np.exp(-s / 0.4))
        steps = rotorlab.analyze(pd.DataFrame(table))
        self.assertEqual(steps, rotorlab.analyze(table))
        self.assertEqual(list(steps.to_pandas()["channel"]), ["z"])


class AnalyzeLikeTheCommandLine(unittest.TestCase):
    def test_a_simulated_run_gives_the_numbers_of_rotorlab_analyze(self):
        result = rotorlab.simulate("scenes/quad_x.yaml")
        steps = rotorlab.analyze(result)
        with tempfile.TemporaryDirectory() as out:
            csv = result.write_csv(os.path.join(out, "trajectory.csv"))
            self.assertEqual(rotorlab.analyze(csv), rotorlab.analyze(csv))  # a path reads the CSV
            printed = subprocess.run([os.environ["ROTORLAB_PROGRAM"], "analyze", "--json", "--trajectory", csv],
                                     check=True, capture_output=True, text=True).stdout
        expected = json.loads(printed)
        self.assertGreater(len(steps), 2)
        self.assertEqual([s["channel"] for s in steps], [e["channel"] for e in expected])
        for ours, theirs in zip(steps, expected):
            for key in ("t_step_s", "overshoot_percent", "time_constant_s", "rise_time_s", "settling_time_s"):
                if theirs.get(key) is None:
                    self.assertIsNone(ours[key], key)
                else:  # the CSV holds 10 significant digits of the run analyze measured in memory
                    self.assertAlmostEqual(ours[key], theirs[key], delta=1e-6 * max(1.0, abs(theirs[key])), msg=key)

    def test_refusals_are_input_errors(self):
        with self.assertRaisesRegex(rotorlab.InputError, "no column 't'"):
            rotorlab.analyze({"z": [0.0, 1.0], "z_ref": [1.0, 1.0]})
        with self.assertRaisesRegex(rotorlab.InputError, "no rows"):
            rotorlab.analyze({"t": [], "z": [], "z_ref": []})
        with self.assertRaisesRegex(rotorlab.InputError, "nothing.csv"):
            rotorlab.analyze("out/nothing.csv")


class Tune(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tuning = rotorlab.tune(PLANAR_B, {"pitch": 0.2})

    def test_the_tuned_text_is_the_command_lines(self):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([os.environ["ROTORLAB_PROGRAM"], "tune", PLANAR_B, "--target", "pitch=0.2", "-o", out],
                           check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(out, "tuned.yaml"), encoding="utf-8") as f:
                self.assertEqual(self.tuning.tuned_yaml, f.read())
        (loop,) = self.tuning.loops
        self.assertEqual((loop["loop"], loop["tuned"], loop["target_s"]), ("pitch", ["pitch_rate", "pitch"], 0.2))
        self.assertIn("pitch: target tau 0.2 s", self.tuning.report)

    def test_a_fresh_flight_of_the_tuned_scene_meets_the_target(self):
        steps = rotorlab.analyze(rotorlab.simulate(self.tuning.scene()))
        pitch_steps = [s for s in steps if s["channel"] == "theta"]
        self.assertEqual([s["t_step_s"] for s in pitch_steps], [0.5, 2.0, 3.5])  # the hand-out's three pitch steps
        for s in pitch_steps:
            self.assertAlmostEqual(s["time_constant_s"], 0.2, delta=0.02)
            self.assertLessEqual(s["overshoot_percent"], 5.0)

    def test_refusals_name_what_is_allowed(self):
        with self.assertRaisesRegex(rotorlab.SceneError, "tuned with the loop around it; allowed: pitch, x, height"):
            rotorlab.tune(PLANAR_B, {"pitch_rate": 0.05})
        with open(PLANAR_B, encoding="utf-8") as f:
            text_scene = rotorlab.load_scene(f.read())
        with self.assertRaises(rotorlab.SceneError) as caught:
            rotorlab.tune(text_scene, ["pich=0.2"])
        self.assertIn("unknown loop 'pich' for the planar scene <text>", str(caught.exception))
        with self.assertRaisesRegex(rotorlab.SceneError, "field 'controller.type'"):
            rotorlab.tune("scenes/compare_controllers/geometric.yaml", {"z": 1.0})
        with self.assertRaisesRegex(rotorlab.InputError, "max_overshoot: 150.*0..100"):
            rotorlab.tune(PLANAR_B, {"pitch": 0.2}, max_overshoot=150)


if __name__ == "__main__":
    unittest.main()
