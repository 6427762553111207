"""wr.Alignment (issue 13, step 1): the track's plan geometry and cant along s.

References outside the code under test: the clothoid's position is the Fresnel integrals
(``scipy.special.fresnel``); an arc keeps its distance R from its centre; the balanced cant is
atan(V^2 / (g R)) by hand.
"""

import math

import numpy as np
import pytest
from scipy.special import fresnel

import wheelrail as wr


def test_a_clothoid_is_the_fresnel_integrals():
    # curvature u / (R L) from a straight: x + i y = a sqrt(pi) (C(t) + i S(t)) with
    # a = sqrt(R L), t = u / (a sqrt(pi)) (scipy's C, S use sin(pi t^2 / 2))
    r, l, entry = 400.0, 120.0, 30.0
    al = wr.Alignment.curve(r, cant_angle=0.08, transition=l, entry=entry, direction="left")
    u = np.linspace(0.0, l, 25)
    p = al.at(entry + u)
    a = math.sqrt(r * l)
    s_f, c_f = fresnel(u / (a * math.sqrt(math.pi)))
    # achieved ~1e-13 m; bound 1e-9 m
    np.testing.assert_allclose(p["x"], entry + a * math.sqrt(math.pi) * c_f, rtol=0, atol=1e-9)
    np.testing.assert_allclose(p["y"], a * math.sqrt(math.pi) * s_f, rtol=0, atol=1e-9)
    np.testing.assert_allclose(p["heading"], u**2 / (2 * r * l), rtol=0, atol=1e-14)
    np.testing.assert_allclose(p["cant_angle"], 0.08 * u / l, rtol=0, atol=1e-15)
    np.testing.assert_allclose(p["curvature"], u / (r * l), rtol=0, atol=1e-15)


def test_a_right_arc_keeps_its_radius_and_mirrors_the_left():
    r = 250.0
    kw = dict(cant_angle=0.1, transition=60.0, entry=20.0, arc=300.0)
    left = wr.Alignment.curve(r, direction="left", **kw)
    right = wr.Alignment.curve(r, direction="right", **kw)
    s = np.linspace(0.0, 700.0, 71)
    pl, pr = left.at(s), right.at(s)
    np.testing.assert_array_equal(pl["x"], pr["x"])
    np.testing.assert_array_equal(pl["y"], -pr["y"])
    np.testing.assert_array_equal(pl["cant_angle"], -pr["cant_angle"])
    # on the arc, the centre is R to the side of the heading
    s0 = 20.0 + 60.0
    p0 = right.at(s0)
    cx = p0["x"][0] + r * math.sin(p0["heading"][0])
    cy = p0["y"][0] - r * math.cos(p0["heading"][0])
    arc = right.at(np.linspace(s0, s0 + 300.0, 31))
    np.testing.assert_allclose(np.hypot(arc["x"] - cx, arc["y"] - cy), r, rtol=0, atol=1e-9)
    assert np.all(arc["curvature"] == -1.0 / r) and np.all(arc["cant_angle"] == -0.1)


def test_balanced_cant_and_segments_round_trip():
    # 30 m/s on 600 m: atan(900 / 5886) = 0.151730 rad (hand series)
    assert wr.Alignment.balanced_cant(30.0, 600.0) == pytest.approx(0.151730, abs=1e-6)
    al = wr.Alignment.curve(300.0, 0.05, 40.0, 10.0, 100.0, "right")
    again = wr.Alignment.from_segments(al.segments)
    s = np.linspace(0.0, 400.0, 41)
    for k, v in al.at(s).items():
        np.testing.assert_array_equal(again.at(s)[k], v, err_msg=k)
    assert al.segment_starts == [0.0, 10.0, 50.0, 150.0, 190.0]
    assert math.isinf(al.length) and math.isinf(wr.Alignment.straight().length)


@pytest.mark.parametrize("call, name", [
    (lambda: wr.Alignment.curve(0.0), "radius"),
    (lambda: wr.Alignment.curve(5.0), "radius"),
    (lambda: wr.Alignment.curve(300.0, cant_angle=0.25, transition=50.0), "cant_angle"),
    (lambda: wr.Alignment.curve(300.0, cant_angle=0.1, entry=10.0), "do not join"),
    (lambda: wr.Alignment.curve(300.0, direction="up"), "curve direction"),
    (lambda: wr.Alignment.from_segments([]), "segments"),
    (lambda: wr.Alignment.from_segments([{"kind": "bend", "length": 1.0}]), "bend"),
    (lambda: wr.Alignment.from_segments([{"kind": "straight", "lenght": 1.0}]), "lenght"),
    (lambda: wr.Alignment.from_segments([{"kind": "arc", "length": 10.0}]), "radius"),
    (lambda: wr.Alignment.from_segments([{"kind": "transition", "length": 5.0},
                                         {"kind": "transition", "length": 5.0}]), "transition"),
    (lambda: wr.Alignment.curve(300.0, arc=100.0).at(-1.0), "outside"),
    (lambda: wr.Alignment.straight().at(np.array([0.0, np.nan])), "outside"),
    (lambda: wr.Alignment.balanced_cant(-1.0, 300.0), "speed"),
])
def test_bad_input_is_named(call, name):
    with pytest.raises(wr.OutOfRangeError, match=name):
        call()
