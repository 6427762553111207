//! Hertz normal contact: relative curvatures, the exact elliptic-integral solution, material.
//!
//! # Geometry (Johnson, *Contact Mechanics*, 1985, ch. 4)
//! Near the contact point the gap between the undeformed wheel and rail is
//! $h = A x^2 + B y^2$, with x the rolling direction and y lateral in the tangent plane, and
//! $A = \tfrac12 (1/R'_{w,x} + 1/R'_{r,x})$, $B = \tfrac12 (1/R'_{w,y} + 1/R'_{r,y})$ (the
//! principal axes of both bodies taken as aligned, i.e. the yaw of the wheelset is neglected
//! here, a standard approximation in vehicle dynamics).
//!
//! * **Rolling direction.** The wheel is a surface of revolution. The circle through the contact
//!   point about the axle has radius r (the rolling radius) and curvature 1/r, with its
//!   principal normal pointing at the axle. The contact normal leans by the contact angle δ
//!   from that radial line, so by **Meusnier's theorem** the normal curvature of the wheel
//!   surface in the rolling direction is $\cos\delta / r$. The rail is straight along the
//!   track: curvature 0. Hence $A = \cos\delta / (2 r)$.
//! * **Lateral direction.** The profile curves are the meridians (principal lines) of both
//!   surfaces, so $B = (\kappa_w + \kappa_r)/2$ with the profile curvatures signed + where the
//!   body is convex toward the other one (a concave flange root has $\kappa_w < 0$).
//!   $B \le 0$ is conformal (or worse) contact, where Hertz does not apply: an error.
//!
//! Strictly, δ in $\cos\delta/r$ is the angle between the normal and the wheel's radial line,
//! i.e. the track-frame contact angle minus the wheelset roll on that side; the roll
//! (a few mrad) changes $\cos\delta$ by less than 1e-5 relative in tread contact and is
//! neglected by [`relative_curvatures`].
//!
//! # Hertz solution (Johnson 1985, ch. 4)
//! Let $A_1 = \min(A,B)$, $A_2 = \max(A,B)$: the major semi-axis c lies along the direction of
//! the smaller curvature, the minor one is $g c$ with $g \in (0, 1]$, and $e^2 = 1 - g^2$.
//! With the complete elliptic integrals K(e), E(e) of modulus e,
//! $$\frac{A_2}{A_1} = \frac{E/(1-e^2) - K}{K - E},\qquad
//!   c^3 = \frac{3 N (K - E)}{2\pi A_1 E^* e^2},\qquad
//!   \delta = \frac{3 N K}{2 \pi c E^*},\qquad p_{max} = \frac{3N}{2\pi a b},$$
//! $E^* = E / (2 (1-\nu^2))$ for two bodies of the same material. The penetration δ obeys
//! $N = K_H \delta^{3/2}$ (Sugiyama & Suda 2009, Eq. 7) with the **Hertz constant** $K_H$.
//!
//! No table of Hertz's m, n coefficients is used: the equation for g is solved to 1e-13.
//! The solve is split in two ([`HertzShape`]): the shape (g, K, E) depends only on $A_2/A_1$;
//! scaling by N or by δ is then a cube root or a square root.
//!
//! **Numerics.** K and E come from the arithmetic-geometric mean of 1 and $g = \sqrt{1-e^2}$
//! (Abramowitz & Stegun 1964, Sec. 17.6), with the sequence $c_{n+1} = c_n^2 / (4 a_{n+1})$ instead of
//! $(a_n - b_n)/2$ and every quantity that vanishes with $e^2$ divided by $e^2$ *inside* the
//! recursion, so that $P = (K-E)/e^2$ and $J = (E - (1-e^2)K)/e^2$ carry no cancellation near
//! the circle ($e \to 0$) and $A_2/A_1 = J / (g^2 P)$ is exact to rounding there; the
//! recursion needs about 5 square roots down to $g = 10^{-3}$ (a/b = 1000). The equation is
//! solved by Newton's method in $\ln g$ on $\ln(A_2/A_1)$, whose slope
//! $-3 + K W / (J P)$, $W = (K - (2-e^2) P)/e^2$, is computed from the same stable
//! quantities; it runs from -1.5 (circle) to -2 (very elongated). Greenwood's estimate
//! $g \approx (A_1/A_2)^{2/3}$ plus a fitted correction starts it within 1.3e-5 in ln g up
//! to a/b of about 50, so 2 AGM evaluations converge there (the last Newton step is applied
//! through the exact derivatives of K and P), 3-4 beyond. The
//! iterate is kept inside the bracket $(A_1/A_2)^{2/3} \le g \le (A_1/A_2)^{1/2}$ (the first from
//! the slope bound, the second from $J \le P$) with bisection as a fallback.

use serde::{Deserialize, Serialize};

use crate::error::{ParamError, Result, ensure_finite, ensure_param};

/// Elastic material of wheel and rail (both bodies the same).
///
/// ```
/// use wheelrail_core::Material;
/// let steel = Material::steel();
/// assert!((steel.shear_modulus() - 82e9).abs() < 1.0);
/// // E* = E / (2 (1 - nu^2)) = G / (1 - nu) for two equal bodies
/// assert!((steel.contact_modulus() - 82e9 / 0.72).abs() < 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "MaterialData", into = "MaterialData")]
pub struct Material {
    young: f64,
    poisson: f64,
}

/// Serialised form of [`Material`] (validated on reading).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct MaterialData {
    /// Young's modulus E \[Pa\].
    pub young: f64,
    /// Poisson's ratio ν [-].
    pub poisson: f64,
}

impl TryFrom<MaterialData> for Material {
    type Error = ParamError;
    fn try_from(d: MaterialData) -> Result<Self, ParamError> {
        Material::new(d.young, d.poisson)
    }
}

impl From<Material> for MaterialData {
    fn from(m: Material) -> Self {
        MaterialData {
            young: m.young,
            poisson: m.poisson,
        }
    }
}

impl Default for Material {
    /// Wheel and rail steel, [`Material::steel`].
    fn default() -> Self {
        Material::steel()
    }
}

/// Largest elastic modulus accepted \[Pa\]: 1e13, ten times diamond's Young's modulus (steel:
/// 2.1e11), so that the Hertz scalings stay far from overflow.
pub const MAX_MODULUS: f64 = 1e13;
/// Smallest elastic modulus accepted \[Pa\]: 1e3, below any solid (soft rubber: 1e6), so that
/// the Hertz scalings stay far from underflow.
pub const MIN_MODULUS: f64 = 1e3;

/// Checks an elastic modulus: finite, in [[`MIN_MODULUS`], [`MAX_MODULUS`]].
pub(crate) fn ensure_modulus(name: &'static str, value: f64) -> Result<(), ParamError> {
    ensure_param(
        value.is_finite() && (MIN_MODULUS..=MAX_MODULUS).contains(&value),
        name,
        value,
        "a modulus in [1e3, 1e13] Pa (steel: E = 2.1e11, G = 8.2e10)",
    )
}

/// Checks Poisson's ratio: finite, in [0, 0.5).
pub(crate) fn ensure_poisson(poisson: f64) -> Result<(), ParamError> {
    ensure_param(
        poisson.is_finite() && (0.0..0.5).contains(&poisson),
        "poisson",
        poisson,
        "a value in [0, 0.5)",
    )
}

impl Material {
    /// Steel as in CONTACT's `fastsim.inp` and most wheel/rail benchmarks: shear modulus
    /// G = 82 GPa, ν = 0.28, so E = 2 G (1 + ν) = 209.92 GPa.
    pub const fn steel() -> Self {
        Material {
            young: 2.0 * 82e9 * 1.28,
            poisson: 0.28,
        }
    }

    /// From Young's modulus E \[Pa\] (e.g. 209.92e9) and Poisson's ratio ν [-] (in [0, 0.5)).
    pub fn new(young: f64, poisson: f64) -> Result<Self, ParamError> {
        ensure_modulus("young", young)?;
        ensure_poisson(poisson)?;
        Ok(Material { young, poisson })
    }

    /// From the shear modulus G \[Pa\] (e.g. 82e9) and Poisson's ratio ν [-]:
    /// E = 2 G (1 + ν).
    pub fn from_shear_modulus(shear_modulus: f64, poisson: f64) -> Result<Self, ParamError> {
        ensure_modulus("shear_modulus", shear_modulus)?;
        ensure_poisson(poisson)?;
        Ok(Material {
            young: 2.0 * shear_modulus * (1.0 + poisson),
            poisson,
        })
    }

    /// Young's modulus E \[Pa\].
    #[inline]
    pub fn young(&self) -> f64 {
        self.young
    }

    /// Poisson's ratio ν [-].
    #[inline]
    pub fn poisson(&self) -> f64 {
        self.poisson
    }

    /// Shear modulus G = E / (2 (1 + ν)) \[Pa\].
    #[inline]
    pub fn shear_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }

    /// Contact modulus E* = E / (2 (1 - ν²)) of two bodies of this material \[Pa\]
    /// (Johnson 1985, ch. 4, with equal bodies; = G / (1 - ν)).
    #[inline]
    pub fn contact_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 - self.poisson * self.poisson))
    }
}

/// Relative curvatures (A, B) [1/m] of wheel and rail at a contact point, in Johnson's form
/// $h = A x^2 + B y^2$ (x rolling direction): $A = \cos\delta / (2r)$, $B = (\kappa_w + \kappa_r)/2$.
/// See the [module docs](self) for the geometry.
///
/// * `rolling_radius` r \[m\], e.g. 0.46;
/// * `contact_angle` δ \[rad\], |δ| < π/2 (flange contact up to about 1.2);
/// * `curvature_wheel` κ_w [1/m], lateral profile curvature, + where the wheel is convex toward
///   the rail (the concave flange root is negative);
/// * `curvature_rail` κ_r [1/m], + where the rail is convex toward the wheel (e.g. 1/0.3).
///
/// Errors: r not finite or outside [1e-3, 10] m, |δ| >= π/2, a curvature not finite, or
/// κ_w + κ_r <= 0 or overflowing (conformal contact, outside Hertz theory).
///
/// ```
/// // S1002-like tread on a 300 mm rail crown, 2 deg contact angle
/// let (a, b) = wheelrail_core::relative_curvatures(0.46, 0.035, 0.0, 1.0 / 0.3).unwrap();
/// assert!((a - 0.035f64.cos() / 0.92).abs() < 1e-12);
/// assert!((b - 1.0 / 0.6).abs() < 1e-12);
/// ```
pub fn relative_curvatures(
    rolling_radius: f64,
    contact_angle: f64,
    curvature_wheel: f64,
    curvature_rail: f64,
) -> Result<(f64, f64)> {
    ensure_param(
        rolling_radius.is_finite() && (1e-3..=10.0).contains(&rolling_radius),
        "rolling_radius",
        rolling_radius,
        "a wheel radius in [1e-3, 10] m (e.g. 0.46)",
    )?;
    ensure_param(
        contact_angle.is_finite() && contact_angle.abs() < std::f64::consts::FRAC_PI_2,
        "contact_angle",
        contact_angle,
        "a finite angle with |delta| < pi/2 rad",
    )?;
    ensure_finite("curvature_wheel", curvature_wheel)?;
    ensure_finite("curvature_rail", curvature_rail)?;
    let sum = curvature_wheel + curvature_rail;
    ensure_param(
        sum > 0.0 && sum.is_finite(),
        "curvature_wheel + curvature_rail",
        sum,
        "> 0 1/m (non-conformal contact; a sum <= 0 is conformal and outside Hertz theory)",
    )?;
    Ok((contact_angle.cos() / (2.0 * rolling_radius), 0.5 * sum))
}

/// Complete elliptic integrals and the stable combinations needed by Hertz, as functions of
/// the complementary modulus g = sqrt(1 - e^2) in (0, 1].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Elliptic {
    /// K(e).
    pub k: f64,
    /// E(e).
    pub e: f64,
    /// P = (K - E) / e^2 (-> pi/4 at e = 0).
    pub p: f64,
    /// J = (E - (1 - e^2) K) / e^2 (-> pi/4 at e = 0).
    pub j: f64,
    /// W = (K - (2 - e^2) P) / e^2 (-> 3 pi / 16 at e = 0).
    pub w: f64,
}

/// AGM evaluation of [`Elliptic`] (Abramowitz & Stegun 1964, Sec. 17.6), cancellation-free.
pub(crate) fn elliptic(g: f64) -> Elliptic {
    let m = (1.0 - g) * (1.0 + g); // e^2, exact near g = 1
    let mut a = 1.0f64;
    let mut b = g;
    // n = 1: c_1 = e^2 / (4 a_1); u_n = c_n^2 / e^4 stays finite as e -> 0.
    let an = 0.5 * (a + b);
    b = (a * b).sqrt();
    a = an;
    let mut u = 1.0 / (16.0 * a * a);
    let mut u_sum = u; // sum over n >= 1 of 2^(n-1) u_n
    let mut pow = 1.0;
    for _ in 0..40 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        let an = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = an;
        let um = u * m;
        u = um * um / (16.0 * a * a);
        pow *= 2.0;
        u_sum += pow * u;
    }
    let k = std::f64::consts::PI / (2.0 * a);
    let t = m * u_sum; // sum over n >= 1 of 2^(n-1) c_n^2 / e^2
    let p = k * (0.5 + t);
    let j = k * (0.5 - t);
    let w = k * (0.5 + t - 2.0 * u_sum);
    Elliptic {
        k,
        e: k - m * p,
        p,
        j,
        w,
    }
}

/// The N-independent part of the Hertz solution: ellipse shape from the relative curvatures.
///
/// Build once per contact point with [`HertzShape::new`], then scale with
/// [`contact_from_force`](Self::contact_from_force) or
/// [`contact_from_penetration`](Self::contact_from_penetration). No heap allocation.
///
/// ```
/// use wheelrail_core::{HertzShape, Material};
/// // CONTACT fastsim.inp case 1: A = 0.8464, B = 2.406 1/m, N = 82 kN -> a = 8 mm, b = 4 mm
/// let shape = HertzShape::new(0.8464, 2.406).unwrap();
/// let c = shape.contact_from_force(82e3, &Material::steel()).unwrap();
/// assert!((c.a - 8.000e-3).abs() < 8e-6 && (c.b - 4.000e-3).abs() < 4e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzShape {
    /// Relative curvature A in the rolling direction [1/m].
    pub curvature_x: f64,
    /// Relative curvature B in the lateral direction [1/m].
    pub curvature_y: f64,
    /// Minor over major semi-axis g = sqrt(1 - e²) [-], in (0, 1].
    pub axis_ratio: f64,
    /// Whether the major semi-axis lies along the rolling direction (A <= B).
    pub major_along_x: bool,
    /// Complete elliptic integral of the first kind K(e) [-].
    pub ellip_k: f64,
    /// Complete elliptic integral of the second kind E(e) [-].
    pub ellip_e: f64,
    /// Elliptic-integral (AGM) evaluations the shape solve took [-], typically 2-4.
    pub evaluations: u32,
    /// Major semi-axis per (N/E*)^(1/3) [m^(1/3)].
    major_coef: f64,
    /// Penetration per (N/E*)^(2/3) [m^(-1/3)].
    penetration_coef: f64,
}

/// A Hertzian contact patch under load.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HertzContact {
    /// Semi-axis a in the rolling direction x \[m\], e.g. 8e-3.
    pub a: f64,
    /// Semi-axis b in the lateral direction y \[m\], e.g. 4e-3.
    pub b: f64,
    /// Penetration δ of the two bodies (+ overlap) \[m\], e.g. 9.27e-5.
    pub penetration: f64,
    /// Normal force N on the wheel \[N\], e.g. 82e3.
    pub normal_force: f64,
    /// Hertz constant K of Eq. 7, N = K δ^1.5 [N/m^1.5], e.g. 9.19e10.
    pub hertz_constant: f64,
    /// Tangent stiffness dN/dδ = 1.5 K δ^0.5 [N/m].
    pub tangent_stiffness: f64,
    /// Peak pressure p_max = 3 N / (2 π a b) \[Pa\], e.g. 1.223e9.
    pub p_max: f64,
}

/// Smallest relative curvature A or B accepted by [`HertzShape::new`] [1/m].
pub const MIN_CURVATURE: f64 = 1e-6;
/// Largest relative curvature A or B accepted by [`HertzShape::new`] [1/m].
pub const MAX_CURVATURE: f64 = 1e9;
/// Largest normal force of a Hertz patch \[N\] (a wheel load is about 1e5 N).
pub const MAX_NORMAL_FORCE: f64 = 1e10;
/// Largest penetration (overlap) of a Hertz patch \[m\].
pub const MAX_PENETRATION: f64 = 0.1;

fn ensure_curvature(name: &'static str, value: f64) -> Result<(), ParamError> {
    ensure_param(
        value.is_finite() && (MIN_CURVATURE..=MAX_CURVATURE).contains(&value),
        name,
        value,
        "a relative curvature > 0 1/m, in [1e-6, 1e9] 1/m (Hertz theory needs non-conformal contact)",
    )
}

impl HertzShape {
    /// Solves the ellipse shape for relative curvatures A (rolling direction) and B (lateral)
    /// [1/m]. Errors: A or B not finite or <= 0 (conformal contact).
    ///
    /// Each curvature must lie in [[`MIN_CURVATURE`], [`MAX_CURVATURE`]] = [1e-6, 1e9] 1/m
    /// (radii from 1 nm to 1000 km).
    pub fn new(curvature_x: f64, curvature_y: f64) -> Result<Self> {
        ensure_curvature("A (relative curvature, rolling direction)", curvature_x)?;
        ensure_curvature("B (relative curvature, lateral)", curvature_y)?;
        let (a1, a2, major_along_x) = if curvature_x <= curvature_y {
            (curvature_x, curvature_y, true)
        } else {
            (curvature_y, curvature_x, false)
        };
        let target = (a2 / a1).ln();
        let (g, el, evaluations) = solve_axis_ratio(target);
        let major_coef = (3.0 * el.p / (2.0 * std::f64::consts::PI * a1)).cbrt();
        let penetration_coef = 3.0 * el.k / (2.0 * std::f64::consts::PI * major_coef);
        Ok(HertzShape {
            curvature_x,
            curvature_y,
            axis_ratio: g,
            major_along_x,
            ellip_k: el.k,
            ellip_e: el.e,
            evaluations,
            major_coef,
            penetration_coef,
        })
    }

    /// Eccentricity e = sqrt(1 - g²) [-].
    pub fn eccentricity(&self) -> f64 {
        ((1.0 - self.axis_ratio) * (1.0 + self.axis_ratio)).sqrt()
    }

    /// Semi-axis ratio a/b (rolling over lateral) [-].
    pub fn a_over_b(&self) -> f64 {
        if self.major_along_x {
            1.0 / self.axis_ratio
        } else {
            self.axis_ratio
        }
    }

    /// Hertz constant K (N = K δ^1.5) for this shape and material [N/m^1.5].
    pub fn hertz_constant(&self, material: &Material) -> f64 {
        material.contact_modulus() / (self.penetration_coef * self.penetration_coef.sqrt())
    }

    fn patch(&self, major: f64, normal_force: f64, penetration: f64, k: f64) -> HertzContact {
        let minor = major * self.axis_ratio;
        let (a, b) = if self.major_along_x {
            (major, minor)
        } else {
            (minor, major)
        };
        // a * b underflows to 0 for a subnormal force (p_max ~ N^(1/3) -> 0 there)
        let p_max = if normal_force > 0.0 && a * b > 0.0 {
            3.0 * normal_force / (2.0 * std::f64::consts::PI * a * b)
        } else {
            0.0
        };
        HertzContact {
            a,
            b,
            penetration,
            normal_force,
            hertz_constant: k,
            tangent_stiffness: 1.5 * k * penetration.sqrt(),
            p_max,
        }
    }

    /// The patch under normal force N \[N\] (>= 0; N = 0 gives a zero patch). No allocation.
    pub fn contact_from_force(
        &self,
        normal_force: f64,
        material: &Material,
    ) -> Result<HertzContact> {
        ensure_param(
            normal_force.is_finite() && (0.0..=MAX_NORMAL_FORCE).contains(&normal_force),
            "normal_force",
            normal_force,
            "a force in [0, 1e10] N",
        )?;
        let s = (normal_force / material.contact_modulus()).cbrt();
        let penetration = self.penetration_coef * s * s;
        Ok(self.patch(
            self.major_coef * s,
            normal_force,
            penetration,
            self.hertz_constant(material),
        ))
    }

    /// The patch at penetration δ \[m\]; δ <= 0 means the bodies are apart: zero force and patch.
    /// This is the simulation's path δ -> N = K δ^1.5 -> a, b. No allocation.
    pub fn contact_from_penetration(
        &self,
        penetration: f64,
        material: &Material,
    ) -> Result<HertzContact> {
        ensure_param(
            penetration.is_finite() && penetration <= MAX_PENETRATION,
            "penetration",
            penetration,
            "a finite penetration <= 0.1 m (<= 0: no contact)",
        )?;
        let k = self.hertz_constant(material);
        if penetration <= 0.0 {
            return Ok(self.patch(0.0, 0.0, 0.0, k));
        }
        // (N/E*)^(1/3) = sqrt(δ / penetration_coef)
        let s = (penetration / self.penetration_coef).sqrt();
        let normal_force = k * penetration * penetration.sqrt();
        Ok(self.patch(self.major_coef * s, normal_force, penetration, k))
    }
}

/// Starting point u0 = ln g for ln(A2/A1) = `target`: Greenwood's $-\tfrac23 L$ plus a fitted
/// correction $L^2 P_6(L)$ (least squares on the exact solution for L in [0, 6.5], i.e. a/b
/// up to about 50; |u0 - u| < 1.3e-5 there), Greenwood's alone beyond. Only a starting value:
/// the Newton iteration then solves the exact equation.
fn initial_guess(target: f64) -> f64 {
    const P6: [f64; 7] = [
        1.444_486_455_307_287_2e-7,
        -4.087_166_825_233_799e-6,
        4.486_000_434_392_685e-5,
        -2.127_569_655_569_231e-4,
        7.439_577_160_471_905e-5,
        3.061_481_277_015_370_3e-3,
        1.097_507_101_077_71e-6,
    ];
    let greenwood = -target * (2.0 / 3.0);
    if target > 6.5 {
        return greenwood;
    }
    let p = P6.iter().fold(0.0, |acc, c| acc * target + c);
    greenwood + target * target * p
}

/// Solves ln(A2/A1) = `target` (>= 0) for g; returns g, the elliptic values at g and the
/// number of elliptic evaluations.
///
/// Newton in u = ln g from [`initial_guess`]. Economies that keep it at 1-2 AGM evaluations
/// for a/b up to about 50 (3-4 beyond): near the root ln(1+r)
/// and exp(-du) are replaced by their Taylor series (the iterate only has to be *near* the
/// Newton point, its elliptic values are then computed exactly), and once the step is below
/// 1e-7 the last step is applied to K and P by their exact derivatives dK/du = -J,
/// dP/du = -W instead of a new AGM (second-order error ~1e-14).
fn solve_axis_ratio(target: f64) -> (f64, Elliptic, u32) {
    if target <= 0.0 {
        return (1.0, elliptic(1.0), 0);
    }
    let ratio = target.exp();
    // Bracket in u = ln g: (A1/A2)^(2/3) <= g <= (A1/A2)^(1/2); widened a little for safety.
    let mut lo = -target * (2.0 / 3.0) - 1e-3;
    let mut hi = -0.5 * target;
    let mut u = initial_guess(target);
    let mut g = u.exp();
    let mut evaluations = 0;
    loop {
        let mut el = elliptic(g);
        evaluations += 1;
        // F(u) = ln(J / (g^2 P A2/A1)), decreasing in u
        let r = el.j / (g * g * el.p * ratio) - 1.0;
        let f = if r.abs() < 1e-3 {
            r * (1.0 - r * (0.5 - r * (1.0 / 3.0 - 0.25 * r)))
        } else {
            r.ln_1p()
        };
        if f == 0.0 || evaluations >= 100 {
            return (g, el, evaluations);
        }
        if f > 0.0 {
            lo = u;
        } else {
            hi = u;
        }
        // slope = -3 + K W / (J P); du = -f / slope with one division
        let jp = el.j * el.p;
        let du = -f * jp / (el.k * el.w - 3.0 * jp);
        if du.abs() < 1e-7 {
            // last step by the exact derivatives, no further AGM
            let dg = g * du * (1.0 + 0.5 * du);
            let m = (1.0 - (g + dg)) * (1.0 + (g + dg));
            el.k -= el.j * du;
            el.p -= el.w * du;
            el.e = el.k - m * el.p;
            return (g + dg, el, evaluations);
        }
        let next = u + du;
        if next > lo && next < hi {
            u = next;
            g *= if du.abs() < 1e-2 {
                1.0 + du * (1.0 + du * (0.5 + du * (1.0 / 6.0 + du / 24.0)))
            } else {
                du.exp()
            };
        } else {
            u = 0.5 * (lo + hi);
            g = u.exp();
        }
    }
}

/// Hertz contact under normal force N \[N\] for relative curvatures A (rolling direction) and
/// B (lateral) [1/m]: shape solve plus scaling. No heap allocation.
///
/// ```
/// use wheelrail_core::{hertz, Material};
/// let c = hertz(0.8464, 2.406, 82e3, &Material::steel()).unwrap();
/// assert!((c.p_max / 1223e6 - 1.0).abs() < 1e-3);   // CONTACT fastsim.inp case 1
/// assert!((c.penetration / 9.266e-5 - 1.0).abs() < 1e-3);
/// ```
pub fn hertz(
    curvature_x: f64,
    curvature_y: f64,
    normal_force: f64,
    material: &Material,
) -> Result<HertzContact> {
    HertzShape::new(curvature_x, curvature_y)?.contact_from_force(normal_force, material)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn elliptic_matches_known_values() {
        // K(m = 0.5) = 1.854074677301372, E(m = 0.5) = 1.350643881047675 (the lemniscate
        // values, Abramowitz & Stegun ch. 17; also mpmath ellipk/ellipe)
        let el = elliptic(0.5f64.sqrt());
        assert!((el.k - 1.854_074_677_301_372).abs() < 1e-14);
        assert!((el.e - 1.350_643_881_047_675).abs() < 1e-14);
        // circle: K = E = pi/2, P = J = pi/4, W = 3 pi / 16
        let el = elliptic(1.0);
        assert_eq!(el.k, PI / 2.0);
        assert!((el.p - PI / 4.0).abs() < 1e-15 && (el.j - PI / 4.0).abs() < 1e-15);
        assert!((el.w - 3.0 * PI / 16.0).abs() < 1e-15);
        // near the circle P is the series (pi/2)(1/2 + 3 m/16 + 15 m^2/128 + ...)
        let g: f64 = 1.0 - 1e-7;
        let m = (1.0 - g) * (1.0 + g);
        let el = elliptic(g);
        let p_series = PI / 2.0 * (0.5 + 3.0 * m / 16.0 + 15.0 * m * m / 128.0);
        assert!(
            (el.p / p_series - 1.0).abs() < 1e-14,
            "{}",
            el.p / p_series - 1.0
        );
        // very elongated: K ~ ln(4/g), E ~ 1 + g^2/2 (ln(4/g) - 1/2)
        let g = 1e-6;
        let el = elliptic(g);
        assert!((el.k - (4.0 / g).ln()).abs() < 1e-10);
        assert!((el.e - 1.0).abs() < 1e-10);
    }

    #[test]
    fn slope_formula_matches_finite_difference() {
        for &g in &[0.999, 0.7, 0.3, 0.05, 1e-3] {
            let f = |g: f64| {
                let el = elliptic(g);
                (el.j / (g * g * el.p)).ln()
            };
            let h: f64 = 1e-6;
            let fd = (f(g * h.exp()) - f(g * (-h).exp())) / (2.0 * h);
            let el = elliptic(g);
            let slope = -3.0 + el.k * el.w / (el.j * el.p);
            assert!((slope - fd).abs() < 1e-6, "g {g}: {slope} vs {fd}");
            assert!((-2.0..=-1.5).contains(&slope), "g {g}: slope {slope}");
        }
    }
}
