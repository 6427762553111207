//! Criterion benchmarks of wheelrail's hot paths; see `contact.rs`.
//!
//! This library holds the set-up the benchmarks share: the Manchester geometry, the
//! configurations, contact tables, and states taken from real runs, so that every benchmark
//! is fed the inputs a simulation would give it.

use std::sync::Arc;

use wheelrail_core::geometry::{ContactGeometry, Track, Wheelset};
use wheelrail_core::profile::builtin::{s1002, uic60};
use wheelrail_core::table::ContactTable;
use wheelrail_sim::model::State;
use wheelrail_sim::simulation::Simulation;
use wheelrail_sim::{ContactMode, SimConfig, TableSpec, generate_table, geometry, scenario};

/// The Manchester benchmark wheelset and track: S1002 wheels (r0 = 0.46 m, flange back
/// spacing 1.360 m) on UIC60 rails canted 1:40 at 1.435 m gauge.
pub fn manchester_geometry() -> Arc<ContactGeometry> {
    let ws = Wheelset::new(s1002(), 0.46, 1.360).expect("wheelset");
    let tr = Track::new(uic60(), 1.435, 1.0 / 40.0).expect("track");
    Arc::new(ContactGeometry::new(ws, tr).expect("geometry"))
}

/// The flange-climb configuration (mass, suspension, load, speed 6 m/s, friction 0.6, FASTSIM
/// 10x10, RK4 at 0.1 ms) on the straight Manchester track with no rail offsets, the default
/// 241 x 21 table (y = ±12 mm, yaw = ±20 mrad), starting from rest at y = 2 mm: the wheelset
/// runs on its treads (contact angles 0.7 and 4.5 deg, below the 5 deg switching threshold).
pub fn manchester_config() -> SimConfig {
    let mut cfg = scenario::flange_climb().expect("scenario");
    cfg.name = "manchester_tread".into();
    cfg.description = "S1002/UIC60 1:40, 1435/1360 mm, r0 = 0.46 m, straight track, \
                       flange-climb wheelset and suspension, y0 = 2 mm"
        .into();
    let g = manchester_geometry();
    cfg.wheelset = g.wheelset.clone();
    cfg.track = g.track.clone();
    cfg.table = TableSpec {
        y_min: -0.012,
        y_max: 0.012,
        ny: 241,
        yaw_max: 0.02,
        nyaw: 21,
    };
    cfg.initial.y = 0.002;
    cfg
}

/// The contact table of `cfg` (generated in parallel, no progress bar).
pub fn table(cfg: &SimConfig) -> Arc<ContactTable> {
    let geom = geometry(cfg).expect("geometry");
    Arc::new(generate_table(&geom, cfg, false).expect("table"))
}

/// The states after every step of an on-line run of `cfg` between `t_from` and `t_to` \[s\]
/// (the on-line mode is the reference trajectory).
pub fn run_states(cfg: &SimConfig, t_from: f64, t_to: f64) -> Vec<State> {
    let geom = geometry(cfg).expect("geometry");
    let mut sim = Simulation::new(cfg, ContactMode::Online, geom, None).expect("simulation");
    let mut states = Vec::new();
    while sim.t < t_to - 1e-12 {
        sim.step(t_to).expect("step");
        if sim.t >= t_from - 1e-12 {
            states.push(sim.q);
        }
    }
    states
}

/// A simulation of `cfg` in `mode` advanced to `t` \[s\] (a checkpoint to restart from).
pub fn simulation_at(
    cfg: &SimConfig,
    mode: ContactMode,
    table: &Arc<ContactTable>,
    t: f64,
) -> Simulation {
    let geom = geometry(cfg).expect("geometry");
    let table = mode.uses_table().then(|| table.clone());
    let mut sim = Simulation::new(cfg, mode, geom, table).expect("simulation");
    while sim.t < t - 1e-12 {
        sim.step(t).expect("step");
    }
    sim
}

/// Walks a slice forward and back (0, 1, ..., n-1, n-2, ..., 0, 1, ...), so that every input
/// differs a little from the one before, as along a trajectory, with no jump at the ends.
#[derive(Clone, Debug)]
pub struct PingPong<'a, T> {
    items: &'a [T],
    i: usize,
    forward: bool,
}

impl<'a, T> PingPong<'a, T> {
    /// Starts at the first item; `items` must not be empty.
    pub fn new(items: &'a [T]) -> Self {
        assert!(!items.is_empty(), "nothing to walk");
        Self {
            items,
            i: 0,
            forward: true,
        }
    }

    /// The next item.
    #[inline]
    #[allow(clippy::should_implement_trait)] // never ends, unlike an Iterator's contract suggests
    pub fn next(&mut self) -> &'a T {
        let n = self.items.len();
        let item = &self.items[self.i];
        if n > 1 {
            if self.forward && self.i + 1 == n {
                self.forward = false;
            } else if !self.forward && self.i == 0 {
                self.forward = true;
            }
            if self.forward {
                self.i += 1;
            } else {
                self.i -= 1;
            }
        }
        item
    }
}
