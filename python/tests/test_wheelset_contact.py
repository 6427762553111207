"""wheelrail.WheelsetContact, the contact element for the user's own integrator (issue 12).

- In every mode it gives the forces ``wheelrail.simulate`` recorded, state for state: the
  run uses the same element inside Rust, so this is a consistency check of the binding and
  of the element's state handling (not a validation; the physics is validated in
  docs/validation.md).
- The per-wheel switching rule: with the left wheel alone on its flange, hybrid takes only
  the left wheel on-line.
- Bad input: named errors, and the element unchanged.
- examples/own_integrator.py (numpy wheelset + scipy's solve_ivp) reproduces the flange climb
  of ``wheelrail.simulate``.
"""

from __future__ import annotations

import importlib.util
import math
import os

import numpy as np
import pytest

import wheelrail as wr

HERE = os.path.dirname(os.path.abspath(__file__))
T_END = 0.12  # through the left wheel's jump to its flange at 0.1025 s


@pytest.fixture(scope="module")
def flange_climb():
    cfg = wr.scenarios.flange_climb()
    cfg.record_true_penetration = False
    return cfg, wr.simulation_table(cfg)


def states(res):
    poses = np.column_stack([res.x, res.y, res.z, res.roll, res.yaw])
    vel = np.column_stack([res.vx, res.vy, res.vz, res.roll_rate, res.yaw_rate,
                           res.pitch_rate])
    return poses, vel


@pytest.mark.parametrize("mode", ["online", "offline", "hybrid"])
def test_every_mode_gives_the_forces_simulate_recorded(flange_climb, mode):
    cfg, table = flange_climb
    res = wr.simulate(cfg, mode=mode, t_end=T_END, table=table)
    el = wr.WheelsetContact.from_config(cfg, mode=mode, table=table)
    poses, vel = states(res)
    out = el.evaluate_batch(poses, vel)
    # the run's element saw the integrator's stages between two samples, this one only the
    # samples: the states are the same, the seeds of the on-line Newton searches are not. The
    # on-line and offline modes keep no state that changes a result (bit-identical); the
    # hybrid's previous points are extra seeds of the same Newton solution, equal to its
    # tolerance (achieved: 1.0e-8 N on forces of 1e4-1e5 N; bound ten times that)
    tol = 0.0 if mode != "hybrid" else 1e-7
    dev = max(np.max(np.abs(out["wheel_force"][:, :, 1] - res.lateral_force)),
              np.max(np.abs(out["wheel_force"][:, :, 2] - res.vertical_force)))
    print(f"{mode}: largest force difference {dev:.3e} N")
    np.testing.assert_allclose(out["wheel_force"][:, :, 1], res.lateral_force, rtol=0, atol=tol)
    np.testing.assert_allclose(out["wheel_force"][:, :, 2], res.vertical_force, rtol=0, atol=tol)
    np.testing.assert_array_equal(out["online"], res.online)
    np.testing.assert_array_equal(out["n_contacts"], res.n_contacts)
    np.testing.assert_array_equal(out["clamped"], res.clamped)
    single = res.n_contacts == 1
    np.testing.assert_allclose(out["normal_force"][single], res.normal_force[single],
                               rtol=0, atol=tol)
    # loaded patches in most samples (the wheelset bounces after the flange impact) and the
    # left flange reached
    assert (res.n_contacts.sum(axis=1) >= 1).mean() > 0.5
    assert np.nanmax(res.contact_angle[:, 1]) > math.radians(60)


def test_batch_equals_calls_in_order(flange_climb):
    cfg, table = flange_climb
    res = wr.simulate(cfg, mode="hybrid", t_end=T_END, table=table)
    poses, vel = states(res)
    a = wr.WheelsetContact.from_config(cfg, mode="hybrid", table=table)
    b = wr.WheelsetContact.from_config(cfg, mode="hybrid", table=table)
    out = a.evaluate_batch(poses, vel)
    last_loaded = None
    for i in range(0, len(poses)):
        cf = b.evaluate(poses[i], vel[i])
        assert np.array_equal(cf.force, out["force"][i]), i
        assert np.array_equal(cf.moment, out["moment"][i]), i
        assert list(cf.online) == list(out["online"][i])
        if cf.left:
            last_loaded = cf
    assert a.stats == b.stats
    cf = last_loaded
    # the patches: totals are their sums (a consistency check of the summation)
    assert np.allclose(sum(p.force for p in cf.right + cf.left), cf.force, rtol=1e-12)
    p = (cf.left or cf.right)[0]
    assert p.normal_force > 0 and p.hertz.a > 0 and p.penetration > 0
    xi, eta, spin = p.creepages
    assert all(map(math.isfinite, (xi, eta, spin, p.creep_forces.fx, p.penetration_rate)))
    # DESIGN.md: contact angles are positive up to the flange angle (65-70 deg)
    assert 0.0 <= p.point.contact_angle < math.radians(75.0)


def test_restored_seeds_undo_a_trial_evaluation(flange_climb):
    # An integrator's trial stage (here a pose 1 mm further left, on the flange) between
    # two samples: with seeds() before and restore_seeds() after it, the element goes on
    # exactly as a twin that never saw the trial (bit-identical), counters included.
    cfg, table = flange_climb
    res = wr.simulate(cfg, mode="hybrid", t_end=T_END, table=table)
    poses, vel = states(res)
    el = wr.WheelsetContact.from_config(cfg, mode="hybrid", table=table)
    twin = wr.WheelsetContact.from_config(cfg, mode="hybrid", table=table)
    k = int(np.argmax(res.t >= 0.1))  # just before the jump
    el.evaluate_batch(poses[:k], vel[:k])
    twin.evaluate_batch(poses[:k], vel[:k])
    saved = el.seeds()
    assert saved == twin.seeds()
    trial = poses[k] + np.array([0.0, 1e-3, 0.0, 0.0, 0.0])
    el.evaluate(trial, vel[k])
    changed = el.seeds() != saved
    el.restore_seeds(saved)
    assert el.seeds() == saved and el.stats == twin.stats
    a = el.evaluate_batch(poses[k:], vel[k:])
    b = twin.evaluate_batch(poses[k:], vel[k:])
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    assert changed, "the trial left the seeds as they were: the test shows nothing"
    with pytest.raises(TypeError):
        el.restore_seeds("not seeds")


def test_only_the_flanging_wheel_goes_online_with_the_wheel_rule():
    ws = wr.Wheelset(wr.WheelProfile.builtin("S1002"), 0.46, 1.360)
    tr = wr.Track(wr.RailProfile.builtin("UIC60"), 1.435, 1 / 40)
    table = wr.ContactTable.generate(ws, tr, y=np.linspace(-0.01, 0.01, 41),
                                     yaw=np.array([-0.004, 0.0, 0.004]), progress=False)
    rc = table.lookup(0.008)
    # the table says: left on its flange (> 30 deg), right on its tread (< 5 deg)
    assert abs(rc.left.contact_angle) > math.radians(30)
    assert abs(rc.right.contact_angle) < math.radians(5)
    pose = (0.0, 0.008, rc.z - 20e-6, rc.roll, 0.0)  # pressed by 20 um: both wheels loaded
    vel = (30.0, 0.0, 0.0, 0.0, 0.0, 30.0 / 0.46)
    for switching, expected in [("wheel", [False, True]), ("wheelset", [True, True])]:
        el = wr.WheelsetContact(ws, tr, "hybrid", table, switching=switching)
        cf = el.evaluate(pose, vel)
        assert list(cf.online) == expected, switching
        assert cf.left and cf.right
        assert el.stats["online_per_wheel"] == [int(expected[0]), 1]


def test_bad_input_is_named_and_leaves_the_element_unchanged(flange_climb):
    cfg, table = flange_climb
    el = wr.WheelsetContact.from_config(cfg, mode="hybrid", table=table)
    res = wr.simulate(cfg, mode="hybrid", t_end=0.01, table=table)
    poses, vel = states(res)
    el.evaluate_batch(poses, vel)
    before = el.stats
    good_p, good_v = poses[-1], vel[-1]
    for i, name in enumerate(["x", "y", "z", "roll", "yaw"]):
        p = good_p.copy()
        p[i] = math.nan
        with pytest.raises(wr.OutOfRangeError, match=f"^{name} = NaN"):
            el.evaluate(p, good_v)
    for i, name in enumerate(["vx", "vy", "vz", "roll_rate", "yaw_rate", "pitch_rate"]):
        v = good_v.copy()
        v[i] = math.inf
        with pytest.raises(wr.OutOfRangeError, match=f"^{name} = inf"):
            el.evaluate(good_p, v)
    with pytest.raises(wr.OutOfRangeError, match="pose must have 5 entries"):
        el.evaluate(good_p[:4], good_v)
    with pytest.raises(wr.OutOfRangeError, match="velocity must be a sequence"):
        el.evaluate(good_p, "fast")
    with pytest.raises(wr.OutOfRangeError, match=r"shape \(n, 5\)"):
        el.evaluate_batch(poses[:, :4], vel)
    with pytest.raises(wr.OutOfRangeError, match="same number of rows"):
        el.evaluate_batch(poses, vel[:-1])
    assert el.stats == before
    # a batch stops at its bad row; the rows before it count
    bad = poses[:5].copy()
    bad[3, 1] = 0.5  # y = 0.5 m
    with pytest.raises(wr.OutOfRangeError, match="^row 3: y = 0.5"):
        el.evaluate_batch(bad, vel[:5])
    assert el.stats["contact_evaluations"] == before["contact_evaluations"] + 3
    # construction
    with pytest.raises(wr.TableError, match="hybrid mode needs a contact table"):
        wr.WheelsetContact.from_config(cfg, mode="hybrid")
    with pytest.raises(wr.OutOfRangeError, match="unknown contact mode"):
        wr.WheelsetContact.from_config(cfg, mode="fast", table=table)
    ws = wr.Wheelset(wr.WheelProfile.builtin("S1002"))
    tr = wr.Track(wr.RailProfile.builtin("UIC60"))
    with pytest.raises(wr.TableError, match="other profiles"):
        wr.WheelsetContact(ws, tr, "offline", table)  # the flange-climb table
    with pytest.raises(wr.OutOfRangeError, match="switching"):
        wr.WheelsetContact(ws, tr, "online", switching="axle")
    with pytest.raises(wr.OutOfRangeError, match="friction"):
        wr.WheelsetContact(ws, tr, "online", friction=-1.0)


def test_own_integrator_example_reproduces_simulate():
    spec = importlib.util.spec_from_file_location(
        "own_integrator", os.path.join(HERE, "..", "..", "examples", "own_integrator.py"))
    ex = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ex)
    r = ex.run(mode="hybrid", t_end=T_END, rtol=1e-8)
    # achieved over 0.2 s (examples/own_integrator.py): |dy| 2.1e-7 m, |dz| 3.8e-7 m with
    # solve_ivp's RK45 at rtol 1e-8 against RK4 at 0.1 ms; bounds five times that
    assert r["max |dy| [m]"] < 1e-6
    assert r["max |dz| [m]"] < 2e-6
    assert r["left jump own [s]"] == r["left jump simulate [s]"]
