//! Contact-point jumps along the geometry curves: where, as the lateral shift y increases, the
//! contact on one wheel moves discontinuously from one region of the profiles to another (tread
//! to flange root). A jump shows as a step in `s_wheel` between neighbouring shifts;
//! [`GeometryCurves::compute`](super::GeometryCurves::compute) checks every such step with the
//! rigid solver, bisecting it to tell a jump from a fast continuous motion and to locate it
//! ([`ContactJump`]).

use crate::error::Result;
use crate::search::rigid::RigidSolver;

/// A contact-point jump on one wheel: the contact moves discontinuously from one region of
/// the profiles to another (e.g. tread to flange root) as y increases through `y`.
///
/// Found by [`GeometryCurves::compute`](super::GeometryCurves::compute) on every interval
/// `[y[i], y[i+1]]` of width h where the wheel contact position changes by more than
/// [`JUMP_THRESHOLD`]: the interval is bisected [`JUMP_BISECTIONS`] times with the rigid
/// solver toward the half holding the larger change, and it is a jump when the last
/// sub-interval (h/4096, 12 nm for h = 0.05 mm) still holds a change of more than half the
/// threshold: a continuous motion would need a slope ds_wheel/dy above 2048 threshold/h there
/// (4096 on a 0.5 mm grid). The values
/// before/after are those at the ends of the sub-interval after [`JUMP_REPORT_STEP`] steps
/// (h/64 wide): S1002 on UIC60 has a near-conformal flange-root transition where the contact
/// sweeps 3.6 mm of profile within 30 nm of y, so the ends of the finest sub-interval can fall
/// inside it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactJump {
    /// Index i of the interval `[y[i], y[i+1]]` holding the jump.
    pub index: usize,
    /// Lateral shift of the jump \[m\], to within (y\[i+1\] - y\[i\]) / 2^(JUMP_BISECTIONS + 1).
    pub y: f64,
    /// Wheel contact position just before the jump (at the lower y) \[m\].
    pub s_wheel_before: f64,
    /// Wheel contact position just after the jump (at the higher y) \[m\].
    pub s_wheel_after: f64,
    /// Contact angle just before the jump \[rad\].
    pub contact_angle_before: f64,
    /// Contact angle just after the jump \[rad\].
    pub contact_angle_after: f64,
}

/// Change of the wheel contact position across a y interval above which the interval is
/// checked for a jump \[m\] (1 mm, as the contact table's default jump threshold).
pub const JUMP_THRESHOLD: f64 = 1e-3;

/// Bisection steps of the jump check (the jump is located to 1/4096 of its interval).
pub const JUMP_BISECTIONS: u32 = 12;

/// Bisection step whose sub-interval ends give the values before and after a jump (1/64 of
/// the interval).
pub const JUMP_REPORT_STEP: u32 = 6;

/// The jump, if any, on wheel `k` in the interval `index` from `y.0` to `y.1` \[m\] at yaw
/// `yaw` \[rad\], where the wheel contact position goes from `s_wheel.0` to `s_wheel.1` \[m\]
/// and the contact angle from `contact_angle.0` to `contact_angle.1` \[rad\] (see
/// [`ContactJump`]). An interval whose change is at most [`JUMP_THRESHOLD`] is not solved.
pub(super) fn locate_jump(
    solver: &mut RigidSolver,
    yaw: f64,
    k: usize,
    index: usize,
    y: (f64, f64),
    s_wheel: (f64, f64),
    contact_angle: (f64, f64),
) -> Result<Option<ContactJump>> {
    let (sa, sb) = s_wheel;
    if (sb - sa).abs() <= JUMP_THRESHOLD {
        return Ok(None);
    }
    let (mut lo, mut hi) = y;
    let (mut s_lo, mut s_hi) = (sa, sb);
    let (mut a_lo, mut a_hi) = contact_angle;
    let mut kept = (s_lo, s_hi, a_lo, a_hi);
    for step in 1..=JUMP_BISECTIONS {
        let m = 0.5 * (lo + hi);
        let p = solver.solve(m, yaw)?.wheels[k].primary;
        if (p.s_wheel - s_lo).abs() >= (s_hi - p.s_wheel).abs() {
            (hi, s_hi, a_hi) = (m, p.s_wheel, p.contact_angle);
        } else {
            (lo, s_lo, a_lo) = (m, p.s_wheel, p.contact_angle);
        }
        if step == JUMP_REPORT_STEP {
            kept = (s_lo, s_hi, a_lo, a_hi);
        }
    }
    let jumped = (s_hi - s_lo).abs() > 0.5 * JUMP_THRESHOLD;
    if !jumped {
        return Ok(None);
    }
    let (s_before, s_after, a_before, a_after) = kept;
    Ok(Some(ContactJump {
        index,
        y: 0.5 * (lo + hi),
        s_wheel_before: s_before,
        s_wheel_after: s_after,
        contact_angle_before: a_before,
        contact_angle_after: a_after,
    }))
}
