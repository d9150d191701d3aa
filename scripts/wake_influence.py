#!/usr/bin/python3
"""Which part of the particle wake makes a blade section's inflow: a breakdown from a run's VTK.

Usage: /usr/bin/python3 scripts/wake_influence.py RUN_DIR [--blade 0] [--radius 0.87]
           [--steps FIRST:LAST] [--out DIR] [--no-plots]

Reads the snapshots RUN_DIR/vtk/blades_NNNNNN.vtp and wake_NNNNNN.vtp that `rotorwake run` writes
with outputs.vtk_every_steps > 0, and the kernel from RUN_DIR/case.resolved.yaml. For each
snapshot it sums the particles' velocity at the 3/4-chord point of the blade's strip nearest to
--radius (r/R), where thin-airfoil theory takes a section's angle of attack, along the strip's
upward normal, and splits the sum by where each particle was shed:
  - by spanwise band of the trailing or shed line that released it (r/R of that blade node
    line now: root < 0.3 <= inboard < 0.7 <= outboard < 0.9 <= tip),
  - by shedding blade, trailing and shed vorticity apart,
  - by age in revolutions (0-0.25, 0.25-0.5, 0.5-1, 1-2, 2-3, older).
Writes into --out (default RUN_DIR): wake_influence.csv (one row per snapshot: step, azimuth of
the blade, r/R of the strip, total w_n and every part, m/s; upwash positive) and, unless
--no-plots, wake_influence.png (w_n against azimuth by spanwise band and by age).
The blades' own vorticity and the near-wake strip are not particles and are not in the sum.

Velocity of particle p at x (Winckelmans & Leonard 1993, as in common/vortex_kernels.hpp):
  u = -(1/4pi) f(|r|^2, sigma_p) r x alpha_p,  r = x - x_p,
  WL:       f = (|r|^2 + 5/2 s^2) / (|r|^2 + s^2)^(5/2),  s = sigma_p
  Gaussian: f = [erf(rho/sqrt2) - sqrt(2/pi) rho exp(-rho^2/2)] / |r|^3,  rho = |r| / sigma_p
Source tags are blade * 2^20 + kind * 2^16 + spanwise node (kind 0 trailing, 1 shed).
"""
import argparse
import math
import os
import re
import sys

import numpy as np

BANDS = [("root", 0.0, 0.3), ("inboard", 0.3, 0.7), ("outboard", 0.7, 0.9), ("tip", 0.9, 9.0)]
AGES = [(0.0, 0.25), (0.25, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, math.inf)]


def fail(msg):
    sys.exit("wake_influence: " + msg)


def read_vtp(path):
    """Every appended DataArray of a raw-appended VTK PolyData file, by name."""
    try:
        data = open(path, "rb").read()
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    i = data.find(b"<AppendedData")
    j = data.find(b"_", i) + 1
    if i < 0 or j <= 0:
        fail("%s: not a raw-appended VTK file (no <AppendedData ... _)" % path)
    head = data[:i].decode("ascii", "replace")
    types = {"Float64": np.float64, "Float32": np.float32, "Int64": np.int64}
    out = {}
    pattern = (r'<DataArray type="(\w+)" Name="([^"]+)" NumberOfComponents="(\d+)" '
               r'format="appended" offset="(\d+)"')
    for m in re.finditer(pattern, head):
        kind, name, nc, off = m.group(1), m.group(2), int(m.group(3)), int(m.group(4))
        if kind not in types:
            fail("%s: array %s has type %s, expected one of %s" % (path, name, kind, list(types)))
        dt = np.dtype(types[kind])
        nbytes = int(np.frombuffer(data, np.uint64, 1, j + off)[0])
        if j + off + 8 + nbytes > len(data):
            fail("%s: array %s runs past the end of the file (truncated?)" % (path, name))
        a = np.frombuffer(data, dt, nbytes // dt.itemsize, j + off + 8)
        out[name] = a.reshape(-1, nc) if nc > 1 else a
    return out


def blade_grid(blades, path):
    """Points of each blade as [blade][span node][chord node] and the counts, from the quads."""
    conn, pts = blades.get("connectivity"), blades.get("Points")
    if conn is None or pts is None or len(conn) < 4:
        fail("%s: no panels" % path)
    row = int(conn[3] - conn[0])  # quad (a, a+1, a+1+row, a+row): row = chordwise nodes
    nc = row - 1
    quads = len(conn) // 4
    # Blades follow each other; the first quad of blade b starts at b * nodes_per_blade.
    starts = conn[0::4][::nc]
    ns_total = len(starts)
    jumps = np.nonzero(np.diff(starts) != row)[0]
    ns = int(jumps[0]) + 1 if len(jumps) else ns_total
    nb = quads // (nc * ns)
    per = (nc + 1) * (ns + 1)
    if nc < 1 or nb * per != len(pts):
        fail("%s: %d points are not %d blades of (%d + 1) x (%d + 1) nodes" %
             (path, len(pts), nb, nc, ns))
    return pts.reshape(nb, ns + 1, nc + 1, 3), nc, ns


def kernel_of(run_dir):
    path = os.path.join(run_dir, "case.resolved.yaml")
    try:
        text = open(path).read()
    except OSError:
        fail("%s missing: the run's resolved case names the particle kernel" % path)
    m = re.search(r"^\s*kernel:\s*(\w+)", text, re.M)
    if not m or m.group(1) not in ("winckelmans_leonard", "gaussian"):
        fail("%s: no wake.kernel winckelmans_leonard or gaussian" % path)
    om = re.search(r"^\s*omega:\s*([0-9.eE+-]+)", text, re.M)
    radius = re.search(r"^\s*radius:\s*([0-9.eE+-]+)", text, re.M)
    if not om or not radius:
        fail("%s: operating.omega or rotor.radius missing" % path)
    return m.group(1), float(om.group(1)), float(radius.group(1))


def velocity_factor(kernel, r2, sigma):
    if kernel == "winckelmans_leonard":
        d = r2 + sigma * sigma
        return (d + 1.5 * sigma * sigma) / d ** 2.5
    rho = np.sqrt(r2) / sigma
    erf = np.vectorize(math.erf)(rho / math.sqrt(2.0))
    small = rho < 1e-3  # series: f -> sqrt(2/pi) / (3 sigma^3)
    r3 = np.where(small, 1.0, r2 ** 1.5)
    f = (erf - math.sqrt(2.0 / math.pi) * rho * np.exp(-0.5 * rho * rho)) / r3
    return np.where(small, math.sqrt(2.0 / math.pi) / (3.0 * sigma ** 3), f)


def section(grid, radius_m, r_over_r):
    """3/4-chord point, upward unit normal, strip index, its r/R and the node lines' r/R."""
    rad = np.linalg.norm(grid[:, 0, :2], axis=1)
    mid = 0.5 * (rad[1:] + rad[:-1])
    j = int(np.argmin(np.abs(mid - r_over_r * radius_m)))
    le = 0.5 * (grid[j, 0] + grid[j + 1, 0])
    te = 0.5 * (grid[j, -1] + grid[j + 1, -1])
    x = le + 0.75 * (te - le)
    k = grid.shape[1] // 2
    n = np.cross(te - le, grid[j + 1, k] - grid[j, k])
    n /= np.linalg.norm(n)
    if n[2] < 0.0:
        n = -n
    return x, n, j, mid[j] / radius_m, rad / radius_m, math.degrees(math.atan2(le[1], le[0])) % 360


def breakdown(blades_path, wake_path, blade, r_over_r, kernel, omega, radius_m):
    grid, nc, ns = blade_grid(read_vtp(blades_path), blades_path)
    if not 0 <= blade < grid.shape[0]:
        fail("--blade %d: the run has blades 0 to %d" % (blade, grid.shape[0] - 1))
    x, n, _, r_strip, node_r, psi = section(grid[blade], radius_m, r_over_r)
    w = read_vtp(wake_path)
    for key in ("Points", "vorticity", "core_size", "age_s", "source_tag"):
        if key not in w:
            fail("%s: no %s array" % (wake_path, key))
    r = x[None, :] - w["Points"]
    f = velocity_factor(kernel, (r * r).sum(1), w["core_size"])
    un = -(1.0 / (4.0 * math.pi)) * (f[:, None] * np.cross(r, w["vorticity"])) @ n
    tag = w["source_tag"].astype(np.int64)
    src_blade, kind, node = tag >> 20, (tag >> 16) & 0xF, tag & 0xFFFF
    src_r = node_r[np.clip(node, 0, len(node_r) - 1)]
    age = w["age_s"] * omega / (2.0 * math.pi)
    row = {"azimuth_deg": psi, "r_over_R": r_strip, "particles": len(un), "w_n_total": un.sum()}
    for name, lo, hi in BANDS:
        row["w_n_" + name] = un[(src_r >= lo) & (src_r < hi)].sum()
    for b in range(grid.shape[0]):
        for k, kname in ((0, "trailing"), (1, "shed")):
            row["w_n_blade%d_%s" % (b, kname)] = un[(src_blade == b) & (kind == k)].sum()
    for lo, hi in AGES:
        row["w_n_age_%g_%g" % (lo, hi)] = un[(age >= lo) & (age < hi)].sum()
    return row


def snapshots(run_dir, steps):
    vtk = os.path.join(run_dir, "vtk")
    if not os.path.isdir(vtk):
        fail("%s missing: run the case with outputs.vtk_every_steps > 0" % vtk)
    found = sorted(int(m.group(1)) for m in
                   (re.match(r"wake_(\d+)\.vtp$", f) for f in os.listdir(vtk)) if m)
    if steps:
        lo, hi = steps
        found = [s for s in found if lo <= s <= hi]
    if not found:
        fail("%s: no wake_NNNNNN.vtp snapshots%s" % (vtk, " in --steps" if steps else ""))
    return [(s, os.path.join(vtk, "blades_%06d.vtp" % s), os.path.join(vtk, "wake_%06d.vtp" % s))
            for s in found]


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    psi = np.array([r["azimuth_deg"] for r in rows])
    order = np.argsort(psi)
    fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for ax, keys, title in (
            (axes[0], ["w_n_" + b[0] for b in BANDS], "by the span band that shed it"),
            (axes[1], ["w_n_age_%g_%g" % a for a in AGES], "by age (revolutions)")):
        ax.plot(psi[order], np.array([rows[i]["w_n_total"] for i in order]), "k-", lw=2,
                label="total")
        for k in keys:
            ax.plot(psi[order], np.array([rows[i][k] for i in order]), ".-", lw=1,
                    label=k[4:].replace("age_", "").replace("_", "-"))
        ax.set_ylabel("w_n, m/s (upwash > 0)")
        ax.set_title("particle wake's normal velocity at r/R %.3f, %s" % (rows[0]["r_over_R"],
                                                                        title), fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=4)
    axes[1].set_xlabel("azimuth psi, deg")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--blade", type=int, default=0)
    ap.add_argument("--radius", type=float, default=0.87, help="r/R of the section")
    ap.add_argument("--steps", help="FIRST:LAST snapshot steps (inclusive)")
    ap.add_argument("--out")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args()
    steps = None
    if a.steps:
        try:
            steps = tuple(int(v) for v in a.steps.split(":"))
            assert len(steps) == 2
        except (ValueError, AssertionError):
            fail("--steps %s: expected FIRST:LAST" % a.steps)
    kernel, omega, radius_m = kernel_of(a.run_dir)
    rows = []
    for step, bp, wp in snapshots(a.run_dir, steps):
        row = {"step": step}
        row.update(breakdown(bp, wp, a.blade, a.radius, kernel, omega, radius_m))
        rows.append(row)
    out = a.out or a.run_dir
    os.makedirs(out, exist_ok=True)
    keys = list(rows[0].keys())
    with open(os.path.join(out, "wake_influence.csv"), "w") as f:
        f.write("# particle wake's velocity along the upward normal at the 3/4-chord point of "
                "blade %d's strip nearest r/R %g, m/s; parts by source (see "
                "scripts/wake_influence.py)\n" % (a.blade, a.radius))
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join("%d" % r[k] if k in ("step", "particles") else "%.6g" % r[k]
                             for k in keys) + "\n")
    worst = min(rows, key=lambda r: r["w_n_total"])
    print("%d snapshots; strongest downwash %.2f m/s at psi %.1f deg (step %d): root %.2f, "
          "inboard %.2f, outboard %.2f, tip %.2f" %
          (len(rows), worst["w_n_total"], worst["azimuth_deg"], worst["step"], worst["w_n_root"],
           worst["w_n_inboard"], worst["w_n_outboard"], worst["w_n_tip"]))
    if not a.no_plots:
        try:
            plot(rows, os.path.join(out, "wake_influence.png"))
        except ImportError:
            print("wake_influence: matplotlib missing (Debian: python3-matplotlib): no plot")


if __name__ == "__main__":
    main()
