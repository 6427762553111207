//! Creep-force models behind one interface.
//!
//! A [`CreepSolver`] owns the scratch of its [`CreepModel`] and turns a [`CreepInput`]
//! (patch size, creepages, load, friction, material) into [`CreepForces`] on the wheel with
//! **no heap allocation after construction**. New models (FASTSIM2, Polach, ...) are added as
//! enum variants with their own match arm in [`CreepSolver::creep_forces`]; callers that hold
//! a `CreepSolver` do not change.
//!
//! Conventions ([`crate::units`]): creepages are (v_wheel − v_rail)/V in the contact frame
//! (x rolling direction, y lateral, z the contact normal into the wheel), forces and the spin
//! moment act on the wheel and oppose the creepages.

use serde::{Deserialize, Serialize};

pub mod batch;
pub mod fastsim;
pub mod types;

use crate::error::Result;
use crate::mechanics::kalker::kalker_coefficients;
use fastsim::{FastsimParams, FastsimWorkspace, fastsim_into};
pub use types::{CreepForces, CreepInput};

/// Kalker's linear theory (see [`crate::mechanics::kalker`]): exact for vanishing creepage, unbounded
/// (no friction limit) otherwise; `friction` and `normal_force` are not used.
///
/// ```
/// use wheelrail_core::{CreepInput, kalker_linear};
/// let inp = CreepInput { a: 8e-3, b: 4e-3, xi: 1e-4, eta: 0.0, spin: 0.0, normal_force: 82e3,
///                        friction: 0.3, shear_modulus: 82e9, poisson: 0.28 };
/// let f = kalker_linear(&inp).unwrap();
/// // Fx = -G a b C11 xi with C11 = 5.204 (a/b = 2, nu = 0.28)
/// assert!((f.fx / (-82e9 * 8e-3 * 4e-3 * 5.204 * 1e-4) - 1.0).abs() < 2e-3);
/// ```
pub fn kalker_linear(input: &CreepInput) -> Result<CreepForces> {
    input.validate()?;
    let c = kalker_coefficients(input.a / input.b, input.poisson)?;
    let ab = input.a * input.b;
    let sq = ab.sqrt();
    let g = input.shear_modulus;
    Ok(CreepForces {
        fx: -g * ab * c.c11 * input.xi,
        fy: -g * ab * (c.c22 * input.eta + sq * c.c23 * input.spin),
        mz: -g * ab * sq * (-c.c23 * input.eta + sq * c.c33 * input.spin),
    })
}

/// Which creep-force model a [`CreepSolver`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case")]
#[non_exhaustive]
pub enum CreepModel {
    /// Kalker's linear theory, [`kalker_linear`] (no saturation: small creepages only).
    KalkerLinear,
    /// Kalker's FASTSIM, [`crate::mechanics::creep::fastsim`](mod@crate::mechanics::creep::fastsim).
    Fastsim(FastsimParams),
}

impl Default for CreepModel {
    /// FASTSIM with [`FastsimParams::default`].
    fn default() -> Self {
        CreepModel::Fastsim(FastsimParams::default())
    }
}

/// A creep-force model with its preallocated scratch.
///
/// ```
/// use wheelrail_core::{CreepInput, CreepModel, CreepSolver, FastsimParams};
/// let mut solver = CreepSolver::new(CreepModel::Fastsim(FastsimParams::default())).unwrap();
/// let inp = CreepInput { a: 8e-3, b: 4e-3, xi: 0.1, eta: 0.0, spin: 0.0, normal_force: 82e3,
///                        friction: 0.3, shear_modulus: 82e9, poisson: 0.28 };
/// let f = solver.creep_forces(&inp).unwrap();
/// assert!((f.fx / (-0.3 * 82e3) - 1.0).abs() < 5e-3);   // full slip: |Fx| -> mu N
/// ```
#[derive(Clone, Debug)]
pub struct CreepSolver {
    model: CreepModel,
    fastsim: FastsimWorkspace,
}

impl CreepSolver {
    /// Builds the solver and allocates the scratch the model needs (errors on bad params).
    pub fn new(model: CreepModel) -> Result<Self> {
        let fastsim = match &model {
            CreepModel::Fastsim(p) => {
                p.validate()?;
                FastsimWorkspace::new(p.nx, p.ny)?
            }
            CreepModel::KalkerLinear => FastsimWorkspace::default(),
        };
        Ok(CreepSolver { model, fastsim })
    }

    /// The model this solver runs.
    pub fn model(&self) -> &CreepModel {
        &self.model
    }

    /// Creep forces on the wheel for one patch. **No heap allocation** (the FASTSIM workspace
    /// was sized in [`CreepSolver::new`]).
    pub fn creep_forces(&mut self, input: &CreepInput) -> Result<CreepForces> {
        match &self.model {
            CreepModel::KalkerLinear => kalker_linear(input),
            CreepModel::Fastsim(p) => fastsim_into(input, p, &mut self.fastsim),
        }
    }
}
