//! Normal contact force law (Sugiyama & Suda 2009, Eq. 7) with a choice of damping.
//!
//! The paper writes the force on the wheel along the normal as
//! $F_n = -K\delta^{3/2} - D\dot\delta$ in its own sign convention; here the force is
//! reported as the **magnitude of the compressive normal force on the wheel** (pushing it away
//! from the rail along the contact normal), so
//! $$N = \max\bigl(0,\; K\delta^{3/2} + D(\delta)\,\dot\delta\bigr)\quad (\delta > 0),\qquad N = 0\quad(\delta \le 0),$$
//! with δ the penetration (+ overlap) and K the Hertz constant of
//! [`HertzShape::hertz_constant`](crate::HertzShape::hertz_constant).
//! The force is never negative (no adhesion: when the damping term would pull, the bodies
//! separate with zero force) and is zero when the bodies are apart.
//!
//! # Damping models
//! * [`Damping::None`]: pure Hertz.
//! * [`Damping::Constant`]: $D$ constant (the paper's Eq. 7). Simple, but the force jumps from 0
//!   to $D\dot\delta$ at first touch, and at separation the clipping at 0 hides a tensile
//!   demand; use it for small vibrations about a loaded state.
//! * [`Damping::HuntCrossley`]: $D = \chi K \delta^{3/2}$, i.e. $N = K\delta^{3/2}(1 + \chi\dot\delta)$
//!   (Hunt & Crossley 1975, *J. Appl. Mech.* 42, 440-445). The force starts from zero at first
//!   touch and the damping grows with the contact, which is what an impact (flange strike)
//!   needs. χ [s/m] can be set from a coefficient of restitution $e$ and the impact speed
//!   $v_0$ with Lankarani & Nikravesh's (1990, *J. Mech. Des.* 112, 369-376)
//!   $\chi = 3(1-e^2)/(4 v_0)$: [`Damping::hunt_crossley_from_restitution`].

use serde::{Deserialize, Serialize};

use crate::error::{Result, ensure_finite, ensure_non_negative, ensure_param, ensure_positive};

/// Damping term of the normal force law.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case")]
pub enum Damping {
    /// No damping: N = K δ^1.5.
    #[default]
    None,
    /// Constant damping coefficient: N = K δ^1.5 + D dδ/dt.
    Constant {
        /// Damping coefficient D [N s/m], e.g. 1e5.
        coefficient: f64,
    },
    /// Hunt-Crossley: N = K δ^1.5 (1 + χ dδ/dt).
    HuntCrossley {
        /// Damping factor χ [s/m], e.g. 0.2.
        factor: f64,
    },
}

impl Damping {
    /// Hunt-Crossley damping from a coefficient of restitution e [-] in (0, 1] and the
    /// approach speed at impact v0 [m/s] > 0 (Lankarani & Nikravesh 1990):
    /// χ = 3 (1 - e²) / (4 v0).
    ///
    /// The relation is derived for e close to 1 and gives too little damping below: an
    /// isolated Hertz impact with this χ rebounds with e = 0.85 when 0.8 is asked and 0.67
    /// when 0.2 is asked (the test `restitution_of_an_isolated_impact` measures it). For
    /// e below about 0.9 use [`hunt_crossley_flores`](Self::hunt_crossley_flores).
    pub fn hunt_crossley_from_restitution(restitution: f64, impact_speed: f64) -> Result<Self> {
        ensure_param(
            restitution.is_finite() && restitution > 0.0 && restitution <= 1.0,
            "restitution",
            restitution,
            "a value in (0, 1]",
        )?;
        ensure_positive("impact_speed", impact_speed)?;
        let factor = 3.0 * (1.0 - restitution * restitution) / (4.0 * impact_speed);
        ensure_param(
            factor.is_finite(),
            "impact_speed",
            impact_speed,
            "a speed > 0 m/s for which chi = 3 (1 - e^2) / (4 v0) is finite",
        )?;
        Ok(Damping::HuntCrossley { factor })
    }

    /// Hunt-Crossley damping from a coefficient of restitution e [-] in (0, 1] and the
    /// approach speed at impact v0 [m/s] > 0 by the relation of Flores, Machado, Silva &
    /// Martins (2011, Multibody Syst. Dyn. 25, 357-375), fitted over the whole range of e:
    /// χ = 8 (1 - e) / (5 e v0). An isolated Hertz impact with this χ rebounds within 0.05 of
    /// the e asked for e in [0.2, 1] (test `restitution_of_an_isolated_impact`).
    pub fn hunt_crossley_flores(restitution: f64, impact_speed: f64) -> Result<Self> {
        ensure_param(
            (0.01..=1.0).contains(&restitution),
            "restitution",
            restitution,
            "a value in [0.01, 1]",
        )?;
        ensure_param(
            (1e-6..=1e3).contains(&impact_speed),
            "impact_speed",
            impact_speed,
            "a speed in [1e-6, 1e3] m/s",
        )?;
        Ok(Damping::HuntCrossley {
            factor: 8.0 * (1.0 - restitution) / (5.0 * restitution * impact_speed),
        })
    }

    fn validate(&self) -> Result<()> {
        match *self {
            Damping::None => Ok(()),
            Damping::Constant { coefficient } => {
                Ok(ensure_non_negative("damping coefficient", coefficient)?)
            }
            Damping::HuntCrossley { factor } => Ok(ensure_non_negative("damping factor", factor)?),
        }
    }
}

/// The force law: damping model plus evaluation.
///
/// ```
/// use wheelrail_core::{Damping, NormalForceLaw};
/// let law = NormalForceLaw::new(Damping::HuntCrossley { factor: 0.5 }).unwrap();
/// let k = 9.19e10;
/// let f = law.eval(k, 9.266e-5, 0.0).unwrap();          // static: N = K δ^1.5
/// assert!((f.force / 82e3 - 1.0).abs() < 1e-3);
/// assert_eq!(law.eval(k, -1e-6, 0.1).unwrap().force, 0.0);  // apart: no force
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct NormalForceLaw {
    damping: Damping,
}

/// Normal force and its partial derivatives (for implicit integrators).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NormalForce {
    /// Normal force N on the wheel \[N\], >= 0.
    pub force: f64,
    /// ∂N/∂δ [N/m] (0 where the force is clipped to 0).
    pub d_penetration: f64,
    /// ∂N/∂(dδ/dt) [N s/m] (0 where the force is clipped to 0).
    pub d_rate: f64,
}

impl NormalForceLaw {
    /// A law with the given damping; errors on a negative or non-finite coefficient.
    pub fn new(damping: Damping) -> Result<Self> {
        damping.validate()?;
        Ok(NormalForceLaw { damping })
    }

    /// The damping model.
    pub fn damping(&self) -> Damping {
        self.damping
    }

    /// N(δ, dδ/dt) for Hertz constant K [N/m^1.5] (> 0), penetration δ \[m\] (+ overlap) and
    /// penetration rate dδ/dt [m/s] (+ closing). No allocation.
    pub fn eval(
        &self,
        hertz_constant: f64,
        penetration: f64,
        penetration_rate: f64,
    ) -> Result<NormalForce> {
        ensure_positive("hertz_constant", hertz_constant)?;
        ensure_finite("penetration", penetration)?;
        ensure_finite("penetration_rate", penetration_rate)?;
        if penetration <= 0.0 {
            return Ok(NormalForce::default());
        }
        let sq = penetration.sqrt();
        let elastic = hertz_constant * penetration * sq;
        let d_elastic = 1.5 * hertz_constant * sq;
        let (force, d_penetration, d_rate) = match self.damping {
            Damping::None => (elastic, d_elastic, 0.0),
            Damping::Constant { coefficient } => (
                elastic + coefficient * penetration_rate,
                d_elastic,
                coefficient,
            ),
            Damping::HuntCrossley { factor } => {
                let m = 1.0 + factor * penetration_rate;
                (elastic * m, d_elastic * m, elastic * factor)
            }
        };
        if force <= 0.0 {
            return Ok(NormalForce::default());
        }
        // huge (but finite) inputs can overflow the products: an error, never an inf force
        ensure_param(
            force.is_finite() && d_penetration.is_finite() && d_rate.is_finite(),
            "normal force",
            force,
            "a finite force: hertz_constant, penetration and penetration_rate are too large together",
        )?;
        Ok(NormalForce {
            force,
            d_penetration,
            d_rate,
        })
    }
}

#[cfg(test)]
mod tests {
    /// Coefficient of restitution of an isolated impact of a point mass on a Hertz contact
    /// with Hunt-Crossley damping, m δ'' = -K δ^1.5 (1 + χ δ'), from δ = 0, δ' = v0 until the
    /// contact opens (δ = 0 again), integrated here by RK4 with 20000 steps per contact
    /// duration: the exit speed over v0. The damping law is the one under test, the impact
    /// integration is independent of the rest of the library.
    fn rebound(chi: f64, v0: f64) -> f64 {
        let (m, k) = (1000.0, 1e11);
        // Hertz contact duration about 3.2 (m^2 / (k^2 v0))^(1/5)
        let h = 3.3 * (m * m / (k * k * v0)).powf(0.2) / 20000.0;
        let acc = |d: f64, v: f64| -k * d.max(0.0).powf(1.5) * (1.0 + chi * v) / m;
        let (mut d, mut v) = (0.0, v0);
        for _ in 0..200_000 {
            let (k1d, k1v) = (v, acc(d, v));
            let (k2d, k2v) = (v + 0.5 * h * k1v, acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v));
            let (k3d, k3v) = (v + 0.5 * h * k2v, acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v));
            let (k4d, k4v) = (v + h * k3v, acc(d + h * k3d, v + h * k3v));
            d += h / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            if d < 0.0 {
                return -v / v0;
            }
        }
        f64::NAN
    }

    #[test]
    fn restitution_of_an_isolated_impact() {
        use super::Damping;
        let v0 = 0.17;
        let chi = |d: Damping| match d {
            Damping::HuntCrossley { factor } => factor,
            _ => unreachable!(),
        };
        for e in [0.2, 0.4, 0.6, 0.8, 0.9, 0.95] {
            let flores = rebound(chi(Damping::hunt_crossley_flores(e, v0).unwrap()), v0);
            let ln = rebound(
                chi(Damping::hunt_crossley_from_restitution(e, v0).unwrap()),
                v0,
            );
            println!("e asked {e}: Flores gives {flores:.3}, Lankarani-Nikravesh {ln:.3}");
            // Flores et al. report their relation within a few per cent of e over the range
            // (achieved here: at most 0.045 off, at e = 0.4)
            assert!((flores - e).abs() < 0.05, "Flores at e = {e}: {flores}");
        }
        // Lankarani-Nikravesh is the limit e -> 1: close at 0.95, far off at 0.2
        let ln = |e: f64| {
            rebound(
                chi(Damping::hunt_crossley_from_restitution(e, v0).unwrap()),
                v0,
            )
        };
        assert!((ln(0.95) - 0.95).abs() < 0.02);
        assert!(ln(0.2) > 0.5);
        assert_eq!(rebound(0.0, v0).round(), 1.0);
    }

    use super::*;

    #[test]
    fn laws() {
        let k = 1e10;
        let d: f64 = 1e-4;
        let hertz = k * d * d.sqrt();
        let none = NormalForceLaw::default();
        assert_eq!(none.eval(k, d, 5.0).unwrap().force, hertz);
        let c = NormalForceLaw::new(Damping::Constant { coefficient: 1e5 }).unwrap();
        assert_eq!(c.eval(k, d, 0.01).unwrap().force, hertz + 1e3);
        // pulling apart faster than the elastic force allows: clipped to zero, no adhesion
        assert_eq!(c.eval(k, d, -1.0).unwrap().force, 0.0);
        // constant damping jumps at first touch, Hunt-Crossley does not
        assert!(c.eval(k, 1e-15, 0.1).unwrap().force > 1e4 - 1.0);
        let hc = NormalForceLaw::new(Damping::HuntCrossley { factor: 0.3 }).unwrap();
        assert!(hc.eval(k, 1e-15, 0.1).unwrap().force < 1e-10);
        assert!((hc.eval(k, d, 0.1).unwrap().force - hertz * 1.03).abs() < 1e-9 * hertz);
        // derivatives against finite differences
        let f0 = hc.eval(k, d, 0.1).unwrap();
        let h = 1e-9;
        let fd = (hc.eval(k, d + h, 0.1).unwrap().force - hc.eval(k, d - h, 0.1).unwrap().force)
            / (2.0 * h);
        assert!((f0.d_penetration / fd - 1.0).abs() < 1e-6);
        let fr = (hc.eval(k, d, 0.1 + 1e-6).unwrap().force
            - hc.eval(k, d, 0.1 - 1e-6).unwrap().force)
            / 2e-6;
        assert!((f0.d_rate / fr - 1.0).abs() < 1e-6);
        // bad input
        assert!(NormalForceLaw::new(Damping::Constant { coefficient: -1.0 }).is_err());
        assert!(none.eval(-1.0, d, 0.0).is_err());
        assert!(none.eval(k, f64::NAN, 0.0).is_err());
        // restitution helper: chi = 3 (1 - e^2) / (4 v0)
        match Damping::hunt_crossley_from_restitution(0.5, 0.2).unwrap() {
            Damping::HuntCrossley { factor } => assert!((factor - 3.0 * 0.75 / 0.8).abs() < 1e-15),
            _ => unreachable!(),
        }
        assert!(Damping::hunt_crossley_from_restitution(1.5, 0.2).is_err());
    }
}
