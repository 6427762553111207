//! An analytic stand-in for the rigid-contact solver, for tests, benchmarks and examples.
//!
//! **Not physics.** Every field is a smooth closed-form function of `(y, ψ)` on each of two
//! branches, tread and flange, with a deliberate branch switch, so that table generation,
//! interpolation, jump marking and files can be checked against exact values.
//!
//! For the wheel on side σ (-1 right, +1 left) let $u = σ y$ (its shift toward its flange).
//! The contact is on the tread for $u < u_j(ψ)$ and on the flange for $u \ge u_j(ψ)$, with
//! $u_j(ψ) = $ `jump_y` $+$ `jump_yaw_slope` $σ ψ$. Wheel profile coordinates:
//! - tread $s_T = -0.8 u + 20 u^2 + 0.3 u ψ + 0.05 ψ^2 + 5\cdot10^{-4} σ$,
//! - flange $s_F = -0.032 - 0.1 u + 0.2 σ ψ$.
//!
//! Within `second_band` of the switch, $|u - u_j| \le$ `second_band`, the other branch is the
//! second-point candidate with gap $0.4 |u - u_j|$. The other point fields follow from the
//! branch and `s` ([`SyntheticModel::point`]), and
//! $z = 0.05 y^2 + 0.01 y ψ + 0.2 \sum_k \max(0, u_k - u_{j,k})^2$,
//! $φ = 0.03 y + 0.5 y ψ + 1.5 \sum_k σ_k \max(0, u_k - u_{j,k})^2$.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::search::point::{ContactPoint, RigidContact, RigidWheelContact};
use crate::units::Side;

use super::{ContactTable, GenerateParams, TableMeta};

/// Parameters of the synthetic contact model (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SyntheticModel {
    /// Shift toward the flange at which a wheel's contact jumps to the flange, at zero yaw
    /// \[m\] (default `0.006`).
    pub jump_y: f64,
    /// Change of the jump shift with σψ [m/rad] (default `0.05`).
    pub jump_yaw_slope: f64,
    /// Half-width of the band around the jump where the second point exists \[m\] (default
    /// `0.003`).
    pub second_band: f64,
}

impl Default for SyntheticModel {
    fn default() -> Self {
        Self {
            jump_y: 0.006,
            jump_yaw_slope: 0.05,
            second_band: 0.003,
        }
    }
}

/// Contact branch of the synthetic model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// Tread contact.
    Tread,
    /// Flange contact.
    Flange,
}

impl SyntheticModel {
    /// Jump shift $u_j(ψ)$ of the wheel on `side` \[m\].
    pub fn jump_u(&self, side: Side, yaw: f64) -> f64 {
        self.jump_y + self.jump_yaw_slope * side.sign() * yaw
    }

    /// The lateral shift `y` at which the wheel on `side` jumps, at `yaw` \[m\].
    pub fn jump_y_at(&self, side: Side, yaw: f64) -> f64 {
        side.sign() * self.jump_u(side, yaw)
    }

    /// Branch of the primary contact of the wheel on `side`.
    pub fn branch(&self, side: Side, y: f64, yaw: f64) -> Branch {
        if side.sign() * y < self.jump_u(side, yaw) {
            Branch::Tread
        } else {
            Branch::Flange
        }
    }

    /// Wheel profile coordinate of `branch` on `side` at `(y, yaw)` \[m\].
    pub fn s_wheel(&self, branch: Branch, side: Side, y: f64, yaw: f64) -> f64 {
        let (sg, u) = (side.sign(), side.sign() * y);
        match branch {
            Branch::Tread => -0.8 * u + 20.0 * u * u + 0.3 * u * yaw + 0.05 * yaw * yaw + 5e-4 * sg,
            Branch::Flange => -0.032 - 0.1 * u + 0.2 * sg * yaw,
        }
    }

    /// The full contact point of `branch` on `side` at `(y, yaw)` with penetration `pen`.
    pub fn point(&self, branch: Branch, side: Side, y: f64, yaw: f64, pen: f64) -> ContactPoint {
        let sg = side.sign();
        let u = sg * y;
        let s = self.s_wheel(branch, side, y, yaw);
        let s_rail = 0.9 * s + 0.2 * u;
        let x_rail = -sg * (0.75 + s_rail) * yaw;
        let (delta, curv_w, curv_r) = match branch {
            Branch::Tread => (
                0.025 - 1.5 * s + 0.1 * yaw * yaw,
                2.0 + 50.0 * s,
                3.33 - 20.0 * s_rail,
            ),
            Branch::Flange => (
                1.15 + 3.0 * (s + 0.032) + 0.2 * sg * yaw,
                -40.0 + 500.0 * (s + 0.032),
                50.0 + 100.0 * (s_rail + 0.03),
            ),
        };
        let n = [0.05 * yaw, -sg * delta.sin(), delta.cos()];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        ContactPoint {
            side,
            s_wheel: s,
            angle_wheel: 0.01 * sg * yaw + 0.1 * s * yaw,
            s_rail,
            x_rail,
            position: [x_rail, sg * (0.7175 + s_rail), -s_rail * s_rail / 0.6],
            normal: [n[0] / len, n[1] / len, n[2] / len],
            rolling_radius: 0.46 - 0.05 * s + 2.0 * s * s,
            contact_angle: delta,
            curvature_wheel: curv_w,
            curvature_rail: curv_r,
            penetration: pen,
        }
    }

    /// Wheelset vertical position $z(y, ψ)$ \[m\].
    pub fn z(&self, y: f64, yaw: f64) -> f64 {
        let flange: f64 = Side::BOTH
            .iter()
            .map(|&k| (k.sign() * y - self.jump_u(k, yaw)).max(0.0).powi(2))
            .sum();
        0.05 * y * y + 0.01 * y * yaw + 0.2 * flange
    }

    /// Wheelset roll $φ(y, ψ)$ \[rad\].
    pub fn roll(&self, y: f64, yaw: f64) -> f64 {
        let flange: f64 = Side::BOTH
            .iter()
            .map(|&k| k.sign() * (k.sign() * y - self.jump_u(k, yaw)).max(0.0).powi(2))
            .sum();
        0.03 * y + 0.5 * y * yaw + 1.5 * flange
    }

    /// The rigid contact of the model at `(y, yaw)`.
    pub fn contact(&self, y: f64, yaw: f64) -> RigidContact {
        let wheels = Side::BOTH.map(|side| {
            let d = side.sign() * y - self.jump_u(side, yaw);
            let primary = self.branch(side, y, yaw);
            let other = match primary {
                Branch::Tread => Branch::Flange,
                Branch::Flange => Branch::Tread,
            };
            RigidWheelContact {
                primary: self.point(primary, side, y, yaw, 0.0),
                second: (d.abs() <= self.second_band)
                    .then(|| self.point(other, side, y, yaw, -0.4 * d.abs())),
            }
        });
        RigidContact {
            y,
            yaw,
            z: self.z(y, yaw),
            roll: self.roll(y, yaw),
            wheels,
        }
    }

    /// Metadata naming this model (its parameters as JSON).
    pub fn meta(&self) -> TableMeta {
        let json = serde_json::json!({ "model": "synthetic", "params": self }).to_string();
        TableMeta::new(
            json,
            "synthetic analytic contact model (test support, not physics)",
        )
    }

    /// A table of this model over `y` x `yaw`, built with [`ContactTable::generate`].
    pub fn table(&self, y: &[f64], yaw: &[f64], params: &GenerateParams) -> Result<ContactTable> {
        ContactTable::generate(y, yaw, self.meta(), params, |y, yaw| {
            Ok(self.contact(y, yaw))
        })
    }
}
