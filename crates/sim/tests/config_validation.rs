//! Configurations are checked wherever they come from (issue 11): JSON from `SimConfig::from_json`
//! (also behind `--config` and a results file's configuration) runs the Wheelset/Track
//! constructor checks, the table generation validates its configuration, the table size is
//! bounded, a non-axisymmetric wheelset is rejected, and the per-sample curvature-limited and
//! clamped flags reach the results and their file.
//!
//! Each rejected value is outside the range its constructor documents (cant: |tan| <= 0.2;
//! radius > 0; gauge finite in (0.3, 3) m); the error must name the field.

mod common;

use wheelrail_core::contact::ContactForces;
use wheelrail_core::units::Side;
use wheelrail_sim::model::State;
use wheelrail_sim::simulation::{generate_table, geometry};
use wheelrail_sim::{ContactMode, Results, SimConfig, SimError};

fn from_json_error(cfg: &SimConfig) -> String {
    SimConfig::from_json(&cfg.to_json())
        .expect_err("from_json must reject this configuration")
        .to_string()
}

#[test]
fn from_json_rejects_bad_wheelsets_and_tracks_by_name() {
    let good = common::straight_track();
    assert_eq!(SimConfig::from_json(&good.to_json()).unwrap(), good);

    let mut c = good.clone();
    c.track.cant = 5.0;
    let e = from_json_error(&c);
    assert!(e.contains("cant") && e.contains('5'), "{e}");

    let mut c = good.clone();
    c.wheelset.nominal_radius[1] = -0.46;
    let e = from_json_error(&c);
    assert!(e.contains("nominal_radius") && e.contains("-0.46"), "{e}");

    // JSON has no NaN: serde_json writes it as null, Python's json module as NaN; both are
    // rejected naming the field
    let mut c = good.clone();
    c.track.gauge = f64::NAN;
    let e = from_json_error(&c);
    assert!(e.contains("\"gauge\""), "{e}");
    let json = good.to_json().replace("\"gauge\":1.435", "\"gauge\":NaN");
    assert_ne!(json, good.to_json(), "the gauge is written as 1.435");
    let e = SimConfig::from_json(&json).unwrap_err().to_string();
    assert!(e.contains("\"gauge\""), "{e}");

    let mut c = good.clone();
    c.track.gauge = 0.1;
    assert!(from_json_error(&c).contains("gauge"));
    let mut c = good.clone();
    c.track.gauge_depth = -0.014;
    assert!(from_json_error(&c).contains("gauge_depth"));
    let mut c = good.clone();
    c.wheelset.flange_back_spacing = 30.0;
    assert!(from_json_error(&c).contains("flange_back_spacing"));
}

#[test]
fn a_non_axisymmetric_wheelset_is_rejected_with_the_reason() {
    let mut c = common::straight_track();
    c.body.izz = 700.0; // ixx = 656
    let e = c.validate().unwrap_err().to_string();
    assert!(e.contains("izz") && e.contains("axisymmetric"), "{e}");
    // a rounding-level difference (1e-12 relative, below the 1e-9 bound) is accepted
    let mut c = common::straight_track();
    c.body.izz = c.body.ixx * (1.0 + 1e-12);
    c.validate().unwrap();
}

#[test]
fn the_table_size_and_the_table_configuration_are_checked() {
    let mut c = common::straight_track();
    // each axis within its own bound, the product 1.1e6 above MAX_TABLE_NODES = 1e6
    c.table.ny = 100_000;
    c.table.nyaw = 11;
    let e = c.validate().unwrap_err().to_string();
    assert!(e.contains("ny * nyaw") && e.contains("1100000"), "{e}");

    // generate_table validates the configuration it is given (here: Ixx != Izz) before
    // any node is computed
    let good = common::straight_track();
    let geom = geometry(&good).unwrap();
    let mut bad = good.clone();
    bad.body.izz = 1.0;
    let e = generate_table(&geom, &bad, false).unwrap_err();
    assert!(matches!(e, SimError::Param(_)), "{e}");
    assert!(e.to_string().contains("izz"), "{e}");
}

#[test]
fn curvature_limited_and_clamped_flags_are_recorded_and_counted() {
    let cfg = common::straight_track();
    let mut res = Results::new(&cfg, ContactMode::Offline);
    let q = State::zeros();
    let mut st = ContactForces::default();
    res.push(0.0, &q, &st, 1.0, [0.0; 2]);
    st.curvature_limited[Side::Left.index()] = true;
    st.clamped = true;
    res.push(1.0, &q, &st, 1.0, [0.0; 2]);
    st.curvature_limited = [true, true];
    st.clamped = false;
    res.push(2.0, &q, &st, 1.0, [0.0; 2]);
    assert_eq!(
        res.curvature_limited,
        vec![[false, false], [false, true], [true, true]]
    );
    assert_eq!(res.clamped, vec![false, true, false]);
    assert_eq!(res.stats.curvature_limited_samples, 2);
    assert_eq!(res.stats.clamped_samples, 1);

    #[cfg(feature = "hdf5")]
    {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("flags.h5");
        res.save(&path).unwrap();
        let f = hdf5::File::open(&path).unwrap();
        let cl = f
            .dataset("curvature_limited")
            .unwrap()
            .read_2d::<f64>()
            .unwrap();
        assert_eq!(cl.shape(), &[3, 2]);
        assert_eq!(cl[[1, 1]], 1.0);
        assert_eq!(cl[[1, 0]], 0.0);
        let clamped = f.dataset("clamped").unwrap().read_raw::<f64>().unwrap();
        assert_eq!(clamped, vec![0.0, 1.0, 0.0]);
    }
}

#[test]
fn a_run_records_one_flag_row_per_sample() {
    let mut cfg = common::straight_track();
    cfg.initial.y = 0.002;
    let res = wheelrail_sim::simulate(&cfg, ContactMode::Online, 0.01, None).unwrap();
    assert_eq!(res.curvature_limited.len(), res.len());
    assert_eq!(res.clamped.len(), res.len());
    // on-line runs use no table, so no sample is clamped
    assert!(res.clamped.iter().all(|&c| !c));
    assert_eq!(res.stats.clamped_samples, 0);
    let limited = res
        .curvature_limited
        .iter()
        .filter(|c| c[0] || c[1])
        .count() as u64;
    assert_eq!(res.stats.curvature_limited_samples, limited);
}

#[test]
fn the_older_json_key_spin_loads_into_the_initial_pitch_rate() {
    // `initial.pitch_rate` was called `spin` before issue 12; old configuration files load
    let good = common::straight_track();
    let mut c = good.clone();
    c.initial.pitch_rate = Some(60.0);
    let new = c.to_json();
    assert!(new.contains("\"pitch_rate\":60.0"), "{new}");
    let old = new.replace("\"pitch_rate\":60.0", "\"spin\":60.0");
    assert_ne!(old, new);
    let loaded = SimConfig::from_json(&old).unwrap();
    assert_eq!(loaded.initial.pitch_rate, Some(60.0));
    assert_eq!(loaded, c);
    // out of range under either key: the error names the field
    let e = SimConfig::from_json(&old.replace("\"spin\":60.0", "\"spin\":1e9"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("initial.pitch_rate"), "{e}");
}

#[test]
fn the_results_mode_is_a_contact_mode_written_as_its_name() {
    // Results.mode is a ContactMode; JSON (and the HDF5 attribute, by name()) keep the strings
    let cfg = common::straight_track();
    for mode in ContactMode::ALL {
        let r = Results::new(&cfg, mode);
        assert_eq!(r.mode, mode);
        let v: serde_json::Value = serde_json::to_value(&r).unwrap();
        assert_eq!(v["mode"], mode.name());
        let back: Results = serde_json::from_value(v).unwrap();
        assert_eq!(back.mode, mode);
    }
}
