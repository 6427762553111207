//! Bad configurations are refused before a run starts, with an error naming the value.

use std::sync::Arc;

use wheelrail_sim::integrate::Integrator;
use wheelrail_sim::simulation::{Simulation, generate_table, geometry};
use wheelrail_sim::{ContactMode, SimError, scenario, simulate};

fn msg(e: SimError) -> String {
    e.to_string()
}

#[test]
fn bad_steps_masses_and_modes_are_refused() {
    let base = scenario::flange_climb().unwrap();
    let mut c = base.clone();
    c.integrator = Integrator::Rk4 { dt: 0.0 };
    assert!(msg(simulate(&c, ContactMode::Online, 0.1, None).unwrap_err()).contains("dt"));
    let mut c = base.clone();
    c.integrator = Integrator::Rk4 { dt: -1e-4 };
    assert!(simulate(&c, ContactMode::Online, 0.1, None).is_err());
    assert!(msg(simulate(&base, ContactMode::Online, 0.0, None).unwrap_err()).contains("t_end"));
    assert!(simulate(&base, ContactMode::Online, f64::NAN, None).is_err());
    for (name, f) in [
        (
            "mass",
            (|c: &mut wheelrail_sim::SimConfig| c.body.mass = 0.0) as fn(&mut _),
        ),
        ("ixx", |c| c.body.ixx = -1.0),
        ("iyy", |c| c.body.iyy = f64::NAN),
        ("izz", |c| c.body.izz = 0.0),
        ("speed", |c| c.speed = -3.0),
        ("friction", |c| c.contact.friction = -0.1),
        ("kx", |c| c.suspension.kx = -1.0),
    ] {
        let mut c = base.clone();
        f(&mut c);
        let e = msg(simulate(&c, ContactMode::Online, 0.1, None).unwrap_err());
        assert!(e.contains(name), "{name}: {e}");
    }
    let e = "sideways".parse::<ContactMode>().unwrap_err();
    assert!(msg(e.into()).contains("sideways"));
    assert_eq!(
        "Hybrid".parse::<ContactMode>().unwrap(),
        ContactMode::Hybrid
    );
}

#[test]
fn a_table_of_another_model_is_refused() {
    let cfg = scenario::flange_climb().unwrap();
    let mut other = cfg.clone();
    other.track.gauge = 1.070;
    other.table.ny = 11;
    other.table.nyaw = 3;
    let geom_other = geometry(&other).unwrap();
    let table = Arc::new(generate_table(&geom_other, &other, false).unwrap());
    let geom = geometry(&cfg).unwrap();
    let e = Simulation::new(&cfg, ContactMode::Hybrid, geom.clone(), Some(table)).unwrap_err();
    assert!(matches!(e, SimError::TableMismatch(_)), "{e}");
    let e = Simulation::new(&cfg, ContactMode::Offline, geom, None).unwrap_err();
    assert!(msg(e).contains("needs a contact table"));
}
