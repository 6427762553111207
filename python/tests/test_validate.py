"""The validation report command: the quick subset passes, a case outside its tolerance fails
the run, missing reference data is SKIPPED (not failed), and the tolerance logic itself."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

import wheelrail.validate as v

DATA = v.default_data_dir()


def run_main(*args):
    return v.main([str(a) for a in args])


def test_quick_run_writes_the_report_and_every_case_that_ran_passed(tmp_path):
    out = tmp_path / "report"
    proc = subprocess.run(
        [sys.executable, "-m", "wheelrail.validate", "--quick", "--out", str(out),
         "--json", str(out / "results.json")],
        capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    report = (out / "validation.md").read_text(encoding="utf-8")
    results = json.loads((out / "results.json").read_text(encoding="utf-8"))
    ids = {c["id"]: c for c in results["cases"]}
    assert set(ids) == {c.id for c in v.CASES if c.quick}
    for c in results["cases"]:
        assert c["status"] in ("PASS", "SKIPPED"), (c["id"], c["status"], c["reason"])
        if c["status"] == "PASS":
            assert any(r["status"] == "PASS" for r in c["rows"]), c["id"]
            assert all(r["status"] != "FAIL" for r in c["rows"]), c["id"]
        assert f'<a id="{c["id"]}"></a>' in report
    # the cases that need no data always run
    for c in v.CASES:
        if c.quick and not c.needs:
            assert ids[c.id]["status"] == "PASS", c.id
    assert "## What does not agree" in report and "FAIL" not in report.split("## Contact")[0]
    if v._have_matplotlib():
        assert (out / "figures" / "fastsim_convergence.png").stat().st_size > 10_000
        assert "figures/fastsim_convergence.png" in report


@pytest.mark.skipif(not DATA.is_dir(), reason="shared data folder not present")
def test_quick_run_uses_the_shared_data_when_present(tmp_path):
    assert run_main("--only", "kalker_table", "profile_manchester", "hertz", "--out", tmp_path,
                    "--json", tmp_path / "r.json", "--no-figures") == 0
    res = json.loads((tmp_path / "r.json").read_text())
    assert [c["status"] for c in res["cases"]] == ["PASS", "PASS", "PASS"]
    # the quoted reference values were found in the data files
    hertz = res["cases"][0]
    assert any(r["quantity"].startswith("reference values quoted") and r["status"] == "PASS"
               for r in hertz["rows"])


def test_missing_data_is_skipped_not_failed(tmp_path):
    missing = tmp_path / "no-such-folder"
    code = run_main("--only", "kalker_table", "profile_manchester", "hertz", "--data", missing,
                    "--out", tmp_path, "--json", tmp_path / "r.json", "--no-figures")
    assert code == 0
    res = {c["id"]: c for c in json.loads((tmp_path / "r.json").read_text())["cases"]}
    assert res["kalker_table"]["status"] == "SKIPPED"
    assert res["profile_manchester"]["status"] == "SKIPPED"
    assert "reference data not found" in res["profile_manchester"]["reason"]
    assert res["hertz"]["status"] == "PASS"  # quoted references, no cross-check without data
    report = (tmp_path / "validation.md").read_text()
    assert "SKIPPED: reference data not found" in report


def test_a_case_outside_its_tolerance_fails_the_run(tmp_path, monkeypatch):
    # Perturb one quoted reference by 2 % (the tolerance is 0.1 %): the Hertz case must fail,
    # the report must say FAIL and the command must return 1.
    monkeypatch.setitem(v.REF_HERTZ, "a", 8.16e-3)
    code = run_main("--only", "hertz", "--out", tmp_path, "--no-figures", "--data",
                    tmp_path / "none")
    assert code == 1
    report = (tmp_path / "validation.md").read_text()
    assert "**FAIL**" in report
    assert "semi-axis a (rolling direction): ours 8.00001 mm, reference 8.16 mm" in report


def test_a_crashing_case_is_an_error_and_fails_the_run(tmp_path, monkeypatch):
    def broken(ctx):
        raise RuntimeError("deliberately broken")

    case = v.Case("broken", "a case that raises", "Test", "none", broken, quick=True)
    monkeypatch.setattr(v, "CASES", v.CASES + [case])
    assert run_main("--only", "broken", "--out", tmp_path, "--no-figures") == 1
    report = (tmp_path / "validation.md").read_text()
    assert "**ERROR**" in report and "deliberately broken" in report


@pytest.mark.parametrize("mu", v.NADAL_MU)
def test_the_nadal_reference_is_the_formula(mu):
    d = math.radians(65.0)
    assert v.nadal(d, mu) == pytest.approx((math.tan(d) - mu) / (1 + mu * math.tan(d)), rel=1e-15)


def test_row_judgement():
    assert v.close("x", 1.0005, 1.0, rel_tol=1e-3).passed
    assert not v.close("x", 1.0015, 1.0, rel_tol=1e-3).passed
    assert v.close("x", 1e-7, 0.0, abs_tol=1e-6).passed
    assert not v.close("x", 2e-6, 0.0, abs_tol=1e-6).passed
    # absolute and relative parts add up
    assert v.close("x", 1.0 + 0.02 + 9e-6, 1.0, abs_tol=1e-5, rel_tol=0.02).passed
    assert not v.close("x", 1.0 + 0.02 + 2e-5, 1.0, abs_tol=1e-5, rel_tol=0.02).passed
    # NaN never passes
    assert not v.close("x", float("nan"), 1.0, rel_tol=1.0).passed
    assert v.within("x", 6.2e-3, 6.0e-3, 6.5e-3, lo_open=True).passed
    assert not v.within("x", 6.0e-3, 6.0e-3, 6.5e-3, lo_open=True).passed
    assert not v.within("x", 1e-5, 5e-5, None).passed
    assert v.flag("x", True).passed and not v.flag("x", False).passed
    assert v.info("x", 3.0).passed is None
    res = v.CaseResult(rows=[v.close("a", 1.0, 1.0), v.info("b", 2.0)]).finish()
    assert res.status == "PASS"
    res = v.CaseResult(rows=[v.close("a", 1.0, 1.0), v.close("c", 2.0, 1.0)]).finish()
    assert res.status == "FAIL" and "c" in res.reason
    assert v.CaseResult(rows=[v.info("b", 2.0)]).finish().status == "ERROR"


def test_list_and_unknown_case(capsys):
    assert run_main("--list") == 0
    out = capsys.readouterr().out
    assert all(c.id in out for c in v.CASES)
    with pytest.raises(SystemExit):
        run_main("--only", "no_such_case")


def test_default_paths_point_at_the_checkout():
    here = Path(v.__file__).resolve()  # <checkout>/python/wheelrail/validate/__init__.py
    assert v.default_data_dir() == here.parents[4] / "shared" / "data" or \
        v.default_data_dir() == Path(__import__("os").environ["WHEELRAIL_SHARED_DATA"])
    if (here.parents[3] / "Cargo.toml").is_file():
        assert v.default_out_dir() == here.parents[3] / "docs"


def test_outside_comparisons_and_consistency_checks_are_separate(tmp_path):
    kinds = {c.id: c.kind for c in v.CASES}
    assert set(kinds.values()) == {"outside", "consistency"}
    # rigid vs table vs on-line search share one surface search; the files against the
    # built-ins go through the same solver; the convergence study compares FASTSIM with
    # itself; hybrid against online shares the on-line search: none of these is validation
    for cid in ("manchester_consistency", "manchester_files", "fastsim_convergence",
                "flange_climb_modes"):
        assert kinds[cid] == "consistency", cid
    for cid in ("hertz", "kalker_table", "kalker_linear", "fastsim_contact",
                "fastsim_contact_grid", "profile_s1002", "manchester_a22", "flange_climb"):
        assert kinds[cid] == "outside", cid
    assert run_main("--only", "hertz", "fastsim_convergence", "--out", tmp_path,
                    "--no-figures") == 0
    report = (tmp_path / "validation.md").read_text(encoding="utf-8")
    part1 = report.index("# Part 1: comparisons with outside sources")
    part2 = report.index("# Part 2: internal consistency checks (not validation)")
    assert part1 < report.index('<a id="hertz">') < part2 < report.index('<a id="fastsim_convergence">')


def test_no_reference_comes_from_the_code_under_test(monkeypatch):
    # Kalker's linear theory is evaluated with CONTACT's coefficients (test_vectors.md), not
    # with our interpolation: breaking ours must not change the references.
    refs = v._kalker_linear_refs()

    def broken(*a, **k):
        raise AssertionError("the reference used wr.kalker_coefficients")

    monkeypatch.setattr(v.wr, "kalker_coefficients", broken)
    assert v._kalker_linear_refs() == refs
    g, a, b = v.MATERIAL["G"], v.REF_FASTSIM["a"], v.REF_FASTSIM["b"]
    assert refs["Fx, ξ = 1e-6"][1] == -g * a * b * 5.204 * 1e-6


def test_the_strip_layout_is_not_judged_with_a_widened_tolerance(tmp_path):
    # CONTACT's 200 x 200 values are for CONTACT's grid layout; the strip layout's difference
    # is reported, never judged with a tolerance widened by our own error estimate.
    res = v.case_fastsim_contact(v.Context(None, tmp_path, figures=False)).finish()
    strips = [r for r in res.rows if "default strips" in r.quantity and "Fx" not in r.quantity]
    assert len(strips) == 4 and all(r.kind == "info" for r in strips)
    assert all("CONTACT grid error" not in r.tolerance_text() for r in res.rows)


@pytest.mark.skipif(not (DATA / "contact" / "fastsim_cases.csv").is_file(),
                    reason="CONTACT reference outputs not present")
def test_contact_grid_layout_is_measured_on_contacts_own_grids(tmp_path):
    res = v.case_fastsim_contact_grid(v.Context(DATA, tmp_path, figures=False)).finish()
    assert res.status == "PASS"
    # the grids are identical: the same number of elements in contact as CONTACT's ncon
    counts = [r for r in res.rows if "elements in contact" in r.quantity]
    assert len(counts) == 4 and all(r.passed for r in counts)
    # 40 x 40 is reported (1.2-2.3 % off CONTACT), 200 x 200 judged at 1 %
    coarse = [r for r in res.rows if "40 × 40:" in r.quantity]
    fine = [r for r in res.rows if "200 × 200:" in r.quantity]
    assert len(coarse) == 4 and all(r.kind == "info" for r in coarse)
    assert len(fine) == 4 and all(r.kind == "close" and r.passed for r in fine)
    worst40 = max(abs(r.difference() / r.reference) for r in coarse)
    assert 0.01 < worst40 < 0.03, worst40  # measured 2.3 %: the fastsim.rs docs quote it
    assert any("40 × 40" in d for d in res.deviations)


def test_tuned_and_built_in_rows_are_shown_but_never_counted():
    t = v.tuned("jump time", 0.1049, 0.105, "s")
    b = v.built_in("peak angle", math.radians(65.0), math.radians(65.0), "deg")
    assert t.passed is None and b.passed is None
    assert t.status.startswith("tuned") and b.status.startswith("built in")
    assert t.difference() == pytest.approx(-1e-4)
    # a case with only tuned / built-in rows has no judged comparison: an ERROR, not a PASS
    assert v.CaseResult(rows=[t, b]).finish().status == "ERROR"
    res = v.CaseResult(rows=[t, b, v.close("a", 1.0, 1.0)]).finish()
    assert res.status == "PASS" and sum(r.passed is True for r in res.rows) == 1


def test_a_dirty_tree_is_refused_for_docs_and_marked_elsewhere(tmp_path, monkeypatch):
    docs = tmp_path / "docs"
    monkeypatch.setattr(v, "_git_describe", lambda: "abc1234-dirty")
    monkeypatch.setattr(v, "default_out_dir", lambda: docs)
    assert run_main("--only", "hertz", "--no-figures") == 2
    assert not (docs / "validation.md").exists()
    assert run_main("--only", "hertz", "--no-figures", "--allow-dirty") == 0
    assert "WARNING: generated from an uncommitted (-dirty) tree" in (docs / "validation.md").read_text()
    other = tmp_path / "draft"
    assert run_main("--only", "hertz", "--no-figures", "--out", other) == 0
    text = (other / "validation.md").read_text()
    assert "WARNING" in text and "git abc1234-dirty" in text
    monkeypatch.setattr(v, "_git_describe", lambda: "abc1234")
    assert run_main("--only", "hertz", "--no-figures", "--out", other) == 0
    text = (other / "validation.md").read_text()
    assert "WARNING" not in text and "git abc1234;" in text
