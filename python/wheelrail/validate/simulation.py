"""Flange climb: Nadal and the paper's example (Sugiyama & Suda 2009, Sec. 4), and the hybrid
mode against the online mode."""

from __future__ import annotations

import math
from typing import Any, List, Optional, Tuple

import numpy as np

import wheelrail as wr

from .framework import (
    CaseResult, Context, _pyplot, _save, built_in, close, flag, info, tuned, within,
)
from .references import REF_NADAL, REF_PAPER, nadal


def _climb_setup(ctx: Context) -> Tuple[Any, Any]:
    def make() -> Tuple[Any, Any]:
        cfg = wr.scenarios.flange_climb()
        return cfg, wr.simulation_table(cfg)

    return ctx.cached("climb", make)


def _climb_run(ctx: Context, mode: Any, mu: Optional[float] = None) -> Any:
    cfg0, table = _climb_setup(ctx)

    def make() -> Any:
        cfg = wr.SimConfig.from_json(cfg0.to_json())
        if mu is not None:
            cfg.friction = mu
        cfg.output_dt = 1e-4
        return wr.simulate(cfg, mode=mode, t_end=0.2, table=table)

    return ctx.cached(f"climb_{mode}_{mu}", make)


def case_nadal_formula(ctx: Context) -> CaseResult:
    res = CaseResult()
    for d, mu, ref in REF_NADAL:
        res.rows.append(close(f"Nadal L/V at δ = {d:g}°, μ = {mu:g}", nadal(math.radians(d), mu),
                              ref, "1", abs_tol=5e-4, tol_text="±0.0005 (printed digits)"))
    src = ctx.source_row("test_vectors.md", ["65 deg, mu = 0.3: 1.122", "70 deg, mu = 0.36: 1.200"])
    if src:
        res.rows.append(src)
    res.notes.append("Checks the formula L/V = (tan δ − μ) / (1 + μ tan δ) used in the next case "
                     "against the two values of test_vectors.md (1.200 is the EN 14363 limit).")
    return res


NADAL_MU = (0.3, 0.4, 0.5, 0.6)
NADAL_NEAR = math.radians(2.0)


def case_nadal_simulation(ctx: Context) -> CaseResult:
    res = CaseResult()
    delta = math.radians(REF_PAPER["flange_angle_deg"])
    series = {}
    stats: List[Tuple[float, float]] = []
    for mu in NADAL_MU:
        r = _climb_run(ctx, "hybrid", mu)
        ang, lv = r.contact_angle[:, 1], r.lv[:, 1]
        near = np.isfinite(ang) & (np.abs(ang - delta) < NADAL_NEAR) & np.isfinite(lv)
        ref = nadal(delta, mu)
        m = float(np.max(lv[near])) if near.any() else float("nan")
        res.rows.append(close(f"μ = {mu:g}: max L/V of the left wheel, contact angle within 2° "
                              "of 65°", m, ref, "1", rel_tol=0.10,
                              note=f"{int(near.sum())} samples"))
        if near.any():
            res.rows.append(info(f"μ = {mu:g}: median L/V in those samples", float(np.median(lv[near])),
                                 ref))
        res.rows.append(info(f"μ = {mu:g}: peak wheelset lift z", float(np.nanmax(r.z)), unit="mm"))
        series[mu] = (r.t, lv, near)
        if near.any():
            stats.append((m / ref - 1.0, float(np.median(lv[near])) / ref - 1.0))
    res.notes.append(
        "The flange-climb scenario (Sugiyama & Suda 2009, Sec. 4, with the documented stand-in "
        "profiles: a 65° flange) run in the hybrid mode for t ≤ 0.2 s with the friction "
        "coefficient set to each μ (the rest unchanged); L/V is the lateral over the vertical "
        "force of the left (climbing) wheel, recorded every 0.1 ms while the wheel carries more "
        "than 10 % of its static load. Reference: Nadal's limit with δ = 65°. Nadal's formula is a "
        "quasi-static equilibrium with the whole friction force acting along the flange; in the "
        "simulation part of the friction goes to longitudinal creep and spin and the climb is "
        "dynamic, which raises the L/V a little: tolerance ±10 %."
        + (f" Measured: the maximum is {min(a for a, _ in stats) * 100:+.1f} to "
           f"{max(a for a, _ in stats) * 100:+.1f} % off Nadal's value, the median within "
           f"{max(abs(b) for _, b in stats) * 100:.1f} %." if stats else ""))
    if ctx.figures:
        plt = _pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
        mus = np.linspace(0.2, 0.7, 51)
        ax[0].plot(mus, [nadal(delta, m) for m in mus], "k", label="Nadal, δ = 65°")
        ax[0].plot(mus, [nadal(math.radians(70.0), m) for m in mus], "k:", label="Nadal, δ = 70°")
        for mu in NADAL_MU:
            t, lv, near = series[mu]
            if near.any():
                ax[0].plot(mu, np.max(lv[near]), "C3o")
                ax[0].plot(mu, np.median(lv[near]), "C0s", mfc="none")
            ax[1].plot(t[near], lv[near], ".", ms=2, label=f"μ = {mu:g}")
            ax[1].axhline(nadal(delta, mu), lw=0.8, color=ax[1].lines[-1].get_color())
        ax[0].plot([], [], "C3o", label="simulated max (contact angle 63-67°)")
        ax[0].plot([], [], "C0s", mfc="none", label="simulated median")
        ax[0].set(xlabel="friction coefficient μ", ylabel="L/V", title="Flange climb L/V against Nadal")
        ax[1].set(xlabel="time [s]", ylabel="L/V, left wheel in flange contact",
                  title="Simulated L/V (lines: Nadal)")
        for a in ax:
            a.grid(alpha=0.3)
            a.legend(fontsize="small")
        fig.tight_layout()
        _save(ctx, res, fig, "nadal.png", "L/V of the climbing wheel against Nadal's limit")
    return res


def case_flange_climb_modes(ctx: Context) -> CaseResult:
    res = CaseResult()
    h, o = (_climb_run(ctx, m) for m in ("hybrid", "online"))
    # Hybrid = online (the paper's claim for its method; ours shares the on-line search).
    # Tolerance 10 µm: well under the 0.1 mm scale of the climb; the achieved value is shown.
    res.rows.append(close("hybrid vs online: max |Δy|", float(np.max(np.abs(h.y - o.y))), 0.0, "um",
                          abs_tol=10e-6, ref_text="0 (online mode)"))
    res.rows.append(close("hybrid vs online: max |Δz|", float(np.max(np.abs(h.z - o.z))), 0.0, "um",
                          abs_tol=10e-6, ref_text="0 (online mode)"))
    fl = np.nan_to_num(h.contact_angle[:, 1], nan=0.0) > math.radians(5.0)
    res.rows.append(flag("hybrid: every left-wheel flange contact (angle > 5°) used the on-line "
                         "search", bool(np.all(h.online[fl, 1])) and bool(fl.any()),
                         ref_text="yes (the switching rule)"))
    both = np.all(h.online, axis=1)
    one = np.any(h.online, axis=1) & ~both
    res.rows.append(info("hybrid: samples with exactly one wheel on-line", float(one.sum()),
                         note=f"both on-line: {int(both.sum())} of {len(h.t)}"))
    ok = np.isfinite(h.penetration[:, 1])
    res.rows.append(close("hybrid: max |penetration used − true overlap|, left wheel",
                          float(np.max(np.abs(h.penetration[ok, 1] - h.true_penetration[ok, 1]))),
                          0.0, "um", abs_tol=1e-6, ref_text="0"))
    res.notes.append(
        "Internal consistency, not validation: the hybrid mode against the online mode of the "
        "same code (both use the same on-line search and the same contact forces), in the "
        "flange-climb scenario of the case above. The flag row checks the switching rule, "
        "which holds by construction when a wheelset-wide rule sends both wheels on-line.")
    return res


def _jump_time(r: Any) -> Optional[float]:
    a = np.nan_to_num(r.contact_angle[:, 1], nan=0.0)
    idx = np.flatnonzero(a > math.radians(30.0))
    return float(r.t[idx[0]]) if idx.size else None


def case_flange_climb(ctx: Context) -> CaseResult:
    res = CaseResult()
    h, o, f = (_climb_run(ctx, m) for m in ("hybrid", "online", "offline"))
    p = REF_PAPER
    tj = _jump_time(h)
    # Tuned: the scenario's speed and friction were chosen so that the jump falls near the
    # paper's 0.105 s (scenarios.flange_climb), so agreement here is no validation.
    res.rows.append(tuned("jump of the left contact to the flange (contact angle > 30°)",
                          tj if tj is not None else float("nan"), p["jump_time"], "s",
                          diff_unit="ms", note="speed and friction tuned for it"))
    iz = int(np.nanargmax(h.z))
    peak_row = close("time of the peak vertical displacement z", float(h.t[iz]),
                     p["peak_z_time"], "s", abs_tol=0.01, diff_unit="ms",
                     note="highest z within the paper's 0.2 s window: ours is the top of a bounce and "
                          "z keeps rising after 0.2 s (peak 0.23 s in a 0.3 s run, "
                          "docs/flange_climb_study.md)")
    res.rows.append(peak_row)
    # Built in: the stand-in profile's flange was drawn at the paper's 65 deg, so a contact on
    # the flange flank has that angle by construction.
    res.rows.append(built_in("peak left contact angle", float(np.nanmax(h.contact_angle[:, 1])),
                             math.radians(p["flange_angle_deg"]), "deg",
                             ref_text="65 ° (up to the flange angle)",
                             note="the stand-in flange is made at 65°"))
    res.rows.append(info("peak vertical displacement z", float(h.z[iz]), unit="mm"))
    if tj is not None:
        after = h.t > tj
        zz = h.z[after]
        loc = np.flatnonzero((zz[1:-1] > zz[:-2]) & (zz[1:-1] >= zz[2:]) & (zz[1:-1] > 1e-3))
        if loc.size:
            res.rows.append(info("first local maximum of z after the jump (> 1 mm): time",
                                 float(h.t[after][loc[0] + 1]), p["peak_z_time"], "s",
                                 diff_unit="ms", note=f"z = {zz[loc[0] + 1] * 1e3:.2f} mm"))
    # Offline: the paper's failure (Fig. 9).
    ff = np.nan_to_num(f.contact_angle[:, 1], nan=0.0) > math.radians(5.0)
    okf = ff & np.isfinite(f.penetration[:, 1])
    err = float(np.max(f.penetration[okf, 1] - f.true_penetration[okf, 1])) if okf.any() else float("nan")
    res.rows.append(within("offline: max (penetration used − true overlap) in flange contact",
                           err, 0.05e-3, None, "mm",
                           ref_text="wrong flange contact (Fig. 9): ≥ 0.05 mm",
                           tol_text="≥ 0.05 mm (the static tread penetration)"))
    unseen = ~np.isfinite(f.penetration[:, 1]) | (f.n_contacts[:, 1] == 0)
    hidden = float(np.max(f.true_penetration[unseen, 1])) if unseen.any() else 0.0
    t_hidden = float(f.t[unseen][int(np.argmax(f.true_penetration[unseen, 1]))]) if unseen.any() else float("nan")
    res.rows.append(within("offline: max true overlap while the mode sees no left contact",
                           hidden, 0.05e-3, None, "mm",
                           ref_text="interpenetration (Fig. 9): ≥ 0.05 mm", tol_text="≥ 0.05 mm",
                           note=f"at t = {t_hidden:.4f} s"))
    i13 = int(np.argmin(np.abs(f.t - p["fig9_time"])))
    j13 = int(np.argmin(np.abs(h.t - p["fig9_time"])))
    fig9_row = within("offline at 0.13 s: true overlap of the left wheel and rail",
                      float(f.true_penetration[i13, 1]), 0.05e-3, None, "mm",
                      ref_text="interpenetrating (Fig. 9): ≥ 0.05 mm", tol_text="≥ 0.05 mm")
    res.rows.append(fig9_row)
    res.rows.append(within("hybrid at 0.13 s: wheelset lifted (climbing, Fig. 9)",
                           float(h.z[j13]), 1e-3, None, "mm", ref_text="climbing: z ≥ 1 mm"))
    res.rows += [
        info("offline: peak z", float(np.nanmax(f.z)), unit="mm"),
        info("offline at 0.13 s: z", float(f.z[i13]), unit="mm"),
        info("offline: max true overlap", float(np.nanmax(f.true_penetration[:, 1])), unit="mm"),
        info("hybrid: max true overlap", float(np.nanmax(h.true_penetration[:, 1])), unit="mm"),
        info("offline: min y after the jump", float(np.min(f.y[f.t > (tj or 0.0)])), unit="mm"),
        info("wall time of the hybrid run", h.stats["wall_time"], unit="s",
             note=f"online {o.stats['wall_time']:.3f} s, offline {f.stats['wall_time']:.3f} s; "
                  "timings vary with the machine"),
    ]
    res.notes.append(
        "The paper's example (Sugiyama & Suda 2009, Sec. 4, Figs. 7-9) with the documented "
        "stand-ins of `wr.scenarios.flange_climb()` (JP1067 stand-in profiles with a 65° flange, "
        "speed 6 m/s and friction 0.6 tuned so that the jump happens near 0.105 s), t ≤ 0.2 s, "
        "output every 0.1 ms. References are the paper's text: the jump 'around 0.105 s', the "
        "peak of the vertical displacement 'around 0.14 s', the contact angle 'up to the flange "
        "angle (65 degree)', and Fig. 9: at 0.13 s the off-line-only run shows the wheel "
        "interpenetrating the rail without climbing. The peak time is judged to the precision "
        "of the statement (±10 ms). Not counted: the jump time (the scenario's speed and "
        "friction were tuned to it) and the 65° peak contact angle (built into the stand-in "
        "flange). The agreement of the hybrid with the online mode is an internal consistency "
        "check (case flange_climb_modes).")
    bad = []
    if not peak_row.passed:
        bad.append(
            "our wheelset climbs in a series of flange impacts and short flights, and z keeps "
            f"rising after the paper's 0.14 s: it peaks at {h.t[iz]:.3f} s "
            f"({h.z[iz] * 1e3:.1f} mm). The paper's profiles, speed and friction are not "
            "published; the stand-in scenario was tuned for the jump time only")
    if not fig9_row.passed:
        bad.append(
            "the offline-only run fails, as in the paper, but differently: in flange contact its "
            f"table-based penetration is up to {err * 1e3:.2f} mm larger than the true overlap, "
            "the excess normal force throws the wheelset up and back toward the track centre, "
            f"and at 0.13 s its wheel is {'off the rail' if f.true_penetration[i13, 1] <= 0 else 'barely in contact'} "
            f"(true overlap {f.true_penetration[i13, 1] * 1e3:.2f} mm) instead of sunk into it. "
            + (f"It does miss real overlap, but briefly: at most {hidden * 1e3:.2f} mm, at "
               f"{t_hidden:.4f} s, while it sees no contact at all" if hidden > 0.0 else
               "It never misses real overlap: whenever it sees no left contact, the on-line "
               "search finds none either"))
    if bad:
        res.notes.append("Does not agree: " + "; ".join(f"({i + 1}) {b}" for i, b in enumerate(bad))
                         + ".")
    if ctx.figures:
        plt = _pyplot()
        fig, ax = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
        styles = {"hybrid": ("C0", "-"), "online": ("k", ":"), "offline": ("C3", "--")}
        for mode, r in (("hybrid", h), ("online", o), ("offline", f)):
            c, ls = styles[mode]
            ax[0, 0].plot(r.t, r.y * 1e3, color=c, ls=ls, label=mode)
            ax[1, 0].plot(r.t, r.z * 1e3, color=c, ls=ls, label=mode)
            ax[0, 1].plot(r.t, np.degrees(r.contact_angle[:, 1]), color=c, ls=ls, lw=0.8,
                          label=mode)
        ax[1, 1].plot(f.t, f.penetration[:, 1] * 1e3, "C3", lw=0.8, label="offline: penetration used")
        ax[1, 1].plot(f.t, f.true_penetration[:, 1] * 1e3, "k", lw=0.8, label="offline: true overlap")
        ax[1, 1].plot(h.t, h.true_penetration[:, 1] * 1e3, "C0", lw=0.8, alpha=0.6,
                      label="hybrid: true overlap")
        for a in ax.flat:
            a.axvline(p["jump_time"], color="grey", lw=0.8, ls="--")
            a.grid(alpha=0.3)
            a.legend(fontsize="small")
        ax[1, 0].axvline(p["peak_z_time"], color="C2", lw=0.8, ls="--")
        ax[1, 0].text(p["peak_z_time"], 0.5, " paper: peak z", color="C2", fontsize="small")
        ax[0, 1].axhline(65.0, color="grey", lw=0.8)
        ax[0, 0].set(ylabel="lateral displacement y [mm]", title="cf. Fig. 7 (grey: paper's jump 0.105 s)")
        ax[1, 0].set(ylabel="vertical displacement z [mm]", xlabel="time [s]")
        ax[0, 1].set(ylabel="left contact angle [°]", title="cf. Fig. 8")
        ax[1, 1].set(ylabel="left wheel [mm]", xlabel="time [s]", title="cf. Fig. 9: overlap")
        fig.tight_layout()
        _save(ctx, res, fig, "flange_climb.png",
              "The paper's flange-climb example: hybrid, online and offline runs")
    return res
