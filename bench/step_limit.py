#!/usr/bin/python3
"""Which particles bound a run's time step: the sound-and-viscosity criterion of SPEC §2,
dt_cv,a = h / (c_a + max_b |h u_ab . r_ab / (r_ab^2 + 0.01 h^2)|), c_a = c0 (rho_a/rho0)^3.

    /usr/bin/python3 bench/step_limit.py RUN --c0 18.26 [--count 15]
    /usr/bin/python3 bench/step_limit.py RUN --c0 18.26 --series --split-x 8.2

Reads RUN/case.toml (sph.dx, sph.dx_over_h) and RUN/checkpoint.h5: prints the fluid
particles with the smallest dt_cv, as a fraction of the acoustic bound h / c0, with the
neighbour that sets it. --series reads every particle snapshot of RUN/particles.pvd instead:
per snapshot the smallest dt_cv and where, and the smallest among the particles at
x < --split-x; at the end the steps the run would save if the particles beyond split-x did
not bound it (the mean of 1/dt over the snapshots, both ways). (numpy only: a brute-force
search in x-sorted windows.)
"""
import argparse, tomllib
import xml.etree.ElementTree as ET
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--c0", type=float, required=True, help="the case's reference sound speed, m/s")
ap.add_argument("--count", type=int, default=15)
ap.add_argument("--series", action="store_true", help="every snapshot of RUN/particles.pvd, not the checkpoint")
ap.add_argument("--split-x", type=float, default=None, help="--series: also the bound without the particles beyond this x, m")
args = ap.parse_args()
with open(f"{args.run}/case.toml", "rb") as f:
    case = tomllib.load(f)
dx = case["sph"]["dx"]
h = dx / case["sph"].get("dx_over_h", 1.0 / 1.3)
rho0 = case.get("fluid", {}).get("rho0", 1000.0)


def bound(x, z, u, w, kind, rho):
    """dt_cv / (h/c0) of every fluid particle (in x order), its max |mu| and the neighbour setting it."""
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
    return fluid, (h / (cs + mu_max)) / (h / args.c0), mu_max, arg


if not args.series:
    import h5py
    P = h5py.File(f"{args.run}/checkpoint.h5")["particles"]
    x, z, u, w, kind, rho = (P[k][:] for k in ("x", "z", "u", "w", "kind", "rho"))
    fluid, ratio, mu_max, arg = bound(x, z, u, w, kind, rho)
    print(f"dx = {dx} m, h = {h:.5f} m, acoustic bound h/c0 = {h / args.c0:.3e} s; "
          f"dt_cv / (h/c0): min {ratio.min():.2f}, median {np.median(ratio):.2f}")
    kinds = {0: "fluid", 1: "wall", 2: "lost"}
    for i in np.argsort(ratio)[:args.count]:
        a, b = fluid[i], arg[i]
        print(f"  {ratio[i]:.2f}  x = {x[a]:7.3f} z = {z[a]:6.3f} m  u = ({u[a]:5.2f}, {w[a]:5.2f}) m/s  mu = {mu_max[i]:5.2f} m/s  "
              f"by a {kinds.get(int(kind[b]), '?')} particle at r = {np.hypot(x[a] - x[b], z[a] - z[b]) / dx:.2f} dx")
else:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    split = args.split_x if args.split_x is not None else np.inf
    all_min, inside_min = [], []
    print(f"dx = {dx} m, h = {h:.5f} m; dt_cv / (h/c0) per snapshot: the smallest (where, rho, |mu|), and at x < {split} m")
    for ds in ET.parse(f"{args.run}/particles.pvd").getroot().iter("DataSet"):
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(f"{args.run}/{ds.get('file')}")
        r.Update()
        o = r.GetOutput()
        X = vtk_to_numpy(o.GetPoints().GetData())
        d = o.GetPointData()
        V = vtk_to_numpy(d.GetArray("velocity"))
        rho = vtk_to_numpy(d.GetArray("density")).astype(float)
        kind = vtk_to_numpy(d.GetArray("type")).astype(int)
        x, z = X[:, 0].astype(float), X[:, 1].astype(float)
        fluid, ratio, mu_max, _ = bound(x, z, V[:, 0].astype(float), V[:, 1].astype(float), kind, rho)
        i = ratio.argmin()
        inside = x[fluid] < split
        all_min.append(ratio[i])
        inside_min.append(ratio[inside].min())
        print(f"  t = {float(ds.get('timestep')):7.3f} s  {ratio[i]:.3f} at x = {x[fluid[i]]:6.3f} z = {z[fluid[i]]:6.3f} m "
              f"(rho {rho[fluid[i]]:6.1f}, |mu| {mu_max[i]:4.1f} m/s)   x < split: {inside_min[-1]:.3f}")
    a, b = np.mean(1 / np.array(all_min)), np.mean(1 / np.array(inside_min))
    print(f"mean step / (h/c0): {1 / a:.3f}; without the particles beyond x = {split} m: {1 / b:.3f} "
          f"({100 * (1 - b / a):.1f} % fewer steps)")
