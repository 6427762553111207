"""The paper's flange-climb example (Sugiyama & Suda 2009, Sec. 4, Fig. 7-9): the README's main job.

Runs the suspended wheelset in the hybrid, offline and online contact modes from one shared
contact table, prints a summary (jump to the flange, peak vertical displacement, peak contact
angle, peak L/V of the climbing wheel against Nadal's limit, wall time per mode, agreement of
hybrid and online) and writes into ``out/``:

- ``fig7_displacements.png``: lateral and vertical displacement of the wheelset (Fig. 7);
- ``fig8_left_contact.png``: lateral position of the left contact point and its contact
  angle (Fig. 8);
- ``fig9_wheel_rail_0.13s.png``: the left wheel and rail at 0.13 s, hybrid against offline
  (Fig. 9), and at the instant of the offline run's deepest true overlap;
- ``flange_climb_<mode>.h5`` (results with units and the configuration) and
  ``flange_climb_summary.txt``.

Usage: ``python examples/flange_climb.py [--t-end 0.2] [--out out] [--no-plots]``
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

import wheelrail as wr

LEFT, RIGHT = 1, 0
FLANGE_ANGLE = math.radians(65.0)


def nadal(delta: float, mu: float) -> float:
    """Nadal's flange-climb limit L/V = (tan d - mu) / (1 + mu tan d)."""
    t = math.tan(delta)
    return (t - mu) / (1.0 + mu * t)


def jump_time(res) -> float | None:
    """First time the left contact angle exceeds 30 deg (the tread-to-flange jump)."""
    a = res.contact_angle[:, LEFT]
    idx = np.flatnonzero(np.nan_to_num(a, nan=0.0) > math.radians(30.0))
    return float(res.t[idx[0]]) if idx.size else None


def summarise(res, mu: float) -> dict:
    i_z = int(np.nanargmax(res.z))
    lv = res.lv[:, LEFT]
    return {
        "mode": res.mode,
        "jump_time_s": jump_time(res),
        "peak_z_mm": float(res.z[i_z] * 1e3),
        "peak_z_time_s": float(res.t[i_z]),
        "peak_contact_angle_deg": float(np.degrees(np.nanmax(res.contact_angle[:, LEFT]))),
        "peak_lv": float(np.nanmax(lv)) if np.isfinite(lv).any() else float("nan"),
        "nadal_limit": nadal(FLANGE_ANGLE, mu),
        "max_penetration_mm": float(np.nanmax(res.penetration[:, LEFT]) * 1e3),
        "max_true_overlap_mm": float(np.nanmax(res.true_penetration[:, LEFT]) * 1e3),
        "wall_time_s": res.stats["wall_time"],
        "online_share": res.stats["online_share"],
        "contact_evaluations": res.stats["contact_evaluations"],
    }


def plots(runs: dict, cfg, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    styles = {"hybrid": ("C0", "-"), "online": ("k", ":"), "offline": ("C3", "--")}
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for mode, res in runs.items():
        c, ls = styles[mode]
        ax[0].plot(res.t, res.y * 1e3, color=c, ls=ls, label=mode)
        ax[1].plot(res.t, res.z * 1e3, color=c, ls=ls, label=mode)
    ax[0].set_ylabel("lateral displacement y [mm]")
    ax[1].set_ylabel("vertical displacement z [mm]")
    ax[1].set_xlabel("time [s]")
    ax[0].legend()
    ax[0].set_title("Wheelset displacements (cf. Fig. 7)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_displacements.png"), dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for mode, res in runs.items():
        c, ls = styles[mode]
        ax[0].plot(res.t, res.contact_y[:, LEFT] * 1e3, color=c, ls=ls, label=mode)
        ax[1].plot(res.t, np.degrees(res.contact_angle[:, LEFT]), color=c, ls=ls, label=mode)
    h = runs["hybrid"]
    on = h.online[:, LEFT]
    ax[1].fill_between(h.t, 0, 70, where=on, color="C0", alpha=0.08, step="mid",
                       label="hybrid on-line search")
    ax[1].axhline(np.degrees(cfg.angle_threshold), color="grey", lw=0.8)
    ax[0].set_ylabel("left contact point Y [mm]")
    ax[1].set_ylabel("left contact angle [deg]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend(loc="upper left")
    ax[0].set_title("Left wheel contact point and contact angle (cf. Fig. 8)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_left_contact.png"), dpi=130)
    plt.close(fig)

    # Fig. 9: the left wheel and rail at 0.13 s (the paper's instant) and, below, at the instant
    # of the offline run's deepest true overlap
    off = runs["offline"]
    t_worst = float(off.t[int(np.nanargmax(off.true_penetration[:, LEFT]))])
    fig, axes = plt.subplots(2, 2, figsize=(10, 8.5), sharey=True)
    for row, t_fig in enumerate((0.13, t_worst)):
        for a, mode in zip(axes[row], ("hybrid", "offline")):
            res = runs[mode]
            i = int(np.argmin(np.abs(res.t - t_fig)))
            sec = cfg.section("left", y=float(res.y[i]), z=float(res.z[i]),
                              roll=float(res.roll[i]), yaw=float(res.yaw[i]), x=float(res.x[i]))
            a.plot(sec["rail_y"] * 1e3, sec["rail_z"] * 1e3, color="k", label="rail")
            a.plot(sec["wheel_y"] * 1e3, sec["wheel_z"] * 1e3, color=styles[mode][0],
                   label="wheel")
            a.set_xlim(sec["rail_y"].min() * 1e3 - 15, sec["rail_y"].max() * 1e3 + 5)
            a.set_ylim(-40, 25)
            a.set_aspect("equal")
            a.set_title(f"{mode}, t = {res.t[i]:.4f} s: true overlap "
                        f"{res.true_penetration[i, LEFT] * 1e3:.2f} mm", fontsize=10)
            a.grid(alpha=0.3)
        axes[row][0].set_ylabel("track Z [mm]")
    for a in axes[1]:
        a.set_xlabel("track Y [mm]")
    axes[0][0].legend()
    fig.suptitle("Left wheel and rail at 0.13 s and at the offline run's deepest overlap "
                 "(cf. Fig. 9)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig9_wheel_rail_0.13s.png"), dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=0.2, help="end time [s] (default 0.2)")
    ap.add_argument("--out", default="out", help="output folder (default out/)")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)

    cfg = wr.scenarios.flange_climb()
    t0 = time.perf_counter()
    table = wr.simulation_table(cfg, progress=True)
    t_table = time.perf_counter() - t0
    runs = {}
    for mode in ("hybrid", "offline", "online"):
        runs[mode] = wr.simulate(cfg, mode=mode, t_end=args.t_end, table=table)
        runs[mode].save(os.path.join(args.out, f"flange_climb_{mode}.h5"))

    lines = [
        "Flange climb (Sugiyama & Suda 2009, Sec. 4) with documented stand-ins",
        f"speed {cfg.speed} m/s, friction {cfg.friction}, hybrid threshold "
        f"{math.degrees(cfg.angle_threshold):.1f} deg; contact table {table.shape} in {t_table:.2f} s",
        "",
        f"{'mode':8} {'jump [s]':>9} {'peak z [mm]':>12} {'at [s]':>7} {'max angle':>10} "
        f"{'max L/V':>8} {'Nadal':>6} {'max pen':>8} {'true ovl':>9} {'wall [s]':>9} {'on-line':>8}",
    ]
    for mode, res in runs.items():
        s = summarise(res, cfg.friction)
        jt = f"{s['jump_time_s']:.4f}" if s["jump_time_s"] is not None else "none"
        lines.append(
            f"{mode:8} {jt:>9} {s['peak_z_mm']:12.2f} {s['peak_z_time_s']:7.3f} "
            f"{s['peak_contact_angle_deg']:9.1f}d {s['peak_lv']:8.3f} {s['nadal_limit']:6.3f} "
            f"{s['max_penetration_mm']:7.3f}m {s['max_true_overlap_mm']:8.3f}m "
            f"{s['wall_time_s']:9.4f} {s['online_share']:8.2f}"
        )
    h, o = runs["hybrid"], runs["online"]
    lines += [
        "",
        f"hybrid vs online: max |dy| = {np.max(np.abs(h.y - o.y)) * 1e3:.4f} mm, "
        f"max |dz| = {np.max(np.abs(h.z - o.z)) * 1e3:.4f} mm",
        f"wall time: online / hybrid = {o.stats['wall_time'] / h.stats['wall_time']:.1f}x; "
        f"hybrid runs {args.t_end / h.stats['wall_time']:.0f}x faster than real time",
        "(pen = penetration the mode used; true ovl = deepest overlap of the surfaces found by "
        "the full on-line search at the recorded states; m = mm)",
    ]
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(args.out, "flange_climb_summary.txt"), "w") as f:
        f.write(text + "\n")
    if not args.no_plots:
        plots(runs, cfg, args.out)
        print(f"figures written to {args.out}/fig7_displacements.png, fig8_left_contact.png, "
              f"fig9_wheel_rail_0.13s.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
