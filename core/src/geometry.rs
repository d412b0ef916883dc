//! Shapes: ordered sets of 2-D landmark points, in pixel coordinates (x right, y down).

use kurbo::{Affine, Point, Vec2};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// An ordered set of landmark points. Invariant: the order is the scheme's point order, so two
/// shapes of one scheme correspond point by point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct Shape {
    /// The points, in the scheme's order.
    pub points: Vec<Point>,
}

impl Shape {
    /// A shape from points.
    pub fn new(points: Vec<Point>) -> Self {
        Shape { points }
    }

    /// A shape from `(x, y)` pairs.
    pub fn from_xy(xy: &[[f64; 2]]) -> Self {
        Shape {
            points: xy.iter().map(|p| Point::new(p[0], p[1])).collect(),
        }
    }

    /// The points as `(x, y)` pairs.
    pub fn to_xy(&self) -> Vec<[f64; 2]> {
        self.points.iter().map(|p| [p.x, p.y]).collect()
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when the shape has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Mean of the points (the origin for an empty shape).
    pub fn centroid(&self) -> Point {
        centroid(&self.points)
    }

    /// The shape as the vector `(x0, y0, x1, y1, ...)`, length `2 N`.
    pub fn to_vector(&self) -> DVector<f64> {
        DVector::from_iterator(
            self.points.len() * 2,
            self.points.iter().flat_map(|p| [p.x, p.y]),
        )
    }

    /// Inverse of [`Shape::to_vector`]. Panics only if `v` has odd length (a programming error).
    pub fn from_vector(v: &DVector<f64>) -> Self {
        assert!(
            v.len().is_multiple_of(2),
            "shape vector must have even length"
        );
        Shape {
            points: v
                .as_slice()
                .chunks(2)
                .map(|c| Point::new(c[0], c[1]))
                .collect(),
        }
    }

    /// The sub-shape of the given point indices, in that order.
    pub fn subset(&self, indices: &[usize]) -> Shape {
        Shape {
            points: indices.iter().map(|&i| self.points[i]).collect(),
        }
    }

    /// Writes `part`'s points back at `indices` (inverse of [`Shape::subset`]).
    pub fn set_subset(&mut self, indices: &[usize], part: &Shape) {
        for (&i, &p) in indices.iter().zip(&part.points) {
            self.points[i] = p;
        }
    }

    /// `self + d` point by point (d are displacements).
    pub fn add_displacements(&self, d: &[Vec2]) -> Shape {
        Shape {
            points: self.points.iter().zip(d).map(|(&p, &v)| p + v).collect(),
        }
    }

    /// Displacements `self − base`, point by point.
    pub fn displacements_from(&self, base: &Shape) -> Vec<Vec2> {
        self.points
            .iter()
            .zip(&base.points)
            .map(|(&p, &q)| p - q)
            .collect()
    }

    /// The shape mapped by an affine transform.
    pub fn transformed(&self, a: Affine) -> Shape {
        Shape {
            points: self.points.iter().map(|&p| a * p).collect(),
        }
    }

    /// Mean Euclidean distance between corresponding points. Invariant: 0 iff equal shapes.
    pub fn mean_distance(&self, other: &Shape) -> f64 {
        if self.points.is_empty() {
            return 0.0;
        }
        let s: f64 = self
            .points
            .iter()
            .zip(&other.points)
            .map(|(p, q)| p.distance(*q))
            .sum();
        s / self.points.len() as f64
    }

    /// True when every coordinate is finite.
    pub fn is_finite(&self) -> bool {
        self.points
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite())
    }

    /// Axis-aligned bounding box; `None` for an empty shape.
    pub fn bounds(&self) -> Option<kurbo::Rect> {
        let first = *self.points.first()?;
        Some(
            self.points
                .iter()
                .fold(kurbo::Rect::from_points(first, first), |r, &p| {
                    r.union_pt(p)
                }),
        )
    }
}

/// Mean of points (the origin for none).
pub fn centroid(points: &[Point]) -> Point {
    if points.is_empty() {
        return Point::ORIGIN;
    }
    let s = points.iter().fold(Vec2::ZERO, |a, p| a + p.to_vec2());
    (s / points.len() as f64).to_point()
}
