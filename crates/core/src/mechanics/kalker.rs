//! Kalker's creepage and spin coefficients and his linear theory of rolling contact.
//!
//! # Linear theory (Kalker 1967; Kalker 1990, *Three-dimensional elastic bodies in rolling
//! contact*, Sec. 1.7 and Appendix E)
//! For vanishing creepages the whole patch adheres and the forces on the wheel are linear in
//! the creepages (creepage = (v_wheel − v_rail)/V, forces oppose it):
//! $$F_x = -G a b\, C_{11}\,\xi,\qquad F_y = -G a b\,(C_{22}\,\eta + \sqrt{ab}\, C_{23}\,\varphi),$$
//! $$M_z = -G (ab)^{3/2} (-C_{23}\,\eta + \sqrt{ab}\, C_{33}\,\varphi).$$
//! This ignores friction: it is valid only while $|F| \ll \mu N$ (see [`crate::mechanics::creep::fastsim`](mod@crate::mechanics::creep::fastsim)).
//!
//! # Coefficients
//! The numbers are Kalker's Table E.3 (Kalker 1990; from Kalker 1967), as given in
//! `shared/data/kalker_coefficients.csv` and compiled in as [`TABLE_A_OVER_B`] and
//! [`TABLE_B_OVER_A`] (a test checks them against that file). The table has two branches,
//! $g = a/b \le 1$ and $g = b/a \le 1$, each at $g = 0.1, 0.2, \dots, 1$ and
//! $\nu = 0, 0.25, 0.5$ (a = semi-axis in the rolling direction).
//!
//! **Interpolation is done on 1/C**: piecewise linear in g within the branch and quadratic
//! (Lagrange through ν = 0, 0.25, 0.5) in ν — the tensor product of the two, applied to the
//! reciprocals, so the tabulated values are reproduced exactly. Why 1/C: the flexibilities
//! $L = 8a/(3CG)$ that FASTSIM uses are proportional to 1/C; several coefficients grow like
//! 1/g (C33 for a/b → 0, C11, C22, C23 for b/a → 0), where 1/C is nearly linear in g; and the
//! ν-dependence $C \propto 1/(1-\nu)$ of the narrow-ellipse limit is reproduced exactly by a
//! quadratic in ν on 1/C, not on C. Measured on the table itself (leave every other node out,
//! predict it from its neighbours at double spacing): the mean relative error over all
//! coefficients is 0.95 % on 1/C against 3.2 % on C, the worst 11 % against 46 %.
//! (CONTACT's `linrol` interpolates C linearly in g and 1/C in ν.)
//!
//! # Outside the table (g < 0.1 on either branch)
//! The g → 0 asymptotes, $\Lambda = \ln(16/g^2)$, for C11, C22, C23 as CONTACT's `linrol`
//! (Vollebregt, `m_hertz.f90`) uses them beside Kalker's Table E.3 (Kalker 1990, Appendix E;
//! Kalker 1967); the book itself could not be consulted here:
//! * a/b = g → 0: $C_{11} = \pi^2/(4(1-\nu))$, $C_{22} = \pi^2/4$,
//!   $C_{23} = \frac{\pi\sqrt g}{3(1-\nu)}\bigl(1 + \nu(\Lambda/2 + \ln 4 - 5)\bigr)$;
//!   and $C_{33} = \pi^2/(16(1-\nu) g)$, **derived here** from the strip (plane-strain) limit
//!   that yields the $C_{11}$ asymptote: each strip carries $\pi G a(y) w_x / (2(1-\nu))$ per
//!   unit width, and spin gives $w_x = -\varphi y$, so
//!   $M_z = -\frac{\pi G\varphi}{2(1-\nu)}\int y^2 a(y)\,dy = -\frac{\pi^2 G a b^3}{16(1-\nu)}\varphi$;
//!   it is within 5 % of the table at g = 0.1;
//! * b/a = g → 0: $C_{11} = \frac{2\pi}{g(\Lambda-2\nu)}\bigl(1 + \frac{3-\ln 4}{\Lambda - 2\nu}\bigr)$,
//!   $C_{22} = \frac{2\pi}{g W}\bigl(1 + \frac{(1-\nu)(3 - \ln 4)}{W}\bigr)$ with
//!   $W = (1-\nu)\Lambda + 2\nu$,
//!   $C_{23} = \frac{2\pi}{3 g^{3/2}((1-\nu)\Lambda - 2 + 4\nu)}$.
//!
//! At g = 0.1 the asymptotes differ from the table by up to 6 %; to keep C continuous (CONTACT
//! switches with a jump), the ratio table/asymptote at g = 0.1 is faded linearly to 1 as g → 0:
//! $C(g) = C_\infty(g)\,[1 + (g/0.1)(C_{tab}(0.1)/C_\infty(0.1) - 1)]$.
//! **C33 on the b/a branch**: no published asymptote was found to cite, so there 1/C33 is
//! continued linearly in g from the last table interval (g = 0.1, 0.2); it stays positive and
//! bounded. C33 enters only the spin moment of the linear theory (FASTSIM does not use it).

use serde::{Deserialize, Serialize};

use crate::error::{Result, ensure_param};
use crate::mechanics::hertz::ensure_poisson;

/// Kalker's coefficients C11, C22, C23, C33 [-] at one a/b and ν.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct KalkerCoefficients {
    /// Longitudinal creepage coefficient C11 [-], e.g. 5.204 at a/b = 2, ν = 0.28.
    pub c11: f64,
    /// Lateral creepage coefficient C22 [-], e.g. 4.971.
    pub c22: f64,
    /// Lateral/spin coupling coefficient C23 [-], e.g. 2.657.
    pub c23: f64,
    /// Spin coefficient C33 [-].
    pub c33: f64,
}

/// Kalker 1990 Table E.3, branch a/b <= 1: rows g = a/b = 0.1 ... 1.0; columns g, then
/// C11, C22, C23, C33 each at ν = 0, 0.25, 0.5.
#[allow(clippy::approx_constant)] // 3.14 is a tabulated C22, not π
pub const TABLE_A_OVER_B: [[f64; 13]; 10] = [
    [
        0.1, 2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7,
    ],
    [
        0.2, 2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66,
    ],
    [
        0.3, 2.68, 3.44, 4.8, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72,
    ],
    [
        0.4, 2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.72, 0.823, 0.977, 2.02, 2.32, 2.77,
    ],
    [
        0.5, 2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22,
    ],
    [
        0.6, 2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.93, 1.03, 1.18, 1.56, 1.69, 1.86,
    ],
    [
        0.7, 3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.52, 1.66,
    ],
    [
        0.8, 3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.4, 1.34, 1.39, 1.5,
    ],
    [
        0.9, 3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.3, 1.37,
    ],
    [
        1.0, 3.4, 4.12, 5.2, 3.4, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.22, 1.27,
    ],
];

/// Kalker 1990 Table E.3, branch b/a <= 1: rows g = b/a = 0.1 ... 1.0 (ascending g, i.e.
/// a/b descending from 10 to 1); columns as in [`TABLE_A_OVER_B`].
#[allow(clippy::approx_constant)]
pub const TABLE_B_OVER_A: [[f64; 13]; 10] = [
    [
        0.1, 10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.519, 0.328,
    ],
    [
        0.2, 6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.594, 0.424,
    ],
    [
        0.3, 5.57, 6.34, 7.34, 5.57, 6.4, 7.51, 3.79, 4.32, 5.01, 0.868, 0.673, 0.522,
    ],
    [
        0.4, 4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.7, 0.912, 0.752, 0.62,
    ],
    [
        0.5, 4.37, 5.1, 6.11, 4.37, 4.9, 5.56, 2.35, 2.62, 2.96, 0.958, 0.831, 0.719,
    ],
    [
        0.6, 4.06, 4.78, 5.8, 4.06, 4.5, 5.04, 2.01, 2.23, 2.5, 1.01, 0.91, 0.833,
    ],
    [
        0.7, 3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.975, 0.926,
    ],
    [
        0.8, 3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.1, 1.06, 1.04,
    ],
    [
        0.9, 3.51, 4.22, 5.3, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.14, 1.16,
    ],
    [
        1.0, 3.4, 4.12, 5.2, 3.4, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.22, 1.27,
    ],
];

/// Smallest tabulated g on each branch.
const G_MIN: f64 = 0.1;

/// Lagrange weights through ν = 0, 0.25, 0.5.
#[inline]
fn nu_weights(nu: f64) -> [f64; 3] {
    [
        8.0 * (nu - 0.25) * (nu - 0.5),
        -16.0 * nu * (nu - 0.5),
        8.0 * nu * (nu - 0.25),
    ]
}

/// 1/C interpolated at row fraction `pos` (g = 0.1 (pos + 1), may be < 0 for extrapolation
/// below the first row), coefficient `c` in 0..4, ν weights `w`.
#[inline]
fn inv_table(table: &[[f64; 13]; 10], pos: f64, c: usize, w: &[f64; 3]) -> f64 {
    let i = (pos.floor() as isize).clamp(0, 8) as usize;
    let t = pos - i as f64;
    let mut inv = 0.0;
    for k in 0..3 {
        let lo = 1.0 / table[i][1 + 3 * c + k];
        let hi = 1.0 / table[i + 1][1 + 3 * c + k];
        inv += w[k] * (lo + t * (hi - lo));
    }
    inv
}

/// The g -> 0 asymptotes of (C11, C22, C23, C33); C33 is `None` where none is published
/// (b/a branch).
fn asymptotes(narrow_in_rolling: bool, g: f64, nu: f64) -> [Option<f64>; 4] {
    use std::f64::consts::PI;
    let lam = (16.0 / (g * g)).ln();
    let ln4 = 4.0f64.ln();
    if narrow_in_rolling {
        // a/b = g -> 0
        [
            Some(PI * PI / (4.0 * (1.0 - nu))),
            Some(PI * PI / 4.0),
            Some(PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * (0.5 * lam + ln4 - 5.0))),
            Some(PI * PI / (16.0 * (1.0 - nu) * g)),
        ]
    } else {
        // b/a = g -> 0
        let s = lam - 2.0 * nu;
        let w = (1.0 - nu) * lam + 2.0 * nu;
        [
            Some(2.0 * PI / (s * g) * (1.0 + (3.0 - ln4) / s)),
            Some(2.0 * PI / (g * w) * (1.0 + (1.0 - nu) * (3.0 - ln4) / w)),
            Some(2.0 * PI / (3.0 * g * g.sqrt() * ((1.0 - nu) * lam - 2.0 + 4.0 * nu))),
            None,
        ]
    }
}

/// Kalker's coefficients at semi-axis ratio a/b (a rolling direction) and Poisson's ratio ν.
///
/// Errors: a/b not finite or outside [1e-8, 1e8] (the g -> 0 asymptotes are used far
/// beyond the table's 0.1, but not where they overflow); ν outside [0, 0.5). No allocation.
///
/// ```
/// // the values CONTACT uses for its fastsim.inp cases (a/b = 2, nu = 0.28)
/// let c = wheelrail_core::kalker_coefficients(2.0, 0.28).unwrap();
/// assert!((c.c11 / 5.204 - 1.0).abs() < 2e-3);
/// assert!((c.c22 / 4.971 - 1.0).abs() < 2e-3);
/// assert!((c.c23 / 2.657 - 1.0).abs() < 2e-3);
/// ```
pub fn kalker_coefficients(a_over_b: f64, poisson: f64) -> Result<KalkerCoefficients> {
    ensure_param(
        a_over_b.is_finite() && (1e-8..=1e8).contains(&a_over_b),
        "a_over_b",
        a_over_b,
        "a semi-axis ratio in [1e-8, 1e8]",
    )?;
    ensure_poisson(poisson)?;
    let narrow_in_rolling = a_over_b <= 1.0;
    let (g, table) = if narrow_in_rolling {
        (a_over_b, &TABLE_A_OVER_B)
    } else {
        (1.0 / a_over_b, &TABLE_B_OVER_A)
    };
    let w = nu_weights(poisson);
    let mut out = [0.0; 4];
    if g >= G_MIN {
        let pos = g / G_MIN - 1.0;
        for (c, o) in out.iter_mut().enumerate() {
            *o = 1.0 / inv_table(table, pos, c, &w);
        }
    } else {
        let asym = asymptotes(narrow_in_rolling, g, poisson);
        let asym0 = asymptotes(narrow_in_rolling, G_MIN, poisson);
        let fade = g / G_MIN;
        for c in 0..4 {
            out[c] = match (asym[c], asym0[c]) {
                (Some(cg), Some(c0)) => {
                    let tab0 = 1.0 / inv_table(table, 0.0, c, &w);
                    cg * (1.0 + fade * (tab0 / c0 - 1.0))
                }
                // linear continuation of 1/C below the first row
                _ => 1.0 / inv_table(table, g / G_MIN - 1.0, c, &w),
            };
        }
    }
    Ok(KalkerCoefficients {
        c11: out[0],
        c22: out[1],
        c23: out[2],
        c33: out[3],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a / b - 1.0).abs() <= tol
    }

    #[test]
    fn reproduces_every_table_node() {
        for (table, inv) in [(&TABLE_A_OVER_B, false), (&TABLE_B_OVER_A, true)] {
            for row in table.iter() {
                let aob = if inv { 1.0 / row[0] } else { row[0] };
                for (k, nu) in [0.0, 0.25, 0.4999999999].iter().enumerate() {
                    let c = kalker_coefficients(aob, *nu).unwrap();
                    let got = [c.c11, c.c22, c.c23, c.c33];
                    for i in 0..4 {
                        assert!(
                            close(got[i], row[1 + 3 * i + k], 1e-8),
                            "{row:?} nu {nu} C{i}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn continuous_at_the_table_edges_and_asymptotic_below() {
        for nu in [0.0, 0.28, 0.45] {
            for aob in [0.1, 10.0] {
                let inside = kalker_coefficients(aob, nu).unwrap();
                let below = kalker_coefficients(
                    if aob < 1.0 {
                        aob * (1.0 - 1e-9)
                    } else {
                        aob * (1.0 + 1e-9)
                    },
                    nu,
                )
                .unwrap();
                for (x, y) in [
                    (inside.c11, below.c11),
                    (inside.c22, below.c22),
                    (inside.c23, below.c23),
                    (inside.c33, below.c33),
                ] {
                    assert!(close(x, y, 1e-7), "a/b {aob} nu {nu}: {x} {y}");
                }
            }
            // far outside the table the published asymptotes take over (fade factor g/0.1)
            let g = 1e-4;
            let n = kalker_coefficients(g, nu).unwrap();
            let a = asymptotes(true, g, nu);
            assert!(close(n.c11, a[0].unwrap(), 1e-4) && close(n.c33, a[3].unwrap(), 1e-4));
            let l = kalker_coefficients(1.0 / g, nu).unwrap();
            let a = asymptotes(false, g, nu);
            assert!(close(l.c11, a[0].unwrap(), 1e-4) && close(l.c23, a[2].unwrap(), 1e-4));
            assert!(l.c33 > 0.0 && l.c33.is_finite());
        }
    }

    #[test]
    fn bad_input() {
        assert!(kalker_coefficients(0.0, 0.28).is_err());
        assert!(kalker_coefficients(f64::NAN, 0.28).is_err());
        assert!(kalker_coefficients(1.0, 0.5).is_err());
        assert!(kalker_coefficients(1.0, -0.1).is_err());
    }
}
