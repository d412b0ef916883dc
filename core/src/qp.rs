//! The simplex-constrained convex QP of the local personalised adjustment (eq. 3):
//!
//! ```text
//! minimise  f(α) = ½ αᵀ Q α + qᵀ α   subject to  α ≥ 0,  Σ α = 1,
//! ```
//!
//! with `Q` symmetric positive semidefinite (here `Q = 2(AᵀA + λ BᵀB)`). Solved exactly by a
//! primal active-set method (Nocedal & Wright, Alg. 16.3) started at the best vertex. Each
//! equality-constrained subproblem on the free set `F` solves the KKT system
//! `[Q_FF 1; 1ᵀ 0] [p; ν] = [−g_F; 0]` by LU (with a ridge of 1e-13 of the largest diagonal
//! entry for strict convexity), falling back to the minimum-norm least-squares
//! solution (SVD) when `Q_FF` is singular (K larger than the data dimension).
//!
//! Optimality (KKT): with `g = Qα + q` there is `ν` such that `g_i ≥ ν` for all `i`, with
//! equality where `α_i > 0`. [`kkt_residual`] measures the violation.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

/// Tolerance for zero steps and multiplier signs, relative to the problem's scale.
const TOL: f64 = 1e-12;

/// Solves `min ½αᵀQα + qᵀα` on the probability simplex. `Q` must be `K×K` symmetric PSD and
/// `q` of length `K ≥ 1`. Returns the minimiser (an exact optimum up to rounding).
pub fn solve_simplex(q_mat: &DMatrix<f64>, q: &DVector<f64>) -> Result<DVector<f64>> {
    let k = q.len();
    if k == 0 || q_mat.nrows() != k || q_mat.ncols() != k {
        return Err(Error::Numerical(format!(
            "QP dimensions mismatch: Q {}×{}, q {k}",
            q_mat.nrows(),
            q_mat.ncols()
        )));
    }
    if q_mat.iter().chain(q.iter()).any(|v| !v.is_finite()) {
        return Err(Error::Numerical("QP has non-finite coefficients".into()));
    }
    let scale = q_mat.amax().max(q.amax()).max(1e-300);
    // A ridge of 1e-13 of the largest curvature makes the problem strictly convex (a unique
    // optimum, no cycling on flat faces) while moving the optimum by a negligible amount.
    let ridge = 1e-13 * q_mat.diagonal().amax().max(1e-300);
    let q_mat = &(q_mat + DMatrix::identity(k, k) * ridge);
    // Start at the best vertex: f(e_j) = ½Q_jj + q_j.
    let start = (0..k)
        .min_by(|&i, &j| (0.5 * q_mat[(i, i)] + q[i]).total_cmp(&(0.5 * q_mat[(j, j)] + q[j])))
        .unwrap();
    let mut alpha = DVector::zeros(k);
    alpha[start] = 1.0;
    let mut free = vec![false; k];
    free[start] = true;
    for _ in 0..(50 * k + 50) {
        let g = q_mat * &alpha + q;
        let f_idx: Vec<usize> = (0..k).filter(|&i| free[i]).collect();
        let (p_f, nu) = eqp_step(q_mat, &g, &f_idx);
        let step_norm = p_f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if step_norm <= 1e-9 {
            // Stationary on the free face: check multipliers of the bound constraints.
            let worst = (0..k)
                .filter(|&i| !free[i])
                .map(|i| (i, g[i] - nu))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match worst {
                Some((i, mu)) if mu < -TOL * scale => free[i] = true,
                _ => return Ok(alpha),
            }
            continue;
        }
        // Longest feasible step along p (at most 1).
        let mut t = 1.0;
        let mut blocking = None;
        for (j, &i) in f_idx.iter().enumerate() {
            if p_f[j] < 0.0 {
                let ti = -alpha[i] / p_f[j];
                if ti < t {
                    t = ti;
                    blocking = Some(i);
                }
            }
        }
        for (j, &i) in f_idx.iter().enumerate() {
            alpha[i] += t * p_f[j];
        }
        if let Some(b) = blocking {
            alpha[b] = 0.0;
            free[b] = false;
        }
        renormalise(&mut alpha);
    }
    Err(Error::Numerical("simplex QP did not converge".into()))
}

/// Keeps α exactly on the simplex despite rounding.
fn renormalise(alpha: &mut DVector<f64>) {
    for a in alpha.iter_mut() {
        if *a < 0.0 {
            *a = 0.0;
        }
    }
    let s = alpha.sum();
    if s > 0.0 {
        *alpha /= s;
    }
}

/// Solves the equality-constrained step on the free set: `[Q_FF 1; 1ᵀ 0][p; s] = [−g_F; 0]`.
/// Returns `(p_F, ν)` where `ν = −s` is the multiplier of `Σα = 1` (so `g_F + Q_FF p = ν 1`).
fn eqp_step(q_mat: &DMatrix<f64>, g: &DVector<f64>, f_idx: &[usize]) -> (DVector<f64>, f64) {
    let m = f_idx.len();
    let mut kkt = DMatrix::zeros(m + 1, m + 1);
    let mut rhs = DVector::zeros(m + 1);
    for (a, &i) in f_idx.iter().enumerate() {
        for (b, &j) in f_idx.iter().enumerate() {
            kkt[(a, b)] = q_mat[(i, j)];
        }
        kkt[(a, m)] = 1.0;
        kkt[(m, a)] = 1.0;
        rhs[a] = -g[i];
    }
    let sol = kkt
        .clone()
        .lu()
        .solve(&rhs)
        .filter(|x| {
            x.iter().all(|v| v.is_finite()) && (&kkt * x - &rhs).amax() <= 1e-9 * (1.0 + rhs.amax())
        })
        .unwrap_or_else(|| min_norm_solve(kkt, &rhs));
    (sol.rows(0, m).into_owned(), -sol[m])
}

/// Minimum-norm least-squares solution via SVD (for singular KKT systems).
fn min_norm_solve(a: DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
    let svd = a.svd(true, true);
    let eps = svd.singular_values.amax() * 1e-12;
    svd.solve(b, eps)
        .unwrap_or_else(|_| DVector::zeros(b.len()))
}

/// The objective `½αᵀQα + qᵀα`.
pub fn objective(q_mat: &DMatrix<f64>, q: &DVector<f64>, alpha: &DVector<f64>) -> f64 {
    0.5 * alpha.dot(&(q_mat * alpha)) + q.dot(alpha)
}

/// The largest KKT violation of `α` (0 at an exact optimum): primal feasibility
/// (`α ≥ 0`, `Σα = 1`), dual feasibility (`g_i ≥ ν`) and complementarity (`α_i (g_i − ν) = 0`),
/// with `ν = min_{i: α_i > 0} g_i`.
pub fn kkt_residual(q_mat: &DMatrix<f64>, q: &DVector<f64>, alpha: &DVector<f64>) -> f64 {
    let g = q_mat * alpha + q;
    let support: Vec<usize> = (0..alpha.len()).filter(|&i| alpha[i] > 1e-14).collect();
    let nu = support.iter().map(|&i| g[i]).fold(f64::INFINITY, f64::min);
    let mut r = (alpha.sum() - 1.0).abs();
    for i in 0..alpha.len() {
        r = r.max((-alpha[i]).max(0.0));
        r = r.max((nu - g[i]).max(0.0));
        r = r.max((alpha[i] * (g[i] - nu)).abs());
    }
    r
}

/// Builds `Q = 2(AᵀA + λBᵀB)` and `q = −2(Aᵀc + λBᵀd)` so that [`solve_simplex`] minimises
/// `‖c − Aα‖² + λ‖d − Bα‖²` (eq. 3; columns of `A`, `B` are the example shapes).
pub fn least_squares_terms(
    a: &DMatrix<f64>,
    c: &DVector<f64>,
    b: &DMatrix<f64>,
    d: &DVector<f64>,
    lambda: f64,
) -> (DMatrix<f64>, DVector<f64>) {
    let qm = (a.transpose() * a + b.transpose() * b * lambda) * 2.0;
    let qv = (a.transpose() * c + b.transpose() * d * lambda) * -2.0;
    (qm, qv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exhaustive search over supports: the exact optimum for small K.
    fn brute_force(qm: &DMatrix<f64>, q: &DVector<f64>) -> f64 {
        let k = q.len();
        let mut best = f64::INFINITY;
        for mask in 1u32..(1 << k) {
            let idx: Vec<usize> = (0..k).filter(|i| mask & (1 << i) != 0).collect();
            let mut alpha = DVector::zeros(k);
            alpha[idx[0]] = 1.0;
            let g = qm * &alpha + q;
            let (p, _) = eqp_step(qm, &g, &idx);
            for (j, &i) in idx.iter().enumerate() {
                alpha[i] += p[j];
            }
            if alpha.iter().all(|&a| a >= -1e-12) {
                best = best.min(objective(qm, q, &alpha));
            }
        }
        best
    }

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn random_problem(seed: &mut u64, k: usize, dim: usize) -> (DMatrix<f64>, DVector<f64>) {
        let a = DMatrix::from_fn(dim, k, |_, _| lcg(seed));
        let b = DMatrix::from_fn(dim, k, |_, _| lcg(seed));
        let c = DVector::from_fn(dim, |_, _| lcg(seed) * 2.0);
        let d = DVector::from_fn(dim, |_, _| lcg(seed));
        least_squares_terms(&a, &c, &b, &d, 0.5)
    }

    #[test]
    fn matches_brute_force_and_kkt_for_small_k() {
        let mut seed = 7;
        for trial in 0..200 {
            let k = 1 + trial % 8;
            let dim = if trial % 3 == 0 { 3 } else { 12 }; // some singular (K > dim) problems
            let (qm, q) = random_problem(&mut seed, k, dim);
            let alpha = solve_simplex(&qm, &q).unwrap();
            let kkt = kkt_residual(&qm, &q, &alpha);
            assert!(kkt < 1e-9, "trial {trial}: KKT residual {kkt}");
            let f = objective(&qm, &q, &alpha);
            let fb = brute_force(&qm, &q);
            assert!(
                (f - fb).abs() <= 1e-9 * (1.0 + fb.abs()),
                "trial {trial}: {f} vs brute force {fb}"
            );
        }
    }

    #[test]
    fn kkt_holds_up_to_k_64() {
        let mut seed = 11;
        for &(k, dim) in &[(16, 24), (32, 40), (64, 24), (64, 80)] {
            let (qm, q) = random_problem(&mut seed, k, dim);
            let alpha = solve_simplex(&qm, &q).unwrap();
            assert!(kkt_residual(&qm, &q, &alpha) < 1e-9, "K={k} dim={dim}");
        }
    }

    #[test]
    fn interior_optimum_is_found() {
        // ‖c − Aα‖² with c the centroid of three points: α = (1/3, 1/3, 1/3).
        let a = DMatrix::from_row_slice(2, 3, &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        let c = DVector::from_vec(vec![1.0 / 3.0, 1.0 / 3.0]);
        let z = DMatrix::zeros(2, 3);
        let (qm, q) = least_squares_terms(&a, &c, &z, &DVector::zeros(2), 0.0);
        let alpha = solve_simplex(&qm, &q).unwrap();
        for v in alpha.iter() {
            assert!((v - 1.0 / 3.0).abs() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(solve_simplex(&DMatrix::zeros(2, 2), &DVector::zeros(3)).is_err());
        assert!(solve_simplex(&DMatrix::from_element(1, 1, f64::NAN), &DVector::zeros(1)).is_err());
    }
}
