"""Running and reporting: the default folders, running one case, writing ``validation.md`` and
the command line (``main``)."""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time
import traceback
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import wheelrail as wr

from .framework import Case, CaseResult, Context

#: The repository checkout this package lives in: this file is
#: ``<checkout>/python/wheelrail/validate/report.py``.
_CHECKOUT_DEPTH = 3


def default_data_dir() -> Path:
    """``$WHEELRAIL_SHARED_DATA`` or ``python/wheelrail/../../../shared/data``."""
    env = os.environ.get("WHEELRAIL_SHARED_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[_CHECKOUT_DEPTH + 1] / "shared" / "data"


def default_out_dir() -> Path:
    """``docs/`` of the repository checkout this package lives in, else ``./docs``."""
    root = Path(__file__).resolve().parents[_CHECKOUT_DEPTH]
    if (root / "Cargo.toml").is_file() and (root / "python" / "wheelrail").is_dir():
        return root / "docs"
    return Path.cwd() / "docs"


def _show_path(p: Path) -> str:
    """A path relative to the repository checkout when it is nearby (../shared/data)."""
    root = Path(__file__).resolve().parents[_CHECKOUT_DEPTH]
    try:
        rel = os.path.relpath(p, root)
    except ValueError:
        return str(p)
    return rel if rel.count("..") <= 2 else str(p)


def _git_describe() -> str:
    """``git describe --always --dirty`` of the checkout this package lives in ("" if none)."""
    root = Path(__file__).resolve().parents[_CHECKOUT_DEPTH]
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
    # The case list, the default folders and git describe are looked up on the package, so that
    # replacing them there (``monkeypatch.setattr(wheelrail.validate, "CASES", ...)``) counts.
    import wheelrail.validate as pkg

    all_cases = pkg.CASES

    if args.list:
        for c in all_cases:
            need = f"  [needs {', '.join(c.needs)}]" if c.needs else ""
            print(f"{c.id:24s} {'quick' if c.quick else 'full '}  {c.title}{need}")
        return 0
    cases = list(all_cases)
    if args.only:
        unknown = sorted(set(args.only) - {c.id for c in all_cases})
        if unknown:
            ap.error(f"unknown case(s) {', '.join(unknown)}; valid: {', '.join(c.id for c in all_cases)}")
        cases = [c for c in cases if c.id in args.only]
    elif args.quick:
        cases = [c for c in cases if c.quick]

    data = args.data if args.data is not None else pkg.default_data_dir()
    data = data.resolve() if data.is_dir() else None
    if data is None:
        where = args.data if args.data is not None else pkg.default_data_dir()
        print(f"shared data folder not found at {where}: cases that need it are SKIPPED",
              file=sys.stderr)
    out = (args.out if args.out is not None else pkg.default_out_dir()).resolve()
    git = pkg._git_describe()
    if (git.endswith("-dirty") and out == pkg.default_out_dir().resolve()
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
