//! Interpolation accuracy of an S1002/UIC60 1:40 contact table against direct rigid solves
//! (issue 5): off-node points (cell centres and quarter points) of every tread cell (both
//! contact angles <= 5° at the corners) away from jump cells.
//!
//! `cargo test` runs in debug mode, so the table here has the default table's cell size
//! (0.1 mm in y, 2 mrad in yaw, as 241 x 21 over ±12 mm x ±20 mrad) over the tread range only,
//! y = ±3 mm, yaw = ±4 mrad: the bilinear error depends on the cell size and the local
//! curvature of each field, so these cells are the default table's tread cells. The full
//! table's figures come from `cargo run --release -p wheelrail-core --example table_accuracy`
//! (measured there: s_wheel 6.2e-6 m, s_rail 6.5e-6 m, contact angle 2.2e-5 rad, rolling
//! radius 2.4e-7 m). The tolerances below are about twice those: an accuracy the hybrid
//! method relies on in tread contact (a contact position to ~10 µm, a rolling radius to
//! ~0.5 µm, i.e. about 1 % of the Δr of a 1 mm shift).

use std::sync::Arc;

use wheelrail_core::analysis::table_accuracy;
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::table::{ContactTable, GenerateParams, LookupCache};

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect();
    v[n - 1] = b;
    v
}

#[test]
fn tread_interpolation_error_of_a_default_spacing_table() {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).unwrap();
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0).unwrap();
    let geom = Arc::new(ContactGeometry::new(ws, tr).unwrap());
    let (y, yaw) = (linspace(-0.003, 0.003, 61), linspace(-0.004, 0.004, 5));
    let table = ContactTable::generate_rigid(
        &geom,
        &y,
        &yaw,
        &GenerateParams::default(),
        &RigidParams::default(),
    )
    .unwrap();
    let mut solver = RigidSolver::new(geom, &RigidParams::default()).unwrap();
    // nodes are reproduced exactly (the table stores the solver's own result there)
    let mut cache = LookupCache::new();
    for &(i, j) in &[(0, 0), (30, 2), (47, 4)] {
        let a = table.lookup(y[i], yaw[j], &mut cache).unwrap().contact;
        let b = solver.solve(y[i], yaw[j]).unwrap();
        for k in 0..2 {
            assert!((a.wheels[k].primary.s_wheel - b.wheels[k].primary.s_wheel).abs() < 1e-12);
        }
    }
    let acc = table_accuracy(&table, &mut solver, 5f64.to_radians()).unwrap();
    println!("{acc:?}");
    // most of the tread cells are compared (the tread jump near 0.23 mm and its neighbours
    // are left out, as are cells beyond 5°)
    assert!(acc.cells >= 150, "only {} cells compared", acc.cells);
    assert!(acc.s_wheel < 1.5e-5, "s_wheel error {:e} m", acc.s_wheel);
    assert!(acc.s_rail < 1.5e-5, "s_rail error {:e} m", acc.s_rail);
    assert!(
        acc.contact_angle < 5e-5,
        "contact angle error {:e} rad",
        acc.contact_angle
    );
    assert!(
        acc.rolling_radius < 5e-7,
        "rolling radius error {:e} m",
        acc.rolling_radius
    );
    assert!(
        acc.z < 2e-8 && acc.roll < 2e-8,
        "z {:e} m, roll {:e} rad",
        acc.z,
        acc.roll
    );
}
