//! Equivalent conicity (EN 15302) of a wheelset on a track, from the rolling radius difference
//! of the geometry curves.
//!
//! EN 15302:2008+A1:2010 defines the equivalent conicity $\tan\gamma_e$ of a wheelset on a
//! track, for a lateral amplitude $\hat y$, as the conicity of the coned wheelset whose
//! kinematic (Klingel) oscillation has the same wavelength as the real wheelset's for that
//! amplitude. It does not impose a numerical method; its informative Annex B determines the
//! wavelength by integrating the nonlinear kinematic equation, and Annex C gives an
//! approximation by linear regression of the $\Delta r$ function. This module implements the
//! Annex B method (the definition itself); the regression is not implemented.
//!
//! With the wheelset yaw ψ, its lateral shift y, the distance e between the two contact points
//! and the nominal rolling radius $r_0$, the kinematic motion along the track coordinate x is
//! $$ \frac{dy}{dx} = \psi,\qquad \frac{d\psi}{dx} = -\frac{\Delta r(y)}{e\,r_0}. $$
//! It has the first integral
//! $\psi^2 = \tfrac{2}{e r_0}\,\bigl(P(y_2) - P(y)\bigr)$ with $P(y) = \int \Delta r\,dy$: the
//! wheelset oscillates between the turning points $y_1 < y_2$, $y_2 - y_1 = 2\hat y$, where
//! $P(y_1) = P(y_2)$, i.e. $\int_{y_1}^{y_2}\Delta r\,dy = 0$ (for a symmetric wheelset
//! $y_{1,2} = \mp\hat y$). The wavelength is
//! $$ \lambda = 2\int_{y_1}^{y_2}\frac{dy}{\psi(y)} = \sqrt{2 e r_0}\; I,\qquad
//!    I = \int_{y_1}^{y_2}\frac{dy}{\sqrt{P(y_2) - P(y)}} , $$
//! and Klingel's formula for a cone of conicity $\tan\gamma$,
//! $\lambda = 2\pi\sqrt{e\,r_0 / (2\tan\gamma)}$, solved for the cone with the same wavelength,
//! gives
//! $$ \tan\gamma_e = \frac{2\pi^2 e\,r_0}{\lambda^2} = \frac{\pi^2}{I^2}. $$
//! e and $r_0$ cancel: the equivalent conicity depends on the $\Delta r$ function only (they
//! enter the reported wavelength). For a pure cone, $\Delta r = 2\gamma y$ gives
//! $I = \pi/\sqrt\gamma$ and $\tan\gamma_e = \gamma$ exactly.
//!
//! The $\Delta r$ used here is that of the exact rigid geometry, roll included. For a coned
//! wheelset that is not $2\gamma y$: the roll $\phi \approx \Delta r / e$ moves each contact
//! along its generator by $r_0\phi$, so $\Delta r \approx 2\gamma (y + r_0\phi)$ and
//! $\tan\gamma_e \approx \gamma / (1 - 2\gamma r_0 / e)$, 3 % above γ for γ = 0.05 (plus a
//! share of order γR/e from the contact moving over a rail crown of radius R); the tests
//! check this against an independent plane solution.
//!
//! Numerically, $\Delta r$ is sampled by rigid solves on a uniform grid
//! ([`ConicityParams::y_step`], default 0.05 mm) and taken as piecewise linear between the
//! samples, so that $P$ is exact for it; the turning points are found by bisection on
//! $\int_{y_1}^{y_1+2\hat y}\Delta r\,dy = 0$, and $I$ by composite Gauss-Legendre quadrature
//! after the substitution $y = \tfrac12(y_1+y_2) + \hat y\sin\theta$, which removes the
//! inverse-square-root singularities at the turning points. A contact-point jump makes
//! $\Delta r$ discontinuous: its position is resolved to one grid step.
//!
//! Sources: EN 15302:2008+A1:2010, Railway applications — Method for determining the
//! equivalent conicity (sections 4-5, Annexes B and C, as summarised in its published table of
//! contents and abstract); Klingel (1883) for the kinematic wavelength of a coned wheelset.

use std::sync::Arc;

use crate::error::{ParamError, ProfileError, Result, ensure_param};
use crate::geometry::ContactGeometry;
use crate::search::rigid::{RigidParams, RigidSolver};

use super::check_shifts;
use super::curves::GeometryCurves;

/// Parameters of [`equivalent_conicities`] ([`equivalent_conicity`] and [`equivalent_conicity_from_delta_r`] use the defaults).
#[non_exhaustive]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConicityParams {
    /// Step of the Δr sampling grid \[m\] (default: `0.05e-3`).
    pub y_step: f64,
    /// The Δr grid reaches this far beyond the largest oscillation \[m\] (default: `0.5e-3`).
    pub margin: f64,
    /// Gauss-Legendre panels of the wavelength quadrature over θ in (-π/2, π/2)
    /// (default: `400`, 5 points each).
    pub panels: usize,
}

impl Default for ConicityParams {
    fn default() -> Self {
        Self {
            y_step: 0.05e-3,
            margin: 0.5e-3,
            panels: 400,
        }
    }
}

impl ConicityParams {
    /// Checks every parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        ensure_param(
            self.y_step.is_finite() && self.y_step >= 1e-6 && self.y_step <= 1e-3,
            "y_step",
            self.y_step,
            "a grid step in [1e-6, 1e-3] m (e.g. 0.05e-3)",
        )?;
        ensure_param(
            self.margin.is_finite() && self.margin >= 0.0 && self.margin <= 0.01,
            "margin",
            self.margin,
            "a margin in [0, 0.01] m",
        )?;
        ensure_param(
            self.panels >= 10 && self.panels <= 100_000,
            "panels",
            self.panels as f64,
            "an integer in [10, 100000]",
        )
    }
}

/// Equivalent conicity of one amplitude, with the kinematic oscillation it comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquivalentConicity {
    /// Lateral amplitude ŷ \[m\], e.g. 0.003.
    pub amplitude: f64,
    /// Equivalent conicity tan γe \[-\], e.g. 0.15.
    pub tan_gamma_e: f64,
    /// Wavelength λ of the kinematic oscillation \[m\], e.g. 20 m.
    pub wavelength: f64,
    /// Turning points y1 < y2 of the oscillation \[m\] (y2 - y1 = 2 ŷ).
    pub turning_points: [f64; 2],
    /// Distance e between the two contact points used for the wavelength \[m\], e.g. 1.5.
    pub contact_distance: f64,
    /// Nominal rolling radius r0 used for the wavelength \[m\], e.g. 0.46.
    pub nominal_radius: f64,
}

impl GeometryCurves {
    /// Equivalent conicity for amplitude `amplitude` \[m\] from these curves' Δr (EN 15302,
    /// Annex B method; see the [module docs](self)). The curves must cover the oscillation
    /// (their `y` range at least `2 * amplitude` wide, around the equilibrium) and should be
    /// sampled finely and uniformly (0.05-0.1 mm); the contact distance e and the mean
    /// nominal radius enter only the reported wavelength.
    pub fn equivalent_conicity(
        &self,
        amplitude: f64,
        contact_distance: f64,
        nominal_radius: f64,
    ) -> Result<EquivalentConicity> {
        equivalent_conicity_from_delta_r(
            &self.y,
            &self.delta_r,
            amplitude,
            contact_distance,
            nominal_radius,
        )
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1], 5 points.
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// A piecewise-linear Δr(y) with the cumulative integral at its nodes.
struct PiecewiseLinear<'a> {
    y: &'a [f64],
    v: &'a [f64],
    cumulative: Vec<f64>,
}

impl<'a> PiecewiseLinear<'a> {
    fn new(y: &'a [f64], v: &'a [f64]) -> Self {
        let mut cumulative = Vec::with_capacity(y.len());
        let mut acc = 0.0;
        cumulative.push(0.0);
        for i in 1..y.len() {
            acc += 0.5 * (v[i] + v[i - 1]) * (y[i] - y[i - 1]);
            cumulative.push(acc);
        }
        Self { y, v, cumulative }
    }

    /// Segment index i with y[i] <= x <= y[i+1] (x inside the range).
    fn segment(&self, x: f64) -> usize {
        let n = self.y.len();
        match self.y.partition_point(|&yi| yi <= x) {
            0 => 0,
            p if p >= n => n - 2,
            p => p - 1,
        }
    }

    fn value(&self, x: f64) -> f64 {
        let i = self.segment(x);
        let (y0, y1) = (self.y[i], self.y[i + 1]);
        let t = (x - y0) / (y1 - y0);
        self.v[i] + t * (self.v[i + 1] - self.v[i])
    }

    /// ∫_a^b Δr for a <= b inside the range: exact for the piecewise-linear function, and
    /// summed from the short end pieces so that a short interval loses no precision.
    fn integral(&self, a: f64, b: f64) -> f64 {
        let (i, j) = (self.segment(a), self.segment(b));
        if i == j {
            return 0.5 * (b - a) * (self.value(a) + self.value(b));
        }
        0.5 * (self.y[i + 1] - a) * (self.value(a) + self.v[i + 1])
            + (self.cumulative[j] - self.cumulative[i + 1])
            + 0.5 * (b - self.y[j]) * (self.v[j] + self.value(b))
    }
}

/// Equivalent conicity (EN 15302, Annex B method; [module docs](self)) of a sampled rolling
/// radius difference `delta_r` \[m\] over the shifts `y` \[m\] (strictly increasing, at least 2
/// values), taken as piecewise linear, for amplitude `amplitude` \[m\] (> 0).
/// `contact_distance` e \[m\] and `nominal_radius` r0 \[m\] only scale the reported wavelength.
///
/// Errors ([`ParamError`]): a bad `y` or non-finite `delta_r`, lengths that differ, an
/// amplitude <= 0 or whose oscillation does not fit inside the `y` range; e or r0 not
/// positive. [`ProfileError::Geometry`] when Δr admits no oscillation of that amplitude
/// (Δr does not push the wheelset back at a turning point, or the motion would turn inside
/// the interval: a Δr that is not increasing there).
pub fn equivalent_conicity_from_delta_r(
    y: &[f64],
    delta_r: &[f64],
    amplitude: f64,
    contact_distance: f64,
    nominal_radius: f64,
) -> Result<EquivalentConicity> {
    conicity_with(
        y,
        delta_r,
        amplitude,
        contact_distance,
        nominal_radius,
        ConicityParams::default().panels,
    )
}

fn conicity_with(
    y: &[f64],
    delta_r: &[f64],
    amplitude: f64,
    contact_distance: f64,
    nominal_radius: f64,
    panels: usize,
) -> Result<EquivalentConicity> {
    check_shifts(y)?;
    ensure_param(
        y.len() >= 2,
        "y (number of lateral shifts)",
        y.len() as f64,
        "at least 2 lateral shifts for a Δr function",
    )?;
    ensure_param(
        delta_r.len() == y.len(),
        "delta_r (number of values)",
        delta_r.len() as f64,
        "as many rolling radius differences as lateral shifts",
    )?;
    for &d in delta_r {
        ensure_param(d.is_finite(), "delta_r", d, "finite values [m]")?;
    }
    ensure_param(
        amplitude.is_finite() && amplitude > 0.0,
        "amplitude",
        amplitude,
        "a lateral amplitude > 0 m (e.g. 0.003)",
    )?;
    ensure_param(
        contact_distance.is_finite() && contact_distance > 0.0,
        "contact_distance",
        contact_distance,
        "a distance between the contact points > 0 m (e.g. 1.5)",
    )?;
    ensure_param(
        nominal_radius.is_finite() && nominal_radius > 0.0,
        "nominal_radius",
        nominal_radius,
        "a radius > 0 m (e.g. 0.46)",
    )?;
    let (lo, hi) = (y[0], y[y.len() - 1]);
    let width = 2.0 * amplitude;
    ensure_param(
        width <= hi - lo,
        "amplitude",
        amplitude,
        "an amplitude whose peak-to-peak motion (2 amplitude) fits inside the y range of the Δr curve",
    )?;
    let f = PiecewiseLinear::new(y, delta_r);
    // turning points: G(y1) = F(y1 + 2a) - F(y1) = 0, increasing in y1 where Δr increases
    let g = |y1: f64| f.integral(y1, y1 + width);
    let (mut a, mut b) = (lo, hi - width);
    let (ga, gb) = (g(a), g(b));
    if ga > 0.0 && gb < 0.0 {
        return Err(ProfileError::Geometry(format!(
            "equivalent conicity at amplitude {amplitude} m: the rolling radius difference \
             decreases over the y range [{lo}, {hi}] m (negative conicity): it pulls the \
             wheelset outward and admits no kinematic oscillation"
        ))
        .into());
    }
    if ga > 0.0 || gb < 0.0 {
        return Err(ParamError::new(
            "amplitude",
            amplitude,
            "an amplitude whose oscillation (where the mean of Δr over [y1, y1 + 2 amplitude] \
             vanishes) lies inside the y range of the Δr curve: extend the y range",
        )
        .into());
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if g(m) < 0.0 {
            a = m;
        } else {
            b = m;
        }
        if b - a <= 1e-15 * (1.0 + lo.abs().max(hi.abs())) {
            break;
        }
    }
    let y1 = 0.5 * (a + b);
    let y2 = (y1 + width).min(hi);
    let (d1, d2) = (f.value(y1), f.value(y2));
    if d1 >= 0.0 || d2 <= 0.0 {
        return Err(ProfileError::Geometry(format!(
            "equivalent conicity at amplitude {amplitude} m: the rolling radius difference does \
             not push the wheelset back at the turning points (Δr({y1:.6}) = {d1:.3e} m, \
             Δr({y2:.6}) = {d2:.3e} m; the left value must be < 0 and the right > 0)"
        ))
        .into());
    }
    // I = ∫ dy / sqrt(P(y2) - P(y)), y = c + a sin θ; the potential difference is integrated
    // from the nearer turning point (y1 for θ < 0, y2 for θ > 0; P(y1) = P(y2) to the
    // bisection tolerance), with the distance to it written without cancellation:
    // a (1 -+ sin θ) = a cos²θ / (1 +- sin θ)
    let half_pi = std::f64::consts::FRAC_PI_2;
    let h = std::f64::consts::PI / panels as f64;
    let mut integral = 0.0;
    for p in 0..panels {
        let mid = -half_pi + (p as f64 + 0.5) * h;
        for (x, w) in GL5 {
            let theta = mid + 0.5 * h * x;
            let (st, ct) = theta.sin_cos();
            let (yy, d) = if st >= 0.0 {
                let yy = (y2 - amplitude * ct * ct / (1.0 + st)).max(y1);
                (yy, f.integral(yy, y2))
            } else {
                let yy = (y1 + amplitude * ct * ct / (1.0 - st)).min(y2);
                (yy, -f.integral(y1, yy))
            };
            if d <= 0.0 {
                return Err(ProfileError::Geometry(format!(
                    "equivalent conicity at amplitude {amplitude} m: no kinematic oscillation \
                     between y1 = {y1:.6} m and y2 = {y2:.6} m, the motion would turn at \
                     y = {yy:.6} m already (Δr is not increasing over the interval)"
                ))
                .into());
            }
            integral += 0.5 * h * w * amplitude * ct / d.sqrt();
        }
    }
    let pi = std::f64::consts::PI;
    let tan_gamma_e = pi * pi / (integral * integral);
    let wavelength = (2.0 * contact_distance * nominal_radius).sqrt() * integral;
    Ok(EquivalentConicity {
        amplitude,
        tan_gamma_e,
        wavelength,
        turning_points: [y1, y2],
        contact_distance,
        nominal_radius,
    })
}

/// Lateral distance between the two contact points at the centred position (y = 0 at `yaw`)
/// \[m\], and the mean nominal radius \[m\]: the e and r0 of Klingel's formula.
fn klingel_constants(solver: &mut RigidSolver, yaw: f64) -> Result<(f64, f64)> {
    let rc = solver.solve(0.0, yaw)?;
    let e = rc.wheels[1].primary.position[1] - rc.wheels[0].primary.position[1];
    let r = solver.geometry().wheelset.nominal_radius;
    Ok((e, 0.5 * (r[0] + r[1])))
}

/// Equivalent conicity tan γe of `geom` for each amplitude in `amplitudes` \[m\] (each in
/// (0, 0.02] m) at yaw `yaw` \[rad\], by the EN 15302 Annex B method ([module docs](self)).
///
/// Δr is sampled once by rigid solves on a uniform grid of step `params.y_step` reaching
/// `params.margin` beyond the largest oscillation; a grid made for the symmetric case
/// (±(ŷ + margin)) is widened to ±(2ŷ + margin) when an asymmetric Δr moves the turning points
/// outside it. e is the lateral distance between the two contact points at y = 0, r0 the mean
/// nominal radius (they only scale the wavelength).
///
/// Errors: an amplitude <= 0 or > 0.02 m or a bad parameter ([`ParamError`]); a rigid solve
/// that fails on the grid; no oscillation of that amplitude ([`ProfileError::Geometry`]).
pub fn equivalent_conicities(
    geom: &Arc<ContactGeometry>,
    amplitudes: &[f64],
    yaw: f64,
    params: &ConicityParams,
) -> Result<Vec<EquivalentConicity>> {
    params.validate()?;
    for &a in amplitudes {
        ensure_param(
            a.is_finite() && a > 0.0 && a <= 0.02,
            "amplitude",
            a,
            "a lateral amplitude in (0, 0.02] m (e.g. 0.003)",
        )?;
    }
    let Some(a_max) = amplitudes.iter().copied().reduce(f64::max) else {
        return Ok(Vec::new());
    };
    let mut solver = RigidSolver::new(geom.clone(), &RigidParams::default())?;
    let (e, r0) = klingel_constants(&mut solver, yaw)?;
    let grid = |reach: f64| -> Vec<f64> {
        let n = (reach / params.y_step).ceil() as i64;
        (-n..=n).map(|i| i as f64 * params.y_step).collect()
    };
    let mut curves = GeometryCurves::compute(&mut solver, &grid(a_max + params.margin), yaw)?;
    let mut widened = false;
    let mut out = Vec::with_capacity(amplitudes.len());
    for &a in amplitudes {
        let r = conicity_with(&curves.y, &curves.delta_r, a, e, r0, params.panels);
        let r = match r {
            Err(crate::Error::Param(p)) if p.name == "amplitude" && !widened => {
                widened = true;
                curves =
                    GeometryCurves::compute(&mut solver, &grid(2.0 * a_max + params.margin), yaw)?;
                conicity_with(&curves.y, &curves.delta_r, a, e, r0, params.panels)
            }
            other => other,
        };
        out.push(r?);
    }
    Ok(out)
}

/// Equivalent conicity tan γe of `geom` for one amplitude \[m\] at yaw `yaw` \[rad\] with default
/// parameters (see [`equivalent_conicities`]).
pub fn equivalent_conicity(
    geom: &Arc<ContactGeometry>,
    amplitude: f64,
    yaw: f64,
) -> Result<EquivalentConicity> {
    let mut v = equivalent_conicities(geom, &[amplitude], yaw, &ConicityParams::default())?;
    Ok(v.remove(0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    /// A pure cone: Δr = 2γy gives I = π/√γ exactly, so tan γe = γ to round-off, and the
    /// wavelength is Klingel's 2π sqrt(e r0 / (2γ)).
    #[test]
    fn linear_delta_r_gives_the_cone_conicity_and_klingel_wavelength() {
        let y = linspace(-0.01, 0.01, 201);
        for gamma in [0.025, 0.05, 0.2] {
            let dr: Vec<f64> = y.iter().map(|&v| 2.0 * gamma * v).collect();
            for amp in [0.001, 0.003, 0.0099] {
                let c = equivalent_conicity_from_delta_r(&y, &dr, amp, 1.5, 0.46).unwrap();
                assert!((c.tan_gamma_e - gamma).abs() < 1e-12 * gamma, "{c:?}");
                let klingel = 2.0 * std::f64::consts::PI * (1.5 * 0.46 / (2.0 * gamma)).sqrt();
                assert!((c.wavelength - klingel).abs() < 1e-9 * klingel);
                assert!((c.turning_points[0] + amp).abs() < 1e-12);
                assert!((c.turning_points[1] - amp).abs() < 1e-12);
            }
        }
    }

    /// Δr = 2γ1 y for |y| < b and 2γ2 y beyond (a jump at ±b): with E = P(ŷ),
    /// I/2 = asin(b sqrt(γ1/E))/sqrt(γ1) + (π/2 - asin(b/ŷ))/sqrt(γ2) (closed form of the
    /// two quarter-period integrals), tan γe = π²/I².
    #[test]
    fn piecewise_cone_with_a_jump_matches_the_closed_form() {
        let (g1, g2, b) = (0.05, 0.3, 0.002);
        let mut y = linspace(-0.008, 0.008, 16001);
        // make the jump sharp: nodes at ±b and 1e-10 beyond
        y.extend([-b - 1e-10, b + 1e-10]);
        y.sort_by(f64::total_cmp);
        y.dedup();
        let dr: Vec<f64> = y
            .iter()
            .map(|&v| 2.0 * if v.abs() <= b { g1 } else { g2 } * v)
            .collect();
        for amp in [0.003, 0.005] {
            let e_pot = g1 * b * b + g2 * (amp * amp - b * b);
            let half = (b * (g1 / e_pot).sqrt()).asin() / g1.sqrt()
                + (0.5 * std::f64::consts::PI - (b / amp).asin()) / g2.sqrt();
            let expected = (std::f64::consts::PI / (2.0 * half)).powi(2);
            let c = equivalent_conicity_from_delta_r(&y, &dr, amp, 1.5, 0.46).unwrap();
            assert!(
                (c.tan_gamma_e - expected).abs() < 1e-6 * expected,
                "amp {amp}: {} vs {expected}",
                c.tan_gamma_e
            );
        }
        // below the jump it is the inner cone
        let c = equivalent_conicity_from_delta_r(&y, &dr, 0.0015, 1.5, 0.46).unwrap();
        assert!((c.tan_gamma_e - g1).abs() < 1e-9);
    }

    /// An offset cone Δr = 2γ(y - y0) oscillates about y0: the turning points are y0 ∓ ŷ.
    #[test]
    fn asymmetric_delta_r_shifts_the_turning_points() {
        let y = linspace(-0.01, 0.01, 401);
        let (gamma, y0) = (0.1, 0.0015);
        let dr: Vec<f64> = y.iter().map(|&v| 2.0 * gamma * (v - y0)).collect();
        let c = equivalent_conicity_from_delta_r(&y, &dr, 0.004, 1.5, 0.46).unwrap();
        assert!((c.tan_gamma_e - gamma).abs() < 1e-12);
        assert!((c.turning_points[0] - (y0 - 0.004)).abs() < 1e-12);
        assert!((c.turning_points[1] - (y0 + 0.004)).abs() < 1e-12);
    }

    #[test]
    fn bad_inputs_are_errors_naming_the_value() {
        let y = linspace(-0.01, 0.01, 21);
        let dr: Vec<f64> = y.iter().map(|&v| 0.1 * v).collect();
        let msg = |r: Result<EquivalentConicity>| r.unwrap_err().to_string();
        for amp in [0.0, -0.001, f64::NAN] {
            let m = msg(equivalent_conicity_from_delta_r(&y, &dr, amp, 1.5, 0.46));
            assert!(m.contains("amplitude"), "{m}");
        }
        let m = msg(equivalent_conicity_from_delta_r(&y, &dr, 0.0101, 1.5, 0.46));
        assert!(
            m.contains("amplitude = 0.0101") && m.contains("fits inside"),
            "{m}"
        );
        let mut bad = y.clone();
        bad.swap(3, 4);
        let m = msg(equivalent_conicity_from_delta_r(
            &bad, &dr, 0.003, 1.5, 0.46,
        ));
        assert!(m.contains("strictly increasing"), "{m}");
        let m = msg(equivalent_conicity_from_delta_r(
            &y,
            &dr[..5],
            0.003,
            1.5,
            0.46,
        ));
        assert!(m.contains("delta_r"), "{m}");
        // a Δr that pulls outward (negative conicity) has no oscillation
        let neg: Vec<f64> = dr.iter().map(|v| -v).collect();
        assert!(equivalent_conicity_from_delta_r(&y, &neg, 0.003, 1.5, 0.46).is_err());
    }
}
