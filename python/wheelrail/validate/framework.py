"""Rows, cases and their judgement: the row kinds and their tolerances, the case and
result types, the run-wide context and the figure helpers."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np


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
