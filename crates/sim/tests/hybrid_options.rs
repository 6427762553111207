//! The hybrid's switching rule at a real pose, the string options (`switching`, `seeding`,
//! `table_exit`) and their serde defaults, and the table-exit policy.
//!
//! Geometry: the Manchester track (S1002/UIC60 1:40, 1435/1360 mm, r0 = 0.46 m), where the
//! left wheel's contact jumps from the tread to the flange root near y = +6 mm (Manchester
//! benchmark, /work/shared/data/profiles.md); at y = +9 mm the left wheel is on its flange and
//! the right on its tread (checked on the table's own contact angles below, not assumed).

mod common;

use std::sync::Arc;

use wheelrail_core::contact::{ContactForces, WheelsetContact, hybrid_online};
use wheelrail_core::units::Side;
use wheelrail_sim::config::{Seeding, Switching, TableExit};
use wheelrail_sim::model::{self, State, idx};
use wheelrail_sim::simulation::{generate_table, geometry};
use wheelrail_sim::{ContactMode, SimConfig, SimError};

fn cfg() -> SimConfig {
    let mut cfg = common::straight_track();
    cfg.table.y_min = -0.010;
    cfg.table.y_max = 0.010;
    cfg.table.ny = 101;
    cfg.table.yaw_max = 0.0;
    cfg.table.nyaw = 1;
    cfg
}

/// The state at the table's rigid pose for (y, yaw = 0), pressed down by `dz` \[m\].
fn rigid_state(table: &wheelrail_core::table::ContactTable, y: f64, dz: f64) -> State {
    let lk = table.lookup_simple(y, 0.0).unwrap();
    let mut q = State::zeros();
    q[idx::Y] = y;
    q[idx::Z] = lk.contact.z - dz;
    q[idx::ROLL] = lk.contact.roll;
    q[idx::VX] = 6.0;
    q[idx::PITCH_RATE] = -6.0 / 0.46;
    q
}

#[test]
fn at_a_left_flange_pose_only_the_left_wheel_goes_online() {
    let mut cfg = cfg();
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let lk = table.lookup_simple(0.009, 0.0).unwrap();
    let angle = |s: Side| {
        lk.contact.wheels[s.index()]
            .primary
            .contact_angle
            .to_degrees()
    };
    // the pose is what the test says: left on its flange, right on its tread, no second
    // point near on the right
    assert!(
        angle(Side::Left) > 20.0,
        "left at {} deg",
        angle(Side::Left)
    );
    assert!(
        angle(Side::Right).abs() < 5.0,
        "right at {} deg",
        angle(Side::Right)
    );
    assert!(lk.contact.wheels[0].second_gap() > 0.5e-3);
    assert!(!lk.jump[0] && !lk.clamped);
    let (z, roll) = (lk.contact.z, lk.contact.roll);
    let mut p = cfg.contact.hybrid;
    assert_eq!(
        p.switching,
        Switching::Wheel,
        "the paper's rule is the default"
    );
    assert_eq!(hybrid_online(&lk, z, roll, &p), [false, true]);
    p.switching = Switching::Wheelset;
    assert_eq!(hybrid_online(&lk, z, roll, &p), [true, true]);

    // and through the contact model, at the rigid pose pressed by 20 um (both wheels loaded)
    let q = rigid_state(&table, 0.009, 20e-6);
    for (switching, expected) in [
        (Switching::Wheel, [false, true]),
        (Switching::Wheelset, [true, true]),
    ] {
        cfg.contact.hybrid.switching = switching;
        let mut m = WheelsetContact::new(
            ContactMode::Hybrid,
            geom.clone(),
            Some(table.clone()),
            &cfg.contact,
        )
        .unwrap();
        let mut out = ContactForces::default();
        m.evaluate(&model::pose(&q), &model::velocity(&q), &mut out)
            .unwrap();
        assert_eq!(out.online, expected, "{switching:?}");
        assert!(
            out.wheels.iter().all(|w| !w.is_empty()),
            "both wheels loaded"
        );
        assert_eq!(m.stats().online_per_wheel, [expected[0] as u64, 1]);
    }
}

#[test]
fn table_exit_clamps_with_a_flag_or_stops_with_the_pose_and_range() {
    let mut cfg = cfg();
    let geom = geometry(&cfg).unwrap();
    let table = Arc::new(generate_table(&geom, &cfg, false).unwrap());
    let inside = rigid_state(&table, 0.002, 20e-6);
    // 11 mm: 1 mm beyond the table's 10 mm edge
    let mut outside = rigid_state(&table, 0.0099, 20e-6);
    outside[1] = 0.011;
    for mode in [ContactMode::Offline, ContactMode::Hybrid] {
        // clamp (the default): values from the edge, flagged
        assert_eq!(cfg.contact.table_exit, TableExit::Clamp);
        let mut m =
            WheelsetContact::new(mode, geom.clone(), Some(table.clone()), &cfg.contact).unwrap();
        let mut out = ContactForces::default();
        for (q, clamped) in [(&inside, false), (&outside, true), (&inside, false)] {
            m.evaluate(&model::pose(q), &model::velocity(q), &mut out)
                .unwrap();
            assert_eq!(out.clamped, clamped, "{mode:?} at y = {}", q[idx::Y]);
        }
        // error: a named error with the pose and the table's range
        cfg.contact.table_exit = TableExit::Error;
        let mut m =
            WheelsetContact::new(mode, geom.clone(), Some(table.clone()), &cfg.contact).unwrap();
        m.evaluate(&model::pose(&inside), &model::velocity(&inside), &mut out)
            .unwrap();
        assert!(!out.clamped);
        let e = m
            .evaluate(&model::pose(&outside), &model::velocity(&outside), &mut out)
            .unwrap_err();
        // the element's error has no time; the run adds it
        assert!(
            matches!(
                e,
                wheelrail_core::Error::Element(wheelrail_core::ElementError::OutsideTable { .. })
            ),
            "{e}"
        );
        let e = SimError::from_contact(0.25, e);
        match &e {
            SimError::OutsideTable {
                time,
                y,
                yaw,
                y_min,
                y_max,
                yaw_min,
                yaw_max,
            } => {
                assert_eq!((*time, *y, *yaw), (0.25, 0.011, 0.0));
                // the table's own axis ends (-10 mm and +10 mm up to round-off)
                let ys = table.y();
                assert_eq!((*y_min, *y_max), (ys[0], ys[ys.len() - 1]));
                assert!((y_min + 0.010).abs() < 1e-15 && (y_max - 0.010).abs() < 1e-15);
                assert_eq!((*yaw_min, *yaw_max), (0.0, 0.0));
            }
            other => panic!("expected OutsideTable, got {other:?}"),
        }
        let msg = e.to_string();
        assert!(
            msg.contains("y = 0.011") && msg.contains("outside the contact table"),
            "{msg}"
        );
        cfg.contact.table_exit = TableExit::Clamp;
    }
}

#[test]
fn options_parse_name_their_valid_values_and_default_in_old_json() {
    assert_eq!("wheel".parse::<Switching>().unwrap(), Switching::Wheel);
    assert_eq!(
        " WheelSet".parse::<Switching>().unwrap(),
        Switching::Wheelset
    );
    assert_eq!("table".parse::<Seeding>().unwrap(), Seeding::Table);
    assert_eq!("previous".parse::<Seeding>().unwrap(), Seeding::Previous);
    assert_eq!("clamp".parse::<TableExit>().unwrap(), TableExit::Clamp);
    assert_eq!("error".parse::<TableExit>().unwrap(), TableExit::Error);
    for (e, option, valid) in [
        (
            "axle".parse::<Switching>().unwrap_err(),
            "switching",
            "\"wheelset\"",
        ),
        (
            "next".parse::<Seeding>().unwrap_err(),
            "seeding",
            "\"previous\"",
        ),
        (
            "wrap".parse::<TableExit>().unwrap_err(),
            "table_exit",
            "\"error\"",
        ),
    ] {
        let msg = e.to_string();
        assert!(e.option == option, "{e:?}");
        assert!(msg.contains(option) && msg.contains(valid), "{msg}");
    }
    // a configuration written before these options existed loads with the defaults
    let cfg = wheelrail_sim::scenario::flange_climb().unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&cfg.to_json()).unwrap();
    let contact = v["contact"].as_object_mut().unwrap();
    assert!(contact.remove("table_exit").is_some());
    let hybrid = contact["hybrid"].as_object_mut().unwrap();
    for key in ["switching", "seeding", "tread_newton"] {
        assert!(hybrid.remove(key).is_some(), "{key}");
    }
    let old = SimConfig::from_json(&v.to_string()).unwrap();
    assert_eq!(old, cfg);
    assert_eq!(old.contact.hybrid.switching, Switching::Wheel);
    assert_eq!(old.contact.hybrid.seeding, Seeding::Table);
    assert!(old.contact.hybrid.tread_newton);
    assert_eq!(old.contact.table_exit, TableExit::Clamp);
    // and the names round-trip through JSON in lower case
    let json = cfg.to_json();
    assert!(json.contains("\"switching\":\"wheel\"") && json.contains("\"table_exit\":\"clamp\""));
}
