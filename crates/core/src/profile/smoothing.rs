//! Smoothing cubic splines for measured profiles (Reinsch 1967).
//!
//! Given points $(s_i, f_i)$, $i = 0 \dots n-1$, with weights $w_i > 0$ (default 1), the
//! smoothing spline $g$ minimises
//! $$ \sum_i w_i \left(f_i - g(s_i)\right)^2 + \lambda \int g''(s)^2\, ds . $$
//! The minimiser is a natural cubic spline with knots at the $s_i$ (Reinsch 1967; Green &
//! Silverman, *Nonparametric Regression and Generalized Linear Models*, 1994, sec. 2.3). With
//! $h_i = s_{i+1} - s_i$, the tridiagonal $Q$ ($n \times (n-2)$, column $j$ for the interior
//! knot $i = j + 1$: $1/h_{i-1}$, $-1/h_{i-1} - 1/h_i$, $1/h_i$ on rows $i-1, i, i+1$) and
//! $R$ ($(n-2)^2$, $R_{jj} = (h_{i-1} + h_i)/3$, $R_{j,j+1} = h_i/6$), the interior second
//! derivatives $\gamma$ solve the symmetric positive definite **pentadiagonal** system
//! $$ (R + \lambda\, Q^\top W^{-1} Q)\, \gamma = Q^\top f, $$
//! and the fitted values are $g = f - \lambda W^{-1} Q \gamma$; the end second derivatives are
//! zero (natural ends). The system is solved with **faer's sparse Cholesky** (`sparse-linalg`
//! feature; O(n) for this band), the symbolic factorisation shared between the λ values that
//! [`smoothing_spline_rms`] tries.
//!
//! Limits: $\lambda = 0$ is the natural interpolating spline; $\lambda \to \infty$ the weighted
//! least-squares straight line (approached as $1/\lambda$ until the system's condition,
//! which grows like $n^4$, floors it: about 1e-8 m for 1300 points over an S1002). Units: with `s` and `f` in m, $\lambda$ is in [m^3]. On a
//! uniform grid of spacing $h$ with unit weights the sum is $\approx h^{-1}\int (f-g)^2 ds$,
//! so the spline acts as a low-pass filter of gain $1/(1 + \lambda h (2\pi/L)^4)$ at
//! wavelength $L$: it halves wavelengths of about $L_{1/2} = 2\pi (\lambda h)^{1/4}$.
//!
//! Natural ends: $g'' = 0$ at both ends biases the fit where the true profile is strongly
//! curved at its end. On an S1002 measured to its flange back (where $f_w'' \approx 1.7$
//! 1/mm) with 5 µm noise, the discrepancy-principle fit is off by about 11 µm RMS over the
//! first 1.5 mm and 2 µm elsewhere. Give the end points larger weights, or trim the profile
//! there.
//!
//! Choosing λ: give it directly ([`smoothing_spline`]) or give the RMS residual you expect from
//! the measurement noise ([`smoothing_spline_rms`], the discrepancy principle): the residual
//! RMS grows monotonically with λ from 0 to that of the least-squares line.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::SymbolicLlt;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Col, Side};

use crate::error::{ProfileError, ensure_non_negative};

use super::spline::{CubicSpline, validate_points};

/// A fitted smoothing spline and how it fits.
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothingFit {
    /// The smoothing spline (natural ends), knots at the data points.
    pub spline: CubicSpline,
    /// Smoothing parameter λ used [m^3] (with `s`, `f` in m).
    pub lambda: f64,
    /// Weighted RMS residual $\sqrt{\sum w_i r_i^2 / \sum w_i}$ \[m\], e.g. 5e-6.
    pub rms_residual: f64,
    /// Largest |residual| \[m\].
    pub max_residual: f64,
}

/// The pentadiagonal system of one point set, factorised symbolically once.
struct Reinsch<'a> {
    s: &'a [f64],
    f: &'a [f64],
    /// 1/w_i
    winv: Vec<f64>,
    h: Vec<f64>,
    symbolic: SymbolicLlt<usize>,
    /// Q^T f
    qtf: Col<f64>,
}

impl<'a> Reinsch<'a> {
    fn new(s: &'a [f64], f: &'a [f64], weights: Option<&[f64]>) -> Result<Self, ProfileError> {
        validate_points(s, f)?;
        let n = s.len();
        let winv = match weights {
            None => vec![1.0; n],
            Some(w) => {
                if w.len() != n {
                    return Err(ProfileError::LengthMismatch {
                        s_len: n,
                        f_len: w.len(),
                    });
                }
                w.iter()
                    .map(|&wi| {
                        crate::error::ensure_positive("weights", wi)?;
                        Ok(1.0 / wi)
                    })
                    .collect::<Result<Vec<f64>, ProfileError>>()?
            }
        };
        let h: Vec<f64> = s.windows(2).map(|x| x[1] - x[0]).collect();
        let m = n - 2;
        let qtf = Col::from_fn(m, |j| {
            let i = j + 1;
            (f[i + 1] - f[i]) / h[i] - (f[i] - f[i - 1]) / h[i - 1]
        });
        let pattern = band_triplets(
            &vec![1.0; m],
            &vec![1.0; m.saturating_sub(1)],
            &vec![1.0; m.saturating_sub(2)],
        );
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(m, m, &pattern)
            .map_err(|e| ProfileError::Geometry(format!("smoothing system: {e:?}")))?;
        let symbolic = SymbolicLlt::try_new(mat.symbolic(), Side::Lower)
            .map_err(|e| ProfileError::Geometry(format!("smoothing system: {e:?}")))?;
        Ok(Self {
            s,
            f,
            winv,
            h,
            symbolic,
            qtf,
        })
    }

    /// Row r of Q: up to three (column, value) pairs.
    fn q_row(&self, r: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let m = self.s.len() - 2;
        let h = &self.h;
        // column j = r - 2 (knot r - 1, row = knot + 1): 1/h[r-1]
        // column j = r - 1 (knot r): -1/h[r-1] - 1/h[r]
        // column j = r     (knot r + 1, row = knot - 1): 1/h[r]
        let a = (r >= 2 && r - 2 < m).then(|| (r - 2, 1.0 / h[r - 1]));
        let b = (r >= 1 && r - 1 < m).then(|| (r - 1, -1.0 / h[r - 1] - 1.0 / h[r]));
        let c = (r < m).then(|| (r, 1.0 / h[r]));
        [a, b, c].into_iter().flatten()
    }

    /// Fitted values g and interior second derivatives γ for `lambda`.
    fn solve(&self, lambda: f64) -> Result<(Vec<f64>, Vec<f64>), ProfileError> {
        let n = self.s.len();
        let m = n - 2;
        let h = &self.h;
        let mut diag: Vec<f64> = (0..m).map(|j| (h[j] + h[j + 1]) / 3.0).collect();
        let mut off1: Vec<f64> = (0..m.saturating_sub(1)).map(|j| h[j + 1] / 6.0).collect();
        let mut off2 = vec![0.0; m.saturating_sub(2)];
        if lambda > 0.0 {
            for r in 0..n {
                let d = lambda * self.winv[r];
                let row: Vec<(usize, f64)> = self.q_row(r).collect();
                for &(ja, va) in &row {
                    for &(jb, vb) in &row {
                        match ja.checked_sub(jb) {
                            Some(0) => diag[ja] += d * va * vb,
                            Some(1) => off1[jb] += d * va * vb,
                            Some(2) => off2[jb] += d * va * vb,
                            _ => {}
                        }
                    }
                }
            }
        }
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(
            m,
            m,
            &band_triplets(&diag, &off1, &off2),
        )
        .map_err(|e| ProfileError::Geometry(format!("smoothing system: {e:?}")))?;
        let llt = faer::sparse::linalg::solvers::Llt::try_new_with_symbolic(
            self.symbolic.clone(),
            mat.as_ref(),
            Side::Lower,
        )
        .map_err(|e| {
            ProfileError::Geometry(format!(
                "smoothing system not positive definite at lambda = {lambda}: {e:?}"
            ))
        })?;
        let mut gamma = self.qtf.clone();
        llt.solve_in_place(gamma.as_mat_mut());
        let gamma: Vec<f64> = (0..m).map(|j| gamma[j]).collect();
        let g: Vec<f64> = (0..n)
            .map(|r| {
                let qg: f64 = self.q_row(r).map(|(j, v)| v * gamma[j]).sum();
                self.f[r] - lambda * self.winv[r] * qg
            })
            .collect();
        Ok((g, gamma))
    }

    fn residuals(&self, g: &[f64]) -> (f64, f64) {
        let (mut num, mut den, mut max) = (0.0, 0.0, 0.0f64);
        for ((&fi, &gi), &wi) in self.f.iter().zip(g).zip(&self.winv) {
            let r = fi - gi;
            num += r * r / wi;
            den += 1.0 / wi;
            max = max.max(r.abs());
        }
        ((num / den).sqrt(), max)
    }

    fn fit(&self, lambda: f64) -> Result<SmoothingFit, ProfileError> {
        let (g, _) = self.solve(lambda)?;
        // The spline through g is C2 only if R gamma = Q^T g holds exactly. For large lambda
        // on very uneven knots the pentadiagonal system is ill-conditioned and its gamma
        // satisfies that only to ~1e-9; the natural-spline system for g is tridiagonal and
        // strictly diagonally dominant, so gamma is recomputed from it.
        let gamma = self.natural_second(&g);
        let (rms_residual, max_residual) = self.residuals(&g);
        let mut second = Vec::with_capacity(self.s.len());
        second.push(0.0);
        second.extend_from_slice(&gamma);
        second.push(0.0);
        Ok(SmoothingFit {
            spline: CubicSpline::from_parts(self.s.to_vec(), g, second)?,
            lambda,
            rms_residual,
            max_residual,
        })
    }

    /// Interior second derivatives of the natural interpolating spline through `g`:
    /// $R \gamma = Q^\top g$ by the Thomas algorithm.
    fn natural_second(&self, g: &[f64]) -> Vec<f64> {
        let h = &self.h;
        let m = self.s.len() - 2;
        let rhs: Vec<f64> = (0..m)
            .map(|j| (g[j + 2] - g[j + 1]) / h[j + 1] - (g[j + 1] - g[j]) / h[j])
            .collect();
        let mut c = vec![0.0; m];
        let mut x = vec![0.0; m];
        let mut beta = (h[0] + h[1]) / 3.0;
        x[0] = rhs[0] / beta;
        for j in 1..m {
            c[j - 1] = h[j] / 6.0 / beta;
            beta = (h[j] + h[j + 1]) / 3.0 - h[j] / 6.0 * c[j - 1];
            x[j] = (rhs[j] - h[j] / 6.0 * x[j - 1]) / beta;
        }
        for j in (0..m.saturating_sub(1)).rev() {
            x[j] -= c[j] * x[j + 1];
        }
        x
    }

    /// RMS residual of the weighted least-squares line (the λ → ∞ limit).
    fn line_rms(&self) -> f64 {
        let (a, b) = least_squares_line(self.s, self.f, &self.winv);
        let g: Vec<f64> = self.s.iter().map(|&x| a + b * x).collect();
        self.residuals(&g).0
    }
}

/// Lower-triangle triplets of a symmetric pentadiagonal matrix.
fn band_triplets(diag: &[f64], off1: &[f64], off2: &[f64]) -> Vec<Triplet<usize, usize, f64>> {
    let mut t = Vec::with_capacity(diag.len() + off1.len() + off2.len());
    for (j, &v) in diag.iter().enumerate() {
        t.push(Triplet::new(j, j, v));
    }
    for (j, &v) in off1.iter().enumerate() {
        t.push(Triplet::new(j + 1, j, v));
    }
    for (j, &v) in off2.iter().enumerate() {
        t.push(Triplet::new(j + 2, j, v));
    }
    t
}

/// Weighted least-squares line f ≈ a + b s with weights 1/winv: returns (a, b).
fn least_squares_line(s: &[f64], f: &[f64], winv: &[f64]) -> (f64, f64) {
    let sw: f64 = winv.iter().map(|v| 1.0 / v).sum();
    let sm = s.iter().zip(winv).map(|(x, v)| x / v).sum::<f64>() / sw;
    let fm = f.iter().zip(winv).map(|(y, v)| y / v).sum::<f64>() / sw;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for ((x, y), v) in s.iter().zip(f).zip(winv) {
        sxx += (x - sm) * (x - sm) / v;
        sxy += (x - sm) * (y - fm) / v;
    }
    let b = sxy / sxx;
    (fm - b * sm, b)
}

/// Smoothing spline through `(s, f)` \[m\] with smoothing parameter `lambda` [m^3] >= 0 and
/// optional weights (> 0, default 1).
///
/// ```
/// use wheelrail_core::profile::smoothing::smoothing_spline;
/// let s: Vec<f64> = (0..50).map(|i| i as f64 * 1e-3).collect();
/// let f: Vec<f64> = s.iter().map(|x| 0.002 * x + 1e-6 * (x * 9e3).sin()).collect();
/// let line = smoothing_spline(&s, &f, None, 1e3).unwrap(); // λ -> ∞: the straight line
/// assert!((line.spline.eval(0.02, &mut 0).unwrap().slope - 0.002).abs() < 1e-4);
/// ```
pub fn smoothing_spline(
    s: &[f64],
    f: &[f64],
    weights: Option<&[f64]>,
    lambda: f64,
) -> Result<SmoothingFit, ProfileError> {
    ensure_non_negative("lambda", lambda)?;
    Reinsch::new(s, f, weights)?.fit(lambda)
}

/// Smoothing spline whose weighted RMS residual is `target_rms` \[m\] (within 1e-6 relative):
/// λ found by bisection on log λ. `target_rms` must lie in [0, RMS residual of the weighted
/// least-squares line); 0 gives the natural interpolating spline.
pub fn smoothing_spline_rms(
    s: &[f64],
    f: &[f64],
    weights: Option<&[f64]>,
    target_rms: f64,
) -> Result<SmoothingFit, ProfileError> {
    ensure_non_negative("target_rms", target_rms)?;
    let sys = Reinsch::new(s, f, weights)?;
    if target_rms == 0.0 {
        return sys.fit(0.0);
    }
    let limit = sys.line_rms();
    if target_rms >= limit {
        return Err(ProfileError::Geometry(format!(
            "target_rms = {target_rms} m is not reachable: the smoothest fit (the \
             least-squares line) leaves an RMS residual of {limit} m; valid range [0, {limit}) m"
        )));
    }
    let rms = |lam: f64| -> Result<f64, ProfileError> {
        let (g, _) = sys.solve(lam)?;
        Ok(sys.residuals(&g).0)
    };
    // Bracket from the natural scale h^3 (mean spacing), by decades.
    let span = s[s.len() - 1] - s[0];
    let hbar = span / (s.len() - 1) as f64;
    let mut lo = hbar.powi(3);
    let mut hi = lo;
    let mut r = rms(lo)?;
    let mut steps = 0;
    if r < target_rms {
        while r < target_rms {
            lo = hi;
            hi *= 10.0;
            r = rms(hi)?;
            steps += 1;
            if steps > 80 {
                break;
            }
        }
    } else {
        while r > target_rms {
            hi = lo;
            lo /= 10.0;
            r = rms(lo)?;
            steps += 1;
            if steps > 80 {
                // the interpolant has zero residual: lambda -> 0 always gets below
                break;
            }
        }
    }
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        let r = rms(mid)?;
        if (r - target_rms).abs() <= 1e-6 * target_rms || hi / lo < 1.0 + 1e-13 {
            return sys.fit(mid);
        }
        if r < target_rms {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    sys.fit((lo * hi).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrix_matches_a_dense_assembly() {
        // Compare the banded assembly of R + lambda Q^T W^-1 Q with a dense one.
        let s = [0.0, 0.3, 0.5, 1.1, 1.4, 2.0, 2.2];
        let f = [0.0, 1.0, 0.0, 2.0, 1.0, 0.5, 0.0];
        let w = [1.0, 2.0, 0.5, 1.0, 3.0, 1.0, 1.0];
        let sys = Reinsch::new(&s, &f, Some(&w)).unwrap();
        let (n, m) = (s.len(), s.len() - 2);
        let mut q = vec![vec![0.0; m]; n];
        for r in 0..n {
            for (j, v) in sys.q_row(r) {
                q[r][j] = v;
            }
        }
        for j in 0..m {
            let i = j + 1;
            let h0 = s[i] - s[i - 1];
            let h1 = s[i + 1] - s[i];
            assert!((q[i - 1][j] - 1.0 / h0).abs() < 1e-12);
            assert!((q[i][j] + 1.0 / h0 + 1.0 / h1).abs() < 1e-12);
            assert!((q[i + 1][j] - 1.0 / h1).abs() < 1e-12);
        }
        // The solution satisfies the normal equations of the dense system.
        let lambda = 0.7;
        let (g, gamma) = sys.solve(lambda).unwrap();
        for j in 0..m {
            let mut lhs = 0.0;
            for k in 0..m {
                let mut a = 0.0;
                if j == k {
                    a += (sys.h[j] + sys.h[j + 1]) / 3.0;
                }
                if k == j + 1 {
                    a += sys.h[j + 1] / 6.0;
                }
                if j == k + 1 {
                    a += sys.h[k + 1] / 6.0;
                }
                for r in 0..n {
                    a += lambda * q[r][j] * q[r][k] / w[r];
                }
                lhs += a * gamma[k];
            }
            let rhs: f64 = (0..n).map(|r| q[r][j] * f[r]).sum();
            assert!((lhs - rhs).abs() < 1e-12, "row {j}: {lhs} vs {rhs}");
        }
        // gamma recomputed from g agrees with the solve's (well-conditioned case)
        let again = sys.natural_second(&g);
        for (a, b) in again.iter().zip(&gamma) {
            assert!((a - b).abs() < 1e-10 * (1.0 + b.abs()), "{a} vs {b}");
        }
        // and g = f - lambda W^-1 Q gamma
        for r in 0..n {
            let qg: f64 = (0..m).map(|j| q[r][j] * gamma[j]).sum();
            assert!((g[r] - (f[r] - lambda * qg / w[r])).abs() < 1e-12);
        }
    }
}
