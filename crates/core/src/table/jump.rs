//! Contact-point jumps: the rules that mark a table's jump edges and jump cells, and their
//! per-cell codes (the `JUMP_EDGE_*` bits, stored in a table file as the `jump` datasets).
//!
//! When the contact moves from the tread to the flange, the rigid contact point jumps: the
//! primary point at one node and at its neighbour lie on different branches of the
//! separation function, and blending them would give a point on neither surface region. An
//! edge between two adjacent nodes is a **jump edge** on side `k` when
//! 1. the primary `s_wheel` values at its ends differ by more than
//!    [`GenerateParams::jump_threshold`](super::GenerateParams::jump_threshold) (default
//!    1 mm), and
//! 2. the primary at one end lies nearer (in `s_wheel`) to the second-point candidate at the
//!    other end than to that end's primary: a branch switch, not a fast continuous motion.
//!
//! 3. (tables made by [`ContactTable::generate`] only) the primary `s_wheel` changes by more
//!    than the threshold and the solver, bisecting the edge
//!    [`GenerateParams::refine_steps`](super::GenerateParams::refine_steps) times (default 6)
//!    toward the larger change, finds more than half of the change within the last $1/2^6$ of
//!    the edge: a discontinuity that the
//!    solver reported no second-point candidate for (S1002/UIC60 1:40 has two: the tread
//!    jump near y = 0.24 mm and the flange-root jump near 6.26 mm).
//!
//! A cell with a jump edge on side `k` is a **jump cell** on side `k`. There, side `k`'s
//! fields are taken from the cell edge of constant `y` nearer to the query (ties go to the
//! lower `y`), linear in yaw along it, or from its nearer end when that edge is itself a jump
//! edge; `z` and `φ`, continuous across the jump, stay bilinear. The jump is therefore placed
//! at the cell's mid-line in `y`, within half a cell of where it really is: use a finer `y`
//! axis near the flange (non-uniform axes are supported). The lookup result says, per side,
//! whether the cell was a jump cell, so that a hybrid search can switch to the on-line
//! Newton search there (paper Sec. 3.3, Fig. 5).
//!
//! The marks are read with [`ContactTable::jump_codes`] and [`ContactTable::is_jump_cell`].

use crate::units::Side;

use super::ContactTable;
use super::record::WheelRecord;

/// Jump-code bit: the edge along `y` at the cell's lower yaw, nodes `(i, j)`-`(i+1, j)`.
pub const JUMP_EDGE_Y_AT_YAW0: u8 = 1;
/// Jump-code bit: the edge along `y` at the cell's upper yaw, nodes `(i, j+1)`-`(i+1, j+1)`.
pub const JUMP_EDGE_Y_AT_YAW1: u8 = 2;
/// Jump-code bit: the edge along yaw at the cell's lower `y`, nodes `(i, j)`-`(i, j+1)`.
pub const JUMP_EDGE_YAW_AT_Y0: u8 = 4;
/// Jump-code bit: the edge along yaw at the cell's upper `y`, nodes `(i+1, j)`-`(i+1, j+1)`.
pub const JUMP_EDGE_YAW_AT_Y1: u8 = 8;

impl ContactTable {
    /// The edges of one side that satisfy `rule(a, b)` for their end records.
    fn edges_where(
        &self,
        side: Side,
        rule: impl Fn(&WheelRecord, &WheelRecord) -> bool,
    ) -> JumpEdges {
        let k = side.index();
        let (ny, nw) = self.shape();
        let wheel = |i: usize, j: usize| &self.nodes[i * nw + j].wheels[k];
        let mut e = JumpEdges::empty(ny, nw);
        for i in 0..ny - 1 {
            for j in 0..nw {
                e.along_y[i * nw + j] = rule(wheel(i, j), wheel(i + 1, j));
            }
        }
        for i in 0..ny {
            for j in 0..nw.saturating_sub(1) {
                e.along_yaw[i * (nw - 1) + j] = rule(wheel(i, j), wheel(i, j + 1));
            }
        }
        e
    }

    /// Jump edges of `side` by the data rules (1 and 2 of the module docs).
    pub(crate) fn data_jump_edges(&self, side: Side) -> JumpEdges {
        let thr = self.jump_threshold;
        self.edges_where(side, |a, b| is_branch_switch(a, b, thr))
    }

    /// Edges of `side` whose primary `s_wheel` changes by more than the threshold: the only
    /// edges that may be jump edges.
    pub(crate) fn large_step_edges(&self, side: Side) -> JumpEdges {
        let thr = self.jump_threshold;
        self.edges_where(side, |a, b| {
            (a.primary.s_wheel() - b.primary.s_wheel()).abs() > thr
        })
    }

    /// Per-cell jump codes from the jump edges.
    pub(crate) fn codes_from_edges(&self, e: &JumpEdges) -> Vec<u8> {
        let (ny, nw) = self.shape();
        let (_, ncw) = self.cell_shape();
        let mut codes = vec![0u8; (ny - 1) * ncw];
        for i in 0..ny - 1 {
            for j in 0..ncw {
                let mut c = 0u8;
                if e.along_y[i * nw + j] {
                    c |= JUMP_EDGE_Y_AT_YAW0;
                }
                if nw > 1 {
                    if e.along_y[i * nw + j + 1] {
                        c |= JUMP_EDGE_Y_AT_YAW1;
                    }
                    if e.along_yaw[i * (nw - 1) + j] {
                        c |= JUMP_EDGE_YAW_AT_Y0;
                    }
                    if e.along_yaw[(i + 1) * (nw - 1) + j] {
                        c |= JUMP_EDGE_YAW_AT_Y1;
                    }
                }
                codes[i * ncw + j] = c;
            }
        }
        codes
    }

    /// The jump edges that per-cell `codes` describe; an error naming the cell when a code has
    /// bits that do not exist, or two cells disagree about the edge they share.
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn edges_from_codes(&self, codes: &[u8]) -> std::result::Result<JumpEdges, String> {
        let (ny, nw) = self.shape();
        let (ncy, ncw) = self.cell_shape();
        let allowed = if nw > 1 { 0x0f } else { JUMP_EDGE_Y_AT_YAW0 };
        let mut e = JumpEdges::empty(ny, nw);
        for i in 0..ncy {
            for j in 0..ncw {
                let c = codes[i * ncw + j];
                if c & !allowed != 0 {
                    return Err(format!("cell [{i}, {j}] holds the invalid code {c}"));
                }
                let set = |v: &mut bool, bit: u8| {
                    if c & bit != 0 {
                        *v = true;
                    }
                };
                set(&mut e.along_y[i * nw + j], JUMP_EDGE_Y_AT_YAW0);
                if nw > 1 {
                    set(&mut e.along_y[i * nw + j + 1], JUMP_EDGE_Y_AT_YAW1);
                    set(&mut e.along_yaw[i * (nw - 1) + j], JUMP_EDGE_YAW_AT_Y0);
                    set(
                        &mut e.along_yaw[(i + 1) * (nw - 1) + j],
                        JUMP_EDGE_YAW_AT_Y1,
                    );
                }
            }
        }
        // every cell must agree with the edges (a shared edge marked in both or neither)
        let back = self.codes_from_edges(&e);
        if let Some(c) = (0..codes.len()).find(|&c| back[c] != codes[c]) {
            return Err(format!(
                "cell [{}, {}] (code {}) disagrees with a neighbouring cell about a shared edge",
                c / ncw,
                c % ncw,
                codes[c]
            ));
        }
        Ok(e)
    }

    /// Marks `extra` edges of `side` as jump edges too (the solver-refined rule 3).
    pub(crate) fn add_jump_edges(&mut self, side: Side, extra: &JumpEdges) {
        let mut e = self.data_jump_edges(side);
        e.or(extra);
        self.jump[side.index()] = self.codes_from_edges(&e);
    }

    /// Replaces the jump codes of `side` (already checked by the caller).
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn set_jump_codes(&mut self, side: Side, codes: Vec<u8>) {
        self.jump[side.index()] = codes;
    }
}

/// `"between nodes [i, j] and [i+1, j]"` for edge `idx` along y (`along_y`) or along yaw.
#[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
pub(crate) fn edge_str(along_y: bool, idx: usize, nw: usize) -> String {
    if along_y {
        let (i, j) = (idx / nw, idx % nw);
        format!("between nodes [{i}, {j}] and [{}, {j}]", i + 1)
    } else {
        let m = nw - 1;
        let (i, j) = (idx / m, idx % m);
        format!("between nodes [{i}, {j}] and [{i}, {}]", j + 1)
    }
}

/// The jump edges of one side: `along_y[i * n_yaw + j]` for the edge `(i, j)`-`(i+1, j)`,
/// `along_yaw[i * (n_yaw - 1) + j]` for `(i, j)`-`(i, j+1)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct JumpEdges {
    pub(crate) along_y: Vec<bool>,
    pub(crate) along_yaw: Vec<bool>,
}

impl JumpEdges {
    pub(crate) fn empty(ny: usize, nw: usize) -> Self {
        Self {
            along_y: vec![false; (ny - 1) * nw],
            along_yaw: vec![false; ny * nw.saturating_sub(1)],
        }
    }

    pub(crate) fn or(&mut self, other: &JumpEdges) {
        for (a, b) in self.along_y.iter_mut().zip(&other.along_y) {
            *a |= *b;
        }
        for (a, b) in self.along_yaw.iter_mut().zip(&other.along_yaw) {
            *a |= *b;
        }
    }

    /// The first edge set here and not in `other`, as (along y?, flat index).
    #[cfg_attr(not(feature = "hdf5"), allow(dead_code))] // used by the HDF5 reader
    pub(crate) fn first_not_in(&self, other: &JumpEdges) -> Option<(bool, usize)> {
        let y = self
            .along_y
            .iter()
            .zip(&other.along_y)
            .position(|(a, b)| *a && !*b);
        if let Some(i) = y {
            return Some((true, i));
        }
        self.along_yaw
            .iter()
            .zip(&other.along_yaw)
            .position(|(a, b)| *a && !*b)
            .map(|i| (false, i))
    }
}

/// Whether the edge between two adjacent nodes (one wheel) is a contact-point jump: the
/// primary `s_wheel` changes by more than `threshold` and the primary at one end is nearer
/// to the other end's second-point candidate than to that end's primary.
pub fn is_branch_switch(a: &WheelRecord, b: &WheelRecord, threshold: f64) -> bool {
    let (sa, sb) = (a.primary.s_wheel(), b.primary.s_wheel());
    let d = (sa - sb).abs();
    if d <= threshold {
        return false;
    }
    (b.has_second && (sa - b.second.s_wheel()).abs() < d)
        || (a.has_second && (sb - a.second.s_wheel()).abs() < d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::point::RigidWheelContact;
    use crate::table::record::tests::point;

    #[test]
    fn branch_switch_needs_both_a_large_change_and_a_matching_second_point() {
        let mk = |s: f64, s2: Option<f64>| {
            WheelRecord::from_rigid(&RigidWheelContact {
                primary: point(Side::Left, s, 0.0),
                second: s2.map(|s2| point(Side::Left, s2, -1e-4)),
            })
        };
        // tread at A with flange candidate, flange at B with tread candidate: a switch
        let a = mk(0.000, Some(-0.030));
        let b = mk(-0.031, Some(0.0005));
        assert!(is_branch_switch(&a, &b, 1e-3));
        assert!(is_branch_switch(&b, &a, 1e-3));
        // the same change below the threshold is not a jump
        assert!(!is_branch_switch(&a, &b, 0.05));
        // a fast continuous motion (no second point anywhere) is not a jump
        assert!(!is_branch_switch(&mk(0.0, None), &mk(-0.01, None), 1e-3));
        // a second point that is far from the other primary is not evidence of a switch
        assert!(!is_branch_switch(
            &mk(0.0, Some(0.04)),
            &mk(-0.01, Some(0.05)),
            1e-3
        ));
    }
}
