//! Geometry curves: the rigid-contact functions engineers read every day (rolling radius
//! difference, contact angles, roll, the contact-point map with its jumps, the second-point
//! gaps) over a list of lateral shifts.
//!
//! [`geometry_curves`] runs the rigid (Eq. 8) solver of [`crate::search::rigid`] at every
//! lateral shift $y_i$ (at a fixed yaw ψ) and collects, per wheel, the contact point and the
//! second-point candidate in a struct of `Vec`s ([`GeometryCurves`]). The rolling radius
//! difference is
//! $\Delta r(y) = r_\text{left}(y) - r_\text{right}(y)$ (positive for a shift to the left on
//! coned wheels: the left wheel then rolls on a larger radius, which steers the wheelset back).
//! A contact-point jump shows as a step in `s_wheel` between neighbouring shifts;
//! [`GeometryCurves::jumps`] lists them, each located by bisection with the solver
//! ([`ContactJump`], module [`jump`](super::jump)).

use std::sync::Arc;

use crate::error::{Result, ensure_param};
use crate::geometry::ContactGeometry;
use crate::search::point::RigidContact;
use crate::search::rigid::{RigidParams, RigidSolver};
use crate::units::Side;

use super::check_shifts;
use super::jump::{ContactJump, locate_jump};

/// Rigid-contact geometry functions of one wheelset on one track over a list of lateral shifts
/// (all `Vec`s of the same length as [`y`](Self::y); per-wheel arrays are `[right, left]`).
///
/// Where a wheel has no second-point candidate, its `*_2` entries are `NaN` (so plots leave a
/// gap) and [`has_second`](Self::has_second) is `false`; `second_gap` is `+inf` there.
#[derive(Clone, Debug, PartialEq)]
pub struct GeometryCurves {
    /// Wheelset yaw ψ the curves were computed at \[rad\].
    pub yaw: f64,
    /// Lateral shifts y \[m\] (+ left), strictly increasing.
    pub y: Vec<f64>,
    /// Wheelset vertical position z \[m\] (+ up, 0 in the centred rest position).
    pub z: Vec<f64>,
    /// Wheelset roll angle φ \[rad\] (+ lifts the left wheel).
    pub roll: Vec<f64>,
    /// Rolling radius difference Δr = r_left - r_right \[m\].
    pub delta_r: Vec<f64>,
    /// Rolling radius at the contact point \[m\], e.g. 0.46.
    pub rolling_radius: [Vec<f64>; 2],
    /// Contact angle δ \[rad\], + leaning toward the track centre.
    pub contact_angle: [Vec<f64>; 2],
    /// Contact position on the wheel: lateral profile coordinate s_w \[m\] (+ field side).
    pub s_wheel: [Vec<f64>; 2],
    /// Contact position on the rail: lateral profile coordinate s_r \[m\] (+ field side).
    pub s_rail: [Vec<f64>; 2],
    /// Track lateral coordinate Y of the contact point \[m\] (+ left).
    pub contact_y: [Vec<f64>; 2],
    /// Track vertical coordinate Z of the contact point \[m\] (+ up, 0 at the top of rail).
    pub contact_z: [Vec<f64>; 2],
    /// Whether the wheel has a second-point candidate (a second local minimum of the
    /// separation within the solver's window, 20 mm by default).
    pub has_second: [Vec<bool>; 2],
    /// Gap at the second-point candidate \[m\]; +inf where there is none.
    pub second_gap: [Vec<f64>; 2],
    /// Wheel lateral coordinate of the second point \[m\]; NaN where there is none.
    pub s_wheel_2: [Vec<f64>; 2],
    /// Rail lateral coordinate of the second point \[m\]; NaN where there is none.
    pub s_rail_2: [Vec<f64>; 2],
    /// Contact angle of the second point \[rad\]; NaN where there is none.
    pub contact_angle_2: [Vec<f64>; 2],
    /// Contact-point jumps found on each wheel, in increasing y (see [`ContactJump`]).
    pub jumps: [Vec<ContactJump>; 2],
}

impl GeometryCurves {
    fn with_capacity(n: usize, yaw: f64) -> Self {
        let v = || Vec::with_capacity(n);
        let pair = || [Vec::with_capacity(n), Vec::with_capacity(n)];
        Self {
            yaw,
            y: v(),
            z: v(),
            roll: v(),
            delta_r: v(),
            rolling_radius: pair(),
            contact_angle: pair(),
            s_wheel: pair(),
            s_rail: pair(),
            contact_y: pair(),
            contact_z: pair(),
            has_second: [Vec::with_capacity(n), Vec::with_capacity(n)],
            second_gap: pair(),
            s_wheel_2: pair(),
            s_rail_2: pair(),
            contact_angle_2: pair(),
            jumps: [Vec::new(), Vec::new()],
        }
    }

    fn push(&mut self, rc: &RigidContact) {
        self.y.push(rc.y);
        self.z.push(rc.z);
        self.roll.push(rc.roll);
        self.delta_r
            .push(rc.wheels[1].primary.rolling_radius - rc.wheels[0].primary.rolling_radius);
        for k in 0..2 {
            let w = &rc.wheels[k];
            let p = &w.primary;
            self.rolling_radius[k].push(p.rolling_radius);
            self.contact_angle[k].push(p.contact_angle);
            self.s_wheel[k].push(p.s_wheel);
            self.s_rail[k].push(p.s_rail);
            self.contact_y[k].push(p.position[1]);
            self.contact_z[k].push(p.position[2]);
            self.has_second[k].push(w.second.is_some());
            self.second_gap[k].push(w.second_gap());
            let (s2, r2, a2) = w.second.map_or((f64::NAN, f64::NAN, f64::NAN), |q| {
                (q.s_wheel, q.s_rail, q.contact_angle)
            });
            self.s_wheel_2[k].push(s2);
            self.s_rail_2[k].push(r2);
            self.contact_angle_2[k].push(a2);
        }
    }

    /// Curves from an existing solver (reused across calls), at the shifts `y` \[m\] (strictly
    /// increasing, finite, |y| < 0.1 m) and yaw `yaw` \[rad\], with the contact-point jumps
    /// located by bisection (see [`ContactJump`]).
    pub fn compute(solver: &mut RigidSolver, y: &[f64], yaw: f64) -> Result<Self> {
        check_shifts(y)?;
        ensure_param(
            yaw.is_finite() && yaw.abs() < 0.2,
            "yaw",
            yaw,
            "a yaw angle in (-0.2, 0.2) rad",
        )?;
        let mut out = Self::with_capacity(y.len(), yaw);
        for &yi in y {
            let rc = solver.solve(yi, yaw)?;
            out.push(&rc);
        }
        for side in Side::BOTH {
            let k = side.index();
            for i in 0..y.len().saturating_sub(1) {
                let s = (out.s_wheel[k][i], out.s_wheel[k][i + 1]);
                let a = (out.contact_angle[k][i], out.contact_angle[k][i + 1]);
                if let Some(jump) = locate_jump(solver, yaw, k, i, (y[i], y[i + 1]), s, a)? {
                    out.jumps[k].push(jump);
                }
            }
        }
        Ok(out)
    }

    /// Number of lateral shifts.
    pub fn len(&self) -> usize {
        self.y.len()
    }

    /// Whether there are no shifts (never true for curves built by [`geometry_curves`]).
    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }
}

/// Geometry curves of `geom` at the shifts `y` \[m\] and yaw `yaw` \[rad\] (allocating
/// convenience call: builds a [`RigidSolver`] with default parameters).
///
/// Errors: `y` empty, not finite, not strictly increasing or outside (-0.1, 0.1) m, or a yaw
/// outside (-0.2, 0.2) rad ([`ParamError`](crate::error::ParamError)); a rigid solve that
/// fails (the error of the first failing shift).
pub fn geometry_curves(geom: &Arc<ContactGeometry>, y: &[f64], yaw: f64) -> Result<GeometryCurves> {
    let mut solver = RigidSolver::new(geom.clone(), &RigidParams::default())?;
    GeometryCurves::compute(&mut solver, y, yaw)
}
