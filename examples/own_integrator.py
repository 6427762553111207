"""The contact element in your own integrator: the paper's flange climb with scipy.

A railway engineer usually has a vehicle model already; what wheelrail adds is the contact
element. Here the suspended wheelset of ``wheelrail.scenarios.flange_climb()`` is written in
plain numpy (Newton-Euler with the gyroscopic terms of the spinning axle, primary springs,
gravity and the vertical load, as in the sim crate's ``model.rs``) and integrated by
``scipy.integrate.solve_ivp``; ``wheelrail.WheelsetContact`` gives the wheel/rail forces at
every right-hand-side call. The result is compared with ``wheelrail.simulate`` on the same
configuration (fixed-step RK4, dt = 0.1 ms), which uses the same element inside Rust.

Prints the agreement (largest differences of y, z, roll and yaw over the run, peak z and its
time, the time of the left wheel's jump to its flange) and both wall times.

Usage: ``python examples/own_integrator.py [--mode hybrid] [--t-end 0.2] [--rtol 1e-8]``
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

import wheelrail as wr

# state: positions then rates, in the order of wheelrail_sim::model::idx
X, Y, Z, YAW, ROLL, PITCH, VX, VY, VZ, YAW_RATE, ROLL_RATE, PITCH_RATE = range(12)


def rotation(yaw: float, roll: float) -> np.ndarray:
    """Wheelset intermediate frame in the track frame: yaw about Z, then roll about X."""
    sy, cy = math.sin(yaw), math.cos(yaw)
    sr, cr = math.sin(roll), math.cos(roll)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ rx


class Wheelset:
    """The suspended wheelset of a ``SimConfig`` as an ODE right-hand side."""

    def __init__(self, cfg: wr.SimConfig, contact: wr.WheelsetContact):
        self.cfg = cfg
        self.contact = contact
        self.inertia = np.array([cfg.ixx, cfg.iyy, cfg.izz])
        self.calls = 0

    def rates(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Angular velocity of the wheelset and of its intermediate frame (local axes)."""
        s, c = math.sin(q[ROLL]), math.cos(q[ROLL])
        frame = np.array([q[ROLL_RATE], q[YAW_RATE] * s, q[YAW_RATE] * c])
        body = frame + np.array([0.0, q[PITCH_RATE], 0.0])
        return body, frame

    def loads(self, t: float, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Total force and moment about the centre (track frame) and the rotation."""
        cfg = self.cfg
        rot = rotation(q[YAW], q[ROLL])
        force = np.array([0.0, 0.0, -(cfg.mass * cfg.gravity + cfg.vertical_load)])
        moment = np.zeros(3)
        # primary springs and dampers between (0, +-b, 0) of the wheelset and a frame moving
        # at the speed V at the rest height
        omega = rot @ self.rates(q)[1]
        v_centre = q[VX:VZ + 1]
        for sign in (-1.0, 1.0):
            arm = rot @ np.array([0.0, sign * cfg.half_spacing, 0.0])
            v = v_centre + np.cross(omega, arm)
            d = np.array([q[X] + arm[0] - cfg.speed * t, q[Y] + arm[1] - sign * cfg.half_spacing,
                          q[Z] + arm[2]])
            f = np.array([-cfg.kx * d[0] - cfg.cx * (v[0] - cfg.speed),
                          -cfg.ky * d[1] - cfg.cy * v[1],
                          -cfg.kz * d[2] - cfg.cz * v[2]])
            force += f
            moment += np.cross(arm, f)
        # the wheel/rail contact: pose (x, y, z, roll, yaw), velocity (vx, vy, vz, roll_rate,
        # yaw_rate, pitch_rate)
        cf = self.contact.evaluate(
            (q[X], q[Y], q[Z], q[ROLL], q[YAW]),
            (q[VX], q[VY], q[VZ], q[ROLL_RATE], q[YAW_RATE], q[PITCH_RATE]))
        self.calls += 1
        return force + cf.force, moment + cf.moment, rot

    def __call__(self, t: float, q: np.ndarray) -> np.ndarray:
        force, moment, rot = self.loads(t, q)
        cfg = self.cfg
        w, om = self.rates(q)
        # Euler's law in the moving intermediate frame: I dw/dt + Om x (I w) = M
        rhs = rot.T @ moment - np.cross(om, self.inertia * w)
        s, c = math.sin(q[ROLL]), math.cos(q[ROLL])
        roll_acc = rhs[0] / cfg.ixx
        yaw_acc = (rhs[2] / cfg.izz + q[YAW_RATE] * q[ROLL_RATE] * s) / c
        pitch_acc = rhs[1] / cfg.iyy - yaw_acc * s - q[YAW_RATE] * q[ROLL_RATE] * c
        dq = np.empty(12)
        dq[:6] = q[6:]
        dq[VX:VZ + 1] = force / cfg.mass
        dq[YAW_RATE], dq[ROLL_RATE], dq[PITCH_RATE] = yaw_acc, roll_acc, pitch_acc
        return dq


def left_jump(t: np.ndarray, angle: np.ndarray) -> float:
    """First time the left contact angle exceeds 30 deg (the tread-to-flange jump) [s]."""
    i = np.flatnonzero(np.nan_to_num(angle, nan=0.0) > math.radians(30.0))
    return float(t[i[0]]) if i.size else math.nan


def run(mode: str = "hybrid", t_end: float = 0.2, rtol: float = 1e-8) -> dict:
    """Both runs and their agreement."""
    cfg = wr.scenarios.flange_climb()
    cfg.record_true_penetration = False  # a diagnostic search the own run does not do
    table = wr.simulation_table(cfg) if mode != "online" else None
    start = time.perf_counter()
    ref = wr.simulate(cfg, mode=mode, t_end=t_end, table=table)
    wall_ref = time.perf_counter() - start

    # the same initial state as the reference run (its static equilibrium and free rolling)
    q0 = np.zeros(12)
    for i, name in [(X, "x"), (Y, "y"), (Z, "z"), (YAW, "yaw"), (ROLL, "roll"), (VX, "vx"),
                    (VY, "vy"), (VZ, "vz"), (YAW_RATE, "yaw_rate"), (ROLL_RATE, "roll_rate"),
                    (PITCH_RATE, "pitch_rate")]:
        q0[i] = getattr(ref, name)[0]
    contact = wr.WheelsetContact.from_config(cfg, mode=mode, table=table)
    model = Wheelset(cfg, contact)
    start = time.perf_counter()
    sol = solve_ivp(model, (0.0, ref.t[-1]), q0, method="RK45", t_eval=ref.t, rtol=rtol,
                    atol=1e-10, max_step=1e-3)
    wall_own = time.perf_counter() - start
    if not sol.success:
        raise RuntimeError(sol.message)
    q = sol.y.T
    # the left contact angle of the own run at the samples (a fresh element: seeds from
    # sample to sample)
    probe = wr.WheelsetContact.from_config(cfg, mode=mode, table=table)
    angle = np.full(len(q), math.nan)
    for k, row in enumerate(q):
        cf = probe.evaluate(row[[X, Y, Z, ROLL, YAW]],
                            row[[VX, VY, VZ, ROLL_RATE, YAW_RATE, PITCH_RATE]])
        if cf.left:
            angle[k] = max(cf.left, key=lambda p: p.normal_force).point.contact_angle
    i_ref, i_own = int(np.nanargmax(ref.z)), int(np.nanargmax(q[:, Z]))
    return {
        "mode": mode,
        "samples": len(ref.t),
        "max |dy| [m]": float(np.max(np.abs(q[:, Y] - ref.y))),
        "max |dz| [m]": float(np.max(np.abs(q[:, Z] - ref.z))),
        "max |droll| [rad]": float(np.max(np.abs(q[:, ROLL] - ref.roll))),
        "max |dyaw| [rad]": float(np.max(np.abs(q[:, YAW] - ref.yaw))),
        "peak z simulate [m]": float(ref.z[i_ref]),
        "peak z own [m]": float(q[i_own, Z]),
        "t(peak z) simulate [s]": float(ref.t[i_ref]),
        "t(peak z) own [s]": float(ref.t[i_own]),
        "left jump simulate [s]": left_jump(ref.t, ref.contact_angle[:, 1]),
        "left jump own [s]": left_jump(ref.t, angle),
        "rhs calls": model.calls,
        "wall simulate [s]": wall_ref,
        "wall own (solve_ivp) [s]": wall_own,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mode", default="hybrid", choices=["online", "offline", "hybrid"])
    ap.add_argument("--t-end", type=float, default=0.2)
    ap.add_argument("--rtol", type=float, default=1e-8)
    a = ap.parse_args()
    r = run(a.mode, a.t_end, a.rtol)
    for k, v in r.items():
        print(f"{k:28s} {v:.6g}" if isinstance(v, float) else f"{k:28s} {v}")
    print(f"{'wall ratio own / simulate':28s} "
          f"{r['wall own (solve_ivp) [s]'] / r['wall simulate [s]']:.3g}")


if __name__ == "__main__":
    main()
