//! Landmark schemes as data: which point is which, grouped into the seven facial components.
//!
//! A scheme is a RON file (see `core/schemes/ibug68.ron`). Users add schemes by writing a file;
//! the builtin ones are compiled in. Left/right in component and point names are the
//! **subject's own** sides: `eye_l` appears on the image's right.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use kurbo::Point;

use crate::diagnostic::Diagnostic;
use crate::error::{Error, Result};
use crate::geometry::Shape;

pub use facetoon_sdk::Component;

/// One curve of a component: point indices in drawing order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Curve {
    /// Indices into the scheme's points, in drawing order.
    pub points: Vec<usize>,
    /// True when the curve closes on itself (eyes, lips).
    pub closed: bool,
}

/// The curves of one component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentDef {
    /// Which component.
    pub component: Component,
    /// Its curves (one or more).
    pub curves: Vec<Curve>,
}

impl ComponentDef {
    /// The component's point indices: the curves' points, concatenated, each index once.
    pub fn indices(&self) -> Vec<usize> {
        let mut out = Vec::new();
        for c in &self.curves {
            for &i in &c.points {
                if !out.contains(&i) {
                    out.push(i);
                }
            }
        }
        out
    }
}

/// A landmark scheme. Invariants (checked by [`Scheme::validate`]): `1 ≤ size ≤`
/// [`crate::limits::MAX_SCHEME_POINTS`]; every index is `< size`; each of the seven components
/// appears exactly once; every curve has at least one point (three when closed); every point
/// lies on a curve of exactly one component; names map to valid indices. Unknown keys in a
/// scheme file are errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename = "Scheme", deny_unknown_fields)]
pub struct Scheme {
    /// Short name (`ibug68`, `imm58`).
    pub name: String,
    /// One line on what the scheme is.
    #[serde(default)]
    pub description: String,
    /// Number of points.
    pub size: usize,
    /// The seven components.
    pub components: Vec<ComponentDef>,
    /// Mirror pairs `(i, j)`: point `i` of a face is point `j` of its mirror image.
    #[serde(default)]
    pub mirror: Vec<(usize, usize)>,
    /// Points that move little with expression, used for alignment between frames.
    #[serde(default)]
    pub stable: Vec<usize>,
    /// Shared-vocabulary names of points (see [`VOCABULARY`]) → index.
    #[serde(default)]
    pub names: BTreeMap<String, usize>,
    /// The scheme's mean face, one `(x, y)` per point in a unit frame (y down; any scale):
    /// what `lint` checks mirror pairs and stable points against. Optional: when absent, the
    /// named points take their positions from the ibug68 mean face (see
    /// [`Scheme::mean_positions`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean: Option<Vec<(f64, f64)>>,
}

/// The shared point vocabulary: names that let faces in different schemes be compared on the
/// points they share. Left/right are the subject's own. Eye corners (`outer_`/`inner_eye_corner_*`),
/// pupils, brow ends, the nose (bridge top = nasion, tip, nostrils, subnasale), mouth corners and
/// lip midpoints (outer and inner), the jaw ends at ear level and the chin, temples (at the outer
/// end of the brow, on the face's outline), cheek points (the outline at the level of the nose
/// tip) and ear lobes.
pub const VOCABULARY: &[&str] = &[
    "jaw_l",
    "jaw_r",
    "chin",
    "brow_outer_l",
    "brow_inner_l",
    "brow_outer_r",
    "brow_inner_r",
    "nose_bridge",
    "nose_tip",
    "nostril_l",
    "nostril_r",
    "subnasale",
    "outer_eye_corner_l",
    "inner_eye_corner_l",
    "outer_eye_corner_r",
    "inner_eye_corner_r",
    "pupil_l",
    "pupil_r",
    "mouth_corner_l",
    "mouth_corner_r",
    "upper_lip_top",
    "lower_lip_bottom",
    "upper_lip_inner",
    "lower_lip_inner",
    "temple_l",
    "temple_r",
    "cheek_l",
    "cheek_r",
    "ear_lobe_l",
    "ear_lobe_r",
];

/// The part of a scheme file a validation error is about.
#[derive(Clone, Copy, Debug)]
enum Where {
    Size,
    Components,
    /// The `i`-th entry of `components`.
    Component(usize),
    Mirror,
    Stable,
    Names,
    Mean,
}

impl Where {
    /// The 1-based line of that part in the (already parsed) text; 0 if it cannot be found.
    /// The values are borrowed from the text by `ron`, so their position is exact.
    fn line(self, text: &str) -> usize {
        use ron::value::RawValue;
        #[derive(Deserialize)]
        #[serde(rename = "Scheme")]
        struct Located<'a> {
            #[serde(borrow)]
            size: &'a RawValue,
            #[serde(borrow)]
            components: Vec<LocatedComponent<'a>>,
            #[serde(borrow, default)]
            mirror: Option<&'a RawValue>,
            #[serde(borrow, default)]
            stable: Option<&'a RawValue>,
            #[serde(borrow, default)]
            names: Option<&'a RawValue>,
            #[serde(borrow, default)]
            mean: Option<&'a RawValue>,
        }
        #[derive(Deserialize)]
        struct LocatedComponent<'a> {
            #[serde(borrow)]
            component: &'a RawValue,
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let Ok(l) = crate::ron_text::parse::<Located>(text, Path::new(""), "") else {
            return 0;
        };
        let raw = match self {
            Where::Size => Some(l.size),
            Where::Components => l.components.first().map(|c| c.component),
            Where::Component(i) => l.components.get(i).map(|c| c.component),
            Where::Mirror => l.mirror,
            Where::Stable => l.stable,
            Where::Names => l.names,
            Where::Mean => l.mean,
        };
        raw.map_or(0, |r| crate::ron_text::line_of(text, r.trim().get_ron()))
    }
}

const IBUG68: &str = include_str!("../schemes/ibug68.ron");

impl Scheme {
    /// Names of the builtin schemes.
    pub const BUILTIN: &'static [&'static str] = &["ibug68", "imm58"];

    /// A builtin scheme by name (`ibug68`, `imm58`).
    pub fn builtin(name: &str) -> Result<Scheme> {
        let text = match name {
            "ibug68" => IBUG68,
            "imm58" => builtin_imm58(),
            _ => {
                return Err(Error::invalid(
                    format!("unknown scheme `{name}`"),
                    format!(
                        "builtin schemes are {}; or give the path of a scheme .ron file",
                        Self::BUILTIN.join(", ")
                    ),
                ))
            }
        };
        Scheme::from_ron(text, Path::new(&format!("builtin:{name}")))
    }

    /// The default scheme, `ibug68`.
    pub fn ibug68() -> Scheme {
        Scheme::builtin("ibug68").expect("builtin ibug68 scheme is valid")
    }

    /// A builtin name or a path to a `.ron` file.
    pub fn resolve(name_or_path: &str) -> Result<Scheme> {
        if Self::BUILTIN.contains(&name_or_path) {
            Scheme::builtin(name_or_path)
        } else {
            Scheme::load(Path::new(name_or_path))
        }
    }

    /// Loads and validates a scheme file.
    pub fn load(path: &Path) -> Result<Scheme> {
        let text = crate::limits::read_text(path, crate::limits::FileKind::Scheme)?;
        Scheme::from_ron(&text, path)
    }

    /// Parses and validates scheme RON text; `origin` names it in errors.
    pub fn from_ron(text: &str, origin: &Path) -> Result<Scheme> {
        let scheme: Scheme = crate::ron_text::parse(
            text,
            origin,
            "see core/schemes/ibug68.ron for a complete example",
        )?;
        scheme.check().map_err(|(at, e)| match e {
            Error::Invalid { message, hint } => Error::Parse {
                file: origin.into(),
                line: Some(at.line(text)).filter(|&l| l > 0),
                message,
                hint,
            },
            other => other,
        })?;
        Ok(scheme)
    }

    /// Checks the invariants listed on [`Scheme`].
    pub fn validate(&self) -> Result<()> {
        self.check().map_err(|(_, e)| e)
    }

    /// [`Scheme::validate`], saying which part of the scheme is wrong (for line numbers).
    fn check(&self) -> std::result::Result<(), (Where, Error)> {
        let max = crate::limits::MAX_SCHEME_POINTS;
        if self.size == 0 || self.size > max {
            return Err((
                Where::Size,
                Error::invalid(
                    format!("scheme `{}` has size {}", self.name, self.size),
                    format!("`size` is the number of landmarks, from 1 to {max}"),
                ),
            ));
        }
        for c in Component::ALL {
            let n = self.components.iter().filter(|d| d.component == c).count();
            if n != 1 {
                let at = self.components.iter().rposition(|d| d.component == c);
                return Err((
                    at.map_or(Where::Components, Where::Component),
                    Error::invalid(
                        format!("scheme `{}` defines component `{c}` {n} times", self.name),
                        "every one of eye_l, eye_r, brow_l, brow_r, nose, mouth, contour must appear exactly once",
                    ),
                ));
            }
        }
        let bad = |i: usize| i >= self.size;
        for (di, d) in self.components.iter().enumerate() {
            for curve in &d.curves {
                if let Some(&i) = curve.points.iter().find(|&&i| bad(i)) {
                    return Err((
                        Where::Component(di),
                        Error::invalid(
                            format!(
                                "component `{}` uses point {i}, but the scheme has {} points",
                                d.component, self.size
                            ),
                            "indices are 0-based and must be below `size`",
                        ),
                    ));
                }
            }
        }
        let mut owner: Vec<Option<Component>> = vec![None; self.size];
        for (di, d) in self.components.iter().enumerate() {
            for (k, curve) in d.curves.iter().enumerate() {
                // A one-point open curve marks a component by a single landmark (small test
                // schemes do); a closed curve needs a triangle at least.
                let need = if curve.closed { 3 } else { 1 };
                if curve.points.len() < need {
                    return Err((
                        Where::Component(di),
                        Error::invalid(
                            format!(
                                "curve {k} of component `{}` has {} point{}",
                                d.component,
                                curve.points.len(),
                                if curve.points.len() == 1 { "" } else { "s" }
                            ),
                            format!(
                            "a{} curve needs at least {need} point{}; remove it or add its points",
                            if curve.closed { " closed" } else { "n open" },
                            if need == 1 { "" } else { "s" }
                        ),
                        ),
                    ));
                }
                for &i in &curve.points {
                    match owner[i] {
                        Some(o) if o != d.component => return Err((
                            Where::Component(di),
                            Error::invalid(
                                format!("point {i} belongs to both `{o}` and `{}`", d.component),
                                "every point belongs to one component; remove it from one of them",
                            ),
                        )),
                        _ => owner[i] = Some(d.component),
                    }
                }
            }
        }
        if let Some(i) = owner.iter().position(Option::is_none) {
            let n = owner.iter().filter(|o| o.is_none()).count();
            return Err((
                Where::Size,
                Error::invalid(
                    format!(
                        "point {i} is on no curve ({n} of the {} points are on none)",
                        self.size
                    ),
                    "list every point in a component's curve, or lower `size`",
                ),
            ));
        }
        for (&i, &j) in self.mirror.iter().map(|(a, b)| (a, b)) {
            if bad(i) || bad(j) {
                return Err((
                    Where::Mirror,
                    Error::invalid(
                        format!("mirror pair ({i}, {j}) is out of range"),
                        "indices are 0-based and must be below `size`",
                    ),
                ));
            }
        }
        if let Some(&i) = self.stable.iter().find(|&&i| bad(i)) {
            return Err((
                Where::Stable,
                Error::invalid(
                    format!("stable point {i} is out of range"),
                    "indices are 0-based and must be below `size`",
                ),
            ));
        }
        if let Some(mean) = &self.mean {
            if mean.len() != self.size {
                return Err((
                    Where::Mean,
                    Error::invalid(
                        format!(
                            "`mean` has {} points, the scheme has {}",
                            mean.len(),
                            self.size
                        ),
                        "give one (x, y) per point, in point order",
                    ),
                ));
            }
            if let Some(i) = mean
                .iter()
                .position(|p| !(p.0.is_finite() && p.1.is_finite()))
            {
                return Err((
                    Where::Mean,
                    Error::invalid(
                        format!("`mean` point {i} is not finite"),
                        "write finite numbers, e.g. (0.31, 0.42)",
                    ),
                ));
            }
        }
        for (name, &i) in &self.names {
            if !VOCABULARY.contains(&name.as_str()) {
                return Err((
                    Where::Names,
                    Error::invalid(
                        format!("point name `{name}` is not in the shared vocabulary"),
                        crate::ron_text::suggest(name, VOCABULARY, "name"),
                    ),
                ));
            }
            if bad(i) {
                return Err((
                    Where::Names,
                    Error::invalid(
                        format!("named point `{name}` = {i} is out of range"),
                        "indices are 0-based and must be below `size`",
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The definition of one component.
    pub fn component(&self, c: Component) -> &ComponentDef {
        self.components
            .iter()
            .find(|d| d.component == c)
            .expect("validated scheme has every component")
    }

    /// The point indices of one component (see [`ComponentDef::indices`]).
    pub fn indices(&self, c: Component) -> Vec<usize> {
        self.component(c).indices()
    }

    /// Index of a vocabulary-named point, if the scheme has it.
    pub fn named(&self, name: &str) -> Option<usize> {
        self.names.get(name).copied()
    }

    /// Checks that `shape` fits the scheme (point count, finite coordinates).
    pub fn check_shape(&self, shape: &Shape, what: &str) -> Result<()> {
        if shape.len() != self.size {
            return Err(Error::invalid(
                format!(
                    "{what} has {} points, but scheme `{}` has {}",
                    shape.len(),
                    self.name,
                    self.size
                ),
                "set the `scheme` setting to the scheme the landmarks were annotated in",
            ));
        }
        if !shape.is_finite() {
            return Err(Error::invalid_no_hint(format!(
                "{what} has non-finite coordinates"
            )));
        }
        Ok(())
    }

    /// Distance between the outer eye corners of `shape`: the normaliser of every error we
    /// report. Falls back to the bounding-box width when the scheme lacks those names.
    pub fn interocular(&self, shape: &Shape) -> f64 {
        match (
            self.named("outer_eye_corner_l"),
            self.named("outer_eye_corner_r"),
        ) {
            (Some(l), Some(r)) => shape.points[l].distance(shape.points[r]),
            _ => shape.bounds().map(|b| b.width()).unwrap_or(1.0),
        }
    }
}

impl Where {
    /// The diagnostic code of a validation error about this part.
    fn code(self) -> &'static str {
        match self {
            Where::Size => "S002",
            Where::Components | Where::Component(_) => "S003",
            Where::Mirror => "S004",
            Where::Stable => "S005",
            Where::Names => "S006",
            Where::Mean => "S007",
        }
    }
}

impl Scheme {
    /// Mean-face positions of the points: the scheme's own `mean` when given; for the builtin
    /// `ibug68` layout the bundled population's mean face; otherwise the named points take the
    /// position of the ibug68 point of the same vocabulary name, and other points are `None`.
    pub fn mean_positions(&self) -> Vec<Option<Point>> {
        if let Some(m) = &self.mean {
            return m.iter().map(|&(x, y)| Some(Point::new(x, y))).collect();
        }
        let ibug = Scheme::ibug68();
        let face = crate::population::mean_face();
        if self.size == ibug.size && self.names == ibug.names && self.components == ibug.components
        {
            return face.points.iter().copied().map(Some).collect();
        }
        let mut out = vec![None; self.size];
        for (name, &i) in &self.names {
            if let (Some(slot), Some(j)) = (out.get_mut(i), ibug.named(name)) {
                *slot = face.points.get(j).copied();
            }
        }
        out
    }
}

/// Every problem of the scheme file at `path`: read and syntax errors (S001) and the
/// validator's invariants (S002–S007), each with its line; then warnings for what validates
/// but would work badly: mirror pairs joining components that are not mirror images (S010)
/// or points that are not mirror images on the mean face (S011), too few stable points or all
/// in one component (S012), stable points on one line (S013); and a note (S014) naming the
/// points those geometric checks had to skip (no `mean` and no shared name).
pub fn lint(path: &Path) -> Vec<Diagnostic> {
    let text = match crate::limits::read_text(path, crate::limits::FileKind::Scheme) {
        Ok(t) => t,
        Err(e) => return vec![crate::diagnostic::from_error("S001", path, e)],
    };
    let s: Scheme = match crate::ron_text::parse(
        &text,
        path,
        "see core/schemes/ibug68.ron for a complete example",
    ) {
        Ok(s) => s,
        Err(e) => return vec![crate::diagnostic::from_error("S001", path, e)],
    };
    if let Err((at, e)) = s.check() {
        let mut d = crate::diagnostic::from_error(at.code(), path, e).at_line(at.line(&text));
        if let Where::Mirror = at {
            if let Some((i, j)) = s.mirror.iter().find(|p| p.0 >= s.size || p.1 >= s.size) {
                d = tuple_span(d, &text, *i, *j);
            }
        }
        return vec![d];
    }
    let mut out = Vec::new();
    let mirror_line = Where::Mirror.line(&text);
    let owner = |i: usize| {
        s.components
            .iter()
            .find(|d| d.indices().contains(&i))
            .map(|d| d.component)
    };
    let mirror_of = |c: Component| match c {
        Component::EyeL => Component::EyeR,
        Component::EyeR => Component::EyeL,
        Component::BrowL => Component::BrowR,
        Component::BrowR => Component::BrowL,
        other => other,
    };
    let mean = s.mean_positions();
    let known: Vec<Point> = mean.iter().flatten().copied().collect();
    let width = Shape::new(known.clone())
        .bounds()
        .map_or(0.0, |b| b.width().max(b.height()));
    // The mean face's vertical axis: the median x of the mirror pairs' midpoints.
    let mut mids: Vec<f64> = s
        .mirror
        .iter()
        .filter_map(|&(i, j)| Some((mean[i]?.x + mean[j]?.x) / 2.0))
        .collect();
    mids.sort_by(f64::total_cmp);
    let axis = mids.get(mids.len() / 2).copied();
    let mut skipped = std::collections::BTreeSet::new();
    for &(i, j) in &s.mirror {
        let (Some(a), Some(b)) = (owner(i), owner(j)) else {
            continue;
        };
        if mirror_of(a) != b {
            let d = Diagnostic::warning(
                "S010",
                path,
                format!(
                    "mirror pair ({i}, {j}) joins `{a}` and `{b}`, which are not mirror images"
                ),
            )
            .at_line(mirror_line)
            .with_help(format!("a point of `{a}` mirrors onto `{}`", mirror_of(a)));
            out.push(tuple_span(d, &text, i, j));
            continue;
        }
        let (Some(pi), Some(pj), Some(x0)) = (mean[i], mean[j], axis) else {
            skipped.extend([i, j].into_iter().filter(|&k| mean[k].is_none()));
            continue;
        };
        let off = Point::new(2.0 * x0 - pi.x, pi.y).distance(pj);
        if width > 0.0 && off > MIRROR_TOLERANCE * width {
            let d = Diagnostic::warning(
                "S011",
                path,
                format!(
                    "mirror pair ({i}, {j}) is not a mirror image on the mean face: point {i} mirrored lands {:.0} % of the face's width from point {j}",
                    100.0 * off / width
                ),
            )
            .at_line(mirror_line)
            .with_help("pair each point with its mirror image (the same landmark on the other side); check the indices against the mean face");
            out.push(tuple_span(d, &text, i, j));
        }
    }
    let stable_line = Where::Stable.line(&text);
    let stable_parts: std::collections::BTreeSet<Component> =
        s.stable.iter().filter_map(|&i| owner(i)).collect();
    if s.stable.len() < 3 || stable_parts.len() < 2 {
        out.push(
            Diagnostic::warning(
                "S012",
                path,
                format!(
                    "{} stable points in {} component(s): head motion cannot be removed reliably",
                    s.stable.len(),
                    stable_parts.len()
                ),
            )
            .at_line(stable_line)
            .with_help("list at least 3 points that expressions hardly move (eye corners, nose, jaw ends) in `stable`"),
        );
    } else {
        let pts: Vec<Point> = s.stable.iter().filter_map(|&i| mean[i]).collect();
        skipped.extend(s.stable.iter().copied().filter(|&i| mean[i].is_none()));
        if pts.len() >= 3 {
            let ratio = thickness(&pts);
            if ratio < COLLINEAR_STABLE {
                out.push(
                    Diagnostic::warning(
                        "S013",
                        path,
                        format!(
                            "the stable points lie on one line on the mean face (the set is {:.1} % as wide as it is long): head rotation cannot be told from expression",
                            100.0 * ratio
                        ),
                    )
                    .at_line(stable_line)
                    .with_help("add stable points off that line (e.g. the nose bridge or the jaw ends beside the eye corners)"),
                );
            }
        }
    }
    if !skipped.is_empty() {
        let list: Vec<String> = skipped.iter().map(|i| i.to_string()).collect();
        out.push(
            Diagnostic::note(
                "S014",
                path,
                format!(
                    "{} mirror or stable point(s) have no mean position and were not checked geometrically: {}",
                    list.len(),
                    list.join(", ")
                ),
            )
            .with_help("add `mean: [(x, y), ...]` (one per point) or give the points shared-vocabulary `names`"),
        );
    }
    out
}

/// Largest distance (× the mean face's size) between a point mirrored about the face's axis
/// and its mirror partner: beyond it a pair is reported (S011).
pub const MIRROR_TOLERANCE: f64 = 0.08;
/// Thickness (minor / major principal axis) below which the stable points count as collinear
/// (S013).
pub const COLLINEAR_STABLE: f64 = 0.05;

/// Minor over major principal axis of a point set (0 for points on one line).
fn thickness(pts: &[Point]) -> f64 {
    let c = crate::geometry::centroid(pts);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in pts {
        let (dx, dy) = (p.x - c.x, p.y - c.y);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    let tr = sxx + syy;
    let disc = ((sxx - syy).powi(2) / 4.0 + sxy * sxy).sqrt();
    let (l1, l2) = (tr / 2.0 + disc, (tr / 2.0 - disc).max(0.0));
    if l1 > 0.0 {
        (l2 / l1).sqrt()
    } else {
        0.0
    }
}

/// Marks the text `(i, j)` (any spacing) of the `mirror` list as the span, when found.
fn tuple_span(d: Diagnostic, text: &str, i: usize, j: usize) -> Diagnostic {
    let from = text.find("mirror").unwrap_or(0);
    let bytes = text.as_bytes();
    let mut k = from;
    while let Some(off) = text[k..].find('(') {
        let start = k + off;
        let end = text[start..].find(')').map(|e| start + e + 1);
        if let Some(end) = end {
            let inner: String = text[start + 1..end - 1]
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            if inner == format!("{i},{j}") {
                return d.with_span(text, start, end);
            }
        }
        k = start + 1;
        if k >= bytes.len() {
            break;
        }
    }
    d
}

fn builtin_imm58() -> &'static str {
    include_str!("../schemes/imm58.ron")
}

/// What is wrong with a face's geometry (see [`Scheme::check_face`]).
#[derive(Clone, Debug, PartialEq)]
pub enum FaceProblem {
    /// A coordinate is not finite or beyond [`crate::limits::MAX_COORD`].
    NonFinite,
    /// The whole face fits in less than [`MIN_FACE_SIZE`] pixels.
    Tiny(f64),
    /// Many points lie on top of each other (`n` of the points duplicate another one), or the
    /// two eyes coincide.
    Coincident(usize),
    /// The points lie (nearly) on one line: thickness / length of the point cloud.
    Collinear(f64),
    /// The face is mirrored: the subject's left eye is on the image's left.
    Mirrored,
    /// The face is upside down (turned by more than 90°; the angle in degrees).
    UpsideDown(f64),
}

/// Smallest face (bounding-box diagonal) accepted, in pixels.
pub const MIN_FACE_SIZE: f64 = 2.0;

impl std::fmt::Display for FaceProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FaceProblem::NonFinite => write!(
                f,
                "a coordinate is not a finite number of pixels within ±{}",
                crate::limits::MAX_COORD
            ),
            FaceProblem::Tiny(d) => write!(
                f,
                "the face is only {d:.3} pixels across (all points nearly at one place)"
            ),
            FaceProblem::Coincident(n) => write!(
                f,
                "{n} of the points lie exactly on top of other points (or the two eyes are at the same place)"
            ),
            FaceProblem::Collinear(r) => write!(
                f,
                "the points lie on one line (the face is {:.1} % as wide as it is long)",
                100.0 * r
            ),
            FaceProblem::Mirrored => write!(
                f,
                "the face is mirrored: the subject's left eye is on the image's left"
            ),
            FaceProblem::UpsideDown(a) => write!(
                f,
                "the face is upside down (turned by {a:.0}°: the mouth is above the eyes)"
            ),
        }
    }
}

impl FaceProblem {
    /// How to fix it, in the user's terms.
    pub fn hint(&self) -> &'static str {
        match self {
            FaceProblem::NonFinite => "coordinates are pixels; check the file for a typo",
            FaceProblem::Tiny(_) | FaceProblem::Coincident(_) | FaceProblem::Collinear(_) => {
                "this is not a face annotation; check that the right file (and the `scheme` setting) are given"
            }
            FaceProblem::Mirrored => {
                "if the photo was mirrored on purpose (a selfie), set the `allow_mirrored` setting; otherwise check the landmark order (the subject's left eye is on the image's right)"
            }
            FaceProblem::UpsideDown(_) => {
                "rotate the photo upright and annotate it again (y grows downwards in landmark files)"
            }
        }
    }
}

impl Scheme {
    /// Checks that `shape` (of this scheme's size) looks like a face the right way up:
    /// finite and bounded coordinates, not tiny, not mostly coincident points, not collinear,
    /// not mirrored (the subject's left eye, `eye_l`, on the image's right), not upside down.
    /// Frames and faces are checked the same way.
    pub fn check_face(&self, shape: &Shape) -> std::result::Result<(), FaceProblem> {
        let pts = &shape.points;
        if pts
            .iter()
            .any(|p| !crate::limits::check_coord(p.x) || !crate::limits::check_coord(p.y))
        {
            return Err(FaceProblem::NonFinite);
        }
        let Some(b) = shape.bounds() else {
            return Ok(());
        };
        let diag = (b.width().powi(2) + b.height().powi(2)).sqrt();
        if diag < MIN_FACE_SIZE {
            return Err(FaceProblem::Tiny(diag));
        }
        // Duplicates: a closed mouth's inner lips may coincide in pairs; most points may not.
        let mut sorted: Vec<(f64, f64)> = pts.iter().map(|p| (p.x, p.y)).collect();
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let dups = sorted.windows(2).filter(|w| w[0] == w[1]).count();
        if dups * 3 > pts.len() {
            return Err(FaceProblem::Coincident(dups));
        }
        // Thickness of the point cloud: the ratio of its principal axes.
        let c = shape.centroid();
        let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
        for p in pts {
            let (dx, dy) = (p.x - c.x, p.y - c.y);
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        let tr = sxx + syy;
        let det = sxx * syy - sxy * sxy;
        let disc = ((tr * tr / 4.0) - det).max(0.0).sqrt();
        let (l1, l2) = (tr / 2.0 + disc, (tr / 2.0 - disc).max(0.0));
        let ratio = if l1 > 0.0 { (l2 / l1).sqrt() } else { 0.0 };
        if ratio < 0.05 {
            return Err(FaceProblem::Collinear(ratio));
        }
        // Orientation from the eyes and the mouth (component centroids).
        let centre = |c: Component| {
            let idx = self.indices(c);
            (!idx.is_empty()).then(|| shape.subset(&idx).centroid())
        };
        let (Some(el), Some(er), Some(m)) = (
            centre(Component::EyeL),
            centre(Component::EyeR),
            centre(Component::Mouth),
        ) else {
            return Ok(());
        };
        let e = el - er;
        if e.hypot() < 1e-3 * diag {
            return Err(FaceProblem::Coincident(dups.max(1)));
        }
        let down = m - el.midpoint(er);
        let cross = e.x * down.y - e.y * down.x;
        if cross < 0.0 {
            return Err(FaceProblem::Mirrored);
        }
        let angle = e.y.atan2(e.x).to_degrees();
        if angle.abs() > 90.0 {
            return Err(FaceProblem::UpsideDown(angle.abs()));
        }
        Ok(())
    }

    /// The mirror image's labelling of `shape`: point `i` takes the position of its mirror
    /// partner (see [`Scheme::mirror`]), so a face annotated on a mirrored photo becomes a
    /// correctly labelled face of the person as seen. Errors when the scheme has no mirror
    /// pairs.
    pub fn relabel_mirrored(&self, shape: &Shape) -> Result<Shape> {
        if self.mirror.is_empty() {
            return Err(Error::invalid(
                format!("scheme `{}` has no mirror pairs", self.name),
                "add `mirror: [(i, j), ...]` to the scheme to use the `allow_mirrored` setting",
            ));
        }
        let mut out = shape.clone();
        for &(i, j) in &self.mirror {
            if i < shape.len() && j < shape.len() {
                out.points[i] = shape.points[j];
                out.points[j] = shape.points[i];
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod face_tests {
    use super::*;
    use kurbo::{Affine, Point};

    fn sample() -> Shape {
        crate::population::sample_face()
    }

    #[test]
    fn the_sample_face_and_a_tilted_one_pass() {
        let s = Scheme::ibug68();
        assert_eq!(s.check_face(&sample()), Ok(()));
        let c = sample().centroid();
        let tilt = Affine::translate(c.to_vec2())
            * Affine::rotate(30f64.to_radians())
            * Affine::translate(-c.to_vec2());
        assert_eq!(s.check_face(&sample().transformed(tilt)), Ok(()));
    }

    #[test]
    fn broken_geometry_is_named() {
        let s = Scheme::ibug68();
        let f = sample();
        let c = f.centroid();
        let mirror = Affine::new([-1.0, 0.0, 0.0, 1.0, 2.0 * c.x, 0.0]);
        assert_eq!(
            s.check_face(&f.transformed(mirror)),
            Err(FaceProblem::Mirrored)
        );
        // Flipped vertically = mirrored and turned: reported as mirrored.
        let vflip = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, 2.0 * c.y]);
        assert_eq!(
            s.check_face(&f.transformed(vflip)),
            Err(FaceProblem::Mirrored)
        );
        let turn = Affine::translate(c.to_vec2())
            * Affine::rotate(std::f64::consts::PI)
            * Affine::translate(-c.to_vec2());
        assert!(matches!(
            s.check_face(&f.transformed(turn)),
            Err(FaceProblem::UpsideDown(a)) if (a - 180.0).abs() < 5.0
        ));
        let same = Shape::new(vec![Point::new(10.0, 10.0); 68]);
        assert!(matches!(s.check_face(&same), Err(FaceProblem::Tiny(_))));
        let line = Shape::new(
            (0..68)
                .map(|i| Point::new(i as f64, 2.0 * i as f64))
                .collect(),
        );
        assert!(matches!(
            s.check_face(&line),
            Err(FaceProblem::Collinear(_))
        ));
        let mut dup = f.clone();
        for i in 0..40 {
            dup.points[i] = f.points[0];
        }
        assert!(matches!(
            s.check_face(&dup),
            Err(FaceProblem::Coincident(39))
        ));
        let mut far = f.clone();
        far.points[3].x = 1e308;
        assert_eq!(s.check_face(&far), Err(FaceProblem::NonFinite));
        let tiny = f.transformed(Affine::scale(1e-3));
        assert!(matches!(s.check_face(&tiny), Err(FaceProblem::Tiny(_))));
    }

    #[test]
    fn a_mirrored_face_relabelled_passes_and_is_the_mirror_image() {
        let s = Scheme::ibug68();
        let f = sample();
        let c = f.centroid();
        let mirror = Affine::new([-1.0, 0.0, 0.0, 1.0, 2.0 * c.x, 0.0]);
        let m = f.transformed(mirror);
        let fixed = s.relabel_mirrored(&m).unwrap();
        assert_eq!(s.check_face(&fixed), Ok(()));
        // Relabelling twice is the identity.
        assert_eq!(s.relabel_mirrored(&fixed).unwrap(), m);
    }
}
