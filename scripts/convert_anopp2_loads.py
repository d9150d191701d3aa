#!/usr/bin/python3
"""Converts the CCBlade blade loads of the ANOPP2 comparison (JLD2 = HDF5) to CSV.

Reads cases/reference/anopp2/ccblade_omegaNN-outputs.jld2 (copied unchanged from the reference
data) and writes cases/reference/anopp2/ccblade_omegaNN_loads.csv with the datasets Np and Tp
(N/m, root to tip, 30 stations) and the rotor speed omega (rad/s) in a comment line.
Usage: /usr/bin/python3 scripts/convert_anopp2_loads.py
"""
import pathlib

import h5py

ROOT = pathlib.Path(__file__).resolve().parent.parent / "cases" / "reference" / "anopp2"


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


if __name__ == "__main__":
    main()
