#!/usr/bin/python3
# Does the carried density still say how closely the particles lie? (docs/validation/wavemaker.md,
# "Why the flume's energy grows".) For the particle snapshots of RUN, one every EVERY seconds:
#
#   /usr/bin/python3 bench/density_gap.py RUN [EVERY] [--by-depth]   (default 2.42 s; the snapshots
#                                                            need output.fields with "mass" and "type")
#
# the mean over the fluid's interior particles (a full disc of neighbours, no wall particle in
# the support) of rho_a / sum_b m_b W_ab - 1, by region along the flume. Continuity,
# drho_a/dt = sum_b m_b u_ab . grad_a W_ab, is the time derivative of that sum, so without
# anything else changing rho the gap would keep its starting value (-0.27 % on the lattice:
# its kernel sum is 1.0028); a growing gap is the carried density not seeing the spreading.
import math, sys, tomllib, xml.etree.ElementTree as ET
import numpy as np, vtk
from vtk.util.numpy_support import vtk_to_numpy as v2n
args = [a for a in sys.argv[1:] if a != "--by-depth"]; by_depth = "--by-depth" in sys.argv
run = args[0]; every = float(args[1]) if len(args) > 1 else 2.42
case = tomllib.load(open(run + "/case.toml", "rb"))
dx = float(case["sph"]["dx"]); h = dx / float(case["sph"].get("dx_over_h", 0.77)); sup = 2 * h
alpha = 7.0 / (4 * math.pi * h * h)
regions = [(0.0, 1.904, "flat"), (1.904, 5.0, "shoal"), (5.0, 9.0, "surf")]
members = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(run + "/particles.pvd").getroot().iter("DataSet")]
def read(f):
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(run + "/" + f); r.Update(); o = r.GetOutput()
    p = v2n(o.GetPoints().GetData()); pd = o.GetPointData()
    a = {pd.GetArrayName(i): v2n(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    zc = 1 if p[:, 1].std() > 0 else 2
    return p[:, 0].copy(), p[:, zc].copy(), a
next_t = 0.0
print("t_s " + " ".join(f"{n}_gap {n}_n" for _, _, n in regions))
for t, f in members:
    if t + 1e-9 < next_t: continue
    next_t = t + every
    x, z, a = read(f); kind = a["type"]; rho = a["density"]; m = a["mass"]
    cx = np.floor(x / sup).astype(np.int64); cz = np.floor(z / sup).astype(np.int64)
    key = cx * 100003 + cz; order = np.argsort(key, kind="stable"); ks = key[order]
    uniq, start = np.unique(ks, return_index=True); end = np.append(start[1:], len(ks))
    where = dict(zip(uniq.tolist(), zip(start.tolist(), end.tolist())))
    out = [f"{t:7.2f}"]
    fluid = np.where(kind == 0)[0]
    gap = np.full(len(x), np.nan); cut = np.full(len(x), np.nan)
    for i in fluid:
        idx = [order[s[0]:s[1]] for s in (where.get(int((cx[i] + di) * 100003 + cz[i] + dj)) for di in (-1, 0, 1) for dj in (-1, 0, 1)) if s]
        b = np.concatenate(idx); r = np.hypot(x[b] - x[i], z[b] - z[i]); ins = r < sup
        if np.any(kind[b][ins] != 0): continue
        full = ins.sum() >= 0.95 * math.pi * (sup / dx) ** 2
        if not (full or (by_depth and x[i] < regions[0][1])): continue
        q = r[ins] / h
        S = np.sum(m[b][ins] * alpha * (1 - q / 2) ** 4 * (2 * q + 1))
        (gap if full else cut)[i] = rho[i] / S - 1
    for x0, x1, n in regions:
        sel = (x >= x0) & (x < x1) & ~np.isnan(gap)
        out.append(f"{np.mean(gap[sel]) * 100:+.3f}% {sel.sum()}")
    print(" ".join(out), flush=True)
    if by_depth:
        col = np.floor(x / (2 * dx)).astype(np.int64)
        top = np.full(col.max() + 1, -np.inf)
        np.maximum.at(top, col[fluid], z[fluid])
        depth = (top[col] - z) / dx
        both = np.where(np.isnan(gap), cut, gap)
        bins = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 6), (6, 8), (8, 12), (12, 99)]
        row = [f"{lo}-{hi}dx {np.nanmean(both[(depth >= lo) & (depth < hi) & (x < regions[0][1])]) * 100:+.2f}%" for lo, hi in bins
               if np.any(~np.isnan(both[(depth >= lo) & (depth < hi) & (x < regions[0][1])]))]
        print("   flat bed by depth below the surface: " + ", ".join(row), flush=True)
