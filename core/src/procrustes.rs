//! Similarity Procrustes alignment and Generalised Procrustes Analysis (GPA).
//!
//! A similarity maps `p ↦ s R(θ) p + t`. [`align`] finds the least-squares similarity from one
//! point set onto another in closed form (Umeyama 1991 without reflection): with both sets
//! centred, `s cos θ = Σ(x·x') / Σ|x|²` and `s sin θ = Σ(x × x') / Σ|x|²`.

use kurbo::{Affine, Point, Vec2};

use crate::geometry::{centroid, Shape};

/// A 2-D similarity transform `p ↦ s R(θ) p + t`, stored as `a = s cos θ`, `b = s sin θ`.
/// Invariant: `a² + b² > 0` for a usable transform (scale `s = √(a² + b²)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// `s cos θ`.
    pub a: f64,
    /// `s sin θ`.
    pub b: f64,
    /// Translation.
    pub t: Vec2,
}

impl Default for Similarity {
    fn default() -> Self {
        Similarity::IDENTITY
    }
}

impl Similarity {
    /// The identity.
    pub const IDENTITY: Similarity = Similarity {
        a: 1.0,
        b: 0.0,
        t: Vec2::ZERO,
    };

    /// Scale factor `s`.
    pub fn scale(&self) -> f64 {
        self.a.hypot(self.b)
    }

    /// Rotation angle θ in radians (image coordinates: positive turns x toward y, i.e. clockwise on screen).
    pub fn angle(&self) -> f64 {
        self.b.atan2(self.a)
    }

    /// Applies the full transform to a point.
    pub fn apply(&self, p: Point) -> Point {
        Point::new(
            self.a * p.x - self.b * p.y + self.t.x,
            self.b * p.x + self.a * p.y + self.t.y,
        )
    }

    /// Applies only the linear part `s R` (for displacement vectors).
    pub fn apply_vec(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.a * v.x - self.b * v.y, self.b * v.x + self.a * v.y)
    }

    /// Applies the transform to every point of a shape.
    pub fn apply_shape(&self, s: &Shape) -> Shape {
        Shape {
            points: s.points.iter().map(|&p| self.apply(p)).collect(),
        }
    }

    /// The inverse transform. Requires `scale() > 0`.
    pub fn inverse(&self) -> Similarity {
        let d = self.a * self.a + self.b * self.b;
        let (a, b) = (self.a / d, -self.b / d);
        let t = Vec2::new(
            -(a * self.t.x - b * self.t.y),
            -(b * self.t.x + a * self.t.y),
        );
        Similarity { a, b, t }
    }

    /// `self ∘ other` (apply `other` first).
    pub fn compose(&self, other: &Similarity) -> Similarity {
        Similarity {
            a: self.a * other.a - self.b * other.b,
            b: self.b * other.a + self.a * other.b,
            t: self.apply_vec(other.t) + self.t,
        }
    }

    /// As a kurbo affine map.
    pub fn to_affine(&self) -> Affine {
        Affine::new([self.a, self.b, -self.b, self.a, self.t.x, self.t.y])
    }
}

/// The least-squares similarity mapping `from` onto `to`: minimises `Σ w_i |S(from_i) − to_i|²`
/// with unit weights. Degenerate input (all `from` points equal) gives a pure translation.
pub fn align(from: &[Point], to: &[Point]) -> Similarity {
    align_weighted(from, to, None)
}

/// [`align`] with optional non-negative per-point weights.
pub fn align_weighted(from: &[Point], to: &[Point], weights: Option<&[f64]>) -> Similarity {
    let w = |i: usize| weights.map_or(1.0, |w| w[i]);
    let n = from.len().min(to.len());
    let total: f64 = (0..n).map(w).sum();
    if n == 0 || total <= 0.0 {
        return Similarity::IDENTITY;
    }
    let mean =
        |pts: &[Point]| (0..n).fold(Vec2::ZERO, |acc, i| acc + pts[i].to_vec2() * w(i)) / total;
    let (cf, ct) = (mean(from), mean(to));
    let (mut sxx, mut dot, mut cross) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let x = from[i].to_vec2() - cf;
        let y = to[i].to_vec2() - ct;
        sxx += w(i) * x.hypot2();
        dot += w(i) * x.dot(y);
        cross += w(i) * x.cross(y);
    }
    let (a, b) = if sxx > 0.0 {
        (dot / sxx, cross / sxx)
    } else {
        (1.0, 0.0)
    };
    let lin = Similarity {
        a,
        b,
        t: Vec2::ZERO,
    };
    Similarity {
        a,
        b,
        t: ct - lin.apply_vec(cf),
    }
}

/// The similarity aligning `from` onto `to` using only the points at `indices`.
pub fn align_on(from: &Shape, to: &Shape, indices: &[usize]) -> Similarity {
    let f: Vec<Point> = indices.iter().map(|&i| from.points[i]).collect();
    let t: Vec<Point> = indices.iter().map(|&i| to.points[i]).collect();
    align(&f, &t)
}

/// Root-mean-square distance of points from their centroid (the "size" used by GPA).
pub fn rms_size(points: &[Point]) -> f64 {
    let c = centroid(points);
    if points.is_empty() {
        return 0.0;
    }
    (points.iter().map(|p| (*p - c).hypot2()).sum::<f64>() / points.len() as f64).sqrt()
}

/// Procrustes distance: RMS residual after aligning `a` onto `b`, divided by `b`'s RMS size.
/// Invariants: 0 for similar shapes; invariant to a similarity applied to `a`.
pub fn distance(a: &[Point], b: &[Point]) -> f64 {
    let s = align(a, b);
    let n = a.len().max(1) as f64;
    let r: f64 = a
        .iter()
        .zip(b)
        .map(|(&p, &q)| (s.apply(p) - q).hypot2())
        .sum::<f64>()
        / n;
    let size = rms_size(b);
    if size > 0.0 {
        r.sqrt() / size
    } else {
        r.sqrt()
    }
}

/// Result of Generalised Procrustes Analysis.
#[derive(Clone, Debug)]
pub struct Gpa {
    /// The mean shape: centroid at the origin, RMS size 1.
    pub mean: Shape,
    /// Every input shape aligned onto the mean.
    pub aligned: Vec<Shape>,
}

/// Generalised Procrustes Analysis: iteratively aligns all shapes to their mean, the mean being
/// re-normalised to centroid 0 and RMS size 1 (and its rotation fixed to the first shape) each
/// iteration, until the mean moves less than `1e-10`. Requires at least one shape.
pub fn generalized(shapes: &[Shape]) -> Gpa {
    let mut mean = normalise(&shapes[0]);
    let mut aligned: Vec<Shape> = shapes.to_vec();
    for _ in 0..100 {
        for (a, s) in aligned.iter_mut().zip(shapes) {
            *a = align(&s.points, &mean.points).apply_shape(s);
        }
        let mut next = average(&aligned);
        next = align(&next.points, &mean.points).apply_shape(&next);
        next = normalise(&next);
        let moved = next.mean_distance(&mean);
        mean = next;
        if moved < 1e-10 {
            break;
        }
    }
    for (a, s) in aligned.iter_mut().zip(shapes) {
        *a = align(&s.points, &mean.points).apply_shape(s);
    }
    Gpa { mean, aligned }
}

/// Translates to centroid 0 and scales to RMS size 1.
pub fn normalise(s: &Shape) -> Shape {
    let c = s.centroid();
    let size = rms_size(&s.points);
    let k = if size > 0.0 { 1.0 / size } else { 1.0 };
    Shape {
        points: s.points.iter().map(|&p| ((p - c) * k).to_point()).collect(),
    }
}

/// Point-wise mean of equally long shapes.
pub fn average(shapes: &[Shape]) -> Shape {
    let n = shapes[0].len();
    let k = 1.0 / shapes.len() as f64;
    let pts = (0..n)
        .map(|i| {
            (shapes
                .iter()
                .fold(Vec2::ZERO, |a, s| a + s.points[i].to_vec2())
                * k)
                .to_point()
        })
        .collect();
    Shape { points: pts }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts() -> Vec<Point> {
        vec![
            Point::new(0.0, 0.0),
            Point::new(3.0, 0.5),
            Point::new(1.0, 4.0),
            Point::new(-2.0, 1.5),
        ]
    }

    #[test]
    fn align_recovers_a_known_similarity() {
        let s = Similarity {
            a: 1.3 * 0.4f64.cos(),
            b: 1.3 * 0.4f64.sin(),
            t: Vec2::new(5.0, -2.0),
        };
        let from = pts();
        let to: Vec<Point> = from.iter().map(|&p| s.apply(p)).collect();
        let got = align(&from, &to);
        assert!((got.a - s.a).abs() < 1e-12 && (got.b - s.b).abs() < 1e-12);
        assert!((got.t - s.t).hypot() < 1e-12);
        assert!(distance(&from, &to) < 1e-12);
    }

    #[test]
    fn inverse_and_compose_are_consistent() {
        let s = Similarity {
            a: 0.7,
            b: -0.2,
            t: Vec2::new(1.0, 2.0),
        };
        let id = s.compose(&s.inverse());
        let p = Point::new(3.0, -4.0);
        assert!((id.apply(p) - p).hypot() < 1e-12);
        assert!((s.to_affine() * p - s.apply(p)).hypot() < 1e-12);
    }

    #[test]
    fn align_is_least_squares() {
        // Perturbing the optimum in any parameter must not reduce the residual.
        let from = pts();
        let to = vec![
            Point::new(1.0, 1.0),
            Point::new(4.2, 1.1),
            Point::new(2.5, 5.3),
            Point::new(-1.0, 2.0),
        ];
        let s = align(&from, &to);
        let res = |s: &Similarity| {
            from.iter()
                .zip(&to)
                .map(|(&p, &q)| (s.apply(p) - q).hypot2())
                .sum::<f64>()
        };
        let r0 = res(&s);
        for d in [
            [1e-4, 0.0, 0.0, 0.0],
            [0.0, 1e-4, 0.0, 0.0],
            [0.0, 0.0, 1e-4, 0.0],
            [0.0, 0.0, 0.0, 1e-4],
        ] {
            for sign in [1.0, -1.0] {
                let p = Similarity {
                    a: s.a + sign * d[0],
                    b: s.b + sign * d[1],
                    t: s.t + Vec2::new(sign * d[2], sign * d[3]),
                };
                assert!(res(&p) >= r0 - 1e-12);
            }
        }
    }

    #[test]
    fn gpa_mean_is_normalised_and_fits_similar_copies() {
        let base = Shape::new(pts());
        let copies: Vec<Shape> = (0..5)
            .map(|k| {
                let s = Similarity {
                    a: 1.0 + 0.1 * k as f64,
                    b: 0.05 * k as f64,
                    t: Vec2::new(k as f64, 2.0),
                };
                s.apply_shape(&base)
            })
            .collect();
        let g = generalized(&copies);
        assert!(g.mean.centroid().to_vec2().hypot() < 1e-12);
        assert!((rms_size(&g.mean.points) - 1.0).abs() < 1e-12);
        for a in &g.aligned {
            assert!(a.mean_distance(&g.mean) < 1e-9);
        }
    }
}
