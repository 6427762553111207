//! Wheel/rail contact forces for one wheelset state, in the three modes of [`ContactMode`].
//!
//! For every contact point found (by the on-line search or from the table):
//! 1. **indentation** δ (Eq. 6) and its rate $\dot\delta = -\mathbf n\cdot\dot{\mathbf r}^w_P$
//!    (the rail is fixed);
//! 2. **Hertz**: relative curvatures A, B from the rolling radius, contact angle and profile
//!    curvatures ([`relative_curvatures`]), the Hertz constant K, then the normal force
//!    $N = K\delta^{3/2}$ plus damping (Eq. 7, [`NormalForceLaw`]) and the ellipse a, b at N;
//! 3. **creepages** ξ, η, φ from the wheelset's velocities (Eq. 3, [`creepages`]);
//! 4. **creep forces** Fx, Fy, Mz from the creep model (FASTSIM by default);
//!
//! and the force $N\mathbf n + F_x\mathbf t_x + F_y\mathbf t_y$ with the spin moment
//! $M_z\mathbf n$ acts on the wheel at the contact point.
//!
//! Table points: the table was made at x = 0 for the rigid pose (z, roll) of each (y, yaw);
//! its surface parameters are used at the actual pose (x, y, z, roll, yaw), the longitudinal
//! rail coordinate shifted by x. The indentation at them is Eq. 6 evaluated there, so on the
//! tread, where the contact point hardly moves with the small elastic approach, it equals the
//! on-line value to second order in the point's shift. The other quantities at the point
//! (rolling radius, contact angle, curvatures) are off by first order in that shift; the
//! hybrid mode therefore corrects the table's tread point by Newton on Eq. 5 at the actual
//! pose ([`HybridParams::tread_newton`], on by default; the offline mode keeps the classic
//! uncorrected table point).
//!
//! # Hybrid switching (Sugiyama & Suda 2009, Sec. 3.3)
//! [`hybrid_online`] decides, per wheel k, from the table lookup at (y, ψ) and the actual
//! (z, φ): wheel k leaves the table when
//! - its table contact angle |δ_k| exceeds [`HybridParams::angle_threshold`] (the paper's
//!   "contact point jumps to the flange region", 5 deg in its Sec. 4), or
//! - the gap of its second-point candidate is below [`HybridParams::second_gap_threshold`]
//!   (the table predicts a second point, which the paper then searches on-line), or
//! - the lookup fell in a jump cell of that wheel (its point is one branch of two), or
//! - (ours, beyond the paper) its contact is off the table's rigid pose:
//!   |(z - z_rig) + Y_k (φ - φ_rig)| > [`HybridParams::pose_tolerance`], with Y_k the lateral
//!   position of its table point. This is a per-wheel quantity (the vertical offset of that
//!   wheel's contact), so it is applied per wheel: a wheel lifted off its rail goes on-line,
//!   the other stays on the table while its own contact is at the rigid pose;
//! - or the lookup was clamped (outside the table: no wheel's point is a guess; both).
//!
//! With [`Switching::Wheel`] (default, the paper's) each wheel follows its own triggers; with
//! [`Switching::Wheelset`] any trigger takes both wheels on-line. An on-line wheel's Newton
//! search starts from the table's point(s) ([`Seeding::Table`], the paper's) or from its
//! previous points ([`Seeding::Previous`]); see [`ContactModel`].
//!
//! # Curvatures
//! [`limited_curvatures`]: the relative curvatures of Hertz (A, B) are those of
//! [`relative_curvatures`]; near-conformal contact (κ_w + κ_r <= min, e.g. the S1002 flange
//! root on a UIC60 gauge corner) raises A and B to [`ContactParams::min_relative_curvature`]
//! and flags the patch ([`ContactState::curvature_limited`]); anything else outside Hertz's
//! inputs (|δ| >= 90 deg, r <= 0, a NaN) is an error.

use std::sync::Arc;

use arrayvec::ArrayVec;
use nalgebra::Vector3;
use wheelrail_core::error::ContactError;
use wheelrail_core::geometry::{ContactGeometry, WheelsetFrame};
use wheelrail_core::mechanics::creep::{CreepForces, CreepInput, CreepSolver};
use wheelrail_core::mechanics::hertz::{HertzContact, HertzShape, Material, relative_curvatures};
use wheelrail_core::mechanics::normal_force::NormalForceLaw;
use wheelrail_core::search::newton::{contact_point_at, robust_contact};
use wheelrail_core::search::point::ContactPoint;
use wheelrail_core::search::{
    ContactSearch, Creepages, MAX_POINTS, SurfaceParams, WheelContacts, WheelsetVelocity, creepages,
};
use wheelrail_core::table::{ContactTable, LookupCache};
use wheelrail_core::units::Side;

use crate::config::{ContactMode, ContactParams, HybridParams, Seeding, Switching, TableExit};
use crate::error::SimError;
use crate::model::{Loads, State};
use wheelrail_core::error::ParamError;
use wheelrail_core::table::TableLookup;

/// One loaded contact patch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchForces {
    /// The contact point (with its penetration, + overlap).
    pub point: ContactPoint,
    /// Penetration rate dδ/dt [m/s] (+ closing).
    pub penetration_rate: f64,
    /// Normal force N on the wheel \[N\].
    pub normal_force: f64,
    /// The Hertz patch at N (a along the rolling direction, b lateral).
    pub hertz: HertzContact,
    /// Creepages and contact frame.
    pub creepages: Creepages,
    /// Creep forces on the wheel, contact frame.
    pub creep: CreepForces,
    /// Total contact force on the wheel, track frame \[N\].
    pub force_tr: [f64; 3],
}

/// The contacts of both wheels at one state.
#[derive(Clone, Debug, Default)]
pub struct ContactState {
    /// Loaded patches per wheel (index 0 right, 1 left), tread first.
    pub wheels: [ArrayVec<PatchForces, MAX_POINTS>; 2],
    /// Per wheel: whether the on-line search produced these points.
    pub online: [bool; 2],
    /// Per wheel: whether a patch's relative curvature was raised to the near-conformal
    /// lower limit ([`ContactParams::min_relative_curvature`]) in this evaluation.
    pub curvature_limited: [bool; 2],
    /// Whether the table lookup of this evaluation was clamped to the table's edge (offline
    /// and hybrid modes; the wheelset outside the table's axes).
    pub clamped: bool,
}

impl ContactState {
    /// Total contact force on wheel `side`, track frame \[N\].
    pub fn wheel_force(&self, side: Side) -> Vector3<f64> {
        self.wheels[side.index()]
            .iter()
            .map(|p| Vector3::from(p.force_tr))
            .sum()
    }

    /// The patch with the largest normal force on wheel `side`.
    pub fn main_patch(&self, side: Side) -> Option<&PatchForces> {
        self.wheels[side.index()]
            .iter()
            .max_by(|a, b| a.normal_force.total_cmp(&b.normal_force))
    }
}

/// Counters of a contact model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactStats {
    /// Contact evaluations (each covers both wheels).
    pub evaluations: u64,
    /// Wheel evaluations done by the on-line search (out of 2 per evaluation).
    pub online_wheel_evaluations: u64,
    /// On-line seeded searches that fell back to the full multi-point search.
    pub fallbacks: u64,
    /// Patches whose lateral relative curvature was raised to the lower limit (conformal).
    pub curvature_limited: u64,
    /// Per wheel (0 right, 1 left): wheel evaluations done by the on-line search.
    #[serde(default)]
    pub online_per_wheel: [u64; 2],
    /// Hybrid tread points corrected by Newton ([`HybridParams::tread_newton`]).
    #[serde(default)]
    pub tread_corrections: u64,
    /// Tread corrections that failed or moved the point beyond the merge distance (the table
    /// point was used as it is).
    #[serde(default)]
    pub tread_correction_failures: u64,
}

impl ContactStats {
    /// Share of wheel `side`'s evaluations done on-line (0 before any evaluation).
    pub fn online_share(&self, side: Side) -> f64 {
        if self.evaluations == 0 {
            0.0
        } else {
            self.online_per_wheel[side.index()] as f64 / self.evaluations as f64
        }
    }
}

/// Which wheels the hybrid mode takes on-line at a table lookup `lookup` when the actual
/// vertical position is `z` \[m\] and the roll `roll` \[rad\] (index 0 right, 1 left): the
/// switching rule of the [module docs](self). Pure.
pub fn hybrid_online(lookup: &TableLookup, z: f64, roll: f64, params: &HybridParams) -> [bool; 2] {
    let rc = &lookup.contact;
    let trigger = |s: Side| {
        let w = &rc.wheels[s.index()];
        let off_pose = (z - rc.z) + w.primary.position[1] * (roll - rc.roll);
        lookup.clamped
            || w.primary.contact_angle.abs() > params.angle_threshold
            || w.second_gap() < params.second_gap_threshold
            || lookup.jump[s.index()]
            || off_pose.is_nan()
            || off_pose.abs() > params.pose_tolerance
    };
    let own = [trigger(Side::Right), trigger(Side::Left)];
    match params.switching {
        Switching::Wheel => own,
        Switching::Wheelset => [own[0] || own[1]; 2],
    }
}

/// Relative curvatures (A, B) [1/m] fed to Hertz at a point with rolling radius
/// `rolling_radius` \[m\], contact angle `contact_angle` \[rad\] and lateral profile curvatures
/// `curvature_wheel`, `curvature_rail` [1/m] (signs of [`relative_curvatures`]), each raised
/// to `min_curvature` [1/m]; the flag says whether one was raised. Near-conformal contact
/// (κ_w + κ_r <= 0, outside Hertz theory, which [`relative_curvatures`] rejects) is
/// regularised the same way: A = cos δ / (2 r), B raised to the limit, flagged.
///
/// Errors (the named parameter and its valid range): r not finite or <= 0, |δ| >= π/2 or not
/// finite, a curvature not finite.
pub fn limited_curvatures(
    rolling_radius: f64,
    contact_angle: f64,
    curvature_wheel: f64,
    curvature_rail: f64,
    min_curvature: f64,
) -> Result<(f64, f64, bool), ParamError> {
    let (a, b) = match relative_curvatures(
        rolling_radius,
        contact_angle,
        curvature_wheel,
        curvature_rail,
    ) {
        Ok(ab) => ab,
        // everything else was checked before the curvature sum: near-conformal
        Err(wheelrail_core::Error::Param(pe)) if pe.name == "curvature_wheel + curvature_rail" => {
            (contact_angle.cos() / (2.0 * rolling_radius), 0.0)
        }
        Err(wheelrail_core::Error::Param(pe)) => return Err(pe),
        Err(other) => {
            // relative_curvatures returns parameter errors only
            debug_assert!(false, "unexpected {other}");
            return Err(ParamError::new(
                "contact_angle",
                contact_angle,
                "inputs accepted by relative_curvatures",
            ));
        }
    };
    let limited = !(a >= min_curvature && b >= min_curvature);
    Ok((a.max(min_curvature), b.max(min_curvature), limited))
}

use serde::{Deserialize, Serialize};

/// The contact force model of a run, with every workspace preallocated: an evaluation
/// allocates nothing.
#[derive(Clone, Debug)]
pub struct ContactModel {
    mode: ContactMode,
    geom: Arc<ContactGeometry>,
    search: ContactSearch,
    table: Option<Arc<ContactTable>>,
    cache: LookupCache,
    creep: CreepSolver,
    law: NormalForceLaw,
    material: Material,
    params: ContactParams,
    points: WheelContacts,
    /// Each wheel's points of the previous evaluation: extra seeds for the hybrid's Newton
    /// search (a tread point still loaded while the table already says flange).
    previous: [WheelContacts; 2],
    /// Track X of the wheelset at the previous evaluation \[m\] (to move the previous points
    /// along the track with it).
    previous_x: f64,
    /// Each wheel's table seeds of the previous (seeded on-line) evaluation, as (seed
    /// `s_wheel`, `s_wheel` of the point it converged to) \[m\]: a table seed that has hardly
    /// moved since leads to the same point, which the previous points already track.
    resolved: [ArrayVec<(f64, f64), 2>; 2],
    /// The table's jump threshold \[m\]: a table seed moving less than this between two
    /// evaluations stayed on its branch.
    table_jump_threshold: f64,
    /// Counters.
    pub stats: ContactStats,
}

/// The contact model's mutable state that carries over from one evaluation to the next (the
/// hybrid's previous points and resolved seeds, the table lookup's cell cache) and its
/// counters: saved before and restored after an evaluation that must leave no trace (a
/// recorded sample, a side step to an output time). A plain copy on the stack: saving and
/// restoring allocate nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct SeedState {
    previous: [WheelContacts; 2],
    previous_x: f64,
    resolved: [ArrayVec<(f64, f64), 2>; 2],
    cache: LookupCache,
    stats: ContactStats,
}

impl ContactModel {
    /// A copy of the state the next evaluation depends on (no heap allocation).
    pub fn seeds(&self) -> SeedState {
        SeedState {
            previous: self.previous.clone(),
            previous_x: self.previous_x,
            resolved: self.resolved.clone(),
            cache: self.cache,
            stats: self.stats,
        }
    }

    /// Restores a state saved by [`seeds`](Self::seeds) (no heap allocation).
    pub fn restore_seeds(&mut self, s: &SeedState) {
        self.previous.clone_from(&s.previous);
        self.previous_x = s.previous_x;
        self.resolved.clone_from(&s.resolved);
        self.cache = s.cache;
        self.stats = s.stats;
    }
}

impl ContactModel {
    /// Builds the model. `table` is required by the offline and hybrid modes.
    pub fn new(
        mode: ContactMode,
        geom: Arc<ContactGeometry>,
        table: Option<Arc<ContactTable>>,
        params: &ContactParams,
    ) -> Result<Self, SimError> {
        params.validate()?;
        if mode.uses_table() && table.is_none() {
            return Err(SimError::TableMismatch(format!(
                "the {} mode needs a contact table",
                mode.name()
            )));
        }
        let search = ContactSearch::new(geom.clone(), &params.search)?;
        let table_jump_threshold = table.as_ref().map_or(1e-3, |t| t.jump_threshold());
        Ok(Self {
            mode,
            geom,
            search,
            table,
            cache: LookupCache::default(),
            creep: CreepSolver::new(params.creep).map_err(SimError::Core)?,
            law: NormalForceLaw::new(params.damping).map_err(SimError::Core)?,
            material: params.material,
            params: params.clone(),
            points: WheelContacts::new(),
            previous: [WheelContacts::new(), WheelContacts::new()],
            previous_x: 0.0,
            resolved: [ArrayVec::new(), ArrayVec::new()],
            table_jump_threshold,
            stats: ContactStats::default(),
        })
    }

    /// The mode.
    pub fn mode(&self) -> ContactMode {
        self.mode
    }

    /// The geometry.
    pub fn geometry(&self) -> &Arc<ContactGeometry> {
        &self.geom
    }

    /// Contact forces at state `q` (time `t` for error messages): fills `out` and adds the
    /// forces and moments to `loads`. No heap allocation.
    pub fn evaluate(
        &mut self,
        t: f64,
        q: &State,
        frame: &WheelsetFrame,
        out: &mut ContactState,
        loads: &mut Loads,
    ) -> Result<(), SimError> {
        self.stats.evaluations += 1;
        let velocity = WheelsetVelocity {
            linear: [q[6], q[7], q[8]],
            yaw_rate: q[9],
            roll_rate: q[10],
            pitch_rate: q[11],
        };
        let lookup = match self.mode {
            ContactMode::Online => None,
            _ => {
                let table = self.table.as_ref().expect("checked in new");
                let lk = table.lookup(q[1], q[3], &mut self.cache)?;
                if lk.clamped && self.params.table_exit == TableExit::Error {
                    let (ys, ws) = (table.y(), table.yaw());
                    return Err(SimError::OutsideTable {
                        time: t,
                        y: q[1],
                        yaw: q[3],
                        y_min: ys[0],
                        y_max: ys[ys.len() - 1],
                        yaw_min: ws[0],
                        yaw_max: ws[ws.len() - 1],
                    });
                }
                Some(lk)
            }
        };
        out.clamped = lookup.as_ref().is_some_and(|lk| lk.clamped);
        out.curvature_limited = [false; 2];
        // Hybrid switching: per wheel (the paper's rule) or per wheelset, see the module docs.
        let hybrid_online = match (&self.mode, &lookup) {
            (ContactMode::Hybrid, Some(lk)) => hybrid_online(lk, q[2], q[4], &self.params.hybrid),
            _ => [false; 2],
        };
        for side in Side::BOTH {
            let k = side.index();
            out.wheels[k].clear();
            let online = match (&self.mode, &lookup) {
                (ContactMode::Online, _) => {
                    self.search
                        .wheel_contacts(side, frame, &mut self.points)
                        .map_err(|e| contact_err(t, side, e))?;
                    true
                }
                (mode, Some(lk)) => {
                    let w = &lk.contact.wheels[k];
                    let near_second = w.second_gap() < self.params.hybrid.second_gap_threshold;
                    let go_online = hybrid_online[k];
                    self.points.clear();
                    if go_online && lk.clamped {
                        // outside the table: its point is no guess at all
                        self.resolved[k].clear();
                        self.stats.fallbacks += 1;
                        self.search
                            .wheel_contacts(side, frame, &mut self.points)
                            .map_err(|e| contact_err(t, side, e))?;
                    } else if go_online {
                        match self.params.hybrid.seeding {
                            Seeding::Table => self.table_seeded_online(
                                t,
                                side,
                                frame,
                                q[0],
                                w.primary,
                                w.second,
                                near_second,
                            )?,
                            Seeding::Previous => self.previous_seeded_online(
                                t,
                                side,
                                frame,
                                q[0],
                                w.primary,
                                w.second,
                                near_second,
                            )?,
                        }
                    } else {
                        self.resolved[k].clear();
                        let correct =
                            *mode == ContactMode::Hybrid && self.params.hybrid.tread_newton;
                        self.table_points(side, frame, q[0], w.primary, w.second, correct);
                    }
                    go_online
                }
                _ => unreachable!(),
            };
            out.online[k] = online;
            self.previous[k].clone_from(&self.points);
            if online {
                self.stats.online_wheel_evaluations += 1;
                self.stats.online_per_wheel[k] += 1;
            }
            for i in 0..self.points.len() {
                let p = self.points[i];
                if p.penetration <= 0.0 {
                    continue;
                }
                let (patch, limited) = self.patch(t, side, frame, q, &velocity, &p)?;
                out.curvature_limited[k] |= limited;
                let center = frame.center;
                let n = Vector3::from(patch.creepages.normal);
                let at = Vector3::from(p.position) - n * (0.5 * p.penetration);
                loads.add_at(Vector3::from(patch.force_tr), at, center);
                loads.moment += n * patch.creep.mz;
                if !out.wheels[k].is_full() {
                    out.wheels[k].push(patch);
                }
            }
        }
        self.previous_x = q[0];
        Ok(())
    }

    /// Table points: Eq. 6 at the table's surface parameters, at the actual pose. With
    /// `correct` (the hybrid's [`HybridParams::tread_newton`]) the primary point is refined by
    /// Newton on Eq. 5 from there; a correction that fails, or moves the point by the table's
    /// jump threshold or more (then it has left the table point's branch), keeps the table's
    /// point. (Under a landing impact of 100-200 kN the tread point moves by 0.2-0.3 mm from
    /// the rigid one, more than the search's merge distance.)
    fn table_points(
        &mut self,
        side: Side,
        frame: &WheelsetFrame,
        x: f64,
        primary: ContactPoint,
        second: Option<ContactPoint>,
        correct: bool,
    ) {
        for (i, p) in std::iter::once(primary).chain(second).enumerate() {
            let mut sp = SurfaceParams::of(&p);
            sp.x_rail += x;
            if correct && i == 0 {
                self.stats.tread_corrections += 1;
                match self.search.refine(side, frame, &sp) {
                    Ok((pt, _)) if (pt.s_wheel - sp.s_wheel).abs() < self.table_jump_threshold => {
                        self.points.push(pt);
                        continue;
                    }
                    _ => self.stats.tread_correction_failures += 1,
                }
            }
            let pt = contact_point_at(&self.geom, side, frame, &sp);
            self.points.push(pt);
        }
    }

    /// Newton from each of the wheel's previous points (moved along the track by the distance
    /// travelled since, `x` the wheelset's track X now \[m\]) that no point found so far lies
    /// within the merge distance of; a previous point with no minimum left (a tread lifting
    /// off) is dropped. No heap allocation.
    fn refine_previous(&mut self, side: Side, frame: &WheelsetFrame, x: f64) {
        let k = side.index();
        let merge = self.params.search.merge_distance;
        let dx = x - self.previous_x;
        for i in 0..self.previous[k].len() {
            let mut sp = SurfaceParams::of(&self.previous[k][i]);
            sp.x_rail += dx;
            if self
                .points
                .iter()
                .any(|q| (q.s_wheel - sp.s_wheel).abs() < merge)
            {
                continue; // already found from another seed
            }
            let found = self
                .search
                .refine(side, frame, &sp)
                .or_else(|_| robust_contact(&self.geom, side, frame, &sp, 2e-3));
            if let Ok((pt, _)) = found {
                push_unique(&mut self.points, pt, merge);
            }
        }
    }

    /// Hybrid on-line points of a wheel with [`Seeding::Table`] (the paper's): Newton from
    /// the table's point(s) (the second only when the table says it is near), then from the
    /// wheel's previous points (moved along the track with the wheelset) for any point not
    /// found yet (a loaded tread point the table no longer lists, a flange the table's rigid
    /// pose has not reached); the full search when a table seed leads nowhere.
    fn table_seeded_online(
        &mut self,
        t: f64,
        side: Side,
        frame: &WheelsetFrame,
        x: f64,
        primary: ContactPoint,
        second: Option<ContactPoint>,
        with_second: bool,
    ) -> Result<(), SimError> {
        let k = side.index();
        let merge = self.params.search.merge_distance;
        self.resolved[k].clear();
        let mut failed = false;
        for p in std::iter::once(primary).chain(second.filter(|_| with_second)) {
            let mut sp = SurfaceParams::of(&p);
            sp.x_rail += x;
            match self.search.refine(side, frame, &sp) {
                Ok((pt, _)) => push_unique(&mut self.points, pt, merge),
                Err(_) => failed = true,
            }
        }
        if !failed {
            self.refine_previous(side, frame, x);
        }
        if failed {
            // a table seed led nowhere (e.g. near-conformal): search from scratch
            self.stats.fallbacks += 1;
            self.search
                .wheel_contacts(side, frame, &mut self.points)
                .map_err(|e| contact_err(t, side, e))?;
        }
        Ok(())
    }

    /// Hybrid on-line points of a wheel with [`Seeding::Previous`]: Newton from the previous
    /// evaluation's points (moved along the
    /// track with the wheelset), then from the table's point(s) unless one is known to lead to
    /// a point found already; the full search when a table seed leads nowhere.
    ///
    /// A table seed is skipped when a point found from the previous points lies within the
    /// merge distance of it, or when it has moved by less than the table's jump threshold
    /// since the previous evaluation and the point it converged to then has been found again
    /// (the table point stayed on its branch, so Newton from it would land on that point).
    /// A seed that jumped (a branch switch in the table) or is new (a second point coming
    /// near) is always refined.
    fn previous_seeded_online(
        &mut self,
        t: f64,
        side: Side,
        frame: &WheelsetFrame,
        x: f64,
        primary: ContactPoint,
        second: Option<ContactPoint>,
        with_second: bool,
    ) -> Result<(), SimError> {
        let k = side.index();
        let merge = self.params.search.merge_distance;
        // 1. the previous points, moved along the track by the distance travelled since
        self.refine_previous(side, frame, x);
        // 2. the table's points, where they may lead elsewhere
        let track = self.table_jump_threshold;
        let was_resolved = std::mem::take(&mut self.resolved[k]);
        let mut failed = false;
        let table_seeds = std::iter::once(primary).chain(second.filter(|_| with_second));
        for p in table_seeds {
            let mut sp = SurfaceParams::of(&p);
            sp.x_rail += x;
            let near =
                |s: f64, pts: &WheelContacts| pts.iter().any(|q| (q.s_wheel - s).abs() < merge);
            if let Some(q) = self
                .points
                .iter()
                .find(|q| (q.s_wheel - sp.s_wheel).abs() < merge)
            {
                let _ = self.resolved[k].try_push((sp.s_wheel, q.s_wheel));
                continue;
            }
            if let Some(&(_, target)) = was_resolved.iter().find(|(seed, target)| {
                (seed - sp.s_wheel).abs() < track && near(*target, &self.points)
            }) {
                let _ = self.resolved[k].try_push((sp.s_wheel, target));
                continue;
            }
            match self.search.refine(side, frame, &sp) {
                Ok((pt, _)) => {
                    let _ = self.resolved[k].try_push((sp.s_wheel, pt.s_wheel));
                    push_unique(&mut self.points, pt, merge);
                }
                // no robust search from a table seed: the full search below is the
                // reference and finds near-conformal points itself
                Err(_) => failed = true,
            }
        }
        if failed {
            // the seed led nowhere (e.g. far outside the table): search from scratch
            self.resolved[k].clear();
            self.stats.fallbacks += 1;
            self.search
                .wheel_contacts(side, frame, &mut self.points)
                .map_err(|e| contact_err(t, side, e))?;
        }
        Ok(())
    }

    /// Normal and creep forces at one point in overlap.
    fn patch(
        &mut self,
        t: f64,
        side: Side,
        frame: &WheelsetFrame,
        q: &State,
        velocity: &WheelsetVelocity,
        p: &ContactPoint,
    ) -> Result<(PatchForces, bool), SimError> {
        let wrap = |e: wheelrail_core::Error| match e {
            wheelrail_core::Error::Param(pe) => SimError::Contact {
                time: t,
                side: side.name(),
                source: ContactError::Param(pe),
            },
            other => SimError::Core(other),
        };
        let cr = creepages(frame, q[3], velocity, p, q[6].abs().max(1e-2))
            .map_err(|e| wrap(e.into()))?;
        // penetration rate: the wheel material point moves into the rail along -n
        let n = Vector3::from(p.normal);
        let at = Vector3::from(p.position) - n * (0.5 * p.penetration);
        let omega = velocity.angular(frame, q[3]);
        let v = Vector3::from(velocity.linear) + omega.cross(&(at - frame.center));
        let rate = -n.dot(&v);
        // Hertz, with the relative curvatures limited below near conformal contact
        let (a_curv, b_curv, limited) = limited_curvatures(
            p.rolling_radius,
            p.contact_angle,
            p.curvature_wheel,
            p.curvature_rail,
            self.params.min_relative_curvature,
        )
        .map_err(|pe| wrap(pe.into()))?;
        if limited {
            self.stats.curvature_limited += 1;
        }
        let shape = HertzShape::new(a_curv, b_curv).map_err(wrap)?;
        let k = shape.hertz_constant(&self.material);
        let nf = self.law.eval(k, p.penetration, rate).map_err(wrap)?;
        let hertz = shape
            .contact_from_force(nf.force, &self.material)
            .map_err(wrap)?;
        let creep = if nf.force > 0.0 && hertz.a > 0.0 {
            self.creep
                .creep_forces(&CreepInput {
                    a: hertz.a,
                    b: hertz.b,
                    xi: cr.xi,
                    eta: cr.eta,
                    phi: cr.phi,
                    normal_force: nf.force,
                    mu: self.params.friction,
                    shear_modulus: self.material.shear_modulus(),
                    poisson: self.material.poisson(),
                })
                .map_err(wrap)?
        } else {
            CreepForces::default()
        };
        let force = cr.to_track(creep.fx, creep.fy, nf.force);
        Ok((
            PatchForces {
                point: *p,
                penetration_rate: rate,
                normal_force: nf.force,
                hertz,
                creepages: cr,
                creep,
                force_tr: force.into(),
            },
            limited,
        ))
    }
}

/// Adds `pt` unless a point within `merge` on the wheel is there already or the list is full.
fn push_unique(points: &mut WheelContacts, pt: ContactPoint, merge: f64) {
    if !points.is_full()
        && !points
            .iter()
            .any(|q| (q.s_wheel - pt.s_wheel).abs() < merge)
    {
        points.push(pt);
    }
}

fn contact_err(t: f64, side: Side, e: ContactError) -> SimError {
    SimError::Contact {
        time: t,
        side: side.name(),
        source: e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lookup at the rigid pose (z = 0.001 m, roll = 0.002 rad) with the given table contact
    /// angles \[rad\] and second-point gaps \[m\]; contacts at Y = -0.75 / +0.75 m.
    fn lookup(angle: [f64; 2], gap: [f64; 2]) -> TableLookup {
        let mut lk = TableLookup::blank();
        lk.contact.z = 0.001;
        lk.contact.roll = 0.002;
        for k in 0..2 {
            let w = &mut lk.contact.wheels[k];
            w.primary.contact_angle = angle[k];
            w.primary.position = [0.0, if k == 0 { -0.75 } else { 0.75 }, 0.0];
            w.second = gap[k].is_finite().then(|| {
                let mut p = w.primary;
                p.penetration = -gap[k];
                p
            });
        }
        lk
    }

    fn params(switching: Switching) -> HybridParams {
        HybridParams {
            switching,
            ..HybridParams::default()
        }
    }

    const DEG: f64 = std::f64::consts::PI / 180.0;
    const INF: f64 = f64::INFINITY;

    #[test]
    fn only_the_flanging_left_wheel_goes_online_with_the_wheel_rule() {
        // left wheel on its flange (30 deg, above the paper's 5 deg), right on its tread
        let lk = lookup([2.0 * DEG, 30.0 * DEG], [INF; 2]);
        let (z, roll) = (lk.contact.z, lk.contact.roll);
        assert_eq!(
            hybrid_online(&lk, z, roll, &params(Switching::Wheel)),
            [false, true]
        );
        assert_eq!(
            hybrid_online(&lk, z, roll, &params(Switching::Wheelset)),
            [true, true]
        );
        // both on the tread: both on the table under either rule
        let lk = lookup([2.0 * DEG, 4.9 * DEG], [INF; 2]);
        for sw in [Switching::Wheel, Switching::Wheelset] {
            assert_eq!(hybrid_online(&lk, z, roll, &params(sw)), [false, false]);
        }
    }

    #[test]
    fn each_trigger_acts_on_its_own_wheel() {
        let p = params(Switching::Wheel);
        let base = lookup([1.0 * DEG, 1.0 * DEG], [INF; 2]);
        let (z, roll) = (base.contact.z, base.contact.roll);
        // second point near on the right (0.4 mm < 0.5 mm)
        let lk = lookup([1.0 * DEG, 1.0 * DEG], [0.4e-3, 0.6e-3]);
        assert_eq!(hybrid_online(&lk, z, roll, &p), [true, false]);
        // a jump cell on the left
        let mut lk = base;
        lk.jump = [false, true];
        assert_eq!(hybrid_online(&lk, z, roll, &p), [false, true]);
        // negative contact angles count by magnitude
        let lk = lookup([-6.0 * DEG, 1.0 * DEG], [INF; 2]);
        assert_eq!(hybrid_online(&lk, z, roll, &p), [true, false]);
        // clamped: both wheels (no table point is a guess)
        let mut lk = base;
        lk.clamped = true;
        assert_eq!(hybrid_online(&lk, z, roll, &p), [true, true]);
    }

    #[test]
    fn the_pose_tolerance_is_per_wheel() {
        let p = params(Switching::Wheel);
        let lk = lookup([1.0 * DEG, 1.0 * DEG], [INF; 2]);
        let (z, roll) = (lk.contact.z, lk.contact.roll);
        // roll up by 0.6 mrad about the centre: the left contact (Y = 0.75 m) rises by
        // 0.45 mm (> 0.3 mm), the right one sinks by 0.45 mm: both off the pose
        assert_eq!(hybrid_online(&lk, z, roll + 0.6e-3, &p), [true, true]);
        // the same roll with the centre raised by 0.45 mm: the right contact is back at the
        // rigid height, the left 0.9 mm above it
        assert_eq!(
            hybrid_online(&lk, z + 0.45e-3, roll + 0.6e-3, &p),
            [false, true]
        );
        // 0.2 mm down on both (an indentation): within the tolerance
        assert_eq!(hybrid_online(&lk, z - 0.2e-3, roll, &p), [false, false]);
        // a NaN pose is never "within the tolerance"
        assert_eq!(hybrid_online(&lk, f64::NAN, roll, &p), [true, true]);
    }

    #[test]
    fn curvatures_are_limited_only_near_conformal_contact() {
        // Johnson's A = cos(delta) / (2 r), B = (kw + kr) / 2 for a 2 deg tread on a 300 mm
        // crown: not limited
        let (r, d) = (0.46, 2.0 * DEG);
        let (a, b, lim) = limited_curvatures(r, d, 0.0, 1.0 / 0.3, 0.25).unwrap();
        assert_eq!((a, b, lim), (d.cos() / (2.0 * r), 0.5 / 0.3, false));
        // S1002 flange root (R13 concave, -1/0.013) on a R13 gauge corner (+1/0.013) plus a
        // little: conformal, B raised to 0.25 1/m, A keeps its value
        let (a, b, lim) =
            limited_curvatures(r, 40.0 * DEG, -1.0 / 0.013, 1.0 / 0.013 - 0.1, 0.25).unwrap();
        assert!(lim);
        assert_eq!(a, (40.0 * DEG).cos() / (2.0 * r));
        assert_eq!(b, 0.25);
        // a small positive sum below the limit: limited too
        let (_, b, lim) = limited_curvatures(r, 0.0, -10.0, 10.2, 0.25).unwrap();
        assert!(lim && b == 0.25);
        // outside Hertz's inputs: named errors
        let e = limited_curvatures(r, 90.0 * DEG, 0.0, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "contact_angle");
        let e = limited_curvatures(r, -1.6, 0.0, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "contact_angle");
        let e = limited_curvatures(0.0, 0.0, 0.0, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "rolling_radius");
        let e = limited_curvatures(-0.4, 0.0, 0.0, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "rolling_radius");
        let e = limited_curvatures(r, 0.0, f64::NAN, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "curvature_wheel");
        let e = limited_curvatures(r, f64::NAN, 0.0, 3.0, 0.25).unwrap_err();
        assert_eq!(e.name, "contact_angle");
    }
}
