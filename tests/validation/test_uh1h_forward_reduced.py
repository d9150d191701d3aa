#!/usr/bin/python3
"""The UH-1H forward-flight case, reduced, run by the program as a user runs it.

cases/uh1h_forward.yaml (rigid blades, mu 0.208, disc 8.85 deg forward, advancing-tip Mach 0.88)
with 4 x 8 panels, 5 deg steps and at most 4 revolutions on the CPU (about 5 s on two cores):
- the run stops itself as periodic (CT per revolution changing by under 1 %; measured: 4.3 %
  from the first revolution to the second, 0.43 % from the second to the third);
- every microphone group has its levels and a finite pressure history of the last revolution;
- the physics of high-speed impulsive noise at these microphones: in the hub plane the thickness
  pulse dominates the loading (measured by 15 dB; bound 6 dB) and is stronger on the advancing
  side, where the Doppler factor 1 / (1 - M_r) is larger (peak to peak 84 against 61 Pa, a ratio
  of 1.38; bound 1.15); 30 deg below the plane the loading noise takes over (measured 115 against
  107-108 dB), as it does in the full case (perf/README.md).

The first argument is the rotorwake binary.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
BINARY = None
OVERRIDES = ["discretisation.chordwise_panels=4", "discretisation.spanwise_panels=8",
             "discretisation.azimuth_step=5", "schedule.revolutions=4",
             "schedule.periodicity_tolerance=0.01", "outputs.plots=false"]


def data_rows(path):
    """Rows of numbers of a CSV file whose header may follow '#' comment lines."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return [[float(x) for x in row] for row in csv.reader(lines[1:])]


class Uh1hForwardReduced(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not BINARY:
            raise unittest.SkipTest("no rotorwake binary given")
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "run")
        cmd = [BINARY, "run", os.path.join(ROOT, "cases", "uh1h_forward.yaml"), "--backend", "cpu",
               "--out", cls.out]
        for o in OVERRIDES:
            cmd += ["--set", o]
        cls.proc = subprocess.run(cmd, capture_output=True, text=True)
        with open(os.path.join(cls.out, "summary.json")) as f:
            cls.summary = json.load(f)
        cls.groups = {g["group"]: g for g in cls.summary["results"]["noise"]}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_completes_and_stops_periodic(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr[-2000:])
        s = self.summary
        self.assertEqual(s["status"], "completed")
        self.assertTrue(s["periodic"])
        per_rev = s["steps_per_revolution"]
        self.assertLess(s["steps"], s["steps_planned"])
        self.assertEqual(s["steps"] % per_rev, 0)
        rotor = data_rows(os.path.join(self.out, "rotor.csv"))
        self.assertEqual(len(rotor), s["steps"])
        ct = [sum(r[5] for r in rotor[k:k + per_rev]) / per_rev
              for k in range(0, len(rotor), per_rev)]
        self.assertLessEqual(abs(ct[-1] - ct[-2]), 0.01 * abs(ct[-1]))
        self.assertAlmostEqual(ct[-1], s["results"]["CT"], delta=1e-12)

    def test_every_microphone_has_levels_and_a_history(self):
        self.assertEqual(sorted(self.groups), sorted(
            ["mic4_advancing_in_plane", "mic5_retreating_in_plane",
             "mic4_advancing_30deg_below", "mic5_retreating_30deg_below"]))
        for name in self.groups:
            d = os.path.join(self.out, "noise", name)
            levels = data_rows(os.path.join(d, "levels.csv"))
            self.assertEqual(len(levels), 1, name)
            history = data_rows(os.path.join(d, "histories", "obs0000.csv"))
            self.assertGreater(len(history), 100, name)
            self.assertTrue(all(math.isfinite(x) for row in history for x in row), name)
            p = [row[3] for row in history]  # total pressure, Pa
            self.assertAlmostEqual(max(p) - min(p), self.groups[name]["max_peak_to_peak_pa"],
                                   delta=1e-6 * self.groups[name]["max_peak_to_peak_pa"])

    def test_thickness_pulse_dominates_in_plane_and_is_stronger_advancing(self):
        adv, ret = self.groups["mic4_advancing_in_plane"], self.groups["mic5_retreating_in_plane"]
        for g in (adv, ret):
            self.assertGreater(g["max_thickness_oaspl_db"] - g["max_loading_oaspl_db"], 6.0)
        self.assertGreater(adv["max_peak_to_peak_pa"], 1.15 * ret["max_peak_to_peak_pa"])

    def test_loading_noise_takes_over_below_the_plane(self):
        for name in ("mic4_advancing_30deg_below", "mic5_retreating_30deg_below"):
            g = self.groups[name]
            self.assertGreater(g["max_loading_oaspl_db"], g["max_thickness_oaspl_db"], name)


if __name__ == "__main__":
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        BINARY = sys.argv.pop(1)
    unittest.main(verbosity=2)
