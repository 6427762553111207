//! Many table lookups at once, as flat columns ([`LookupColumns`]): what an array binding
//! (numpy) or a plot needs, filled with one cache and one scratch lookup.

use super::ContactTable;
use super::field::PointField;
use super::lookup::{LookupCache, OutOfTablePolicy, TableLookup};
use super::record::PointRecord;
use crate::Result;

/// The lookups of `n` (y, yaw) pairs as columns, row-major: row `i` of a per-wheel column of
/// width `w` is `[(2 i + k) w .. (2 i + k + 1) w]` for wheel `k` (0 right, 1 left).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LookupColumns {
    /// Number of lookups.
    pub n: usize,
    /// Lateral shift of each lookup \[m\] (as clamped when clamping).
    pub y: Vec<f64>,
    /// Yaw of each lookup \[rad\].
    pub yaw: Vec<f64>,
    /// Rigid vertical position \[m\].
    pub z: Vec<f64>,
    /// Rigid roll \[rad\].
    pub roll: Vec<f64>,
    /// Whether the lookup was clamped to the table's edge.
    pub clamped: Vec<bool>,
    /// Per wheel (n, 2): whether the lookup fell in a jump cell of the wheel.
    pub jump: Vec<bool>,
    /// Per wheel (n, 2): whether the wheel has a second-point candidate.
    pub has_second: Vec<bool>,
    /// Per wheel (n, 2): gap of the second-point candidate \[m\] (inf where none).
    pub second_gap: Vec<f64>,
    /// Per [`PointField`] (in the order of [`PointField::ALL`]), per wheel: the primary
    /// point's field, (n, 2, width).
    pub primary: Vec<Vec<f64>>,
    /// The same for the second point, 0 where there is none.
    pub second: Vec<Vec<f64>>,
}

impl ContactTable {
    /// Looks up `n` pairs (y\[i\], yaw\[i\]) \[m, rad\]; `y` and `yaw` each have length `n`
    /// or 1 (one value for every lookup). Allocates the columns once; the lookups themselves
    /// allocate nothing.
    ///
    /// Errors: a query outside the table with [`OutOfTablePolicy::Error`], a non-finite query
    /// (as [`ContactTable::lookup_into`]); a length other than `n` or 1
    /// ([`crate::Error::Param`] naming `y` or `yaw`).
    pub fn lookup_columns(
        &self,
        n: usize,
        y: &[f64],
        yaw: &[f64],
        policy: OutOfTablePolicy,
    ) -> Result<LookupColumns> {
        for (name, v) in [("y", y), ("yaw", yaw)] {
            crate::error::ensure_param(
                v.len() == n || v.len() == 1,
                name,
                v.len() as f64,
                "an array of the lookups' length n, or of length 1",
            )?;
        }
        let cols = |w: usize| vec![0.0; n * 2 * w];
        let mut b = LookupColumns {
            n,
            y: vec![0.0; n],
            yaw: vec![0.0; n],
            z: vec![0.0; n],
            roll: vec![0.0; n],
            clamped: vec![false; n],
            jump: vec![false; 2 * n],
            has_second: vec![false; 2 * n],
            second_gap: vec![f64::INFINITY; 2 * n],
            primary: PointField::ALL.iter().map(|f| cols(f.width())).collect(),
            second: PointField::ALL.iter().map(|f| cols(f.width())).collect(),
        };
        let mut cache = LookupCache::new();
        let mut r = TableLookup::blank();
        for i in 0..n {
            let yi = if y.len() == 1 { y[0] } else { y[i] };
            let wi = if yaw.len() == 1 { yaw[0] } else { yaw[i] };
            self.lookup_into(yi, wi, policy, &mut cache, &mut r)?;
            let c = &r.contact;
            b.y[i] = c.y;
            b.yaw[i] = c.yaw;
            b.z[i] = c.z;
            b.roll[i] = c.roll;
            b.clamped[i] = r.clamped;
            for k in 0..2 {
                let w = &c.wheels[k];
                b.jump[2 * i + k] = r.jump[k];
                b.has_second[2 * i + k] = w.second.is_some();
                b.second_gap[2 * i + k] = w.second_gap();
                let p = PointRecord::from_contact(&w.primary);
                let s = w.second.map(|s| PointRecord::from_contact(&s));
                for (fi, f) in PointField::ALL.iter().enumerate() {
                    let wd = f.width();
                    let at = (2 * i + k) * wd;
                    b.primary[fi][at..at + wd].copy_from_slice(p.field(*f));
                    if let Some(s) = &s {
                        b.second[fi][at..at + wd].copy_from_slice(s.field(*f));
                    }
                }
            }
        }
        Ok(b)
    }
}
