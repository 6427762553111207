"""Python-level timing of the contact element (issue 12): ``WheelsetContact.evaluate`` per call
and ``evaluate_batch`` per row, in each mode, on the 401 recorded states of the flange-climb
run (tread, the jump at 0.1025 s and the flange).

Skipped by the normal test run (pyproject deselects the ``benchmark`` marker). Run it with::

    .venv/bin/python -m pytest -m benchmark -s python/tests/benchmark

or directly: ``.venv/bin/python python/tests/benchmark/test_bench_wheelset_contact.py [REPEATS]``.

It prints the best of REPEATS (default 7) passes over the states, the element reset before
each pass so that every pass sees the same seeds: microseconds per call of ``evaluate`` (the
conversion of the pose and velocity, the evaluation, the ContactForces object), per row of
``evaluate_batch`` (the GIL released, the arrays filled) and their ratio. No timing is
asserted (the machine may be loaded); the batch must equal the calls.
"""

import sys
import time

import numpy as np
import pytest

import wheelrail as wr

pytestmark = pytest.mark.benchmark

MODES = ("online", "offline", "hybrid")


def states():
    cfg = wr.scenarios.flange_climb()
    cfg.record_true_penetration = False
    table = wr.simulation_table(cfg)
    res = wr.simulate(cfg, mode="hybrid", t_end=0.2, table=table)
    poses = np.column_stack([res.x, res.y, res.z, res.roll, res.yaw])
    vel = np.column_stack([res.vx, res.vy, res.vz, res.roll_rate, res.yaw_rate,
                           res.pitch_rate])
    return cfg, table, poses, vel


def measure(repeats=7):
    cfg, table, poses, vel = states()
    n = len(poses)
    out = {}
    for mode in MODES:
        el = wr.WheelsetContact.from_config(cfg, mode=mode, table=table)
        rows = [(p, v) for p, v in zip(poses.tolist(), vel.tolist())]
        best_call = best_batch = float("inf")
        for _ in range(repeats):
            el.reset()
            t0 = time.perf_counter()
            for p, v in rows:
                el.evaluate(p, v)
            best_call = min(best_call, time.perf_counter() - t0)
            el.reset()
            t0 = time.perf_counter()
            batch = el.evaluate_batch(poses, vel)
            best_batch = min(best_batch, time.perf_counter() - t0)
        el.reset()
        last = [el.evaluate(p, v).force for p, v in rows]
        assert np.array_equal(np.array(last), batch["force"])
        out[mode] = (best_call / n * 1e6, best_batch / n * 1e6)
    return n, out


def report(n, out):
    lines = [f"WheelsetContact on {n} flange-climb states (best of the passes)",
             f"{'mode':8} {'evaluate [us/call]':>19} {'batch [us/row]':>15} {'call/batch':>11}"]
    for mode, (call, batch) in out.items():
        lines.append(f"{mode:8} {call:19.2f} {batch:15.2f} {call / batch:11.2f}")
    return "\n".join(lines)


def test_wheelset_contact_timing():
    n, out = measure(repeats=3)
    print("\n" + report(n, out))


if __name__ == "__main__":
    print(report(*measure(int(sys.argv[1]) if len(sys.argv) > 1 else 7)))
