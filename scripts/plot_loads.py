#!/usr/bin/python3
"""Plots a user looks at first after a rotor run (reads the run's loads.csv):

  spanwise_loading.png  section lift dL/dr versus r/R, mean over the last revolution and all blades
  cn_m2_azimuth.png     Cn M^2 versus azimuth at the station nearest to --station (default 0.87,
                        the HART II station), blade 0, last revolution

Usage: /usr/bin/python3 scripts/plot_loads.py RUN_DIR [--station 0.87] [--out DIR]
Needs Debian's python3-matplotlib and python3-numpy.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_loads(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0:
        raise SystemExit(f"{path}: no rows")
    return np.atleast_1d(data)


def last_revolution(data):
    """Rows of the last 360 deg of azimuth of blade 0 (unwrapped over time)."""
    times = np.unique(data["time_s"])
    b0 = data[data["blade"] == 0]
    # Azimuth is written wrapped to [0, 360): unwrap it along the time axis of blade 0.
    t0 = np.unique(b0["time_s"])
    psi = np.array([b0["azimuth_deg"][b0["time_s"] == t][0] for t in t0])
    psi_unwrapped = np.degrees(np.unwrap(np.radians(psi)))
    keep = t0[psi_unwrapped >= psi_unwrapped[-1] - 360.0 + 1e-9]
    if len(keep) < 2:
        keep = times
    return data[np.isin(data["time_s"], keep)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--station", type=float, default=0.87, help="r/R for the Cn M^2 history")
    ap.add_argument("--out", default=None, help="output folder (default: the run folder)")
    args = ap.parse_args()
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    data = last_revolution(read_loads(os.path.join(args.run_dir, "loads.csv")))

    stations = np.unique(data["r_over_R"])
    lift = [data["dL_dr_N_per_m"][data["r_over_R"] == s].mean() for s in stations]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(stations, lift, "o-")
    ax.set_xlabel("r/R")
    ax.set_ylabel("dL/dr (N/m)")
    ax.set_title("Spanwise loading, mean over the last revolution")
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "spanwise_loading.png"), dpi=150)

    st = stations[np.argmin(np.abs(stations - args.station))]
    sel = (data["r_over_R"] == st) & (data["blade"] == 0)
    order = np.argsort(data["azimuth_deg"][sel])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(data["azimuth_deg"][sel][order], data["Cn_M2"][sel][order], "-")
    ax.set_xlabel("azimuth (deg)")
    ax.set_ylabel("Cn M$^2$")
    ax.set_xlim(0, 360)
    ax.set_title(f"Cn M$^2$ at r/R = {st:.3f}, blade 0, last revolution")
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cn_m2_azimuth.png"), dpi=150)


if __name__ == "__main__":
    main()
