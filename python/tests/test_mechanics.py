"""Contact mechanics from Python: Hertz, Kalker, FASTSIM (references: shared/data/test_vectors.md)."""

import math
import threading

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import wheelrail as wr

CASE = dict(a=8e-3, b=4e-3, normal_force=82e3, mu=0.3, shear_modulus=82e9, poisson=0.28)
MUN = 0.3 * 82e3


def test_hertz_contact_vector():
    # CONTACT fastsim.inp case 1, tolerance 1e-3
    hz = wr.hertz(A=0.8464, B=2.406, normal_force=82e3, young=209.92e9, poisson=0.28)
    assert hz.a == pytest.approx(8.000e-3, rel=1e-3)
    assert hz.b == pytest.approx(4.000e-3, rel=1e-3)
    assert hz.penetration == pytest.approx(9.266e-5, rel=1e-3)
    assert hz.p_max == pytest.approx(1223e6, rel=1e-3)
    assert hz.hertz_constant == pytest.approx(9.19e10, rel=1e-3)
    assert hz.hertz_constant * hz.penetration**1.5 == pytest.approx(82e3, rel=1e-12)
    back = wr.hertz_from_penetration(A=0.8464, B=2.406, penetration=hz.penetration)
    assert back.normal_force == pytest.approx(82e3, rel=1e-12)


def test_hertz_design_names_are_aliases():
    # DESIGN.md names kept for outside callers: approach = penetration, stiffness =
    # hertz_constant, hertz_from_approach = hertz_from_penetration
    hz = wr.hertz(A=0.8464, B=2.406, normal_force=82e3)
    assert hz.approach == hz.penetration and hz.stiffness == hz.hertz_constant
    by_p = wr.hertz_from_penetration(0.8464, 2.406, penetration=9e-5)
    by_a = wr.hertz_from_approach(0.8464, 2.406, approach=9e-5)
    assert (by_a.normal_force, by_a.a, by_a.b) == (by_p.normal_force, by_p.a, by_p.b)
    with pytest.raises(wr.OutOfRangeError, match="penetration"):
        wr.hertz_from_approach(0.8464, 2.406, approach=1.0)


def test_hertz_circle_closed_form():
    # Johnson 1985 ch. 4 (circle): a^3 = 3 N / (4 E* (A + B)), E* = E / (2 (1 - nu^2))
    es = 209.92e9 / (2 * (1 - 0.28**2))
    hz = wr.hertz(A=2.0, B=2.0, normal_force=50e3)
    a = (3 * 50e3 / (4 * es * 4.0)) ** (1 / 3)
    assert hz.a == pytest.approx(a, rel=1e-12) and hz.b == pytest.approx(a, rel=1e-12)
    assert hz.penetration == pytest.approx(a * a * 4.0, rel=1e-12)


def test_relative_curvatures_and_errors():
    A, B = wr.relative_curvatures(0.46, 0.05, 0.0, 1 / 0.3)
    assert A == pytest.approx(math.cos(0.05) / 0.92) and B == pytest.approx(1 / 0.6)
    with pytest.raises(wr.OutOfRangeError, match="curvature_wheel"):
        wr.relative_curvatures(0.46, 0.0, -5.0, 3.0)
    with pytest.raises(wr.OutOfRangeError, match="normal_force"):
        wr.hertz(A=1.0, B=1.0, normal_force=-1.0)
    with pytest.raises(wr.WheelRailError):
        wr.hertz(A=0.0, B=1.0, normal_force=1.0)
    with pytest.raises(wr.OutOfRangeError, match="poisson"):
        wr.kalker_coefficients(a_over_b=1.0, poisson=0.5)


def test_kalker_coefficients():
    # test_vectors.md: a/b = 2, nu = 0.28
    c11, c22, c23, c33 = wr.kalker_coefficients(a_over_b=2.0, poisson=0.28)
    assert (c11, c22, c23) == pytest.approx((5.204, 4.971, 2.657), rel=2e-4)
    # a table node (Kalker Table E.3, a/b = 1, nu = 0.25)
    assert wr.kalker_coefficients(1.0, 0.25) == pytest.approx((4.12, 3.67, 1.47, 1.22), rel=1e-9)


@pytest.mark.parametrize("bound,fy,mz", [("parabolic", -0.6359, -37.98), ("elliptic", -0.5956, -45.30)])
def test_fastsim_contact_cases(bound, fy, mz):
    # CONTACT fastsim.inp cases 5, 6 at 200 x 200 on CONTACT's grid layout: the source's 1 %
    # (test_vectors.md), about 3 times the largest achieved difference (0.31 %, elliptic Mz)
    f = wr.fastsim(xi=0.0, eta=-6.25e-4, phi=0.625, nx=200, ny=200, bound=bound, grid="contact", **CASE)
    assert f.fy / MUN == pytest.approx(fy, rel=0.01)
    assert f.mz == pytest.approx(mz, rel=0.01)
    # the default strip layout: same signs, and within 0.3 % of the converged values. These
    # are REGRESSION values, not references: Richardson limits of our own CONTACT-layout
    # results at 500 and 1000 elements (Rust test fastsim_layouts_converge_to_the_same_limit);
    # a consistency check between two layouts. Achieved: within 0.2 %.
    s = wr.fastsim(xi=0.0, eta=-6.25e-4, phi=0.625, nx=200, ny=200, bound=bound, **CASE)
    REGRESSION_LIMITS = {"parabolic": (-0.6472, -37.64), "elliptic": (-0.5961, -44.62)}
    lim = REGRESSION_LIMITS[bound]
    assert s.fy / MUN == pytest.approx(lim[0], rel=3e-3) and s.mz == pytest.approx(lim[1], rel=3e-3)
    assert abs(s.fx) < 1e-9 * MUN


def test_fastsim_linear_limit_and_saturation():
    # Kalker's linear theory with CONTACT's C11 = 5.204 (test_vectors.md), not our own
    # interpolation. Achieved 0.0007 %; bound 0.05 %: the 4-digit coefficient carries up to
    # 0.01 %, a few times over (test_vectors.md only asks for < 1 % at 100 x 100).
    c11 = 5.204
    f = wr.fastsim(xi=1e-6, eta=0.0, phi=0.0, nx=100, ny=100, **CASE)
    assert f.fx == pytest.approx(-82e9 * 8e-3 * 4e-3 * c11 * 1e-6, rel=5e-4)
    # consistency with our linear-theory model (our C11 is 0.006 % from CONTACT's)
    lin = wr.kalker_linear(a=8e-3, b=4e-3, xi=1e-6, eta=0.0, phi=0.0)
    assert f.fx == pytest.approx(lin.fx, rel=5e-4)
    for bound in ("parabolic", "elliptic"):
        s = wr.fastsim(xi=0.1, eta=0.0, phi=0.0, bound=bound, **CASE)
        assert 0.995 < s.tangential / MUN <= 1.0 + 1e-12


def test_fastsim_batch_matches_single_and_fills_out():
    xi = np.linspace(-0.01, 0.01, 41)
    res = wr.fastsim_batch(xi=xi, eta=-6.25e-4, phi=0.625, nx=15, ny=12, **CASE)
    assert res.shape == (41, 3)
    for i in (0, 17, 40):
        f = wr.fastsim(xi=xi[i], eta=-6.25e-4, phi=0.625, nx=15, ny=12, **CASE)
        assert tuple(res[i]) == (f.fx, f.fy, f.mz)
    out = np.empty((41, 3))
    ret = wr.fastsim_batch(xi=xi, eta=0.0, phi=0.0, out=out, **CASE)
    assert ret is out
    neg = wr.fastsim_batch(xi=-xi, eta=0.0, phi=0.0, **CASE)
    np.testing.assert_array_equal(neg, -out)  # odd in the creepages
    with pytest.raises(ValueError, match="shape"):
        wr.fastsim_batch(xi=xi, eta=0.0, phi=0.0, out=np.empty((40, 3)), **CASE)
    with pytest.raises(ValueError, match="common length"):
        wr.fastsim_batch(xi=xi, eta=np.zeros(3), phi=0.0, **CASE)
    with pytest.raises(ValueError, match="grid"):
        wr.fastsim(xi=0.0, eta=0.0, phi=0.0, grid="hex", **CASE)
    with pytest.raises(ValueError, match="bound"):
        wr.fastsim(xi=0.0, eta=0.0, phi=0.0, bound="square", **CASE)
    with pytest.raises(wr.OutOfRangeError, match="nx"):
        wr.fastsim(xi=0.0, eta=0.0, phi=0.0, nx=0, **CASE)


def test_fastsim_errors_name_the_keyword_passed():
    # the core calls them spin and friction; the FASTSIM/Kalker functions keep Kalker's phi
    # and mu (DESIGN.md), and their errors name those
    bad_mu = dict(CASE, mu=-0.1)
    with pytest.raises(wr.OutOfRangeError, match=r"\bmu = -0\.1"):
        wr.fastsim(xi=0.0, eta=0.0, phi=0.0, **bad_mu)
    with pytest.raises(wr.OutOfRangeError, match=r"\bmu = -0\.1"):
        wr.fastsim_maps(xi=0.0, eta=0.0, phi=0.0, **bad_mu)
    with pytest.raises(wr.OutOfRangeError, match=r"\bphi = "):
        wr.fastsim_batch(xi=0.0, eta=0.0, phi=np.array([0.0, 1e9]), **CASE)
    with pytest.raises(wr.OutOfRangeError, match=r"\bphi = "):
        wr.kalker_linear(a=8e-3, b=4e-3, xi=0.0, eta=0.0, phi=math.inf)


def test_fastsim_batch_releases_the_gil():
    # two threads running long batches must both finish; with the GIL held they still would,
    # so this checks only that concurrent use is safe and deterministic
    xi = np.linspace(-0.01, 0.01, 2000)
    results = [None, None]

    def work(k):
        results[k] = wr.fastsim_batch(xi=xi, eta=0.0, phi=0.3, nx=30, ny=30, **CASE)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    np.testing.assert_array_equal(results[0], results[1])


def test_fastsim_maps():
    m = wr.fastsim_maps(xi=2e-4, eta=-6.25e-4, phi=0.625, nx=30, ny=24, **CASE)
    assert m.px.shape == (24, 30) and m.y.shape == (24,) and m.slip.dtype == np.bool_
    f = wr.fastsim(xi=2e-4, eta=-6.25e-4, phi=0.625, nx=30, ny=24, **CASE)
    assert (m.fx, m.fy, m.mz) == (f.fx, f.fy, f.mz)
    assert np.all(np.hypot(m.px, m.py) <= m.bound * (1 + 1e-12))
    assert not m.slip[12, 0] and m.slip[12, -1]  # leading edge adheres, trailing edge slips


@settings(max_examples=150, deadline=None)
@given(
    xi=st.floats(-0.05, 0.05), eta=st.floats(-0.05, 0.05), phi=st.floats(-20, 20),
    mu=st.floats(0, 0.8), aob=st.floats(0.1, 10), nx=st.integers(1, 30), ny=st.integers(1, 30),
    bound=st.sampled_from(["parabolic", "elliptic"]), flex=st.sampled_from(["three", "single"]),
)
def test_fastsim_bounded_by_friction(xi, eta, phi, mu, aob, nx, ny, bound, flex):
    f = wr.fastsim(a=6e-3, b=6e-3 / aob, xi=xi, eta=eta, phi=phi, normal_force=60e3, mu=mu,
                   nx=nx, ny=ny, bound=bound, flexibility=flex)
    assert f.tangential <= mu * 60e3 * (1 + 1e-12) + 1e-300
    g = wr.fastsim(a=6e-3, b=6e-3 / aob, xi=-xi, eta=-eta, phi=-phi, normal_force=60e3, mu=mu,
                   nx=nx, ny=ny, bound=bound, flexibility=flex)
    assert (g.fx, g.fy, g.mz) == (-f.fx, -f.fy, -f.mz)


def test_creep_curves_example_runs(tmp_path):
    # smoke test of examples/creep_curves.py: it must write a PNG
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).resolve().parents[2] / "examples" / "creep_curves.py"
    spec = importlib.util.spec_from_file_location("creep_curves", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "curves.png"
    mod.main(str(out))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
