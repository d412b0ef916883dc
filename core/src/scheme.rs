//! Landmark schemes as data: which point is which, grouped into the seven facial components.
//!
//! A scheme is a RON file (see `core/schemes/ibug68.ron`). Users add schemes by writing a file;
//! the builtin ones are compiled in. Left/right in component and point names are the
//! **subject's own** sides: `eye_l` appears on the image's right.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::Shape;

pub use facetoon_sdk::Component;

/// One curve of a component: point indices in drawing order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// Indices into the scheme's points, in drawing order.
    pub points: Vec<usize>,
    /// True when the curve closes on itself (eyes, lips).
    pub closed: bool,
}

/// The curves of one component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

/// A landmark scheme. Invariants (checked by [`Scheme::validate`]): every index is `< size`;
/// each of the seven components appears exactly once; names map to valid indices.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
}

/// The shared point vocabulary: names that let faces in different schemes be compared on the
/// points they share.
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
];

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
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Scheme::from_ron(&text, path)
    }

    /// Parses and validates scheme RON text; `origin` names it in errors.
    pub fn from_ron(text: &str, origin: &Path) -> Result<Scheme> {
        let scheme: Scheme = ron::from_str(text).map_err(|e| {
            Error::parse_hint(
                origin,
                e.span.start.line,
                e.code.to_string(),
                "see core/schemes/ibug68.ron for a complete example",
            )
        })?;
        scheme.validate().map_err(|e| match e {
            Error::Invalid { message, hint } => Error::Parse {
                file: origin.into(),
                line: 0,
                message,
                hint,
            },
            other => other,
        })?;
        Ok(scheme)
    }

    /// Checks the invariants listed on [`Scheme`].
    pub fn validate(&self) -> Result<()> {
        for c in Component::ALL {
            let n = self.components.iter().filter(|d| d.component == c).count();
            if n != 1 {
                return Err(Error::invalid(
                    format!("scheme `{}` defines component `{c}` {n} times", self.name),
                    "every one of eye_l, eye_r, brow_l, brow_r, nose, mouth, contour must appear exactly once",
                ));
            }
        }
        let bad = |i: usize| i >= self.size;
        for d in &self.components {
            for curve in &d.curves {
                if let Some(&i) = curve.points.iter().find(|&&i| bad(i)) {
                    return Err(Error::invalid(
                        format!(
                            "component `{}` uses point {i}, but the scheme has {} points",
                            d.component, self.size
                        ),
                        "indices are 0-based and must be below `size`",
                    ));
                }
            }
        }
        for (&i, &j) in self.mirror.iter().map(|(a, b)| (a, b)) {
            if bad(i) || bad(j) {
                return Err(Error::invalid(
                    format!("mirror pair ({i}, {j}) is out of range"),
                    "",
                ));
            }
        }
        if let Some(&i) = self.stable.iter().find(|&&i| bad(i)) {
            return Err(Error::invalid(
                format!("stable point {i} is out of range"),
                "",
            ));
        }
        for (name, &i) in &self.names {
            if !VOCABULARY.contains(&name.as_str()) {
                return Err(Error::invalid(
                    format!("point name `{name}` is not in the shared vocabulary"),
                    format!("use one of: {}", VOCABULARY.join(", ")),
                ));
            }
            if bad(i) {
                return Err(Error::invalid(
                    format!("named point `{name}` = {i} is out of range"),
                    "",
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
                "pass --scheme with the scheme the landmarks were annotated in",
            ));
        }
        if !shape.is_finite() {
            return Err(Error::invalid(
                format!("{what} has non-finite coordinates"),
                "",
            ));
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

fn builtin_imm58() -> &'static str {
    include_str!("../schemes/imm58.ron")
}
