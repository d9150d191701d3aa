#!/usr/bin/python3
"""Converts the CCBlade blade loads of the ANOPP2 comparison (JLD2 = HDF5) to CSV.

Reads cases/reference/anopp2/ccblade_omegaNN-outputs.jld2 (copied unchanged from the reference
data) and writes
  cases/reference/anopp2/ccblade_omegaNN_loads.csv: the datasets Np and Tp (N/m, root to tip,
    30 stations) and the rotor speed omega (rad/s) in a comment line;
  cases/reference/anopp2/ccblade_omegaNN_compact_line.csv: the same loads as a compact-line file
    for `rotorwake noise` (radius, element span, cross-section area, loads on the fluid), built
    from the rotor description of the reference data's README: Rtip = 1.1684 m, Rhub = 0.10 m,
    element interfaces halfway between stations, area = 0.064 chord^2, load on the fluid =
    (-Np axial, +Tp along the rotation).
Usage: /usr/bin/python3 scripts/convert_anopp2_loads.py
"""
import pathlib

import h5py

ROOT = pathlib.Path(__file__).resolve().parent.parent / "cases" / "reference" / "anopp2"

# Rotor of the reference README (CROTOR design, C. J. Miller, NASA GRC).
RTIP, RHUB, AREA_OVER_CHORD2 = 1.1684, 0.10, 0.064
R_OVER_RTIP = [
    0.092904, 0.11751, 0.15631, 0.20097, 0.24792, 0.29563, 0.34336, 0.39068, 0.43727, 0.48291,
    0.52741, 0.57060, 0.61234, 0.65249, 0.69092, 0.72752, 0.76218, 0.79479, 0.82527, 0.85352,
    0.87947, 0.90303, 0.92415, 0.94275, 0.95880, 0.97224, 0.98304, 0.99117, 0.99660, 0.99932]
C_OVER_RTIP = [
    0.35044, 0.28260, 0.22105, 0.17787, 0.14760, 0.12567, 0.10927, 0.096661, 0.086742, 0.078783,
    0.072287, 0.066906, 0.062387, 0.058541, 0.055217, 0.052290, 0.049645, 0.047176, 0.044772,
    0.042326, 0.039732, 0.036898, 0.033752, 0.030255, 0.026401, 0.022217, 0.017765, 0.013147,
    0.0085683, 0.0047397]


def write_compact_line(dst, source_name, omega, np_, tp):
    radii = [f * RTIP for f in R_OVER_RTIP]
    with open(dst, "w") as out:
        out.write(f"# compact-line loads from {source_name}; omega = {omega!r} rad/s, 2 blades\n")
        out.write("radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,"
                  "f_tangential_N_per_m\n")
        for i, r in enumerate(radii):
            lo = RHUB if i == 0 else 0.5 * (radii[i - 1] + r)
            hi = RTIP if i + 1 == len(radii) else 0.5 * (r + radii[i + 1])
            chord = C_OVER_RTIP[i] * RTIP
            out.write(f"{r!r},{hi - lo!r},{AREA_OVER_CHORD2 * chord * chord!r},"
                      f"{-float(np_[i])!r},0.0,{float(tp[i])!r}\n")


def main():
    for src in sorted(ROOT.glob("ccblade_omega*-outputs.jld2")):
        with h5py.File(src, "r") as f:
            np_ = f["Np"][()]
            tp = f["Tp"][()]
            omega = float(f["omega"][()])
        dst = ROOT / src.name.replace("-outputs.jld2", "_loads.csv")
        with open(dst, "w") as out:
            out.write(f"# converted from {src.name}; omega = {omega!r} rad/s\n")
            out.write("Np_N_per_m,Tp_N_per_m\n")
            for a, b in zip(np_, tp):
                out.write(f"{a!r},{b!r}\n")
        print("wrote", dst.name)
        dst = ROOT / src.name.replace("-outputs.jld2", "_compact_line.csv")
        write_compact_line(dst, src.name, omega, np_, tp)
        print("wrote", dst.name)


if __name__ == "__main__":
    main()
