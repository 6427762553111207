//! Cross-sections for plots and checks: a wheel profile through the axle at a pose and a
//! placed rail, as (Y, Z) point lists in the track frame.

use crate::error::{ParamError, ensure_param};
use crate::units::Side;

use super::{ContactGeometry, WheelsetPose};

/// Largest number of points of one sampled cross-section.
pub const MAX_SECTION_POINTS: usize = 1_000_000;

/// A cross-section: track Y and Z of its points \[m\].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Section {
    /// Track Y \[m\].
    pub y: Vec<f64>,
    /// Track Z \[m\].
    pub z: Vec<f64>,
}

/// `n` values evenly from `lo` to `hi` (both included).
fn even(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
}

fn check_count(n: usize) -> Result<(), ParamError> {
    ensure_param(
        (2..=MAX_SECTION_POINTS).contains(&n),
        "n",
        n as f64,
        "a number of section points in [2, 1e6]",
    )
}

impl ContactGeometry {
    /// The wheel profile of `side` at the wheelset `pose`, through the axle (circumferential
    /// angle 0: the lowest point of each wheel circle at zero roll) at the lateral profile
    /// coordinates `s` \[m\] (clamped into the profile's range).
    ///
    /// Errors: the pose outside [`WheelsetPose::validate`]'s limits.
    pub fn wheel_section_at(
        &self,
        side: Side,
        pose: &WheelsetPose,
        s: impl IntoIterator<Item = f64>,
    ) -> Result<Section, ParamError> {
        let frame = self.checked_frame(pose)?;
        let mut out = Section::default();
        let mut hint = 0;
        for si in s {
            let p = self.wheel_point(side, &frame, si, 0.0, &mut hint).position;
            out.y.push(p.y);
            out.z.push(p.z);
        }
        Ok(out)
    }

    /// [`wheel_section_at`](Self::wheel_section_at) at `n` coordinates evenly over the whole
    /// profile; `n` in [2, [`MAX_SECTION_POINTS`]].
    pub fn wheel_section(
        &self,
        side: Side,
        pose: &WheelsetPose,
        n: usize,
    ) -> Result<Section, ParamError> {
        check_count(n)?;
        let (lo, hi) = self.wheel(side).curve.range();
        self.wheel_section_at(side, pose, even(lo, hi, n))
    }

    /// The rail of `side` (canted and placed, with its offsets) at track position `x` \[m\], at
    /// the lateral profile coordinates `s` \[m\] (clamped into the profile's range).
    ///
    /// Errors: `x` not finite.
    pub fn rail_section_at(
        &self,
        side: Side,
        x: f64,
        s: impl IntoIterator<Item = f64>,
    ) -> Result<Section, ParamError> {
        ensure_param(x.is_finite(), "x", x, "a finite track position [m]")?;
        let mut out = Section::default();
        let mut hint = 0;
        for si in s {
            let (y, z) = self.rail_yz(side, x, si, &mut hint);
            out.y.push(y);
            out.z.push(z);
        }
        Ok(out)
    }

    /// [`rail_section_at`](Self::rail_section_at) at `n` coordinates evenly over the whole
    /// profile; `n` in [2, [`MAX_SECTION_POINTS`]].
    pub fn rail_section(&self, side: Side, x: f64, n: usize) -> Result<Section, ParamError> {
        check_count(n)?;
        let (lo, hi) = self.rail(side).curve.range();
        self.rail_section_at(side, x, even(lo, hi, n))
    }
}
