//! The paper's flange-climb example in every contact mode, with a summary (the Rust side of
//! `examples/flange_climb.py`).
//!
//! `cargo run --release -p wheelrail-sim --example flange_climb -- [T_END] [--speed V]
//! [--friction MU] [--tip-offset M]`: the last three change the scenario's tuned values
//! ([`wheelrail_sim::scenario::FlangeClimbParams`]) to study variants.

use std::sync::Arc;
use std::time::Instant;

use wheelrail_sim::scenario::{FlangeClimbParams, flange_climb_with};
use wheelrail_sim::{ContactMode, Results, generate_table, geometry, simulate};

const LEFT: usize = 1;

fn max_finite(v: impl Iterator<Item = f64>) -> f64 {
    v.filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max)
}

fn summary(res: &Results) {
    let jump = (0..res.len())
        .find(|&i| res.contact_angle[i][LEFT] > 30f64.to_radians())
        .map(|i| res.t[i]);
    let (i_zmax, _) = res
        .z
        .iter()
        .enumerate()
        .fold((0, f64::MIN), |b, (i, &z)| if z > b.1 { (i, z) } else { b });
    println!(
        "{:8} jump {:>8} | peak z {:5.2} mm at {:.4} s | max angle {:4.1} deg | max L/V {:.3} | \
         max pen {:.3} mm (true overlap {:.3}) | wall {:.4} s | on-line share {:.2}",
        res.mode.name(),
        jump.map_or("none".into(), |t| format!("{t:.4} s")),
        res.z[i_zmax] * 1e3,
        res.t[i_zmax],
        max_finite(res.contact_angle.iter().map(|a| a[LEFT])).to_degrees(),
        max_finite(res.lv.iter().map(|v| v[LEFT])),
        max_finite(res.penetration.iter().map(|p| p[LEFT])) * 1e3,
        max_finite(res.true_penetration.iter().map(|p| p[LEFT])) * 1e3,
        res.stats.wall_time,
        res.stats.online_share(),
    );
}

fn parse_args() -> (f64, FlangeClimbParams) {
    let mut p = FlangeClimbParams::default();
    let mut t_end = 0.2;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| -> f64 {
            args.next()
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("{name} needs a number"))
        };
        match a.as_str() {
            "--speed" => p.speed = value("--speed"),
            "--friction" => p.friction = value("--friction"),
            "--tip-offset" => p.tip_offset = value("--tip-offset"),
            other => t_end = other.parse().expect("T_END must be a number [s]"),
        }
    }
    (t_end, p)
}

fn main() {
    let (t_end, params) = parse_args();
    let cfg = flange_climb_with(&params).expect("scenario");
    let geom = geometry(&cfg).expect("geometry");
    let t0 = Instant::now();
    let table = Arc::new(generate_table(&geom, &cfg, true).expect("table"));
    println!("{params:?}");
    println!(
        "table {:?} in {:.2} s",
        table.shape(),
        t0.elapsed().as_secs_f64()
    );
    let runs: Vec<Results> = [
        ContactMode::Hybrid,
        ContactMode::Offline,
        ContactMode::Online,
    ]
    .into_iter()
    .map(|mode| simulate(&cfg, mode, t_end, Some(table.clone())).expect("run"))
    .collect();
    runs.iter().for_each(summary);
    let (h, o) = (&runs[0], &runs[2]);
    let dy = max_finite((0..h.len()).map(|i| (h.y[i] - o.y[i]).abs()));
    let dz = max_finite((0..h.len()).map(|i| (h.z[i] - o.z[i]).abs()));
    println!(
        "hybrid vs online: max |dy| {:.4} mm, max |dz| {:.4} mm",
        dy * 1e3,
        dz * 1e3
    );
}
