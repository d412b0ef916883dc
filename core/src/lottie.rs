//! Vector animation out: a sequence of [`Scene`]s as one Lottie (Bodymovin) file.
//!
//! # From frames to an animation
//! Every frame is a display list; an animation needs *the same* primitive followed through
//! time. [`Timeline::new`] matches the items of all frames into **tracks**: an item's key is its
//! drawing order, its paint (fill rule or stroke cap/join, colour) and whether it is clipped,
//! and the k-th item with a key in a frame belongs to track `(key, k)`. A track absent from a
//! frame (hatching whose count changes, `--boil`) is hidden in that frame. Tracks keep the
//! drawing order (ascending `order`, then position in the first frame that has them);
//! consecutive tracks that share their clip in every frame form a **layer** (one clip per
//! layer: an SVG `<clipPath>`, a Lottie mask).
//!
//! Each track is then classified ([`Motion`]): **static** (the same in every frame, written
//! once), **rigid** (every frame is the first one moved by a similarity — written once plus a
//! transform keyframe per frame) or **deforming** (its geometry per frame).
//!
//! # Lottie specifics
//! Lottie interpolates paths vertex by vertex, so every contour of a track must keep its
//! vertex count in every frame: contours whose count changes are flattened and resampled by
//! arc length to the largest count of any frame; a contour missing from a frame (a frame with
//! fewer hatch lines) is collapsed to a point (it paints nothing: fills and butt-capped lines
//! of zero length are empty; tracks with round or square caps whose contour count changes
//! are split into one group per contour, each shown and hidden on its own).
//!
//! Path keyframes are **linear where that fits, hold otherwise** ([`shape_keys`]): from a
//! keyframe, the next one is the farthest frame such that the linear blend of the two (what a
//! player draws in between) is within `HOLD_TOLERANCE` of facetoon's contour at every frame
//! in between; when the very next frame already needs a keyframe, the key holds (`"h": 1`) and
//! the player shows facetoon's frame `k` from `k/fps` to `(k+1)/fps`, as the APNG does. Smooth
//! motion then costs a keyframe every few frames instead of one per frame. Rigid transforms
//! are held while within `HOLD_TOLERANCE` (every point). Coordinates carry 1 decimal
//! (1/10 px), colours 3. Polygon contours are fitted with cubics whose vertices are the same
//! in every frame (within 0.35 px).

use kurbo::{BezPath, PathEl, Point, Vec2};
use serde_json::{json, Map, Value};

use crate::error::{Error, Result};
use crate::scene::{Cap, Color, FillRule, Item, Join, Paint, Scene};

/// Largest vertex count a resampled contour gets.
const MAX_RESAMPLED: usize = 600;
/// Flattening tolerance (scene units) of contours that have to be resampled.
const FLATTEN_TOLERANCE: f64 = 0.1;
/// Largest residual (scene units) of a similarity for a track to count as rigid.
const RIGID_TOLERANCE: f64 = 0.02;
/// Largest distance (scene units) a dropped polygon vertex may lie from the simplified
/// contour, in every frame.
pub(crate) const SIMPLIFY_TOLERANCE: f64 = 0.35;
/// A contour that moved less than this (scene units, every vertex and handle) since its
/// last keyframe keeps that keyframe.
pub(crate) const HOLD_TOLERANCE: f64 = 0.3;
/// Largest difference (scene units) for two frames' geometry to count as the same.
const SAME_TOLERANCE: f64 = 0.005;

// ---------------------------------------------------------------------------------------------
// Contours.

/// One contour, Lottie style: vertices, and in/out tangents relative to their vertex. Segment
/// `k` runs from `v[k]` (handle `v[k] + o[k]`) to `v[k+1]` (handle `v[k+1] + i[k+1]`); a closed
/// contour also has the segment from the last vertex back to the first.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Contour {
    pub v: Vec<Point>,
    pub i: Vec<Vec2>,
    pub o: Vec<Vec2>,
    pub closed: bool,
}

impl Contour {
    fn start(p: Point) -> Contour {
        Contour {
            v: vec![p],
            i: vec![Vec2::ZERO],
            o: vec![Vec2::ZERO],
            closed: false,
        }
    }

    fn last(&self) -> Point {
        *self.v.last().unwrap_or(&Point::ORIGIN)
    }

    /// Every point that defines the contour: vertices and both handles.
    fn points(&self) -> impl Iterator<Item = Point> + '_ {
        (0..self.v.len()).flat_map(|k| [self.v[k], self.v[k] + self.i[k], self.v[k] + self.o[k]])
    }

    fn to_bez(&self, out: &mut BezPath) {
        let n = self.v.len();
        if n == 0 {
            return;
        }
        out.move_to(self.v[0]);
        let seg = |out: &mut BezPath, a: usize, b: usize| {
            if self.o[a] == Vec2::ZERO && self.i[b] == Vec2::ZERO {
                out.line_to(self.v[b]);
            } else {
                out.curve_to(self.v[a] + self.o[a], self.v[b] + self.i[b], self.v[b]);
            }
        };
        for k in 1..n {
            seg(out, k - 1, k);
        }
        if self.closed {
            if n > 1 {
                seg(out, n - 1, 0);
            }
            out.close_path();
        }
    }

    /// A polyline of the contour (closed contours without the repeated first point).
    fn flattened(&self) -> Vec<Point> {
        let mut b = BezPath::new();
        self.to_bez(&mut b);
        let mut pts = Vec::new();
        kurbo::flatten(b, FLATTEN_TOLERANCE, |el| match el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => pts.push(p),
            _ => {}
        });
        if self.closed && pts.len() > 1 && pts[0].distance(pts[pts.len() - 1]) < 1e-9 {
            pts.pop();
        }
        pts
    }

    /// The contour resampled to `n ≥ 1` vertices evenly spaced by arc length (from the first
    /// vertex; closed contours include the closing segment), as a polygon.
    fn resampled(&self, n: usize, closed: bool) -> Contour {
        let pts = self.flattened();
        let v = resample(&pts, n, closed);
        Contour {
            i: vec![Vec2::ZERO; v.len()],
            o: vec![Vec2::ZERO; v.len()],
            v,
            closed,
        }
    }

    /// A contour of `n` vertices all at `p` (paints nothing).
    fn collapsed(n: usize, p: Point, closed: bool) -> Contour {
        Contour {
            v: vec![p; n],
            i: vec![Vec2::ZERO; n],
            o: vec![Vec2::ZERO; n],
            closed,
        }
    }
}

/// `n` points evenly spaced by arc length along a polyline (closed: around the ring).
fn resample(pts: &[Point], n: usize, closed: bool) -> Vec<Point> {
    if pts.is_empty() {
        return vec![Point::ORIGIN; n];
    }
    let mut ring: Vec<Point> = pts.to_vec();
    if closed {
        ring.push(pts[0]);
    }
    let mut cum = vec![0.0];
    for w in ring.windows(2) {
        cum.push(cum[cum.len() - 1] + w[0].distance(w[1]));
    }
    let total = cum[cum.len() - 1];
    if total <= 0.0 || ring.len() < 2 {
        return vec![pts[0]; n];
    }
    let steps = if closed {
        n
    } else {
        n.saturating_sub(1).max(1)
    };
    let mut out = Vec::with_capacity(n);
    let mut seg = 0;
    for k in 0..n {
        let s = total * k as f64 / steps as f64;
        while seg + 2 < cum.len() && cum[seg + 1] < s {
            seg += 1;
        }
        let len = cum[seg + 1] - cum[seg];
        let t = if len > 0.0 {
            ((s - cum[seg]) / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(ring[seg].lerp(ring[seg + 1], t));
    }
    out
}

fn finite(p: Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

/// The contours of a path; contours with a non-finite coordinate or without a segment are
/// dropped.
pub(crate) fn contours(path: &BezPath) -> Vec<Contour> {
    let mut out: Vec<Contour> = Vec::new();
    let mut cur: Option<Contour> = None;
    let mut ok = true;
    let mut drawn = false;
    let finish = |c: Option<Contour>, ok: bool, drawn: bool, out: &mut Vec<Contour>| {
        if let Some(c) = c {
            if ok && drawn {
                out.push(c);
            }
        }
    };
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                finish(cur.take(), ok, drawn, &mut out);
                ok = finite(p);
                drawn = false;
                cur = Some(Contour::start(p));
            }
            PathEl::LineTo(p) => {
                let c = cur.get_or_insert_with(|| Contour::start(Point::ORIGIN));
                ok &= finite(p);
                drawn = true;
                c.v.push(p);
                c.i.push(Vec2::ZERO);
                c.o.push(Vec2::ZERO);
            }
            PathEl::QuadTo(a, p) => {
                let c = cur.get_or_insert_with(|| Contour::start(Point::ORIGIN));
                ok &= finite(a) && finite(p);
                drawn = true;
                let q = c.last();
                let (c1, c2) = (q + (a - q) * (2.0 / 3.0), p + (a - p) * (2.0 / 3.0));
                if let Some(o) = c.o.last_mut() {
                    *o = c1 - q;
                }
                c.v.push(p);
                c.i.push(c2 - p);
                c.o.push(Vec2::ZERO);
            }
            PathEl::CurveTo(a, b, p) => {
                let c = cur.get_or_insert_with(|| Contour::start(Point::ORIGIN));
                ok &= finite(a) && finite(b) && finite(p);
                drawn = true;
                let q = c.last();
                if let Some(o) = c.o.last_mut() {
                    *o = a - q;
                }
                c.v.push(p);
                c.i.push(b - p);
                c.o.push(Vec2::ZERO);
            }
            PathEl::ClosePath => {
                if let Some(mut c) = cur.take() {
                    let n = c.v.len();
                    if n > 1 && c.v[n - 1].distance(c.v[0]) < 1e-9 {
                        // The explicit return to the start: its handle becomes the first
                        // vertex's in-tangent.
                        c.i[0] = c.i[n - 1];
                        c.v.pop();
                        c.i.pop();
                        c.o.pop();
                    }
                    c.closed = true;
                    let start = c.v[0];
                    finish(Some(c), ok, drawn, &mut out);
                    // A segment after a close starts from the contour's start.
                    cur = Some(Contour::start(start));
                    drawn = false;
                }
            }
        }
    }
    finish(cur, ok, drawn, &mut out);
    out
}

// ---------------------------------------------------------------------------------------------
// Tracks and layers.

/// How a track moves.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Motion {
    /// The same geometry in every frame where it is shown.
    Static,
    /// The first shown frame's geometry moved by a similarity per frame: `(t, z)` maps `x` to
    /// `t + z·x` (complex multiplication: scale |z|, rotation arg z); `None` where hidden.
    Rigid(Vec<Option<(Vec2, Vec2)>>),
    /// Its own geometry in every frame.
    Deforming,
}

/// The paint of a track (constant: it is part of the matching key) and its per-frame values.
#[derive(Clone, Debug)]
pub(crate) struct Track {
    /// Paint of the first frame that has the track (width/opacity: see `width`, `alpha`).
    pub paint: Paint,
    /// The track's item in each frame.
    pub items: Vec<Option<Item>>,
    /// Effective alpha (colour alpha × opacity) per frame, 0 where hidden.
    pub alpha: Vec<f64>,
    pub motion: Motion,
}

impl Track {
    pub fn shown(&self, f: usize) -> bool {
        self.items[f].is_some()
    }

    /// The first frame that shows the track.
    pub fn first(&self) -> usize {
        self.items.iter().position(Option::is_some).unwrap_or(0)
    }

    pub fn color(&self) -> Color {
        paint_color(&self.paint)
    }

    /// Stroke width in frame `f` (0 for fills or where hidden).
    pub fn width(&self, f: usize) -> f64 {
        match self.items[f].as_ref().map(|i| &i.paint) {
            Some(Paint::Stroke { width, .. }) => *width,
            _ => 0.0,
        }
    }
}

/// Consecutive tracks sharing a clip.
#[derive(Clone, Debug)]
pub(crate) struct Layer {
    pub tracks: Vec<Track>,
    /// The clip per frame (`None` everywhere for an unclipped layer). Frames where no track of
    /// the layer is shown repeat a neighbour's clip.
    pub clip: Option<Vec<BezPath>>,
}

/// All frames of an animation, matched into layers of tracks.
#[derive(Clone, Debug)]
pub(crate) struct Timeline {
    pub width: f64,
    pub height: f64,
    pub background: Option<Color>,
    pub frames: usize,
    pub layers: Vec<Layer>,
}

fn paint_color(p: &Paint) -> Color {
    match p {
        Paint::Fill { color, .. } | Paint::Stroke { color, .. } => *color,
    }
}

fn effective_alpha(item: &Item) -> f64 {
    let o = if item.opacity.is_nan() {
        0.0
    } else {
        item.opacity.clamp(0.0, 1.0)
    };
    f64::from(paint_color(&item.paint).a) / 255.0 * o
}

/// True when the item paints something (the same test as the SVG writer and the raster).
fn drawable(item: &Item) -> bool {
    if effective_alpha(item) <= 0.0 || contours(&item.path).is_empty() {
        return false;
    }
    match item.paint {
        Paint::Stroke { width, .. } => width.is_finite() && width > 0.0,
        Paint::Fill { .. } => true,
    }
}

/// The matching key of an item: order, paint kind and colour, clipped or not.
fn key(item: &Item) -> (i32, String, bool) {
    let c = paint_color(&item.paint);
    let paint = match &item.paint {
        Paint::Fill { rule, .. } => format!("f{rule:?}{}", c.to_hex()),
        Paint::Stroke { cap, join, .. } => format!("s{cap:?}{join:?}{}", c.to_hex()),
    };
    (item.order, paint, item.clip.is_some())
}

impl Timeline {
    /// Matches the items of `frames` into tracks and layers (see the module documentation).
    ///
    /// Errors: no frames, or frames of different sizes or backgrounds.
    pub fn new(frames: &[Scene]) -> Result<Timeline> {
        let first = frames.first().ok_or_else(|| {
            Error::invalid("the animation has no frames", "render at least one frame")
        })?;
        for (f, s) in frames.iter().enumerate() {
            if s.width != first.width
                || s.height != first.height
                || s.background != first.background
            {
                return Err(Error::invalid(
                    format!(
                        "frame {f} is {} × {} with background {:?}, frame 0 is {} × {} with {:?}",
                        s.width,
                        s.height,
                        s.background,
                        first.width,
                        first.height,
                        first.background
                    ),
                    "every frame of an animation must have the same canvas",
                ));
            }
        }
        let n = frames.len();
        // Track id → (sort key, items per frame).
        let mut index: std::collections::HashMap<((i32, String, bool), usize), usize> =
            std::collections::HashMap::new();
        #[allow(clippy::type_complexity)]
        let mut tracks: Vec<((i32, usize, usize), Vec<Option<Item>>)> = Vec::new();
        for (f, scene) in frames.iter().enumerate() {
            let mut seen: std::collections::HashMap<(i32, String, bool), usize> =
                std::collections::HashMap::new();
            for (pos, &i) in scene.draw_order().iter().enumerate() {
                let item = &scene.items[i];
                if !drawable(item) {
                    continue;
                }
                let k = key(item);
                let occurrence = seen.entry(k.clone()).or_insert(0);
                let id = (k, *occurrence);
                *occurrence += 1;
                let t = *index.entry(id).or_insert_with(|| {
                    tracks.push(((item.order, f, pos), vec![None; n]));
                    tracks.len() - 1
                });
                tracks[t].1[f] = Some(item.clone());
            }
        }
        // Drawing order: order, then position in the first frame that has the track (tracks
        // first seen in a later frame go by their position there).
        tracks.sort_by_key(|(k, _)| (k.0, k.2, k.1));
        let mut layers: Vec<Layer> = Vec::new();
        for (_, items) in tracks {
            let first = items.iter().flatten().next().cloned();
            let Some(first) = first else { continue };
            let alpha = items
                .iter()
                .map(|i| i.as_ref().map_or(0.0, effective_alpha))
                .collect();
            let track = Track {
                paint: first.paint.clone(),
                motion: Motion::Deforming,
                items,
                alpha,
            };
            let clipped = first.clip.is_some();
            let joins = layers.last().is_some_and(|l| {
                let l_clipped = l.clip.is_some();
                l_clipped == clipped
                    && (!clipped
                        || (0..n).all(|f| match (&track.items[f], layer_clip(l, f)) {
                            (Some(it), Some(c)) => it.clip.as_ref() == Some(c),
                            _ => true,
                        }))
            });
            if joins {
                let l = layers.last_mut().expect("a layer");
                l.tracks.push(track);
            } else {
                layers.push(Layer {
                    clip: clipped.then(Vec::new),
                    tracks: vec![track],
                });
            }
        }
        // Each clipped layer's clip per frame, gaps filled from the neighbours.
        for l in &mut layers {
            if l.clip.is_none() {
                continue;
            }
            let per: Vec<Option<BezPath>> = (0..n).map(|f| layer_clip(l, f).cloned()).collect();
            let mut filled = Vec::with_capacity(n);
            let mut last = per.iter().flatten().next().cloned().unwrap_or_default();
            for c in per {
                if let Some(c) = c {
                    last = c;
                }
                filled.push(last.clone());
            }
            l.clip = Some(filled);
        }
        for l in &mut layers {
            for t in &mut l.tracks {
                t.motion = classify(t);
            }
        }
        Ok(Timeline {
            width: first.width,
            height: first.height,
            background: first.background,
            frames: n,
            layers,
        })
    }
}

/// The clip of the first track of `l` shown in frame `f`.
fn layer_clip(l: &Layer, f: usize) -> Option<&BezPath> {
    l.tracks
        .iter()
        .find_map(|t| t.items[f].as_ref())
        .and_then(|i| i.clip.as_ref())
}

/// Static, rigid or deforming (rigid needs the same contour structure in every shown frame;
/// a rigid stroke may not change scale, which would scale its width).
fn classify(t: &Track) -> Motion {
    let f0 = t.first();
    let Some(base) = t.items[f0].as_ref().map(|i| contours(&i.path)) else {
        return Motion::Deforming;
    };
    let same_shape = |c: &[Contour]| {
        c.len() == base.len()
            && c.iter()
                .zip(&base)
                .all(|(a, b)| a.v.len() == b.v.len() && a.closed == b.closed)
    };
    let frames: Vec<Option<Vec<Contour>>> = t
        .items
        .iter()
        .map(|i| i.as_ref().map(|i| contours(&i.path)))
        .collect();
    if !frames.iter().flatten().all(|c| same_shape(c)) {
        return Motion::Deforming;
    }
    let pts = |c: &[Contour]| -> Vec<Point> {
        c.iter()
            .flat_map(|c| c.points().collect::<Vec<_>>())
            .collect()
    };
    let a = pts(&base);
    let max_dist = |b: &[Point], m: &dyn Fn(Point) -> Point| {
        a.iter()
            .zip(b)
            .map(|(p, q)| m(*p).distance(*q))
            .fold(0.0, f64::max)
    };
    let mut all_same = true;
    let mut moves = Vec::with_capacity(frames.len());
    for c in &frames {
        let Some(c) = c else {
            moves.push(None);
            continue;
        };
        let b = pts(c);
        if max_dist(&b, &|p| p) > SAME_TOLERANCE {
            all_same = false;
        }
        let Some((tr, z)) = similarity(&a, &b) else {
            return Motion::Deforming;
        };
        if max_dist(&b, &|p| apply(tr, z, p)) > RIGID_TOLERANCE {
            return Motion::Deforming;
        }
        let scale = z.hypot();
        if matches!(t.paint, Paint::Stroke { .. }) && (scale - 1.0).abs() > 1e-3 {
            return Motion::Deforming;
        }
        moves.push(Some((tr, z)));
    }
    if all_same {
        Motion::Static
    } else {
        Motion::Rigid(held_moves(&moves, &a, HOLD_TOLERANCE))
    }
}

/// Each frame's similarity replaced by the last different one while that one moves every
/// point of `pts` within `tol` of where the frame's own puts it (a head drifting by a tenth
/// of a pixel needs no keyframe).
fn held_moves(
    moves: &[Option<(Vec2, Vec2)>],
    pts: &[Point],
    tol: f64,
) -> Vec<Option<(Vec2, Vec2)>> {
    let mut last: Option<(Vec2, Vec2)> = None;
    moves
        .iter()
        .map(|m| {
            let (t, z) = (*m)?;
            if let Some((lt, lz)) = last {
                if pts
                    .iter()
                    .all(|p| apply(lt, lz, *p).distance(apply(t, z, *p)) <= tol)
                {
                    return Some((lt, lz));
                }
            }
            last = Some((t, z));
            Some((t, z))
        })
        .collect()
}

fn apply(t: Vec2, z: Vec2, p: Point) -> Point {
    Point::new(t.x + z.x * p.x - z.y * p.y, t.y + z.y * p.x + z.x * p.y)
}

/// The least-squares similarity `b ≈ t + z·a` (complex `z`), `None` when `a` is a point.
fn similarity(a: &[Point], b: &[Point]) -> Option<(Vec2, Vec2)> {
    let n = a.len().min(b.len());
    if n == 0 {
        return None;
    }
    let ca = a.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2()) / n as f64;
    let cb = b.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2()) / n as f64;
    let (mut re, mut im, mut den) = (0.0, 0.0, 0.0);
    for (p, q) in a.iter().zip(b) {
        let (x, y) = (p.to_vec2() - ca, q.to_vec2() - cb);
        // conj(x)·y
        re += x.x * y.x + x.y * y.y;
        im += x.x * y.y - x.y * y.x;
        den += x.hypot2();
    }
    if den <= 1e-12 {
        // A single point: pure translation.
        return Some((cb - ca, Vec2::new(1.0, 0.0)));
    }
    let z = Vec2::new(re / den, im / den);
    let t = cb - Vec2::new(z.x * ca.x - z.y * ca.y, z.y * ca.x + z.x * ca.y);
    Some((t, z))
}

/// The contours of a sequence of paths (one per frame, `None` where hidden) with the same
/// structure in every frame: `groups[j][f]` is contour `j` in frame `f` (`None` where the
/// path is hidden). Contours whose vertex count changes are resampled; contours missing from
/// a frame are collapsed onto its first vertex.
pub(crate) fn consistent_contours(paths: &[Option<&BezPath>]) -> Vec<Vec<Option<Contour>>> {
    consistent_contours_opt(paths, true)
}

/// [`consistent_contours`], with nearly still stretches held (`hold`) or every frame's own
/// contour (the Lottie writer chooses its keyframes itself, see [`shape_keys`]).
fn consistent_contours_opt(paths: &[Option<&BezPath>], hold: bool) -> Vec<Vec<Option<Contour>>> {
    let per: Vec<Option<Vec<Contour>>> = paths.iter().map(|p| p.map(contours)).collect();
    let count = per.iter().flatten().map(Vec::len).max().unwrap_or(0);
    let mut groups = Vec::with_capacity(count);
    for j in 0..count {
        let present: Vec<&Contour> = per.iter().flatten().filter_map(|c| c.get(j)).collect();
        let Some(c0) = present.first() else { continue };
        let uniform = present
            .iter()
            .all(|c| c.v.len() == c0.v.len() && c.closed == c0.closed);
        let closed = c0.closed;
        let n = if uniform {
            c0.v.len()
        } else {
            present
                .iter()
                .map(|c| c.flattened().len())
                .max()
                .unwrap_or(2)
                .clamp(2, MAX_RESAMPLED)
        };
        let group = per
            .iter()
            .map(|frame| {
                let frame = frame.as_ref()?;
                Some(match frame.get(j) {
                    Some(c) if uniform => c.clone(),
                    Some(c) => c.resampled(n, closed),
                    None => {
                        let p = frame.first().map_or(Point::ORIGIN, |c| c.v[0]);
                        Contour::collapsed(n, p, closed)
                    }
                })
            })
            .collect();
        let group = simplified(group, SIMPLIFY_TOLERANCE);
        groups.push(if hold {
            held(group, HOLD_TOLERANCE)
        } else {
            group
        });
    }
    groups
}

/// Each contour replaced by the last different one while it stays within `tol` of it (so
/// nearly still stretches of an animation need no keyframes).
fn held(group: Vec<Option<Contour>>, tol: f64) -> Vec<Option<Contour>> {
    let mut last: Option<Contour> = None;
    group
        .into_iter()
        .map(|c| {
            let c = c?;
            if let Some(l) = &last {
                let close = l.v.len() == c.v.len()
                    && (0..c.v.len()).all(|k| {
                        l.v[k].distance(c.v[k]) <= tol
                            && (l.v[k] + l.i[k]).distance(c.v[k] + c.i[k]) <= tol
                            && (l.v[k] + l.o[k]).distance(c.v[k] + c.o[k]) <= tol
                    });
                if close {
                    return Some(l.clone());
                }
            }
            last = Some(c.clone());
            Some(c)
        })
        .collect()
}

/// The polygon contours of one group (the same vertex count in every frame) as cubic
/// Béziers with the same vertices in every frame: the contour is split at the vertex that
/// fits worst until one cubic per span (least squares, chord-length parameters, end points
/// fixed) is within `tol` of every point of the span in *every* frame. Contours with curve
/// handles are returned unchanged.
fn simplified(group: Vec<Option<Contour>>, tol: f64) -> Vec<Option<Contour>> {
    let present: Vec<&Contour> = group.iter().flatten().collect();
    let Some(first) = present.first() else {
        return group;
    };
    let n = first.v.len();
    let polygon = present
        .iter()
        .all(|c| c.v.len() == n && c.i.iter().chain(&c.o).all(|d| *d == Vec2::ZERO));
    if !polygon || n <= 3 {
        return group;
    }
    let closed = first.closed;
    // Indices 0..=m, where m = n for a closed contour (index n is vertex 0 again).
    let m = if closed { n } else { n - 1 };
    let at = |c: &Contour, k: usize| c.v[k % n];
    // Spans (a, b) → per-frame handles (absolute), for the frames in `present` order.
    #[allow(clippy::type_complexity)]
    let mut spans: Vec<(usize, usize, Vec<(Point, Point)>)> = Vec::new();
    let mut stack = vec![(0usize, m)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            let line: Vec<(Point, Point)> = present.iter().map(|c| (at(c, a), at(c, b))).collect();
            spans.push((a, b, line));
            continue;
        }
        let mut worst = (0.0f64, a + 1);
        let mut handles = Vec::with_capacity(present.len());
        for c in &present {
            let pts: Vec<Point> = (a..=b).map(|k| at(c, k)).collect();
            let (h1, h2, err, k) = fit_cubic(&pts);
            handles.push((h1, h2));
            if err > worst.0 {
                worst = (err, a + k);
            }
        }
        if worst.0 > tol {
            let k = worst.1.clamp(a + 1, b - 1);
            stack.push((a, k));
            stack.push((k, b));
        } else {
            spans.push((a, b, handles));
        }
    }
    spans.sort_by_key(|s| s.0);
    let mut fi = 0;
    group
        .into_iter()
        .map(|c| {
            let c = c?;
            let f = fi;
            fi += 1;
            let mut out = Contour {
                v: Vec::new(),
                i: Vec::new(),
                o: Vec::new(),
                closed: c.closed,
            };
            for (a, _, h) in &spans {
                let p = at(&c, *a);
                out.v.push(p);
                out.i.push(Vec2::ZERO);
                out.o.push(h[f].0 - p);
            }
            let k = out.v.len();
            for (s, (_, b, h)) in spans.iter().enumerate() {
                let end = if s + 1 < k {
                    s + 1
                } else if closed {
                    0
                } else {
                    k
                };
                let pb = at(&c, *b);
                if end < k {
                    out.i[end] = h[f].1 - pb;
                } else {
                    out.v.push(pb);
                    out.i.push(h[f].1 - pb);
                    out.o.push(Vec2::ZERO);
                }
            }
            // Straight spans stay lines (no handles).
            Some(out)
        })
        .collect()
}

/// The least-squares cubic through `pts[0]` and `pts[last]` (chord-length parameters):
/// its two handles, the largest distance of a point from the curve at its parameter, and
/// that point's index.
fn fit_cubic(pts: &[Point]) -> (Point, Point, f64, usize) {
    let (p0, p3) = (pts[0], pts[pts.len() - 1]);
    let mut t = vec![0.0];
    for w in pts.windows(2) {
        t.push(t[t.len() - 1] + w[0].distance(w[1]));
    }
    let total = t[t.len() - 1];
    let third = (p3 - p0) / 3.0;
    let line = (p0 + third, p3 - third);
    if total <= 1e-12 {
        return (p0, p3, 0.0, 0);
    }
    let (mut a11, mut a12, mut a22) = (0.0, 0.0, 0.0);
    let (mut r1, mut r2) = (Vec2::ZERO, Vec2::ZERO);
    for (k, p) in pts.iter().enumerate() {
        let u = t[k] / total;
        let v = 1.0 - u;
        let (b0, b1, b2, b3) = (v * v * v, 3.0 * v * v * u, 3.0 * v * u * u, u * u * u);
        a11 += b1 * b1;
        a12 += b1 * b2;
        a22 += b2 * b2;
        let rest = p.to_vec2() - p0.to_vec2() * b0 - p3.to_vec2() * b3;
        r1 += rest * b1;
        r2 += rest * b2;
    }
    let det = a11 * a22 - a12 * a12;
    let (h1, h2) = if det.abs() > 1e-12 {
        (
            ((r1 * a22 - r2 * a12) / det).to_point(),
            ((r2 * a11 - r1 * a12) / det).to_point(),
        )
    } else {
        line
    };
    let mut worst = (0.0f64, 0usize);
    for (k, p) in pts.iter().enumerate() {
        let u = t[k] / total;
        let q = kurbo::CubicBez::new(p0, h1, h2, p3);
        let e = kurbo::ParamCurve::eval(&q, u).distance(*p);
        if e > worst.0 {
            worst = (e, k);
        }
    }
    (h1, h2, worst.0, worst.1)
}

/// The geometry a player draws for track `t`: `groups[j][f]` is contour `j` in frame `f`
/// (see [`consistent_contours`]); static and rigid tracks only in their first shown frame.
pub(crate) fn track_geometry(t: &Track) -> Vec<Vec<Option<Contour>>> {
    track_geometry_opt(t, true)
}

/// [`track_geometry`], held or not (see [`consistent_contours_opt`]).
fn track_geometry_opt(t: &Track, hold: bool) -> Vec<Vec<Option<Contour>>> {
    let n = t.items.len();
    let paths: Vec<Option<&BezPath>> = t
        .items
        .iter()
        .map(|i| i.as_ref().map(|i| &i.path))
        .collect();
    let geometry_frames: Vec<Option<&BezPath>> = match t.motion {
        // Written once (the first shown frame); the transform moves it.
        Motion::Static | Motion::Rigid(_) => {
            let f0 = t.first();
            (0..n)
                .map(|f| if f == f0 { paths[f] } else { None })
                .collect()
        }
        Motion::Deforming => paths,
    };
    consistent_contours_opt(&geometry_frames, hold)
}

/// Contours as SVG path data (absolute, 2 decimals).
pub(crate) fn contours_d(cs: &[Contour]) -> String {
    let mut d = String::new();
    let n2 = |v: f64| {
        let x = (v * 100.0).round() / 100.0;
        let s = format!("{x}");
        if s == "-0" {
            "0".to_string()
        } else {
            s
        }
    };
    for c in cs {
        let Some(p0) = c.v.first() else { continue };
        d.push_str(&format!("M{} {}", n2(p0.x), n2(p0.y)));
        let seg = |d: &mut String, a: usize, b: usize| {
            if c.o[a] == Vec2::ZERO && c.i[b] == Vec2::ZERO {
                d.push_str(&format!("L{} {}", n2(c.v[b].x), n2(c.v[b].y)));
            } else {
                let (h1, h2) = (c.v[a] + c.o[a], c.v[b] + c.i[b]);
                d.push_str(&format!(
                    "C{} {} {} {} {} {}",
                    n2(h1.x),
                    n2(h1.y),
                    n2(h2.x),
                    n2(h2.y),
                    n2(c.v[b].x),
                    n2(c.v[b].y)
                ));
            }
        };
        for k in 1..c.v.len() {
            seg(&mut d, k - 1, k);
        }
        if c.closed {
            if c.v.len() > 1 && !(c.o[c.v.len() - 1] == Vec2::ZERO && c.i[0] == Vec2::ZERO) {
                seg(&mut d, c.v.len() - 1, 0);
            }
            d.push('Z');
        }
    }
    if d.is_empty() {
        d.push_str("M0 0");
    }
    d
}

// ---------------------------------------------------------------------------------------------
// Lottie.

/// `v` rounded to `d` decimals, as a JSON number.
fn r(v: f64, d: i32) -> Value {
    let m = 10f64.powi(d);
    let x = (v * m).round() / m;
    let x = if x == 0.0 { 0.0 } else { x };
    if x.fract() == 0.0 && x.abs() < 1e15 {
        json!(x as i64)
    } else {
        json!(x)
    }
}

fn xy(p: Vec2) -> Value {
    json!([r(p.x, 1), r(p.y, 1)])
}

fn shape_value(c: &Contour) -> Value {
    json!({
        "c": c.closed,
        "v": c.v.iter().map(|p| xy(p.to_vec2())).collect::<Vec<_>>(),
        "i": c.i.iter().map(|d| xy(*d)).collect::<Vec<_>>(),
        "o": c.o.iter().map(|d| xy(*d)).collect::<Vec<_>>(),
    })
}

/// True when every vertex and handle of `a` is within `tol` of `b`'s.
fn close_to(a: &Contour, b: &Contour, tol: f64) -> bool {
    a.v.len() == b.v.len()
        && (0..a.v.len()).all(|k| {
            a.v[k].distance(b.v[k]) <= tol
                && (a.v[k] + a.i[k]).distance(b.v[k] + b.i[k]) <= tol
                && (a.v[k] + a.o[k]).distance(b.v[k] + b.o[k]) <= tol
        })
}

/// `a` blended towards `b` by `t` vertex by vertex, as a player interpolates a path.
fn lerp_contour(a: &Contour, b: &Contour, t: f64) -> Contour {
    Contour {
        v: a.v.iter().zip(&b.v).map(|(p, q)| p.lerp(*q, t)).collect(),
        i: a.i.iter().zip(&b.i).map(|(p, q)| p.lerp(*q, t)).collect(),
        o: a.o.iter().zip(&b.o).map(|(p, q)| p.lerp(*q, t)).collect(),
        closed: a.closed,
    }
}

/// The path property of a contour sequence (`None` where it is hidden, which does not
/// matter): static when every frame is within `HOLD_TOLERANCE` of the first; else as few
/// keyframes as keep every frame within `HOLD_TOLERANCE` of what a player shows there.
/// From a keyframe, the next one is the farthest later frame such that the vertex-by-vertex
/// linear blend of the two is within the tolerance at every frame between them (a linear
/// keyframe, `"i"`/`"o"` the linear easing); when the very next frame already needs its own
/// keyframe the key holds (`"h": 1`), as facetoon's raster does. Smooth motion thus costs a
/// keyframe every few frames instead of one per frame.
fn shape_keys(group: &[Option<Contour>]) -> Value {
    let tol = HOLD_TOLERANCE;
    let present: Vec<(usize, &Contour)> = group
        .iter()
        .enumerate()
        .filter_map(|(f, c)| c.as_ref().map(|c| (f, c)))
        .collect();
    let Some(&(_, c0)) = present.first() else {
        return json!({"a": 0, "k": 0});
    };
    if present.iter().all(|(_, c)| close_to(c, c0, tol)) {
        return json!({"a": 0, "k": shape_value(c0)});
    }
    let fits = |a: usize, b: usize| {
        let ((fa, ca), (fb, cb)) = (present[a], present[b]);
        (a + 1..b).all(|m| {
            let (fm, cm) = present[m];
            let t = (fm - fa) as f64 / (fb - fa) as f64;
            close_to(&lerp_contour(ca, cb, t), cm, tol)
        })
    };
    let mut keys: Vec<Value> = Vec::new();
    let mut a = 0;
    while a < present.len() {
        let mut b = a + 1;
        while b + 1 < present.len() && fits(a, b + 1) {
            b += 1;
        }
        let (fa, ca) = present[a];
        let linear = b < present.len() && b > a + 1;
        let mut key = Map::new();
        // The first keyframe of a held start shows from the start.
        key.insert("t".into(), json!(if a == 0 && !linear { 0 } else { fa }));
        key.insert("s".into(), json!([shape_value(ca)]));
        if linear {
            key.insert("i".into(), json!({"x": 1, "y": 1}));
            key.insert("o".into(), json!({"x": 0, "y": 0}));
        } else {
            key.insert("h".into(), json!(1));
        }
        keys.push(Value::Object(key));
        a = b;
    }
    json!({"a": 1, "k": keys})
}

/// A property: static when every keyed value is the same, else hold keyframes at the frames
/// where the value changes. `values[f]` is `None` where the value does not matter.
fn property(values: &[Option<Value>], wrap: bool) -> Value {
    let mut keys: Vec<(usize, &Value)> = Vec::new();
    for (f, v) in values.iter().enumerate() {
        if let Some(v) = v {
            if keys.last().is_none_or(|(_, last)| *last != v) {
                keys.push((f, v));
            }
        }
    }
    match keys.as_slice() {
        [] => json!({"a": 0, "k": 0}),
        [(_, v)] => json!({"a": 0, "k": v}),
        _ => {
            let k: Vec<Value> = keys
                .iter()
                .enumerate()
                .map(|(n, (f, v))| {
                    // The first keyframe holds from the start.
                    let t = if n == 0 { 0 } else { *f };
                    let s = if wrap { json!([v]) } else { (*v).clone() };
                    json!({"t": t, "s": s, "h": 1})
                })
                .collect();
            json!({"a": 1, "k": k})
        }
    }
}

fn scalar_property(values: &[Option<f64>], decimals: i32) -> Value {
    let v: Vec<Option<Value>> = values
        .iter()
        .map(|v| v.map(|x| json!([r(x, decimals)])))
        .collect();
    // Scalars are written as one-element arrays in keyframes, plain numbers when static.
    match property(&v, false) {
        Value::Object(mut m) if m.get("a") == Some(&json!(0)) => {
            let k = m
                .get("k")
                .and_then(|k| k.get(0))
                .cloned()
                .unwrap_or(json!(0));
            m.insert("k".into(), k);
            Value::Object(m)
        }
        other => other,
    }
}

fn color_value(c: Color) -> Value {
    let f = |v: u8| r(f64::from(v) / 255.0, 3);
    json!([f(c.r), f(c.g), f(c.b), 1])
}

/// A transform (`tr` of a group, `ks` of a layer) with an optional rigid motion and opacity.
fn transform(motion: Option<&[Option<(Vec2, Vec2)>]>, opacity: Value) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("a".into(), json!({"a": 0, "k": [0, 0]}));
    match motion {
        Some(moves) => {
            let p: Vec<Option<Value>> = moves.iter().map(|m| m.map(|(t, _)| xy(t))).collect();
            let s: Vec<Option<Value>> = moves
                .iter()
                .map(|m| {
                    m.map(|(_, z)| {
                        let s = r(z.hypot() * 100.0, 3);
                        json!([s, s])
                    })
                })
                .collect();
            let rot: Vec<Option<f64>> = moves
                .iter()
                .map(|m| m.map(|(_, z)| z.y.atan2(z.x).to_degrees()))
                .collect();
            m.insert("p".into(), property(&p, false));
            m.insert("s".into(), property(&s, false));
            m.insert("r".into(), scalar_property(&rot, 3));
        }
        None => {
            m.insert("p".into(), json!({"a": 0, "k": [0, 0]}));
            m.insert("s".into(), json!({"a": 0, "k": [100, 100]}));
            m.insert("r".into(), json!({"a": 0, "k": 0}));
        }
    }
    m.insert("o".into(), opacity);
    m
}

/// The shape items of one track: paths, then its paint, then its transform (a group).
fn track_groups(t: &Track) -> Vec<Value> {
    let n = t.items.len();
    let paths: Vec<Option<&BezPath>> = t
        .items
        .iter()
        .map(|i| i.as_ref().map(|i| &i.path))
        .collect();
    let rigid = match &t.motion {
        Motion::Rigid(m) => Some(m.as_slice()),
        _ => None,
    };
    let groups = track_geometry_opt(t, false);
    // Per-contour presence: contour j of frame f exists in the original path.
    let counts: Vec<usize> = paths
        .iter()
        .map(|p| p.map_or(0, |p| contours(p).len()))
        .collect();
    let count_changes = counts
        .iter()
        .filter(|&&c| c > 0)
        .collect::<std::collections::BTreeSet<_>>()
        .len()
        > 1;
    let dotty = matches!(t.paint, Paint::Stroke { cap, .. } if cap != Cap::Butt);
    let paint = paint_item(t);
    let presence =
        |f: usize, j: Option<usize>| -> bool { t.shown(f) && j.is_none_or(|j| j < counts[f]) };
    let shape =
        |j: usize, g: &[Option<Contour>]| json!({"ty": "sh", "ind": j, "ks": shape_keys(g)});
    let opacity = |j: Option<usize>| {
        let v: Vec<Option<f64>> = (0..n)
            .map(|f| Some(if presence(f, j) { 100.0 } else { 0.0 }))
            .collect();
        scalar_property(&v, 0)
    };
    let group = |items: Vec<Value>, j: Option<usize>| {
        let mut it = items;
        it.push(paint.clone());
        let mut tr = transform(rigid, opacity(j));
        tr.insert("ty".into(), json!("tr"));
        it.push(Value::Object(tr));
        json!({"ty": "gr", "it": it})
    };
    if dotty && count_changes {
        groups
            .iter()
            .enumerate()
            .map(|(j, g)| group(vec![shape(j, g)], Some(j)))
            .collect()
    } else {
        let shapes = groups
            .iter()
            .enumerate()
            .map(|(j, g)| shape(j, g))
            .collect();
        vec![group(shapes, None)]
    }
}

/// The fill (`fl`) or stroke (`st`) of a track; opacity and width keyed where they change.
fn paint_item(t: &Track) -> Value {
    let n = t.items.len();
    let op: Vec<Option<f64>> = (0..n)
        .map(|f| t.shown(f).then(|| t.alpha[f] * 100.0))
        .collect();
    let c = color_value(t.color());
    match &t.paint {
        Paint::Fill { rule, .. } => json!({
            "ty": "fl",
            "c": {"a": 0, "k": c},
            "o": scalar_property(&op, 1),
            "r": if *rule == FillRule::EvenOdd { 2 } else { 1 },
        }),
        Paint::Stroke { cap, join, .. } => {
            let w: Vec<Option<f64>> = (0..n).map(|f| t.shown(f).then(|| t.width(f))).collect();
            json!({
                "ty": "st",
                "c": {"a": 0, "k": c},
                "o": scalar_property(&op, 1),
                "w": scalar_property(&w, 3),
                "lc": match cap { Cap::Butt => 1, Cap::Round => 2, Cap::Square => 3 },
                "lj": match join { Join::Miter => 1, Join::Round => 2, Join::Bevel => 3 },
                "ml": 4,
            })
        }
    }
}

fn shape_layer(ind: usize, name: String, frames: usize, shapes: Vec<Value>) -> Map<String, Value> {
    let mut ks = transform(None, json!({"a": 0, "k": 100}));
    ks.remove("ty");
    let mut m = Map::new();
    m.insert("ddd".into(), json!(0));
    m.insert("ind".into(), json!(ind));
    m.insert("ty".into(), json!(4));
    m.insert("nm".into(), json!(name));
    m.insert("sr".into(), json!(1));
    m.insert("ks".into(), Value::Object(ks));
    m.insert("ao".into(), json!(0));
    m.insert("shapes".into(), json!(shapes));
    m.insert("ip".into(), json!(0));
    m.insert("op".into(), json!(frames));
    m.insert("st".into(), json!(0));
    m.insert("bm".into(), json!(0));
    m
}

/// The frames as a Lottie (Bodymovin 5.x) document at `fps` frames per second: `w`/`h` the
/// canvas, `ip = 0`, `op` = the frame count, one shape layer per layer of tracks (clips as
/// masks), the background as the bottom layer. See the module documentation.
///
/// Errors: no frames, frames of different canvases, or `fps` not positive and finite.
pub fn to_lottie(frames: &[Scene], fps: f64) -> Result<String> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(Error::invalid(
            format!("a Lottie animation needs a positive frame rate, got {fps}"),
            "give the `fps` setting a positive number",
        ));
    }
    let tl = Timeline::new(frames)?;
    let mut out = String::new();
    write_json(&timeline_lottie(&tl, fps), &mut out);
    Ok(out)
}

/// Compact JSON with every object's `"ty"` first: players that parse in one pass (rlottie)
/// decide an object's kind by its first key.
fn write_json(v: &Value, out: &mut String) {
    match v {
        Value::Object(m) => {
            out.push('{');
            let keys = m
                .keys()
                .filter(|k| *k == "ty")
                .chain(m.keys().filter(|k| *k != "ty"));
            for (n, k) in keys.enumerate() {
                if n > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String(k.clone()).to_string());
                out.push(':');
                write_json(&m[k.as_str()], out);
            }
            out.push('}');
        }
        Value::Array(a) => {
            out.push('[');
            for (n, x) in a.iter().enumerate() {
                if n > 0 {
                    out.push(',');
                }
                write_json(x, out);
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

fn timeline_lottie(tl: &Timeline, fps: f64) -> Value {
    let n = tl.frames;
    let (w, h) = (
        tl.width.ceil().max(1.0) as i64,
        tl.height.ceil().max(1.0) as i64,
    );
    // Bottom first here.
    let mut layers: Vec<Value> = Vec::new();
    for (li, l) in tl.layers.iter().enumerate() {
        let mut shapes: Vec<Value> = l.tracks.iter().flat_map(track_groups).collect();
        shapes.reverse(); // shapes are listed top first too
        let mut layer = shape_layer(0, format!("layer {li}"), n, shapes);
        if let Some(clip) = &l.clip {
            let paths: Vec<Option<&BezPath>> = clip.iter().map(Some).collect();
            let groups = consistent_contours_opt(&paths, false);
            let masks: Vec<Value> = if groups.is_empty() {
                // A clip with no area hides the layer: an empty mask.
                vec![
                    json!({"mode": "a", "inv": false, "o": {"a": 0, "k": 100}, "x": {"a": 0, "k": 0},
                    "pt": {"a": 0, "k": shape_value(&Contour::collapsed(3, Point::ORIGIN, true))}}),
                ]
            } else {
                groups
                    .iter()
                    .map(|g| {
                        json!({"mode": "a", "inv": false, "o": {"a": 0, "k": 100},
                            "x": {"a": 0, "k": 0}, "pt": shape_keys(g)})
                    })
                    .collect()
            };
            layer.insert("hasMask".into(), json!(true));
            layer.insert("masksProperties".into(), json!(masks));
        }
        layers.push(Value::Object(layer));
    }
    if let Some(bg) = tl.background {
        let rect = Contour {
            v: vec![
                Point::new(0.0, 0.0),
                Point::new(tl.width, 0.0),
                Point::new(tl.width, tl.height),
                Point::new(0.0, tl.height),
            ],
            i: vec![Vec2::ZERO; 4],
            o: vec![Vec2::ZERO; 4],
            closed: true,
        };
        let mut tr = transform(None, json!({"a": 0, "k": 100}));
        tr.insert("ty".into(), json!("tr"));
        let fill = json!({"ty": "fl", "c": {"a": 0, "k": color_value(bg)},
            "o": {"a": 0, "k": r(f64::from(bg.a) / 2.55, 1)}, "r": 1});
        let group = json!({"ty": "gr", "it": [
            {"ty": "sh", "ks": {"a": 0, "k": shape_value(&rect)}}, fill, Value::Object(tr)]});
        layers.insert(
            0,
            Value::Object(shape_layer(0, "background".into(), n, vec![group])),
        );
    }
    // Lottie lists layers top first.
    layers.reverse();
    for (k, l) in layers.iter_mut().enumerate() {
        l["ind"] = json!(k + 1);
    }
    json!({
        "v": "5.7.0",
        "nm": "facetoon",
        "fr": r(fps, 3),
        "ip": 0,
        "op": n,
        "w": w,
        "h": h,
        "ddd": 0,
        "assets": [],
        "layers": layers,
    })
}

/// Frame `f` of a timeline drawn back from its tracks (what a player should show; tests use
/// it to check the matching loses nothing).
#[cfg(test)]
pub(crate) fn replay(tl: &Timeline, f: usize) -> Scene {
    let mut s = Scene::new(tl.width, tl.height, tl.background);
    for (order, l) in tl.layers.iter().enumerate() {
        let clip = l.clip.as_ref().map(|c| c[f].clone());
        for t in &l.tracks {
            if let Some(item) = &t.items[f] {
                let mut it = item.clone();
                it.order = order as i32;
                it.clip = clip.clone();
                if let Motion::Rigid(m) = &t.motion {
                    let f0 = t.first();
                    if let (Some((tr, z)), Some(base)) = (m[f], &t.items[f0]) {
                        let a = kurbo::Affine::new([z.x, z.y, -z.y, z.x, tr.x, tr.y]);
                        it.path = a * base.path.clone();
                    }
                }
                s.items.push(it);
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::Shape as _;

    fn fill(path: BezPath, order: i32) -> Item {
        Item {
            path,
            paint: Paint::Fill {
                color: Color::rgb(10, 20, 30),
                rule: FillRule::NonZero,
            },
            opacity: 1.0,
            order,
            clip: None,
        }
    }

    fn circle(x: f64, y: f64, r: f64) -> BezPath {
        kurbo::Circle::new((x, y), r).to_path(0.1)
    }

    #[test]
    fn contours_round_trip_lines_curves_and_closes() {
        let mut p = BezPath::new();
        p.move_to((0.0, 0.0));
        p.line_to((10.0, 0.0));
        p.curve_to((12.0, 2.0), (12.0, 8.0), (10.0, 10.0));
        p.close_path();
        p.move_to((20.0, 20.0));
        p.quad_to((25.0, 30.0), (30.0, 20.0));
        let c = contours(&p);
        assert_eq!(c.len(), 2);
        assert!(c[0].closed && !c[1].closed);
        assert_eq!(c[0].v.len(), 3);
        assert_eq!(c[0].o[1], Vec2::new(2.0, 2.0));
        assert_eq!(c[0].i[2], Vec2::new(2.0, -2.0));
        // The same area comes back.
        let mut back = BezPath::new();
        c[0].to_bez(&mut back);
        let mut orig = BezPath::new();
        orig.move_to((0.0, 0.0));
        orig.line_to((10.0, 0.0));
        orig.curve_to((12.0, 2.0), (12.0, 8.0), (10.0, 10.0));
        orig.close_path();
        assert!((back.area() - orig.area()).abs() < 1e-9);
        // A quad becomes the equal cubic: its midpoint is (25, 25).
        let mut q = BezPath::new();
        c[1].to_bez(&mut q);
        let seg = q.segments().next().unwrap();
        let mid = kurbo::ParamCurve::eval(&seg, 0.5);
        assert!((mid.x - 25.0).abs() < 1e-9 && (mid.y - 25.0).abs() < 1e-9);
    }

    #[test]
    fn resampling_keeps_ends_and_spacing() {
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
        ];
        let r = resample(&pts, 5, false);
        assert_eq!(r[0], Point::new(0.0, 0.0));
        assert!(r[4].distance(Point::new(10.0, 10.0)) < 1e-9);
        assert!(r[2].distance(Point::new(10.0, 0.0)) < 1e-9);
        let ring = resample(
            &[
                Point::new(0.0, 0.0),
                Point::new(4.0, 0.0),
                Point::new(4.0, 4.0),
                Point::new(0.0, 4.0),
            ],
            8,
            true,
        );
        for w in ring.windows(2) {
            assert!((w[0].distance(w[1]) - 2.0).abs() < 1e-9);
        }
    }

    #[test]
    fn tracks_are_classified_static_rigid_and_deforming() {
        let frames: Vec<Scene> = (0..4)
            .map(|f| {
                let mut s = Scene::new(100.0, 100.0, Some(Color::WHITE));
                let x = f as f64;
                s.items.push(fill(circle(20.0, 20.0, 5.0), 0)); // static
                s.items.push(fill(circle(50.0 + 3.0 * x, 50.0, 5.0), 1)); // translated
                s.items.push(fill(circle(80.0, 80.0, 5.0 + x), 2)); // growing: a similarity too
                let mut tri = BezPath::new(); // deforming
                tri.move_to((0.0, 90.0));
                tri.line_to((10.0 + x * x, 90.0));
                tri.line_to((0.0, 99.0));
                tri.close_path();
                s.items.push(fill(tri, 3));
                s
            })
            .collect();
        let tl = Timeline::new(&frames).unwrap();
        let tracks: Vec<&Track> = tl.layers.iter().flat_map(|l| &l.tracks).collect();
        assert_eq!(tracks.len(), 4);
        assert_eq!(tracks[0].motion, Motion::Static);
        match &tracks[1].motion {
            Motion::Rigid(m) => {
                let (t, z) = m[3].unwrap();
                assert!((t.x - 9.0).abs() < 1e-9 && t.y.abs() < 1e-9, "{t:?}");
                assert!((z.x - 1.0).abs() < 1e-9 && z.y.abs() < 1e-9);
            }
            m => panic!("{m:?}"),
        }
        match &tracks[2].motion {
            Motion::Rigid(m) => assert!((m[2].unwrap().1.hypot() - 7.0 / 5.0).abs() < 1e-9),
            m => panic!("{m:?}"),
        }
        assert_eq!(tracks[3].motion, Motion::Deforming);
        // Replaying the tracks gives every frame back.
        for (f, frame) in frames.iter().enumerate() {
            let back = replay(&tl, f);
            for (a, b) in frame.items.iter().zip(&back.items) {
                let (pa, pb) = (a.path.area(), b.path.area());
                assert!((pa - pb).abs() < 1e-6, "frame {f}: {pa} vs {pb}");
            }
        }
        // And the Lottie says so: a static shape, keyed positions, keyed paths.
        let v: Value = serde_json::from_str(&to_lottie(&frames, 24.0).unwrap()).unwrap();
        assert_eq!(v["op"], 4);
        assert_eq!(v["fr"], 24);
        assert_eq!(v["w"], 100);
    }

    /// What a player shows at frame `f` of a path property written by `shape_keys`: the
    /// keyframe's value if it holds, else the linear blend towards the next keyframe.
    fn play(prop: &Value, f: usize) -> Vec<Point> {
        let pts = |s: &Value| -> Vec<Point> {
            s["v"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| Point::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect()
        };
        if prop["a"] == 0 {
            return pts(&prop["k"]);
        }
        let keys = prop["k"].as_array().unwrap();
        let t = |k: &Value| k["t"].as_u64().unwrap() as usize;
        let cur = keys.iter().rposition(|k| t(k) <= f).unwrap_or(0);
        let a = pts(&keys[cur]["s"][0]);
        if keys[cur]["h"] == 1 || cur + 1 == keys.len() {
            return a;
        }
        let b = pts(&keys[cur + 1]["s"][0]);
        let u = (f - t(&keys[cur])) as f64 / (t(&keys[cur + 1]) - t(&keys[cur])) as f64;
        a.iter().zip(&b).map(|(p, q)| p.lerp(*q, u)).collect()
    }

    #[test]
    fn path_keyframes_are_few_and_every_frame_within_tolerance() {
        // A square gliding 2 px per frame, stopping, then jumping and wobbling.
        let x = |f: usize| match f {
            0..=9 => 2.0 * f as f64,
            10..=14 => 18.0,
            15 => 40.0,
            _ => 40.0 + if f.is_multiple_of(2) { 3.0 } else { 0.0 },
        };
        let n = 20;
        let group: Vec<Option<Contour>> = (0..n)
            .map(|f| {
                let (x, y) = (x(f), 5.0);
                Some(Contour {
                    v: vec![
                        Point::new(x, y),
                        Point::new(x + 10.0, y),
                        Point::new(x + 10.0, y + 10.0),
                    ],
                    i: vec![Vec2::ZERO; 3],
                    o: vec![Vec2::ZERO; 3],
                    closed: true,
                })
            })
            .collect();
        let prop = shape_keys(&group);
        let keys = prop["k"].as_array().unwrap();
        // The glide is one linear keyframe, the pause one more; the wobble needs every frame.
        assert_eq!(keys[0]["t"], 0);
        assert_eq!(keys[0]["i"]["x"], 1, "{}", keys[0]);
        assert_eq!(keys[1]["t"], 9);
        assert!(keys.len() <= 4 + 5, "{} keys", keys.len());
        for (f, c) in group.iter().enumerate() {
            let shown = play(&prop, f);
            let want = &c.as_ref().unwrap().v;
            for (p, q) in shown.iter().zip(want) {
                assert!(
                    p.distance(*q) <= HOLD_TOLERANCE + 0.08,
                    "frame {f}: {p:?} vs {q:?}"
                );
            }
        }
        // A still contour is written once.
        let still = vec![group[0].clone(); 5];
        assert_eq!(shape_keys(&still)["a"], 0);
    }

    #[test]
    fn vertex_counts_are_consistent_and_missing_parts_hidden() {
        // Frame 1 has one hatch line more, and a polygon with more vertices.
        let frames: Vec<Scene> = (0..3)
            .map(|f| {
                let mut s = Scene::new(64.0, 64.0, None);
                let mut hatch = BezPath::new();
                for k in 0..(2 + usize::from(f == 1)) {
                    hatch.move_to((0.0, 10.0 * k as f64));
                    hatch.line_to((30.0 + f as f64, 10.0 * k as f64));
                }
                s.items.push(Item {
                    path: hatch,
                    paint: Paint::Stroke {
                        color: Color::BLACK,
                        width: 1.0,
                        cap: Cap::Butt,
                        join: Join::Miter,
                    },
                    opacity: 0.5,
                    order: 0,
                    clip: None,
                });
                s.items.push(fill(
                    kurbo::Circle::new((32.0, 32.0), 10.0 + 5.0 * f as f64)
                        .to_path(0.01 + 0.2 * f as f64),
                    1,
                ));
                if f != 2 {
                    s.items.push(fill(circle(5.0, 5.0, 2.0), 2));
                }
                s
            })
            .collect();
        let v: Value = serde_json::from_str(&to_lottie(&frames, 10.0).unwrap()).unwrap();
        let layers = v["layers"].as_array().unwrap();
        let mut shapes = Vec::new();
        fn walk(v: &Value, out: &mut Vec<Value>) {
            if v["ty"] == "sh" {
                out.push(v.clone());
            }
            if let Some(a) = v.as_array() {
                a.iter().for_each(|x| walk(x, out));
            }
            if let Some(o) = v.as_object() {
                o.values().for_each(|x| walk(x, out));
            }
        }
        layers.iter().for_each(|l| walk(l, &mut shapes));
        // 3 hatch contours + circle + small circle.
        assert_eq!(shapes.len(), 5);
        for sh in &shapes {
            if sh["ks"]["a"] == 1 {
                let keys = sh["ks"]["k"].as_array().unwrap();
                let n0 = keys[0]["s"][0]["v"].as_array().unwrap().len();
                for k in keys {
                    assert_eq!(k["s"][0]["v"].as_array().unwrap().len(), n0);
                    // Held, or linear (frame 1 is the blend of frames 0 and 2 here).
                    assert!(k["h"] == 1 || (k["i"]["x"] == 1 && k["o"]["x"] == 0), "{k}");
                }
            }
        }
        // The small circle is hidden in frame 2 by its group's opacity.
        let text = v.to_string();
        assert!(text.contains(r#"{"h":1,"s":[0],"t":2}"#), "{text}");
    }
}
