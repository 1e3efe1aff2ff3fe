#!/usr/bin/python3
# An independent check of the gauge fluxes of `surfsph turbulence` (SPEC §4) against the
# particles' own volume budget.
#
#   /usr/bin/python3 bench/flux_budget.py RUN     (after `surfsph turbulence RUN`)
#
# For each gauge, between the first and the last particle file inside its statistics window
# (t1, t2): the change of the fluid volume shoreward of the section, smoothed as Q is,
#   dV = V(t2) - V(t1),  V = sum_p dx^2 Phi(x_p - x_g),  Phi the integral of the 1-D cubic
#   spline with the run's h,
# equals the volume that flowed through it, the integral of Q over [t1, t2] (the smoothed
# continuity equation: dV/dt = Q, exactly, for particles of fixed volume). The same
# integral of the column estimate (the sum of u dz over the nodes below eta_kernel, dry
# as 0) shows that estimate's bias. Printed as mean fluxes over t2 - t1, m^2/s.
# Why not the trend of V over the window: the particle files are 0.2 s apart, and the
# 12th harmonic of a 2.42 s bore aliases to 0.04 Hz, which looks like a trend.
# Needs Debian's python3-vtk9, python3-h5py and numpy (/usr/bin/python3).
import csv, json, re, sys, tomllib

import h5py
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

if len(sys.argv) != 2:
    sys.exit("usage: flux_budget.py RUN")
run = sys.argv[1]
sph = tomllib.load(open(run + "/case.toml", "rb"))["sph"]
dx = sph["dx"]
h = dx / sph.get("dx_over_h", 0.77)


def smooth_step(r):
    """Integral of the 1-D cubic spline (support 2h) from -inf to r."""
    q = np.minimum(np.abs(r) / h, 2.0)
    inner = (2 / 3) * (q - 0.5 * q**3 + 0.1875 * q**4)
    outer = (2 / 3) * (0.6875 + (1 - (2 - q) ** 4) / 16)
    half = np.where(q < 1, inner, outer)
    return np.where(r >= 0, 0.5 + half, 0.5 - half)


rows = list(csv.DictReader(open(run + "/turbulence/turbulence.csv")))
if not rows:
    sys.exit(run + "/turbulence/turbulence.csv: no gauges")
pvd = open(run + "/particles.pvd").read()
files = sorted((float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd))
cache = {}


def fluid_x(f):
    if f not in cache:
        rd = vtk.vtkXMLUnstructuredGridReader()
        rd.SetFileName(run + "/" + f)
        rd.Update()
        o = rd.GetOutput()
        x = vtk_to_numpy(o.GetPoints().GetData())[:, 0]
        kind = vtk_to_numpy(o.GetPointData().GetArray("type"))
        cache[f] = x[kind == 0]  # type 0: fluid
    return cache[f]


g5 = h5py.File(run + "/gauges.h5", "r", swmr=True)
t_all = g5["t"][:]
period = json.load(open(run + "/turbulence/turbulence.json"))["period_s"]
print(f"mean volume flux through each gauge, m^2/s ({run}, dx = {dx} m, h = {h:.4g} m)")
print(f"{'gauge':6s} {'x_m':>6s} {'t1-t2_s':>13s} {'budget':>10s} {'Q':>10s} {'column':>10s} {'Q-budget':>9s} {'col-budget':>10s}")
for r in rows:
    name, xg = r["gauge"], float(r["x_m"])
    w0 = float(r["t_start_s"])
    w1 = w0 + int(r["periods"]) * period
    inside = [(t, f) for t, f in files if w0 - 1e-6 <= t <= w1 + 1e-6]
    if len(inside) < 2:
        print(f"{name:6s} no two particle files in {w0:.2f}-{w1:.2f} s")
        continue
    (t1, f1), (t2, f2) = inside[0], inside[-1]
    dV = (smooth_step(fluid_x(f2) - xg).sum() - smooth_step(fluid_x(f1) - xg).sum()) * dx * dx
    grp = g5["gauges/" + name]
    n = len(t_all)
    Q = grp["Q"][:n] if "Q" in grp else None
    u, z, eta = grp["u"][:n], grp["z"][:], grp["eta_kernel"][:n]
    dz = z[1] - z[0]
    wet = (z[None, :] <= eta[:, None]) & np.isfinite(u)
    column = np.where(wet, u, 0.0).sum(axis=1) * dz
    m = (t_all >= t1 - 1e-9) & (t_all <= t2 + 1e-9)
    span = t2 - t1
    budget = dV / span
    q = np.trapz(Q[m], t_all[m]) / span if Q is not None else float("nan")
    col = np.trapz(column[m], t_all[m]) / span
    print(f"{name:6s} {xg:6.3f} {t1:6.2f}-{t2:6.2f} {budget:+10.2e} {q:+10.2e} {col:+10.2e} {q - budget:+9.1e} {col - budget:+10.1e}")
