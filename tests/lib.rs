//! Golden regression outputs of wheelrail: a few summary numbers of whole computations that
//! cross crates, stored under `tests/golden/*.json` and compared by `tests/tests/golden.rs`.
//!
//! These are **regression values**, copied from an earlier run of this code by the bless
//! command, not references: they catch an unintended change of a result, they do not say the
//! result is right (that is `python -m wheelrail.validate`'s job, against outside sources).
//! When a change of a result is intended, regenerate them and commit the diff with the reason:
//!
//! ```sh
//! cargo run -p wheelrail-tests --bin bless          # all files
//! cargo run -p wheelrail-tests --bin bless -- table # only tests/golden/table.json
//! ```
//!
//! Sets (one file each):
//! * `flange_climb`: the paper's flange-climb scenario (`scenario::flange_climb`, t ≤ 0.2 s)
//!   in the hybrid and online modes: jump time, peak left contact angle, peak z and its time,
//!   the hybrid-against-online differences and the hybrid's on-line share.
//! * `manchester`: the Manchester benchmark set-up with the benchmark's own profile files
//!   (`MBench_S1002_v3.prw`, `MBench_UIC60_v3.prr` from `../shared/data/profiles`): Δr, roll,
//!   contact angles and rolling radii at a few shifts away from the contact jumps, and the
//!   left wheel's jump locations.
//! * `table`: the default 241 x 21 contact table (y ±12 mm, yaw ±20 mrad) of the built-in
//!   S1002 / UIC60 1:40 pair: sampled node values and sums over all nodes.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use wheelrail_core::analysis::geometry_curves;
use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::profile::io::{read_rail_file, read_wheel_file};
use wheelrail_core::search::rigid::RigidParams;
use wheelrail_core::table::{ContactTable, GenerateParams};
use wheelrail_sim::simulation::{generate_table, geometry};
use wheelrail_sim::{ContactMode, Results, scenario, simulate};

/// One golden set: named values in SI units (m, rad, s, -).
pub type Values = BTreeMap<String, f64>;

/// The golden sets, by file stem.
pub const SETS: [&str; 3] = ["flange_climb", "manchester", "table"];

/// `tests/golden/` of this checkout.
pub fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("golden")
}

/// The shared reference data folder: `$WHEELRAIL_SHARED_DATA` or `../shared/data` next to
/// the repository.
pub fn shared_data() -> PathBuf {
    std::env::var_os("WHEELRAIL_SHARED_DATA").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data"),
        PathBuf::from,
    )
}

/// Computes one golden set by name (one of [`SETS`]).
pub fn compute(set: &str) -> Result<Values, String> {
    match set {
        "flange_climb" => flange_climb(),
        "manchester" => manchester(),
        "table" => table(),
        _ => Err(format!("unknown golden set {set:?}; valid: {SETS:?}")),
    }
}

/// Reads `tests/golden/<set>.json` (the `values` object).
pub fn load(set: &str) -> Result<Values, String> {
    let path = golden_dir().join(format!("{set}.json"));
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("{}: {e} (run the bless command)", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let obj = v["values"]
        .as_object()
        .ok_or_else(|| format!("{}: no \"values\" object", path.display()))?;
    obj.iter()
        .map(|(k, x)| {
            x.as_f64()
                .map(|f| (k.clone(), f))
                .ok_or_else(|| format!("{}: {k} is not a number", path.display()))
        })
        .collect()
}

/// Writes `tests/golden/<set>.json` with a header saying what it is and how it was made.
pub fn store(set: &str, values: &Values, made_from: &str) -> Result<PathBuf, String> {
    let path = golden_dir().join(format!("{set}.json"));
    let doc = serde_json::json!({
        "what": format!("golden REGRESSION values of set {set:?} (see tests/lib.rs): copied from \
                         a run of this code, not references"),
        "bless": "cargo run -p wheelrail-tests --bin bless",
        "made_from": made_from,
        "units": "SI (m, rad, s); counts and shares dimensionless",
        "values": values,
    });
    let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())? + "\n";
    std::fs::create_dir_all(golden_dir()).map_err(|e| e.to_string())?;
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

fn err<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> String + '_ {
    move |e| format!("{what}: {e}")
}

fn max_finite(v: impl Iterator<Item = f64>) -> f64 {
    v.filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max)
}

const LEFT: usize = 1;

/// The flange-climb summary (hybrid and online runs of `scenario::flange_climb`, t ≤ 0.2 s).
pub fn flange_climb() -> Result<Values, String> {
    let cfg = scenario::flange_climb().map_err(err("scenario"))?;
    let geom = geometry(&cfg).map_err(err("geometry"))?;
    let table = Arc::new(generate_table(&geom, &cfg, false).map_err(err("table"))?);
    let run = |m: ContactMode| -> Result<Results, String> {
        simulate(&cfg, m, 0.2, Some(table.clone())).map_err(err("simulate"))
    };
    let (h, o) = (run(ContactMode::Hybrid)?, run(ContactMode::Online)?);
    let mut v = Values::new();
    let jump = (0..h.len())
        .find(|&i| h.contact_angle[i][LEFT] > 30f64.to_radians())
        .map_or(f64::NAN, |i| h.t[i]);
    v.insert("hybrid_jump_time_s".into(), jump);
    let iz = (0..h.len())
        .max_by(|&a, &b| h.z[a].total_cmp(&h.z[b]))
        .ok_or("empty run")?;
    v.insert("hybrid_peak_z_m".into(), h.z[iz]);
    v.insert("hybrid_peak_z_time_s".into(), h.t[iz]);
    v.insert(
        "hybrid_peak_left_contact_angle_rad".into(),
        max_finite(h.contact_angle.iter().map(|a| a[LEFT])),
    );
    v.insert("hybrid_final_y_m".into(), *h.y.last().ok_or("empty run")?);
    v.insert("hybrid_final_z_m".into(), *h.z.last().ok_or("empty run")?);
    if h.len() != o.len() {
        return Err(format!("hybrid {} samples, online {}", h.len(), o.len()));
    }
    let n = h.len();
    v.insert(
        "hybrid_vs_online_max_abs_dy_m".into(),
        max_finite((0..n).map(|i| (h.y[i] - o.y[i]).abs())),
    );
    v.insert(
        "hybrid_vs_online_max_abs_dz_m".into(),
        max_finite((0..n).map(|i| (h.z[i] - o.z[i]).abs())),
    );
    v.insert("hybrid_online_share".into(), h.stats.online_share());
    v.insert("samples".into(), n as f64);
    Ok(v)
}

/// Shifts \[m\] of the Manchester geometry set, at least 0.2 mm from every contact jump of the
/// files' geometry (left-wheel jumps near 0.24, 5.0 and 6.3 mm).
pub const MANCHESTER_Y: [f64; 8] = [0.0, 1e-3, 2e-3, 3e-3, 4e-3, 5.5e-3, 7e-3, 9e-3];

/// The Manchester geometry (benchmark files, yaw 0).
pub fn manchester() -> Result<Values, String> {
    let dir = shared_data().join("profiles");
    let w = read_wheel_file(dir.join("MBench_S1002_v3.prw"), None, None)
        .map_err(err("MBench_S1002_v3.prw (shared data)"))?
        .with_flange_back(-0.070)
        .map_err(err("flange back"))?;
    let r = read_rail_file(dir.join("MBench_UIC60_v3.prr"), None, None)
        .map_err(err("MBench_UIC60_v3.prr (shared data)"))?;
    let ws = Wheelset::new(w, 0.46, 1.360).map_err(err("wheelset"))?;
    let tr = Track::new(r, 1.435, 0.0).map_err(err("track"))?; // the file is pre-canted
    let g = Arc::new(ContactGeometry::new(ws, tr).map_err(err("geometry"))?);
    let c = geometry_curves(&g, &MANCHESTER_Y, 0.0).map_err(err("curves"))?;
    let mut v = Values::new();
    for (i, y) in MANCHESTER_Y.iter().enumerate() {
        let k = format!("y{:04.1}mm", y * 1e3);
        v.insert(format!("{k}_delta_r_m"), c.delta_r[i]);
        v.insert(format!("{k}_roll_rad"), c.roll[i]);
        v.insert(format!("{k}_z_m"), c.z[i]);
        for (side, name) in [(0, "right"), (1, "left")] {
            v.insert(
                format!("{k}_{name}_contact_angle_rad"),
                c.contact_angle[side][i],
            );
            v.insert(
                format!("{k}_{name}_rolling_radius_m"),
                c.rolling_radius[side][i],
            );
        }
    }
    let fine: Vec<f64> = (0..=210).map(|i| i as f64 * 0.05e-3).collect();
    let cf = geometry_curves(&g, &fine, 0.0).map_err(err("curves"))?;
    for (j, jump) in cf.jumps[LEFT].iter().enumerate() {
        v.insert(format!("left_jump{j}_y_m"), jump.y);
        v.insert(
            format!("left_jump{j}_contact_angle_after_rad"),
            jump.contact_angle_after,
        );
    }
    v.insert("left_jumps".into(), cf.jumps[LEFT].len() as f64);
    Ok(v)
}

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let step = (b - a) / (n - 1) as f64;
    let mut v: Vec<f64> = (0..n).map(|i| i as f64 * step + a).collect();
    v[n - 1] = b;
    v
}

/// The default 241 x 21 table of the built-in S1002 / UIC60 1:40 pair (1435 / 1360 mm, r0
/// 460 mm): node samples and sums over all nodes.
pub fn table() -> Result<Values, String> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).map_err(err("wheelset"))?;
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0).map_err(err("track"))?;
    let g = Arc::new(ContactGeometry::new(ws, tr).map_err(err("geometry"))?);
    let (y, yaw) = (linspace(-0.012, 0.012, 241), linspace(-0.02, 0.02, 21));
    let t = ContactTable::generate_rigid(
        &g,
        &y,
        &yaw,
        &GenerateParams::default(),
        &RigidParams::default(),
    )
    .map_err(err("table"))?;
    let mut v = Values::new();
    v.insert("nodes".into(), t.nodes().len() as f64);
    let (mut sz, mut sroll, mut sangle, mut sr) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..y.len() {
        for j in 0..yaw.len() {
            let c = t.node_contact(i, j);
            sz += c.z;
            sroll += c.roll;
            for w in &c.wheels {
                sangle += w.primary.contact_angle;
                sr += w.primary.rolling_radius - 0.46;
            }
        }
    }
    v.insert("sum_z_m".into(), sz);
    v.insert("sum_roll_rad".into(), sroll);
    v.insert("sum_contact_angle_rad".into(), sangle);
    v.insert("sum_rolling_radius_minus_r0_m".into(), sr);
    // y = -10, -3, 0, 3, 6, 10 mm at yaw -20, 0, +10 mrad
    for &i in &[20usize, 90, 120, 150, 180, 220] {
        for &j in &[0usize, 10, 15] {
            let c = t.node_contact(i, j);
            let k = format!("y{:+.1}mm_yaw{:+.0}mrad", y[i] * 1e3, yaw[j] * 1e3);
            v.insert(format!("{k}_z_m"), c.z);
            v.insert(format!("{k}_roll_rad"), c.roll);
            for (side, name) in [(0, "right"), (1, "left")] {
                let p = &c.wheels[side].primary;
                v.insert(format!("{k}_{name}_contact_angle_rad"), p.contact_angle);
                v.insert(format!("{k}_{name}_rolling_radius_m"), p.rolling_radius);
                v.insert(format!("{k}_{name}_s_wheel_m"), p.s_wheel);
            }
        }
    }
    Ok(v)
}
