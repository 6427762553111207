//! Interpolation error and generation time of the default S1002/UIC60 contact table
//! (issue 5): 241 x 21 nodes over y = ±12 mm, yaw = ±20 mrad; S1002 wheels (r0 = 460 mm,
//! flange back spacing 1360 mm) on UIC60 rails canted 1:40, gauge 1435 mm.
//!
//! ```text
//! cargo run --release -p wheelrail-core --example table_accuracy                  # all cores
//! RAYON_NUM_THREADS=1 cargo run --release -p wheelrail-core --example table_accuracy
//! ```
//! Prints the generation time (with the thread count), the jump cells, and the largest
//! differences between table lookups and direct rigid solves at off-node points (cell centres
//! and quarter points) of every tread cell (both contact angles <= 5 degrees at the corners)
//! away from jump cells.

use std::sync::Arc;
use std::time::Instant;

use wheelrail_core::analysis::table_accuracy;
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::search::rigid::{RigidParams, RigidSolver};
use wheelrail_core::table::{ContactTable, GenerateParams};
use wheelrail_core::units::Side;

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect();
    v[n - 1] = b;
    v
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360)?;
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0)?;
    let geom = Arc::new(ContactGeometry::new(ws, tr)?);
    let (y, yaw) = (linspace(-0.012, 0.012, 241), linspace(-0.02, 0.02, 21));
    let t0 = Instant::now();
    let table = ContactTable::generate_rigid(
        &geom,
        &y,
        &yaw,
        &GenerateParams::default(),
        &RigidParams::default(),
    )?;
    let gen_time = t0.elapsed();
    println!(
        "table 241 x 21 generated in {:.3} s on {} rayon thread(s)",
        gen_time.as_secs_f64(),
        rayon::current_num_threads()
    );
    println!(
        "jump cells: right {}, left {} (of {} x {})",
        table.jump_cell_count(Side::Right),
        table.jump_cell_count(Side::Left),
        table.cell_shape().0,
        table.cell_shape().1
    );
    let mut solver = RigidSolver::new(geom, &RigidParams::default())?;
    for (label, limit) in [
        (
            "tread cells (both contact angles <= 5 deg at the corners)",
            5f64.to_radians(),
        ),
        (
            "all cells (any contact angle, flange included)",
            std::f64::consts::FRAC_PI_2,
        ),
    ] {
        let t1 = Instant::now();
        let acc = table_accuracy(&table, &mut solver, limit)?;
        println!(
            "interpolation error vs direct rigid solves in {label}, away from jump cells: \
             {} points in {} cells ({:.2} s)",
            acc.points,
            acc.cells,
            t1.elapsed().as_secs_f64()
        );
        println!(
            "  contact position on the wheel  max |d s_wheel|        = {:.3e} m (at y = {:.4} mm, yaw = {:.1} mrad)",
            acc.s_wheel,
            acc.worst_s_wheel_at.0 * 1e3,
            acc.worst_s_wheel_at.1 * 1e3
        );
        println!(
            "  contact position on the rail   max |d s_rail|         = {:.3e} m",
            acc.s_rail
        );
        println!(
            "  contact angle                  max |d contact_angle|  = {:.3e} rad",
            acc.contact_angle
        );
        println!(
            "  rolling radius                 max |d rolling_radius| = {:.3e} m",
            acc.rolling_radius
        );
        println!(
            "  wheelset z                     max |d z|              = {:.3e} m",
            acc.z
        );
        println!(
            "  wheelset roll                  max |d roll|           = {:.3e} rad",
            acc.roll
        );
    }
    Ok(())
}
