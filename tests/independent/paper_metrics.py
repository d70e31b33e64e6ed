#!/usr/bin/python3
"""Independent check of tests/regression/golden/paper_metrics.csv.

What it is: a second implementation of the paper scenario, written in Python from the
documentation only (docs/model.md, docs/scenario_format.md, docs/ftc-design.md), not from
src/ or include/. Every controller (passive, backstepping, back-ppf, afppf, afppf-printed,
afppf-ftc), fault off and on: plant, actuator chain and controller state are integrated as one
ODE with scipy's DOP853 (rtol 1e-11, atol 1e-13, max step 10 ms, restarted at the fault-window
edges), sampled every log period (1 ms, dense output), and every metric of every window is
computed as docs/model.md section 10 defines it, the ISO 2631-1 weighted ones included. Each
value is compared with the golden file, which the C++ code under test wrote.

Tolerance: |independent - golden| <= 1e-6 |golden| + 1e-15 (in the column's SI unit). The
absolute floor matters only where the golden value is 0 (the passive suspension's forces,
lift-off and saturation times of 0); the smallest non-zero golden value is about 8e-8 m.
Durations count 1 ms samples, so they must agree to the sample.

Run (from the repository root; scenarios/paper.toml is `suspsim dump paper` byte for byte):
    /usr/bin/python3 tests/independent/paper_metrics.py \
        --golden tests/regression/golden/paper_metrics.csv --scenario scenarios/paper.toml
Needs numpy and scipy (Debian: python3-numpy, python3-scipy); about 30 s of CPU. Options:
--controllers NAME,... runs a subset, --tolerance REL changes the relative tolerance.
Exit code: 0 only if every golden row was recomputed and every value is within tolerance;
1 on a mismatch; 2 if the golden file is missing or has no rows, or the scenario cannot be
read or uses a feature this script does not implement.
"""
import argparse
import csv
import math
import sys
import time
import tomllib

import numpy as np
from scipy import signal
from scipy.integrate import solve_ivp

RTOL = 1e-11
ATOL = 1e-13
ABS_FLOOR = 1e-15
MAX_STEP = 1e-2  # s, a fiftieth of the 2 Hz road period


class CheckError(Exception):
    """The inputs cannot be checked (missing or empty golden file, unsupported scenario)."""


def num(v):
    """A scenario number, plain or written with its provenance ({value = ..., source = ...})."""
    if isinstance(v, dict):
        v = v["value"]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise CheckError(f"not a number: {v!r}")
    return float(v)


# ---------------------------------------------------------------------------------------------
# Scenario


class Params:
    """HalfCarParams (docs/scenario_format.md, [plant.nominal] / [plant.truth])."""

    def __init__(self, t):
        self.ms = num(t["sprung_mass_kg"])
        self.I = num(t["pitch_inertia_kg_m2"])
        self.muf = num(t["unsprung_mass_front_kg"])
        self.mur = num(t["unsprung_mass_rear_kg"])
        self.ksf = num(t["spring_front_N_per_m"])
        self.ksr = num(t["spring_rear_N_per_m"])
        self.cdf = num(t["damper_front_Ns_per_m"])
        self.cdr = num(t["damper_rear_Ns_per_m"])
        self.ktf = num(t["tire_stiffness_front_N_per_m"])
        self.ktr = num(t["tire_stiffness_rear_N_per_m"])
        self.ctf = num(t["tire_damping_front_Ns_per_m"])
        self.ctr = num(t["tire_damping_rear_Ns_per_m"])
        self.c = num(t["cg_to_front_axle_m"])
        self.d = num(t["cg_to_rear_axle_m"])
        self.zM = num(t["stroke_limit_m"])
        self.g = num(t["gravity_m_per_s2"])


class Envelope:
    """Prescribed performance function and envelope (docs/model.md sections 5 and 6)."""

    def __init__(self, t):
        self.d0 = num(t["delta_0"])
        self.dinf = num(t["delta_inf"])
        self.gamma = num(t["rate_per_s"])
        self.bl = num(t["beta_lower"])
        self.bu = num(t["beta_upper"])
        self.f = num(t["eta_clamp_fraction"])

    def delta(self, t):
        a = (self.d0 - self.dinf) * math.exp(-self.gamma * t)
        return a + self.dinf, -self.gamma * a, self.gamma * self.gamma * a


class Scenario:
    def __init__(self, path):
        with open(path, "rb") as f:
            s = tomllib.load(f)
        plant = s.get("plant", {})
        if plant.get("arms", "constant") != "constant":
            raise CheckError("only plant.arms = \"constant\" is implemented here")
        self.nom = Params(plant["nominal"])
        self.tru = Params(plant["truth"])
        road = s["road"]
        if road["type"] != "sine":
            raise CheckError("only the sine road is implemented here")
        self.A = num(road["amplitude_m"])
        self.freq = num(road["frequency_Hz"])
        self.phase = math.fmod(num(road["rear_phase_rad"]), 2 * math.pi)
        faults = s.get("faults", {})
        for ch in ("front", "rear"):
            if faults.get(ch):
                raise CheckError("physical actuator faults are not implemented here")
        self.fault_heave = [(num(w["start_s"]), num(w["end_s"]), num(w.get("effectiveness", 1.0)),
                             num(w.get("bias", 0.0))) for w in faults.get("heave", [])]
        self.fault_pitch = [(num(w["start_s"]), num(w["end_s"]), num(w.get("effectiveness", 1.0)),
                             num(w.get("bias", 0.0))) for w in faults.get("pitch", [])]
        act = s.get("actuators", {})
        for k in ("bandwidth_Hz", "max_force_N", "max_rate_N_per_s"):
            if num(act.get(k, 0.0)) != 0.0:
                raise CheckError(f"actuators.{k} != 0 is not implemented here")
        sens = s.get("sensors", {})
        if num(sens.get("delay_s", 0.0)) != 0.0 or any(
                num(v) != 0.0 for v in sens.get("noise_std", {}).values()):
            raise CheckError("sensor noise and delay are not implemented here")
        sim = s["simulation"]
        if num(sim.get("control_period_s", 0.0)) != 0.0:
            raise CheckError("sampled-data control is not implemented here")
        self.duration = num(sim["duration_s"])
        self.log_period = num(sim["log_period_s"])
        x0 = s.get("initial_state", {})
        names = ["z_s_m", "z_s_dot_m_per_s", "psi_rad", "psi_dot_rad_per_s", "z_uf_m",
                 "z_uf_dot_m_per_s", "z_ur_m", "z_ur_dot_m_per_s"]
        if isinstance(x0, list):
            self.x0 = [num(v) for v in x0]
        else:
            self.x0 = [num(x0.get(n, 0.0)) for n in names]
        ctl = s["controller"]
        self.bs = {k: num(v) for k, v in ctl["backstepping"].items()}
        self.bp = {k: num(v) for k, v in ctl["back_ppf"].items() if not isinstance(v, dict)
                   or "value" in v}
        self.bp_env = (Envelope(ctl["back_ppf"]["heave"]), Envelope(ctl["back_ppf"]["pitch"]))
        self.af = {k: num(v) for k, v in ctl["afppf"].items() if not isinstance(v, dict)
                   or "value" in v}
        self.af_env = (Envelope(ctl["afppf"]["heave"]), Envelope(ctl["afppf"]["pitch"]))
        self.ftc = {k: num(v) for k, v in ctl["afppf_ftc"].items() if not isinstance(v, dict)
                    or "value" in v}
        self.ftc_env = (Envelope(ctl["afppf_ftc"]["heave"]), Envelope(ctl["afppf_ftc"]["pitch"]))
        self.windows = [(w["name"], num(w["start_s"]), num(w["end_s"]))
                        for w in s["metrics"]["windows"]]


# ---------------------------------------------------------------------------------------------
# Road, plant, suspension loads


def road(sc, t):
    """Sine road: heights and exact velocities (docs/model.md section 3)."""
    w = 2 * math.pi * sc.freq
    af = w * t
    ar = w * t + sc.phase
    return (sc.A * math.sin(af), sc.A * math.sin(ar), sc.A * w * math.cos(af),
            sc.A * w * math.cos(ar))


def suspension(p, x):
    """Spring + damper force per axle (E1/E2 geometry); positive pulls the body down."""
    zs, zsd, psi, psid, zuf, zufd, zur, zurd = x[:8]
    sp, cp = math.sin(psi), math.cos(psi)
    df = zs - p.c * sp - zuf
    dr = zs + p.d * sp - zur
    dfd = zsd - p.c * cp * psid - zufd
    drd = zsd + p.d * cp * psid - zurd
    return p.ksf * df + p.cdf * dfd, p.ksr * dr + p.cdr * drd, df, dr


def body_loads(p, x):
    """SF and M_s with the NOMINAL parameters (docs/model.md section 8)."""
    Ff, Fr, _, _ = suspension(p, x)
    return Ff + Fr, p.c * Ff - p.d * Fr


# ---------------------------------------------------------------------------------------------
# Error transform and fuzzy basis


def transform(env, t, e, ed):
    """TransformError (docs/model.md section 6). Returns a dict of the transformed quantities."""
    dl, dld, dldd = env.delta(t)
    eta = e / dl
    clamped = False
    up, lo = env.f * env.bu, -env.f * env.bl
    if not (eta < up and eta > lo):
        eta = lo if eta <= lo else up  # NaN -> upper
        e = eta * dl
        ed = e * dld / dl
        clamped = True
    z = 0.5 * (math.log(1 + eta / env.bl) - math.log(1 - eta / env.bu))
    g = 1 / (eta + env.bl) + 1 / (env.bu - eta)
    gp = 1 / (env.bu - eta) ** 2 - 1 / (eta + env.bl) ** 2
    zeta = g / (2 * dl)
    w = 0.0 if clamped else ed - e * dld / dl
    etad = w / dl
    r = ed * dld / dl + e * (dldd / dl - (dld / dl) ** 2)
    zetad = -(dld / dl) * zeta + gp * etad / (2 * dl)
    return dict(e=e, ed=ed, eta=eta, z=z, zeta=zeta, w=w, r=r, zetad=zetad, delta=dl,
                deltad=dld, clamped=clamped)


CENTRES = (-2.0, -1.0, 0.0, 1.0, 2.0)


def basis(x1, x2):
    """PaperRuleBase(2): five diagonal rules, centres -2..2, exp(-(x - c)^2/4), normalised."""
    logs = [-((x1 - c) ** 2 + (x2 - c) ** 2) / 4 for c in CENTRES]
    m = max(logs)
    v = [math.exp(l - m) for l in logs]
    s = sum(v)
    return [vi / s for vi in v]


# ---------------------------------------------------------------------------------------------
# Controllers: command(t, x, xc) -> (Fv*, Fpsi*, xc_dot)


class Passive:
    name = "passive"
    nstate = 0
    has_actuator = False

    def command(self, t, x, xc):
        return 0.0, 0.0, []


class Backstepping:
    name = "backstepping"
    nstate = 0
    has_actuator = True

    def __init__(self, sc):
        self.p = sc.nom
        self.k1, self.k2 = sc.bs["k1_per_s"], sc.bs["k2_per_s"]

    def command(self, t, x, xc):
        SF, Ms = body_loads(self.p, x)
        k1, k2 = self.k1, self.k2
        a1 = -(1 + k1 * k2) * x[0] - (k1 + k2) * x[1]
        a2 = -(1 + k1 * k2) * x[2] - (k1 + k2) * x[3]
        return SF + self.p.ms * a1, -Ms + self.p.I * a2, []


def ppf_core(tr, k1, k2, weight):
    """Backstepping on the transformed error; weight = 1 is back-ppf, c_s for afppf-ftc."""
    alpha = tr["e"] * tr["deltad"] / tr["delta"] - k1 * tr["z"] / tr["zeta"]
    s = tr["ed"] - alpha
    alphad = tr["r"] - k1 * (tr["w"] - tr["z"] * tr["zetad"] / tr["zeta"] ** 2)
    return alphad - tr["zeta"] * tr["z"] / weight - k2 * s


class BackPpf:
    name = "back-ppf"
    nstate = 0
    has_actuator = True

    def __init__(self, sc):
        self.p = sc.nom
        self.k1, self.k2 = sc.bp["k1_per_s"], sc.bp["k2_per_s"]
        self.env = sc.bp_env

    def command(self, t, x, xc):
        SF, Ms = body_loads(self.p, x)
        a1 = ppf_core(transform(self.env[0], t, x[0], x[1]), self.k1, self.k2, 1.0)
        a2 = ppf_core(transform(self.env[1], t, x[2], x[3]), self.k1, self.k2, 1.0)
        return SF + self.p.ms * a1, -Ms + self.p.I * a2, []


class Afppf:
    """Both AFPPF laws; state theta_v[0..5), theta_psi[0..5)."""
    nstate = 10
    has_actuator = True

    def __init__(self, sc, printed):
        self.name = "afppf-printed" if printed else "afppf"
        self.printed = printed
        self.p = sc.nom
        g = sc.af
        self.k = (g["k1"], g["k2"])
        self.kappa = (g["kappa1_per_s"], g["kappa2_per_s"])
        self.zr = ((g["zeta_v"], g["rho_v"]), (g["zeta_psi"], g["rho_psi"]))
        self.env = sc.af_env

    def command(self, t, x, xc):
        SF, Ms = body_loads(self.p, x)
        loads = (SF, -Ms)
        inertia = (self.p.ms, self.p.I)
        out = []
        xcd = []
        for ch in range(2):
            e, ed = x[2 * ch], x[2 * ch + 1]
            tr = transform(self.env[ch], t, e, ed)
            theta = xc[5 * ch:5 * ch + 5]
            S = basis(e, ed)
            fz = sum(a * b for a, b in zip(theta, S))
            kap, k = self.kappa[ch], self.k[ch]
            zeta, w = tr["zeta"], tr["w"]
            h = kap * tr["z"] + zeta * w
            if self.printed:
                F = (loads[ch] - fz - k * h) / zeta
            else:
                F = loads[ch] + inertia[ch] / zeta * (
                    -(kap * zeta + tr["zetad"]) * w + zeta * tr["r"] - k * h - fz)
            out.append(F)
            rate, rho = self.zr[ch]
            xcd.extend(rate * (h * Si - rho * th) for Si, th in zip(S, theta))
        return out[0], out[1], xcd


class AfppfFtc:
    """docs/ftc-design.md section 2; state: the observer's p per channel (heave, pitch)."""
    name = "afppf-ftc"
    nstate = 2
    has_actuator = True

    def __init__(self, sc):
        g = sc.ftc
        for k in ("fuzzy_rate_heave_per_s2", "fuzzy_rate_pitch_per_s2", "mu_rate_heave",
                  "mu_rate_pitch", "bias_rate_heave", "bias_rate_pitch"):
            if g[k] != 0.0:
                raise CheckError(f"afppf-ftc with {k} != 0 is not implemented here")
        self.p = sc.nom
        self.k1, self.k2 = g["k1_per_s"], g["k2_per_s"]
        self.wo = g["observer_bandwidth_per_s"]
        self.env = sc.ftc_env
        wb = (g["barrier_rate_heave_per_s"], g["barrier_rate_pitch_per_s"])
        self.cs = []
        for ch in range(2):
            env = self.env[ch]
            if env.bl != env.bu:
                raise CheckError("afppf-ftc with unequal betas: zeta_inf is not defined")
            zinf = 1 / (env.bu * env.dinf)
            self.cs.append((zinf / wb[ch]) ** 2)

    def command(self, t, x, xc):
        SF, Ms = body_loads(self.p, x)
        loads = (SF, -Ms)
        inertia = (self.p.ms, self.p.I)
        out = []
        xcd = []
        for ch in range(2):
            e, ed = x[2 * ch], x[2 * ch + 1]
            tr = transform(self.env[ch], t, e, ed)
            a_ppf = ppf_core(tr, self.k1, self.k2, self.cs[ch])
            d_hat = xc[ch] + self.wo * ed
            a_cmd = a_ppf - d_hat
            out.append(loads[ch] + inertia[ch] * a_cmd)
            xcd.append(-self.wo * (d_hat + a_cmd))
        return out[0], out[1], xcd


def make_controller(sc, name):
    return {"passive": lambda: Passive(),
            "backstepping": lambda: Backstepping(sc),
            "back-ppf": lambda: BackPpf(sc),
            "afppf-printed": lambda: Afppf(sc, True),
            "afppf": lambda: Afppf(sc, False),
            "afppf-ftc": lambda: AfppfFtc(sc)}[name]()


# ---------------------------------------------------------------------------------------------
# Closed loop


def regime(windows, t):
    """(mu, phi) of the window holding t (start <= t < end), else (1, 0)."""
    for a, b, mu, phi in windows:
        if a <= t < b:
            return mu, phi
    return 1.0, 0.0


class ClosedLoop:
    def __init__(self, sc, ctl, fault):
        self.sc, self.ctl = sc, ctl
        self.fh = sc.fault_heave if (fault and ctl.has_actuator) else []
        self.fp = sc.fault_pitch if (fault and ctl.has_actuator) else []

    def edges(self):
        e = set()
        for a, b, _, _ in self.fh + self.fp:
            e.update((a, b))
        return sorted(v for v in e if 0 < v < self.sc.duration)

    def evaluate(self, t, y, reg):
        """Right-hand side and the logged signals. reg = ((mu_v, phi_v), (mu_psi, phi_psi))."""
        sc, p = self.sc, self.sc.tru
        x = y[:8]
        xc = y[8:]
        Fv_cmd, Fpsi_cmd, xcd = self.ctl.command(t, x, xc)
        # eq. (42) with the nominal geometry
        cn, dn = sc.nom.c, sc.nom.d
        Fuf_cmd = (dn * Fv_cmd - Fpsi_cmd) / (cn + dn)
        Fur_cmd = (cn * Fv_cmd + Fpsi_cmd) / (cn + dn)
        # eq. (4) on what these realise on the true body, split back with the true geometry
        c, d = p.c, p.d
        Fv_r = Fuf_cmd + Fur_cmd
        Fpsi_r = d * Fur_cmd - c * Fuf_cmd
        (muv, phiv), (mup, phip) = reg
        if (muv, phiv, mup, phip) != (1.0, 0.0, 1.0, 0.0):
            Fv_r = muv * Fv_r + phiv
            Fpsi_r = mup * Fpsi_r + phip
            Fuf = (d * Fv_r - Fpsi_r) / (c + d)
            Fur = (c * Fv_r + Fpsi_r) / (c + d)
        else:
            Fuf, Fur = Fuf_cmd, Fur_cmd
        Fv = Fuf + Fur
        Fpsi = d * Fur - c * Fuf
        zrf, zrr, zrfd, zrrd = road(sc, t)
        Ff, Fr, df, dr = suspension(p, x)
        Ftf = p.ktf * (x[4] - zrf) + p.ctf * (x[5] - zrfd)
        Ftr = p.ktr * (x[6] - zrr) + p.ctr * (x[7] - zrrd)
        zsdd = (Fv - Ff - Fr) / p.ms
        psidd = (Fpsi + c * Ff - d * Fr) / p.I
        zufdd = (-Fuf - Ftf + Ff) / p.muf
        zurdd = (-Fur - Ftr + Fr) / p.mur
        dy = [x[1], zsdd, x[3], psidd, x[5], zufdd, x[7], zurdd] + list(xcd)
        g = p.g
        out = (x[0], x[2], zsdd, psidd, df / p.zM, dr / p.zM,
               (Ftf + Ftr) / ((p.ms + p.muf + p.mur) * g),
               Ftf / ((p.ms * d / (c + d) + p.muf) * g),
               Ftr / ((p.ms * c / (c + d) + p.mur) * g),
               Fv, Fpsi, Fuf, Fur, Fuf_cmd, Fur_cmd)
        return dy, out

    def run(self):
        sc = self.sc
        n = int(round(sc.duration / sc.log_period))
        ts = np.arange(n + 1) * sc.log_period
        bounds = [0.0] + self.edges() + [sc.duration]
        y = np.array(list(sc.x0) + [0.0] * self.ctl.nstate)
        states = np.empty((n + 1, y.size))
        nfev = 0
        for a, b in zip(bounds[:-1], bounds[1:]):
            mid = 0.5 * (a + b)
            reg = (regime(self.fh, mid), regime(self.fp, mid))
            sel = np.nonzero((ts >= a - 1e-12) & (ts <= b + 1e-12))[0]

            def f(t, yy, reg=reg):
                return self.evaluate(t, yy.tolist(), reg)[0]

            sol = solve_ivp(f, (a, b), y, method="DOP853", rtol=RTOL, atol=ATOL,
                            t_eval=ts[sel], max_step=MAX_STEP)
            if not sol.success:
                raise RuntimeError(f"{self.ctl.name}: solve_ivp failed: {sol.message}")
            nfev += sol.nfev
            states[sel] = sol.y.T
            y = sol.y[:, -1]
        outs = np.array([self.evaluate(t, states[i].tolist(),
                                       (regime(self.fh, t), regime(self.fp, t)))[1]
                         for i, t in enumerate(ts)])
        return ts, outs, nfev


SIG = dict(zs=0, psi=1, zsdd=2, psidd=3, rsdf=4, rsdr=5, rtf=6, rtff=7, rtfr=8, Fv=9, Fpsi=10,
           Fuf=11, Fur=12, Fufc=13, Furc=14)


# ---------------------------------------------------------------------------------------------
# ISO 2631-1 frequency weightings


def iso_weighting(kind, T):
    """ISO 2631-1 weighting as docs/model.md section 10 designs it: one second-order section per
    analogue factor (Hh, Hl, Ht, and Hs for Wk), each by the bilinear transform
    s = K (1 - z^-1)/(1 + z^-1), K = w_p / tan(w_p T/2), pre-warped at the section's own
    frequency (w1, w2, w4, sqrt(w5 w6)). Returns the second-order sections for sosfilt."""
    if kind == "Wk":
        f1, f2, f3, f4, Q4, step = 0.4, 100.0, 12.5, 12.5, 0.63, (2.37, 0.91, 3.35, 0.91)
    elif kind == "We":
        f1, f2, f3, f4, Q4, step = 0.4, 100.0, 1.0, 1.0, 0.63, None
    else:
        raise ValueError(kind)
    w1, w2, w3, w4 = (2 * math.pi * f for f in (f1, f2, f3, f4))
    r2 = math.sqrt(2.0)
    # analogue factors (B0 s^2 + B1 s + B2)/(A0 s^2 + A1 s + A2) and their pre-warp frequency
    sections = [((1.0, 0.0, 0.0), (1.0, r2 * w1, w1 * w1), w1),              # Hh
                ((0.0, 0.0, w2 * w2), (1.0, r2 * w2, w2 * w2), w2),          # Hl
                ((0.0, 1.0 / w3, 1.0), (1.0 / w4 ** 2, 1.0 / (Q4 * w4), 1.0), w4)]  # Ht
    if step is not None:
        f5, Q5, f6, Q6 = step
        w5, w6 = 2 * math.pi * f5, 2 * math.pi * f6
        sections.append(((1.0, w5 / Q5, w5 * w5), (1.0, w6 / Q6, w6 * w6),
                         math.sqrt(w5 * w6)))                                # Hs
    sos = []
    for (B0, B1, B2), (A0, A1, A2), wp in sections:
        K = wp / math.tan(0.5 * wp * T)
        K2 = K * K
        a0 = A0 * K2 + A1 * K + A2
        sos.append([(B0 * K2 + B1 * K + B2) / a0, 2 * (B2 - B0 * K2) / a0,
                    (B0 * K2 - B1 * K + B2) / a0, 1.0, 2 * (A2 - A0 * K2) / a0,
                    (A0 * K2 - A1 * K + A2) / a0])
    return np.array(sos)


# ---------------------------------------------------------------------------------------------
# Metrics


def metrics(sc, ts, outs, weighted):
    """docs/model.md section 10, per window: a dict keyed by the golden file's column names."""
    dt = sc.log_period
    rows = {}
    n = len(ts)
    for name, a, b in sc.windows:
        i0 = int(math.ceil(a / dt - 1e-9))
        i1 = int(math.ceil(b / dt - 1e-9))  # first sample not in [a, b)
        if b >= sc.duration:
            i1 = n
        sl = slice(i0, i1)

        def rms(v):
            return float(np.sqrt(np.mean(v[sl] ** 2)))

        def peak(v):
            return float(np.max(np.abs(v[sl])))

        col = lambda k: outs[:, SIG[k]]
        m = {}
        m["rms_zs_m"], m["peak_zs_m"] = rms(col("zs")), peak(col("zs"))
        m["rms_pitch_rad"], m["peak_pitch_rad"] = rms(col("psi")), peak(col("psi"))
        m["rms_zs_ddot_m_per_s2"], m["peak_zs_ddot_m_per_s2"] = rms(col("zsdd")), peak(col("zsdd"))
        m["rms_pitch_ddot_rad_per_s2"] = rms(col("psidd"))
        m["peak_pitch_ddot_rad_per_s2"] = peak(col("psidd"))
        m["peak_abs_rsd_front"], m["peak_abs_rsd_rear"] = peak(col("rsdf")), peak(col("rsdr"))
        m["peak_abs_rtf_sum"] = peak(col("rtf"))
        m["peak_abs_rtf_front"], m["peak_abs_rtf_rear"] = peak(col("rtff")), peak(col("rtfr"))
        m["liftoff_time_front_s"] = float(np.count_nonzero(col("rtff")[sl] >= 1.0)) * dt
        m["liftoff_time_rear_s"] = float(np.count_nonzero(col("rtfr")[sl] >= 1.0)) * dt
        m["rms_heave_force_N"], m["rms_pitch_moment_Nm"] = rms(col("Fv")), rms(col("Fpsi"))
        m["rms_front_force_N"], m["rms_rear_force_N"] = rms(col("Fuf")), rms(col("Fur"))
        m["saturation_time_front_s"] = 0.0  # no force limit in this scenario (checked on load)
        m["saturation_time_rear_s"] = 0.0
        wk, we = weighted
        m["wk_rms_zs_ddot_m_per_s2"] = rms(wk)
        m["vdv_zs_ddot_m_per_s175"] = float(np.sum(wk[sl] ** 4) * dt) ** 0.25
        m["we_rms_pitch_ddot_rad_per_s2"] = rms(we)
        rows[name] = m
    return rows


# ---------------------------------------------------------------------------------------------
# Golden file and comparison


def read_golden(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise CheckError(f"cannot read the golden file {path}: {e}")
    if not rows or len(rows) < 2:
        raise CheckError(f"the golden file {path} has no rows")
    header = rows[0]
    if header[:3] != ["controller", "fault", "window"]:
        raise CheckError(f"the golden file {path} has an unexpected header")
    golden = {}
    for r in rows[1:]:
        if not r:
            continue
        if len(r) != len(header):
            raise CheckError(f"the golden file {path}: a row has {len(r)} cells, "
                             f"the header {len(header)}")
        try:
            golden[(r[0], r[1], r[2])] = {h: float(v) for h, v in zip(header[3:], r[3:])}
        except ValueError as e:
            raise CheckError(f"the golden file {path}: row {','.join(r[:3])}: {e}")
    if not golden:
        raise CheckError(f"the golden file {path} has no rows")
    return header[3:], golden


ALL_CONTROLLERS = ("passive", "backstepping", "back-ppf", "afppf", "afppf-printed", "afppf-ftc")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--golden", required=True, help="the golden CSV to check")
    ap.add_argument("--scenario", required=True, help="the paper scenario (suspsim dump paper)")
    ap.add_argument("--controllers", default=",".join(ALL_CONTROLLERS),
                    help="comma-separated subset (default: all six)")
    ap.add_argument("--tolerance", type=float, default=1e-6, help="relative tolerance")
    args = ap.parse_args()
    t_start = time.time()
    names = [c for c in args.controllers.split(",") if c]
    try:
        unknown = [n for n in names if n not in ALL_CONTROLLERS]
        if unknown or not names:
            raise CheckError(f"unknown controllers {unknown}; "
                             f"allowed: {', '.join(ALL_CONTROLLERS)}")
        columns, golden = read_golden(args.golden)
        sc = Scenario(args.scenario)
        for n in names:
            make_controller(sc, n)  # rejects gains this script does not implement, up front
    except (CheckError, KeyError, tomllib.TOMLDecodeError, OSError) as e:
        print(f"paper_metrics: FAIL: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    wk_sos = iso_weighting("Wk", sc.log_period)
    we_sos = iso_weighting("We", sc.log_period)
    worst = {}  # (controller, column) -> (relative error, key, independent, golden)
    failures = []
    compared = 0
    seen = set()
    computed_columns = None
    print(f"DOP853 rtol {RTOL:g} atol {ATOL:g} max_step {MAX_STEP:g} s; "
          f"tolerance {args.tolerance:g} relative + {ABS_FLOOR:g} absolute (SI units)")
    for name in names:
        for fault in ("off", "on"):
            # a fresh controller per run (they hold no state, but the runs stay independent)
            loop = ClosedLoop(sc, make_controller(sc, name), fault == "on")
            t0 = time.time()
            ts, outs, nfev = loop.run()
            wk = signal.sosfilt(wk_sos, outs[:, SIG["zsdd"]])
            we = signal.sosfilt(we_sos, outs[:, SIG["psidd"]])
            rows = metrics(sc, ts, outs, (wk, we))
            print(f"  {name:14s} fault {fault:3s}: {len(ts)} samples, {nfev} right-hand sides, "
                  f"{time.time() - t0:.1f} s", flush=True)
            for wname, m in rows.items():
                if computed_columns is None:
                    computed_columns = set(m)
                    if set(columns) != computed_columns:
                        print("paper_metrics: FAIL: the golden file's columns are not the ones "
                              "this script computes; only in the golden file: "
                              f"{sorted(set(columns) - computed_columns)}, only here: "
                              f"{sorted(computed_columns - set(columns))}", file=sys.stderr)
                        return 2
                key = (name, fault, wname)
                if key not in golden:
                    failures.append(f"{','.join(key)}: no golden row")
                    continue
                seen.add(key)
                for colname in columns:
                    g = golden[key][colname]
                    v = m[colname]
                    err = abs(v - g)
                    ok = err <= args.tolerance * abs(g) + ABS_FLOOR
                    if g != 0:
                        rel = err / abs(g)
                    else:
                        rel = 0.0 if ok else math.inf
                    compared += 1
                    wkey = (name, colname)
                    if wkey not in worst or rel > worst[wkey][0]:
                        worst[wkey] = (rel, key, v, g)
                    if not ok:
                        failures.append(f"{','.join(key)} {colname}: independent {v:.12g}, "
                                        f"golden {g:.12g}, relative error {rel:.3g}")
    for key in sorted(golden):
        if key not in seen:
            if key[0] in names:
                failures.append(f"{','.join(key)}: golden row not recomputed (unknown window?)")
            elif key[0] not in ALL_CONTROLLERS:
                failures.append(f"{','.join(key)}: golden row of an unknown controller")
    skipped = sorted({k[0] for k in golden if k not in seen and k[0] in ALL_CONTROLLERS
                      and k[0] not in names})
    print()
    print("worst relative error per column and controller (over fault off/on and all windows; "
          "0 where golden and independent are both 0)")
    print(f"{'column':32s}" + "".join(f"{n:>14s}" for n in names))
    for colname in columns:
        cells = []
        for n in names:
            r = worst.get((n, colname))
            cells.append(f"{r[0]:14.2e}" if r else f"{'-':>14s}")
        print(f"{colname:32s}" + "".join(cells))
    print(f"{'(all columns)':32s}" + "".join(
        f"{max(worst[(n, c)][0] for c in columns):14.2e}" for n in names))
    print()
    for n in names:
        col = max(columns, key=lambda c: worst[(n, c)][0])
        rel, key, v, g = worst[(n, col)]
        print(f"  {n:14s} worst: {','.join(key)} {col}: independent {v:.12g}, golden {g:.12g}")
    print(f"\n{compared} values of {len(seen)} golden rows compared in "
          f"{time.time() - t_start:.1f} s")
    if skipped:
        print(f"not compared (not requested): {', '.join(skipped)}")
    if compared == 0:
        print("paper_metrics: FAIL: nothing was compared", file=sys.stderr)
        return 2
    if failures:
        print(f"paper_metrics: FAIL: {len(failures)} values out of tolerance or unchecked",
              file=sys.stderr)
        for f in failures[:200]:
            print("  " + f, file=sys.stderr)
        if len(failures) > 200:
            print(f"  ... and {len(failures) - 200} more", file=sys.stderr)
        return 1
    print("paper_metrics: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
