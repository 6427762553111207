"""Contact mechanics: Hertz, Kalker's coefficients and linear theory, FASTSIM against CONTACT
and its grid convergence."""

from __future__ import annotations

import csv
from typing import Any, Dict, Tuple

import numpy as np

import wheelrail as wr

from .framework import CaseResult, Context, _pyplot, _save, close, info
from .references import MATERIAL, REF_FASTSIM, REF_HERTZ, REF_KALKER_CONTACT, _fastsim


def case_hertz(ctx: Context) -> CaseResult:
    r = REF_HERTZ
    res = CaseResult()
    h = wr.hertz(A=r["A"], B=r["B"], normal_force=r["N"], young=MATERIAL["E"],
                 poisson=MATERIAL["nu"])
    tol = r["rel_tol"]
    res.rows += [
        close("semi-axis a (rolling direction)", h.a, r["a"], "mm", rel_tol=tol, diff_unit="um"),
        close("semi-axis b (lateral)", h.b, r["b"], "mm", rel_tol=tol, diff_unit="um"),
        close("penetration δ", h.penetration, r["penetration"], "mm", rel_tol=tol, diff_unit="um"),
        close("peak pressure p_max", h.p_max, r["p_max"], "MPa", rel_tol=tol),
        close("Hertz constant K = N/δ^1.5", h.hertz_constant, r["K"], "N/m^1.5", rel_tol=tol),
    ]
    # Circle limit A = B (Johnson ch. 4): a^3 = 3N / (4 E* (A+B)), delta = a^2 (A+B).
    estar = MATERIAL["E"] / (2.0 * (1.0 - MATERIAL["nu"] ** 2))
    n, c = 10e3, 1.0
    hc = wr.hertz(A=c, B=c, normal_force=n, young=MATERIAL["E"], poisson=MATERIAL["nu"])
    a_ref = (3.0 * n / (4.0 * estar * 2.0 * c)) ** (1.0 / 3.0)
    res.rows += [
        close("circle A = B = 1 1/m, N = 10 kN: radius a", hc.a, a_ref, "mm", rel_tol=1e-9,
              diff_unit="nm"),
        close("circle: penetration δ = a²(A+B)", hc.penetration, a_ref**2 * 2.0 * c, "mm",
              rel_tol=1e-9, diff_unit="nm"),
        close("circle: b = a", hc.b, a_ref, "mm", rel_tol=1e-9, diff_unit="nm"),
    ]
    src = ctx.source_row("test_vectors.md", ["A = 0.8464", "B = 2.406", "N = 82 kN",
                                             "a = 8.000 mm", "b = 4.000 mm", "9.266e-2 mm",
                                             "1223 MPa", "9.19e10"])
    if src:
        res.rows.append(src)
    res.notes.append(
        "Material: G = 82 GPa, ν = 0.28 for both bodies (E = 209.92 GPa, E* = G/(1−ν)). The "
        "tolerance 1e-3 is that of the printed digits of CONTACT's output; the circle limit is "
        "Johnson's closed form, so its tolerance is round-off.")
    return res


def case_kalker_contact(ctx: Context) -> CaseResult:
    res = CaseResult()
    c = wr.kalker_coefficients(2.0, MATERIAL["nu"])
    for name, v in zip(("C11", "C22", "C23"), c[:3]):
        ref = REF_KALKER_CONTACT[name]
        res.rows.append(close(f"{name} at a/b = 2, ν = 0.28", v, ref, "1", abs_tol=5e-4,
                              tol_text="±0.0005 (half a unit of the 4th digit)"))
    res.rows.append(info("C33 at a/b = 2, ν = 0.28", c[3]))
    src = ctx.source_row("test_vectors.md", [f"{k} = {v}" for k, v in REF_KALKER_CONTACT.items()])
    if src:
        res.rows.append(src)
    res.notes.append(
        "CONTACT interpolates Kalker's table (Kalker 1990, Table E.3) in a/b and ν; "
        "`wr.kalker_coefficients` does the same. C33 is not given by the test vectors.")
    return res


def case_kalker_table(ctx: Context) -> CaseResult:
    res = CaseResult()
    lines = [ln for ln in ctx.path("kalker_coefficients.csv").read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    rows = list(csv.reader(lines))
    hdr = rows[0]
    worst: Dict[Tuple[str, str], Tuple[float, str]] = {}
    n_nodes = 0
    for row in rows[1:]:
        kind, g = row[0], float(row[1])
        a_over_b = g if kind == "a/b" else 1.0 / g
        for nu, key in ((0.0, "nu0"), (0.25, "nu025"), (0.5, "nu05")):
            nu_eval = nu if nu < 0.5 else 0.5 - 1e-9  # the library accepts 0 <= nu < 0.5
            c = wr.kalker_coefficients(a_over_b, nu_eval)
            n_nodes += 1
            for j, name in enumerate(("C11", "C22", "C23", "C33")):
                ref = float(row[hdr.index(f"{name}_{key}")])
                dev = abs(c[j] / ref - 1.0)
                k = (name, "ν = 0.5 − 1e-9" if nu == 0.5 else "ν = 0, 0.25")
                if dev >= worst.get(k, (-1.0, ""))[0]:
                    worst[k] = (dev, f"{kind} = {row[1]}, ν = {nu}")
    for (name, col), (dev, where) in sorted(worst.items()):
        tol = 1e-6 if col.startswith("ν = 0.5") else 1e-9
        res.rows.append(close(f"{name} at the table's nodes, {col}: max relative deviation",
                              dev, 0.0, "1", abs_tol=tol, ref_text="0 (table value)",
                              note=f"worst at {where}"))
    res.notes.append(
        f"{n_nodes} (g, ν) nodes of `kalker_coefficients.csv` (Kalker 1967/1990, Table E.3): the "
        "interpolation must reproduce the tabulated values. The ν = 0.5 column is evaluated at "
        "ν = 0.5 − 1e-9 because the library requires ν < 0.5; the tolerance there allows for "
        "that offset.")
    return res


def _kalker_linear_refs() -> Dict[str, Tuple[Tuple[float, float, float], float, str]]:
    """Kalker's linear theory with CONTACT's coefficients at a/b = 2, nu = 0.28 (quoted in
    test_vectors.md), never with our own ``kalker_coefficients``."""
    a, b, g = REF_FASTSIM["a"], REF_FASTSIM["b"], MATERIAL["G"]
    c11, c22, c23 = (REF_KALKER_CONTACT[k] for k in ("C11", "C22", "C23"))
    return {
        "Fx, ξ = 1e-6": ((1e-6, 0.0, 0.0), -g * a * b * c11 * 1e-6, "fx"),
        "Fy, η = 1e-6": ((0.0, 1e-6, 0.0), -g * a * b * c22 * 1e-6, "fy"),
        "Fy, φ = 1e-4 1/m (pure spin)": ((0.0, 0.0, 1e-4), -g * (a * b) ** 1.5 * c23 * 1e-4, "fy"),
    }


def case_kalker_linear(ctx: Context) -> CaseResult:
    res = CaseResult()
    a, b = REF_FASTSIM["a"], REF_FASTSIM["b"]
    refs = _kalker_linear_refs()
    for label, ((xi, eta, phi), ref, comp) in refs.items():
        kl = wr.kalker_linear(a, b, xi, eta, phi, shear_modulus=MATERIAL["G"],
                              poisson=MATERIAL["nu"])
        # The 4-digit coefficients carry up to half a unit of their last digit: 5e-4 / 2.657
        # = 1.9e-4 relative for the smallest (C23); our interpolation of Kalker's table agrees
        # with CONTACT's to that (case kalker_contact), so that is the tolerance.
        res.rows.append(close(f"`kalker_linear` {label}", getattr(kl, comp), ref, "N",
                              rel_tol=2e-4, tol_text="±0.02 % (4-digit coefficients)"))
    worst: Dict[Tuple[str, int], float] = {}
    # test_vectors.md asks for < 1 % at 100 x 100. The strip layout is judged tighter, at
    # 0.1 %: achieved 0.015 %, the 4-digit coefficients carry up to 0.02 %, and its midpoint
    # quadrature across the strips errs by about 1/(2 n^2) = 0.005 %. CONTACT's first-order
    # layout is judged at 200 x 200 with the source's 1 % (achieved 0.64 %).
    for grid, n, tol in (("strips", 100, 1e-3), ("contact", 200, 0.01), ("contact", 100, None)):
        for label, ((xi, eta, phi), ref, comp) in refs.items():
            f = _fastsim("parabolic", grid, n, xi=xi, eta=eta, phi=phi)
            q = f"FASTSIM {grid} {n}×{n}: {label}"
            v = getattr(f, comp)
            worst[(grid, n)] = max(worst.get((grid, n), 0.0), abs(v / ref - 1.0))
            res.rows.append(close(q, v, ref, "N", rel_tol=tol) if tol is not None
                            else info(q, v, ref, "N"))
    if worst[("contact", 100)] > 0.01:
        res.deviations.append(
            f"FASTSIM with CONTACT's grid layout is {worst[('contact', 100)] * 100:.2g} % off "
            "Kalker's linear theory at 100 × 100, more than the < 1 % test_vectors.md quotes for "
            "that grid (first-order discretisation error; the default strip layout: "
            f"{worst[('strips', 100)] * 100:.2g} %)")
    src = ctx.source_row("test_vectors.md", ["<1 % at 100 x 100"])
    if src:
        res.rows.append(src)
    res.notes.append(
        "Reference: Kalker's linear theory Fx = −G a b C11 ξ, Fy = −G a b (C22 η + √(ab) C23 φ) "
        "with CONTACT's coefficients at a/b = 2, ν = 0.28 as test_vectors.md quotes them "
        "(C11 = 5.204, C22 = 4.971, C23 = 2.657; not our own interpolation); a = 8 mm, "
        "b = 4 mm, G = 82 GPa, three flexibilities. The test vectors ask for < 1 % at 100 × 100; "
        f"the default strip layout is within {worst[('strips', 100)] * 100:.2g} % there. "
        "CONTACT's uniform grid (`grid=\"contact\"`) is "
        f"{'not ' if worst[('contact', 100)] > 0.01 else ''}within 1 % at 100 × 100 "
        f"({worst[('contact', 100)] * 100:.2g} %, shown as information): its first-order "
        "discretisation error halves from 100 to 200 elements "
        f"({worst[('contact', 200)] * 100:.2g} % at 200 × 200, judged: the resolution at which "
        "that layout is compared with CONTACT).")
    return res


def case_fastsim_limits(ctx: Context) -> CaseResult:
    res = CaseResult()
    n, mu = REF_FASTSIM["N"], REF_FASTSIM["mu"]
    for grid, nx in (("strips", 20), ("contact", 200)):
        for xi, eta in ((0.1, 0.0), (0.0, 0.1), (-0.1, 0.0), (0.07, 0.07)):
            f = _fastsim("parabolic", grid, nx, xi=xi, eta=eta, phi=0.0)
            res.rows.append(close(f"{grid} {nx}×{nx}: |F_t| / μN at ξ = {xi}, η = {eta}",
                                  f.tangential / (mu * n), 1.0, "1", rel_tol=0.005))
    for grid, nx in (("strips", 20), ("contact", 200)):
        c = dict(xi=1e-4, eta=-6.25e-4, phi=0.625)
        f1 = _fastsim("parabolic", grid, nx, **c)
        f2 = _fastsim("parabolic", grid, nx, **{k: -v for k, v in c.items()})
        scale = mu * n
        worst = max(abs(f1.fx + f2.fx), abs(f1.fy + f2.fy)) / scale
        res.rows.append(close(f"{grid} {nx}×{nx}: odd symmetry |F(c) + F(−c)| / μN", worst, 0.0,
                              "1", abs_tol=1e-12))
        res.rows.append(close(f"{grid} {nx}×{nx}: odd symmetry |Mz(c) + Mz(−c)| / |Mz|",
                              abs(f1.mz + f2.mz) / abs(f1.mz), 0.0, "1", abs_tol=1e-12))
    src = ctx.source_row("test_vectors.md", ["mu N within 0.5 %", "F(-creepages) = -F(creepages)"])
    if src:
        res.rows.append(src)
    res.notes.append("Exact properties of any FASTSIM (test_vectors.md): saturation at large "
                     "creepage and odd symmetry in the creepages; 8 × 4 mm ellipse, N = 82 kN, "
                     "μ = 0.3, parabolic bound.")
    return res


def _fastsim_table(ctx: Context) -> Dict[Tuple[str, str, int], Any]:
    def make() -> Dict[Tuple[str, str, int], Any]:
        out = {}
        for bound in ("parabolic", "elliptic"):
            for grid in ("strips", "contact"):
                for n in (5, 10, 20, 50, 100, 200, 400):
                    out[(bound, grid, n)] = _fastsim(bound, grid, n)
        return out

    return ctx.cached("fastsim_table", make)


def case_fastsim_contact(ctx: Context) -> CaseResult:
    res = CaseResult()
    r = REF_FASTSIM
    mun = r["mu"] * r["N"]
    t = _fastsim_table(ctx)
    dev_c, dev_s, move_c, move_s = 0.0, 0.0, 0.0, 0.0
    for bound in ("parabolic", "elliptic"):
        ref = r[bound]
        c200, c400 = t[(bound, "contact", 200)], t[(bound, "contact", 400)]
        s200 = t[(bound, "strips", 200)]
        s400 = t[(bound, "strips", 400)]
        dev_c = max(dev_c, abs(c200.fy / mun / ref["fy_muN"] - 1), abs(c200.mz / ref["mz"] - 1))
        dev_s = max(dev_s, abs(s200.fy / mun / ref["fy_muN"] - 1), abs(s200.mz / ref["mz"] - 1))
        move_c = max(move_c, abs(c400.fy / c200.fy - 1), abs(c400.mz / c200.mz - 1))
        move_s = max(move_s, abs(s400.fy / s200.fy - 1), abs(s400.mz / s200.mz - 1))
        res.rows += [
            close(f"{bound}, grid=\"contact\": Fy/μN", c200.fy / mun, ref["fy_muN"], "1",
                  rel_tol=r["rel_tol"]),
            close(f"{bound}, grid=\"contact\": Mz", c200.mz, ref["mz"], "Nm",
                  rel_tol=r["rel_tol"]),
            close(f"{bound}, grid=\"contact\": Fx/μN", c200.fx / mun, 0.0, "1", abs_tol=1e-9),
        ]
        # The strip layout is another discretisation than CONTACT's: its difference from
        # CONTACT's 200 x 200 numbers is reported, not judged. (An earlier version widened the
        # tolerance by an error estimate of CONTACT's value computed with our own code; a
        # reference's tolerance must not come from the code under test.)
        for comp, val, refv, unit in (("Fy/μN", s200.fy / mun, ref["fy_muN"], "1"),
                                      ("Mz", s200.mz, ref["mz"], "Nm")):
            res.rows.append(info(f"{bound}, default strips: {comp}", val, refv, unit,
                                 note="another grid layout than CONTACT's: not judged"))
        res.rows.append(close(f"{bound}, default strips: Fx/μN", s200.fx / mun, 0.0, "1",
                              abs_tol=1e-9))
    if dev_s > r["rel_tol"]:
        res.deviations.append(
            f"the default strip layout differs from CONTACT's 200 × 200 FASTSIM values by up to "
            f"{dev_s * 100:.2g} %, more than the 1 % of test_vectors.md (reported, not judged: "
            "another discretisation; our own estimate says CONTACT's layout still moves "
            f"{move_c * 100:.2g} % from 200 to 400 elements, but that estimate comes from our "
            "code and is no reference)")
    src = ctx.source_row("test_vectors.md", ["-0.6359", "-37.98", "-0.5956", "-45.30",
                                             "200 x 200", "tolerance: 1 %"])
    if src:
        res.rows.append(src)
    res.notes.append(
        "CONTACT `fastsim.inp` cases 5 and 6: a = 8 mm, b = 4 mm, N = 82 kN, μ = 0.3, ξ = 0, "
        "η = −6.25e-4, φ = 0.625 1/m, three flexibilities, 200 × 200 elements. With CONTACT's own "
        f"uniform grid (`grid=\"contact\"`) we reproduce CONTACT within {dev_c * 100:.2g} %. The "
        "default strip layout (elements on strips across the ellipse) differs from CONTACT's "
        f"200 × 200 values by up to {dev_s * 100:.2g} % because CONTACT's value is itself not "
        f"converged: CONTACT's layout moves by up to {move_c * 100:.2g} % from 200 to 400 "
        f"elements per direction, i.e. about {2 * move_c * 100:.2g} % from its limit, while the "
        f"strip layout moves by {move_s * 100:.2g} % (see the convergence case; both estimates "
        "are our own computation, so they explain the difference but are not used as a "
        "reference or a tolerance). The strip rows are therefore reported only; they "
        f"{'do not meet' if dev_s > r['rel_tol'] else 'also meet'} the 1 % of the test vectors.")
    return res


FASTSIM_CSV = "contact/fastsim_cases.csv"


def _contact_fastsim_cases(ctx: Context) -> Dict[int, Dict[str, str]]:
    """Rows of CONTACT's ``fastsim.inp`` reference output (contact/fastsim_cases.csv) by case."""
    with ctx.path(FASTSIM_CSV).open(encoding="utf-8", newline="") as fh:
        return {int(r["contact_case"]): r for r in csv.DictReader(fh)}


def _cells_inside(n: int) -> int:
    """Centres of a uniform n x n grid over [-1, 1]^2 inside the unit circle (the element
    count of CONTACT's layout on an a x b ellipse; computed here, not by the library)."""
    c = -1.0 + (np.arange(n) + 0.5) * (2.0 / n)
    return int(np.count_nonzero(c[:, None] ** 2 + c[None, :] ** 2 < 1.0))


#: CONTACT ``fastsim.inp`` cases on grids identical to ``grid="contact"`` with n elements per
#: direction across the ellipse: its potential area is 1.1 times the ellipse (SCALE 1.1), so
#: 44 x 44 elements of 0.4 x 0.2 mm put 40 x 40 on the 16 x 8 mm box, 220 x 220 put 200 x 200.
CONTACT_GRID_CASES = ((40, "parabolic", 2), (40, "elliptic", 3), (200, "parabolic", 5),
                      (200, "elliptic", 6))


def case_fastsim_contact_grid(ctx: Context) -> CaseResult:
    res = CaseResult()
    rows = _contact_fastsim_cases(ctx)
    r = REF_FASTSIM
    mun = r["mu"] * r["N"]
    worst: Dict[int, float] = {}
    body = []
    for n, bound, case in CONTACT_GRID_CASES:
        c = rows[case]
        fy_ref = float(c["fy_over_fstat_fn"])
        mz_ref = float(c["mz_Nmm"]) * 1e-3
        # The same grid: CONTACT's count of elements in contact equals the number of centres
        # inside the ellipse.
        res.rows.append(close(f"case {case} ({c['mx']} × {c['my']}, {bound}): elements in "
                              f"contact, ours {n} × {n} over the ellipse's box",
                              float(_cells_inside(n)), float(c["ncon"]), "1", abs_tol=0.0,
                              ref_text=f"{c['ncon']} (CONTACT's ncon)"))
        f = _fastsim(bound, "contact", n)
        s = _fastsim(bound, "strips", n)
        # (ours - CONTACT) / |CONTACT|, the sign convention of the rows
        e_fy, e_mz = (f.fy / mun - fy_ref) / abs(fy_ref), (f.mz - mz_ref) / abs(mz_ref)
        worst[n] = max(worst.get(n, 0.0), abs(e_fy), abs(e_mz))
        for comp, val, ref, unit in (("Fy/μN", f.fy / mun, fy_ref, "1"), ("Mz", f.mz, mz_ref, "Nm")):
            q = f"case {case}, {bound}, grid=\"contact\" {n} × {n}: {comp}"
            if n == 200:
                res.rows.append(close(q, val, ref, unit, rel_tol=r["rel_tol"],
                                      note="test_vectors.md: 1 % at 200 × 200"))
            else:
                res.rows.append(info(q, val, ref, unit, note="no agreement is claimed at 40 × 40"))
        body.append([str(case), f"{n} × {n}", bound, f"{fy_ref:.4f}", f"{f.fy / mun:.4f}",
                     f"{e_fy * 100:+.2f} %", f"{mz_ref:.2f}", f"{f.mz:.2f}", f"{e_mz * 100:+.2f} %",
                     f"{s.fy / mun:.4f} ({(s.fy / mun - fy_ref) / abs(fy_ref) * 100:+.2f} %)",
                     f"{s.mz:.2f} ({(s.mz - mz_ref) / abs(mz_ref) * 100:+.2f} %)"])
    res.tables.append((
        "CONTACT's FASTSIM (fastsim_cases.csv) against ours on the same grid "
        "(`grid=\"contact\"`) and, for comparison, the default strip layout with the same n",
        ["CONTACT case", "n × n on the ellipse box", "bound", "CONTACT Fy/μN", "ours Fy/μN",
         "Δ", "CONTACT Mz [N m]", "ours Mz", "Δ", "strips Fy/μN", "strips Mz"], body))
    if worst.get(40, 0.0) > r["rel_tol"]:
        res.deviations.append(
            f"with CONTACT's grid layout on CONTACT's own 40 × 40 grid (cases 2-3) ours differs "
            f"from CONTACT's FASTSIM by up to {worst[40] * 100:.2g} % (at 200 × 200: "
            f"{worst[200] * 100:.2g} %): the same grid does not give the same numbers, so the "
            "marching or the bound evaluation differs from CONTACT's in a first-order term "
            "that vanishes as the grid is refined")
    res.notes.append(
        "CONTACT `fastsim.inp` cases 2, 3, 5 and 6 (contact/fastsim_cases.csv, CONTACT "
        "revision 2707): 8 × 4 mm ellipse, N = 82 kN, μ = 0.3, ξ = 0, η = −6.25e-4, "
        "φ = 0.625 1/m, FASTSIM with the parabolic (B = 3) and elliptic (B = 2) traction "
        "bounds. Differences are (ours − CONTACT) / |CONTACT|. CONTACT's grid covers 1.1 times the ellipse, so its 44 × 44 and 220 × 220 "
        "grids are our `grid=\"contact\"` with 40 × 40 and 200 × 200 elements on the ellipse's "
        "bounding box: the element centres coincide, and the elements in contact (CONTACT's "
        "ncon) are the same in number. Judged at 200 × 200 with the 1 % of test_vectors.md; "
        f"at 40 × 40 (no agreement claimed) ours is up to {worst.get(40, 0.0) * 100:.2g} % off "
        "CONTACT, reported.")
    return res


def case_fastsim_convergence(ctx: Context) -> CaseResult:
    res = CaseResult()
    t = _fastsim_table(ctx)
    ns = (5, 10, 20, 50, 100)
    header = ["layout, bound, quantity"] + [f"{n}×{n}" for n in ns] + ["400×400"]
    body = []
    for grid in ("strips", "contact"):
        for bound in ("parabolic", "elliptic"):
            for comp in ("fy", "mz"):
                ref = getattr(t[(bound, grid, 200)], comp)
                errs = [getattr(t[(bound, grid, n)], comp) / ref - 1.0 for n in ns + (400,)]
                body.append([f"{grid}, {bound}, {'Mz' if comp == 'mz' else 'Fy'}"]
                            + [f"{e * 100:+.2f} %" for e in errs])
                res.rows.append(close(
                    f"{grid}, {bound}: {'Fy' if comp == 'fy' else 'Mz'} at 400×400 vs 200×200",
                    getattr(t[(bound, grid, 400)], comp), ref, "N" if comp == "fy" else "Nm",
                    rel_tol=0.01, note="200×200 converged to 1 %"))
    res.tables.append(("Relative error against the 200 × 200 result of the same layout", header,
                       body))

    def coarse(grid: str, n: int) -> float:
        return max(abs(getattr(t[(b, grid, n)], c) / getattr(t[(b, grid, 200)], c) - 1.0)
                   for b in ("parabolic", "elliptic") for c in ("fy", "mz"))

    n_few = next((n for n in ns if coarse("contact", n) <= 0.05), None)
    if coarse("contact", 20) > 0.05:
        res.deviations.append(
            "with CONTACT's grid layout coarse grids are not 'a few per cent' off: "
            f"{coarse('contact', 5) * 100:.2g} % at 5 × 5, {coarse('contact', 20) * 100:.2g} % at "
            "20 × 20 (the first-order error of a uniform grid cut by the ellipse's edge); the "
            "strip layout: "
            f"{coarse('strips', 5) * 100:.2g} % and {coarse('strips', 20) * 100:.2g} %")
    res.notes.append(
        "The test case of CONTACT's `fastsim.inp` (8 × 4 mm, η = −6.25e-4, φ = 0.625 1/m) on "
        "n × n elements. Judged: the 200 × 200 results, used as references above, are within "
        "1 % of 400 × 400 for both layouts (test_vectors.md: 1 % at 200 × 200). The table shows "
        "the error of the coarse grids (test_vectors.md: 'coarse grids differ by a few per "
        f"cent'): the strip layout is within {coarse('strips', 5) * 100:.2g} % at 5 × 5 and "
        f"{coarse('strips', 20) * 100:.2g} % at 20 × 20; CONTACT's uniform grid is off by "
        f"{coarse('contact', 5) * 100:.2g} % at 5 × 5, where few of its elements fall inside "
        f"the ellipse, and needs {n_few} × {n_few} for 5 %.")
    if ctx.figures:
        plt = _pyplot()
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for ax, comp, lab in ((axes[0], "fy", "Fy"), (axes[1], "mz", "Mz")):
            for grid, color in (("strips", "C0"), ("contact", "C3")):
                for bound, ls in (("parabolic", "-"), ("elliptic", "--")):
                    ref = getattr(t[(bound, grid, 200)], comp)
                    e = [abs(getattr(t[(bound, grid, n)], comp) / ref - 1.0) * 100 for n in ns]
                    ax.loglog(ns, np.maximum(e, 1e-4), color=color, ls=ls, marker="o", ms=3,
                              label=f"{grid}, {bound}")
            nn = np.array([5.0, 100.0])
            ax.loglog(nn, 100.0 / nn, color="grey", lw=0.8, ls=":", label="∝ 1/n")
            ax.set_xlabel("elements per direction n")
            ax.set_ylabel(f"|{lab}(n) / {lab}(200) − 1| [%]")
            ax.set_title(f"FASTSIM grid convergence, {lab}")
            ax.grid(alpha=0.3, which="both")
        axes[0].legend(fontsize="small")
        fig.tight_layout()
        _save(ctx, res, fig, "fastsim_convergence.png",
              "FASTSIM error against 200 × 200 for 5 × 5 to 100 × 100, both layouts and bounds")
    return res
