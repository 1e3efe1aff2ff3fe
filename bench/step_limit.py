#!/usr/bin/python3
"""Which particles bound a run's time step: the sound-and-viscosity criterion of SPEC §2,
dt_cv,a = h / (c_a + max_b |h u_ab . r_ab / (r_ab^2 + 0.01 h^2)|), from a checkpoint.

    /usr/bin/python3 bench/step_limit.py RUN --c0 18.26 [--count 15]

Reads RUN/checkpoint.h5 and RUN/case.toml (sph.dx, sph.dx_over_h); prints the fluid
particles with the smallest dt_cv, as a fraction of the acoustic bound h / c0, with the
neighbour that sets it. (numpy only: a brute-force search in x-sorted windows.)
"""
import argparse, tomllib
import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--c0", type=float, required=True, help="the case's reference sound speed, m/s")
ap.add_argument("--count", type=int, default=15)
args = ap.parse_args()
with open(f"{args.run}/case.toml", "rb") as f:
    case = tomllib.load(f)
dx = case["sph"]["dx"]
h = dx / case["sph"].get("dx_over_h", 1.0 / 1.3)
P = h5py.File(f"{args.run}/checkpoint.h5")["particles"]
x, z, u, w, kind, rho = (P[k][:] for k in ("x", "z", "u", "w", "kind", "rho"))
rho0 = case.get("fluid", {}).get("rho0", 1000.0)

fluid = np.where(kind == 0)[0]
fluid = fluid[np.argsort(x[fluid])]
by_x = np.argsort(x)
xs = x[by_x]
mu_max, arg = np.zeros(len(fluid)), np.zeros(len(fluid), dtype=int)
for s in range(0, len(fluid), 400):
    a = fluid[s:s + 400]
    cand = by_x[np.searchsorted(xs, x[a].min() - 2 * h):np.searchsorted(xs, x[a].max() + 2 * h)]
    rx, rz = x[a, None] - x[None, cand], z[a, None] - z[None, cand]
    r2 = rx * rx + rz * rz
    near = (r2 < 4 * h * h) & (r2 > 0)
    mu = np.where(near, np.abs(h * ((u[a, None] - u[None, cand]) * rx + (w[a, None] - w[None, cand]) * rz) / (r2 + 0.01 * h * h)), 0)
    j = mu.argmax(1)
    mu_max[s:s + 400], arg[s:s + 400] = mu[np.arange(len(a)), j], cand[j]
cs = args.c0 * (rho[fluid] / rho0) ** 3
ratio = (h / (cs + mu_max)) / (h / args.c0)
print(f"dx = {dx} m, h = {h:.5f} m, acoustic bound h/c0 = {h / args.c0:.3e} s; "
      f"dt_cv / (h/c0): min {ratio.min():.2f}, median {np.median(ratio):.2f}")
kinds = {0: "fluid", 1: "wall", 2: "lost"}
for i in np.argsort(ratio)[:args.count]:
    a, b = fluid[i], arg[i]
    print(f"  {ratio[i]:.2f}  x = {x[a]:7.3f} z = {z[a]:6.3f} m  u = ({u[a]:5.2f}, {w[a]:5.2f}) m/s  mu = {mu_max[i]:5.2f} m/s  "
          f"by a {kinds.get(int(kind[b]), '?')} particle at r = {np.hypot(x[a] - x[b], z[a] - z[b]) / dx:.2f} dx")
