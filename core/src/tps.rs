//! Bookstein thin-plate splines (TPS) with smoothing, in `f64` throughout.
//!
//! # Model
//!
//! A TPS maps the plane to the plane, one scalar spline per output coordinate:
//!
//! ```text
//! f(p) = a0 + A p + Σ_i w_i U(|p − p_i|),     U(r) = r² ln r²  (natural log; U(0) = 0)
//! ```
//!
//! **Kernel convention.** We use `U(r) = r² ln(r²) = 2 r² ln r`, i.e. twice Bookstein's
//! `r² log r`. The factor 2 is absorbed by the weights `w_i`; the warp does not depend on it,
//! except that our β equals twice the smoothing λ of the `r² log r` convention.
//!
//! Given sources `p_i`, targets `v_i` and smoothing `β_i ≥ 0`, the coefficients solve
//!
//! ```text
//! [ K + diag(β)  P ] [ w ]   [ v ]        K_ij = U(|p_i − p_j|),
//! [ Pᵀ           0 ] [ a ] = [ 0 ],       P_i  = (1, x_i, y_i),
//! ```
//!
//! whose solution minimises `Σ_i |v_i − f(p_i)|² / β_i + J(f) / (16π)` (summed over both
//! coordinates, residuals in the normalised frame below), where `J(f) = ∬ f_xx² + 2 f_xy² + f_yy²` is the bending energy
//! (see [`Warp::bending_energy`]); at the anchors, `v_i − f(p_i) = β_i w_i`. With `β_i = 0`
//! anchor `i` is interpolated exactly; as `β → ∞` the warp tends to the least-squares affine
//! map (weighted by `1/β_i`).
//!
//! # Normalised frame
//!
//! Before solving, coordinates are centred and scaled: `q = (p − c) / s`, with `c` the centroid
//! of the sources and `s` their RMS distance to `c` (so the sources have RMS radius 1). Targets
//! go through the **same** map, and the warp in pixels is `g(p) = c + s·f((p − c)/s)`. Hence
//! β is dimensionless and independent of the image size, affine maps stay affine, and the
//! Jacobian and bending energy are the same in both frames.
//!
//! # Cost
//!
//! The matrix depends only on the sources and β: [`Tps::new`] factors it once (LU with partial
//! pivoting), back-substitutes once for the block `X` of its inverse that maps targets to
//! coefficients (checked by its residual `‖L X − [I; 0]‖`), so each [`Tps::fit`] is one
//! `(n+3)×n` by `n×2` product — cheaper than a back-substitution per frame. Evaluation is
//! vectorised over points (SSE2, or AVX2/AVX-512 with FMA when available).

use kurbo::{BezPath, CubicBez, ParamCurve, PathEl, Point, Rect};
use nalgebra::DMatrix;

use crate::error::{Error, Result};

/// The factored TPS system for one set of source points and smoothing values.
///
/// Invariants: at least 3 sources, all finite, not all on one line, no duplicate pair that
/// is interpolated exactly; β finite and `≥ 0`. The sources are stored in the normalised frame
/// (centroid at the origin, RMS radius 1 — see the [module docs](self)); β is dimensionless in
/// that frame. `coef` is the `(n+3) × n` row-major block of the inverse system matrix, so
/// `[w; a] = coef · v` for normalised targets `v`.
#[derive(Clone, Debug)]
pub struct Tps {
    centre: Point,
    scale: f64,
    /// Normalised sources.
    sources: Vec<Point>,
    betas: Vec<f64>,
    /// `(n+3) × n`, row-major.
    coef: Vec<f64>,
}

/// A fitted TPS warp from pixel coordinates to pixel coordinates:
/// `g(p) = c + s·f((p − c)/s)` with `f` as in the [module docs](self).
#[derive(Clone, Debug)]
pub struct Warp {
    centre: Point,
    scale: f64,
    /// Per source: normalised `(x_i, y_i, w_ix, w_iy)`.
    nodes: Vec<[f64; 4]>,
    /// Affine part in the normalised frame: `f_k(q) = a[k][0] + a[k][1] q_x + a[k][2] q_y`.
    affine: [[f64; 3]; 2],
}

/// Largest acceptable residual `‖L X − [I; 0]‖_max` of the explicit inverse block.
const RESIDUAL_LIMIT: f64 = 1e-7;
/// Relative eigenvalue of the source covariance below which the sources count as collinear.
const COLLINEAR_LIMIT: f64 = 1e-10;
/// Squared normalised distance below which two sources count as duplicates.
const DUPLICATE_LIMIT: f64 = 1e-20;
/// Maximum subdivision depth in [`Warp::warp_path`] (at most `2^depth` pieces per segment).
const MAX_DEPTH: u32 = 10;

impl Tps {
    /// Factors the TPS system for `sources` with one smoothing value `beta ≥ 0` for all
    /// points (`beta = 0`: exact interpolation). `beta` is dimensionless (normalised frame).
    ///
    /// Errors: fewer than 3 points, non-finite coordinates, negative or non-finite `beta`,
    /// collinear or duplicate sources, or a numerically singular system.
    pub fn new(sources: &[Point], beta: f64) -> Result<Tps> {
        Tps::with_betas(sources, &vec![beta; sources.len()])
    }

    /// Like [`Tps::new`] with one smoothing value per source (the diagonal `diag(β)`);
    /// `betas.len()` must equal `sources.len()`. Coincident sources are accepted when at
    /// least one of them has `β > 0` (the fit then compromises between their targets) — the
    /// typical case is a closed mouth, whose inner-lip points (ibug 61/67, 62/66, 63/65)
    /// often coincide in annotated data.
    pub fn with_betas(sources: &[Point], betas: &[f64]) -> Result<Tps> {
        validate_sources(sources, betas)?;
        let (centre, scale) = frame(sources)?;
        let norm: Vec<Point> = sources
            .iter()
            .map(|&p| to_frame(p, centre, scale))
            .collect();
        check_duplicates(&norm, betas)?;
        check_collinear(&norm)?;
        let coef = inverse_block(&norm, betas)?;
        Ok(Tps {
            centre,
            scale,
            sources: norm,
            betas: betas.to_vec(),
            coef,
        })
    }

    /// Number of source points.
    pub fn len(&self) -> usize {
        self.sources.len()
    }

    /// Always false (a `Tps` has at least 3 points); present for API symmetry with `len`.
    pub fn is_empty(&self) -> bool {
        self.sources.is_empty()
    }

    /// The smoothing values, one per source.
    pub fn betas(&self) -> &[f64] {
        &self.betas
    }

    /// The source points in pixel coordinates.
    pub fn sources(&self) -> Vec<Point> {
        self.sources
            .iter()
            .map(|&q| from_frame(q, self.centre, self.scale))
            .collect()
    }

    /// The centroid `c` and RMS radius `s` of the sources that define the normalised frame.
    pub fn frame(&self) -> (Point, f64) {
        (self.centre, self.scale)
    }

    /// Fits the warp taking source `i` towards `targets[i]` (pixels): one back-substitution
    /// with the stored factorisation. Errors: wrong length or non-finite targets.
    pub fn fit(&self, targets: &[Point]) -> Result<Warp> {
        let n = self.sources.len();
        if targets.len() != n {
            return Err(Error::invalid(
                format!(
                    "the TPS has {n} source points but {} targets were given",
                    targets.len()
                ),
                "pass exactly one target per source point, in the same order",
            ));
        }
        if let Some(i) = targets
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(Error::invalid(
                format!("TPS target {i} is not finite ({:?})", targets[i]),
                "check the landmarks for NaN or infinite coordinates",
            ));
        }
        let (c, s) = (self.centre, self.scale);
        let coeffs = |r: usize| {
            let row = &self.coef[r * n..(r + 1) * n];
            let (mut x, mut y) = (0.0, 0.0);
            for (&k, t) in row.iter().zip(targets) {
                x += k * (t.x - c.x);
                y += k * (t.y - c.y);
            }
            [x / s, y / s]
        };
        let nodes = (0..n)
            .map(|i| {
                let [wx, wy] = coeffs(i);
                [self.sources[i].x, self.sources[i].y, wx, wy]
            })
            .collect();
        let (a0, ax, ay) = (coeffs(n), coeffs(n + 1), coeffs(n + 2));
        let affine = [[a0[0], ax[0], ay[0]], [a0[1], ax[1], ay[1]]];
        Ok(Warp {
            centre: c,
            scale: s,
            nodes,
            affine,
        })
    }
}

fn validate_sources(sources: &[Point], betas: &[f64]) -> Result<()> {
    if sources.len() < 3 {
        return Err(Error::invalid(
            format!(
                "a thin-plate spline needs at least 3 source points, got {}",
                sources.len()
            ),
            "give at least 3 points that do not lie on one line",
        ));
    }
    if betas.len() != sources.len() {
        return Err(Error::invalid(
            format!(
                "{} smoothing values for {} source points",
                betas.len(),
                sources.len()
            ),
            "give exactly one β per source point",
        ));
    }
    if let Some(i) = sources
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite()))
    {
        return Err(Error::invalid(
            format!("TPS source point {i} is not finite ({:?})", sources[i]),
            "check the landmarks for NaN or infinite coordinates",
        ));
    }
    if let Some(i) = betas.iter().position(|b| !(b.is_finite() && *b >= 0.0)) {
        return Err(Error::invalid(
            format!(
                "TPS smoothing β of point {i} is {}, but it must be finite and ≥ 0",
                betas[i]
            ),
            "use β = 0 for exact interpolation and a positive β to smooth",
        ));
    }
    Ok(())
}

/// Centroid and RMS radius of `points`; errors if all points coincide.
fn frame(points: &[Point]) -> Result<(Point, f64)> {
    let n = points.len() as f64;
    let c = points
        .iter()
        .fold(Point::ZERO, |acc, p| acc + p.to_vec2() / n);
    let s = (points.iter().map(|p| (*p - c).hypot2()).sum::<f64>() / n).sqrt();
    if s.is_finite() && s > 0.0 {
        Ok((c, s))
    } else {
        Err(Error::invalid(
            "all TPS source points coincide",
            "give at least 3 distinct points that do not lie on one line",
        ))
    }
}

fn to_frame(p: Point, c: Point, s: f64) -> Point {
    Point::new((p.x - c.x) / s, (p.y - c.y) / s)
}

fn from_frame(q: Point, c: Point, s: f64) -> Point {
    Point::new(c.x + s * q.x, c.y + s * q.y)
}

fn check_duplicates(norm: &[Point], betas: &[f64]) -> Result<()> {
    for i in 0..norm.len() {
        for j in i + 1..norm.len() {
            if (norm[i] - norm[j]).hypot2() < DUPLICATE_LIMIT && betas[i] + betas[j] == 0.0 {
                return Err(Error::invalid(
                    format!("TPS source points {i} and {j} coincide, so the system is singular"),
                    "remove one of the duplicates, or give them a positive smoothing β",
                ));
            }
        }
    }
    Ok(())
}

/// Sources are collinear when the smaller eigenvalue of their 2×2 covariance (trace 1 in the
/// normalised frame) is negligible.
fn check_collinear(norm: &[Point]) -> Result<()> {
    let n = norm.len() as f64;
    let (sxx, syy, sxy) = norm.iter().fold((0.0, 0.0, 0.0), |(a, b, c), p| {
        (a + p.x * p.x / n, b + p.y * p.y / n, c + p.x * p.y / n)
    });
    let tr = sxx + syy;
    let lmin = 0.5 * (tr - ((sxx - syy).powi(2) + 4.0 * sxy * sxy).sqrt());
    if lmin < COLLINEAR_LIMIT * tr {
        return Err(Error::invalid(
            "the TPS source points lie on one line, so the affine part is undetermined",
            "use points spread in two dimensions (at least 3 not on one line)",
        ));
    }
    Ok(())
}

/// The system matrix `L = [[K + diag(β), P], [Pᵀ, 0]]` in the normalised frame.
pub(crate) fn system_matrix(norm: &[Point], betas: &[f64]) -> DMatrix<f64> {
    let n = norm.len();
    let mut l = DMatrix::zeros(n + 3, n + 3);
    for i in 0..n {
        for j in 0..n {
            l[(i, j)] = kernel((norm[i] - norm[j]).hypot2());
        }
        l[(i, i)] += betas[i];
        let row = [1.0, norm[i].x, norm[i].y];
        for (k, &v) in row.iter().enumerate() {
            l[(i, n + k)] = v;
            l[(n + k, i)] = v;
        }
    }
    l
}

/// Factors `L` once and returns the first `n` columns of `L⁻¹` (row-major), checked by residual.
fn inverse_block(norm: &[Point], betas: &[f64]) -> Result<Vec<f64>> {
    let n = norm.len();
    let l = system_matrix(norm, betas);
    let mut e = DMatrix::zeros(n + 3, n);
    for i in 0..n {
        e[(i, i)] = 1.0;
    }
    let singular = || {
        Error::Numerical(format!(
            "the thin-plate spline system for {n} points is singular or ill-conditioned; \
             spread the points out, remove near-duplicates, or use a positive smoothing β"
        ))
    };
    let x = l.clone().lu().solve(&e).ok_or_else(singular)?;
    let residual = (&l * &x - &e).amax();
    if residual.is_nan() || residual > RESIDUAL_LIMIT || !x.iter().all(|v| v.is_finite()) {
        return Err(singular());
    }
    let mut coef = Vec::with_capacity((n + 3) * n);
    for r in 0..n + 3 {
        coef.extend((0..n).map(|c| x[(r, c)]));
    }
    Ok(coef)
}

/// The kernel as a function of the squared distance: `U = d² ln d²`, with `U(0) = 0`.
/// NaN propagates.
#[inline(always)]
pub(crate) fn kernel(d2: f64) -> f64 {
    kernel_with::<false>(d2)
}

/// [`kernel`], with fused multiply-adds when `FUSED` (only fast where the CPU has FMA).
#[inline(always)]
fn kernel_with<const FUSED: bool>(d2: f64) -> f64 {
    d2 * ln_with::<FUSED>(d2.max(f64::MIN_POSITIVE))
}

/// `a·b + c`, fused (one rounding) when `FUSED`.
#[inline(always)]
fn madd<const FUSED: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FUSED {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// Natural logarithm of a positive normal `x` (fdlibm's algorithm and constants, error < 1 ulp),
/// written
/// branch-free so that loops over it vectorise. Not valid for 0, subnormals, ∞ or NaN.
#[inline(always)]
pub(crate) fn ln(x: f64) -> f64 {
    ln_with::<false>(x)
}

/// [`ln`], with fused multiply-adds when `FUSED`.
#[inline(always)]
fn ln_with<const FUSED: bool>(x: f64) -> f64 {
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    const LG1: f64 = f64::from_bits(0x3fe5_5555_5555_5593);
    const LG2: f64 = f64::from_bits(0x3fd9_9999_9997_fa04);
    const LG3: f64 = f64::from_bits(0x3fd2_4924_9422_9359);
    const LG4: f64 = f64::from_bits(0x3fcc_71c5_1d8e_78af);
    const LG5: f64 = f64::from_bits(0x3fc7_4664_96cb_03de);
    const LG6: f64 = f64::from_bits(0x3fc3_9a09_d078_c69f);
    const LG7: f64 = f64::from_bits(0x3fc2_f112_df3e_5244);
    // Reduce x = 2^k · m with m in [√2/2, √2).
    let bits = x
        .to_bits()
        .wrapping_add((0x3ff0_0000_u64 - 0x3fe6_a09e) << 32);
    let kb = bits >> 52; // k + 1023
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) + (0x3fe6_a09e_u64 << 32));
    // Exact integer-to-float conversion of k without a (non-vectorisable) i64 → f64 cast.
    let dk = f64::from_bits(kb | 0x4330_0000_0000_0000) - (4_503_599_627_370_496.0 + 1023.0);
    let f = m - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * madd::<FUSED>(w, madd::<FUSED>(w, LG6, LG4), LG2);
    let t2 = z * madd::<FUSED>(w, madd::<FUSED>(w, madd::<FUSED>(w, LG7, LG5), LG3), LG1);
    let r = t2 + t1;
    madd::<FUSED>(
        dk,
        LN2_HI,
        madd::<FUSED>(s, hfsq + r, dk * LN2_LO) - hfsq + f,
    )
}

/// Points evaluated together in the vectorised loops.
const LANES: usize = 16;

impl Warp {
    /// The warped point `g(p) = c + s·f((p − c)/s)`.
    pub fn apply(&self, p: Point) -> Point {
        let q = to_frame(p, self.centre, self.scale);
        let [fx, fy] = self.eval_norm(q.x, q.y);
        from_frame(Point::new(fx, fy), self.centre, self.scale)
    }

    /// `f` in the normalised frame at one point.
    #[inline]
    fn eval_norm(&self, qx: f64, qy: f64) -> [f64; 2] {
        let a = &self.affine;
        let mut fx = a[0][0] + a[0][1] * qx + a[0][2] * qy;
        let mut fy = a[1][0] + a[1][1] * qx + a[1][2] * qy;
        for nd in &self.nodes {
            let (dx, dy) = (qx - nd[0], qy - nd[1]);
            let u = kernel(dx * dx + dy * dy);
            fx += nd[2] * u;
            fy += nd[3] * u;
        }
        [fx, fy]
    }

    /// `f` at `LANES` normalised points at once (in place); written so that it vectorises.
    #[inline(always)]
    fn eval_lanes<const FUSED: bool>(&self, qx: &mut [f64; LANES], qy: &mut [f64; LANES]) {
        let a = &self.affine;
        let mut fx = [0.0; LANES];
        let mut fy = [0.0; LANES];
        for l in 0..LANES {
            fx[l] = a[0][0] + a[0][1] * qx[l] + a[0][2] * qy[l];
            fy[l] = a[1][0] + a[1][1] * qx[l] + a[1][2] * qy[l];
        }
        for nd in &self.nodes {
            for l in 0..LANES {
                let (dx, dy) = (qx[l] - nd[0], qy[l] - nd[1]);
                let u = kernel_with::<FUSED>(madd::<FUSED>(dx, dx, dy * dy));
                fx[l] = madd::<FUSED>(nd[2], u, fx[l]);
                fy[l] = madd::<FUSED>(nd[3], u, fy[l]);
            }
        }
        *qx = fx;
        *qy = fy;
    }

    /// The Jacobian `∂g_r/∂p_c` (row `r` = output coordinate), analytic:
    /// `∇U(q − q_i) = 2 (ln |q − q_i|² + 1) (q − q_i)`. Equal in pixel and normalised frames.
    pub fn jacobian(&self, p: Point) -> [[f64; 2]; 2] {
        let q = to_frame(p, self.centre, self.scale);
        let a = &self.affine;
        let mut j = [[a[0][1], a[0][2]], [a[1][1], a[1][2]]];
        for nd in &self.nodes {
            let (dx, dy) = (q.x - nd[0], q.y - nd[1]);
            let d2 = dx * dx + dy * dy;
            if d2 > 0.0 {
                let g = 2.0 * (ln(d2.max(f64::MIN_POSITIVE)) + 1.0);
                j[0][0] += nd[2] * g * dx;
                j[0][1] += nd[2] * g * dy;
                j[1][0] += nd[3] * g * dx;
                j[1][1] += nd[3] * g * dy;
            }
        }
        j
    }

    /// The bending energy `J = Σ_{k∈{x,y}} ∬ (∂²g_k/∂x²)² + 2(∂²g_k/∂x∂y)² + (∂²g_k/∂y²)²`
    /// over the whole plane, which with `U = r² ln r²` equals `16π Σ_k w_kᵀ K w_k`.
    /// It is dimensionless (the same in pixel and normalised frames), `≥ 0`, and zero exactly
    /// for affine warps.
    pub fn bending_energy(&self) -> f64 {
        let mut e = 0.0;
        for a in &self.nodes {
            for b in &self.nodes {
                let u = kernel((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2));
                e += u * (a[2] * b[2] + a[3] * b[3]);
            }
        }
        (16.0 * std::f64::consts::PI * e).max(0.0)
    }

    /// The warped points, `g(p)` for each `p` (vectorised; the same values as [`Warp::apply`]
    /// up to rounding).
    pub fn warp_points(&self, points: &[Point]) -> Vec<Point> {
        let mut out = Vec::with_capacity(points.len());
        self.warp_points_into(points, &mut out);
        out
    }

    /// Like [`Warp::warp_points`], appending to `out` (reuse `out` to avoid allocation).
    /// Uses AVX-512F or AVX2 with FMA when the CPU has them (detected at run time), SSE2
    /// otherwise; the paths agree to rounding (a few ulp).
    pub fn warp_points_into(&self, points: &[Point], out: &mut Vec<Point>) {
        out.reserve(points.len());
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx512f") && has!("avx2") && has!("fma") {
                // SAFETY: the CPU supports AVX-512F, AVX2 and FMA, checked just above.
                unsafe { self.warp_points_avx512(points, out) };
                return;
            }
            if has!("avx2") && has!("fma") {
                // SAFETY: the CPU supports AVX2 and FMA, checked just above.
                unsafe { self.warp_points_avx2(points, out) };
                return;
            }
        }
        self.warp_points_generic::<false>(points, out);
    }

    /// [`Warp::warp_points_generic`] compiled for AVX2 with fused multiply-adds.
    ///
    /// # Safety
    /// The CPU must support AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn warp_points_avx2(&self, points: &[Point], out: &mut Vec<Point>) {
        self.warp_points_generic::<true>(points, out);
    }

    /// [`Warp::warp_points_generic`] compiled for AVX-512F with fused multiply-adds.
    ///
    /// # Safety
    /// The CPU must support AVX-512F, AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    unsafe fn warp_points_avx512(&self, points: &[Point], out: &mut Vec<Point>) {
        self.warp_points_generic::<true>(points, out);
    }

    /// The batch loop: full chunks of `LANES` points through [`Warp::eval_lanes`], the rest
    /// through [`Warp::apply`].
    #[inline(always)]
    fn warp_points_generic<const FUSED: bool>(&self, points: &[Point], out: &mut Vec<Point>) {
        let (c, s) = (self.centre, self.scale);
        let inv = 1.0 / s;
        let mut chunks = points.chunks_exact(LANES);
        for chunk in &mut chunks {
            let mut qx = [0.0; LANES];
            let mut qy = [0.0; LANES];
            for (l, p) in chunk.iter().enumerate() {
                qx[l] = (p.x - c.x) * inv;
                qy[l] = (p.y - c.y) * inv;
            }
            self.eval_lanes::<FUSED>(&mut qx, &mut qy);
            out.extend((0..LANES).map(|l| Point::new(c.x + s * qx[l], c.y + s * qy[l])));
        }
        out.extend(chunks.remainder().iter().map(|&p| self.apply(p)));
    }

    /// The warped path: every segment (lines and quadratics are first raised to cubics; a
    /// closing segment is warped like a line) becomes one or more cubics whose distance to the
    /// exact warp `g(c(t))` of the original curve stays within `tolerance` (pixels).
    ///
    /// Each cubic is mapped by Hermite interpolation — warped end points, end tangents mapped
    /// by the Jacobian — which is exact to first order; the deviation is measured at five
    /// interior parameters against half the tolerance, and the segment is halved (kurbo
    /// `subsegment`) where it is exceeded, up to 2¹⁰ pieces per segment. A non-positive or
    /// NaN tolerance subdivides to that limit.
    ///
    /// Fast path: the end points and check points of all top-level segments are warped in one
    /// vectorised batch, and Jacobians at shared end points are computed once.
    pub fn warp_path(&self, path: &BezPath, tolerance: f64) -> BezPath {
        let items = path_items(path);
        // Batch: one point per move; per segment p0, p3 and the check points.
        let mut batch = Vec::with_capacity(items.len() * (2 + CHECKS));
        for it in &items {
            match it {
                Item::Move(p) => batch.push(*p),
                Item::Seg(c) => {
                    batch.extend([c.p0, c.p3]);
                    batch.extend((1..=CHECKS).map(|i| c.eval(check_t(i))));
                }
                Item::Close => {}
            }
        }
        let warped = self.warp_points(&batch);
        let mut cursor = warped.iter().copied();
        let mut out = BezPath::new();
        let mut end_jacobian: Option<(Point, [[f64; 2]; 2])> = None;
        for it in &items {
            match it {
                Item::Move(_) => out.move_to(cursor.next().unwrap_or_default()),
                Item::Close => out.close_path(),
                Item::Seg(c) => {
                    let (q0, q3) = (
                        cursor.next().unwrap_or_default(),
                        cursor.next().unwrap_or_default(),
                    );
                    let j0 = match end_jacobian {
                        Some((p, j)) if p == c.p0 => j,
                        _ => self.jacobian(c.p0),
                    };
                    let j3 = self.jacobian(c.p3);
                    end_jacobian = Some((c.p3, j3));
                    let h = hermite_from(c, q0, q3, j0, j3);
                    let exact: Vec<Point> = cursor.by_ref().take(CHECKS).collect();
                    let ok = exact
                        .iter()
                        .enumerate()
                        .all(|(i, e)| (*e - h.eval(check_t(i + 1))).hypot() <= 0.5 * tolerance);
                    if ok {
                        out.curve_to(h.p1, h.p2, h.p3);
                    } else {
                        self.warp_cubic(&c.subsegment(0.0..0.5), tolerance, 1, &mut out);
                        self.warp_cubic(&c.subsegment(0.5..1.0), tolerance, 1, &mut out);
                    }
                }
            }
        }
        out
    }

    /// Appends the warp of `c` (from its start point, which `out` already holds).
    fn warp_cubic(&self, c: &CubicBez, tolerance: f64, depth: u32, out: &mut BezPath) {
        let h = self.hermite(c);
        if depth >= MAX_DEPTH || self.within(c, &h, 0.5 * tolerance) {
            out.curve_to(h.p1, h.p2, h.p3);
        } else {
            self.warp_cubic(&c.subsegment(0.0..0.5), tolerance, depth + 1, out);
            self.warp_cubic(&c.subsegment(0.5..1.0), tolerance, depth + 1, out);
        }
    }

    /// The cubic with the warped end points and the Jacobian-mapped end tangents of `c`.
    fn hermite(&self, c: &CubicBez) -> CubicBez {
        let (q0, q3) = (self.apply(c.p0), self.apply(c.p3));
        hermite_from(c, q0, q3, self.jacobian(c.p0), self.jacobian(c.p3))
    }

    /// True when `h` is within `tol` of the exact warp of `c` at the check parameters.
    fn within(&self, c: &CubicBez, h: &CubicBez, tol: f64) -> bool {
        (1..=CHECKS).all(|i| {
            let t = check_t(i);
            (self.apply(c.eval(t)) - h.eval(t)).hypot() <= tol
        })
    }

    /// The affine part of the warp in pixel coordinates, `[[a00, a01, a02], [a10, a11, a12]]`:
    /// `g_k(p) = a_k0 + a_k1 x + a_k2 y + s·Σ_i w_ik U(|(p − c)/s − q_i|)`. For an affine warp
    /// (all `w_i = 0`) this is the whole map.
    pub fn affine_part(&self) -> [[f64; 3]; 2] {
        let (c, s) = (self.centre, self.scale);
        let a = &self.affine;
        let mut out = [[0.0; 3]; 2];
        for (k, ck) in [c.x, c.y].into_iter().enumerate() {
            let (lx, ly) = (a[k][1], a[k][2]);
            out[k] = [ck + s * a[k][0] - lx * c.x - ly * c.y, lx, ly];
        }
        out
    }

    /// The non-affine weights `w_i = (w_ix, w_iy)` in the normalised frame, one per source.
    pub fn weights(&self) -> Vec<[f64; 2]> {
        self.nodes.iter().map(|n| [n[2], n[3]]).collect()
    }
}

/// Number of interior parameters at which [`Warp::warp_path`] checks the deviation.
const CHECKS: usize = 5;

/// The `i`-th check parameter, `i / (CHECKS + 1)` for `i` in `1..=CHECKS`.
fn check_t(i: usize) -> f64 {
    i as f64 / (CHECKS + 1) as f64
}

/// A path flattened to moves, cubic segments (lines and quads raised; closing lines explicit)
/// and closes.
enum Item {
    Move(Point),
    Seg(CubicBez),
    Close,
}

fn path_items(path: &BezPath) -> Vec<Item> {
    let mut items = Vec::with_capacity(path.elements().len() + 1);
    let (mut start, mut last) = (Point::ZERO, Point::ZERO);
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                items.push(Item::Move(p));
                (start, last) = (p, p);
            }
            PathEl::LineTo(p) => {
                items.push(Item::Seg(line_cubic(last, p)));
                last = p;
            }
            PathEl::QuadTo(p1, p2) => {
                items.push(Item::Seg(kurbo::QuadBez::new(last, p1, p2).raise()));
                last = p2;
            }
            PathEl::CurveTo(p1, p2, p3) => {
                items.push(Item::Seg(CubicBez::new(last, p1, p2, p3)));
                last = p3;
            }
            PathEl::ClosePath => {
                if last != start {
                    items.push(Item::Seg(line_cubic(last, start)));
                }
                items.push(Item::Close);
                last = start;
            }
        }
    }
    items
}

/// The Hermite cubic from warped ends `q0`, `q3` and the end Jacobians of `c`'s warp.
fn hermite_from(
    c: &CubicBez,
    q0: Point,
    q3: Point,
    j0: [[f64; 2]; 2],
    j3: [[f64; 2]; 2],
) -> CubicBez {
    let map = |j: [[f64; 2]; 2], v: kurbo::Vec2| {
        kurbo::Vec2::new(j[0][0] * v.x + j[0][1] * v.y, j[1][0] * v.x + j[1][1] * v.y)
    };
    CubicBez::new(q0, q0 + map(j0, c.p1 - c.p0), q3 + map(j3, c.p2 - c.p3), q3)
}

fn line_cubic(a: Point, b: Point) -> CubicBez {
    CubicBez::new(a, a.lerp(b, 1.0 / 3.0), a.lerp(b, 2.0 / 3.0), b)
}

/// The smallest Jacobian determinant of `warp` on a `samples × samples` grid covering `region`
/// (corners included; `samples` is raised to at least 2). `det ≤ 0` somewhere means the warp
/// folds over (or collapses) there. NaN only if the warp itself is NaN.
pub fn min_jacobian_det(warp: &Warp, region: Rect, samples: usize) -> f64 {
    let n = samples.max(2);
    let mut min = f64::INFINITY;
    for i in 0..n {
        let y = region.y0 + (region.y1 - region.y0) * i as f64 / (n - 1) as f64;
        for k in 0..n {
            let x = region.x0 + (region.x1 - region.x0) * k as f64 / (n - 1) as f64;
            let j = warp.jacobian(Point::new(x, y));
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det.is_nan() {
                return f64::NAN;
            }
            min = min.min(det);
        }
    }
    min
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_ln_matches_std() {
        let mut x = 1e-300;
        while x < 1e300 {
            for m in [1.0, 1.1, 1.414, 1.415, 1.7, 1.999, std::f64::consts::SQRT_2] {
                let v = x * m;
                let (a, b) = (ln(v), v.ln());
                assert!(
                    (a - b).abs() <= 4.5e-16 * b.abs().max(1.0),
                    "ln({v}) = {a} vs {b}"
                );
            }
            x *= 3.7;
        }
        assert_eq!(kernel(0.0), 0.0);
        assert!(kernel(f64::NAN).is_nan());
        assert_eq!(kernel_with::<true>(0.0), 0.0);
        let fused = ln_with::<true>(123.456);
        assert!((fused - 123.456f64.ln()).abs() < 1e-15 * 5.0);
    }

    /// Every batch code path (whatever this CPU picks) agrees with the scalar `apply`.
    #[test]
    fn all_batch_paths_agree() {
        let src: Vec<Point> = (0..12)
            .map(|i| {
                Point::new(
                    50.0 * (i % 4) as f64 + 3.0 * i as f64,
                    40.0 * (i / 4) as f64,
                )
            })
            .collect();
        let tgt: Vec<Point> = src
            .iter()
            .map(|p| *p + (0.1 * p.y, 5.0 * (p.x / 30.0).sin()))
            .collect();
        let warp = Tps::new(&src, 0.0).unwrap().fit(&tgt).unwrap();
        let pts: Vec<Point> = (0..37)
            .map(|i| Point::new(7.0 * i as f64 - 20.0, 3.0 * i as f64))
            .collect();
        let scalar: Vec<Point> = pts.iter().map(|&p| warp.apply(p)).collect();
        let mut runs: Vec<Vec<Point>> = Vec::new();
        for fused in [false, true] {
            let mut out = Vec::new();
            if fused {
                warp.warp_points_generic::<true>(&pts, &mut out);
            } else {
                warp.warp_points_generic::<false>(&pts, &mut out);
            }
            runs.push(out);
        }
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("fma") {
                let mut out = Vec::new();
                // SAFETY: features checked just above.
                unsafe { warp.warp_points_avx2(&pts, &mut out) };
                runs.push(out);
            }
            if has!("avx512f") && has!("avx2") && has!("fma") {
                let mut out = Vec::new();
                // SAFETY: features checked just above.
                unsafe { warp.warp_points_avx512(&pts, &mut out) };
                runs.push(out);
            }
        }
        runs.push(warp.warp_points(&pts));
        for run in &runs {
            assert_eq!(run.len(), pts.len());
            for (a, b) in run.iter().zip(&scalar) {
                assert!((*a - *b).hypot() < 1e-9, "{a:?} vs {b:?}");
            }
        }
    }
}
