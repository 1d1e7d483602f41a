#!/usr/bin/env python3
"""Vectorised NumPy implementation of the same 2-UPR-PRU VSI map as `pkm vsi-map` (seed 000,
eqs. 1-4, 10, 12 (force along y through A3), 15, 21, 28), used as the speed baseline of
bench/compare_numpy.sh. Writes the same CSV (beta_deg,gamma_deg,vsi,status).

usage: numpy_vsi_map.py Z BETA_FROM:TO:N GAMMA_FROM:TO:N Fx,Fy,Fz,Mx,My,Mz OUT.csv
"""
import sys
import time

import numpy as np

l1, l2, l3, l = 135.0, 400.0, 172.5, 550.0
d, E, G = 100.0, 210000.0, 80000.0
A = np.pi * d**2 / 4
I = np.pi * d**4 / 64
J = np.pi * d**4 / 32


def rng(text):
    a, b, n = text.split(":")
    return np.linspace(float(a), float(b), int(n))


def line(f, p):
    """unit force along f through p: (N,6)"""
    f = f / np.linalg.norm(f, axis=1, keepdims=True)
    return np.concatenate([f, np.cross(p, f)], axis=1)


def vsi_chunk(beta, gamma, z, W):
    n = beta.size
    cb, sb, cg, sg = np.cos(beta), np.sin(beta), np.cos(gamma), np.sin(gamma)
    o = np.stack([z * sb / cb, np.zeros(n), np.full(n, z)], axis=1)
    u = np.stack([cb, np.zeros(n), -sb], axis=1)
    v = np.stack([sb * sg, cg, cb * sg], axis=1)
    nn = np.stack([sb, np.zeros(n), cb], axis=1)
    h = z + l3 * sb
    ok = l * l - h * h > 0
    q3 = np.sqrt(np.where(ok, l * l - h * h, 1.0)) + l3 * cb - z * sb / cb
    K = np.zeros((n, 6, 6))
    couple = np.concatenate([np.zeros((n, 3)), nn], axis=1)
    for sign in (1.0, -1.0):
        Ai = o + sign * l1 * v
        Bi = np.zeros((n, 3))
        Bi[:, 1] = sign * l2
        c = Ai - Bi
        q = np.linalg.norm(c, axis=1)
        Jw = np.stack([line(c, Bi), line(u, Bi), couple], axis=2)  # (n,6,3) eq. 4
        z1 = c / q[:, None]
        x1 = np.cross(u, z1)
        nx, nz = np.einsum("ij,ij->i", nn, x1), np.einsum("ij,ij->i", nn, z1)
        C = np.zeros((n, 3, 3))  # eq. 10
        C[:, 0, 0] = q / (E * A)
        C[:, 1, 1] = q / (G * A) + q**3 / (3 * E * I)
        C[:, 1, 2] = C[:, 2, 1] = nx * q**2 / (2 * E * I)
        C[:, 2, 2] = nx**2 * q / (E * I) + nz**2 * q / (G * J)
        K += Jw @ np.linalg.inv(C) @ Jw.transpose(0, 2, 1)
    A3 = o - l3 * u
    B3 = np.zeros((n, 3))
    B3[:, 0] = -q3
    c3 = A3 - B3
    ey = np.tile([0.0, 1.0, 0.0], (n, 1))
    Jw = np.stack([line(c3, B3), line(ey, A3), couple], axis=2)  # eq. 12, corrected
    z3 = c3 / l
    y3 = np.cross(z3, ey)
    ny, nz = np.einsum("ij,ij->i", nn, y3), np.einsum("ij,ij->i", nn, z3)
    C = np.zeros((n, 3, 3))  # eq. 15
    C[:, 0, 0] = l / (E * A)
    C[:, 1, 1] = l / (G * A) + l**3 / (3 * E * I)
    C[:, 1, 2] = C[:, 2, 1] = ny * l**2 / (2 * E * I)
    C[:, 2, 2] = ny**2 * l / (E * I) + nz**2 * l / (G * J)
    K += Jw @ np.linalg.inv(C) @ Jw.transpose(0, 2, 1)
    W_O = np.tile(W, (n, 1))
    W_O[:, 3:] += np.cross(o, W_O[:, :3])  # moment about O
    x = np.linalg.solve(K, W_O[:, :, None])[:, :, 0]
    return np.where(ok, 1.0 / np.einsum("ij,ij->i", W_O, x), np.nan), ok


def main():
    z = float(sys.argv[1])
    betas, gammas = rng(sys.argv[2]), rng(sys.argv[3])
    W = np.array([float(x) for x in sys.argv[4].split(",")])
    t0 = time.perf_counter()
    Bg, Gg = np.meshgrid(betas, gammas, indexing="ij")
    Bf, Gf = Bg.ravel(), Gg.ravel()
    kappa = np.empty(Bf.size)
    ok = np.empty(Bf.size, dtype=bool)
    chunk = 200_000
    for s in range(0, Bf.size, chunk):
        kappa[s:s + chunk], ok[s:s + chunk] = vsi_chunk(np.radians(Bf[s:s + chunk]), np.radians(Gf[s:s + chunk]), z, W)
    t1 = time.perf_counter()
    with open(sys.argv[5], "w") as f:
        f.write("beta_deg,gamma_deg,vsi,status\n")
        if ok.all():
            np.savetxt(f, np.column_stack([Bf, Gf, kappa]), fmt="%.10g,%.10g,%.10g,ok")
        else:
            for b, g, k, o in zip(Bf, Gf, kappa, ok):
                f.write(f"{b:.10g},{g:.10g},{k:.10g},ok\n" if o else f"{b:.10g},{g:.10g},,unreachable\n")
    t2 = time.perf_counter()
    print(f"numpy: {Bf.size} poses, compute {t1 - t0:.3f} s, csv {t2 - t1:.3f} s, total {t2 - t0:.3f} s")


if __name__ == "__main__":
    main()
