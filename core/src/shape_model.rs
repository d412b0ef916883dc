//! The PCA shape model (Cootes & Taylor): `x ≈ x̄ + P b` in the normalised frame of the
//! Generalised-Procrustes mean (eq. 2 of the paper: `C' = mean + P b`).
//!
//! Projection aligns a shape onto the mean by a similarity, computes `b = Pᵀ (x − x̄)`, limits `b`
//! to a plausible range ([`Bound`]) and maps the reconstruction back with the inverse similarity.

use std::path::Path;

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::procrustes::{self, Similarity};

/// How far model parameters may go, in units of each mode's standard deviation `σ_i = √λ_i`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Bound {
    /// `|b_i| ≤ k σ_i` for every mode (clamped independently).
    Box(f64),
    /// `Σ b_i² / λ_i ≤ k²` (scaled back onto the ellipsoid when outside).
    Mahalanobis(f64),
    /// No limit.
    None,
}

impl Default for Bound {
    fn default() -> Self {
        Bound::Box(3.0)
    }
}

/// Weight of the prior `Σ b_j² / λ_j` in [`ShapeModel::complete`], relative to the squared
/// point errors in the model's normalised frame (RMS size 1). Chosen on the 47 real 68-point
/// faces of `shared/data` (brows and nose completed from the contour, eyes and mouth of a
/// 22-point scheme; mean error / IOD): 1e-6: 0.164, 1e-2: 0.118, 1e-1: 0.121, mean face
/// alone: 0.122 (`core/tests/sparse_scheme.rs`).
pub const COMPLETION_PRIOR: f64 = 1e-2;
/// Alternations of similarity and shape in [`ShapeModel::complete`] (converged well before).
const COMPLETION_ITERATIONS: usize = 30;

/// True when the points lie on one line (relative to their spread).
fn collinear(ps: &[kurbo::Point]) -> bool {
    let n = ps.len() as f64;
    let c = ps.iter().fold(kurbo::Vec2::ZERO, |a, p| a + p.to_vec2()) / n;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in ps {
        let d = p.to_vec2() - c;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    // Smallest over largest eigenvalue of the scatter matrix.
    let tr = sxx + syy;
    let det = sxx * syy - sxy * sxy;
    let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
    let (lo, hi) = (tr / 2.0 - disc, tr / 2.0 + disc);
    hi <= 0.0 || lo / hi < 1e-6
}

/// A trained PCA shape model. Invariants: `modes` has orthonormal columns; `variances` are
/// positive and descending; `mean` has centroid 0 and RMS size 1.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeModel {
    /// Mean shape (normalised frame).
    pub mean: Shape,
    /// `2N × M` matrix of modes, one per column, as row-major nested vectors for serialisation.
    modes: Vec<Vec<f64>>,
    /// Eigenvalue `λ_i` of each mode.
    pub variances: Vec<f64>,
    /// Parameter limit.
    pub bound: Bound,
    #[serde(skip)]
    p: Option<DMatrix<f64>>,
}

impl ShapeModel {
    /// Trains on `shapes` (GPA then PCA), keeping the fewest modes that explain at least
    /// `variance_share` (in (0, 1]) of the total variance. Needs ≥ 2 shapes of equal length.
    pub fn train(shapes: &[Shape], variance_share: f64) -> Result<ShapeModel> {
        if shapes.len() < 2 {
            return Err(Error::invalid_no_hint(
                "a shape model needs at least 2 training shapes",
            ));
        }
        let n = shapes[0].len();
        if shapes.iter().any(|s| s.len() != n || !s.is_finite()) || n < 3 {
            return Err(Error::invalid_no_hint(
                "training shapes must be finite and have equal point counts (≥ 3)",
            ));
        }
        if !(variance_share > 0.0 && variance_share <= 1.0) {
            return Err(Error::invalid(
                format!("variance share {variance_share} is not in (0, 1]"),
                "use e.g. 0.98",
            ));
        }
        let gpa = procrustes::generalized(shapes);
        let mean = gpa.mean.to_vector();
        let d = 2 * n;
        let mut x = DMatrix::zeros(d, shapes.len());
        for (j, s) in gpa.aligned.iter().enumerate() {
            x.set_column(j, &(s.to_vector() - &mean));
        }
        let cov = &x * x.transpose() / (shapes.len() as f64 - 1.0);
        let eig = SymmetricEigen::new(cov);
        let mut order: Vec<usize> = (0..d).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[j].total_cmp(&eig.eigenvalues[i]));
        let total: f64 = eig.eigenvalues.iter().filter(|&&v| v > 0.0).sum();
        let mut kept = Vec::new();
        let mut acc = 0.0;
        for &i in &order {
            let v = eig.eigenvalues[i];
            if v <= total * 1e-12 || (acc >= variance_share * total && !kept.is_empty()) {
                break;
            }
            acc += v;
            kept.push(i);
        }
        let p = DMatrix::from_fn(d, kept.len(), |r, c| eig.eigenvectors[(r, kept[c])]);
        let variances = kept.iter().map(|&i| eig.eigenvalues[i]).collect();
        Ok(ShapeModel::from_parts(
            gpa.mean,
            p,
            variances,
            Bound::default(),
        ))
    }

    fn from_parts(mean: Shape, p: DMatrix<f64>, variances: Vec<f64>, bound: Bound) -> ShapeModel {
        let modes = (0..p.nrows())
            .map(|r| p.row(r).iter().copied().collect())
            .collect();
        ShapeModel {
            mean,
            modes,
            variances,
            bound,
            p: Some(p),
        }
    }

    /// Number of modes `M`.
    pub fn n_modes(&self) -> usize {
        self.variances.len()
    }

    /// The `2N × M` mode matrix `P`.
    pub fn modes(&self) -> DMatrix<f64> {
        self.p.clone().unwrap_or_else(|| self.rebuild_p())
    }

    fn rebuild_p(&self) -> DMatrix<f64> {
        let m = self.variances.len();
        DMatrix::from_fn(self.modes.len(), m, |r, c| self.modes[r][c])
    }

    fn p(&self) -> std::borrow::Cow<'_, DMatrix<f64>> {
        match &self.p {
            Some(p) => std::borrow::Cow::Borrowed(p),
            None => std::borrow::Cow::Owned(self.rebuild_p()),
        }
    }

    /// Parameters `b = Pᵀ (x − x̄)` of a shape already in the model frame (no limit applied).
    pub fn parameters(&self, normalised: &Shape) -> DVector<f64> {
        self.p().transpose() * (normalised.to_vector() - self.mean.to_vector())
    }

    /// Limits `b` according to [`ShapeModel::bound`].
    pub fn limit(&self, b: &mut DVector<f64>) {
        match self.bound {
            Bound::None => {}
            Bound::Box(k) => {
                for (bi, &l) in b.iter_mut().zip(&self.variances) {
                    let lim = k * l.sqrt();
                    *bi = bi.clamp(-lim, lim);
                }
            }
            Bound::Mahalanobis(k) => {
                let m2: f64 = b
                    .iter()
                    .zip(&self.variances)
                    .map(|(bi, l)| bi * bi / l)
                    .sum();
                if m2 > k * k {
                    *b *= k / m2.sqrt();
                }
            }
        }
    }

    /// The model shape `x̄ + P b` in the normalised frame.
    pub fn reconstruct(&self, b: &DVector<f64>) -> Shape {
        Shape::from_vector(&(self.mean.to_vector() + &*self.p() * b))
    }

    /// Projects a shape into the model and back (eq. 2): align onto the mean, `b = Pᵀ(x − x̄)`,
    /// limit `b`, reconstruct, map back to the input's frame. Returns the plausible shape and `b`.
    pub fn project(&self, shape: &Shape) -> (Shape, DVector<f64>) {
        let to_model: Similarity = procrustes::align(&shape.points, &self.mean.points);
        let mut b = self.parameters(&to_model.apply_shape(shape));
        self.limit(&mut b);
        let back = to_model.inverse().apply_shape(&self.reconstruct(&b));
        (back, b)
    }

    /// Completes a shape of which only some points are known (a face in a sparse scheme):
    /// finds the similarity `T` and parameters `b` minimising
    /// `Σ_known ‖T(x̄ + P b)_i − y_i‖² + ρ Σ_j b_j² / λ_j` (`ρ` = [`COMPLETION_PRIOR`], a weak
    /// prior that keeps modes the known points do not constrain at the mean), within the
    /// model's [`Bound`], by alternating the similarity (Procrustes) and the linear least squares
    /// in `b`. Returns the whole model shape in the input's frame, with the known points
    /// exactly where they were given. Needs at least 3 known points, not all on one line.
    pub fn complete(&self, known: &[(usize, kurbo::Point)]) -> Result<Shape> {
        let n = self.mean.len();
        if known
            .iter()
            .any(|(i, p)| *i >= n || !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(Error::invalid_no_hint(
                "cannot complete the face: a known point is out of range or not a finite number",
            ));
        }
        let ys: Vec<kurbo::Point> = known.iter().map(|k| k.1).collect();
        if known.len() < 3 || procrustes::rms_size(&ys) <= 0.0 || collinear(&ys) {
            return Err(Error::invalid(
                format!(
                    "cannot complete the face from {} points: at least 3 points not on one line are needed",
                    known.len()
                ),
                "name more of the scheme's points with the shared vocabulary (scheme `names`)",
            ));
        }
        let p = self.p();
        let m = self.n_modes();
        let mut b = DVector::zeros(m);
        let mut to_input = Similarity::IDENTITY;
        for _ in 0..COMPLETION_ITERATIONS {
            let model = self.reconstruct(&b);
            let from: Vec<kurbo::Point> = known.iter().map(|(i, _)| model.points[*i]).collect();
            to_input = procrustes::align(&from, &ys);
            // Known points in the model frame.
            let back = to_input.inverse();
            let rows = known.len() * 2;
            let a = DMatrix::from_fn(rows, m, |r, c| p[(2 * known[r / 2].0 + r % 2, c)]);
            let rhs = DVector::from_fn(rows, |r, _| {
                let (i, y) = known[r / 2];
                let y = back.apply(y);
                let target = if r % 2 == 0 { y.x } else { y.y };
                let mean = self.mean.points[i];
                target - if r % 2 == 0 { mean.x } else { mean.y }
            });
            let mut normal = a.transpose() * &a;
            for j in 0..m {
                normal[(j, j)] += COMPLETION_PRIOR / self.variances[j].max(1e-300);
            }
            let Some(next) = normal.cholesky().map(|c| c.solve(&(a.transpose() * &rhs))) else {
                break;
            };
            b = next;
            self.limit(&mut b);
        }
        let mut out = to_input.apply_shape(&self.reconstruct(&b));
        for (i, y) in known {
            out.points[*i] = *y;
        }
        Ok(out)
    }

    /// Saves as RON (atomically: temporary file, then rename).
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = ron::ser::to_string_pretty(self, ron::ser::PrettyConfig::default())
            .map_err(|e| Error::invalid_no_hint(format!("cannot serialise shape model: {e}")))?;
        crate::io::write_atomic(path, text.as_bytes())
    }

    /// Loads a model saved by [`ShapeModel::save`], checking its invariants.
    pub fn load(path: &Path) -> Result<ShapeModel> {
        let text = crate::limits::read_text(path, crate::limits::FileKind::ShapeModel)?;
        let m: ShapeModel = crate::ron_text::parse(
            &text,
            path,
            "create shape models with `facetoon db build` and the `model_out` setting",
        )?;
        let d = m.mean.len() * 2;
        if m.modes.len() != d || m.modes.iter().any(|r| r.len() != m.variances.len()) {
            return Err(Error::parse(
                path,
                None,
                "mode matrix does not match the mean shape",
            ));
        }
        let finite = m.mean.is_finite()
            && m.modes.iter().flatten().all(|v| v.is_finite())
            && m.variances.iter().all(|v| v.is_finite() && *v > 0.0);
        if !finite || m.mean.len() > crate::limits::MAX_SCHEME_POINTS {
            return Err(Error::parse_hint(
                path,
                None,
                "the shape model holds non-finite numbers, non-positive variances or too many points",
                "create shape models with `facetoon db build` and the `model_out` setting",
            ));
        }
        let p = m.rebuild_p();
        Ok(ShapeModel { p: Some(p), ..m })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Point;

    fn family() -> Vec<Shape> {
        // Shapes spanning two deformation modes plus similarity jitter.
        let base = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0), (1.0, 2.0)];
        (0..12)
            .map(|k| {
                let (u, v) = ((k as f64 * 0.7).sin() * 0.2, (k as f64 * 1.3).cos() * 0.1);
                let pts = base
                    .iter()
                    .enumerate()
                    .map(|(i, &(x, y))| {
                        let dx = if i == 1 || i == 2 { u } else { 0.0 };
                        let dy = if i == 4 { v } else { 0.0 };
                        Point::new(x + dx, y + dy)
                    })
                    .collect();
                let s = Similarity {
                    a: 1.0 + 0.05 * k as f64,
                    b: 0.02 * k as f64,
                    t: kurbo::Vec2::new(k as f64, 0.0),
                };
                s.apply_shape(&Shape::new(pts))
            })
            .collect()
    }

    #[test]
    fn reconstructs_training_shapes() {
        let shapes = family();
        let mut m = ShapeModel::train(&shapes, 1.0).unwrap();
        m.bound = Bound::None;
        for s in &shapes {
            let (r, _) = m.project(s);
            assert!(r.mean_distance(s) < 1e-6, "error {}", r.mean_distance(s));
        }
    }

    #[test]
    fn two_deformation_modes_explain_the_family() {
        let m = ShapeModel::train(&family(), 0.99).unwrap();
        assert_eq!(m.n_modes(), 2, "variances {:?}", m.variances);
    }

    #[test]
    fn modes_are_orthonormal_and_sorted() {
        let m = ShapeModel::train(&family(), 0.98).unwrap();
        let p = m.modes();
        let g = p.transpose() * &p;
        assert!((g - DMatrix::identity(m.n_modes(), m.n_modes())).norm() < 1e-9);
        assert!(m.variances.windows(2).all(|w| w[0] >= w[1]));
    }

    #[test]
    fn limits_clamp_parameters() {
        let mut m = ShapeModel::train(&family(), 1.0).unwrap();
        let mut b = DVector::from_element(m.n_modes(), 100.0);
        m.limit(&mut b);
        for (bi, l) in b.iter().zip(&m.variances) {
            assert!((bi - 3.0 * l.sqrt()).abs() < 1e-12);
        }
        m.bound = Bound::Mahalanobis(2.0);
        let mut b = DVector::from_element(m.n_modes(), 100.0);
        m.limit(&mut b);
        let d: f64 = b.iter().zip(&m.variances).map(|(x, l)| x * x / l).sum();
        assert!((d.sqrt() - 2.0).abs() < 1e-9);
    }

    #[test]
    fn save_load_round_trip() {
        let m = ShapeModel::train(&family(), 0.98).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("model.ron");
        m.save(&path).unwrap();
        let l = ShapeModel::load(&path).unwrap();
        let s = &family()[3];
        assert!(m.project(s).0.mean_distance(&l.project(s).0) < 1e-9);
    }

    #[test]
    fn rejects_bad_training_sets() {
        assert!(ShapeModel::train(&family()[..1], 0.98).is_err());
        assert!(ShapeModel::train(&family(), 1.5).is_err());
    }
}
