"""Manchester benchmark geometry: the rigid solver, the contact table and the on-line search
against each other, the benchmark's own profile files, and CONTACT's A-2.2 roll angles."""

from __future__ import annotations

import math
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

import wheelrail as wr

from .framework import CaseResult, Context, _pyplot, _save, close, flag, info, within
from .profiles import _manchester_profiles
from .references import MANCHESTER, PRR, PRW, REF_A22_ROLL


def _pair(wheel: Any, rail: Any, cant: float) -> Tuple[Any, Any]:
    ws = wr.Wheelset(wheel, nominal_radius=MANCHESTER["r0"], flange_back_spacing=MANCHESTER["fbs"])
    tr = wr.Track(rail, gauge=MANCHESTER["gauge"], cant=cant)
    return ws, tr


def _builtin_pair(ctx: Context) -> Tuple[Any, Any]:
    return ctx.cached("pair_builtin", lambda: _pair(wr.WheelProfile.builtin("S1002"),
                                                    wr.RailProfile.builtin("UIC60"),
                                                    MANCHESTER["cant"]))


def _file_pair(ctx: Context) -> Tuple[Any, Any]:
    def make() -> Tuple[Any, Any]:
        w, r = _manchester_profiles(ctx)
        return _pair(w, r, 0.0)

    return ctx.cached("pair_files", make)


def _rigid_series(ws: Any, tr: Any, ys: Any, yaw_per_m: float = 0.0) -> Dict[str, np.ndarray]:
    out: Dict[str, List[Any]] = {k: [] for k in ("y", "yaw", "z", "roll", "r", "delta", "s_wheel",
                                                  "cy", "cz", "gap2")}
    for y in ys:
        g = wr.rigid_contact(ws, tr, y=y, yaw=yaw_per_m * y)
        out["y"].append(y)
        out["yaw"].append(yaw_per_m * y)
        out["z"].append(g.z)
        out["roll"].append(g.roll)
        out["r"].append([g.right.rolling_radius, g.left.rolling_radius])
        out["delta"].append([g.right.contact_angle, g.left.contact_angle])
        out["s_wheel"].append([g.right.s_wheel, g.left.s_wheel])
        out["cy"].append([g.right.position[1], g.left.position[1]])
        out["cz"].append([g.right.position[2], g.left.position[2]])
        out["gap2"].append([g.right.second_gap, g.left.second_gap])
    return {k: np.asarray(v, dtype=float) for k, v in out.items()}


def _flange_jump(ws: Any, tr: Any, side: Any = "left") -> Tuple[Optional[float], List[Dict[str, Any]]]:
    """Lateral shift [m] of the contact jump onto the flange flank (contact angle after the jump
    > 60 deg), and all located jumps, for y = 0 to 10.5 mm, yaw 0."""
    curves = wr.geometry_curves(ws, tr, y=np.linspace(0.0, 0.0105, 421), yaw=0.0)
    jumps = curves.jumps(side)
    flank = [j for j in jumps if j["contact_angle_after"] > math.radians(60.0)]
    return (flank[0]["y"] if flank else None), jumps


def _geometry_table(series: Dict[str, np.ndarray]) -> Tuple[List[str], List[List[str]]]:
    header = ["y [mm]", "z [mm]", "roll [mrad]", "Δr = r_L − r_R [mm]", "r_R [mm]", "r_L [mm]",
              "δ_R [°]", "δ_L [°]", "s_w,R [mm]", "s_w,L [mm]", "Y_R [mm]", "Y_L [mm]"]
    body = []
    for i in range(len(series["y"])):
        r = series["r"][i]
        body.append([f"{series['y'][i] * 1e3:.1f}", f"{series['z'][i] * 1e3:.4f}",
                     f"{series['roll'][i] * 1e3:.4f}", f"{(r[1] - r[0]) * 1e3:.4f}",
                     f"{r[0] * 1e3:.4f}", f"{r[1] * 1e3:.4f}",
                     f"{math.degrees(series['delta'][i][0]):.3f}",
                     f"{math.degrees(series['delta'][i][1]):.3f}",
                     f"{series['s_wheel'][i][0] * 1e3:.3f}", f"{series['s_wheel'][i][1] * 1e3:.3f}",
                     f"{series['cy'][i][0] * 1e3:.3f}", f"{series['cy'][i][1] * 1e3:.3f}"])
    return header, body


def case_manchester_consistency(ctx: Context) -> CaseResult:
    res = CaseResult()
    ws, tr = _builtin_pair(ctx)
    ys = MANCHESTER["y"]
    rig = ctx.cached("series_builtin", lambda: _rigid_series(ws, tr, ys))
    table = ctx.cached("table_builtin", lambda: wr.ContactTable.generate(ws, tr, progress=False))
    ty = table.y
    dy = float(ty[1] - ty[0])
    # 1. The table at its nodes (the Manchester shifts are nodes of the default 0.1 mm axis).
    nodes = table.lookup_arrays(np.asarray(ys))
    node_dev = {
        "s_wheel": float(np.max(np.abs(nodes["s_wheel"] - rig["s_wheel"]))),
        "rolling radius": float(np.max(np.abs(nodes["rolling_radius"] - rig["r"]))),
        "contact angle": float(np.max(np.abs(nodes["contact_angle"] - rig["delta"]))),
        "z": float(np.max(np.abs(nodes["z"] - rig["z"]))),
        "roll": float(np.max(np.abs(nodes["roll"] - rig["roll"]))),
    }
    for k, v in node_dev.items():
        unit = "urad" if k in ("contact angle", "roll") else "um"
        res.rows.append(close(f"table at nodes vs rigid solver: max |Δ {k}|", v, 0.0, unit,
                              abs_tol=1e-9, ref_text="0 (rigid solver)"))
    # 2. Off-node: the quarter, centre and three-quarter points of every 0.1 mm cell with
    #    0 <= y < 10.5 mm (yaw 0); judged in tread cells (both wheels <= 5 deg at both corner
    #    nodes, not a jump cell).
    lo_nodes = ty[(ty > -1e-12) & (ty < 0.0105 - 1e-12)]
    corner_lo = table.lookup_arrays(lo_nodes)["contact_angle"]
    corner_hi = table.lookup_arrays(lo_nodes + dy)["contact_angle"]
    pts = np.concatenate([lo_nodes + q * dy for q in (0.25, 0.5, 0.75)])
    cell_tread = np.tile((np.max(corner_lo, axis=1) <= math.radians(5.0))
                         & (np.max(corner_hi, axis=1) <= math.radians(5.0)), 3)
    rm = _rigid_series(ws, tr, pts)
    look = table.lookup_arrays(pts)
    tread = cell_tread & ~np.any(look["jump"], axis=1)
    devs = {
        "s_wheel": (np.abs(look["s_wheel"] - rm["s_wheel"]).max(axis=1), 15e-6, "um"),
        "rolling radius": (np.abs(look["rolling_radius"] - rm["r"]).max(axis=1), 0.5e-6, "um"),
        "contact angle": (np.abs(look["contact_angle"] - rm["delta"]).max(axis=1), 5e-5, "urad"),
        "z": (np.abs(look["z"] - rm["z"]), 2e-8, "um"),
        "roll": (np.abs(look["roll"] - rm["roll"]), 2e-8, "urad"),
    }
    for k, (v, tol, unit) in devs.items():
        res.rows.append(close(f"table off-node, {int(tread.sum())} points in tread cells: "
                              f"max |Δ {k}|", float(v[tread].max()), 0.0, unit, abs_tol=tol,
                              ref_text="0 (rigid solver)"))
    for k in ("s_wheel", "rolling radius", "contact angle"):
        v, _, unit = devs[k]
        if (~tread).any():
            res.rows.append(info(f"table off-node, {int((~tread).sum())} points in flange or "
                                 f"jump cells: max |Δ {k}|", float(v[~tread].max()), unit=unit))
    # 3. The on-line search at the rigid poses finds the same points, touching.
    pen, ds, da, dr, counts = 0.0, 0.0, 0.0, 0.0, True
    online: List[List[Optional[Any]]] = []
    for i, y in enumerate(ys):
        c = wr.online_contact(ws, tr, y=y, z=rig["z"][i], roll=rig["roll"][i], yaw=0.0,
                              max_gap=1e-9)
        online.append([c.right[0] if len(c.right) == 1 else None,
                       c.left[0] if len(c.left) == 1 else None])
        for side, points in enumerate((c.right, c.left)):
            if len(points) != 1:
                counts = False
                continue
            p = points[0]
            pen = max(pen, abs(p.penetration))
            ds = max(ds, abs(p.s_wheel - rig["s_wheel"][i][side]))
            da = max(da, abs(p.contact_angle - rig["delta"][i][side]))
            dr = max(dr, abs(p.rolling_radius - rig["r"][i][side]))
    res.rows += [
        close("on-line search at the rigid pose: max |penetration|", pen, 0.0, "nm", abs_tol=1e-9,
              ref_text="0 (touching)"),
        close("on-line search vs rigid: max |Δ s_wheel|", ds, 0.0, "um", abs_tol=1e-8,
              ref_text="0 (rigid solver)"),
        close("on-line search vs rigid: max |Δ contact angle|", da, 0.0, "urad", abs_tol=1e-8,
              ref_text="0 (rigid solver)"),
        close("on-line search vs rigid: max |Δ rolling radius|", dr, 0.0, "um", abs_tol=1e-9,
              ref_text="0 (rigid solver)"),
        flag("on-line search: one contact point per wheel at every shift", counts),
    ]
    # The rigid pose lowered by d: to first order the penetration is d times the vertical
    # component of the contact normal (Eq. 6); the rest is second order in d.
    d, worst_rel, where = 10e-6, 0.0, ""
    for i, y in enumerate(ys):
        g = wr.rigid_contact(ws, tr, y=y, yaw=0.0)
        c = wr.online_contact(ws, tr, y=y, z=g.z - d, roll=g.roll, yaw=0.0)
        for side, (points, gp) in enumerate(((c.right, g.right), (c.left, g.left))):
            got = max((p.penetration for p in points), default=float("nan"))
            rel = abs(got / (d * gp.normal[2]) - 1.0)
            if not rel <= worst_rel:
                worst_rel, where = rel, f"y = {y * 1e3:.1f} mm, {('right', 'left')[side]} wheel"
    res.rows.append(close("on-line search at the rigid pose lowered by 10 µm: penetration vs "
                          "10 µm × n_z, max relative deviation", worst_rel, 0.0, "1",
                          abs_tol=1e-3, ref_text="0 (first-order geometry)", note=where))
    # 4. Where the flange contact starts.
    y_on, jumps = _flange_jump(ws, tr)
    if y_on is None:
        raise RuntimeError("no contact jump onto the flange flank found for y = 0 to 10.5 mm")
    ctx.cache["jumps_builtin"] = (y_on, jumps)
    fine = np.linspace(y_on - dy, y_on + dy, 4001)
    la = table.lookup_arrays(fine)["contact_angle"][:, 1]
    y_tab = float(fine[np.flatnonzero(la > math.radians(60.0))[0]])
    res.rows.append(close("flange contact onset: table vs rigid solver", y_tab, y_on, "mm",
                          abs_tol=0.5 * dy, diff_unit="um",
                          tol_text=f"±{0.5 * dy * 1e3:g} mm (half a table cell)"))
    for j in jumps:
        res.rows.append(info(f"rigid: left contact jump, δ {math.degrees(j['contact_angle_before']):.1f}° "
                             f"→ {math.degrees(j['contact_angle_after']):.1f}°", j["y"], unit="mm"))
    header, body = _geometry_table(rig)
    res.tables.append(("Rigid contact, built-in S1002 / UIC60 1:40 (case A-1, yaw 0; right wheel R, "
                       "left L; Y track lateral, + left)", header, body))

    def opt(p: Any, get: Callable[[Any], float], fmt: str) -> str:
        return "—" if p is None else format(get(p), fmt)

    side_by_side = []
    for i, y in enumerate(ys):
        on_r, on_l = online[i]
        dr_on = ("—" if on_r is None or on_l is None
                 else f"{(on_l.rolling_radius - on_r.rolling_radius) * 1e3:.4f}")
        side_by_side.append([
            f"{y * 1e3:.1f}",
            f"{(rig['r'][i][1] - rig['r'][i][0]) * 1e3:.4f}",
            f"{(nodes['rolling_radius'][i][1] - nodes['rolling_radius'][i][0]) * 1e3:.4f}", dr_on,
            f"{math.degrees(rig['delta'][i][1]):.3f}",
            f"{math.degrees(nodes['contact_angle'][i][1]):.3f}",
            opt(on_l, lambda p: math.degrees(p.contact_angle), ".3f"),
            f"{rig['roll'][i] * 1e3:.4f}", f"{nodes['roll'][i] * 1e3:.4f}",
            f"{rig['cy'][i][1] * 1e3:.3f}", f"{nodes['position'][i][1][1] * 1e3:.3f}",
            opt(on_l, lambda p: p.position[1] * 1e3, ".3f")])
    res.tables.append((
        "Side by side at the benchmark shifts (nodes of the table): rigid solver / table lookup / "
        "on-line search at the rigid pose", ["y [mm]", "Δr rigid [mm]", "Δr table", "Δr on-line",
                                              "δ_L rigid [°]", "δ_L table", "δ_L on-line",
                                              "roll rigid [mrad]", "roll table", "Y_L rigid [mm]",
                                              "Y_L table", "Y_L on-line"], side_by_side))
    res.notes.append(
        "Manchester contact benchmark set-up (Shackleton & Iwnicki 2008, via profiles.md): "
        "S1002 on UIC60 canted 1:40, gauge 1435 mm, flange back spacing 1360 mm, r0 = 460 mm, "
        "y = 0 to 10 mm in 0.5 mm steps, yaw 0 (case A-1). The rigid solver (`wr.rigid_contact`, "
        "Eq. 8), the default contact table (`wr.ContactTable.generate`, 241 × 21 over ±12 mm × "
        "±20 mrad, 0.1 mm cells) and the on-line Newton search (`wr.online_contact`, Eq. 5-6, at "
        "the rigid pose) are compared with each other. The rigid solver finds each wheel's "
        "point with the same surface search, so at the rigid pose the on-line search must "
        "return those points, touching; lowered by 10 µm, its penetration must be 10 µm times "
        "the vertical component of the contact normal, up to second-order terms (tolerance "
        "0.1 %). Off-node tolerances: those the table's "
        "own accuracy test sets for tread cells (a contact position to 15 µm, a rolling radius "
        "to 0.5 µm); in flange cells the hybrid method does not interpolate but only seeds the "
        "Newton search, so those errors are reported only. A lookup inside a jump cell takes "
        "the branch of the nearer node, so the table places the onset within half a cell.")
    res.notes.append(
        "Published results of the benchmark (Shackleton & Iwnicki, VSD 46, 2008) were not "
        "available here: no paper or page quoting its tables was found with the search tool, so "
        "the built-in geometry is compared with the benchmark's own profile files and with the "
        "roll angles CONTACT's example prescribes for case A-2.2 (next cases).")
    if ctx.figures:
        _manchester_figure(ctx, res)
    return res


def case_manchester_files(ctx: Context) -> CaseResult:
    res = CaseResult()
    ws, tr = _file_pair(ctx)
    bws, btr = _builtin_pair(ctx)
    ys = MANCHESTER["y"]
    f = _rigid_series(ws, tr, ys)
    b = ctx.cached("series_builtin", lambda: _rigid_series(bws, btr, ys))
    ctx.cache["series_files"] = f
    y_on_f, jumps_f = _flange_jump(ws, tr)
    y_on_b, jumps_b = ctx.cached("jumps_builtin", lambda: _flange_jump(bws, btr))
    if y_on_b is None:
        raise RuntimeError("no flange contact jump found with the built-in profiles")
    res.rows.append(close("flange contact onset (left wheel, yaw 0): files vs built-in", y_on_f,
                          y_on_b, "mm", abs_tol=0.1e-3, diff_unit="um"))
    tread_b = [j for j in jumps_b if j["contact_angle_after"] <= math.radians(60.0)]
    tread_f = [j for j in jumps_f if j["contact_angle_after"] <= math.radians(60.0)]
    for jb, jf in zip(tread_b, tread_f):
        res.rows.append(info(f"tread contact jump near {jb['y'] * 1e3:.2f} mm: files vs built-in",
                             jf["y"], jb["y"], "mm", diff_unit="um"))
    all_j = [j["y"] for j in jumps_b + jumps_f]
    away = np.array([min(abs(y - jy) for jy in all_j) > 0.2e-3 for y in ys])
    comp = (("Δr = r_L − r_R", (f["r"][:, 1] - f["r"][:, 0]) - (b["r"][:, 1] - b["r"][:, 0]), "um"),
            ("roll", f["roll"] - b["roll"], "urad"),
            ("left contact angle", f["delta"][:, 1] - b["delta"][:, 1], "mrad"),
            ("right contact angle", f["delta"][:, 0] - b["delta"][:, 0], "mrad"),
            ("left contact point Y", f["cy"][:, 1] - b["cy"][:, 1], "um"),
            ("right contact point Y", f["cy"][:, 0] - b["cy"][:, 0], "um"))
    for name, d, unit in comp:
        i = int(np.argmax(np.abs(d) * away))
        res.rows.append(info(f"files − built-in, {int(away.sum())} shifts ≥ 0.2 mm from a jump: "
                             f"max |Δ {name}|", float(abs(d[i])), unit=unit,
                             note=f"at y = {ys[i] * 1e3:.1f} mm"))
    big = [(jf["y"] - jb["y"]) for jb, jf in zip(tread_b, tread_f) if abs(jf["y"] - jb["y"]) > 0.05e-3]
    if big:
        res.deviations.append(
            "with the benchmark files the tread contact jumps move by up to "
            f"{max(abs(b_) for b_ in big) * 1e3:.2f} mm against the built-in profiles, and near "
            "them Δr, contact angles and positions differ accordingly (rail shoulders 40 µm "
            "apart, flat gap functions); the flange-contact onset agrees to "
            f"{abs(y_on_f - y_on_b) * 1e6:.0f} µm" if y_on_f is not None else "")
    header, body = _geometry_table(f)
    res.tables.append(("Rigid contact, Manchester files MBench_S1002_v3.prw / MBench_UIC60_v3.prr "
                       "(case A-1, yaw 0)", header, body))
    res.notes.append(
        "The same set-up from the benchmark's own profile files (rail pre-canted, so cant 0). "
        "Judged: where the flange contact starts, a well-conditioned quantity (the flange gap "
        "closes at a steep angle); the files differ from the built-ins by micrometres on the "
        "wheel flange and by a few tens of micrometres on the rail's gauge corner (profile case "
        "above), so the onset may move by a few tens of µm: tolerance 0.1 mm. The tread jumps "
        "(two nearly equal gap minima, a flat gap function) and the point-wise differences are "
        "reported only: there small profile differences move the contact point by tenths of a "
        "millimetre, and the rail file's shoulders are not the UIC60 definition's.")
    return res


def case_manchester_a22(ctx: Context) -> CaseResult:
    res = CaseResult()
    ws, tr = _file_pair(ctx)
    ys = MANCHESTER["y"]
    k = MANCHESTER["a22_yaw_per_m"]
    f = _rigid_series(ws, tr, ys, yaw_per_m=k)
    ctx.cache["series_a22"] = f
    bws, btr = _builtin_pair(ctx)
    b = _rigid_series(bws, btr, ys, yaw_per_m=k)
    ctx.cache["series_a22_builtin"] = b
    notes_y = []
    for i in range(1, len(ys)):
        ref = -REF_A22_ROLL[i]
        row = close(f"roll at y = {ys[i] * 1e3:.1f} mm, yaw = {k * ys[i] * 1e3:.1f} mrad",
                    f["roll"][i], ref, "urad", abs_tol=10e-6, rel_tol=0.02)
        if not row.passed:
            # The lateral shift at which our roll reaches the reference value, for the note.
            yy = np.linspace(ys[i] - 0.3e-3, ys[i] + 0.3e-3, 121)
            rr = np.array([wr.rigid_contact(ws, tr, y=v, yaw=k * v).roll for v in yy])
            j = int(np.argmin(np.abs(rr - ref)))
            row.note = f"our roll reaches it at y = {yy[j] * 1e3:.3f} mm"
            notes_y.append((ys[i], yy[j] - ys[i]))
        res.rows.append(row)
    # Where CONTACT's roll jumps (flange contact) and where ours does.
    yy = np.linspace(6.0e-3, 6.5e-3, 501)
    ang = np.array([wr.rigid_contact(ws, tr, y=v, yaw=k * v).left.contact_angle for v in yy])
    y_on = float(yy[np.flatnonzero(ang > math.radians(60.0))[0]])
    res.rows.append(within("flange contact onset (A-2.2, files): where CONTACT's roll jumps",
                           y_on, 6.0e-3, 6.5e-3, "mm", lo_open=True,
                           ref_text="(6.0, 6.5] mm (roll 0.63 → 4.38 mrad)"))
    res.rows.append(info("built-in profiles instead of the files: max |Δ roll| vs CONTACT",
                         float(np.max(np.abs(b["roll"] + np.asarray(REF_A22_ROLL)))), unit="urad"))
    res.notes.append(
        "Manchester benchmark case A-2.2 (yaw 2.4 mrad per mm of lateral shift) with the "
        "benchmark files: our rigid roll angle against the roll angles CONTACT's Manchester "
        "example prescribes for the 21 wheelset positions (eve70a/CONTACT, "
        "examples/mbench_a22_right.inp, mbench_a22_left.inp, test_mbench.f90, where the "
        "right wheel runs onto its flange; CONTACT's y points to the right, so its roll has the "
        "opposite sign for our mirrored shift). Where CONTACT or the benchmark took these values "
        "from is not stated there, and Shackleton & Iwnicki (2008) could not be consulted, so "
        "their method (rigid, 2-D or 3-D yaw treatment) is not known. Tolerance 10 µrad (a "
        "15 µm height difference across the 1.5 m contact spacing, the order of the profile "
        "representation differences) + 2 %.")
    if notes_y:
        yw, shift = max(notes_y, key=lambda t: abs(t[1]))
        i = int(round(yw / 0.5e-3))
        slope = (f["roll"][min(i + 1, len(ys) - 1)] - f["roll"][i]) / 0.5e-3
        roll0 = wr.rigid_contact(ws, tr, y=yw, yaw=0.0).roll
        res.notes.append(
            f"Does not agree: at y = {yw * 1e3:.1f} mm, {(yw - y_on) * 1e3:.2f} mm after the onset "
            f"of flange contact, where the roll rises by {slope * 1e3 * 1e-3:.1f} mrad per mm, "
            f"our roll reaches CONTACT's value {abs(shift) * 1e6:.0f} µm "
            f"{'earlier' if shift < 0 else 'later'} in y. The yaw moves our roll there by "
            f"{(f['roll'][i] - roll0) * 1e3:+.2f} mrad (ours at yaw 0: {roll0 * 1e3:.2f} mrad, at "
            f"{k * yw * 1e3:.1f} mrad: {f['roll'][i] * 1e3:.2f} mrad; CONTACT: "
            f"{-REF_A22_ROLL[i] * 1e3:.2f} mrad), so a different treatment of the yawed flange "
            "contact would explain it; CONTACT's example does not say how its roll angles were "
            "obtained.")
    return res


def _manchester_figure(ctx: Context, res: CaseResult) -> None:
    plt = _pyplot()
    ws, tr = _builtin_pair(ctx)
    y = np.linspace(0.0, 0.0105, 421)
    cb = wr.geometry_curves(ws, tr, y=y)
    table = ctx.cache.get("table_builtin")
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    ax[0, 0].plot(y * 1e3, cb.delta_r * 1e3, "C0", label="rigid solver, built-in")
    if table is not None:
        yl = np.linspace(0.0, 0.0105, 1051)
        lk = table.lookup_arrays(yl)
        ax[0, 0].plot(yl * 1e3, (lk["rolling_radius"][:, 1] - lk["rolling_radius"][:, 0]) * 1e3,
                      "C1", lw=0.8, ls="--", label="table lookup (0.1 mm cells)")
    rig = ctx.cache.get("series_builtin")
    if rig is not None:
        on = []
        for i, yy in enumerate(rig["y"]):
            c = wr.online_contact(ws, tr, y=yy, z=rig["z"][i], roll=rig["roll"][i], max_gap=1e-9)
            if len(c.left) == 1 and len(c.right) == 1:
                on.append((yy, c.left[0].rolling_radius - c.right[0].rolling_radius))
        if on:
            a = np.array(on)
            ax[0, 0].plot(a[:, 0] * 1e3, a[:, 1] * 1e3, "k+", ms=8, label="on-line search")
    ax[0, 1].plot(y * 1e3, np.degrees(cb.contact_angle[:, 1]), "C0", label="left (flange side)")
    ax[0, 1].plot(y * 1e3, np.degrees(cb.contact_angle[:, 0]), "C3", label="right")
    ax[1, 0].plot(y * 1e3, cb.roll * 1e3, "C0", label="ours, A-1 (yaw 0), built-in")
    ax[1, 1].plot(cb.contact_y[:, 1] * 1e3, y * 1e3, "C0", label="left, built-in")
    if ctx.data is not None and (ctx.data / PRW).is_file() and (ctx.data / PRR).is_file():
        fws, ftr = _file_pair(ctx)
        cf = wr.geometry_curves(fws, ftr, y=y)
        ax[0, 0].plot(y * 1e3, cf.delta_r * 1e3, "C2", lw=0.9, ls="--",
                      label="rigid solver, Manchester files")
        ax[0, 1].plot(y * 1e3, np.degrees(cf.contact_angle[:, 1]), "C2", lw=0.9, ls="--",
                      label="left, files")
        a22 = np.array([wr.rigid_contact(fws, ftr, y=v, yaw=2.4 * v).roll
                        for v in np.linspace(0, 0.0105, 211)])
        ax[1, 0].plot(np.linspace(0, 10.5, 211), a22 * 1e3, "C2", ls="--",
                      label="ours, A-2.2 (yaw 2.4 mrad/mm), files")
        ax[1, 0].plot(np.asarray(MANCHESTER["y"]) * 1e3, -np.asarray(REF_A22_ROLL) * 1e3, "ko",
                      ms=4, mfc="none", label="CONTACT example, A-2.2")
        ax[1, 1].plot(cf.contact_y[:, 1] * 1e3, y * 1e3, "C2", lw=0.9, ls="--",
                      label="left, files")
    ax[0, 0].set(xlabel="lateral shift y [mm]", ylabel="Δr = r_L − r_R [mm]",
                 title="Rolling radius difference")
    ax[0, 1].set(xlabel="lateral shift y [mm]", ylabel="contact angle [°]", title="Contact angles")
    ax[1, 0].set(xlabel="lateral shift y [mm]", ylabel="roll [mrad]", title="Wheelset roll")
    ax[1, 1].set(xlabel="left contact point, track Y [mm]", ylabel="lateral shift y [mm]",
                 title="Left contact point on the rail")
    ax[1, 1].invert_yaxis()
    for a in ax.flat:
        a.grid(alpha=0.3)
        a.legend(fontsize="small")
    fig.suptitle("Manchester benchmark set-up: S1002 / UIC60 1:40, gauge 1435, fbs 1360, r0 460 mm")
    fig.tight_layout()
    _save(ctx, res, fig, "manchester_geometry.png",
          "Manchester set-up: rigid solver, table and on-line search (built-in profiles), the "
          "benchmark files, and CONTACT's A-2.2 roll angles")
