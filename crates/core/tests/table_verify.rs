//! Issue 11: a table is checked against the model it is used with, and its content is
//! checked when it is built or read.
//!
//! Expected values: the stored nodes of a freshly generated table must equal a cold
//! recomputation with the rigid solver to the solver's convergence (the achieved difference is
//! printed with `--nocapture`); the tampered tables below are off by far more than the
//! documented tolerances (1 um, 1e-5 rad), so each must be rejected with an error naming the
//! node and the quantity.

use std::sync::Arc;

use wheelrail_core::geometry::ContactGeometry;
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::table::{
    ContactTable, GenerateParams, NodeRecord, PointField, VERIFY_LENGTH_TOL,
};
use wheelrail_core::{Error, TableError};

#[path = "support/s1002_uic60.rs"]
mod s1002_uic60;
use s1002_uic60::{geometry, linspace};

fn table(geom: &Arc<ContactGeometry>) -> ContactTable {
    ContactTable::generate_rigid(
        geom,
        &linspace(-0.010, 0.010, 21),
        &linspace(-0.02, 0.02, 5),
        &GenerateParams::default(),
        &RigidParams::default(),
    )
    .unwrap()
}

/// The table with node (i, j) replaced by `f(node)` (rebuilt through `from_nodes`, which
/// applies the value checks).
fn tampered(
    t: &ContactTable,
    i: usize,
    j: usize,
    f: impl Fn(&mut NodeRecord),
) -> Result<ContactTable, Error> {
    let mut nodes = t.nodes().to_vec();
    let (_, nw) = t.shape();
    f(&mut nodes[i * nw + j]);
    ContactTable::from_nodes(
        t.y().to_vec(),
        t.yaw().to_vec(),
        nodes,
        t.meta().clone(),
        t.jump_threshold(),
    )
}

fn is_mismatch(e: &Error, words: &[&str]) -> bool {
    let msg = e.to_string();
    matches!(e, Error::Table(TableError::Mismatch(_))) && words.iter().all(|w| msg.contains(w))
}

#[test]
fn a_generated_table_verifies_against_its_own_geometry() {
    let geom = geometry(1.435);
    let t = table(&geom);
    t.verify(&geom).unwrap();
    // the achieved agreement of stored and cold-recomputed nodes, over every node
    let mut solver = RigidSolver::new(geom.clone(), &RigidParams::default()).unwrap();
    let (ny, nw) = t.shape();
    let mut worst: f64 = 0.0;
    for i in 0..ny {
        for j in 0..nw {
            let fresh = solver.solve(t.y()[i], t.yaw()[j]).unwrap();
            worst = worst.max((fresh.z - t.node(i, j).z).abs());
        }
    }
    println!(
        "stored vs recomputed z, worst over {} nodes: {worst:.3e} m",
        ny * nw
    );
    assert!(worst < 0.01 * VERIFY_LENGTH_TOL, "{worst}");
}

#[test]
fn a_table_for_another_gauge_is_rejected() {
    let t = table(&geometry(1.435));
    let e = t.verify(&geometry(1.437)).unwrap_err();
    assert!(is_mismatch(&e, &["model_json"]), "{e}");
}

#[test]
fn a_node_moved_by_ten_microns_is_rejected_naming_the_node() {
    let geom = geometry(1.435);
    let t = table(&geom);
    // the first corner is one of the recomputed nodes
    let bad = tampered(&t, 0, 0, |n| n.z += 1e-5).unwrap();
    let e = bad.verify(&geom).unwrap_err();
    assert!(is_mismatch(&e, &["z [m]", "y = -0.01"]), "{e}");
}

#[test]
fn a_point_off_the_profile_is_rejected() {
    let geom = geometry(1.435);
    let t = table(&geom);
    // an interior node (not recomputed): caught by the profile-range scan
    let bad = tampered(&t, 7, 2, |n| n.wheels[1].primary.values[0] = -0.5).unwrap();
    let e = bad.verify(&geom).unwrap_err();
    assert!(
        is_mismatch(&e, &["left s_wheel", "outside the profile's range"]),
        "{e}"
    );
}

#[test]
fn non_unit_normals_bad_radii_and_tilted_contacts_are_rejected_on_construction() {
    let t = table(&geometry(1.435));
    let off = PointField::Normal.offset();
    type Spoil = Box<dyn Fn(&mut NodeRecord)>;
    let cases: [(&str, Spoil); 3] = [
        (
            "right.normal",
            Box::new(move |n| n.wheels[0].primary.values[off] += 0.1),
        ),
        (
            "left.rolling_radius",
            Box::new(|n| n.wheels[1].primary.values[PointField::RollingRadius.offset()] = -0.46),
        ),
        (
            "right.contact_angle",
            Box::new(|n| n.wheels[0].primary.values[PointField::ContactAngle.offset()] = 1.6),
        ),
    ];
    for (name, f) in cases {
        let e = tampered(&t, 3, 1, f).unwrap_err();
        assert!(
            matches!(&e, Error::Table(TableError::Node { .. })) && e.to_string().contains(name),
            "{name}: {e}"
        );
    }
}
