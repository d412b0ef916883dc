//! Generic brush geometry that styles share. It knows nothing of any particular style:
//! a seeded deterministic [`Rng`], flattening and arc-length resampling ([`Polyline`]),
//! variable-width outlines ([`variable_width_outline`]), pressure tapers ([`taper_profile`]),
//! smooth random perturbation ([`jitter`]), hatching of closed regions ([`hatch`]) and
//! smooth curves through points ([`catmull_rom`]).
//!
//! Every function accepts arbitrary input without panicking: non-finite points are dropped,
//! degenerate parameters give empty (or minimal) output.

use kurbo::{BezPath, Line, PathEl, Point, Vec2};

// ---------------------------------------------------------------------------------------------
// Random numbers.
// ---------------------------------------------------------------------------------------------

/// A small deterministic generator (SplitMix64). Same seed ⇒ same sequence, on every platform.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator started from `seed`.
    pub fn from_seed(seed: u64) -> Rng {
        Rng { state: seed }
    }

    /// A 64-bit hash of `(seed, id)` (FNV-1a over `id`, mixed with `seed` by SplitMix64's
    /// finaliser). Use it to give every stroke its own stable stream: `Rng::from_seed(Rng::hash(seed, id))`.
    pub fn hash(seed: u64, id: &str) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in id.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        mix(h ^ mix(seed.wrapping_add(0x9e37_79b9_7f4a_7c15)))
    }

    /// Shorthand for `Rng::from_seed(Rng::hash(seed, id))`.
    pub fn for_id(seed: u64, id: &str) -> Rng {
        Rng::from_seed(Rng::hash(seed, id))
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        mix(self.state)
    }

    /// Uniform in `[0, 1)` (53 random bits).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)` (or `lo` when `hi <= lo`).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        let u = self.next_f64();
        if hi > lo {
            lo + (hi - lo) * u
        } else {
            lo
        }
    }

    /// Uniform in `[-1, 1)`.
    pub fn signed(&mut self) -> f64 {
        self.next_f64() * 2.0 - 1.0
    }

    /// An independent generator derived from this one and `salt` (does not advance `self`).
    pub fn fork(&self, salt: u64) -> Rng {
        Rng::from_seed(mix(
            self.state ^ mix(salt.wrapping_add(0x632b_e59b_d9b4_e019))
        ))
    }
}

/// SplitMix64 finaliser: a bijective avalanche mix of 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

// ---------------------------------------------------------------------------------------------
// Polylines: flattening and arc-length resampling.
// ---------------------------------------------------------------------------------------------

/// A polyline: finite points, no two consecutive equal. For a closed polyline the last point
/// connects back to the first (the first point is not repeated at the end).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Polyline {
    /// The vertices.
    pub points: Vec<Point>,
    /// True when the last vertex connects to the first.
    pub closed: bool,
}

impl Polyline {
    /// A polyline from points; drops non-finite points, consecutive duplicates, and (for a
    /// closed one) a last point equal to the first.
    pub fn new(points: impl IntoIterator<Item = Point>, closed: bool) -> Polyline {
        let points = points.into_iter();
        let mut out: Vec<Point> = Vec::with_capacity(points.size_hint().0);
        for p in points {
            if p.is_finite() && out.last().is_none_or(|q| q.distance_squared(p) > 1e-18) {
                out.push(p);
            }
        }
        if closed && out.len() > 1 && out[0].distance_squared(out[out.len() - 1]) <= 1e-18 {
            out.pop();
        }
        Polyline {
            points: out,
            closed,
        }
    }

    /// Number of segments (`n − 1` open, `n` closed with ≥ 2 points).
    pub fn segment_count(&self) -> usize {
        match self.points.len() {
            0 | 1 => 0,
            n if self.closed => n,
            n => n - 1,
        }
    }

    /// Segment `i` as `(start, end)`, `i < segment_count()`.
    fn segment(&self, i: usize) -> (Point, Point) {
        let n = self.points.len();
        (self.points[i], self.points[(i + 1) % n])
    }

    /// Cumulative arc length at each vertex (`[0, ...]`), plus, when closed, the total at the
    /// end (so the vector has `segment_count() + 1` entries when there is a segment).
    pub fn cumulative_lengths(&self) -> Vec<f64> {
        let mut cum = Vec::with_capacity(self.points.len() + 1);
        if self.points.is_empty() {
            return cum;
        }
        cum.push(0.0);
        let mut acc = 0.0;
        for i in 0..self.segment_count() {
            let (a, b) = self.segment(i);
            acc += a.distance(b);
            cum.push(acc);
        }
        cum
    }

    /// Total arc length.
    pub fn length(&self) -> f64 {
        self.cumulative_lengths().last().copied().unwrap_or(0.0)
    }

    /// The point at arc-length fraction `t ∈ [0, 1]` (clamped; wraps for closed polylines).
    pub fn point_at(&self, t: f64) -> Option<Point> {
        let cum = self.cumulative_lengths();
        let total = *cum.last()?;
        if self.segment_count() == 0 || total <= 0.0 {
            return self.points.first().copied();
        }
        let s = if t.is_finite() {
            t.clamp(0.0, 1.0) * total
        } else {
            0.0
        };
        let i = cum
            .partition_point(|&c| c <= s)
            .saturating_sub(1)
            .min(self.segment_count() - 1);
        let (a, b) = self.segment(i);
        let len = cum[i + 1] - cum[i];
        let u = if len > 0.0 { (s - cum[i]) / len } else { 0.0 };
        Some(a.lerp(b, u.clamp(0.0, 1.0)))
    }

    /// A copy with extra vertices so that no segment is longer than `max_len` (original
    /// vertices are kept). Returns a clone when `max_len` is not positive and finite.
    pub fn subdivided(&self, max_len: f64) -> Polyline {
        if !(max_len.is_finite() && max_len > 0.0) {
            return self.clone();
        }
        let mut pts = Vec::with_capacity(self.points.len() * 2);
        for i in 0..self.segment_count() {
            let (a, b) = self.segment(i);
            let k = ((a.distance(b) / max_len).ceil() as usize).clamp(1, 100_000);
            pts.extend((0..k).map(|j| a.lerp(b, j as f64 / k as f64)));
        }
        if !self.closed {
            pts.extend(self.points.last().copied());
        }
        if pts.is_empty() {
            pts.extend(self.points.first().copied());
        }
        Polyline {
            points: pts,
            closed: self.closed,
        }
    }

    /// The polyline resampled at `n ≥ 2` points uniformly spaced by arc length (endpoints
    /// included; for closed ones, `n` points around, none repeated). Empty in → empty out.
    pub fn resampled(&self, n: usize) -> Polyline {
        let n = n.max(2);
        if self.points.len() < 2 {
            return self.clone();
        }
        let denom = if self.closed {
            n as f64
        } else {
            (n - 1) as f64
        };
        let pts = (0..n).filter_map(|i| self.point_at(i as f64 / denom));
        Polyline::new(pts, self.closed)
    }

    /// Unit tangent at every vertex (average of the adjacent segment directions).
    pub fn tangents(&self) -> Vec<Vec2> {
        let n = self.points.len();
        let dir = |a: Point, b: Point| unit(b - a).unwrap_or(Vec2::new(1.0, 0.0));
        (0..n)
            .map(|i| {
                let prev = if i > 0 {
                    Some(self.points[i - 1])
                } else if self.closed && n > 2 {
                    Some(self.points[n - 1])
                } else {
                    None
                };
                let next = if i + 1 < n {
                    Some(self.points[i + 1])
                } else if self.closed && n > 2 {
                    Some(self.points[0])
                } else {
                    None
                };
                let p = self.points[i];
                match (prev, next) {
                    (Some(a), Some(b)) => unit(dir(a, p) + dir(p, b)).unwrap_or(dir(a, p)),
                    (Some(a), None) => dir(a, p),
                    (None, Some(b)) => dir(p, b),
                    (None, None) => Vec2::new(1.0, 0.0),
                }
            })
            .collect()
    }

    /// The polyline as a path of line segments (closed with `Z` when closed).
    pub fn to_path(&self) -> BezPath {
        let mut els = Vec::with_capacity(self.points.len() + 1);
        self.push_to(&mut els);
        BezPath::from_vec(els)
    }

    /// Appends the elements of [`Polyline::to_path`] to `els`.
    fn push_to(&self, els: &mut Vec<PathEl>) {
        let Some(&first) = self.points.first() else {
            return;
        };
        els.reserve(self.points.len() + 1);
        els.push(PathEl::MoveTo(first));
        els.extend(self.points[1..].iter().map(|&p| PathEl::LineTo(p)));
        if self.closed {
            els.push(PathEl::ClosePath);
        }
    }
}

/// `v / |v|`, or `None` for a (near) zero or non-finite vector.
fn unit(v: Vec2) -> Option<Vec2> {
    let l = v.hypot();
    (l.is_finite() && l > 1e-12).then(|| v / l)
}

/// A sanitised tolerance: finite, in `[1e-3, 1e3]` (0.25 for non-finite input).
fn sane_tolerance(tolerance: f64) -> f64 {
    if tolerance.is_finite() {
        tolerance.clamp(1e-3, 1e3)
    } else {
        0.25
    }
}

/// The subpaths of `path` flattened to polylines within `tolerance` (scene units). A subpath
/// is closed when it ends with `Z`. Subpaths with a non-finite point or a coordinate beyond
/// [`MAX_COORD`] are dropped, as are empty ones.
pub fn flatten(path: &BezPath, tolerance: f64) -> Vec<Polyline> {
    let tol = sane_tolerance(tolerance);
    let mut out = Vec::new();
    let mut cur: Vec<Point> = Vec::new();
    let finish = |cur: &mut Vec<Point>, closed: bool, out: &mut Vec<Polyline>| {
        let pl = Polyline::new(cur.drain(..), closed);
        if !pl.points.is_empty() {
            out.push(pl);
        }
    };
    kurbo::flatten(sanitize(path), tol, |el| match el {
        PathEl::MoveTo(p) => {
            finish(&mut cur, false, &mut out);
            cur.push(p);
        }
        PathEl::LineTo(p) => cur.push(p),
        PathEl::ClosePath => finish(&mut cur, true, &mut out),
        PathEl::QuadTo(_, p) | PathEl::CurveTo(_, _, p) => cur.push(p),
    });
    finish(&mut cur, false, &mut out);
    out
}

/// Largest coordinate magnitude the brush functions accept; subpaths reaching beyond it are
/// dropped (they are far off any canvas and would flatten into millions of segments).
pub const MAX_COORD: f64 = 1e7;

/// The elements of `path` without subpaths that contain a non-finite point or a coordinate
/// beyond [`MAX_COORD`]; every kept subpath starts with `MoveTo`.
fn sanitize(path: &BezPath) -> Vec<PathEl> {
    let mut out = Vec::with_capacity(path.elements().len());
    let mut sub: Vec<PathEl> = Vec::new();
    let mut ok = false;
    let flush = |sub: &mut Vec<PathEl>, ok: bool, out: &mut Vec<PathEl>| {
        if ok {
            out.append(sub);
        }
        sub.clear();
    };
    for &el in path.elements() {
        if let PathEl::MoveTo(_) = el {
            flush(&mut sub, ok, &mut out);
            ok = true;
        } else if sub.is_empty() {
            continue; // a segment without a start point
        }
        ok &= el_finite(&el) && el_bounded(&el);
        sub.push(el);
    }
    flush(&mut sub, ok, &mut out);
    out
}

fn el_bounded(el: &PathEl) -> bool {
    let b = |p: &Point| p.x.abs() <= MAX_COORD && p.y.abs() <= MAX_COORD;
    match el {
        PathEl::MoveTo(p) | PathEl::LineTo(p) => b(p),
        PathEl::QuadTo(a, p) => b(a) && b(p),
        PathEl::CurveTo(a, c, p) => b(a) && b(c) && b(p),
        PathEl::ClosePath => true,
    }
}

fn el_finite(el: &PathEl) -> bool {
    match el {
        PathEl::MoveTo(p) | PathEl::LineTo(p) => p.is_finite(),
        PathEl::QuadTo(a, p) => a.is_finite() && p.is_finite(),
        PathEl::CurveTo(a, b, p) => a.is_finite() && b.is_finite() && p.is_finite(),
        PathEl::ClosePath => true,
    }
}

// ---------------------------------------------------------------------------------------------
// Variable-width outlines.
// ---------------------------------------------------------------------------------------------

/// A pressure profile: `w(t) = nominal · ((1 − τ) + τ · sin(π/2 · min(1, min(t, 1 − t) / 0.3)))`
/// with `τ = taper` clamped to `[0, 1]`. So `τ = 0` is a constant width, `τ = 1` tapers to a
/// point at both ends; the width is `nominal` over the middle 40 % of the stroke.
/// Non-finite or negative `nominal` counts as 0.
pub fn taper_profile(taper: f64, nominal: f64) -> impl Fn(f64) -> f64 {
    let tau = if taper.is_finite() {
        taper.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let w = if nominal.is_finite() {
        nominal.max(0.0)
    } else {
        0.0
    };
    move |t: f64| {
        let t = if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.5
        };
        let r = (t.min(1.0 - t) / 0.3).min(1.0);
        w * ((1.0 - tau) + tau * (r * std::f64::consts::FRAC_PI_2).sin())
    }
}

/// A closed, filled (non-zero rule) shape covering `path` drawn with a pen whose full width at
/// arc-length fraction `t ∈ [0, 1]` is `width(t)`.
///
/// Each subpath is treated as one stroke (`t` runs 0 → 1 along it). Open subpaths get round
/// caps of radius `width/2` at the ends; closed subpaths give a ring (outer and inner
/// boundaries of opposite orientation). A zero-length subpath gives a disc of diameter
/// `width(0.5)`. The boundary lies within `tolerance` of the ideal offset curves, and at each
/// sample the distance between the two sides, along the normal, is `width(t)`.
pub fn variable_width_outline(
    path: &BezPath,
    width: impl Fn(f64) -> f64,
    tolerance: f64,
) -> BezPath {
    variable_width_outline_dir(path, |t, _| width(t), tolerance)
}

/// Like [`variable_width_outline`], but the width may also depend on the unit tangent `d` of
/// the stroke at `t` (`width(t, d)`), e.g. for a calligraphic nib.
pub fn variable_width_outline_dir(
    path: &BezPath,
    width: impl Fn(f64, Vec2) -> f64,
    tolerance: f64,
) -> BezPath {
    let tol = sane_tolerance(tolerance);
    let mut out = Vec::new();
    for poly in flatten(path, tol) {
        let poly = poly.subdivided((tol * 12.0).max(0.75));
        outline_polyline(&poly, &width, tol, &mut out);
    }
    BezPath::from_vec(out)
}

/// [`variable_width_outline`] of polylines (e.g. from [`jitter_polylines`]), subdivided so
/// that no segment is longer than `max_segment` (the width profile is sampled at the
/// vertices). With `max_segment = max(12·tolerance, 0.75)` this is the outline of
/// `Polyline::to_path` of each, without the round trip through a path. Polylines with a
/// coordinate beyond [`MAX_COORD`] are dropped, as [`flatten`] drops them.
pub fn variable_width_outline_polylines(
    polys: &[Polyline],
    width: impl Fn(f64) -> f64,
    tolerance: f64,
    max_segment: f64,
) -> BezPath {
    let tol = sane_tolerance(tolerance);
    let width = |t: f64, _: Vec2| width(t);
    let mut out = Vec::new();
    for poly in polys {
        let bounded = poly
            .points
            .iter()
            .all(|p| p.x.abs() <= MAX_COORD && p.y.abs() <= MAX_COORD);
        if poly.points.is_empty() || !bounded {
            continue;
        }
        let poly = poly.subdivided(max_segment);
        outline_polyline(&poly, &width, tol, &mut out);
    }
    BezPath::from_vec(out)
}

/// The segment length [`jitter`] and [`variable_width_outline`] subdivide to for a
/// `tolerance`: `max(12·tolerance, 0.75)`.
pub fn default_max_segment(tolerance: f64) -> f64 {
    (sane_tolerance(tolerance) * 12.0).max(0.75)
}

/// Appends the outline of one polyline to `out`.
fn outline_polyline(
    poly: &Polyline,
    width: &impl Fn(f64, Vec2) -> f64,
    tol: f64,
    out: &mut Vec<PathEl>,
) {
    let cum = poly.cumulative_lengths();
    let total = cum.last().copied().unwrap_or(0.0);
    let half = |t: f64, d: Vec2| {
        let w = width(t, d);
        if w.is_finite() {
            (w * 0.5).clamp(0.0, 1e6)
        } else {
            0.0
        }
    };
    if poly.segment_count() == 0 || total <= 1e-9 {
        if let Some(&p) = poly.points.first() {
            let r = half(0.5, Vec2::new(1.0, 0.0));
            if r > 0.0 {
                push_ring(
                    out,
                    &arc_points(p, Vec2::new(r, 0.0), Vec2::new(0.0, r), 2.0, tol, r),
                );
            }
        }
        return;
    }
    let tangents = poly.tangents();
    let mut left = Vec::with_capacity(poly.points.len());
    let mut right = Vec::with_capacity(poly.points.len());
    let mut halves = Vec::with_capacity(poly.points.len());
    for (i, (&p, &d)) in poly.points.iter().zip(&tangents).enumerate() {
        let h = half(cum[i] / total, d);
        let n = Vec2::new(-d.y, d.x) * h * miter_factor(poly, i, d);
        left.push(p + n);
        right.push(p - n);
        halves.push(h);
    }
    if poly.closed {
        push_ring(out, &left);
        right.reverse();
        push_ring(out, &right);
        return;
    }
    let last = poly.points.len() - 1;
    let mut ring = left;
    let (pe, de, he) = (poly.points[last], tangents[last], halves[last]);
    ring.extend(cap_points(pe, de, he, tol));
    ring.extend(right.iter().rev());
    let (ps, ds, hs) = (poly.points[0], tangents[0], halves[0]);
    ring.extend(cap_points(ps, -ds, hs, tol));
    push_ring(out, &ring);
}

/// `1 / cos(half turn angle)` at vertex `i`, capped at 2, so the offset keeps the width at corners.
fn miter_factor(poly: &Polyline, i: usize, d: Vec2) -> f64 {
    let n = poly.points.len();
    if !poly.closed && (i == 0 || i + 1 == n) || n < 3 {
        return 1.0;
    }
    let next = poly.points[(i + 1) % n];
    let seg = unit(next - poly.points[i]).unwrap_or(d);
    let c = seg.dot(d).abs();
    1.0 / c.max(0.5)
}

/// The interior points of a half-disc cap at `p`, heading `d`, radius `h` (from the left side
/// round to the right side, left = `p + h·n`, `n` = `d` rotated +90°).
fn cap_points(p: Point, d: Vec2, h: f64, tol: f64) -> Vec<Point> {
    if h <= 0.0 {
        return Vec::new();
    }
    let n = Vec2::new(-d.y, d.x);
    let pts = arc_points(p, n * h, d * h, 1.0, tol, h);
    pts[1..pts.len() - 1].to_vec()
}

/// Points `c + u cos θ + v sin θ` for θ from 0 to `turns · π` (inclusive), spaced so the chord
/// error stays under `tol` for radius `r`.
fn arc_points(c: Point, u: Vec2, v: Vec2, turns: f64, tol: f64, r: f64) -> Vec<Point> {
    let step = if r > tol {
        2.0 * (1.0 - tol / r).acos()
    } else {
        std::f64::consts::FRAC_PI_2
    };
    let k = ((turns * std::f64::consts::PI / step.max(1e-3)).ceil() as usize).clamp(2, 64);
    (0..=k)
        .map(|j| {
            let th = turns * std::f64::consts::PI * j as f64 / k as f64;
            c + u * th.cos() + v * th.sin()
        })
        .collect()
}

/// Appends `pts` as one closed subpath.
fn push_ring(out: &mut Vec<PathEl>, pts: &[Point]) {
    let Some(&first) = pts.first() else { return };
    out.reserve(pts.len() + 1);
    out.push(PathEl::MoveTo(first));
    out.extend(pts[1..].iter().map(|&p| PathEl::LineTo(p)));
    out.push(PathEl::ClosePath);
}

// ---------------------------------------------------------------------------------------------
// Perturbation.
// ---------------------------------------------------------------------------------------------

/// `path` displaced by smooth random noise: each subpath is shifted by a random vector of
/// length ≤ `amplitude/2`, and every point is pushed along the normal by a smooth function of
/// arc-length fraction, interpolating `knots` random values in `[−amplitude, amplitude]`
/// (periodic for closed subpaths). The noise depends only on `rng`'s state and on `t`, not on
/// the path's point count, so the same `rng` on a slightly moved path gives the same wobble
/// (no flicker between animation frames). Output is a polyline path within `tolerance`.
pub fn jitter(
    path: &BezPath,
    amplitude: f64,
    knots: usize,
    rng: &mut Rng,
    tolerance: f64,
) -> BezPath {
    let polys = flatten_for_jitter(path, tolerance, default_max_segment(tolerance));
    let mut out = Vec::new();
    for poly in jitter_polylines(&polys, amplitude, knots, rng) {
        poly.push_to(&mut out);
    }
    BezPath::from_vec(out)
}

/// `path` flattened within `tolerance` and subdivided so that no segment is longer than
/// `max_segment` (the noise is sampled at the vertices; [`jitter`] uses
/// [`default_max_segment`]): flatten once, then [`jitter_polylines`] as often as needed.
pub fn flatten_for_jitter(path: &BezPath, tolerance: f64, max_segment: f64) -> Vec<Polyline> {
    flatten(path, sane_tolerance(tolerance))
        .into_iter()
        .map(|poly| poly.subdivided(max_segment))
        .collect()
}

/// [`jitter`] of polylines from [`flatten_for_jitter`]: `jitter(path, a, k, rng, tol)` is
/// the path of `jitter_polylines(&flatten_for_jitter(path, tol, default_max_segment(tol)),
/// a, k, rng)`, point for point.
pub fn jitter_polylines(
    polys: &[Polyline],
    amplitude: f64,
    knots: usize,
    rng: &mut Rng,
) -> Vec<Polyline> {
    let amp = if amplitude.is_finite() {
        amplitude.clamp(0.0, 1e6)
    } else {
        0.0
    };
    let knots = knots.clamp(2, 64);
    let mut out = Vec::with_capacity(polys.len());
    for poly in polys {
        let shift = Vec2::new(rng.signed(), rng.signed()) * (amp * 0.5 / std::f64::consts::SQRT_2);
        let values: Vec<f64> = (0..knots).map(|_| rng.signed() * amp).collect();
        let cum = poly.cumulative_lengths();
        let total = cum.last().copied().unwrap_or(0.0).max(1e-12);
        let tangents = poly.tangents();
        let moved = poly
            .points
            .iter()
            .zip(&tangents)
            .enumerate()
            .map(|(i, (&p, &d))| {
                let off = smooth_noise(&values, cum[i] / total, poly.closed);
                p + shift + Vec2::new(-d.y, d.x) * off
            });
        out.push(Polyline::new(moved, poly.closed));
    }
    out
}

/// The polylines as one path ([`Polyline::to_path`] of each, concatenated).
pub fn polylines_to_path(polys: &[Polyline]) -> BezPath {
    let mut out = Vec::with_capacity(polys.iter().map(|p| p.points.len() + 1).sum());
    for poly in polys {
        poly.push_to(&mut out);
    }
    BezPath::from_vec(out)
}

/// Cosine interpolation of `values` at `t ∈ [0, 1]` (knots evenly spaced; periodic if `closed`).
fn smooth_noise(values: &[f64], t: f64, closed: bool) -> f64 {
    let n = values.len();
    if n == 0 {
        return 0.0;
    }
    let spans = if closed { n } else { n - 1 }.max(1);
    let x = t.clamp(0.0, 1.0) * spans as f64;
    let i = (x.floor() as usize).min(spans - 1);
    let u = x - i as f64;
    let a = values[i % n];
    let b = values[(i + 1) % n];
    let s = (1.0 - (u * std::f64::consts::PI).cos()) * 0.5;
    a + (b - a) * s
}

// ---------------------------------------------------------------------------------------------
// Hatching.
// ---------------------------------------------------------------------------------------------

/// Most hatch rows [`hatch`] produces per region; finer spacings are coarsened to fit.
pub const MAX_HATCH_ROWS: usize = 2048;

/// Parallel hatch lines at `angle` (radians, direction of the lines, x right, y down) spaced
/// `spacing` apart, clipped to the interior of `region` under the even-odd rule.
///
/// Every subpath of `region` is treated as closed (flattened within 0.1 units). Rows lie at
/// `spacing · (k + ½)` from the region's extreme in the perpendicular direction. Each returned
/// line runs between two consecutive boundary crossings of its row, so it lies inside the region.
/// Returns nothing for a non-positive/non-finite `spacing` or `angle`, or a region with no area.
pub fn hatch(region: &BezPath, angle: f64, spacing: f64) -> Vec<Line> {
    if !(spacing.is_finite() && spacing > 0.0 && angle.is_finite()) {
        return Vec::new();
    }
    let (dir, nrm) = (
        Vec2::new(angle.cos(), angle.sin()),
        Vec2::new(-angle.sin(), angle.cos()),
    );
    // Edges in (u, v) = (along lines, across lines) coordinates.
    let mut edges: Vec<(f64, f64, f64, f64)> = Vec::new();
    for poly in flatten(region, 0.1) {
        let uv: Vec<(f64, f64)> = poly
            .points
            .iter()
            .map(|p| (p.to_vec2().dot(dir), p.to_vec2().dot(nrm)))
            .collect();
        for i in 0..uv.len() {
            let (a, b) = (uv[i], uv[(i + 1) % uv.len()]);
            edges.push((a.0, a.1, b.0, b.1));
        }
    }
    let vmin = edges.iter().map(|e| e.1).fold(f64::INFINITY, f64::min);
    let vmax = edges.iter().map(|e| e.1).fold(f64::NEG_INFINITY, f64::max);
    if vmax.is_nan() || vmin.is_nan() || vmax <= vmin {
        return Vec::new();
    }
    let spacing = spacing.max((vmax - vmin) / MAX_HATCH_ROWS as f64);
    // A sweep over the rows (ascending v): edges sorted by their lower end enter the active
    // list when the row reaches them and leave it once the row is past their upper end, so
    // each row tests only the edges spanning it (the crossings are the same as testing all).
    edges.sort_by(|a, b| a.1.min(a.3).total_cmp(&b.1.min(b.3)));
    let mut next = 0;
    let mut active: Vec<(f64, f64, f64, f64)> = Vec::new();
    let mut lines = Vec::new();
    let mut xs: Vec<f64> = Vec::new();
    let mut v = vmin + spacing * 0.5;
    while v < vmax {
        while next < edges.len() && edges[next].1.min(edges[next].3) <= v {
            active.push(edges[next]);
            next += 1;
        }
        active.retain(|e| e.1.max(e.3) > v);
        xs.clear();
        for &(u0, v0, u1, v1) in &active {
            // Half-open rule: a vertex exactly on the row is counted once.
            if (v0 <= v) != (v1 <= v) {
                xs.push(u0 + (v - v0) / (v1 - v0) * (u1 - u0));
            }
        }
        xs.sort_by(f64::total_cmp);
        for pair in xs.chunks_exact(2) {
            if pair[1] - pair[0] > 1e-9 {
                let at = |u: f64| (dir * u + nrm * v).to_point();
                lines.push(Line::new(at(pair[0]), at(pair[1])));
            }
        }
        v += spacing;
    }
    lines
}

// ---------------------------------------------------------------------------------------------
// Smooth curves.
// ---------------------------------------------------------------------------------------------

/// A smooth cubic path through `points` (centripetal-free uniform Catmull–Rom, tension ½):
/// the segment from `p_i` to `p_{i+1}` has controls `p_i + (p_{i+1} − p_{i−1})/6` and
/// `p_{i+1} − (p_{i+2} − p_i)/6`. Ends repeat the end point (open) or wrap (closed, `Z`).
/// Fewer than two usable points give a path with a lone `M` (or an empty path).
pub fn catmull_rom(points: &[Point], closed: bool) -> BezPath {
    let pl = Polyline::new(points.iter().copied(), closed);
    let p = &pl.points;
    let n = p.len();
    let mut path = BezPath::new();
    let Some(&first) = p.first() else { return path };
    path.move_to(first);
    let get = |i: isize| -> Point {
        if closed {
            p[i.rem_euclid(n as isize) as usize]
        } else {
            p[i.clamp(0, n as isize - 1) as usize]
        }
    };
    let segs = if closed && n > 2 {
        n
    } else {
        n.saturating_sub(1)
    };
    for i in 0..segs as isize {
        let (p0, p1, p2, p3) = (get(i - 1), get(i), get(i + 1), get(i + 2));
        path.curve_to(p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0, p2);
    }
    if closed && n > 2 {
        path.close_path();
    }
    path
}

// ---------------------------------------------------------------------------------------------
// Fixtures.
// ---------------------------------------------------------------------------------------------

/// A synthetic, face-like set of [`Stroke`](crate::style::Stroke)s for style tests, demos and
/// benchmarks. Generic: it uses only the style contract (parts, roles, fill classes), no style.
#[allow(clippy::too_many_arguments)]
pub mod fixtures {
    use kurbo::{BezPath, Point, Shape as _};

    use super::catmull_rom;
    use crate::style::{FillClass, Part, Role, Stroke};

    /// Outer-eye-corner distance of [`face`] on a 512-unit canvas (scale it with the canvas).
    pub const FACE_SCALE_512: f64 = 160.0;

    /// Builder state: every stroke is designed on a 512 × 512 canvas and scaled by `k`.
    struct Face {
        k: f64,
        strokes: Vec<Stroke>,
    }

    impl Face {
        fn pts(&self, xy: &[(f64, f64)]) -> Vec<Point> {
            xy.iter()
                .map(|&(x, y)| Point::new(x * self.k, y * self.k))
                .collect()
        }
        #[allow(clippy::too_many_arguments)]
        fn add(
            &mut self,
            id: &str,
            part: Part,
            role: Role,
            order: i32,
            path: BezPath,
            width: f64,
            taper: f64,
            fill: Option<FillClass>,
        ) {
            let closed = path.elements().last() == Some(&kurbo::PathEl::ClosePath);
            self.strokes.push(Stroke {
                id: id.to_string(),
                path,
                part,
                role,
                order,
                width: width * self.k,
                taper,
                closed,
                fill,
                passes: Vec::new(),
                clip: None,
            });
        }
        fn curve(&self, xy: &[(f64, f64)], closed: bool) -> BezPath {
            catmull_rom(&self.pts(xy), closed)
        }
        fn region(
            &mut self,
            id: &str,
            part: Part,
            role: Role,
            order: i32,
            xy: &[(f64, f64)],
            fill: FillClass,
        ) {
            let p = self.curve(xy, true);
            self.add(id, part, role, order, p, 2.0, 0.0, Some(fill));
        }
        fn line(
            &mut self,
            id: &str,
            part: Part,
            role: Role,
            order: i32,
            xy: &[(f64, f64)],
            width: f64,
            taper: f64,
        ) {
            let p = self.curve(xy, false);
            self.add(id, part, role, order, p, width, taper, None);
        }
        fn ellipse(
            &mut self,
            id: &str,
            part: Part,
            role: Role,
            order: i32,
            c: (f64, f64),
            r: (f64, f64),
            fill: FillClass,
        ) {
            let e = kurbo::Ellipse::new(
                (c.0 * self.k, c.1 * self.k),
                (r.0 * self.k, r.1 * self.k),
                0.0,
            );
            let mut p = e.to_path(0.01);
            if p.elements().last() != Some(&kurbo::PathEl::ClosePath) {
                p.close_path();
            }
            self.add(id, part, role, order, p, 1.5, 0.0, Some(fill));
        }
    }

    /// Mirrors a list of `(dx, dy)` offsets about an eye or brow: `x = cx + s·dx`, where `dx > 0`
    /// points towards the face's centre line.
    fn side(c: (f64, f64), s: f64, d: &[(f64, f64)]) -> Vec<(f64, f64)> {
        d.iter().map(|&(dx, dy)| (c.0 + s * dx, c.1 + dy)).collect()
    }

    /// A front-facing synthetic head on a `size × size` canvas: hair (back mass, fringe, strands,
    /// shadow), face skin and jaw line, eyes (sclera, iris, pupil, glint, lids, crease), brows,
    /// nose, lips, blush, shading (cheek, nose, under-lip, neck, forehead), neck and shoulders.
    /// Every [`Role`] and every [`FillClass`] occurs at least once. Its face scale is
    /// `FACE_SCALE_512 · size / 512`.
    pub fn face(size: f64) -> Vec<Stroke> {
        let k = if size.is_finite() && size > 0.0 {
            size / 512.0
        } else {
            1.0
        };
        let mut f = Face {
            k,
            strokes: Vec::new(),
        };
        body(&mut f);
        head(&mut f);
        for (s, cx, eye, brow) in [
            (1.0, 205.0, Part::EyeR, Part::BrowR),
            (-1.0, 307.0, Part::EyeL, Part::BrowL),
        ] {
            eye_strokes(&mut f, s, (cx, 255.0), eye);
            brow_strokes(&mut f, s, (cx, 255.0), brow);
        }
        nose(&mut f);
        mouth(&mut f);
        hair_front(&mut f);
        f.strokes
    }

    fn body(f: &mut Face) {
        use FillClass as C;
        use Part::*;
        use Role::*;
        let hair_back = [
            (256.0, 64.0),
            (176.0, 76.0),
            (118.0, 126.0),
            (96.0, 210.0),
            (92.0, 300.0),
            (104.0, 362.0),
            (150.0, 380.0),
            (362.0, 380.0),
            (408.0, 362.0),
            (420.0, 300.0),
            (416.0, 210.0),
            (394.0, 126.0),
            (336.0, 76.0),
        ];
        f.region("hair_back", Hair, Fill, -10, &hair_back, C::Hair);
        f.region(
            "hair_back_shadow",
            Hair,
            Shading,
            -9,
            &[
                (150.0, 250.0),
                (128.0, 300.0),
                (132.0, 370.0),
                (170.0, 376.0),
                (160.0, 320.0),
            ],
            C::HairShadow,
        );
        f.region(
            "hair_back_shadow_r",
            Hair,
            Shading,
            -9,
            &[
                (362.0, 250.0),
                (384.0, 300.0),
                (380.0, 370.0),
                (342.0, 376.0),
                (352.0, 320.0),
            ],
            C::HairShadow,
        );
        f.region(
            "neck",
            Neck,
            Fill,
            -5,
            &[
                (204.0, 360.0),
                (202.0, 430.0),
                (192.0, 474.0),
                (320.0, 474.0),
                (310.0, 430.0),
                (308.0, 360.0),
            ],
            C::Skin,
        );
        f.region(
            "neck_shadow",
            Neck,
            Shading,
            -4,
            &[
                (204.0, 380.0),
                (256.0, 424.0),
                (308.0, 380.0),
                (310.0, 428.0),
                (256.0, 446.0),
                (203.0, 428.0),
            ],
            C::SkinShadow,
        );
        f.line(
            "neck_l",
            Neck,
            Outline,
            -3,
            &[(206.0, 392.0), (203.0, 440.0), (192.0, 472.0)],
            2.6,
            0.8,
        );
        f.line(
            "neck_r",
            Neck,
            Outline,
            -3,
            &[(306.0, 392.0), (309.0, 440.0), (320.0, 472.0)],
            2.6,
            0.8,
        );
        let cloth = [
            (40.0, 530.0),
            (70.0, 478.0),
            (190.0, 458.0),
            (256.0, 482.0),
            (322.0, 458.0),
            (442.0, 478.0),
            (472.0, 530.0),
        ];
        f.region("shirt", Neck, Fill, -2, &cloth, C::Cloth);
        f.line("shirt_line", Neck, Outline, -1, &cloth[1..6], 2.8, 0.5);
        f.line(
            "collar",
            Neck,
            Detail,
            -1,
            &[(214.0, 462.0), (256.0, 496.0), (298.0, 462.0)],
            1.8,
            0.6,
        );
    }

    fn head(f: &mut Face) {
        use FillClass as C;
        use Part::*;
        use Role::*;
        let skin = [
            (140.0, 200.0),
            (136.0, 262.0),
            (150.0, 322.0),
            (180.0, 370.0),
            (220.0, 398.0),
            (256.0, 406.0),
            (292.0, 398.0),
            (332.0, 370.0),
            (362.0, 322.0),
            (376.0, 262.0),
            (372.0, 200.0),
            (352.0, 138.0),
            (300.0, 104.0),
            (256.0, 98.0),
            (212.0, 104.0),
            (160.0, 138.0),
        ];
        f.region("face_skin", Contour, Fill, 0, &skin, C::Skin);
        f.line("jaw", Contour, Outline, 12, &skin[..11], 3.2, 0.6);
        f.region(
            "cheek_shadow",
            Contour,
            Shading,
            2,
            &[
                (352.0, 226.0),
                (370.0, 270.0),
                (358.0, 330.0),
                (330.0, 370.0),
                (340.0, 320.0),
                (350.0, 272.0),
            ],
            C::SkinShadow,
        );
        f.region(
            "forehead_shadow",
            Contour,
            Shading,
            2,
            &[
                (146.0, 212.0),
                (188.0, 182.0),
                (228.0, 174.0),
                (264.0, 162.0),
                (300.0, 152.0),
                (346.0, 166.0),
                (372.0, 214.0),
                (350.0, 186.0),
                (300.0, 166.0),
                (264.0, 176.0),
                (228.0, 188.0),
                (190.0, 196.0),
            ],
            C::SkinShadow,
        );
        f.ellipse(
            "blush_r",
            Contour,
            Fill,
            3,
            (178.0, 316.0),
            (22.0, 10.0),
            C::Blush,
        );
        f.ellipse(
            "blush_l",
            Contour,
            Fill,
            3,
            (334.0, 316.0),
            (22.0, 10.0),
            C::Blush,
        );
    }

    fn eye_strokes(f: &mut Face, s: f64, c: (f64, f64), part: Part) {
        use FillClass as C;
        use Role::*;
        let n = if s > 0.0 { "r" } else { "l" };
        let upper = side(
            c,
            s,
            &[
                (28.0, 2.0),
                (15.0, -11.0),
                (-2.0, -14.0),
                (-18.0, -10.0),
                (-29.0, -2.0),
            ],
        );
        let lower = side(
            c,
            s,
            &[
                (-29.0, -2.0),
                (-16.0, 6.0),
                (2.0, 10.0),
                (18.0, 8.0),
                (28.0, 2.0),
            ],
        );
        let mut almond = upper.clone();
        almond.extend_from_slice(&lower[1..4]);
        f.region(&format!("sclera_{n}"), part, Fill, 20, &almond, C::Sclera);
        let ic = (c.0 + s * 1.0, c.1 - 1.0);
        f.ellipse(
            &format!("iris_{n}"),
            part,
            Fill,
            21,
            ic,
            (11.0, 11.0),
            C::Iris,
        );
        f.ellipse(
            &format!("pupil_{n}"),
            part,
            Fill,
            22,
            ic,
            (5.0, 5.0),
            C::Pupil,
        );
        f.ellipse(
            &format!("glint_{n}"),
            part,
            Highlight,
            23,
            (ic.0 - 4.0, ic.1 - 4.5),
            (2.6, 2.6),
            C::Highlight,
        );
        let mut lid = upper;
        lid.push((c.0 - s * 33.0, c.1 - 6.0));
        f.line(&format!("lid_upper_{n}"), part, Outline, 24, &lid, 3.6, 0.7);
        f.line(
            &format!("lid_lower_{n}"),
            part,
            Detail,
            24,
            &lower[..4],
            1.4,
            0.9,
        );
        f.line(
            &format!("crease_{n}"),
            part,
            Detail,
            24,
            &side(c, s, &[(20.0, -17.0), (0.0, -23.0), (-21.0, -17.0)]),
            1.3,
            0.9,
        );
    }

    fn brow_strokes(f: &mut Face, s: f64, c: (f64, f64), part: Part) {
        let n = if s > 0.0 { "r" } else { "l" };
        let shape = side(
            c,
            s,
            &[
                (32.0, -35.0),
                (8.0, -46.0),
                (-18.0, -48.0),
                (-40.0, -39.0),
                (-18.0, -42.0),
                (8.0, -39.0),
                (30.0, -29.0),
            ],
        );
        f.region(
            &format!("brow_{n}"),
            part,
            Role::Fill,
            20,
            &shape,
            FillClass::Brow,
        );
    }

    fn nose(f: &mut Face) {
        use Part::Nose;
        use Role::*;
        f.region(
            "nose_shadow",
            Nose,
            Shading,
            4,
            &[
                (262.0, 268.0),
                (271.0, 300.0),
                (278.0, 326.0),
                (266.0, 332.0),
                (263.0, 300.0),
            ],
            FillClass::SkinShadow,
        );
        f.line(
            "nose_bridge",
            Nose,
            Detail,
            14,
            &[(244.0, 266.0), (241.0, 300.0), (236.0, 326.0)],
            1.3,
            1.0,
        );
        f.line(
            "nose_tip",
            Nose,
            Outline,
            14,
            &[
                (228.0, 328.0),
                (236.0, 340.0),
                (256.0, 345.0),
                (276.0, 340.0),
                (284.0, 328.0),
            ],
            2.4,
            0.9,
        );
        f.line(
            "nostril_r",
            Nose,
            Detail,
            14,
            &[(239.0, 338.0), (245.0, 332.0), (251.0, 338.0)],
            1.6,
            0.8,
        );
        f.line(
            "nostril_l",
            Nose,
            Detail,
            14,
            &[(273.0, 338.0), (267.0, 332.0), (261.0, 338.0)],
            1.6,
            0.8,
        );
    }

    fn mouth(f: &mut Face) {
        use FillClass as C;
        use Part::Mouth;
        use Role::*;
        f.region(
            "mouth_inner",
            Mouth,
            Fill,
            18,
            &[
                (226.0, 372.0),
                (256.0, 368.0),
                (286.0, 372.0),
                (256.0, 380.0),
            ],
            C::MouthInterior,
        );
        f.region(
            "teeth",
            Mouth,
            Fill,
            19,
            &[
                (236.0, 371.0),
                (256.0, 369.0),
                (276.0, 371.0),
                (256.0, 374.0),
            ],
            C::Teeth,
        );
        f.region(
            "lip_upper",
            Mouth,
            Fill,
            20,
            &[
                (221.0, 372.0),
                (238.0, 361.0),
                (250.0, 363.0),
                (256.0, 366.0),
                (262.0, 363.0),
                (274.0, 361.0),
                (291.0, 372.0),
                (256.0, 370.0),
            ],
            C::Lips,
        );
        f.region(
            "lip_lower",
            Mouth,
            Fill,
            20,
            &[
                (221.0, 372.0),
                (256.0, 378.0),
                (291.0, 372.0),
                (278.0, 385.0),
                (256.0, 390.0),
                (234.0, 385.0),
            ],
            C::Lips,
        );
        f.region(
            "lip_shadow",
            Mouth,
            Shading,
            4,
            &[
                (236.0, 394.0),
                (256.0, 398.0),
                (276.0, 394.0),
                (256.0, 401.0),
            ],
            C::SkinShadow,
        );
        f.ellipse(
            "lip_shine",
            Mouth,
            Highlight,
            23,
            (262.0, 382.0),
            (5.0, 1.4),
            C::Highlight,
        );
        f.line(
            "mouth_line",
            Mouth,
            Outline,
            24,
            &[
                (218.0, 371.0),
                (238.0, 373.0),
                (256.0, 375.0),
                (274.0, 373.0),
                (294.0, 371.0),
            ],
            2.8,
            0.85,
        );
    }

    fn hair_front(f: &mut Face) {
        use FillClass as C;
        use Part::Hair;
        use Role::*;
        let fringe = [
            (130.0, 240.0),
            (118.0, 160.0),
            (160.0, 96.0),
            (256.0, 72.0),
            (352.0, 96.0),
            (394.0, 160.0),
            (384.0, 240.0),
            (370.0, 200.0),
            (348.0, 160.0),
            (300.0, 146.0),
            (262.0, 156.0),
            (226.0, 168.0),
            (186.0, 176.0),
            (150.0, 200.0),
        ];
        f.region("hair_fringe", Hair, Fill, 30, &fringe, C::Hair);
        f.region(
            "fringe_shadow",
            Hair,
            Shading,
            31,
            &[
                (160.0, 186.0),
                (220.0, 160.0),
                (292.0, 138.0),
                (350.0, 150.0),
                (300.0, 152.0),
                (226.0, 172.0),
            ],
            C::HairShadow,
        );
        let outer = [
            (104.0, 362.0),
            (92.0, 300.0),
            (96.0, 210.0),
            (118.0, 126.0),
            (176.0, 76.0),
            (256.0, 64.0),
            (336.0, 76.0),
            (394.0, 126.0),
            (416.0, 210.0),
            (420.0, 300.0),
            (408.0, 362.0),
        ];
        f.line("hair_outline", Hair, Outline, 32, &outer, 3.4, 0.5);
        f.line("fringe_edge", Hair, Outline, 32, &fringe[6..], 3.0, 0.7);
        f.line(
            "hair_end",
            Hair,
            Outline,
            32,
            &[(104.0, 362.0), (150.0, 380.0), (172.0, 372.0)],
            2.6,
            0.8,
        );
        f.line(
            "hair_end_r",
            Hair,
            Outline,
            32,
            &[(408.0, 362.0), (362.0, 380.0), (340.0, 372.0)],
            2.6,
            0.8,
        );
        let strands: [&[(f64, f64)]; 6] = [
            &[
                (252.0, 80.0),
                (214.0, 110.0),
                (180.0, 150.0),
                (160.0, 190.0),
            ],
            &[
                (262.0, 82.0),
                (290.0, 104.0),
                (326.0, 128.0),
                (356.0, 170.0),
            ],
            &[
                (240.0, 84.0),
                (196.0, 100.0),
                (150.0, 140.0),
                (132.0, 196.0),
            ],
            &[
                (272.0, 84.0),
                (330.0, 100.0),
                (372.0, 140.0),
                (380.0, 200.0),
            ],
            &[(120.0, 250.0), (112.0, 300.0), (124.0, 350.0)],
            &[(392.0, 250.0), (400.0, 300.0), (388.0, 350.0)],
        ];
        for (i, s) in strands.iter().enumerate() {
            f.line(&format!("strand_{i}"), Hair, Detail, 33, s, 1.6, 1.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{Circle, Shape as _};

    fn wave() -> BezPath {
        let mut p = BezPath::new();
        p.move_to((10.0, 50.0));
        p.curve_to((60.0, 10.0), (120.0, 90.0), (190.0, 50.0));
        p
    }

    /// Nearest boundary crossings of the line `p ± s·n` with `outline` (polygon edges).
    fn half_widths(outline: &BezPath, p: Point, n: Vec2) -> (f64, f64) {
        let mut best = (f64::INFINITY, f64::INFINITY);
        for poly in flatten(outline, 0.01) {
            for i in 0..poly.segment_count() {
                let (a, b) = poly.segment(i);
                // Solve p + s n = a + u (b − a).
                let e = b - a;
                let det = n.x * (-e.y) - n.y * (-e.x);
                if det.abs() < 1e-12 {
                    continue;
                }
                let r = a - p;
                let s = (r.x * (-e.y) - r.y * (-e.x)) / det;
                let u = (n.x * r.y - n.y * r.x) / det;
                if (0.0..=1.0).contains(&u) {
                    if s >= 0.0 {
                        best.0 = best.0.min(s);
                    } else {
                        best.1 = best.1.min(-s);
                    }
                }
            }
        }
        best
    }

    #[test]
    fn outline_width_matches_requested_width() {
        let path = wave();
        let width = |t: f64| 2.0 + 10.0 * t;
        let outline = variable_width_outline(&path, width, 0.05);
        let center = &flatten(&path, 0.01)[0];
        let tangents = center.tangents();
        let cum = center.cumulative_lengths();
        let total = cum[cum.len() - 1];
        for i in (5..center.points.len() - 5).step_by(3) {
            let d = tangents[i];
            let n = Vec2::new(-d.y, d.x);
            let (a, b) = half_widths(&outline, center.points[i], n);
            let want = width(cum[i] / total);
            assert!(
                (a + b - want).abs() < 0.05 * want + 0.1,
                "at t={:.2}: {} vs {want}",
                cum[i] / total,
                a + b
            );
            assert!(
                (a - b).abs() < 0.1 * want + 0.1,
                "sides unbalanced: {a} vs {b}"
            );
        }
    }

    #[test]
    fn outline_has_round_caps_and_covers_the_path() {
        let path = wave();
        let outline = variable_width_outline(&path, |_| 8.0, 0.05);
        // The cap reaches 4 units beyond the end, along the end tangent (here pointing right-down).
        let end = Point::new(190.0, 50.0);
        let d = (end - Point::new(120.0, 90.0)).normalize();
        assert!(outline.contains(end + d * 3.5));
        assert!(!outline.contains(end + d * 4.5));
        for poly in flatten(&path, 0.1) {
            for p in poly.points {
                assert!(outline.winding(p) != 0, "centre point {p:?} outside");
            }
        }
    }

    #[test]
    fn closed_outline_is_a_ring() {
        let circle = Circle::new((50.0, 50.0), 30.0).to_path(0.01);
        let ring = variable_width_outline(&circle, |_| 6.0, 0.05);
        assert_eq!(
            ring.winding((50.0, 50.0).into()),
            0,
            "centre must be a hole"
        );
        assert_ne!(ring.winding((80.0, 50.0).into()), 0);
        assert_eq!(ring.winding((84.0, 50.0).into()), 0);
        assert_ne!(ring.winding((50.0, 22.5).into()), 0);
    }

    #[test]
    fn degenerate_outlines() {
        assert!(variable_width_outline(&BezPath::new(), |_| 3.0, 0.1)
            .elements()
            .is_empty());
        let mut dot = BezPath::new();
        dot.move_to((5.0, 5.0));
        let disc = variable_width_outline(&dot, |_| 4.0, 0.1);
        assert!(disc.contains((6.5, 5.0).into()) && !disc.contains((7.5, 5.0).into()));
        let mut nan = BezPath::new();
        nan.move_to((f64::NAN, 1.0));
        nan.line_to((3.0, f64::INFINITY));
        let _ = variable_width_outline(&nan, |_| 4.0, f64::NAN);
        let weird = variable_width_outline(&wave(), |_| f64::NAN, -1.0);
        assert!(weird.area().abs() < 1e-6);
    }

    #[test]
    fn taper_profile_shape() {
        let w = taper_profile(1.0, 10.0);
        assert!(w(0.0).abs() < 1e-12 && w(1.0).abs() < 1e-12);
        assert!((w(0.5) - 10.0).abs() < 1e-12 && (w(0.3) - 10.0).abs() < 1e-9);
        assert!((w(0.15) - 10.0 * (std::f64::consts::FRAC_PI_4).sin()).abs() < 1e-9);
        let c = taper_profile(0.0, 4.0);
        assert!([0.0, 0.1, 0.77, 1.0]
            .iter()
            .all(|&t| (c(t) - 4.0).abs() < 1e-12));
        let h = taper_profile(0.5, 4.0);
        assert!((h(0.0) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn rng_is_deterministic_and_spread() {
        let a: Vec<u64> = (0..5)
            .scan(Rng::from_seed(42), |r, _| Some(r.next_u64()))
            .collect();
        let b: Vec<u64> = (0..5)
            .scan(Rng::from_seed(42), |r, _| Some(r.next_u64()))
            .collect();
        assert_eq!(a, b);
        assert_ne!(Rng::hash(1, "eye"), Rng::hash(2, "eye"));
        assert_ne!(Rng::hash(1, "eye"), Rng::hash(1, "eyf"));
        let mut r = Rng::from_seed(7);
        let xs: Vec<f64> = (0..10_000).map(|_| r.next_f64()).collect();
        assert!(xs.iter().all(|&x| (0.0..1.0).contains(&x)));
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        assert!((mean - 0.5).abs() < 0.02, "{mean}");
        // SplitMix64 reference value for seed 0 (first output).
        assert_eq!(Rng::from_seed(0).next_u64(), 0xe220_a839_7b1d_cdaf);
    }

    #[test]
    fn jitter_same_seed_same_output_and_bounded() {
        let p = wave();
        let a = jitter(&p, 2.0, 6, &mut Rng::from_seed(9), 0.1);
        let b = jitter(&p, 2.0, 6, &mut Rng::from_seed(9), 0.1);
        let c = jitter(&p, 2.0, 6, &mut Rng::from_seed(10), 0.1);
        assert_eq!(a, b);
        assert_ne!(a, c);
        // Displacement ≤ amplitude (normal) + amplitude/2 (shift).
        let orig = flatten(&p, 0.01).remove(0).subdivided(0.05);
        for q in flatten(&a, 0.1).remove(0).points {
            let d = orig
                .points
                .iter()
                .map(|o| o.distance(q))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= 3.0 + 0.2, "{d}");
        }
        assert_eq!(
            jitter(&p, 0.0, 6, &mut Rng::from_seed(1), 0.1)
                .elements()
                .len(),
            a.elements().len()
        );
    }

    #[test]
    fn hatch_lines_lie_inside_even_odd_region() {
        let mut region = Circle::new((50.0, 50.0), 40.0).to_path(0.01);
        region.extend(Circle::new((50.0, 50.0), 15.0).to_path(0.01));
        for angle in [0.0, 0.4, std::f64::consts::FRAC_PI_2, 2.5] {
            let lines = hatch(&region, angle, 3.0);
            assert!(lines.len() > 20, "{}", lines.len());
            for l in &lines {
                for t in [0.02, 0.25, 0.5, 0.75, 0.98] {
                    let p = l.p0.lerp(l.p1, t);
                    let r = p.distance((50.0, 50.0).into());
                    assert!(
                        (14.9..=40.1).contains(&r),
                        "point {p:?} at r={r} outside the ring"
                    );
                }
                let dir = (l.p1 - l.p0).normalize();
                assert!((dir.cross(Vec2::new(angle.cos(), angle.sin()))).abs() < 1e-9);
                // Endpoints lie on the boundary.
                for e in [l.p0, l.p1] {
                    let r = e.distance((50.0, 50.0).into());
                    assert!((r - 40.0).abs() < 0.1 || (r - 15.0).abs() < 0.1, "{r}");
                }
            }
            // Total hatch length ≈ area / spacing.
            let len: f64 = lines.iter().map(|l| l.length()).sum();
            let area = std::f64::consts::PI * (40.0f64.powi(2) - 15.0f64.powi(2));
            assert!(
                (len - area / 3.0).abs() < 0.05 * area / 3.0,
                "{len} vs {}",
                area / 3.0
            );
        }
        assert!(hatch(&region, 0.0, 0.0).is_empty());
        assert!(hatch(&region, f64::NAN, 2.0).is_empty());
        assert!(hatch(&BezPath::new(), 0.0, 2.0).is_empty());
        assert!(hatch(&region, 0.0, 1e-9).len() <= 2 * MAX_HATCH_ROWS);
    }

    #[test]
    fn polyline_resampling_is_uniform() {
        let pl = Polyline::new(
            [
                Point::new(0.0, 0.0),
                Point::new(10.0, 0.0),
                Point::new(10.0, 10.0),
            ],
            false,
        );
        assert_eq!(pl.length(), 20.0);
        let r = pl.resampled(5);
        let want = [
            (0.0, 0.0),
            (5.0, 0.0),
            (10.0, 0.0),
            (10.0, 5.0),
            (10.0, 10.0),
        ];
        for (p, w) in r.points.iter().zip(want) {
            assert!(p.distance(w.into()) < 1e-9, "{p:?}");
        }
        let sq = Polyline::new(
            [
                Point::new(0.0, 0.0),
                Point::new(4.0, 0.0),
                Point::new(4.0, 4.0),
                Point::new(0.0, 4.0),
                Point::new(0.0, 0.0),
            ],
            true,
        );
        assert_eq!(sq.points.len(), 4);
        assert_eq!(sq.length(), 16.0);
        assert!(sq.subdivided(1.0).points.len() == 16);
        assert_eq!(sq.point_at(0.5), Some(Point::new(4.0, 4.0)));
    }

    #[test]
    fn catmull_rom_interpolates() {
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 5.0),
            Point::new(20.0, 0.0),
            Point::new(30.0, 8.0),
        ];
        let p = catmull_rom(&pts, false);
        let ends: Vec<Point> = p.elements().iter().filter_map(|e| e.end_point()).collect();
        assert_eq!(ends, pts.to_vec());
        let c = catmull_rom(&pts, true);
        assert_eq!(c.elements().last(), Some(&PathEl::ClosePath));
        assert!(catmull_rom(&[], false).elements().is_empty());
    }

    #[test]
    fn fixture_face_covers_every_role_and_fill() {
        use crate::style::{FillClass::*, Role};
        let face = fixtures::face(512.0);
        for r in [
            Role::Outline,
            Role::Fill,
            Role::Shading,
            Role::Highlight,
            Role::Detail,
        ] {
            assert!(face.iter().any(|s| s.role == r), "{r:?}");
        }
        for c in [
            Skin,
            SkinShadow,
            Hair,
            HairShadow,
            Lips,
            MouthInterior,
            Teeth,
            Sclera,
            Iris,
            Pupil,
            Highlight,
            Brow,
            Cloth,
            Blush,
        ] {
            assert!(face.iter().any(|s| s.fill == Some(c)), "{c:?}");
        }
        let mut ids: Vec<&str> = face.iter().map(|s| s.id.as_str()).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), face.len(), "ids must be unique");
        for s in &face {
            assert_eq!(s.closed, s.fill.is_some(), "{}", s.id);
        }
    }
}
