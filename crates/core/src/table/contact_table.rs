//! Building a [`ContactTable`] from node records, and its accessors: axes, nodes, jump marks,
//! provenance, out-of-table policy and the per-field views over the grid that a file writer or
//! a plot needs. (The type itself and its grid shape are in the parent module.)

use std::fmt;

use crate::error::{Error, Result, TableError};
use crate::search::point::RigidContact;
use crate::units::Side;

use super::lookup::Axis;
use super::{ContactTable, NodeRecord, OutOfTablePolicy, PointField, TableMeta};

impl fmt::Debug for ContactTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (ny, nw) = self.shape();
        f.debug_struct("ContactTable")
            .field("shape", &(ny, nw))
            .field("y", &(self.y.first(), self.y.last()))
            .field("yaw", &(self.yaw.first(), self.yaw.last()))
            .field(
                "jump_cells",
                &[
                    self.jump_cell_count(Side::Right),
                    self.jump_cell_count(Side::Left),
                ],
            )
            .field("jump_threshold", &self.jump_threshold)
            .field("description", &self.meta.description)
            .field("created_by", &self.meta.created_by)
            .finish()
    }
}

impl ContactTable {
    /// A table from node records given in y-major order (node `(i, j)` at `i * yaw.len() + j`),
    /// marking jump cells with `jump_threshold` \[m\] by the data rules 1-2 of the jump
    /// [rules](super::jump) (rule 3 needs the solver: [`generate`](Self::generate)).
    ///
    /// Errors: an axis with too few points (`y` needs 2, `yaw` 1), not strictly increasing or
    /// not finite ([`TableError::BadAxis`]); a node count that is not `y.len() * yaw.len()`
    /// ([`TableError::Mismatch`]); a node with a NaN or infinite field, except a missing
    /// second point's gap, which must be +inf ([`TableError::Node`]); `jump_threshold` not
    /// finite and > 0.
    pub fn from_nodes(
        y: Vec<f64>,
        yaw: Vec<f64>,
        nodes: Vec<NodeRecord>,
        meta: TableMeta,
        jump_threshold: f64,
    ) -> Result<Self> {
        crate::error::ensure_positive("jump_threshold", jump_threshold)?;
        let y = Axis::new("y", y, 2)?;
        let yaw = Axis::new("yaw", yaw, 1)?;
        let n = y.len() * yaw.len();
        if nodes.len() != n {
            return Err(TableError::Mismatch(format!(
                "{} node records for a {} x {} grid (expected {})",
                nodes.len(),
                y.len(),
                yaw.len(),
                n
            ))
            .into());
        }
        for (idx, node) in nodes.iter().enumerate() {
            if let Err(e) = node.validate() {
                let (i, j) = (idx / yaw.len(), idx % yaw.len());
                return Err(TableError::Node {
                    y: y.values()[i],
                    yaw: yaw.values()[j],
                    source: Box::new(Error::Param(e)),
                }
                .into());
            }
        }
        let mut table = Self {
            y,
            yaw,
            nodes,
            jump: [Vec::new(), Vec::new()],
            jump_threshold,
            meta,
            policy: OutOfTablePolicy::default(),
        };
        for side in Side::BOTH {
            let e = table.data_jump_edges(side);
            table.jump[side.index()] = table.codes_from_edges(&e);
        }
        Ok(table)
    }

    /// Lateral shift axis \[m\].
    #[inline]
    pub fn y(&self) -> &[f64] {
        self.y.values()
    }

    /// Yaw axis \[rad\].
    #[inline]
    pub fn yaw(&self) -> &[f64] {
        self.yaw.values()
    }

    /// Whether the `y` axis is uniform (O(1) cell index) rather than searched by bisection.
    pub fn y_is_uniform(&self) -> bool {
        self.y.is_uniform()
    }

    /// Whether the yaw axis is uniform (O(1) cell index) rather than searched by bisection.
    pub fn yaw_is_uniform(&self) -> bool {
        self.yaw.is_uniform()
    }

    /// All node records, y-major.
    #[inline]
    pub fn nodes(&self) -> &[NodeRecord] {
        &self.nodes
    }

    /// The record at node `(i, j)` = `(y[i], yaw[j])`. Panics if out of bounds.
    #[inline]
    pub fn node(&self, i: usize, j: usize) -> &NodeRecord {
        &self.nodes[i * self.yaw.len() + j]
    }

    /// Jump codes of one side, per cell, y-major over [`cell_shape`](Self::cell_shape):
    /// 0 for a smooth cell, else an OR of the `JUMP_EDGE_*` bits naming its jump edges.
    pub fn jump_codes(&self, side: Side) -> &[u8] {
        &self.jump[side.index()]
    }

    /// Whether cell `(i, j)` is a jump cell on `side`. Panics if out of bounds.
    pub fn is_jump_cell(&self, side: Side, i: usize, j: usize) -> bool {
        self.jump[side.index()][i * self.cell_shape().1 + j] != 0
    }

    /// Number of jump cells on `side`.
    pub fn jump_cell_count(&self, side: Side) -> usize {
        self.jump[side.index()].iter().filter(|&&c| c != 0).count()
    }

    /// Threshold on the primary `s_wheel` change across an edge used to mark jumps \[m\].
    pub fn jump_threshold(&self) -> f64 {
        self.jump_threshold
    }

    /// Provenance of the table.
    pub fn meta(&self) -> &TableMeta {
        &self.meta
    }

    /// What a lookup outside the axes does (default [`OutOfTablePolicy::Clamp`]).
    pub fn policy(&self) -> OutOfTablePolicy {
        self.policy
    }

    /// Sets what [`lookup`](Self::lookup) does outside the axes.
    pub fn set_policy(&mut self, policy: OutOfTablePolicy) {
        self.policy = policy;
    }

    /// The same table with another out-of-table policy.
    pub fn with_policy(mut self, policy: OutOfTablePolicy) -> Self {
        self.policy = policy;
        self
    }

    /// The rigid contact stored at node `(i, j)`, as the solver returned it (up to the side
    /// and penetration bookkeeping).
    pub fn node_contact(&self, i: usize, j: usize) -> RigidContact {
        self.node(i, j).to_rigid(self.y()[i], self.yaw()[j])
    }

    /// Values of one field over the grid, y-major, `width` components per node (innermost):
    /// `"z"`, `"roll"` (with `side` None), or per side a [`PointField`] name, its `_2`
    /// variant, `"second_gap"` or `"has_second"` (as 0/1).
    ///
    /// Errors: an unknown name, or a per-wheel field without a side ([`TableError::Mismatch`]
    /// naming the valid names).
    pub fn field_values(&self, name: &str, side: Option<Side>) -> Result<(Vec<f64>, usize)> {
        let n = self.nodes.len();
        match (name, side) {
            ("z", None) => return Ok((self.nodes.iter().map(|r| r.z).collect(), 1)),
            ("roll", None) => return Ok((self.nodes.iter().map(|r| r.roll).collect(), 1)),
            _ => {}
        }
        let bad = || {
            Error::from(TableError::Mismatch(format!(
                "no table field {name:?} for side {}; valid: \"z\", \"roll\" (no side), or per \
                 side one of {}, their \"_2\" variants, \"second_gap\", \"has_second\"",
                side.map_or("None", Side::name),
                PointField::ALL.map(PointField::name).join(", ")
            )))
        };
        let Some(side) = side else {
            return Err(bad());
        };
        let k = side.index();
        match name {
            "second_gap" => Ok((
                self.nodes.iter().map(|r| r.wheels[k].second_gap).collect(),
                1,
            )),
            "has_second" => Ok((
                self.nodes
                    .iter()
                    .map(|r| f64::from(u8::from(r.wheels[k].has_second)))
                    .collect(),
                1,
            )),
            _ => {
                let (f, second) = PointField::from_name(name).ok_or_else(bad)?;
                let mut out = Vec::with_capacity(n * f.width());
                for r in &self.nodes {
                    let w = &r.wheels[k];
                    out.extend_from_slice(if second { &w.second } else { &w.primary }.field(f));
                }
                Ok((out, f.width()))
            }
        }
    }
}
