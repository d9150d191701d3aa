#!/usr/bin/env python3
"""Independent check of the Bathe-Bolourchi curved cantilever (not run in CI, about 30 s):
shooting solution of the continuum geometrically exact (Reissner) rod equations for the stated
properties, to compare with the beam element's mesh-converged tip displacement.

    /usr/bin/python3 tests/beam/bathe_bolourchi_shooting.py

Statically determinate cantilever with a dead tip load P: the internal force is P everywhere and
the moment about the section at s is (x(L) - x(s)) x P. Integrating x' = T (e1 + gamma),
T' = T (k + kappa)~ with gamma, kappa from the section compliance (RK4, Lie-group updates of T)
needs the unknown tip position x(L), found by fixed-point iteration.
Result (4000 steps): tip displacement (-23.56024, 13.60452, 53.47486) in.
"""
import numpy as np

R = 100.0
L = R * np.pi / 4
E = 1e7
G = E / 2
EA, GA, GJ, EI = E, G, G / 6, E / 12  # 1 x 1 in section, J = I2 + I3, no shear correction
P = np.array([0.0, 0.0, 600.0])
k0 = np.array([0.0, 0.0, -1.0 / R])  # arc curving towards -y


def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def expm(w):
    th = np.linalg.norm(w)
    if th < 1e-14:
        return np.eye(3) + skew(w)
    K = skew(w / th)
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


def integrate(x_tip, n):
    h = L / n
    x, T = np.zeros(3), np.eye(3)

    def rhs(x, T):
        fb, mb = T.T @ P, T.T @ np.cross(x_tip - x, P)
        gamma = np.array([fb[0] / EA, fb[1] / GA, fb[2] / GA])
        kappa = np.array([mb[0] / GJ, mb[1] / EI, mb[2] / EI])
        return T @ (np.array([1.0, 0, 0]) + gamma), k0 + kappa

    for _ in range(n):
        d1, K1 = rhs(x, T)
        d2, K2 = rhs(x + d1 * h / 2, T @ expm(K1 * h / 2))
        d3, K3 = rhs(x + d2 * h / 2, T @ expm(K2 * h / 2))
        d4, K4 = rhs(x + d3 * h, T @ expm(K3 * h))
        x = x + h * (d1 + 2 * d2 + 2 * d3 + d4) / 6
        T = T @ expm(h * (K1 + 2 * K2 + 2 * K3 + K4) / 6)
    return x


def main():
    x0 = np.array([R * np.sin(np.pi / 4), -R * (1 - np.cos(np.pi / 4)), 0.0])
    x_tip = x0.copy()
    for _ in range(80):
        x_new = integrate(x_tip, 4000)
        if np.linalg.norm(x_new - x_tip) < 1e-8:
            break
        x_tip = 0.5 * (x_tip + x_new)
    print("tip displacement [in]:", x_new - x0, " fixed-point change", np.linalg.norm(x_new - x_tip))


if __name__ == "__main__":
    main()
