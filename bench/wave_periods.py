#!/usr/bin/python3
# Wave height per period at named gauges, and the flume's energy per period, of a run
# (docs/validation/wavemaker.md: does the wave grow in the closed flume?):
#
#   /usr/bin/python3 bench/wave_periods.py RUN G1 G8 ...
#
# H: zero up-crossing on eta_kernel minus the still level after a 3-sample running mean, with a
# hysteresis of 0.2 rms (as `surfsph waves`), each wave counted in the period it starts in
# (periods of the case's wavemaker from t = 0). E: the total energy (diagnostics.csv) minus its
# value at t = 0, averaged over each period; it also holds rho g d^2 D for a paddle displaced by
# D on average (the water it pushes up), so the wave's energy is E_wave = 2 <kinetic> over the
# period (equipartition in linear waves; the paddle's slow drift adds no kinetic energy).
# Prints CSV: period, t_start_s, E_J_per_m, E_wave_J_per_m, H of each gauge.
import csv, sys, tomllib

import h5py
import numpy as np

if len(sys.argv) < 3:
    sys.exit("usage: wave_periods.py RUN GAUGE...")
run, names = sys.argv[1], sys.argv[2:]
case = tomllib.load(open(run + "/case.toml", "rb"))
T = float(case["wavemaker"]["period"])
swl = max(float(b["z"][1]) for b in case["geometry"]["fluid"])

with h5py.File(run + "/gauges.h5", "r", libver="latest", swmr=True) as f:  # a run still writing it too
    t = f["t"][:]
    eta = {n: f["gauges/" + n + "/eta_kernel"][:] - swl for n in names}
n_periods = int(t[-1] / T + 1e-9)


def heights(y):
    y = np.convolve(np.nan_to_num(y), np.ones(3) / 3, mode="same")
    band = 0.2 * np.std(y[t > 2 * T]) if (t > 2 * T).any() else 0.0
    H = [[] for _ in range(n_periods)]
    state, starts = 0, []  # up-crossings with hysteresis: below -band, then above +band
    for i in range(1, len(y)):
        if state <= 0 and y[i] > band:
            # the crossing of zero before it
            j = i
            while j > 0 and y[j - 1] > 0:
                j -= 1
            starts.append(j)
            state = 1
        elif state >= 0 and y[i] < -band:
            state = -1
    for a, b in zip(starts[:-1], starts[1:]):
        p = int(t[a] / T)
        if p < n_periods:
            H[p].append(y[a:b].max() - y[a:b].min())
    return [float(np.mean(h)) if h else float("nan") for h in H]


rows = list(csv.DictReader(open(run + "/diagnostics.csv")))
td = np.array([float(r["t_s"]) for r in rows])
E = np.array([float(r["total_J_per_m"]) for r in rows])
E -= E[0]
K = np.array([float(r["kinetic_J_per_m"]) for r in rows])
Hs = {n: heights(eta[n]) for n in names}
print("period,t_start_s,E_J_per_m,E_wave_J_per_m," + ",".join("H_" + n + "_m" for n in names))
for p in range(n_periods):
    s = (td >= p * T) & (td < (p + 1) * T)
    print(f"{p + 1},{p * T:.2f},{E[s].mean():.3f},{2 * K[s].mean():.3f}," + ",".join(f"{Hs[n][p]:.4f}" for n in names))
