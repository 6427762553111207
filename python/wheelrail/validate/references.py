"""References (quoted from their sources; module-level so a test can perturb one and watch the
case fail).

The package re-exports these very objects, so ``monkeypatch.setitem(v.REF_HERTZ, ...)`` on
``wheelrail.validate`` changes what the cases read.
"""

from __future__ import annotations

import math
from typing import Any, Dict

import wheelrail as wr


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
