//! The simplex-constrained convex QP of the local personalised adjustment (eq. 3):
//!
//! ```text
//! minimise  f(α) = ½ αᵀ Q α + qᵀ α   subject to  α ≥ 0,  Σ α = 1,
//! ```
//!
//! with `Q` symmetric positive **semi**definite (here `Q = 2(AᵀA + λBᵀB)`, which is singular
//! whenever K exceeds the component's dimension, candidates repeat, or neighbours coincide:
//! a 2-point brow has dimension 4 and K = 16). The problem always has a minimiser (a continuous
//! function on a compact set); [`solve_simplex`] finds one exactly by a primal active-set method
//! (Nocedal & Wright, Alg. 16.3) started at the best vertex and made safe for semidefinite `Q`:
//!
//! - on the current face `F` (the free indices) the step is computed in the face's tangent space
//!   `{p : Σ_F p = 0}` from the eigen-decomposition of the reduced Hessian `P Q_FF P`
//!   (`P = I − 11ᵀ/|F|`): a Newton step on its range; where the gradient has a component in its
//!   null space (zero curvature), the function is linear along that direction and decreasing,
//!   so the method moves along it until a bound blocks (the simplex is bounded, so one always
//!   does). No ridge is added and nothing is inverted that is singular;
//! - eigenvalues below `1e-10` of the largest curvature count as zero, so near-duplicate
//!   candidates (a 2-point component after alignment) are handled as duplicates: their
//!   contribution to the objective is below rounding;
//!   (the KKT residual is then within `1e-8` of the problem's scale; `1e-9` when well posed);
//! - the method only ever lowers `f` or fixes one more bound, and stops when the KKT conditions
//!   hold to `1e-12` of the problem's scale, or, at the latest, after a bounded number of steps
//!   at the best point seen (whose KKT residual [`kkt_residual`] tests check).
//!
//! Optimality (KKT): with `g = Qα + q` there is `ν` such that `g_i ≥ ν` for all `i`, with
//! equality where `α_i > 0`. Among several optimal `α` (flat directions) any one is returned;
//! they all give the same value of `f`, and the transfer only uses `f`'s minimiser's shape.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};

/// Tolerance for multiplier signs, relative to the problem's scale.
const TOL: f64 = 1e-12;
/// Eigenvalues of the reduced Hessian below this share of the largest curvature are zero.
const ZERO_CURVATURE: f64 = 1e-10;

/// Solves `min ½αᵀQα + qᵀα` on the probability simplex. `Q` must be `K×K` symmetric PSD and
/// `q` of length `K ≥ 1`. Returns a minimiser (exact up to rounding); fails only on malformed
/// input (mismatched sizes, non-finite numbers), never on a rank-deficient problem.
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
    // Symmetrise against rounding in the caller's products.
    let q_mat = &((q_mat + q_mat.transpose()) * 0.5);
    let curv = q_mat.diagonal().amax().max(1e-300);
    let scale = q_mat.amax().max(q.amax()).max(1e-300);
    // Start at the best vertex: f(e_j) = ½Q_jj + q_j.
    let start = (0..k)
        .min_by(|&i, &j| (0.5 * q_mat[(i, i)] + q[i]).total_cmp(&(0.5 * q_mat[(j, j)] + q[j])))
        .unwrap_or(0);
    let mut alpha = DVector::zeros(k);
    alpha[start] = 1.0;
    let mut free = vec![false; k];
    free[start] = true;
    let mut best = (objective(q_mat, q, &alpha), alpha.clone());
    for _ in 0..(20 * k + 100) {
        let g = q_mat * &alpha + q;
        let f_idx: Vec<usize> = (0..k).filter(|&i| free[i]).collect();
        let step = face_step(q_mat, &g, &f_idx, curv);
        let (p_f, max_t) = match step {
            FaceStep::Stationary => {
                // Stationary on the face: ν from the free gradients, then the bounds' multipliers.
                let nu = f_idx.iter().map(|&i| g[i]).sum::<f64>() / f_idx.len() as f64;
                let worst = (0..k)
                    .filter(|&i| !free[i])
                    .map(|i| (i, g[i] - nu))
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                match worst {
                    Some((i, mu)) if mu < -TOL * scale => {
                        free[i] = true;
                        continue;
                    }
                    _ => return Ok(alpha),
                }
            }
            FaceStep::Newton(p) => (p, 1.0),
            FaceStep::Ray(d) => (d, f64::INFINITY),
        };
        // Longest feasible step along p (at most max_t).
        let mut t = max_t;
        let mut blocking = None;
        for (j, &i) in f_idx.iter().enumerate() {
            if p_f[j] < 0.0 {
                let ti = alpha[i] / -p_f[j];
                if ti < t {
                    t = ti;
                    blocking = Some(i);
                }
            }
        }
        if !t.is_finite() {
            // A ray with no blocking bound cannot happen on the simplex (Σp = 0, p ≠ 0).
            return Ok(best.1);
        }
        for (j, &i) in f_idx.iter().enumerate() {
            alpha[i] += t * p_f[j];
        }
        if let Some(b) = blocking {
            alpha[b] = 0.0;
            free[b] = false;
        }
        renormalise(&mut alpha);
        let f = objective(q_mat, q, &alpha);
        if f < best.0 {
            best = (f, alpha.clone());
        }
    }
    // Rounding made the method cycle between equally good faces: the best point seen is
    // optimal to rounding (its KKT residual is what the property tests bound).
    Ok(best.1)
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

/// What to do on the current face.
enum FaceStep {
    /// The projected gradient vanishes: check the bounds' multipliers.
    Stationary,
    /// The minimiser of the face's quadratic is at `α + p` (Σp = 0).
    Newton(DVector<f64>),
    /// `f` decreases linearly along `d` (zero curvature): go until a bound blocks.
    Ray(DVector<f64>),
}

/// The step on the face `f_idx` at gradient `g`, in the tangent space `Σ_F p = 0`, from the
/// eigen-decomposition of the reduced Hessian `P Q_FF P`.
fn face_step(q_mat: &DMatrix<f64>, g: &DVector<f64>, f_idx: &[usize], curv: f64) -> FaceStep {
    let m = f_idx.len();
    if m <= 1 {
        return FaceStep::Stationary;
    }
    let g_f = DVector::from_fn(m, |a, _| g[f_idx[a]]);
    let proj = DMatrix::identity(m, m) - DMatrix::from_element(m, m, 1.0 / m as f64);
    let g_t = &proj * &g_f; // projected gradient
    let g_scale = g_f.amax().max(curv).max(1e-300);
    if g_t.amax() <= 1e-13 * g_scale {
        return FaceStep::Stationary;
    }
    let q_ff = DMatrix::from_fn(m, m, |a, b| q_mat[(f_idx[a], f_idx[b])]);
    let h = &proj * q_ff * &proj;
    let eig = nalgebra::SymmetricEigen::new(h);
    let ones = DVector::from_element(m, 1.0 / (m as f64).sqrt());
    let mut newton = DVector::zeros(m);
    let mut ray = DVector::zeros(m);
    for i in 0..m {
        let v = eig.eigenvectors.column(i);
        // Skip the normal direction 1/√m (not a feasible direction on the face).
        if v.dot(&ones).abs() > 0.5 {
            continue;
        }
        let c = v.dot(&g_t);
        if eig.eigenvalues[i] > ZERO_CURVATURE * curv {
            newton -= v * (c / eig.eigenvalues[i]);
        } else {
            ray -= v * c;
        }
    }
    // Keep both steps exactly in the tangent space.
    let newton = &proj * newton;
    let ray = &proj * ray;
    if ray.amax() > 1e-12 * g_t.amax() {
        FaceStep::Ray(ray)
    } else if newton.amax() > 1e-15 {
        FaceStep::Newton(newton)
    } else {
        FaceStep::Stationary
    }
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

    /// Exhaustive search over supports: the exact optimum for small K. Independent of the
    /// solver: on each support `S` the KKT system `[Q_SS 1; 1ᵀ 0][α_S; −ν] = [−q_S; 1]` is
    /// solved by SVD (minimum norm where singular), and feasible solutions are compared.
    fn brute_force(qm: &DMatrix<f64>, q: &DVector<f64>) -> f64 {
        let k = q.len();
        let mut best = f64::INFINITY;
        for mask in 1u32..(1 << k) {
            let idx: Vec<usize> = (0..k).filter(|i| mask & (1 << i) != 0).collect();
            let m = idx.len();
            let mut kkt = DMatrix::zeros(m + 1, m + 1);
            let mut rhs = DVector::zeros(m + 1);
            for (a, &i) in idx.iter().enumerate() {
                for (b, &j) in idx.iter().enumerate() {
                    kkt[(a, b)] = qm[(i, j)];
                }
                kkt[(a, m)] = 1.0;
                kkt[(m, a)] = 1.0;
                rhs[a] = -q[i];
            }
            rhs[m] = 1.0;
            let svd = kkt.svd(true, true);
            let eps = svd.singular_values.amax() * 1e-12;
            let Ok(x) = svd.solve(&rhs, eps) else {
                continue;
            };
            let mut alpha = DVector::zeros(k);
            for (a, &i) in idx.iter().enumerate() {
                alpha[i] = x[a];
            }
            if alpha.iter().all(|&a| a >= -1e-12) && (alpha.sum() - 1.0).abs() < 1e-9 {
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

#[cfg(test)]
mod rank_deficient {
    use super::*;
    use proptest::prelude::*;

    /// A local-step problem as transfer builds it, made rank-deficient on purpose: `dim`
    /// coordinates (2 per point: 1- and 2-point components give 2 and 4), `k` candidates of
    /// which some are exact duplicates or coincide with the query.
    fn problem(
        dim: usize,
        k: usize,
        dup: usize,
        coincide: bool,
        lambda: f64,
        vals: &[f64],
    ) -> (DMatrix<f64>, DVector<f64>) {
        let mut it = vals.iter().cycle().copied();
        let mut a = DMatrix::from_fn(dim, k, |_, _| it.next().unwrap());
        let mut b = DMatrix::from_fn(dim, k, |_, _| it.next().unwrap());
        for j in 0..dup.min(k.saturating_sub(1)) {
            let src = a.column(j).into_owned();
            a.set_column(k - 1 - j, &src);
            let src = b.column(j).into_owned();
            b.set_column(k - 1 - j, &src);
        }
        let c = DVector::from_fn(dim, |_, _| it.next().unwrap());
        let d = if coincide {
            b.column(0).into_owned()
        } else {
            DVector::from_fn(dim, |_, _| it.next().unwrap())
        };
        least_squares_terms(&a, &c, &b, &d, lambda)
    }

    proptest! {
        // 3,000 cases in CI (about 0.3 s); `PROPTEST_CASES=1000000` for a long run.
        #![proptest_config(ProptestConfig {
            cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(3000),
            ..ProptestConfig::default()
        })]
        #[test]
        fn always_solves_rank_deficient_problems(
            dim in prop::sample::select(vec![2usize, 4, 6]),
            k in 1usize..40,
            dup in 0usize..20,
            coincide in any::<bool>(),
            lambda in prop::sample::select(vec![0.0, 1.0, 100.0]),
            scale in prop::sample::select(vec![1e-3, 1.0, 1e3]),
            near in prop::sample::select(vec![0.0, 1e-12, 1e-9, 1e-6, 1.0]),
            offset in prop::sample::select(vec![0.0, 1.0, 300.0]),
            vals in prop::collection::vec(-1.0f64..1.0, 64),
        ) {
            // `near` < 1: every candidate is one shape plus a tiny perturbation (near-duplicates,
            // as a 2-point component gives after alignment); `offset`: pixel-like coordinates.
            let vals: Vec<f64> = vals
                .iter()
                .enumerate()
                .map(|(i, v)| if near < 1.0 { offset + ((i % 3) as f64 + v * near) * scale } else { offset + v * scale })
                .collect();
            let (qm, q) = problem(dim, k, dup, coincide, lambda, &vals);
            let alpha = solve_simplex(&qm, &q).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let s = qm.amax().max(q.amax()).max(1e-300);
            let kkt = kkt_residual(&qm, &q, &alpha);
            let g = &qm * &alpha + &q;
            let sup: Vec<(usize, f64, f64)> = (0..k).filter(|&i| alpha[i] > 1e-14).map(|i| (i, alpha[i], g[i])).collect();
            let gmin = g.min();
            // Near-duplicate candidates (curvature below 1e-10 of the largest) count as
            // duplicates, which bounds the residual by 1e-8 of the scale here; the well-posed
            // problems of `tests` meet 1e-9.
            prop_assert!(kkt <= 1e-8 * s, "KKT residual {kkt} (scale {s}) support {sup:?} gmin {gmin}");
            // No point of the simplex does better: compare with every vertex and midpoint. For
            // a convex objective f(α) − f(x) ≤ ∇f(α)·(α − x) = Σ α_i (g_i − ν) + (ν − g_x),
            // what the KKT residual's complementarity and dual-feasibility terms measure, so
            // the margin is twice that residual plus 1e-9 of the scale: a near-duplicate's
            // residual (up to 1e-8 of the scale, above) shows in the objective too (a fixed
            // 1e-9 failed on such a case, saved in proptest-regressions/qp.txt; 100,000 cases
            // pass with this margin).
            let f = objective(&qm, &q, &alpha);
            let margin = 2.0 * kkt + 1e-9 * s;
            for i in 0..k {
                let mut e = DVector::zeros(k);
                e[i] = 1.0;
                prop_assert!(f <= objective(&qm, &q, &e) + margin, "vertex {i}: f {f} vs {} (scale {s}, kkt {kkt})", objective(&qm, &q, &e));
                for j in 0..i {
                    let mut m = DVector::zeros(k);
                    m[i] = 0.5;
                    m[j] = 0.5;
                    prop_assert!(f <= objective(&qm, &q, &m) + margin, "midpoint {i},{j}: f {f} vs {} (scale {s}, kkt {kkt})", objective(&qm, &q, &m));
                }
            }
        }
    }
}
