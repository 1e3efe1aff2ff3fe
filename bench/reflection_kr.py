#!/usr/bin/python3
# The piston paddle's reflection coefficient in a flume closed by a wall
# (docs/validation/wavemaker.md), from a run's gauges.h5 and case.toml:
#
#   /usr/bin/python3 bench/reflection_kr.py RUN [A1 A2 A3]
#
# Three gauges on the flat bed (default A1, A2, A3) are separated into the wave travelling
# from the paddle (incident, a_I) and the one travelling back to it (a_R) by least squares
# at the wave frequency (Mansard & Funke 1980): each gauge's record over a window of whole
# periods is fitted with c + Re(Z e^{i w t}) (+ the second harmonic), then
#   Z_j = a_I e^{-i k x_j} + a_R e^{+i k x_j}
# is solved for the complex a_I, a_R by least squares over the gauges. The clock is the
# paddle's, so amplitudes of different windows can be compared as complex numbers.
# Window 1 ends before the wall's reflection reaches the trio: a_I there is what the paddle
# makes (a_T). Later, a_I = a_T + K_p a_R, the paddle re-reflecting what comes back to it:
#   K_p = |a_I - a_T| / |a_R|
# (1 for a paddle that is a wall to returning waves, 0 for a perfect absorber), summarised over
# the windows that start once the paddle's answer to the wall's wave is through the gauges,
# t >= ramp + (2 L_tank + x_farthest) / c_g.
# Linear theory: front speed c_g; the separation is ill-posed where k dx_ij is near a
# multiple of pi (the case's spacings L/10, L/4 keep clear of it).
# Prints JSON: the windows, a_I, a_R, K_p, and the wave energy per period from diagnostics.csv.
# Needs numpy and h5py (/usr/bin/python3). Stands in for analysis/reflection.* until it lands.
import csv, json, math, sys, tomllib

import h5py
import numpy as np

args = sys.argv[1:]
if len(args) not in (1, 4):
    sys.exit("usage: reflection_kr.py RUN [G1 G2 G3]")
run = args[0]
names = args[1:] if len(args) == 4 else ["A1", "A2", "A3"]
case = tomllib.load(open(run + "/case.toml", "rb"))
wm = case["wavemaker"]
T = float(wm["period"])
ramp = float(wm.get("ramp_periods", 2.0)) * T
g = 9.81
L_tank = float(case["geometry"]["tank_length"])
d = float(case["geometry"]["fluid"][0]["z"][1])
w = 2 * math.pi / T
k = max(w * w / g, w / math.sqrt(g * d))
for _ in range(100):
    th = math.tanh(k * d)
    k -= (g * k * th - w * w) / (g * th + g * k * d * (1 - th * th))
cg = 0.5 * w / k * (1 + 2 * k * d / math.sinh(2 * k * d))

with h5py.File(run + "/gauges.h5", "r", libver="latest", swmr=True) as f:  # a run still writing it too
    t = f["t"][:]
    xs = np.array([f["gauges/" + n].attrs["x_m"] for n in names], dtype=float).ravel()
    eta = np.array([f["gauges/" + n + "/eta_kernel"][:] for n in names])


def amplitudes(t0, periods):
    """Complex a_I, a_R over [t0, t0 + periods T)."""
    sel = (t >= t0) & (t < t0 + periods * T)
    tt = t[sel]
    A = np.column_stack([np.ones_like(tt), np.cos(w * tt), np.sin(w * tt), np.cos(2 * w * tt), np.sin(2 * w * tt)])
    Z = []
    for j in range(len(names)):
        y = eta[j][sel]
        ok = np.isfinite(y)
        c = np.linalg.lstsq(A[ok], y[ok], rcond=None)[0]
        Z.append(c[1] - 1j * c[2])  # eta = Re(Z e^{iwt}) = Re(Z) cos - Im(Z) sin
    M = np.column_stack([np.exp(-1j * k * xs), np.exp(1j * k * xs)])
    aI, aR = np.linalg.lstsq(M, np.array(Z), rcond=None)[0]
    return aI, aR


x_far = xs.max()
w1_start = ramp + x_far / cg + 0.5 * T
w1_end = (2 * L_tank - x_far) / cg - 0.25 * T  # the reflected front reaches the farthest gauge
periods1 = max(1, int((w1_end - w1_start) / T))
aT, aR1 = amplitudes(w1_start, periods1)
out = {"run": run, "T_s": T, "k_per_m": k, "kd": k * d, "L_m": 2 * math.pi / k, "cg_m_per_s": cg,
       "window1": {"t0_s": w1_start, "periods": periods1, "enough_time": bool(w1_end - w1_start >= T),
                   "H_incident_m": 2 * abs(aT), "H_reflected_m": 2 * abs(aR1)},
       "windows": []}
t_last = t[-1]
t0 = w1_start + periods1 * T
while t0 + 2 * T <= t_last + 1e-9:
    aI, aR = amplitudes(t0, 2)
    out["windows"].append({"t0_s": round(t0, 4), "H_I_m": 2 * abs(aI), "H_R_m": 2 * abs(aR), "Kr_I_over_R": abs(aR) / abs(aI),
                           "K_paddle": abs(aI - aT) / abs(aR)})
    t0 += T
# the windows that start once the paddle's re-reflection of the wall's wave is through the trio
t_steady = ramp + (2 * L_tank + x_far) / cg
steady = [x["K_paddle"] for x in out["windows"] if x["t0_s"] >= t_steady]
out["K_paddle_steady"] = {"from_t_s": t_steady, "mean": float(np.mean(steady)) if steady else None,
                          "min": float(np.min(steady)) if steady else None, "max": float(np.max(steady)) if steady else None}

# wave energy in the flume: total minus its value at t = 0, averaged over each period
rows = list(csv.DictReader(open(run + "/diagnostics.csv")))
td = np.array([float(r["t_s"]) for r in rows])
E = np.array([float(r["total_J_per_m"]) for r in rows])
E -= E[0]
per = []
for n in range(int(td[-1] / T)):
    s = (td >= n * T) & (td < (n + 1) * T)
    if s.any():
        per.append({"period": n + 1, "E_J_per_m": float(E[s].mean())})
out["energy_per_period"] = per
# the linear energy of the target wave over the flume: rho g H^2 / 8 per metre
out["E_target_wave_J_per_m"] = 1000 * g * (2 * abs(aT)) ** 2 / 8 * L_tank
print(json.dumps(out, indent=1))
