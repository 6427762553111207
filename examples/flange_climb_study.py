"""Why the flange-climb wheelset bounces, and what sets its late peak (issue 11 study).

Runs variants of the flange-climb scenario (``wr.scenarios.flange_climb()``, Sugiyama & Suda
2009 Sec. 4) in the online contact mode to 0.3 s (the peak of z comes after the default 0.2 s
in most variants) and writes, into ``--out`` (default ``docs/figures``):

- ``study_restitution.png``: the restitution an isolated Hertz + Hunt-Crossley impact really
  gives against chi v0 (a one-degree-of-freedom integration in numpy, independent of the
  library), with the Lankarani-Nikravesh, Hunt-Crossley and Flores et al. formulas;
- ``study_damping.png``: z(t) and the left contact angle for Hunt-Crossley damping with
  e = 0.2 ... 0.9 (Flores et al. 2011 relation at the measured approach speed), the paper's
  constant-D form of Eq. 7 and no damping;
- ``study_stiffness.png``: the same for the Young's modulus across the steel range (and, as a
  sensitivity only, half and twice steel's);
- ``study_spin.png``: the initial pitch rate of the axle (V over the mean, smaller or larger
  rolling radius);
- ``study_climb_rate.png``: friction 0.3-0.6, creep-force model variants, the right rail's
  offset from the flange tip (the lateral push of the right wheel), and the speed;
- on stdout (and into ``--table FILE`` if given) a Markdown table of every run.

Every run's summary: time of the jump to the flange (left contact angle > 30 deg), share of
samples with the left wheel unloaded from the jump to 0.2 s and from the jump to the peak of
z, number of flights in that window, time and value of the peak of z, z at 0.14 s (the paper's
peak time), and the largest left contact angle.

Usage: ``.venv/bin/python examples/flange_climb_study.py [--out docs/figures] [--t-end 0.3]
[--table FILE]``
(about 90 s of CPU time).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from typing import Callable

import numpy as np

import wheelrail as wr

LEFT, RIGHT = 1, 0
JUMP_ANGLE = math.radians(30.0)
PAPER_PEAK = 0.14  # [s] Sugiyama & Suda 2009, Sec. 4: "reaches the maximum point around 0.14 s"
PAPER_JUMP = 0.105  # [s] same source: the contact point jumps to the flange around 0.105 s


# --- an isolated Hertz impact, independent of the library ---------------------------------


def restitution_hunt_crossley(c: float, h: float = 2e-4) -> float:
    """Coefficient of restitution of a Hertz + Hunt-Crossley impact, c = chi v0 [-].

    Scaled so that m x'' = -K x^1.5 (1 + chi x') becomes x'' = -x^1.5 (1 + c x') with x(0) = 0,
    x'(0) = 1: e depends on c alone (no force below zero, no adhesion). RK4 in numpy with a
    step of 2e-4 (the scaled impact lasts about 3.2; halving h changes e by < 1e-6).
    """

    def f(s: np.ndarray) -> np.ndarray:
        x, v = s
        force = max(x, 0.0) ** 1.5 * (1.0 + c * v)
        return np.array([v, -max(force, 0.0)])

    s = np.array([0.0, 1.0])
    t = 0.0
    while True:
        k1 = f(s)
        k2 = f(s + 0.5 * h * k1)
        k3 = f(s + 0.5 * h * k2)
        k4 = f(s + h * k3)
        sn = s + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
        if sn[0] < 0.0 and t > 0.1:
            return float(-(s[1] + (sn[1] - s[1]) * s[0] / (s[0] - sn[0])))
        if t > 100.0:  # c so large that the body never leaves (e = 0)
            return 0.0
        s = sn


def chi_lankarani_nikravesh(e: float, v0: float) -> float:
    """chi = 3 (1 - e^2) / (4 v0) [s/m] (Lankarani & Nikravesh 1990; for e near 1)."""
    return 3.0 * (1.0 - e * e) / (4.0 * v0)


def chi_hunt_crossley(e: float, v0: float) -> float:
    """chi = 3 (1 - e) / (2 v0) [s/m] (Hunt & Crossley 1975)."""
    return 3.0 * (1.0 - e) / (2.0 * v0)


def chi_flores(e: float, v0: float) -> float:
    """chi = 8 (1 - e) / (5 e v0) [s/m] (Flores, Machado, Silva & Martins 2011; all e)."""
    return 8.0 * (1.0 - e) / (5.0 * e * v0)


# --- variants ------------------------------------------------------------------------------


def config(mod: Callable[[dict], None] | None = None) -> wr.SimConfig:
    """The default scenario, edited through its JSON form (fields without a property)."""
    d = json.loads(wr.scenarios.flange_climb().to_json())
    if mod is not None:
        mod(d)
    return wr.SimConfig.from_json(json.dumps(d))


def hc(chi: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["contact"]["damping"] = {"model": "hunt_crossley", "factor": chi}

    return m


def constant(coefficient: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["contact"]["damping"] = {"model": "constant", "coefficient": coefficient}

    return m


def no_damping(d: dict) -> None:
    d["contact"]["damping"] = {"model": "none"}


def young(e_pa: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["contact"]["material"]["young"] = e_pa

    return m


def pitch_rate(w: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["initial"]["pitch_rate"] = w

    return m


def friction(mu: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["contact"]["friction"] = mu

    return m


def creep(**fields) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        if fields.get("model") == "kalker_linear":
            d["contact"]["creep"] = {"model": "kalker_linear"}
        else:
            d["contact"]["creep"].update(fields)

    return m


def tip_offset(offset: float) -> Callable[[dict], None]:
    """Right rail crown `offset` [m] on the field side of the flange tip (default 6 mm)."""

    def m(d: dict) -> None:
        lat = d["track"]["offsets"][RIGHT]["lateral"]
        lat["values"] = [v + (0.006 - offset) for v in lat["values"]]

    return m


def speed(v: float) -> Callable[[dict], None]:
    def m(d: dict) -> None:
        d["speed"] = v

    return m


# --- summaries -----------------------------------------------------------------------------


def summarise(res) -> dict:
    t = res.t
    angle = np.nan_to_num(res.contact_angle[:, LEFT], nan=0.0)
    load = np.nan_to_num(res.normal_force[:, LEFT], nan=0.0)
    idx = np.flatnonzero(angle > JUMP_ANGLE)
    t_jump = float(t[idx[0]]) if idx.size else float("nan")
    i_z = int(np.argmax(res.z))
    t_peak = float(t[i_z])
    start = t_jump if idx.size else 0.1
    air = load <= 0.0
    w02 = (t >= start) & (t <= 0.2)
    wpk = (t >= start) & (t <= t_peak)
    in_air = air & wpk
    flights = int(np.sum(in_air[1:] & ~in_air[:-1]))
    return {
        "jump": t_jump,
        "air_02": float(np.mean(air[w02])) if w02.any() else float("nan"),
        "air_peak": float(np.mean(air[wpk])) if wpk.any() else float("nan"),
        "flights": flights,
        "z_peak": float(res.z[i_z]),
        "t_peak": t_peak,
        "z_014": float(np.interp(PAPER_PEAK, t, res.z)),
        "max_angle": float(np.degrees(np.nanmax(res.contact_angle[:, LEFT]))),
        "wall": float(res.stats["wall_time"]),
    }


def approach_speed(cfg: wr.SimConfig) -> float:
    """Normal approach speed of the left flange at its first touch [m/s], from a run sampled
    every 0.1 ms (the flange impact lasts about 4 ms): the penetration's first difference."""
    d = json.loads(cfg.to_json())
    d["output_dt"] = 1e-4
    res = wr.simulate(wr.SimConfig.from_json(json.dumps(d)), mode="online", t_end=0.11)
    angle = np.nan_to_num(res.contact_angle[:, LEFT], nan=0.0)
    pen = np.nan_to_num(res.penetration[:, LEFT], nan=0.0)
    i = int(np.flatnonzero((angle > JUMP_ANGLE) & (pen > 0.0))[0])
    return float((pen[i + 1] - pen[i]) / (res.t[i + 1] - res.t[i]))


def plot_group(runs: list, title: str, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for i, (label, res, _) in enumerate(runs):
        ls = "-" if i < 10 else "--"
        ax[0].plot(res.t, res.z * 1e3, ls=ls, lw=1.1, label=label)
        ax[1].plot(res.t, np.degrees(res.contact_angle[:, LEFT]), ls=ls, lw=1.1)
    for a in ax:
        a.axvline(PAPER_JUMP, color="grey", lw=0.7, ls=":")
        a.axvline(PAPER_PEAK, color="k", lw=0.7, ls=":")
        a.grid(alpha=0.3)
    ax[0].set_ylabel("vertical displacement z [mm]")
    ax[1].set_ylabel("left contact angle [deg]\n(gaps: wheel in the air)")
    ax[1].set_xlabel("time [s]  (dotted: the paper's jump 0.105 s and peak 0.14 s)")
    ax[0].legend(fontsize=7, ncol=2, loc="upper left")
    ax[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_restitution(v0: float, path: str) -> list:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = np.concatenate([np.linspace(0.0, 1.0, 21)[1:], np.geomspace(1.2, 30.0, 16)])
    e_true = np.array([restitution_hunt_crossley(x) for x in c])
    e = np.linspace(0.05, 0.99, 95)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(c, e_true, "k-", lw=2, label="isolated Hertz + Hunt-Crossley impact (numpy RK4)")
    ax.plot(chi_lankarani_nikravesh(e, 1.0), e, "--", label="Lankarani & Nikravesh 1990")
    ax.plot(chi_hunt_crossley(e, 1.0), e, ":", label="Hunt & Crossley 1975")
    ax.plot(chi_flores(e, 1.0), e, "-.", label="Flores et al. 2011")
    ax.set_xscale("log")
    ax.set_xlim(0.02, 30)
    ax.set_ylim(0, 1)
    ax.set_xlabel(f"chi v0 [-]   (chi [s/m] = value / v0; v0 = {v0:.3f} m/s here)")
    ax.set_ylabel("coefficient of restitution e")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Which chi gives which e: formulas against the integrated impact", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    rows = []
    for ei in (0.2, 0.4, 0.6, 0.8, 0.9):
        rows.append(
            (
                ei,
                chi_lankarani_nikravesh(ei, 1.0),
                restitution_hunt_crossley(chi_lankarani_nikravesh(ei, 1.0)),
                chi_flores(ei, 1.0),
                restitution_hunt_crossley(chi_flores(ei, 1.0)),
            )
        )
    return rows


def fmt_row(group: str, label: str, s: dict) -> str:
    return (
        f"| {group} | {label} | {s['jump']:.4f} | {100 * s['air_02']:.0f} | "
        f"{100 * s['air_peak']:.0f} | {s['flights']} | {1e3 * s['z_peak']:.2f} | "
        f"{s['t_peak']:.4f} | {1e3 * s['z_014']:.2f} | {s['max_angle']:.1f} |"
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("docs", "figures"), help="figure folder")
    ap.add_argument("--t-end", type=float, default=0.3, help="end time [s] (default 0.3)")
    ap.add_argument("--table", help="also write the table to this file")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    t0 = time.perf_counter()

    base_cfg = config()
    v0 = approach_speed(base_cfg)
    base_damping = json.loads(base_cfg.to_json())["contact"]["damping"]
    lines = [
        f"default damping: {base_damping}",
        f"measured normal approach speed of the left flange at first touch: v0 = {v0:.3f} m/s",
        "",
        "restitution of an isolated Hertz + Hunt-Crossley impact (numpy RK4) for the chi of",
        "each formula (chi v0 given):",
        "| e wanted | LN chi v0 | e obtained | Flores chi v0 | e obtained |",
        "|---|---|---|---|---|",
    ]
    for row in plot_restitution(v0, os.path.join(args.out, "study_restitution.png")):
        lines.append("| {:.1f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |".format(*row))

    def run(mod, mode="online"):
        return wr.simulate(config(mod), mode=mode, t_end=args.t_end)

    base = run(None)
    rr = base.rolling_radius[0]
    v = base_cfg.speed
    # static tread contact of the left wheel: linearised stiffness 1.5 N / delta and the
    # critical damping of half the wheelset's mass on it
    n0, d0 = float(base.normal_force[0, LEFT]), float(base.penetration[0, LEFT])
    k_lin = 1.5 * n0 / d0
    d_crit = 2.0 * math.sqrt(k_lin * 0.5 * base_cfg.mass)
    lines += [
        "",
        f"static left tread contact: N = {n0 / 1e3:.2f} kN, delta = {d0 * 1e6:.1f} um, "
        f"k = 1.5 N/delta = {k_lin:.3e} N/m, critical D = 2 sqrt(k m/2) = {d_crit:.3e} N s/m",
        f"initial rolling radii (right, left) = {rr[0]:.5f}, {rr[1]:.5f} m",
    ]

    groups = {}
    e_list = (0.2, 0.4, 0.6, 0.8, 0.9)
    g = [(f"HC e={e} (Flores), chi={chi_flores(e, v0):.2f}", hc(chi_flores(e, v0))) for e in e_list]
    g += [(f"HC e={e} (LN), chi={chi_lankarani_nikravesh(e, v0):.2f}",
           hc(chi_lankarani_nikravesh(e, v0))) for e in (0.2, 0.8)]
    g += [("HC chi=10", hc(10.0)), ("HC chi=30", hc(30.0))]
    g += [(f"constant D = {z:g} D_crit = {z * d_crit:.2e}", constant(z * d_crit))
          for z in (0.05, 0.2, 0.5)]
    g += [("no damping", no_damping)]
    groups["damping"] = ("Normal damping law and value (online, 6 m/s, mu 0.6)", g,
                         "study_damping.png")
    groups["stiffness"] = (
        "Contact stiffness through Young's modulus (default damping)",
        [(f"E = {e / 1e9:.0f} GPa", young(e)) for e in (190e9, 209.92e9, 215e9)]
        + [("E = 105 GPa (sensitivity, not steel)", young(105e9)),
           ("E = 420 GPa (sensitivity, not steel)", young(420e9))],
        "study_stiffness.png",
    )
    groups["pitch_rate"] = (
        "Initial pitch rate of the axle (default damping)",
        [("V / mean radius (code)", None),
         (f"V / smaller radius {rr.min():.4f}", pitch_rate(v / rr.min())),
         (f"V / larger radius {rr.max():.4f}", pitch_rate(v / rr.max()))],
        "study_spin.png",
    )
    cr = [(f"mu = {mu}", friction(mu)) for mu in (0.3, 0.4, 0.5, 0.6)]
    cr += [("FASTSIM single flexibility", creep(flexibility="single")),
           ("FASTSIM elliptic bound", creep(bound="elliptic")),
           ("FASTSIM 20x20", creep(nx=20, ny=20)),
           ("Kalker linear (unsaturated)", creep(model="kalker_linear"))]
    cr += [(f"right rail {o * 1e3:.0f} mm from tip", tip_offset(o)) for o in (0.003, 0.009)]
    cr += [(f"speed {s:g} m/s", speed(s)) for s in (4.0, 8.0, 12.0)]
    cr += [("mu 0.6, chi=30 (no flights)", hc(30.0))]
    groups["climb"] = ("Climb rate: friction, creep model, lateral push, speed (default damping "
                       "unless said)", cr, "study_climb_rate.png")

    table = [
        "",
        "| group | variant | jump [s] | air jump-0.2 s [%] | air jump-peak [%] | flights | "
        "z peak [mm] | t peak [s] | z(0.14 s) [mm] | max angle [deg] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    table.append(fmt_row("default", "scenario default", summarise(base)))
    for key, (title, variants, fig) in groups.items():
        runs = []
        for label, mod in variants:
            try:
                res = base if mod is None else run(mod)
            except wr.WheelRailError as err:  # a variant that the model cannot run
                table.append(f"| {key} | {label} | failed: {type(err).__name__}: {err} |")
                continue
            s = summarise(res)
            runs.append((label, res, s))
            table.append(fmt_row(key, label, s))
        plot_group(runs, title, os.path.join(args.out, fig))

    # hybrid cross-check of the default and of a variant without flights
    for label, mod in (("default", None), ("chi=30", hc(30.0))):
        o = base if mod is None else run(mod)
        h = run(mod, mode="hybrid")
        dz = float(np.max(np.abs(o.z - h.z)))
        s = summarise(h)
        name = f"{label}: hybrid (max abs dz to online {dz * 1e3:.3f} mm)"
        table.append(fmt_row("hybrid", name, s))

    text = "\n".join(lines + table)
    text += f"\n\n(all runs online unless said, t_end = {args.t_end} s; " \
            f"study time {time.perf_counter() - t0:.0f} s)\n"
    print(text)
    if args.table:
        with open(args.table, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
