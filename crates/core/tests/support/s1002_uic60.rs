//! The test set-up shared by several test binaries: S1002 wheels (r0 = 0.46 m, flange back
//! spacing 1360 mm) on UIC60 rails inclined 1:40 at a given gauge, and an evenly spaced axis.
//! Included with `#[path]`.
#![allow(dead_code)]

use std::sync::Arc;

use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::profile::builtin::{s1002, uic60};

/// S1002 on UIC60 1:40 at `gauge` \[m\].
pub fn geometry(gauge: f64) -> Arc<ContactGeometry> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).unwrap();
    let tr = Track::new(uic60(), gauge, 1.0 / 40.0).unwrap();
    Arc::new(ContactGeometry::new(ws, tr).unwrap())
}

/// `n` >= 2 evenly spaced values from `a` to `b`.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}
