//! The track alignment (`geometry::alignment`, issue 13): hostile segments and queries give
//! `Ok` with finite values or a named error, never a panic; heading and position are
//! continuous across every join (the joins of random valid alignments); a query allocates
//! nothing. The analytic checks (clothoid against its series, the arc against its circle,
//! the balanced cant) are the module's unit tests.

use proptest::prelude::*;

use wheelrail_core::AlignmentError;
use wheelrail_core::geometry::alignment::{MAX_CANT, MIN_RADIUS};
use wheelrail_core::geometry::{Alignment, CurveDirection, Segment};

#[path = "support/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::count_allocs;

fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            0.0,
            -0.0,
            5e-324,
            -1.0,
            1e7,
            1e8,
        ]),
        1 => any::<f64>(),
        3 => 0.0..2000.0f64,
        1 => 0.0..0.3f64,
    ]
}

fn direction() -> impl Strategy<Value = CurveDirection> {
    prop_oneof![Just(CurveDirection::Left), Just(CurveDirection::Right)]
}

fn hostile_segment() -> impl Strategy<Value = Segment> {
    prop_oneof![
        hostile().prop_map(|length| Segment::Straight { length }),
        (hostile(), hostile(), direction(), hostile()).prop_map(
            |(length, radius, direction, cant_angle)| Segment::Arc {
                length,
                radius,
                direction,
                cant_angle
            }
        ),
        hostile().prop_map(|length| Segment::Transition { length }),
    ]
}

/// A valid alignment: straights and arcs of one cant joined by transitions where the cant
/// changes, lengths 1-500 m, radii from MIN_RADIUS to 10 km.
fn valid_segments() -> impl Strategy<Value = Vec<Segment>> {
    prop::collection::vec(
        (
            1.0..500.0f64,
            prop::option::of((MIN_RADIUS..1e4f64, direction(), 0.0..MAX_CANT)),
            1.0..200.0f64,
        ),
        1..8,
    )
    .prop_map(|parts| {
        let mut segs = Vec::new();
        for (length, arc, transition) in parts {
            segs.push(Segment::Transition { length: transition });
            segs.push(match arc {
                None => Segment::Straight { length },
                Some((radius, direction, cant_angle)) => Segment::Arc {
                    length,
                    radius,
                    direction,
                    cant_angle,
                },
            });
        }
        segs
    })
}

fn check_point(al: &Alignment, s: f64) -> Result<(), TestCaseError> {
    match al.at(s) {
        Ok(p) => {
            prop_assert!(p.curvature.is_finite() && p.curvature.abs() <= 1.0 / MIN_RADIUS);
            prop_assert!(p.cant_angle.is_finite() && p.cant_angle.abs() <= MAX_CANT);
            prop_assert!(p.heading.is_finite() && p.curvature_rate.is_finite());
            prop_assert!(p.position.iter().all(|v| v.is_finite()));
        }
        Err(AlignmentError::Outside { .. }) => {}
        Err(e) => prop_assert!(false, "unexpected error {e}"),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn hostile_segments_are_built_or_named(
        segs in prop::collection::vec(hostile_segment(), 0..6),
        queries in prop::collection::vec(hostile(), 4),
    ) {
        match Alignment::from_segments(&segs) {
            Ok(al) => {
                for s in queries {
                    check_point(&al, s)?;
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    #[test]
    fn hostile_curves_are_built_or_named(
        radius in hostile(), cant in hostile(), transition in hostile(), entry in hostile(),
        arc in hostile(), dir in direction(), s in hostile(),
    ) {
        if let Ok(al) = Alignment::curve(radius, cant, transition, entry, arc, dir) {
            check_point(&al, s)?;
        }
    }

    #[test]
    fn heading_and_position_are_continuous_at_every_join(segs in valid_segments()) {
        let al = Alignment::from_segments(&segs).unwrap();
        let starts: Vec<f64> = al.segment_starts().collect();
        let h = 1e-7;
        for &s in &starts[1..] {
            let (a, b) = (al.at(s - h).unwrap(), al.at(s).unwrap());
            // over h the heading turns by at most |kappa| h and the cant by |dc/ds| h; the
            // point moves by h (round-off: 1e-15 of s and of the heading)
            let turn = a.curvature.abs().max(b.curvature.abs()) * h;
            let eps = 1e-14 * (1.0 + s) + 1e-14 * a.heading.abs();
            prop_assert!((a.heading - b.heading).abs() <= turn + eps, "heading at {s}");
            let d = (a.position[0] - b.position[0]).hypot(a.position[1] - b.position[1]);
            prop_assert!((d - h).abs() <= 1e-3 * h + eps, "position at {s}: {d}");
            // (s - h - s0 carries the round-off of s, 1e-16 s, times the rate <= 0.2 rad/m)
            let ramp = a.cant_rate.abs().max(b.cant_rate.abs()) * h;
            let c_eps = 1e-15 * (1.0 + s);
            prop_assert!((a.cant_angle - b.cant_angle).abs() <= ramp + c_eps, "cant at {s}");
        }
    }
}

#[test]
fn queries_allocate_nothing() {
    let al = Alignment::curve(300.0, 0.1, 80.0, 50.0, 500.0, CurveDirection::Left).unwrap();
    let (sum, n) = count_allocs(|| {
        let mut sum = 0.0;
        for i in 0..2000 {
            let p = al.at(i as f64 * 0.5).unwrap();
            sum += p.position[1] + p.cant_angle;
        }
        sum
    });
    assert_eq!(n, 0, "{n} allocations in 2000 queries");
    assert!(sum.is_finite());
}
