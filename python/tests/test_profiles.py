"""Profiles from Python: built-ins, readers, smoothing, parametric builders, errors, plotting.

References: EN 13715 S1002 check values and the UIC60 arc depths from shared/data/profiles.md
(mm there, SI here); the Manchester benchmark files in shared/data/profiles/ (read in place;
the tests fail when they are missing).
"""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wheelrail as wr

MM = 1e-3
UM = 1e-6
DATA = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "profiles"


def data(name):
    p = DATA / name
    assert p.is_file(), f"reference data {p} is missing (the shared data directory next to the repo)"
    return p


# --- built-ins -----------------------------------------------------------------------------


def test_s1002_check_values():
    w = wr.WheelProfile.builtin("S1002")
    checks = {-55: 28.000, -50: 26.909, -40: 16.291, -35: 6.867, -30: 3.922, -20: 1.597,
              -10: 0.523, 0: 0.0, 10: -0.208, 20: -0.312, 30: -0.646, 40: -1.302, 60: -2.636}
    s = np.array(list(checks), dtype=float) * MM
    f = w.eval(s)
    np.testing.assert_allclose(f, np.array(list(checks.values())) * MM, atol=1.0 * UM, rtol=0)
    assert w.name == "S1002"
    assert w.flange_back == -0.070
    assert w.range == pytest.approx((-0.0695, 0.060), abs=1e-15)
    assert len(w.s) == len(w.f) > 800
    assert "S1002" in repr(w) and "flange_back -70.000 mm" in repr(w)


def test_s1002_key_dimensions():
    # EN 13715 S1002 new: flange height 28 mm, Sd 32.5 mm, qR 10.8 mm, flange angle 70 deg.
    w = wr.WheelProfile.builtin("s1002")
    assert w.flange_height == pytest.approx(0.028, abs=1 * UM)
    assert w.flange_thickness == pytest.approx(0.0325, abs=1 * UM)
    # qR is quoted to 0.1 mm (EN 13715): half a unit of that digit (achieved 10.794 mm)
    assert w.qr == pytest.approx(0.0108, abs=0.05 * MM)
    assert math.degrees(w.flange_angle) == pytest.approx(70.0, abs=0.01)
    d = w.dimensions()
    # the flange tip of the definition is at s = -55 mm; achieved to 1.2e-9 m (the tip
    # search's tolerance), bound 10 nm
    assert d["tip_s"] == pytest.approx(-0.055, abs=1e-8)
    assert set(d) == {"flange_height", "flange_thickness", "qr", "flange_angle", "tip_s",
                      "sd_s", "qr_s", "flange_angle_s"}


def test_uic60_depths_and_dimensions():
    r = wr.RailProfile.builtin("UIC60")
    x = np.array([10.0, 20.0, 30.0, 35.0]) * MM
    d = np.array([0.16671, 1.11041, 3.98447, 9.91085]) * MM
    np.testing.assert_allclose(r.eval(x), -d, atol=1 * UM, rtol=0)
    np.testing.assert_allclose(r.eval(-x), -d, atol=1 * UM, rtol=0)
    assert r.eval(0.0) == pytest.approx(0.0, abs=1e-15)
    assert r.crown_radius == pytest.approx(0.300, rel=1e-4)
    # 14 mm below the top the head is on the R13 arc: x = 23.016030 + sqrt(13^2 - 0.949147^2)
    x14 = (23.016030 + math.sqrt(13**2 - 0.949147**2)) * MM
    assert r.gauge_point == pytest.approx(-x14, abs=1 * UM)
    assert r.head_width == pytest.approx(2 * x14, abs=2 * UM)
    assert r.top == pytest.approx((0.0, 0.0), abs=1e-9)
    assert "UIC60" in repr(r)


def test_stand_ins_and_names():
    assert wr.WheelProfile.builtin_names() == ["S1002", "JP1067-WHEEL-STANDIN"]
    assert wr.RailProfile.builtin_names() == ["UIC60", "JP1067-RAIL-STANDIN"]
    w = wr.WheelProfile.builtin("JP1067-WHEEL-STANDIN")
    assert math.degrees(w.flange_angle) == pytest.approx(65.0, abs=0.01)
    assert w.flange_height == pytest.approx(0.027, abs=1 * UM)
    assert w.slope(0.0) == pytest.approx(-1 / 20, abs=1e-9)
    r = wr.RailProfile.builtin("JP1067-RAIL-STANDIN")
    assert r.crown_radius == pytest.approx(0.300, rel=1e-4)


def test_unknown_builtin_lists_the_valid_names():
    with pytest.raises(wr.ProfileError, match="S1003.*S1002, JP1067-WHEEL-STANDIN"):
        wr.WheelProfile.builtin("S1003")
    with pytest.raises(wr.WheelRailError, match="UIC60"):
        wr.RailProfile.builtin("UIC54")


# --- evaluation ----------------------------------------------------------------------------


def test_eval_scalar_and_array_shapes():
    w = wr.WheelProfile.builtin("S1002")
    v = w.eval(0.01)
    assert isinstance(v, float)
    assert isinstance(w.eval(0), float)  # ints are fine
    a = w.eval(np.array([0.0, 0.01]))
    assert isinstance(a, np.ndarray) and a.shape == (2,) and a.dtype == np.float64
    grid = np.linspace(-0.03, 0.03, 12).reshape(3, 4)
    for fn in (w.eval, w.slope, w.curvature, w.second_derivative):
        out = fn(grid)
        assert out.shape == (3, 4)
    assert w.eval([0.0, 0.01]).shape == (2,)  # sequences too
    assert w.eval(np.float32(0.01)) == pytest.approx(v, abs=1e-9)


def test_derivatives_are_consistent():
    w = wr.WheelProfile.builtin("S1002")
    s = np.linspace(-0.02, 0.05, 50)
    h = 1e-6
    np.testing.assert_allclose(w.slope(s), (w.eval(s + h) - w.eval(s - h)) / (2 * h), atol=1e-7)
    np.testing.assert_allclose(
        w.second_derivative(s), (w.slope(s + h) - w.slope(s - h)) / (2 * h), atol=1e-3
    )
    k = w.curvature(s)
    np.testing.assert_allclose(k, w.second_derivative(s) / (1 + w.slope(s) ** 2) ** 1.5)


def test_out_of_range_names_the_value_and_range():
    w = wr.WheelProfile.builtin("S1002")
    with pytest.raises(wr.ProfileError, match=r"s = 0\.07 m is outside the profile range \[-0\.0695, 0\.06\] m"):
        w.eval(0.07)
    with pytest.raises(wr.ProfileError, match="outside the profile range"):
        w.slope(np.array([0.0, -0.08]))
    with pytest.raises(wr.ProfileError, match="NaN"):
        w.eval(float("nan"))
    r = wr.RailProfile.builtin("UIC60")
    with pytest.raises(wr.ProfileError):
        r.curvature(1.0)


# --- from_points and smoothing --------------------------------------------------------------


def test_from_points_interpolates_and_sets_flange_back():
    s = np.linspace(-0.06, 0.05, 40)
    f = 0.01 * np.cos(30 * s)
    w = wr.WheelProfile.from_points(s, f, name="cos")
    np.testing.assert_allclose(w.eval(s), f, atol=1e-15)
    np.testing.assert_array_equal(w.s, s)
    assert w.name == "cos" and w.flange_back == s[0]
    w2 = wr.WheelProfile.from_points(s, f, flange_back=-0.065)
    assert w2.flange_back == -0.065 and w2.name == "points"
    assert w.with_flange_back(-0.07).flange_back == -0.07
    with pytest.raises(wr.OutOfRangeError, match="flange_back"):
        w.with_flange_back(0.01)
    r = wr.RailProfile.from_points(s, -f * f)
    assert r.eval(0.0) == pytest.approx(-1e-4, abs=1e-9)  # 0 is not a knot


@pytest.mark.parametrize(
    "s, f, match",
    [
        ([0.0, 1e-3, 1e-3, 3e-3, 4e-3], [0, 0, 0, 0, 0], r"increase strictly: s\[2\]"),
        ([0.0, 2e-3, 1e-3, 3e-3, 4e-3], [0, 0, 0, 0, 0], r"increase strictly: s\[2\]"),
        ([0.0, 1e-3, 2e-3, 3e-3], [0, float("nan"), 0, 0], "point 1 is not finite"),
        ([0.0, 1e-3, 2e-3, float("inf")], [0, 0, 0, 0], "point 3 is not finite"),
        ([0.0, 1e-3, 2e-3], [0, 0, 0], "3 points; at least 4"),
        ([0.0, 1e-3, 2e-3, 3e-3], [0, 0, 0], "differ in length"),
    ],
)
def test_from_points_rejects_bad_points(s, f, match):
    with pytest.raises(wr.ProfileError, match=match):
        wr.WheelProfile.from_points(s, f)
    with pytest.raises(wr.ProfileError, match=match):
        wr.RailProfile.from_points(s, f)


def _noisy_s1002(sigma, seed=1):
    w = wr.WheelProfile.builtin("S1002")
    s = np.linspace(-0.069, 0.0595, 1300)
    rng = np.random.default_rng(seed)
    return w, s, w.eval(s) + sigma * rng.standard_normal(s.size)


def test_smoothing_reduces_noise():
    sigma = 5 * UM
    w, s, noisy = _noisy_s1002(sigma)
    raw = wr.WheelProfile.from_points(s, noisy)
    sm = wr.WheelProfile.from_points(s, noisy, target_rms=sigma)
    # Interior (1.5 mm in from the ends): the smoothing spline's natural ends (g'' = 0) bias
    # the fit where the true profile is strongly curved at its end, here the flange back
    # (about 11 µm RMS over the first 1.5 mm at sigma = 5 µm); smoothing.rs documents it.
    x = np.linspace(s[0] + 1.5e-3, s[-1] - 1.5e-3, 20001)
    err_raw = np.sqrt(np.mean((raw.eval(x) - w.eval(x)) ** 2))
    err_sm = np.sqrt(np.mean((sm.eval(x) - w.eval(x)) ** 2))
    assert err_sm < 0.5 * err_raw, (err_sm, err_raw)
    # same fit by giving lambda, or by smoothing the interpolant's knots
    lam_fit = wr.WheelProfile.from_points(s, noisy, smoothing=1e-11)
    again = raw.smoothed(smoothing=1e-11)
    np.testing.assert_array_equal(lam_fit.f, again.f)
    # lambda -> infinity: the least-squares line. With 1300 points the pentadiagonal system's
    # condition grows like n^4 (~3e12), which floors the agreement at ~1e-8 m (measured
    # 0.9e-8 to 1.8e-8 m for lambda = 1e8 .. 1e14 m^3); the 1/lambda convergence itself is
    # tested in Rust on 40 points.
    line = wr.RailProfile.from_points(s, noisy, smoothing=1e8)
    b, a = np.polyfit(s, noisy, 1)
    np.testing.assert_allclose(line.eval(s), a + b * s, atol=3e-8, rtol=0)


def test_smoothing_argument_errors():
    _, s, noisy = _noisy_s1002(5 * UM)
    with pytest.raises(wr.ProfileError, match="not both"):
        wr.WheelProfile.from_points(s, noisy, smoothing=1e-11, target_rms=5e-6)
    with pytest.raises(wr.ProfileError, match="weights only apply"):
        wr.WheelProfile.from_points(s, noisy, weights=np.ones_like(s))
    with pytest.raises(wr.OutOfRangeError, match="lambda = -1"):
        wr.WheelProfile.from_points(s, noisy, smoothing=-1.0)
    with pytest.raises(wr.OutOfRangeError, match="weights"):
        wr.WheelProfile.from_points(s, noisy, smoothing=1e-11, weights=np.zeros_like(s))
    with pytest.raises(wr.ProfileError, match="not reachable"):
        wr.WheelProfile.from_points(s, noisy, target_rms=1.0)
    with pytest.raises(wr.ProfileError, match="give smoothing"):
        wr.WheelProfile.builtin("S1002").smoothed()


@settings(max_examples=60, deadline=None)
@given(
    gaps=st.lists(st.floats(1e-5, 1e-2), min_size=3, max_size=60),
    seed=st.integers(0, 2**32 - 1),
)
def test_spline_passes_through_random_points(gaps, seed):
    s = np.concatenate([[0.0], np.cumsum(gaps)])
    f = np.random.default_rng(seed).uniform(-0.05, 0.05, s.size)
    r = wr.RailProfile.from_points(s, f)
    np.testing.assert_allclose(r.eval(s), f, rtol=0, atol=1e-9 * np.max(np.abs(f)))


# --- files ---------------------------------------------------------------------------------


def test_manchester_files():
    w = wr.WheelProfile.from_file(data("MBench_S1002_v3.prw"))
    assert w.name == "MBench_S1002_v3"
    assert w.range[0] == pytest.approx(-0.069612628, abs=1e-12)
    b = wr.WheelProfile.builtin("S1002")
    x = np.linspace(-0.069, 0.060, 20001)
    assert np.max(np.abs(w.eval(x) - b.eval(x))) < 10 * UM
    w70 = wr.WheelProfile.from_file(data("MBench_S1002_v3.prw"), flange_back=-0.070)
    assert w70.flange_thickness == pytest.approx(0.0325, abs=5 * UM)
    assert wr.WheelProfile.from_file(data("MBench_S1002_v3.prw"), units="mm").range == w.range
    r = wr.RailProfile.from_file(data("MBench_UIC60_v3.prr"))
    # profiles.md: gauge point at y = -43.031 mm (3 decimals, linear interpolation of the
    # points); the spline through the file gives -43.0329 mm (see the Rust test for why)
    assert r.gauge_point == pytest.approx(-0.043031, abs=2.5 * UM)
    # the file's origin is its highest point (profiles.md). Achieved: z 7e-11 m, s 6 µm; on
    # the flat 300 mm crown a height error h moves the apex by sqrt(2 R h), 8 µm for
    # h = 1e-10 m, so s is bounded at 20 µm and z at 1 nm
    assert abs(r.top[0]) < 20 * UM and abs(r.top[1]) < 1e-9


def test_file_errors():
    with pytest.raises(wr.FileFormatError, match="units.len.f = 1000"):
        wr.WheelProfile.from_file(data("MBench_S1002_v3.prw"), units="m")
    with pytest.raises(wr.FileFormatError, match=r"wheel profile \(header type = 1\)"):
        wr.RailProfile.from_file(data("MBench_S1002_v3.prw"))
    with pytest.raises(wr.FileFormatError, match=r"rail profile \(header type = 0\)"):
        wr.WheelProfile.from_file(data("MBench_UIC60_v3.prr"))
    with pytest.raises(OSError):
        wr.WheelProfile.from_file("/nonexistent/profile.csv")


def test_csv_round_trip_and_units(tmp_path):
    w = wr.WheelProfile.builtin("S1002")
    for units in ("mm", "m"):
        p = tmp_path / f"s1002_{units}.csv"
        w.to_csv(p, units=units)
        back = wr.WheelProfile.from_file(p, units=units)
        x = np.linspace(-0.0695, 0.060, 5001)
        np.testing.assert_allclose(back.eval(x), w.eval(x), atol=1e-15, rtol=0)
    # default units for CSV: mm
    assert wr.WheelProfile.from_file(tmp_path / "s1002_mm.csv").range == pytest.approx(w.range)
    r = wr.RailProfile.builtin("UIC60")
    p = tmp_path / "uic60.dat"
    r.to_csv(p)
    assert wr.RailProfile.from_file(p, format="csv").eval(0.02) == pytest.approx(r.eval(0.02), abs=1e-15)
    with pytest.raises(wr.OutOfRangeError, match='unknown units "inch"; valid values: "mm", "m"'):
        wr.WheelProfile.from_file(p, units="inch")
    with pytest.raises(wr.OutOfRangeError, match='unknown format "xml"'):
        wr.WheelProfile.from_file(p, format="xml")


def test_malformed_and_folding_files(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("s;f\n0;0\n1;1\n2;2,5x\n3;3\n")
    with pytest.raises(wr.FileFormatError, match=r"bad\.csv:4:"):
        wr.WheelProfile.from_file(bad)
    fold = tmp_path / "fold.csv"
    fold.write_text("0 0\n1 1\n2 2\n1.5 3\n4 4\n")
    with pytest.raises(wr.ProfileError, match="folds back"):
        wr.RailProfile.from_file(fold)
    prw = tmp_path / "bad.prw"
    text = data("MBench_S1002_v3.prw").read_text()
    lines = text.splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("6.8837884E+01"))
    lines[k] = "6.8837884E+01 1.63x"
    prw.write_text("\n".join(lines) + "\n")
    with pytest.raises(wr.FileFormatError, match=rf"bad\.prw:{k + 1}:"):
        wr.WheelProfile.from_file(prw)
    # a SIMPACK file whose points fold back
    pts = "\n".join(["0 0", "1 0.1", "2 0.2", "1.5 0.3", "3 0.4"])
    folded = tmp_path / "fold.prr"
    folded.write_text(f"header.begin\n type = 0\nheader.end\nspline.begin\n point.begin\n{pts}\n point.end\nspline.end\n")
    with pytest.raises(wr.ProfileError, match="folds back"):
        wr.RailProfile.from_file(folded)


def test_file_smoothing(tmp_path):
    sigma = 5 * UM
    w, s, noisy = _noisy_s1002(sigma, seed=7)
    p = tmp_path / "measured.csv"
    np.savetxt(p, np.column_stack([s, noisy]) * 1e3, delimiter=",", header="s [mm], f [mm]")
    sm = wr.WheelProfile.from_file(p, units="mm", target_rms=sigma, flange_back=-0.070)
    x = np.linspace(s[0], s[-1], 5001)
    assert np.sqrt(np.mean((sm.eval(x) - w.eval(x)) ** 2)) < 3 * UM
    assert sm.flange_back == -0.070 and sm.name == "measured"


# --- parametric builders -------------------------------------------------------------------


def test_parametric_wheel():
    p = wr.ParametricWheel()
    # defaults come from the Rust Default (one source of truth)
    assert (p.tread_slope, p.flange_height, p.root_radius, p.tip_radius) == (0.025, 0.028, 0.013, 0.012)
    assert (p.flange_thickness, p.flange_back, p.field_width, p.back_inset) == (0.0325, -0.070, 0.060, 0.0005)
    assert p.flange_angle == math.radians(65)
    w = p.build(name="generic")
    assert w.name == "generic"
    assert w.flange_height == pytest.approx(p.flange_height, abs=1 * UM)
    assert w.flange_thickness == pytest.approx(p.flange_thickness, abs=1 * UM)
    assert math.degrees(w.flange_angle) == pytest.approx(65.0, abs=0.01)
    assert w.flange_back == p.flange_back
    p.flange_angle = math.radians(70)
    p.tread_slope = 1 / 20
    w70 = p.build()
    assert math.degrees(w70.flange_angle) == pytest.approx(70.0, abs=0.01)
    assert w70.slope(0.0) == pytest.approx(-0.05, abs=1e-9)
    same = wr.WheelProfile.parametric(flange_angle=math.radians(70), tread_slope=1 / 20)
    np.testing.assert_array_equal(same.f, w70.f)
    assert p.back_radius > 0
    assert "ParametricWheel(" in repr(p) and "70.000 deg" in repr(p)
    j = wr.ParametricWheel.jp1067().build()
    np.testing.assert_array_equal(j.f, wr.WheelProfile.builtin("JP1067-WHEEL-STANDIN").f)


def test_parametric_wheel_errors():
    with pytest.raises(wr.OutOfRangeError, match="root_radius = -0.01 is invalid"):
        wr.ParametricWheel(root_radius=-0.01).build()
    with pytest.raises(wr.OutOfRangeError, match="flange_angle"):
        wr.ParametricWheel(flange_angle=math.radians(95)).build()
    with pytest.raises(wr.ProfileError, match="no straight flank"):
        wr.ParametricWheel(root_radius=0.03, tip_radius=0.03).build()
    with pytest.raises(TypeError):
        wr.ParametricWheel(flange_hieght=0.03)  # misspelt keyword
    with pytest.raises(TypeError):
        wr.WheelProfile.parametric(flange_hieght=0.03)


def test_parametric_rail():
    p = wr.ParametricRail()
    assert (p.crown_radius, p.crown_width, p.shoulder_radius, p.shoulder_width) == (0.3, 0.020456, 0.08, 0.052053)
    assert (p.corner_radius, p.head_width, p.flank_slope, p.flank_depth) == (0.013, 0.072, None, 0.035)
    u = wr.RailProfile.builtin("UIC60")
    r = p.build()
    np.testing.assert_array_equal(r.f, u.f)
    assert 1 / p.derived_flank_slope == pytest.approx(20.1179, abs=1e-3)
    # imposing the nominal 1:20 flank instead reproduces UIC60's check depths within 1 µm
    q = wr.ParametricRail(shoulder_width=None, flank_slope=1 / 20)
    x = np.array([10.0, 20.0, 30.0, 35.0]) * MM
    np.testing.assert_allclose(q.build().eval(x), u.eval(x), atol=1 * UM, rtol=0)
    assert q.derived_shoulder_width == pytest.approx(0.052053, abs=2 * UM)
    with pytest.raises(wr.ProfileError, match="exactly one of shoulder_width"):
        wr.ParametricRail(flank_slope=0.05).build()
    with pytest.raises(wr.OutOfRangeError, match="corner_radius"):
        wr.RailProfile.parametric(corner_radius=-1.0)
    assert "ParametricRail(" in repr(wr.ParametricRail.jp1067())


# --- plotting ------------------------------------------------------------------------------


def test_plot_profile(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ax = wr.plot_profile(wr.WheelProfile.builtin("S1002"))
    assert ax.get_xlabel().startswith("s [mm]") and ax.yaxis_inverted()
    ax2 = wr.plot_profile(wr.RailProfile.builtin("UIC60"), show_knots=True)
    assert "z_r" in ax2.get_ylabel()
    ax.figure.savefig(tmp_path / "w.png")
    plt.close("all")
    with pytest.raises(TypeError, match="WheelProfile or RailProfile"):
        wr.plot_profile(np.zeros(3))


def test_plot_profile_without_matplotlib(monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match="pip install matplotlib"):
        wr.plot_profile(wr.WheelProfile.builtin("S1002"))


def test_exports():
    for name in ("WheelProfile", "RailProfile", "ParametricWheel", "ParametricRail", "plot_profile"):
        assert name in wr.__all__ and hasattr(wr, name)


def test_example_runs(tmp_path, capsys):
    import runpy

    ns = runpy.run_path(str(Path(__file__).resolve().parents[2] / "examples" / "profiles.py"), run_name="example")
    ns["main"].__globals__["OUT"] = tmp_path
    ns["main"]()
    out = capsys.readouterr().out
    assert (tmp_path / "profiles.png").stat().st_size > 10_000
    assert "S1002" in out and "flange height  28.000 mm" in out and "Sd  32.500 mm" in out
    assert "MBench_UIC60_v3" in out  # the benchmark files are part of the test data


def test_stubs_match_the_extension():
    """The hand-written _core.pyi against the built module (mypy's stubtest)."""
    pytest.importorskip("mypy.stubtest", reason="stub check needs mypy (pip install mypy)")
    import subprocess

    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "--ignore-disjoint-bases", "wheelrail._core"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
