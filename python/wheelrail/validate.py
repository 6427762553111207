"""Validation report: every comparison wheelrail can make against sources outside it, and,
kept apart, the internal consistency checks.

Each case is of one of two kinds (``Case.kind``): ``outside`` compares our numbers with a
source outside the project (a standard, a published table, CONTACT's reference output, a
closed form, the paper's text), and only these are validation; ``consistency`` compares two
parts of our own code (the rigid solver, the table and the on-line search share one surface
search; the hybrid and online modes share the on-line search), which catches regressions but
proves nothing about the shared parts. No reference value or tolerance is computed by the code
under test. Rows whose agreement was tuned (a scenario parameter chosen to match) or is built
into the model are shown as ``tuned`` / ``built in`` and never counted as passes.

``python -m wheelrail.validate`` runs each case below, compares our numbers with the
reference each case cites (within the tolerance it states) and writes ``validation.md`` with
tables and PNG figures (``figures/``) into the output folder (default: ``docs/`` of the
repository checkout, else ``./docs``). It exits with 1 when any case that ran is outside its
tolerance (marked FAIL in the report) or raised an error, else 0; cases whose reference data
is missing are reported as SKIPPED, with the reason, and do not change the exit status.

Options::

    --quick          the fast subset for CI: the exact and code references (Hertz, Kalker,
                     FASTSIM), the profile definitions and files, Nadal's formula and the
                     rigid/table/on-line consistency; the full run adds the benchmark geometry
                     from the files and against CONTACT's A-2.2 example, and the flange-climb
                     simulations (Nadal, the paper's figures)
    --out DIR        write validation.md and figures/ into DIR
    --data DIR       the shared reference data folder (test_vectors.md, profiles/, ...)
    --only ID ...    run only these cases (see --list)
    --list           list the cases and exit
    --json PATH      also write the results as JSON (SI values)
    --no-figures     do not draw the PNG figures
    --allow-dirty    write the repository's docs/ from an uncommitted tree (marked)

The report's header shows ``git describe --always --dirty``. The final report must come from a
committed tree: writing the repository's ``docs/validation.md`` from a ``-dirty`` tree is
refused (exit status 2) unless ``--allow-dirty`` is given, and any report from a dirty tree (or
one whose git state is unknown) carries a warning at its top.

The shared data folder is looked up in this order: ``--data``, the environment variable
``WHEELRAIL_SHARED_DATA``, then ``../shared/data`` next to the repository
(``python/wheelrail/../../../shared/data``).

Every reference value is quoted in this file next to its source; when the data folder is
present, the values quoted from ``test_vectors.md`` and ``profiles.md`` are checked to appear
there (so a changed reference cannot go unnoticed). Values are SI internally; the report shows
them in the units the sources use (mm, MPa, deg, ...).
"""

from __future__ import annotations

import argparse
import csv
import datetime
import json
import math
import os
import platform
import subprocess
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

import wheelrail as wr

__all__ = ["main", "CASES", "Row", "Case", "CaseResult", "nadal"]

# ---------------------------------------------------------------------------------------------
# Rows, cases and their judgement
# ---------------------------------------------------------------------------------------------

#: Display units: name -> (factor from SI, label).
UNITS: Dict[str, Tuple[float, str]] = {
    "1": (1.0, ""),
    "%": (100.0, "%"),
    "m": (1.0, "m"),
    "mm": (1e3, "mm"),
    "um": (1e6, "µm"),
    "nm": (1e9, "nm"),
    "rad": (1.0, "rad"),
    "mrad": (1e3, "mrad"),
    "urad": (1e6, "µrad"),
    "deg": (180.0 / math.pi, "°"),
    "s": (1.0, "s"),
    "ms": (1e3, "ms"),
    "N": (1.0, "N"),
    "Nm": (1.0, "N m"),
    "MPa": (1e-6, "MPa"),
    "N/m^1.5": (1.0, "N/m^1.5"),
}


def _scale(unit: str) -> Tuple[float, str]:
    return UNITS[unit]


def _num(v: Optional[float], digits: int = 6) -> str:
    if v is None:
        return "—"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    v = float(v)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "∞" if v > 0 else "−∞"
    if v == 0.0:
        return "0"
    return f"{v:.{digits}g}"


#: Row kinds that are reported with their reference but never judged, and their status text.
NOT_JUDGED: Dict[str, str] = {"info": "info", "tuned": "tuned (not judged)",
                              "builtin": "built in (not judged)"}


@dataclass
class Row:
    """One compared quantity. Values are SI; ``unit`` is the display unit.

    kinds: ``close`` (|ours - reference| <= abs_tol + rel_tol |reference|), ``range``
    (lo <= ours <= hi, either bound may be None), ``flag`` (a yes/no property that must
    hold) and ``info`` (reported, not judged). Two more kinds are shown with their reference
    but never counted as passes: ``tuned`` (a scenario parameter was chosen so that this
    quantity matches the reference, so agreement proves nothing) and ``builtin`` (the
    agreement is built into the model, e.g. a stand-in profile made with the paper's flange
    angle).
    """

    quantity: str
    kind: str
    ours: Optional[float]
    reference: Optional[float] = None
    unit: str = "1"
    diff_unit: Optional[str] = None
    abs_tol: float = 0.0
    rel_tol: float = 0.0
    lo: Optional[float] = None
    hi: Optional[float] = None
    lo_open: bool = False
    ref_text: Optional[str] = None
    tol_text: Optional[str] = None
    note: str = ""
    passed: Optional[bool] = None

    def __post_init__(self) -> None:
        self.passed = self.judge()

    def judge(self) -> Optional[bool]:
        if self.kind in NOT_JUDGED:
            return None
        if self.kind == "flag":
            return bool(self.ours)
        if self.ours is None or not math.isfinite(float(self.ours)):
            return False
        x = float(self.ours)
        if self.kind == "close":
            assert self.reference is not None
            return abs(x - self.reference) <= self.abs_tol + self.rel_tol * abs(self.reference)
        if self.kind == "range":
            if self.lo is not None and (x < self.lo or (self.lo_open and x == self.lo)):
                return False
            if self.hi is not None and x > self.hi:
                return False
            return True
        raise ValueError(f"unknown row kind {self.kind!r}")

    @property
    def status(self) -> str:
        if self.kind in NOT_JUDGED:
            return NOT_JUDGED[self.kind]
        return {True: "PASS", False: "FAIL"}[bool(self.passed)]

    def difference(self) -> Optional[float]:
        if self.kind in ("close", "info", "tuned", "builtin") and self.reference is not None \
                and self.ours is not None:
            return float(self.ours) - float(self.reference)
        return None

    def cells(self) -> List[str]:
        f, lab = _scale(self.unit)
        u = f" {lab}" if lab else ""
        if self.kind == "flag":
            ours = "yes" if self.ours else "no"
        else:
            ours = _num(None if self.ours is None else float(self.ours) * f) + u
        if self.ref_text is not None:
            ref = self.ref_text
        elif self.reference is not None:
            ref = _num(self.reference * f) + u
        elif self.kind == "range":
            ref = self._range_text(f, u)
        else:
            ref = "—"
        d = self.difference()
        if d is None:
            diff = "—"
        else:
            df, dlab = _scale(self.diff_unit or self.unit)
            diff = f"{d * df:+.3g}" + (f" {dlab}" if dlab else "")
            if self.reference:
                diff += f" ({d / abs(self.reference) * 100:+.2g} %)"
        return [self.quantity, ref, ours, diff, self.tolerance_text(), self.status]

    def _range_text(self, f: float, u: str) -> str:
        lo = None if self.lo is None else _num(self.lo * f)
        hi = None if self.hi is None else _num(self.hi * f)
        if lo is not None and hi is not None:
            return f"{'(' if self.lo_open else '['}{lo}, {hi}]{u}"
        if lo is not None:
            return f"{'>' if self.lo_open else '≥'} {lo}{u}"
        if hi is not None:
            return f"≤ {hi}{u}"
        return "any"

    def tolerance_text(self) -> str:
        if self.tol_text is not None:
            return self.tol_text
        if self.kind in NOT_JUDGED:
            return "—"
        if self.kind == "flag":
            return "must hold"
        if self.kind == "range":
            f, lab = _scale(self.unit)
            return "within " + self._range_text(f, f" {lab}" if lab else "")
        parts = []
        if self.abs_tol:
            df, dlab = _scale(self.diff_unit or self.unit)
            parts.append(f"±{_num(self.abs_tol * df, 3)}" + (f" {dlab}" if dlab else ""))
        if self.rel_tol:
            parts.append(f"±{_num(self.rel_tol * 100, 3)} %")
        return " + ".join(parts) if parts else "exact"

    def as_dict(self) -> Dict[str, Any]:
        def clean(v: Any) -> Any:
            if v is None:
                return None
            if isinstance(v, (bool, np.bool_)):
                return bool(v)
            v = float(v)
            return v if math.isfinite(v) else str(v)

        return {
            "quantity": self.quantity,
            "kind": self.kind,
            "reference": clean(self.reference),
            "ours": clean(self.ours),
            "unit_si": self.unit,
            "abs_tol": self.abs_tol,
            "rel_tol": self.rel_tol,
            "lo": clean(self.lo),
            "hi": clean(self.hi),
            "tolerance": self.tolerance_text(),
            "status": self.status,
            "note": self.note,
        }


def close(quantity: str, ours: Optional[float], reference: float, unit: str = "1", *, abs_tol: float = 0.0,
          rel_tol: float = 0.0, diff_unit: Optional[str] = None, note: str = "",
          ref_text: Optional[str] = None, tol_text: Optional[str] = None) -> Row:
    return Row(quantity, "close", ours, reference, unit, diff_unit, abs_tol, rel_tol,
               ref_text=ref_text, tol_text=tol_text, note=note)


def within(quantity: str, ours: Optional[float], lo: Optional[float], hi: Optional[float], unit: str = "1",
           *, lo_open: bool = False, ref_text: Optional[str] = None,
           tol_text: Optional[str] = None, note: str = "") -> Row:
    return Row(quantity, "range", ours, None, unit, lo=lo, hi=hi, lo_open=lo_open,
               ref_text=ref_text, tol_text=tol_text, note=note)


def flag(quantity: str, ok: bool, ref_text: str = "yes", note: str = "") -> Row:
    return Row(quantity, "flag", bool(ok), None, ref_text=ref_text, note=note)


def info(quantity: str, ours: Optional[float], reference: Optional[float] = None, unit: str = "1",
         *, diff_unit: Optional[str] = None, ref_text: Optional[str] = None, note: str = "") -> Row:
    return Row(quantity, "info", ours, reference, unit, diff_unit, ref_text=ref_text, note=note)


def tuned(quantity: str, ours: Optional[float], reference: float, unit: str = "1", *,
          diff_unit: Optional[str] = None, ref_text: Optional[str] = None, note: str = "") -> Row:
    """A quantity a scenario parameter was tuned to match: shown, never counted as a pass."""
    return Row(quantity, "tuned", ours, reference, unit, diff_unit, ref_text=ref_text, note=note)


def built_in(quantity: str, ours: Optional[float], reference: float, unit: str = "1", *,
             diff_unit: Optional[str] = None, ref_text: Optional[str] = None,
             note: str = "") -> Row:
    """A quantity whose agreement is built into the model: shown, never counted as a pass."""
    return Row(quantity, "builtin", ours, reference, unit, diff_unit, ref_text=ref_text,
               note=note)


@dataclass
class CaseResult:
    """What a case produced: judged and informative rows, notes, extra tables, figures."""

    rows: List[Row] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)
    tables: List[Tuple[str, List[str], List[List[str]]]] = field(default_factory=list)
    figures: List[Tuple[str, str]] = field(default_factory=list)
    #: disagreements that are not failures (outside a plain reading of a source, reported)
    deviations: List[str] = field(default_factory=list)
    status: str = "PASS"
    reason: str = ""
    seconds: float = 0.0

    def finish(self) -> "CaseResult":
        judged = [r for r in self.rows if r.passed is not None]
        if not judged:
            self.status, self.reason = "ERROR", "the case produced no judged comparison"
        elif all(r.passed for r in judged):
            self.status = "PASS"
        else:
            self.status = "FAIL"
            bad = [r.quantity for r in judged if not r.passed]
            self.reason = "outside tolerance: " + "; ".join(bad[:6]) + (" ..." if len(bad) > 6 else "")
        return self


@dataclass
class Case:
    """A validation case: ``run(ctx)`` returns its CaseResult."""

    id: str
    title: str
    group: str
    source: str
    run: Callable[["Context"], CaseResult]
    quick: bool = False
    needs: Tuple[str, ...] = ()  # files under the shared data folder
    #: ``"outside"``: our numbers against a source outside the project (published values,
    #: CONTACT's outputs, standards, closed forms); ``"consistency"``: two parts of our own
    #: code against each other (not validation: e.g. the rigid solver, the table and the on-line
    #: search share one surface search).
    kind: str = "outside"


class Context:
    """Run-wide settings and a cache shared by cases (tables, simulation runs)."""

    def __init__(self, data: Optional[Path], out: Path, figures: bool) -> None:
        self.data = data
        self.out = out
        self.figdir = out / "figures"
        self.figures = figures and _have_matplotlib()
        self.cache: Dict[str, Any] = {}

    def path(self, name: str) -> Path:
        assert self.data is not None
        return self.data / name

    def source_row(self, fname: str, literals: Sequence[str]) -> Optional[Row]:
        """A flag row: the quoted reference values appear in the shared data file."""
        if self.data is None or not (self.data / fname).is_file():
            return None
        text = " ".join((self.data / fname).read_text(encoding="utf-8").split())
        missing = [s for s in literals if s not in text]
        return flag(f"reference values quoted here appear in {fname}", not missing,
                    note=("missing: " + ", ".join(missing)) if missing else "")

    def cached(self, key: str, make: Callable[[], Any]) -> Any:
        if key not in self.cache:
            self.cache[key] = make()
        return self.cache[key]


def _have_matplotlib() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(ctx: Context, res: CaseResult, fig: Any, name: str, caption: str) -> None:
    ctx.figdir.mkdir(parents=True, exist_ok=True)
    fig.savefig(ctx.figdir / name, dpi=110)
    _pyplot().close(fig)
    res.figures.append((name, caption))


# ---------------------------------------------------------------------------------------------
# References (quoted from their sources; module-level so a test can perturb one and watch the
# case fail)
# ---------------------------------------------------------------------------------------------

MATERIAL: Dict[str, Any] = {"G": 82e9, "nu": 0.28, "E": 209.92e9}

#: test_vectors.md, "Hertz contact": CONTACT fastsim.inp case 1 and its reference output.
REF_HERTZ: Dict[str, Any] = {"A": 0.8464, "B": 2.406, "N": 82e3, "a": 8.000e-3, "b": 4.000e-3,
             "penetration": 9.266e-5, "p_max": 1223e6, "K": 9.19e10, "rel_tol": 1e-3}

#: test_vectors.md, "FASTSIM on a Hertzian ellipse": CONTACT fastsim.inp cases 5 and 6.
REF_FASTSIM: Dict[str, Any] = {"a": 8e-3, "b": 4e-3, "N": 82e3, "mu": 0.3, "xi": 0.0, "eta": -6.25e-4,
               "phi": 0.625, "n": 200, "rel_tol": 0.01,
               "parabolic": {"fy_muN": -0.6359, "mz": -37.98},
               "elliptic": {"fy_muN": -0.5956, "mz": -45.30}}

#: test_vectors.md: CONTACT's Kalker coefficients at a/b = 2, nu = 0.28 (4 digits).
REF_KALKER_CONTACT: Dict[str, Any] = {"C11": 5.204, "C22": 4.971, "C23": 2.657}

#: test_vectors.md, "Nadal's flange-climb limit".
REF_NADAL = [(65.0, 0.3, 1.122), (70.0, 0.36, 1.200)]

#: profiles.md: S1002 check values F(S) [mm].
REF_S1002 = [("-55", "28.000"), ("-50", "26.909"), ("-40", "16.291"), ("-35", "6.867"),
             ("-30", "3.922"), ("-20", "1.597"), ("-10", "0.523"), ("0", "0"), ("10", "-0.208"),
             ("20", "-0.312"), ("30", "-0.646"), ("40", "-1.302"), ("60", "-2.636")]

#: profiles.md: UIC60 depths d(x) below the crown [mm]: check values (5 decimals) and the
#: derived arc joints (6 decimals).
REF_UIC60 = [(10.0, "0.16671"), (20.0, "1.11041"), (30.0, "3.98447"), (35.0, "9.91085"),
             (10.228, "0.174404"), (26.0265, "2.302524"), (36.0, "14.303753")]

#: profiles.md: the Manchester rail file's gauge point [mm].
REF_GAUGE_POINT_FILE = -43.031e-3

#: Manchester benchmark case A-2.2 (yaw 2.4 mrad per mm of shift): the wheelset roll angles
#: [rad] that CONTACT's example prescribes for y_ws = 0, 0.5, ..., 10 mm (eve70a/CONTACT,
#: examples/mbench_a22_left.inp, mbench_a22_right.inp and test_mbench.f90; CONTACT frame, y
#: to the right, so the sign is opposite to ours for the mirrored shift).
REF_A22_ROLL = [0.00000000, -0.00002304, -0.00005049, -0.00008103, -0.00011280,
                -0.00014570, -0.00018030, -0.00021680, -0.00025570, -0.00029770,
                -0.00035540, -0.00047770, -0.00062720, -0.00437600, -0.00639300,
                -0.00764200, -0.00860600, -0.00940800, -0.01010113, -0.01071386,
                -0.01126431]

#: Sugiyama & Suda (2009), Sec. 4 text on Fig. 7 and 8.
REF_PAPER: Dict[str, Any] = {"jump_time": 0.105, "peak_z_time": 0.14, "flange_angle_deg": 65.0,
             "fig9_time": 0.13}

MANCHESTER: Dict[str, Any] = {"gauge": 1.435, "cant": 1.0 / 40.0, "fbs": 1.360, "r0": 0.46,
              "y": [k * 0.5e-3 for k in range(21)], "a22_yaw_per_m": 2.4}

PRW = "profiles/MBench_S1002_v3.prw"
PRR = "profiles/MBench_UIC60_v3.prr"


def nadal(delta: float, mu: float) -> float:
    """Nadal's flange-climb limit L/V = (tan d - mu) / (1 + mu tan d), d the flange angle [rad]."""
    t = math.tan(delta)
    return (t - mu) / (1.0 + mu * t)


def _fastsim(bound: Any, grid: Any, n: int, **over: float) -> Any:
    r = REF_FASTSIM
    kw: Dict[str, Any] = dict(a=r["a"], b=r["b"], xi=r["xi"], eta=r["eta"], phi=r["phi"], normal_force=r["N"],
              mu=r["mu"], shear_modulus=MATERIAL["G"], poisson=MATERIAL["nu"])
    kw.update(over)
    return wr.fastsim(**kw, nx=n, ny=n, bound=bound, grid=grid)


# ---------------------------------------------------------------------------------------------
# Contact mechanics
# ---------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------
# Profiles
# ---------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------
# Manchester benchmark geometry
# ---------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------
# Flange climb: Nadal and the paper's example
# ---------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------
# The case list
# ---------------------------------------------------------------------------------------------

TV = "test_vectors.md"
CASES: List[Case] = [
    Case("hertz", "Hertz contact: semi-axes, penetration, peak pressure", "Contact mechanics",
         "CONTACT `fastsim.inp` case 1 reference output (test_vectors.md); Johnson, Contact "
         "Mechanics, ch. 4 (circle limit)", case_hertz, quick=True),
    Case("kalker_contact", "Kalker coefficients at a/b = 2, ν = 0.28", "Contact mechanics",
         "CONTACT's values (test_vectors.md)", case_kalker_contact, quick=True),
    Case("kalker_table", "Kalker coefficients at the tabulated nodes", "Contact mechanics",
         "Kalker 1990, Table E.3 (kalker_coefficients.csv)", case_kalker_table, quick=True,
         needs=("kalker_coefficients.csv",)),
    Case("kalker_linear", "FASTSIM at small creepage against Kalker's linear theory",
         "Contact mechanics", "Kalker's linear theory (test_vectors.md)", case_kalker_linear,
         quick=True),
    Case("fastsim_limits", "FASTSIM saturation and odd symmetry", "Contact mechanics",
         "exact properties (test_vectors.md)", case_fastsim_limits, quick=True),
    Case("fastsim_contact", "FASTSIM against CONTACT, 200 × 200, both layouts",
         "Contact mechanics", "CONTACT `fastsim.inp` cases 5 and 6 (test_vectors.md)",
         case_fastsim_contact, quick=True),
    Case("fastsim_contact_grid", "FASTSIM against CONTACT on CONTACT's own grids, 40 × 40 and "
         "200 × 200", "Contact mechanics", "CONTACT `fastsim.inp` cases 2, 3, 5, 6 "
         "(contact/fastsim_cases.csv)", case_fastsim_contact_grid, quick=True,
         needs=(FASTSIM_CSV,)),
    Case("fastsim_convergence", "FASTSIM grid convergence, 5 × 5 to 400 × 400",
         "FASTSIM discretisation", "our own 400 × 400 results (test_vectors.md: 1 % at 200 × 200; "
         "coarse grids a few per cent)", case_fastsim_convergence, quick=True,
         kind="consistency"),
    Case("profile_s1002", "S1002 wheel against EN 13715", "Profiles",
         "EN 13715 / UIC 510-2 check values (profiles.md)", case_profile_s1002, quick=True),
    Case("profile_uic60", "UIC60 rail head against its arc definition", "Profiles",
         "UIC60 (60E1) arcs and check depths (profiles.md)", case_profile_uic60, quick=True),
    Case("profile_manchester", "Manchester benchmark profile files against the built-ins",
         "Profiles", "MBench_S1002_v3.prw, MBench_UIC60_v3.prr (CONTACT repository, Apache-2.0); "
         "profiles.md", case_profile_manchester, quick=True, needs=(PRW, PRR)),
    Case("manchester_consistency", "Manchester set-up: rigid solver, table and on-line search",
         "Contact geometry: rigid solver, table, on-line search", "Shackleton & Iwnicki 2008 "
         "set-up (profiles.md); our rigid solver as the reference (one shared surface search)",
         case_manchester_consistency, quick=True, kind="consistency"),
    Case("manchester_files", "Manchester set-up from the benchmark's own profile files",
         "Contact geometry: rigid solver, table, on-line search", "MBench files (profiles.md); "
         "our rigid solver with the built-in profiles as the reference", case_manchester_files,
         needs=(PRW, PRR), kind="consistency"),
    Case("manchester_a22", "Manchester case A-2.2: roll angle against CONTACT's example",
         "Manchester contact benchmark geometry", "eve70a/CONTACT examples/mbench_a22_*.inp, "
         "test_mbench.f90", case_manchester_a22, needs=(PRW, PRR)),
    Case("nadal_formula", "Nadal's formula", "Flange climb", "test_vectors.md (EN 14363 value)",
         case_nadal_formula, quick=True),
    Case("nadal_simulation", "Flange-climb L/V against Nadal's limit, μ = 0.3 to 0.6",
         "Flange climb", "Nadal's limit, δ = 65°", case_nadal_simulation),
    Case("flange_climb", "The paper's flange-climb example: Figs. 7-9", "Flange climb",
         "Sugiyama & Suda 2009, Sec. 4", case_flange_climb),
    Case("flange_climb_modes", "Flange climb: hybrid against online", "Hybrid against online",
         "our online mode", case_flange_climb_modes, kind="consistency"),
]


# ---------------------------------------------------------------------------------------------
# Running and reporting
# ---------------------------------------------------------------------------------------------


def default_data_dir() -> Path:
    """``$WHEELRAIL_SHARED_DATA`` or ``python/wheelrail/../../../shared/data``."""
    env = os.environ.get("WHEELRAIL_SHARED_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parent.parent.parent.parent / "shared" / "data"


def default_out_dir() -> Path:
    """``docs/`` of the repository checkout this package lives in, else ``./docs``."""
    root = Path(__file__).resolve().parent.parent.parent
    if (root / "Cargo.toml").is_file() and (root / "python" / "wheelrail").is_dir():
        return root / "docs"
    return Path.cwd() / "docs"


def _show_path(p: Path) -> str:
    """A path relative to the repository checkout when it is nearby (../shared/data)."""
    root = Path(__file__).resolve().parent.parent.parent
    try:
        rel = os.path.relpath(p, root)
    except ValueError:
        return str(p)
    return rel if rel.count("..") <= 2 else str(p)


def _git_describe() -> str:
    """``git describe --always --dirty`` of the checkout this package lives in ("" if none)."""
    root = Path(__file__).resolve().parent.parent.parent
    try:
        out = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"],
                             capture_output=True, text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def run_case(case: Case, ctx: Context) -> CaseResult:
    t0 = time.perf_counter()
    missing = []
    if case.needs:
        if ctx.data is None:
            missing = ["the shared data folder"]
        else:
            missing = [n for n in case.needs if not (ctx.data / n).is_file()]
    if missing:
        res = CaseResult(status="SKIPPED",
                         reason="reference data not found: " + ", ".join(missing)
                         + (f" (looked in {ctx.data})" if ctx.data is not None else "")
                         + "; set --data or WHEELRAIL_SHARED_DATA")
    else:
        try:
            res = case.run(ctx).finish()
        except Exception as e:  # a crash is a failed case, with its traceback in the report
            res = CaseResult(status="ERROR", reason=f"{type(e).__name__}: {e}")
            res.notes.append("```\n" + traceback.format_exc() + "```")
    res.seconds = time.perf_counter() - t0
    return res


def _md_table(header: List[str], rows: List[List[str]]) -> List[str]:
    def esc(s: str) -> str:
        return str(s).replace("|", "\\|")

    out = ["| " + " | ".join(esc(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(esc(c) for c in r) + " |" for r in rows]
    return out


def _badge(status: str) -> str:
    return {"PASS": "PASS", "FAIL": "**FAIL**", "ERROR": "**ERROR**", "SKIPPED": "SKIPPED"}[status]


#: The two parts of the report, in order: (case kind, heading, what it means).
PARTS = (
    ("outside", "Part 1: comparisons with outside sources",
     "Our numbers against sources outside the project: standards, published tables, CONTACT's "
     "reference outputs, closed-form results and the paper's statements. Only these are "
     "validation."),
    ("consistency", "Part 2: internal consistency checks (not validation)",
     "Two parts of our own code against each other: the rigid solver, the contact table and "
     "the on-line search share one surface search, the hybrid mode shares the on-line search "
     "with the online mode, and a grid-convergence study compares the code with itself. "
     "These catch regressions and inconsistencies; they cannot show that the shared parts "
     "are right."),
)


def write_report(path: Path, results: List[Tuple[Case, CaseResult]], ctx: Context, run: str,
                 total_s: float, git: str = "") -> None:
    def count(kind: str) -> Dict[str, int]:
        return {s: sum(1 for c, r in results if r.status == s and c.kind == kind)
                for s in ("PASS", "FAIL", "ERROR", "SKIPPED")}

    not_counted = [(c, row) for c, r in results for row in r.rows if row.kind in ("tuned", "builtin")]
    dirty = git.endswith("-dirty") or not git
    lines = ["# wheelrail validation report", ""]
    if dirty:
        lines += [
            "> **WARNING: generated from " + ("an uncommitted (-dirty) tree" if git else
                                              "a tree whose git state is unknown")
            + ". These numbers may belong to no commit; regenerate from a clean checkout "
            "before relying on them.**", ""]
    lines += [
        "Part 1 holds every comparison the project makes against sources outside it; part 2 "
        "the internal consistency checks, kept apart because agreement between two parts of "
        "our own code is not validation. For each case: the source, the reference value, "
        "ours, the difference and the tolerance. Regenerate from a committed tree with",
        "",
        "```sh",
        "python -m wheelrail.validate            # everything, writes docs/validation.md and docs/figures/",
        "python -m wheelrail.validate --quick    # the fast subset run in CI",
        "```",
        "",
        f"- run: {run}; wheelrail {wr.__version__}"
        + (f", git {git}" if git else ", git describe: unavailable")
        + f"; Python {platform.python_version()}; {datetime.date.today().isoformat()}; "
        f"{total_s:.1f} s",
        f"- shared data: {_show_path(ctx.data) if ctx.data is not None else 'not found'}",
    ]
    for kind, head, _ in PARTS:
        c = count(kind)
        lines.append(f"- {head.split(': ', 1)[1]}: {c['PASS']} cases passed, {c['FAIL']} failed, "
                     f"{c['ERROR']} errors, {c['SKIPPED']} skipped")
    lines += [
        f"- {len(not_counted)} rows are tuned or built in and are not counted as passes"
        + (": " + "; ".join(f"{c.id}: {row.quantity} ({row.status})" for c, row in not_counted)
           if not_counted else ""),
        "- the command exits with 1 when a case that ran failed (either part)",
        "- a row's difference is ours − reference (relative in brackets); 'info' rows are "
        "reported, not judged; SI values are shown in the sources' units",
        "",
        "## Summary",
        "",
    ]
    for kind, head, _ in PARTS:
        summary = []
        for case, r in results:
            if case.kind != kind:
                continue
            judged = [x for x in r.rows if x.passed is not None]
            summary.append([f"[{case.id}](#{case.id})", case.title, _badge(r.status),
                            f"{sum(1 for x in judged if x.passed)}/{len(judged)}",
                            f"{r.seconds:.2f} s", r.reason if r.status != "PASS" else ""])
        if summary:
            lines += [f"*{head}*", ""]
            lines += _md_table(["case", "what", "result", "rows passed", "time",
                                "why not passed"], summary)
            lines.append("")
    disagreements = [(c, r) for c, r in results if r.status in ("FAIL", "ERROR")]
    lines += ["", "## What does not agree", "", "### Failed cases", ""]
    if not disagreements:
        lines.append("Every case that ran is within its tolerance." + (
            "" if run == "full" else f" This was a {run} run: the other cases did not run."))
    for c, r in disagreements:
        lines.append(f"- **{c.id}** ({c.title}): {r.reason}.")
        for row in r.rows:
            if row.passed is False:
                lines.append(f"  - {row.quantity}: ours {row.cells()[2]}, reference {row.cells()[1]}, "
                             f"tolerance {row.tolerance_text()}" + (f" ({row.note})" if row.note else ""))
        for n in r.notes:
            if n.startswith("Does not agree"):
                lines.append(f"  - {n}")
    devs = [(c, d) for c, r in results for d in r.deviations if d]
    if devs:
        lines += ["", "### Disagreements within passing cases (reported, not failures)", ""]
        lines += [f"- **{c.id}**: {d}." for c, d in devs]
    if not_counted:
        lines += ["", "### Tuned or built-in agreements (not counted as passes)", ""]
        for c, row in not_counted:
            cells = row.cells()
            lines.append(f"- **{c.id}**, {row.quantity}: ours {cells[2]}, reference {cells[1]} "
                         f"({row.status}" + (f": {row.note}" if row.note else "") + ").")
    ordered = [(c, r) for kind, _, _ in PARTS for c, r in results if c.kind == kind]
    group, part = None, None
    for case, r in ordered:
        if case.kind != part:
            part = case.kind
            head, text = next((h, t) for k, h, t in PARTS if k == part)
            lines += ["", f"# {head}", "", text]
            group = None
        if case.group != group:
            group = case.group
            lines += ["", f"## {group}"]
        lines += ["", f'<a id="{case.id}"></a>', "",
                  f"### {case.title} — {_badge(r.status)}", "",
                  f"Case `{case.id}`. Source: {case.source}.", ""]
        if r.status == "SKIPPED":
            lines += [f"SKIPPED: {r.reason}.", ""]
            continue
        if r.status == "ERROR":
            lines += [f"ERROR: {r.reason}", ""]
        if r.rows:
            body = []
            for row in r.rows:
                cells = row.cells()
                if row.note:
                    cells[0] += f" ({row.note})"
                body.append(cells)
            lines += _md_table(["quantity", "reference", "ours", "difference", "tolerance",
                                "result"], body)
            lines.append("")
        for n in r.notes:
            lines += [n, ""]
        for title, header, body in r.tables:
            lines += [f"*{title}*", ""] + _md_table(header, body) + [""]
        for name, caption in r.figures:
            lines += [f"![{caption}](figures/{name})", "", f"*{caption}.*", ""]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines).rstrip() + "\n", encoding="utf-8")


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m wheelrail.validate",
                                 description="Rebuild the wheelrail validation report.")
    ap.add_argument("--quick", action="store_true", help="run the fast subset (CI)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder for validation.md and figures/ (default: the "
                         "repository's docs/)")
    ap.add_argument("--data", type=Path, default=None,
                    help="shared reference data folder (default: $WHEELRAIL_SHARED_DATA or "
                         "../shared/data next to the repository)")
    ap.add_argument("--only", nargs="+", metavar="ID", help="run only these cases")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--json", type=Path, default=None, help="also write the results as JSON")
    ap.add_argument("--no-figures", action="store_true", help="do not draw the PNG figures")
    ap.add_argument("--allow-dirty", action="store_true",
                    help="write the repository's docs/validation.md even from an uncommitted "
                         "tree (the report is then marked as such)")
    args = ap.parse_args(argv)

    if args.list:
        for c in CASES:
            need = f"  [needs {', '.join(c.needs)}]" if c.needs else ""
            print(f"{c.id:24s} {'quick' if c.quick else 'full '}  {c.title}{need}")
        return 0
    cases = list(CASES)
    if args.only:
        unknown = sorted(set(args.only) - {c.id for c in CASES})
        if unknown:
            ap.error(f"unknown case(s) {', '.join(unknown)}; valid: {', '.join(c.id for c in CASES)}")
        cases = [c for c in cases if c.id in args.only]
    elif args.quick:
        cases = [c for c in cases if c.quick]

    data = args.data if args.data is not None else default_data_dir()
    data = data.resolve() if data.is_dir() else None
    if data is None:
        where = args.data if args.data is not None else default_data_dir()
        print(f"shared data folder not found at {where}: cases that need it are SKIPPED",
              file=sys.stderr)
    out = (args.out if args.out is not None else default_out_dir()).resolve()
    git = _git_describe()
    if (git.endswith("-dirty") and out == default_out_dir().resolve()
            and not args.allow_dirty and not args.list):
        print(f"refusing to write {out / 'validation.md'} from an uncommitted tree (git {git}): "
              "commit first, or pass --out DIR for a marked draft (or --allow-dirty)",
              file=sys.stderr)
        return 2
    if git.endswith("-dirty"):
        print(f"warning: uncommitted tree (git {git}); the report is marked as such",
              file=sys.stderr)
    ctx = Context(data, out, figures=not args.no_figures)
    if not ctx.figures and not args.no_figures:
        print("matplotlib not installed: no figures", file=sys.stderr)

    t0 = time.perf_counter()
    results = []
    for case in cases:
        r = run_case(case, ctx)
        results.append((case, r))
        print(f"{r.status:7s} {case.id:24s} {r.seconds:6.2f} s  {r.reason if r.status != 'PASS' else ''}",
              flush=True)
    total = time.perf_counter() - t0
    report = out / "validation.md"
    run = ("selected cases: " + ", ".join(args.only) if args.only
           else "quick subset" if args.quick else "full")
    write_report(report, results, ctx, run=run, total_s=total, git=git)
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({
            "quick": bool(args.quick), "data": str(data) if data else None, "git": git,
            "cases": [{"id": c.id, "title": c.title, "kind": c.kind, "status": r.status,
                       "reason": r.reason,
                       "seconds": r.seconds, "rows": [x.as_dict() for x in r.rows],
                       "figures": [n for n, _ in r.figures]} for c, r in results],
        }, indent=1), encoding="utf-8")
    failed = [c.id for c, r in results if r.status in ("FAIL", "ERROR")]
    print(f"report written to {report}" + (f"; not passed: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
