#!/usr/bin/env python3
"""Fan plot from the CSV written by rw_beam_fan: rotating natural frequencies (in per-rev of the
nominal speed) against rotor speed, with the 1P ... nP excitation lines.

    /usr/bin/python3 scripts/plot_fan.py bo105_fan.csv bo105_fan.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    rows = list(csv.DictReader(open(argv[1], newline="")))
    if not rows:
        print(f"{argv[1]}: no data rows")
        return 1
    # Follow each family across speeds: the n-th flap (lag, torsion, axial) mode at every speed,
    # modes being sorted by frequency within a speed.
    modes, seen = {}, {}
    for r in rows:
        key = (r["rpm_fraction"], r["kind"])
        seen[key] = seen.get(key, 0) + 1
        modes.setdefault((r["kind"], seen[key]), []).append(r)
    styles = {"flap": ("tab:blue", "o"), "lag": ("tab:red", "s"), "torsion": ("tab:green", "^"),
              "axial": ("tab:gray", "d")}
    fig, ax = plt.subplots(figsize=(7, 6))
    for (kind, _), pts in sorted(modes.items()):
        x = [100 * float(p["rpm_fraction"]) for p in pts]
        y = [float(p["per_rev_nominal"]) for p in pts]
        ax.plot(x, y, color=styles[kind][0], lw=0.8, alpha=0.5)
        for kind, (color, marker) in styles.items():
            xs = [xi for xi, p in zip(x, pts) if p["kind"] == kind]
            ys = [yi for yi, p in zip(y, pts) if p["kind"] == kind]
            if xs:
                ax.plot(xs, ys, linestyle="none", color=color, marker=marker, ms=4)
    xmax = max(100 * float(r["rpm_fraction"]) for r in rows)
    ymax = max(float(r["per_rev_nominal"]) for r in rows)
    for n in range(1, int(ymax / 1.0) + 2):  # nP lines: frequency = n * Omega
        ax.plot([0, xmax], [0, n * xmax / 100], color="k", lw=0.5, ls=":")
        if n * xmax / 100 < 1.05 * ymax:
            ax.text(xmax, n * xmax / 100, f" {n}P", va="center", fontsize=8)
    for kind, (color, marker) in styles.items():
        ax.plot([], [], linestyle="none", color=color, marker=marker, label=kind)
    ax.set_xlim(0, xmax * 1.06)
    ax.set_ylim(0, ymax * 1.05)
    ax.set_xlabel("rotor speed [% of nominal]")
    ax.set_ylabel("frequency [per rev of the nominal speed]")
    ax.set_title("Fan plot")
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=150)
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
