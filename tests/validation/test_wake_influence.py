#!/usr/bin/python3
"""scripts/wake_influence.py on a synthetic run folder with a known answer.

A flat blade (chord along -y, span along x from 0.5 to 2 m, R = 2 m) and two straight vortex
lines parallel to its span, each made of particles 1 cm apart with 2 cm cores, 100 m long, in
the blade's plane: a trailing line from the root node (Gamma 3 m^2/s, 0.5 m behind the 3/4-chord
point of the strip at r/R 0.906) and a shed line from the tip node (Gamma -2 m^2/s, 0.8 m ahead).
An infinite line induces w = Gamma / (2 pi d) across it; the finite length and the particles'
discreteness change that by less than 1e-4 here (the ends: (d / 50 m)^2 / 2 = 1.3e-4 at most at
0.8 m, the spacing is half a core). Tolerance 5e-4 of each line's velocity, for both kernels.
Each line must land in its own band, blade-and-kind and age column, and nothing elsewhere.
Exit status 77 (CTest SKIP_RETURN_CODE) without numpy.
"""
import csv
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

try:
    import numpy as np
except ImportError:
    print("numpy missing (Debian: python3-numpy): skipped")
    sys.exit(77)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
OMEGA, RADIUS = 100.0, 2.0


def write_vtp(path, points, point_arrays, polys=None):
    """Raw-appended VTK PolyData as the program writes it (UInt64 headers, Float64 / Int64)."""
    arrays = [(n, "Float64", c, np.asarray(v, np.float64)) for n, c, v in point_arrays]
    sections = [("PointData", arrays), ("Points", [("Points", "Float64", 3,
                                                    np.asarray(points, np.float64))])]
    if polys is not None:
        conn = np.asarray(polys, np.int64).ravel()
        offs = np.arange(4, len(conn) + 1, 4, dtype=np.int64)
        sections.append(("Polys", [("connectivity", "Int64", 1, conn),
                                   ("offsets", "Int64", 1, offs)]))
    head, blobs, offset = [], [], 0
    for tag, items in sections:
        head.append("<%s>" % tag)
        for name, kind, nc, values in items:
            head.append('<DataArray type="%s" Name="%s" NumberOfComponents="%d" '
                        'format="appended" offset="%d"/>' % (kind, name, nc, offset))
            raw = values.tobytes()
            blobs.append(struct.pack("<Q", len(raw)) + raw)
            offset += 8 + len(raw)
        head.append("</%s>" % tag)
    with open(path, "wb") as f:
        f.write(('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
                 'byte_order="LittleEndian" header_type="UInt64">\n<PolyData>\n<Piece>\n' +
                 "\n".join(head) + '\n</Piece>\n</PolyData>\n<AppendedData encoding="raw">\n _')
                .encode())
        for b in blobs:
            f.write(b)
        f.write(b"\n</AppendedData>\n</VTKFile>\n")


def blade(nc=2, ns=4):
    x = np.linspace(0.5, 2.0, ns + 1)
    pts = [(x[j], -0.1 * i / nc, 0.0) for j in range(ns + 1) for i in range(nc + 1)]
    row = nc + 1
    quads = [(j * row + i, j * row + i + 1, j * row + i + 1 + row, j * row + i + row)
             for j in range(ns) for i in range(nc)]
    return pts, quads


def vortex_line(y, gamma, tag, age_s, spacing=0.01, core=0.02, half_length=50.0):
    x = np.arange(-half_length, half_length + 0.5 * spacing, spacing)
    pts = np.column_stack([x, np.full_like(x, y), np.zeros_like(x)])
    alpha = np.zeros_like(pts)
    alpha[:, 0] = gamma * spacing
    return pts, alpha, np.full(len(x), core), np.full(len(x), age_s), np.full(len(x), tag)


def make_run(d, kernel):
    os.makedirs(os.path.join(d, "vtk"))
    with open(os.path.join(d, "case.resolved.yaml"), "w") as f:
        f.write("rotor:\n  radius: %g  # m\noperating:\n  omega: %g  # rad/s\n"
                "wake:\n  kernel: %s  # one of winckelmans_leonard, gaussian\n" %
                (RADIUS, OMEGA, kernel))
    pts, quads = blade()
    write_vtp(os.path.join(d, "vtk", "blades_000007.vtp"), pts,
              [("doublet_strength", 1, np.zeros(len(quads)))], quads)
    rev = 2.0 * math.pi / OMEGA
    root = vortex_line(-0.075 - 0.5, 3.0, 0 * 2**20 + 0 * 2**16 + 0, 0.1 * rev)
    tip = vortex_line(-0.075 + 0.8, -2.0, 0 * 2**20 + 1 * 2**16 + 4, 1.5 * rev)
    cat = [np.concatenate([a, b]) for a, b in zip(root, tip)]
    write_vtp(os.path.join(d, "vtk", "wake_000007.vtp"), cat[0],
              [("vorticity", 3, cat[1]), ("core_size", 1, cat[2]), ("age_s", 1, cat[3]),
               ("source_tag", 1, cat[4].astype(np.float64))])


def run(*args):
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "wake_influence.py")] +
                          list(args), capture_output=True, text=True)


def read_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: float(v) for k, v in rows[0].items()}


class WakeInfluence(unittest.TestCase):
    def check(self, kernel):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, kernel)
            p = run(d, "--no-plots")
            self.assertEqual(p.returncode, 0, p.stderr)
            r = read_row(os.path.join(d, "wake_influence.csv"))
            self.assertEqual(r["step"], 7)
            self.assertAlmostEqual(r["r_over_R"], 0.90625, places=9)
            self.assertAlmostEqual(r["azimuth_deg"], 0.0, places=9)
            # Line along +x at y_p = y - d: w_z = +Gamma / (2 pi d) behind, - ahead.
            w_root = 3.0 / (2.0 * math.pi * 0.5)
            w_tip = 2.0 / (2.0 * math.pi * 0.8)
            for key, want in (("w_n_root", w_root), ("w_n_tip", w_tip),
                              ("w_n_blade0_trailing", w_root), ("w_n_blade0_shed", w_tip),
                              ("w_n_age_0_0.25", w_root), ("w_n_age_1_2", w_tip),
                              ("w_n_total", w_root + w_tip)):
                self.assertLess(abs(r[key] - want), 5e-4 * abs(want), "%s %s" % (kernel, key))
            for key in ("w_n_inboard", "w_n_outboard", "w_n_age_0.5_1", "w_n_blade1_trailing"):
                self.assertEqual(r.get(key, 0.0), 0.0, key)

    def test_winckelmans_leonard(self):
        self.check("winckelmans_leonard")

    def test_gaussian(self):
        self.check("gaussian")

    def test_run_without_snapshots_names_the_setting(self):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, "gaussian")
            for f in os.listdir(os.path.join(d, "vtk")):
                os.remove(os.path.join(d, "vtk", f))
            os.rmdir(os.path.join(d, "vtk"))
            p = run(d)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("outputs.vtk_every_steps", p.stderr)

    def test_truncated_snapshot_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, "winckelmans_leonard")
            path = os.path.join(d, "vtk", "wake_000007.vtp")
            data = open(path, "rb").read()
            open(path, "wb").write(data[: len(data) // 2])
            p = run(d, "--no-plots")
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("wake_000007.vtp", p.stderr)


if __name__ == "__main__":
    unittest.main()
