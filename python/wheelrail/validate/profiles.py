"""Profiles: S1002 and UIC60 against their definitions, and the Manchester benchmark's profile
files against the built-ins."""

from __future__ import annotations

import math
from typing import Any, Callable, Tuple

import numpy as np

import wheelrail as wr

from .framework import CaseResult, Context, _pyplot, _save, close, info
from .references import MANCHESTER, PRR, PRW, REF_GAUGE_POINT_FILE, REF_S1002, REF_UIC60


def case_profile_s1002(ctx: Context) -> CaseResult:
    res = CaseResult()
    w = wr.WheelProfile.builtin("S1002")
    for s_txt, f_txt in REF_S1002:
        v = float(w.eval(float(s_txt) * 1e-3))
        res.rows.append(close(f"F({s_txt} mm)", v, float(f_txt) * 1e-3, "mm", abs_tol=1e-6,
                              diff_unit="um"))
    res.rows.append(close("flange angle", w.flange_angle, math.radians(70.0), "deg",
                          abs_tol=math.radians(0.01), note="straight flank BE = tan 70°"))
    res.rows.append(close("flange back", w.flange_back, -0.070, "mm", abs_tol=1e-9,
                          diff_unit="um"))
    src = ctx.source_row("profiles.md", [f"F({s}) = {f}" for s, f in REF_S1002])
    if src:
        res.rows.append(src)
    res.notes.append(
        "EN 13715 / UIC 510-2 S1002 check values F(S) of profiles.md, printed to 1 µm (so up to "
        "0.5 µm of rounding); tolerance 1 µm. The built-in is a cubic spline through the "
        "standard's sections.")
    return res


def case_profile_uic60(ctx: Context) -> CaseResult:
    res = CaseResult()
    r = wr.RailProfile.builtin("UIC60")
    sym = 0.0
    for x_mm, d_txt in REF_UIC60:
        d = float(d_txt) * 1e-3
        ulp = 10.0 ** -(len(d_txt.split(".")[1])) * 1e-3
        zp, zm = float(r.eval(x_mm * 1e-3)), float(r.eval(-x_mm * 1e-3))
        sym = max(sym, abs(zp - zm))
        res.rows.append(close(f"depth d({x_mm:g} mm)", -zp, d, "mm", abs_tol=ulp, diff_unit="nm",
                              tol_text=f"±{ulp * 1e9:g} nm (last printed digit)"))
    res.rows.append(close("symmetry max |z(x) − z(−x)| at those x", sym, 0.0, "mm", abs_tol=1e-12,
                          diff_unit="nm"))
    res.rows.append(close("crown radius", r.crown_radius, 0.300, "mm", rel_tol=1e-6,
                          diff_unit="um"))
    src = ctx.source_row("profiles.md", ["d(10) = 0.16671", "d(20) = 1.11041", "d(30) = 3.98447",
                                         "d(35) = 9.91085", "0.174404", "2.302524",
                                         "(36.000000, 14.303753)"])
    if src:
        res.rows.append(src)
    res.notes.append(
        "UIC60 (60E1) head from R300/R80/R13 arcs and a 1:20 flank, depths below the crown from "
        "profiles.md: the check values (5 decimals) and the arc joints (6 decimals); tolerance one "
        "unit of the last printed digit. Both sides are evaluated.")
    return res


def _uncant(cant: float, crown: float = 0.300) -> Callable[[np.ndarray, np.ndarray], Tuple[np.ndarray, np.ndarray]]:
    """Map a point of a rail canted by tan(th) = cant toward the gauge side, origin on its
    highest point (the Manchester rail file's frame), back to the uncanted rail frame."""
    th = math.atan(cant)
    c, s = math.cos(th), math.sin(th)
    top = (crown * s, -crown + crown * c)  # crown-arc point whose normal becomes vertical
    t = (top[0] * c - top[1] * s, top[0] * s + top[1] * c)

    def back(y: np.ndarray, z: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        y2, z2 = y + t[0], z + t[1]
        return y2 * c + z2 * s, -y2 * s + z2 * c

    return back


def _manchester_profiles(ctx: Context) -> Tuple[Any, Any]:
    return ctx.cached("mbench_profiles", lambda: (
        wr.WheelProfile.from_file(ctx.path(PRW), flange_back=-0.070),
        wr.RailProfile.from_file(ctx.path(PRR))))


def case_profile_manchester(ctx: Context) -> CaseResult:
    res = CaseResult()
    fw, fr = _manchester_profiles(ctx)
    w = wr.WheelProfile.builtin("S1002")
    lo = max(w.range[0], fw.range[0])
    knots = fw.s[(fw.s >= lo) & (fw.s <= w.range[1])]
    dpts = np.abs(w.eval(knots) - fw.f[(fw.s >= lo) & (fw.s <= w.range[1])])
    res.rows.append(close("wheel file points vs built-in S1002: max |ΔF|", float(dpts.max()), 0.0,
                          "um", abs_tol=0.5e-6, ref_text="0 (file = EN 13715 to 1.6e-6 mm)",
                          note=f"{knots.size} points"))
    s = np.linspace(-0.026, 0.060, 20001)
    tread = float(np.max(np.abs(fw.eval(s) - w.eval(s))))
    res.rows.append(close("wheel file spline vs built-in, tread [−26, 60] mm: max |ΔF|", tread,
                          0.0, "um", abs_tol=1e-6))
    s = np.linspace(lo, -0.026, 20001)
    d = fw.eval(s) - w.eval(s)
    normal = float(np.max(np.abs(d) / np.sqrt(1.0 + w.slope(s) ** 2)))
    res.rows.append(close("wheel file spline vs built-in, flange [−69.5, −26] mm: max normal "
                          "distance", normal, 0.0, "um", abs_tol=10e-6))
    vertical = float(np.max(np.abs(d)))
    at_v = float(s[int(np.argmax(np.abs(d)))])
    res.rows.append(info("  (same, vertical)", vertical, unit="um",
                         note=f"at s = {at_v * 1e3:.2f} mm, steep flange back"))
    dims_f, dims_b = fw.dimensions(), w.dimensions()
    for key, label in (("flange_height", "flange height"), ("flange_thickness", "flange thickness Sd"),
                       ("qr", "qR")):
        res.rows.append(close(f"wheel file {label} vs built-in", dims_f[key], dims_b[key], "mm",
                              abs_tol=5e-6, diff_unit="um"))
    # Rail: gauge point (profiles.md) and the shape against the built-in head canted 1:40.
    res.rows.append(close("rail file gauge point (14 mm below the top)", fr.gauge_point,
                          REF_GAUGE_POINT_FILE, "mm", abs_tol=2.5e-6, diff_unit="um"))
    top_s, top_z = fr.top
    res.rows.append(close("rail file: highest point at the origin, z", top_z, 0.0, "mm",
                          abs_tol=1e-9, diff_unit="um"))
    res.rows.append(info("rail file: highest point at the origin, s", top_s, 0.0, "mm",
                         diff_unit="um"))
    back = _uncant(MANCHESTER["cant"])
    u60 = wr.RailProfile.builtin("UIC60")
    ys = np.linspace(fr.range[0], fr.range[1], 40001)
    uy, uz = back(ys, fr.eval(ys))
    ok = (uy > u60.range[0]) & (uy < u60.range[1])
    uy, uz = uy[ok], uz[ok]
    dz = uz - u60.eval(uy)
    dn = np.abs(dz) / np.sqrt(1.0 + u60.slope(uy) ** 2)
    ax = np.abs(uy)
    regions = (("crown R300", ax <= 10.228e-3), ("shoulder R80", (ax > 10.228e-3) & (ax <= 26.0265e-3)),
               ("gauge corner R13", (ax > 26.0265e-3) & (ax <= 36e-3)), ("flank 1:20", ax > 36e-3))
    rail_dev = {}
    for name, m in regions:
        if m.any():
            rail_dev[name] = float(dn[m].max())
            res.rows.append(info(f"rail file vs built-in UIC60 canted 1:40, {name}: max normal "
                                 "distance", rail_dev[name], unit="um"))
    ctx.cache["profile_devs"] = {"wheel_flange_normal": normal, "rail": rail_dev}
    if max(rail_dev.values(), default=0.0) > 10e-6:
        res.deviations.append(
            "the Manchester rail file MBench_UIC60_v3.prr is not the UIC60 head of profiles.md "
            f"canted 1:40: up to {max(rail_dev.values()) * 1e6:.0f} µm normal to the surface on "
            "the shoulders and gauge corner (crown within "
            f"{rail_dev.get('crown R300', float('nan')) * 1e6:.2g} µm); the built-in matches "
            "profiles.md's check depths to nanometres, so the difference is the file's")
    # The gauge point by linear interpolation between the file's points, for the note.
    ks, kf = fr.s, fr.f
    gauge_side = np.flatnonzero((ks[:-1] < 0) & ((kf[:-1] + 0.014) * (kf[1:] + 0.014) <= 0))
    g_lin = float("nan")
    if gauge_side.size:
        i = int(gauge_side[-1])
        g_lin = float(ks[i] + (ks[i + 1] - ks[i]) * (-0.014 - kf[i]) / (kf[i + 1] - kf[i]))
    spacing = float(np.max(np.diff(fw.s[fw.s < -0.060]))) if np.any(fw.s < -0.060) else float("nan")
    if ctx.figures:
        plt = _pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(12, 4.2))
        sw = np.linspace(lo, 0.060, 40001)
        dw = fw.eval(sw) - w.eval(sw)
        ax[0].plot(sw * 1e3, dw * 1e6, "C0", lw=0.8, label="vertical ΔF")
        ax[0].plot(sw * 1e3, dw / np.sqrt(1.0 + w.slope(sw) ** 2) * 1e6, "C1", lw=0.8,
                   label="normal to the profile")
        ax[0].set(xlabel="wheel s [mm] (flange at negative s)", ylabel="file − built-in [µm]",
                  title="MBench_S1002_v3.prw − built-in S1002")
        ax[1].plot(uy * 1e3, np.sign(dz) * dn * 1e6, "C0", lw=0.8)
        for xb in (10.228, 26.0265, 36.0):
            for sg in (-1, 1):
                ax[1].axvline(sg * xb, color="grey", lw=0.6, ls=":")
        ax[1].set(xlabel="rail x, uncanted [mm] (gauge side negative)",
                  ylabel="file − built-in, normal [µm]",
                  title="MBench_UIC60_v3.prr − built-in UIC60 canted 1:40")
        for a in ax:
            a.grid(alpha=0.3)
        ax[0].legend(fontsize="small")
        fig.tight_layout()
        _save(ctx, res, fig, "manchester_profiles.png",
              "The Manchester benchmark profile files against the built-in S1002 and UIC60 "
              "(right: dotted lines at the R300/R80/R13/flank joints)")
    src = ctx.source_row("profiles.md", ["1.6e-6 mm", "-43.031 mm"])
    if src:
        res.rows.append(src)
    res.notes.append(
        "Manchester benchmark files from the CONTACT repository (`MBench_S1002_v3.prw` read with "
        "its flange back at −70 mm; `MBench_UIC60_v3.prr`, pre-canted 1:40, origin at its highest "
        "point). profiles.md states the wheel file equals the EN 13715 definition to 1.6e-6 mm, "
        "so its points must lie on the built-in within the built-in's 0.5 µm spline budget; "
        "between points the file's own spline is compared (its point spacing of up to "
        f"{spacing * 1e3:.2f} mm next to the flange back costs {vertical * 1e6:.1f} µm "
        f"vertically on the steep back, {normal * 1e6:.1f} µm normal to it; tolerance 10 µm "
        "normal). The gauge point is quoted to 3 decimals; linear interpolation between the "
        f"file's points gives {g_lin * 1e3:.4f} mm, the spline through them "
        f"{fr.gauge_point * 1e3:.4f} mm on this steep face, hence ±2.5 µm.")
    res.notes.append(
        "Not judged (no agreement is stated for it): the rail file is not exactly the UIC60 head "
        "of profiles.md canted 1:40. Mapped back to the uncanted frame, its crown agrees to "
        f"{rail_dev.get('crown R300', float('nan')) * 1e6:.2g} µm, but its shoulders (R80) differ "
        f"by up to {rail_dev.get('shoulder R80', float('nan')) * 1e6:.0f} µm normal to the "
        "surface and its gauge corner (R13) by up to "
        f"{rail_dev.get('gauge corner R13', float('nan')) * 1e6:.0f} µm; this is why the built-in "
        "and file geometries below differ where the contact sits on the shoulder.")
    return res
