#!/usr/bin/python3
"""Plots of a rotorwake noise output folder (one observer group).

Usage: /usr/bin/python3 scripts/plot_noise.py DIR

Reads DIR/observers.json, DIR/levels.csv, DIR/histories/obsNNNN.csv (and DIR/spectra.csv) and
writes PNG files into DIR:
  plane:  levels_oaspl.png, levels_lfsl.png, levels_bvispl.png (contour maps over the plane's
          axes with the rotor disc outline);
  line:   line_signals.png (time signals of the array, stacked, as PSU-WOPWOP users plot them);
  points, sphere: histories.png (thickness, loading and total pressure) and spectrum.png.
Thickness and loading are Farassat 1A terms; the quadrupole term is not included.
"""
import csv
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_table(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def history(d, i):
    return read_table(os.path.join(d, "histories", "obs%04d.csv" % i))


def plot_plane(d, layout, levels):
    radius = layout.get("rotor_radius_m", 0.0)
    # Plane coordinates along its two axes; the disc outline is centred on the hub's projection.
    x, y = levels["u"], levels["v"]
    hub_u, hub_v = layout.get("hub_u_m", 0.0), layout.get("hub_v_m", 0.0)
    for key, title in (("oaspl_db", "OASPL"), ("lfsl_db", "LFSL (BPF harmonics 1-10)"),
                       ("bvispl_db", "BVISPL (BPF harmonics 6-40)")):
        z = levels[key]
        fig, ax = plt.subplots(figsize=(6.4, 5.2))
        good = z > -900
        if good.sum() >= 3 and np.ptp(z[good]) > 0:
            cs = ax.tricontourf(x[good], y[good], z[good], levels=20, cmap="viridis")
            fig.colorbar(cs, ax=ax, label=title + ", dB re 20 uPa")
        ax.plot(x, y, "k.", ms=2)
        if radius > 0:
            t = np.linspace(0, 2 * np.pi, 200)
            ax.plot(hub_u + radius * np.cos(t), hub_v + radius * np.sin(t), "w-", lw=1.5,
                    label="rotor disc")
            ax.legend(loc="upper right")
        ax.set_aspect("equal")
        ax.set_xlabel("u (plane axis 1), m")
        ax.set_ylabel("v (plane axis 2), m")
        ax.set_title(title + " (quadrupole not included)")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "levels_%s.png" % key.replace("_db", "")), dpi=120)
        plt.close(fig)


def plot_line(d, n):
    fig, ax = plt.subplots(figsize=(6.4, 1.0 + 0.55 * n))
    signals = [history(d, i) for i in range(n)]
    span = max(np.ptp(s["total_pa"]) for s in signals) or 1.0
    for i, s in enumerate(signals):
        t = (s["t_s"] - s["t_s"][0]) / (s["t_s"][-1] - s["t_s"][0])
        ax.plot(t, i * span + s["total_pa"] - np.mean(s["total_pa"]), "k-", lw=0.8)
        ax.text(1.01, i * span, "mic %d" % (i + 1), va="center", fontsize=7)
    ax.set_xlabel("t / revolution")
    ax.set_ylabel("acoustic pressure (offset %.3g Pa per microphone)" % span)
    ax.set_yticks([])
    ax.set_title("line array, total pressure (thickness + loading)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "line_signals.png"), dpi=120)
    plt.close(fig)


def plot_points(d, n):
    n = min(n, 6)
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 2.2 * n), squeeze=False)
    for i in range(n):
        s = history(d, i)
        ax = axes[i][0]
        t = s["t_s"] - s["t_s"][0]
        ax.plot(t, s["thickness_pa"], label="thickness")
        ax.plot(t, s["loading_pa"], label="loading")
        ax.plot(t, s["total_pa"], "k--", lw=1, label="total")
        ax.set_ylabel("p', Pa")
        ax.set_title("observer %d" % i, fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1][0].set_xlabel("observer time - start, s")
    fig.suptitle("Farassat 1A acoustic pressure (quadrupole not included)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "histories.png"), dpi=120)
    plt.close(fig)
    spec = read_table(os.path.join(d, "spectra.csv"))
    sel = spec["observer"] == 0
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(spec["frequency_hz"][sel], spec["spl_total_db"][sel], "k.-", ms=3)
    ax.set_xscale("log")
    ax.set_ylim(bottom=max(0.0, spec["spl_total_db"][sel].max() - 80.0))
    ax.set_xlabel("frequency, Hz")
    ax.set_ylabel("SPL, dB re 20 uPa")
    ax.set_title("observer 0, total pressure")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "spectrum.png"), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    with open(os.path.join(d, "observers.json")) as f:
        layout = json.load(f)
    levels = read_table(os.path.join(d, "levels.csv"))
    n = len(glob.glob(os.path.join(d, "histories", "obs*.csv")))
    if layout["layout"] == "plane":
        plot_plane(d, layout, levels)
    elif layout["layout"] == "line":
        plot_line(d, n)
    else:
        plot_points(d, n)


if __name__ == "__main__":
    main()
