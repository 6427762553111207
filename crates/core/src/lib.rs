//! # wheelrail-core
//!
//! Wheel/rail contact for railway vehicle dynamics, after the on-line/off-line hybrid contact
//! algorithm of Sugiyama & Suda (2009): cubic-spline wheel and rail [profiles](profile),
//! wheelset and track [geometry] (paper Sec. 2), and the contact mechanics kernels.
//!
//! Units and sign conventions are fixed once, in [`units`]: SI everywhere, forces acting on
//! the wheel.
//!
//! ## When not to use it
//! The contact model is Hertzian (elliptic patches from the local curvatures) with FASTSIM
//! creep forces: fast and standard in vehicle dynamics, but approximate for conformal or
//! non-Hertzian contact (worn profiles, gauge-corner contact on worn rails). Use CONTACT
//! (Vollebregt) when the stresses inside the patch matter.

pub mod analysis;
pub mod cancel;
pub mod contact;
pub mod creep;
pub mod error;
pub mod fastsim;
pub mod geometry;
pub mod hertz;
pub mod kalker;
pub mod normal_force;
pub mod profile;
pub mod rigid;
pub mod search;
pub mod table;
pub mod units;

pub use analysis::{
    ConicityParams, EquivalentConicity, GeometryCurves, equivalent_conicities, equivalent_conicity,
    equivalent_conicity_from_delta_r, geometry_curves,
};
pub use cancel::CancelFlag;
pub use contact::{ContactPoint, RigidContact, RigidWheelContact};
pub use creep::{CreepForces, CreepInput, CreepModel, CreepSolver, kalker_linear};
pub use error::{
    ContactError, Error, FileFormatError, ParamError, ProfileError, Result, TableError,
};
pub use fastsim::{
    Discretisation, FastsimMaps, FastsimParams, FastsimWorkspace, Flexibility, TractionBound,
    fastsim, fastsim_into, fastsim_maps,
};
pub use geometry::{ContactGeometry, RailOffset, Track, Wheelset, WheelsetFrame, WheelsetPose};
pub use hertz::{HertzContact, HertzShape, Material, hertz, relative_curvatures};
pub use kalker::{KalkerCoefficients, kalker_coefficients};
pub use normal_force::{Damping, NormalForce, NormalForceLaw};
pub use profile::{CubicSpline, RailProfile, SplinePoint, WheelProfile};
pub use table::{
    ContactTable, GenerateParams, LookupCache, MAX_TABLE_NODES, NodeRecord, OutOfTablePolicy,
    TableLookup, TableMeta, model_json,
};
pub use units::{LengthUnit, Side};
