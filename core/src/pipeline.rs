//! From a face to drawn frames: template selection, model adjusting (fitting) and animation.
//!
//! - **Selection** ([`rank_templates`]): every template's anchors are aligned onto the face by a
//!   similarity; the score is `Σ_c w_c · r_c`, where `r_c` is the mean residual of component `c`
//!   divided by the face's outer-eye-corner distance (contour weighted most: it is the face shape).
//! - **Fitting** ([`Rig::new`]): a turned face is first blended with its mirror image
//!   ([`frontalise`], automatic by the left/right imbalance) because templates are frontal; the
//!   face is brought into the template's frame by the similarity
//!   that maps it onto the anchors (so the drawing keeps its scale), optionally exaggerated
//!   (caricature: `x ← m + e (x − m)` about the mean face `m` aligned onto it; for schemes
//!   without a bundled mean, the template's anchors), and every stroke is warped by the
//!   TPS that maps the template's anchors onto it.
//! - **Animation** ([`Rig::frame_strokes`]): per component `c`, a TPS with smoothing `β_c` maps the
//!   fitted anchors of `c` onto the frame's; the strokes of `c` follow it. Open curves (brows,
//!   nose, contour) get a ribbon of virtual points offset along the curve's normals, so a nearly
//!   straight point row still fixes the warp across it. Hair, ears and neck follow the head
//!   rigidly (similarity of the stable points). Where a warp would fold (Jacobian determinant ≤ 0
//!   over the component), `β_c` is raised ×8 up to four times, then the affine fit is used.
//!
//! - **Eyes and mouths like drawn ones**: irises, pupils and glints are not warped with the
//!   lids but carried rigidly by the eye corners, and clipped to the opening between the lids
//!   (the warped sclera region) in every frame, so a raised lid uncovers white above the iris
//!   and a lowered one folds over it ([`Stroke::clip`]); teeth are clipped to the inner-lip
//!   opening. **Lid contact**: an eye whose lid opening falls below
//!   [`LID_CONTACT`]`.0` of its neutral opening is drawn closed: nothing of the eye shows and
//!   the lids close to [`CLOSED_OPENING`] of the neutral opening (hidden under the lid lines; an
//!   exactly zero opening would collapse the eye's warp); between that and
//!   [`LID_CONTACT`]`.1` the opening ramps linearly to its true value, above it is unchanged.
//!
//! β is dimensionless (the TPS centres and scales coordinates; see [`crate::tps`]).

use std::collections::BTreeMap;

use kurbo::{BezPath, Point, Rect, Vec2};

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::procrustes::{self, Similarity};
use crate::scene::Scene;
use crate::scheme::{Component, Scheme};
use crate::style::{Part, Stroke, Style, StyleInput};
use crate::template::Template;
use crate::tps::{self, Tps};

/// Default animation smoothing β per component: brows nearly rigid, the mouth free.
pub fn default_betas() -> BTreeMap<Component, f64> {
    BTreeMap::from([
        (Component::BrowL, 2.0),
        (Component::BrowR, 2.0),
        (Component::EyeL, 0.02),
        (Component::EyeR, 0.02),
        (Component::Nose, 0.5),
        (Component::Mouth, 0.001),
        (Component::Contour, 0.1),
    ])
}

/// Lid contact `(closed at or below, unchanged above)`: relative lid openings (frame opening /
/// neutral opening) at or below `.0` are drawn closed, between the two ramp linearly from
/// [`CLOSED_OPENING`] to `.1`, above `.1` are kept. A nearly closed eye reads (and is drawn)
/// as closed.
pub const LID_CONTACT: (f64, f64) = (0.2, 0.6);

/// The relative lid opening of an eye drawn closed: the lid lines cover it, and the eye's warp
/// keeps a non-degenerate region (its Jacobian stays positive).
pub const CLOSED_OPENING: f64 = 0.1;

/// Smoothing of the fitting TPS for the parts that follow the head rigidly (hair, ears, neck).
pub const RIGID_FIT_BETA: f64 = 5.0;

/// Weights of the components in template selection.
fn selection_weight(c: Component) -> f64 {
    match c {
        Component::Contour => 3.0,
        Component::Mouth | Component::Nose => 1.0,
        _ => 0.75,
    }
}

/// Ranks templates by facial-geometry similarity to `face` (in `scheme`), best first.
/// Templates of another scheme are skipped. Returns `(template index, score)`.
pub fn rank_templates(templates: &[Template], face: &Shape, scheme: &Scheme) -> Vec<(usize, f64)> {
    let io = scheme.interocular(face).max(1e-9);
    let mut out: Vec<(usize, f64)> = templates
        .iter()
        .enumerate()
        .filter(|(_, t)| t.scheme == scheme.name && t.anchors.len() == face.len())
        .map(|(i, t)| {
            let aligned =
                procrustes::align(&t.anchors.points, &face.points).apply_shape(&t.anchors);
            let score = Component::ALL
                .iter()
                .map(|&c| {
                    let idx = scheme.indices(c);
                    selection_weight(c) * aligned.subset(&idx).mean_distance(&face.subset(&idx))
                        / io
                })
                .sum::<f64>();
            (i, score)
        })
        .collect();
    out.sort_by(|a, b| a.1.total_cmp(&b.1));
    out
}

/// Settings of a rig.
#[derive(Clone, Debug)]
pub struct RigSettings {
    /// Output width in pixels (height follows the template's aspect ratio).
    pub width: f64,
    /// Caricature factor `e` (1 = none).
    pub exaggeration: f64,
    /// Smoothing of the fitting TPS.
    pub fit_beta: f64,
    /// Per-component animation β overrides (after the template's and the style's).
    pub betas: BTreeMap<Component, f64>,
    /// The acting curve: per-component gains on each frame's motion from the neutral
    /// (1 when absent; see [`crate::style::Style::acting`]). Gains outside
    /// [`crate::style::ACTING_RANGE`] are an error.
    pub acting: BTreeMap<Component, f64>,
    /// Frontalisation: `None` = automatic (by the face's left/right imbalance), `Some(w)` =
    /// blend weight `w ∈ [0, 0.5]` of the mirrored face (see [`frontalise`]).
    pub frontalise: Option<f64>,
}

impl Default for RigSettings {
    fn default() -> Self {
        RigSettings {
            width: 512.0,
            exaggeration: 1.0,
            fit_beta: 0.0,
            betas: BTreeMap::new(),
            acting: BTreeMap::new(),
            frontalise: None,
        }
    }
}

/// One component's animation rig: its TPS factorisations for a ladder of β values.
#[derive(Clone, Debug)]
struct ComponentRig {
    component: Component,
    indices: Vec<usize>,
    open: bool,
    ribbon: f64,
    ladder: Vec<Tps>,
    region: Rect,
    split: Option<Box<LipSplit>>,
}

/// The mouth opens by *tearing* along the line where the lips meet, which no single smooth warp
/// can do. So the upper and the lower lip get a TPS each (both contain the mouth corners), and a
/// point is moved by a blend of the two: weight 0 (lower) on or below the lower inner lip,
/// 1 (upper) above a thin band over it (a quarter of the neutral lip gap), linear in the band.
#[derive(Clone, Debug)]
struct LipSplit {
    upper: ComponentRig,
    lower: ComponentRig,
    /// Fitted upper and lower inner-lip chains, corner to corner, sorted by x.
    upper_chain: Vec<Point>,
    lower_chain: Vec<Point>,
}

/// A frame's warp of one component.
enum FrameWarp {
    /// The component did not move: strokes are passed through unchanged.
    Identity,
    Single(tps::Warp),
    Split {
        upper: tps::Warp,
        lower: tps::Warp,
        upper_chain: Vec<Point>,
        lower_chain: Vec<Point>,
    },
}

impl FrameWarp {
    /// Warps a stroke; teeth are fixed to the skull, so they follow the upper lip only.
    fn warp_stroke(&self, s: &Stroke, tolerance: f64) -> BezPath {
        match self {
            FrameWarp::Split { upper, .. } if s.fill == Some(crate::style::FillClass::Teeth) => {
                upper.warp_path(&s.path, tolerance)
            }
            _ => self.warp_path(&s.path, tolerance),
        }
    }

    fn warp_path(&self, path: &BezPath, tolerance: f64) -> BezPath {
        match self {
            FrameWarp::Identity => path.clone(),
            FrameWarp::Single(w) => w.warp_path(path, tolerance),
            FrameWarp::Split {
                upper,
                lower,
                upper_chain,
                lower_chain,
            } => {
                let mut out = BezPath::new();
                kurbo::flatten(path, tolerance, |el| {
                    let map = |p: Point| {
                        let (yu, yl) = (chain_y(upper_chain, p.x), chain_y(lower_chain, p.x));
                        // Lines between the lips (the lip line) belong to the upper lip; only
                        // points on or under the lower inner lip follow the lower one.
                        let band = 0.25 * (yl - yu);
                        let w = if band > 1e-9 {
                            ((yl - p.y) / band).clamp(0.0, 1.0)
                        } else if p.y < yl {
                            1.0
                        } else {
                            0.0
                        };
                        upper.apply(p).lerp(lower.apply(p), 1.0 - w)
                    };
                    match el {
                        kurbo::PathEl::MoveTo(p) => out.move_to(map(p)),
                        kurbo::PathEl::LineTo(p) => out.line_to(map(p)),
                        kurbo::PathEl::ClosePath => out.close_path(),
                        _ => {}
                    }
                });
                out
            }
        }
    }
}

/// The y of a polyline (sorted by x) at `x`, clamped at its ends.
fn chain_y(chain: &[Point], x: f64) -> f64 {
    match chain.iter().position(|p| p.x >= x) {
        None => chain.last().map_or(0.0, |p| p.y),
        Some(0) => chain[0].y,
        Some(i) => {
            let (a, b) = (chain[i - 1], chain[i]);
            let t = if b.x > a.x {
                (x - a.x) / (b.x - a.x)
            } else {
                0.0
            };
            a.y + t * (b.y - a.y)
        }
    }
}

/// Splits a closed curve at its leftmost and rightmost points into (upper, lower) chains,
/// both including the two corners.
fn split_closed(curve: &[usize], anchors: &Shape) -> (Vec<usize>, Vec<usize>) {
    let x = |i: usize| anchors.points[curve[i]].x;
    let n = curve.len();
    let l = (0..n).min_by(|&a, &b| x(a).total_cmp(&x(b))).unwrap_or(0);
    let r = (0..n).max_by(|&a, &b| x(a).total_cmp(&x(b))).unwrap_or(0);
    let walk = |from: usize, to: usize| {
        let mut v = vec![curve[from]];
        let mut i = from;
        while i != to {
            i = (i + 1) % n;
            v.push(curve[i]);
        }
        v
    };
    let (a, b) = (walk(l, r), walk(r, l));
    let mean_y = |v: &[usize]| v.iter().map(|&i| anchors.points[i].y).sum::<f64>() / v.len() as f64;
    if mean_y(&a) <= mean_y(&b) {
        (a, b)
    } else {
        (b, a)
    }
}

/// A template fitted to one face, ready to draw frames.
#[derive(Clone, Debug)]
pub struct Rig {
    template: Template,
    scheme: Scheme,
    face_to_template: Similarity,
    /// The face in the template's frame (before caricature and lip opening).
    face_t: Shape,
    fitted_anchors: Shape,
    fitted_strokes: Vec<Stroke>,
    comps: Vec<ComponentRig>,
    to_canvas: f64,
    canvas: (f64, f64),
    tolerance: f64,
    /// Lids of each eye component (from its closed curve).
    eyes: Vec<EyeLids>,
    /// Acting gain of each landmark (its component's).
    gains: Vec<f64>,
}

/// One eye's lids: `(upper, lower)` landmark pairs facing each other, and the two corners.
#[derive(Clone, Debug)]
struct EyeLids {
    component: Component,
    pairs: Vec<(usize, usize)>,
    corners: [usize; 2],
}

impl EyeLids {
    /// The lids of an eye component whose first curve is closed (pairs matched by x order).
    fn of(c: Component, scheme: &Scheme, anchors: &Shape) -> Option<EyeLids> {
        let curve = scheme.component(c).curves.first().filter(|k| k.closed)?;
        if curve.points.len() < 4 {
            return None;
        }
        let (up, low) = split_closed(&curve.points, anchors);
        let inner = |v: &[usize]| {
            let mut v: Vec<usize> = v[1..v.len() - 1].to_vec();
            v.sort_by(|&a, &b| anchors.points[a].x.total_cmp(&anchors.points[b].x));
            v
        };
        let (iu, il) = (inner(&up), inner(&low));
        if iu.is_empty() || iu.len() != il.len() {
            return None;
        }
        Some(EyeLids {
            component: c,
            pairs: iu.into_iter().zip(il).collect(),
            corners: [up[0], up[up.len() - 1]],
        })
    }

    /// Sum of the lid openings (lower − upper, in y) of a shape.
    fn opening(&self, s: &Shape) -> f64 {
        self.pairs
            .iter()
            .map(|&(u, l)| s.points[l].y - s.points[u].y)
            .sum()
    }
}

/// A one-point path (to warp a single point through a [`FrameWarp`]).
fn root_path(p: Point) -> BezPath {
    let mut b = BezPath::new();
    b.move_to(p);
    b
}

/// The drawn relative opening for a true relative opening `r` ([`LID_CONTACT`]).
pub fn lid_contact(r: f64) -> f64 {
    let (lo, hi) = LID_CONTACT;
    if !r.is_finite() || r >= hi {
        r
    } else if r <= lo {
        CLOSED_OPENING
    } else {
        CLOSED_OPENING + (hi - CLOSED_OPENING) * (r - lo) / (hi - lo)
    }
}

/// True for the strokes that sit *behind* the lids: iris, pupil, glints (eye parts only).
fn behind_lids(s: &Stroke) -> bool {
    use crate::style::{FillClass as F, Role};
    matches!(s.part, Part::EyeL | Part::EyeR)
        && (matches!(s.fill, Some(F::Iris | F::Pupil)) || s.role == Role::Highlight)
}

/// True for the strokes that ride on the eye without being stretched by the lids: the socket
/// shading (it stays with the eyeball, the lids move over it) and lash-like details (short open
/// eye details, shorter than a third of the eye's width: carried whole by their root).
fn eye_rider(s: &Stroke, eye_width: f64) -> Option<Rider> {
    use crate::style::Role;
    if !matches!(s.part, Part::EyeL | Part::EyeR) {
        return None;
    }
    match s.role {
        Role::Shading => Some(Rider::Eyeball),
        Role::Detail if !s.closed && kurbo::Shape::perimeter(&s.path, 0.1) < eye_width / 3.0 => {
            Some(Rider::Root)
        }
        _ => None,
    }
}

/// How an [`eye_rider`] stroke moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Rider {
    /// Rigidly with the eye corners (like the iris).
    Eyeball,
    /// Rigidly by the warp of its end nearest the eye's centre (a lash's root on the lid).
    Root,
}

/// True for the region strokes that are the opening itself (the white of the eye).
fn is_sclera(s: &Stroke) -> bool {
    matches!(s.part, Part::EyeL | Part::EyeR) && s.fill == Some(crate::style::FillClass::Sclera)
}

/// Id prefix of nose-wrinkle strokes: hidden at rest, shown as the nose wrinkles (AU9).
const NOSE_WRINKLE_PREFIX: &str = "nose_wrinkle";
/// Rise of the nostrils towards the inner eye corners (in eye-corner distances) at which
/// nose wrinkles start to show, and at which they are fully drawn. A smile or a snarl lifts
/// the nostrils by less than the first (≈ 0.02); a wrinkled nose of disgust by ≈ 0.07.
const NOSE_WRINKLE_RANGE: (f64, f64) = (0.03, 0.06);

/// How far the nose is wrinkled in `target` against `neutral`, in [0, 1] (see
/// [`NOSE_WRINKLE_RANGE`]); 0 when the scheme lacks the nostril or inner-eye-corner names.
fn nose_wrinkle(scheme: &Scheme, neutral: &Shape, target: &Shape) -> f64 {
    let names = [
        "nostril_r",
        "nostril_l",
        "inner_eye_corner_r",
        "inner_eye_corner_l",
    ];
    let Some(ix) = names
        .iter()
        .map(|n| scheme.named(n))
        .collect::<Option<Vec<usize>>>()
    else {
        return 0.0;
    };
    let io = scheme.interocular(neutral);
    if io.is_nan() || io <= 1e-9 {
        return 0.0;
    }
    let drop = |s: &Shape| {
        let p = |i: usize| s.points[ix[i]];
        let axis = p(3) - p(2);
        let n = Vec2::new(-axis.y, axis.x) / axis.hypot().max(1e-12);
        let nostrils = p(0).midpoint(p(1));
        (nostrils - p(2).midpoint(p(3))).dot(n)
    };
    let rise = (drop(neutral) - drop(target)) / io;
    let (lo, hi) = NOSE_WRINKLE_RANGE;
    let t = ((rise - lo) / (hi - lo)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Shows nose-wrinkle strokes by `amount` ∈ [0, 1]: hidden (an empty clip) at 0, growing
/// from their middle outwards (clipped to a centred band of their width) up to 1.
fn show_wrinkles(strokes: &mut [Stroke], amount: f64) {
    for s in strokes
        .iter_mut()
        .filter(|s| s.id.starts_with(NOSE_WRINKLE_PREFIX))
    {
        s.clip = Some(if amount <= 1e-3 {
            BezPath::new()
        } else {
            let b = kurbo::Shape::bounding_box(&s.path).inflate(s.width, s.width);
            let half = 0.5 * b.width() * amount;
            let c = b.center();
            kurbo::Shape::to_path(&Rect::new(c.x - half, b.y0, c.x + half, b.y1), 0.1)
        });
    }
}

/// Sets [`Stroke::clip`]: the eye strokes behind the lids to their eye's sclera region (or to
/// nothing for an eye in `closed`, which also hides the sclera), teeth to the mouth interior.
fn assign_clips(strokes: &mut [Stroke], closed: &[Part]) {
    use crate::style::FillClass as F;
    let region = |strokes: &[Stroke], part: Part, class: F| {
        strokes
            .iter()
            .find(|s| s.part == part && s.fill == Some(class) && s.role == crate::style::Role::Fill)
            .map(|s| s.path.clone())
    };
    let openings: Vec<(Part, Option<BezPath>)> = [Part::EyeL, Part::EyeR]
        .into_iter()
        .map(|p| (p, region(strokes, p, F::Sclera)))
        .collect();
    let mouth = region(strokes, Part::Mouth, F::MouthInterior);
    for s in strokes.iter_mut() {
        if closed.contains(&s.part) && (behind_lids(s) || is_sclera(s)) {
            s.clip = Some(BezPath::new());
        } else if behind_lids(s) {
            s.clip = openings
                .iter()
                .find(|(p, _)| *p == s.part)
                .and_then(|(_, c)| c.clone());
        } else if s.part == Part::Mouth && s.fill == Some(F::Teeth) {
            s.clip = mouth.clone();
        }
    }
}

impl Rig {
    /// Fits `template` to `face` (in the template's scheme, pixel coordinates).
    pub fn new(
        template: &Template,
        scheme: &Scheme,
        face: &Shape,
        settings: &RigSettings,
    ) -> Result<Rig> {
        if template.scheme != scheme.name {
            return Err(Error::invalid(
                format!(
                    "template `{}` is drawn for scheme `{}`, the face is in `{}`",
                    template.name, template.scheme, scheme.name
                ),
                "convert the face to the template's scheme first",
            ));
        }
        scheme.check_shape(face, "the face")?;
        if !(settings.width > 0.0 && settings.width.is_finite()) {
            return Err(Error::invalid(
                "output size must be positive",
                "give the `size` setting, e.g. 512",
            ));
        }
        let face_to_template = procrustes::align(&face.points, &template.anchors.points);
        let face_t = face_to_template.apply_shape(face);
        let weight = match settings.frontalise {
            Some(w) if (0.0..=0.5).contains(&w) => w,
            Some(w) => {
                return Err(Error::invalid_no_hint(format!(
                    "frontalisation weight {w} is not in [0, 0.5]"
                )))
            }
            None => auto_frontalise_weight(scheme, &face_t),
        };
        let mut target = frontalise(scheme, &face_t, weight);
        if settings.exaggeration != 1.0 {
            if !(settings.exaggeration > 0.0 && settings.exaggeration.is_finite()) {
                return Err(Error::invalid(
                    "the exaggeration factor must be positive",
                    "1 = none, 1.5 = strong",
                ));
            }
            let mean = if scheme.name == "ibug68" {
                crate::population::mean_face()
            } else {
                template.anchors.clone()
            };
            target = exaggerate(&mean, &target, settings.exaggeration);
        }
        keep_lip_gap(scheme, &template.anchors, &mut target);
        cap_lip_gap(scheme, &template.anchors, &mut target);
        let fit = Tps::new(&template.anchors.points, settings.fit_beta)?.fit(&target.points)?;
        let io = scheme.interocular(&template.anchors).max(1e-9);
        let tolerance = 1e-3 * io;
        let fitted_anchors = Shape::new(fit.warp_points(&template.anchors.points));
        // Hair, ears and neck are far from the anchors, where an exact TPS extrapolates wildly
        // for unusual (e.g. turned) faces: they get a strongly smoothed, nearly affine fit.
        let rigid_fit = Tps::new(&template.anchors.points, RIGID_FIT_BETA)?.fit(&target.points)?;
        let fitted_strokes = template
            .strokes
            .iter()
            .map(|s| {
                let warp = if s.part.component().is_some() {
                    &fit
                } else {
                    &rigid_fit
                };
                Stroke {
                    path: warp.warp_path(&s.path, tolerance),
                    ..s.clone()
                }
            })
            .collect();
        let betas = resolve_betas(template, &settings.betas);
        let comps = Component::ALL
            .iter()
            .map(|&c| ComponentRig::new(c, scheme, &fitted_anchors, betas[&c]))
            .collect::<Result<_>>()?;
        let vb = template.view_box;
        let to_canvas = settings.width / vb.width().max(1e-9);
        let eyes = [Component::EyeL, Component::EyeR]
            .into_iter()
            .filter_map(|c| EyeLids::of(c, scheme, &fitted_anchors))
            .collect();
        let mut gains = vec![1.0; fitted_anchors.len()];
        let (lo, hi) = crate::style::ACTING_RANGE;
        for (&c, &g) in &settings.acting {
            if !(g.is_finite() && (lo..=hi).contains(&g)) {
                return Err(Error::invalid(
                    format!("the acting gain of `{c}` is {g}, not a number from {lo} to {hi}"),
                    "1 = as performed, 1.5 = half as much again",
                ));
            }
            for i in scheme.indices(c) {
                if let Some(v) = gains.get_mut(i) {
                    *v = g;
                }
            }
        }
        Ok(Rig {
            template: template.clone(),
            scheme: scheme.clone(),
            face_to_template,
            face_t,
            fitted_anchors,
            fitted_strokes,
            comps,
            to_canvas,
            canvas: (settings.width, (vb.height() * to_canvas).round()),
            tolerance,
            eyes,
            gains,
        })
    }

    /// The template in use.
    pub fn template(&self) -> &Template {
        &self.template
    }

    /// Canvas size in pixels.
    pub fn canvas(&self) -> (f64, f64) {
        self.canvas
    }

    /// The face size on the canvas (outer-eye-corner distance in pixels).
    pub fn face_scale(&self) -> f64 {
        self.scheme.interocular(&self.fitted_anchors) * self.to_canvas
    }

    /// The fitted (neutral) strokes on the canvas.
    pub fn neutral_strokes(&self) -> Vec<Stroke> {
        let mut out: Vec<Stroke> = self
            .fitted_strokes
            .iter()
            .map(|s| self.to_canvas_stroke(s.clone()))
            .collect();
        assign_clips(&mut out, &[]);
        show_wrinkles(&mut out, 0.0);
        out
    }

    /// The strokes of one frame (frame landmarks in the face's pixel coordinates), on the canvas.
    pub fn frame_strokes(&self, frame: &Shape) -> Result<Vec<Stroke>> {
        self.scheme.check_shape(frame, "a frame")?;
        let (target, closed) = self.frame_target(frame);
        let head = procrustes::align_on(&self.fitted_anchors, &target, &self.scheme.stable);
        let mut warps = BTreeMap::new();
        for c in &self.comps {
            warps.insert(c.component, c.frame_warp(&self.fitted_anchors, &target)?);
        }
        // The eyeball is carried by the eye corners: what sits behind the lids moves rigidly.
        let eyeball = |c: Component| {
            self.eyes.iter().find(|e| e.component == c).map(|e| {
                let d = e
                    .corners
                    .iter()
                    .map(|&i| target.points[i] - self.fitted_anchors.points[i])
                    .fold(Vec2::ZERO, |a, b| a + b);
                kurbo::Affine::translate(d * 0.5)
            })
        };
        let eye_geometry = |c: Component| {
            self.eyes.iter().find(|e| e.component == c).map(|e| {
                let (a, b) = (
                    self.fitted_anchors.points[e.corners[0]],
                    self.fitted_anchors.points[e.corners[1]],
                );
                (a.midpoint(b), a.distance(b))
            })
        };
        let strokes = self.fitted_strokes.iter().map(|s| {
            let geometry = s.part.component().and_then(eye_geometry);
            let rider = geometry.and_then(|(_, w)| eye_rider(s, w));
            let path = match (s.part.component(), behind_lids(s), rider) {
                (Some(c), true, _) | (Some(c), _, Some(Rider::Eyeball)) if eyeball(c).is_some() => {
                    eyeball(c).unwrap_or_default() * s.path.clone()
                }
                (Some(c), _, Some(Rider::Root)) => {
                    let centre = geometry.map(|g| g.0).unwrap_or_default();
                    let ends: Vec<Point> = s
                        .path
                        .elements()
                        .iter()
                        .filter_map(|e| e.end_point())
                        .collect();
                    let root = ends
                        .first()
                        .into_iter()
                        .chain(ends.last())
                        .min_by(|a, b| a.distance(centre).total_cmp(&b.distance(centre)))
                        .copied()
                        .unwrap_or(centre);
                    let moved = warps[&c].warp_path(&root_path(root), self.tolerance);
                    let to = moved
                        .elements()
                        .first()
                        .and_then(|e| e.end_point())
                        .unwrap_or(root);
                    kurbo::Affine::translate(to - root) * s.path.clone()
                }
                (Some(c), _, _) => warps[&c].warp_stroke(s, self.tolerance),
                (None, _, _) => head.to_affine() * s.path.clone(),
            };
            self.to_canvas_stroke(Stroke { path, ..s.clone() })
        });
        let mut out: Vec<Stroke> = strokes.collect();
        assign_clips(&mut out, &closed);
        show_wrinkles(
            &mut out,
            nose_wrinkle(&self.scheme, &self.fitted_anchors, &target),
        );
        Ok(out)
    }

    /// The frame's motion from the neutral face, times the acting gain of each landmark's
    /// component, applied to the fitted anchors (which may be exaggerated or have the
    /// template's lip gap): a neutral frame reproduces the fit. Then
    /// lid contact ([`LID_CONTACT`]) on each eye; returns the parts of the eyes drawn closed.
    fn frame_target(&self, frame: &Shape) -> (Shape, Vec<Part>) {
        let moved = self.face_to_template.apply_shape(frame);
        let motion: Vec<Vec2> = moved
            .displacements_from(&self.face_t)
            .iter()
            .zip(&self.gains)
            .map(|(&d, &g)| d * g)
            .collect();
        let mut target = self.fitted_anchors.add_displacements(&motion);
        let mut closed = Vec::new();
        for e in &self.eyes {
            let neutral = e.opening(&self.fitted_anchors);
            if neutral <= 1e-9 {
                continue;
            }
            let r = e.opening(&target) / neutral;
            let drawn = lid_contact(r);
            if drawn == r {
                continue;
            }
            // Each lid pair's opening about its meeting point (the lower lid rises 15 % of the
            // way, the upper lid covers the rest, as in a blink): scaled while open, set to the
            // neutral pair's shape × CLOSED_OPENING when closed (the lids may have crossed).
            let shut = r <= LID_CONTACT.0;
            let k = if r > 0.0 { drawn / r } else { 0.0 };
            for &(u, l) in &e.pairs {
                let (pu, pl) = (target.points[u], target.points[l]);
                let m = pl.lerp(pu, 0.15);
                let (du, dl) = if shut {
                    let (nu, nl) = (self.fitted_anchors.points[u], self.fitted_anchors.points[l]);
                    let nm = nl.lerp(nu, 0.15);
                    ((nu - nm) * CLOSED_OPENING, (nl - nm) * CLOSED_OPENING)
                } else {
                    ((pu - m) * k, (pl - m) * k)
                };
                target.points[u] = m + du;
                target.points[l] = m + dl;
            }
            if shut {
                closed.push(match e.component {
                    Component::EyeL => Part::EyeL,
                    _ => Part::EyeR,
                });
            }
        }
        (target, closed)
    }

    /// For each component, the smallest Jacobian determinant of the warp used for `frame` over
    /// the component's region (for the mouth: the smaller of the two lip warps). Invariant
    /// checked by the tests: > 0, i.e. no stroke folds over.
    pub fn fold_report(&self, frame: &Shape) -> Result<Vec<(Component, f64)>> {
        self.scheme.check_shape(frame, "a frame")?;
        let (target, _) = self.frame_target(frame);
        let mut out = Vec::new();
        for c in &self.comps {
            let det =
                match c.frame_warp(&self.fitted_anchors, &target)? {
                    FrameWarp::Identity => 1.0,
                    FrameWarp::Single(w) => tps::min_jacobian_det(&w, c.region, 12),
                    FrameWarp::Split { upper, lower, .. } => {
                        let s = c.split.as_ref().expect("split warp comes from a split rig");
                        tps::min_jacobian_det(&upper, s.upper.region, 12)
                            .min(tps::min_jacobian_det(&lower, s.lower.region, 12))
                    }
                };
            out.push((c.component, det));
        }
        Ok(out)
    }

    /// For each stroke bound to a component, the smallest Jacobian determinant of that
    /// component's warp for `frame` over the stroke's own (fitted) bounding box — the fold guard
    /// of [`Self::fold_report`] extended to everything drawn, e.g. a beard or a moustache part
    /// reaching beyond the landmarks (for the split mouth: the smaller of the two lip warps).
    pub fn stroke_fold_report(&self, frame: &Shape) -> Result<Vec<(String, f64)>> {
        self.scheme.check_shape(frame, "a frame")?;
        let (target, _) = self.frame_target(frame);
        let mut warps = BTreeMap::new();
        for c in &self.comps {
            warps.insert(c.component, c.frame_warp(&self.fitted_anchors, &target)?);
        }
        let mut out = Vec::new();
        for s in &self.fitted_strokes {
            let Some(c) = s.part.component() else {
                continue;
            };
            let b = kurbo::Shape::bounding_box(&s.path);
            let det = match &warps[&c] {
                FrameWarp::Identity => 1.0,
                FrameWarp::Single(w) => tps::min_jacobian_det(w, b, 8),
                FrameWarp::Split {
                    upper,
                    lower,
                    upper_chain,
                    lower_chain,
                } => {
                    // a stroke wholly above the lower lip only follows the upper warp, one
                    // wholly under the upper lip only the lower one
                    let top = |c: &[Point]| c.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
                    let bottom =
                        |c: &[Point]| c.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max);
                    let u = tps::min_jacobian_det(upper, b, 8);
                    let l = tps::min_jacobian_det(lower, b, 8);
                    if b.y1 < top(lower_chain) {
                        u
                    } else if b.y0 > bottom(upper_chain) {
                        l
                    } else {
                        u.min(l)
                    }
                }
            };
            out.push((s.id.clone(), det));
        }
        Ok(out)
    }

    fn to_canvas_stroke(&self, s: Stroke) -> Stroke {
        let vb = self.template.view_box;
        let a =
            kurbo::Affine::scale(self.to_canvas) * kurbo::Affine::translate(-vb.origin().to_vec2());
        Stroke {
            path: a * s.path,
            width: s.width * self.to_canvas,
            ..s
        }
    }

    /// Renders one frame with a style.
    pub fn render(
        &self,
        style: &dyn Style,
        strokes: &[Stroke],
        frame: usize,
        seed: u64,
        options: &str,
    ) -> Result<Scene> {
        let input = StyleInput {
            strokes,
            width: self.canvas.0,
            height: self.canvas.1,
            face_scale: self.face_scale(),
            palette: &self.template.palette,
            seed,
            frame,
            options,
        };
        Ok(style.render(&input)?)
    }
}

/// Blends a face with its mirror image: `(1 − w) x + w M(x)`, where `M(x)` is the face
/// reflected about its vertical axis, with mirror pairs swapped (the scheme's `mirror` list),
/// and aligned back onto `x` by a similarity. `w = 0.5` gives the symmetric face. Templates are
/// drawn frontal; a turned head (one half of the face narrower than the other) otherwise makes
/// a lopsided drawing. Schemes without mirror pairs are returned unchanged.
pub fn frontalise(scheme: &Scheme, face: &Shape, w: f64) -> Shape {
    if w <= 0.0 || scheme.mirror.is_empty() {
        return face.clone();
    }
    let mut partner: Vec<usize> = (0..face.len()).collect();
    for &(i, j) in &scheme.mirror {
        partner[i] = j;
        partner[j] = i;
    }
    let reflected = Shape::new(
        partner
            .iter()
            .map(|&j| Point::new(-face.points[j].x, face.points[j].y))
            .collect(),
    );
    let mirrored = procrustes::align(&reflected.points, &face.points).apply_shape(&reflected);
    Shape::new(
        face.points
            .iter()
            .zip(&mirrored.points)
            .map(|(&p, &m)| p.lerp(m, w))
            .collect(),
    )
}

/// The automatic frontalisation weight: 0 for a balanced face, rising to 0.5 (symmetric) as
/// the ratio of the two half-widths (jaw ends to the nose bridge) departs from 1:
/// `w = 0.5 · clamp((|ln(L/R)| − 0.05) / 0.35, 0, 1)`.
fn auto_frontalise_weight(scheme: &Scheme, face: &Shape) -> f64 {
    let (Some(l), Some(r), Some(n)) = (
        scheme.named("jaw_l"),
        scheme.named("jaw_r"),
        scheme.named("nose_bridge"),
    ) else {
        return 0.0;
    };
    let (dl, dr) = (
        face.points[l].distance(face.points[n]),
        face.points[r].distance(face.points[n]),
    );
    if dl <= 0.0 || dr <= 0.0 {
        return 0.0;
    }
    0.5 * (((dl / dr).ln().abs() - 0.05) / 0.35).clamp(0.0, 1.0)
}

/// Keeps at least the template's own inner-lip gap in the fitting target: a face annotated with
/// a fully closed mouth (coincident inner-lip points, e.g. converted from IMM) would otherwise
/// squash the drawn mouth interior to nothing and leave the animation no room to open it.
fn keep_lip_gap(scheme: &Scheme, anchors: &Shape, target: &mut Shape) {
    let def = scheme.component(Component::Mouth);
    let Some(inner) = def
        .curves
        .last()
        .filter(|c| c.closed && c.points.len() >= 4 && def.curves.len() >= 2)
    else {
        return;
    };
    let (up, low) = split_closed(&inner.points, anchors);
    let chain = |s: &Shape, v: &[usize]| {
        let mut p: Vec<Point> = v.iter().map(|&i| s.points[i]).collect();
        p.sort_by(|a, b| a.x.total_cmp(&b.x));
        p
    };
    let (tu, tl) = (chain(anchors, &up), chain(anchors, &low));
    let (fu, fl) = (chain(target, &up), chain(target, &low));
    let corners = [up[0], up[up.len() - 1]];
    let gap_t = |x: f64| chain_y(&tl, x) - chain_y(&tu, x);
    let original = target.clone();
    for &i in up.iter().chain(&low).filter(|i| !corners.contains(i)) {
        let p = original.points[i];
        let deficit = gap_t(p.x) - (chain_y(&fl, p.x) - chain_y(&fu, p.x));
        if deficit > 0.0 {
            let dir = if up.contains(&i) { -0.5 } else { 0.5 };
            target.points[i].y += dir * deficit;
        }
    }
}

/// Closes a parted mouth to the template's own inner-lip gap in the fitting target: the fit is
/// one smooth warp, which cannot tear the lips apart, so a face photographed with parted lips
/// (a smile showing teeth) made it ripple between the lip points (a zigzag lip edge). Each lip
/// (outer and inner points, not the corners) moves by half the excess gap at its x, the upper
/// down, the lower up. The mouth's frame warps, which split the lips, open it again where a
/// frame asks (the per-frame target keeps the face's own mouth).
fn cap_lip_gap(scheme: &Scheme, anchors: &Shape, target: &mut Shape) {
    let def = scheme.component(Component::Mouth);
    if def.curves.len() < 2 || !def.curves.iter().all(|c| c.closed && c.points.len() >= 4) {
        return;
    }
    let (iu, il) = split_closed(&def.curves[def.curves.len() - 1].points, anchors);
    let (ou, ol) = split_closed(&def.curves[0].points, anchors);
    let chain = |s: &Shape, v: &[usize]| {
        let mut p: Vec<Point> = v.iter().map(|&i| s.points[i]).collect();
        p.sort_by(|a, b| a.x.total_cmp(&b.x));
        p
    };
    let (tu, tl) = (chain(anchors, &iu), chain(anchors, &il));
    let (fu, fl) = (chain(target, &iu), chain(target, &il));
    let corners = [iu[0], iu[iu.len() - 1], ou[0], ou[ou.len() - 1]];
    let original = target.clone();
    let excess = |x: f64| {
        let face = chain_y(&fl, x) - chain_y(&fu, x);
        let template = chain_y(&tl, x) - chain_y(&tu, x);
        (face - template.max(0.0)).max(0.0)
    };
    let mut moved = std::collections::BTreeSet::new();
    for (lip, dir) in [(iu.iter().chain(&ou), 0.5), (il.iter().chain(&ol), -0.5)] {
        for &i in lip.filter(|i| !corners.contains(i)) {
            if moved.insert(i) {
                let p = original.points[i];
                target.points[i].y += dir * excess(p.x);
            }
        }
    }
}

/// Template betas over the defaults, then explicit overrides.
fn resolve_betas(
    template: &Template,
    overrides: &BTreeMap<Component, f64>,
) -> BTreeMap<Component, f64> {
    let mut b = default_betas();
    b.extend(template.betas.iter().map(|(&c, &v)| (c, v)));
    b.extend(overrides.iter().map(|(&c, &v)| (c, v)));
    b
}

/// Caricature: each point moved away from the (aligned) reference by factor `e`.
fn exaggerate(reference: &Shape, face: &Shape, e: f64) -> Shape {
    let r = procrustes::align(&reference.points, &face.points).apply_shape(reference);
    Shape::new(
        face.points
            .iter()
            .zip(&r.points)
            .map(|(&p, &m)| m + (p - m) * e)
            .collect(),
    )
}

impl ComponentRig {
    fn new(c: Component, scheme: &Scheme, anchors: &Shape, beta: f64) -> Result<ComponentRig> {
        if !(beta >= 0.0 && beta.is_finite()) {
            return Err(Error::invalid_no_hint(format!(
                "β of `{c}` must be ≥ 0, got {beta}"
            )));
        }
        let def = scheme.component(c);
        let open = def.curves.iter().all(|k| !k.closed);
        let mut rig = ComponentRig::from_indices(c, def.indices(), open, anchors, beta)?;
        if c == Component::Mouth
            && def.curves.len() >= 2
            && def.curves.iter().all(|k| k.closed && k.points.len() >= 4)
        {
            let (ou, ol) = split_closed(&def.curves[0].points, anchors);
            let (iu, il) = split_closed(&def.curves[def.curves.len() - 1].points, anchors);
            let chain = |v: &[usize]| {
                let mut p: Vec<Point> = v.iter().map(|&i| anchors.points[i]).collect();
                p.sort_by(|a, b| a.x.total_cmp(&b.x));
                p
            };
            let (upper_chain, lower_chain) = (chain(&iu), chain(&il));
            let upper = ComponentRig::from_indices(c, [ou, iu].concat(), false, anchors, beta)?;
            let lower = ComponentRig::from_indices(c, [ol, il].concat(), false, anchors, beta)?;
            rig.split = Some(Box::new(LipSplit {
                upper,
                lower,
                upper_chain,
                lower_chain,
            }));
        }
        Ok(rig)
    }

    fn from_indices(
        c: Component,
        indices: Vec<usize>,
        open: bool,
        anchors: &Shape,
        beta: f64,
    ) -> Result<ComponentRig> {
        let part = anchors.subset(&indices);
        let region = part.bounds().unwrap_or_default();
        let ribbon = 0.25 * region.width().max(region.height()).max(1e-6);
        let sources = if open {
            ribbon_points(&part, &normals(&part), ribbon)
        } else {
            part.points.clone()
        };
        let n_real = indices.len();
        let ladder = (0..5)
            .map(|k| {
                let b = beta.max(1e-6) * 8f64.powi(k);
                let betas: Vec<f64> = (0..sources.len())
                    .map(|i| if i < n_real { b } else { b * 0.1 })
                    .collect();
                Tps::with_betas(&sources, &betas)
            })
            .collect::<Result<_>>()?;
        let region = region.inflate(ribbon, ribbon);
        Ok(ComponentRig {
            component: c,
            indices,
            open,
            ribbon,
            ladder,
            region,
            split: None,
        })
    }

    /// The frame warp: the split lip warps for a mouth with an inner lip, else [`Self::warp`].
    fn frame_warp(&self, fitted: &Shape, target: &Shape) -> Result<FrameWarp> {
        let still = self
            .indices
            .iter()
            .all(|&i| (target.points[i] - fitted.points[i]).hypot() <= 1e-9 * (1.0 + self.ribbon));
        if still {
            return Ok(FrameWarp::Identity);
        }
        match &self.split {
            None => Ok(FrameWarp::Single(self.warp(fitted, target)?)),
            Some(s) => Ok(FrameWarp::Split {
                upper: s.upper.warp(fitted, target)?,
                lower: s.lower.warp(fitted, target)?,
                upper_chain: s.upper_chain.clone(),
                lower_chain: s.lower_chain.clone(),
            }),
        }
    }

    /// The component's warp for a frame: the least-smoothed β on the ladder that does not fold.
    fn warp(&self, fitted: &Shape, target: &Shape) -> Result<tps::Warp> {
        let src = fitted.subset(&self.indices);
        let dst = target.subset(&self.indices);
        let targets = if self.open {
            let scale = procrustes::align(&src.points, &dst.points).scale();
            ribbon_points(&dst, &normals(&dst), self.ribbon * scale)
        } else {
            dst.points.clone()
        };
        let mut last = None;
        for t in &self.ladder {
            let w = t.fit(&targets)?;
            if tps::min_jacobian_det(&w, self.region, 12) > 0.0 {
                return Ok(w);
            }
            last = Some(w);
        }
        last.ok_or_else(|| Error::Numerical("empty β ladder".into()))
    }
}

/// Unit normals of a point row (central differences).
fn normals(s: &Shape) -> Vec<Vec2> {
    let n = s.points.len();
    (0..n)
        .map(|i| {
            let a = s.points[i.saturating_sub(1)];
            let b = s.points[(i + 1).min(n - 1)];
            let t = b - a;
            let len = t.hypot();
            if len > 0.0 {
                Vec2::new(-t.y / len, t.x / len)
            } else {
                Vec2::new(0.0, 1.0)
            }
        })
        .collect()
}

/// The points, followed by their offsets `p ± h n` (the ribbon).
fn ribbon_points(s: &Shape, normals: &[Vec2], h: f64) -> Vec<Point> {
    let mut out = s.points.clone();
    out.extend(s.points.iter().zip(normals).map(|(&p, &n)| p + n * h));
    out.extend(s.points.iter().zip(normals).map(|(&p, &n)| p - n * h));
    out
}
