//! Artist stroke templates: a folder `templates/<name>/` with `template.svg` (the drawing and
//! an anchors layer with one circle per landmark) and `template.ron` (what every path is).
//! The format is described for artists in `templates/README.md`.
//!
//! [`Template::load`] reads one template and fails on its first error; [`lint`] reports every
//! problem (errors and warnings) with file, line and a hint; [`load_all`] loads a whole
//! templates folder. Geometry is in SVG user units with every transform applied.

mod check;
mod diag;
mod ron_file;
mod svg_file;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use kurbo::Rect;

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::scheme::Component;
use crate::style::{FillClass, Palette, Part, Role, Stroke};

pub use diag::{Diagnostic, Severity};

/// Name of the metadata file in a template folder.
pub const RON_FILE: &str = "template.ron";
/// Name of the drawing in a template folder.
pub const SVG_FILE: &str = "template.svg";

/// A loaded, checked template. Invariants: `name` equals the folder name; `scheme` resolves
/// with [`crate::Scheme::resolve`] and `anchors` has exactly its number of points, all finite;
/// every stroke's id is a unique SVG element id; `strokes` is sorted by `order` (ties keep SVG
/// document order); region strokes (roles fill, shading, highlight) are closed and have a
/// fill class; widths are > 0 and tapers in [0, 1].
#[derive(Clone, Debug)]
pub struct Template {
    /// Short name (= folder name).
    pub name: String,
    /// One line for listings.
    pub description: String,
    /// The template folder.
    pub dir: PathBuf,
    /// Landmark scheme name (or path) of the anchors.
    pub scheme: String,
    /// Free tags used by template selection (`oval`, `female`, `long-hair`...).
    pub tags: Vec<String>,
    /// `template` for a whole character, else the part kind (one of [`PART_KINDS`]): a part
    /// of the libraries in `templates/parts/<kind>/<name>/` (see [`crate::compose`]).
    pub kind: String,
    /// The SVG viewBox, in user units.
    pub view_box: Rect,
    /// The landmark anchors, in SVG user units.
    pub anchors: Shape,
    /// The strokes in drawing order, geometry in SVG user units.
    pub strokes: Vec<Stroke>,
    /// The character's colours.
    pub palette: Palette,
    /// Per-component TPS smoothing overrides.
    pub betas: BTreeMap<Component, f64>,
}

impl Template {
    /// Loads and checks the template in `dir`. Fails with the first error [`lint`] would
    /// report, as [`Error::Parse`] (file, line, message, hint); warnings are ignored.
    pub fn load(dir: &Path) -> Result<Template> {
        let (template, diags) = check::analyze(dir);
        if let Some(first) = diags.into_iter().find(Diagnostic::is_error) {
            return Err(first.into());
        }
        template
            .ok_or_else(|| Error::invalid_no_hint(format!("{} could not be loaded", dir.display())))
    }

    /// The strokes of one part, in drawing order.
    pub fn strokes_of(&self, part: Part) -> impl Iterator<Item = &Stroke> {
        self.strokes.iter().filter(move |s| s.part == part)
    }

    /// The stroke with SVG id `id`.
    pub fn stroke(&self, id: &str) -> Option<&Stroke> {
        self.strokes.iter().find(|s| s.id == id)
    }
}

/// Every problem of the template in `dir`: errors first-found first, then warnings (a
/// component with no stroke; a stroke lying far from its part's anchors). Never panics; an
/// empty list means the template is clean.
pub fn lint(dir: &Path) -> Vec<Diagnostic> {
    let (_, mut diags) = check::analyze(dir);
    diags.sort_by_key(|d| d.severity);
    diags
}

/// [`lint`] on the texts of a template's two files, as if they were in `dir` (nothing is
/// read from disk except a scheme file the RON names): for tests and fuzzing.
pub fn lint_texts(dir: &Path, ron: &str, svg: &str) -> Vec<Diagnostic> {
    let (_, mut diags) = check::analyze_parsed(dir, Some(ron.to_string()), Some(svg.to_string()));
    diags.sort_by_key(|d| d.severity);
    diags
}

/// Loads every subfolder of `root` that holds a `template.ron`, sorted by name. Fails on the
/// first template that does not load.
pub fn load_all(root: &Path) -> Result<Vec<Template>> {
    let entries = std::fs::read_dir(root).map_err(|e| Error::io(root, e))?;
    let mut dirs = Vec::new();
    for entry in entries {
        let path = entry.map_err(|e| Error::io(root, e))?.path();
        if path.join(RON_FILE).is_file() {
            dirs.push(path);
        }
    }
    let mut out = dirs
        .iter()
        .map(|d| Template::load(d))
        .collect::<Result<Vec<_>>>()?;
    out.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(out)
}

/// The templates folder: `$FACETOON_TEMPLATES` when set and non-empty, else the templates
/// compiled into the program ([`crate::assets`]).
pub fn default_root() -> PathBuf {
    match std::env::var_os("FACETOON_TEMPLATES") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => crate::assets::bundled(crate::assets::Kind::Templates),
    }
}

/// Every template along the search path ([`crate::assets::roots`]; `option` is
/// `--templates`), a name found earlier shadowing the same name later, sorted by name; each
/// with where it came from.
pub fn load_search_path(option: Option<&Path>) -> Result<Vec<(Template, crate::assets::Origin)>> {
    let mut out: Vec<(Template, crate::assets::Origin)> = Vec::new();
    for root in crate::assets::roots(crate::assets::Kind::Templates, option) {
        for t in load_all(&root.dir)? {
            if !out.iter().any(|(o, _)| o.name == t.name) {
                out.push((t, root.origin.clone()));
            }
        }
    }
    out.sort_by(|a, b| a.0.name.cmp(&b.0.name));
    Ok(out)
}

/// Kinds of parts (`kind:` in a part's `template.ron`); a whole character is `template`.
pub const PART_KINDS: &[&str] = &["hair", "facial_hair", "glasses", "brows", "neckline"];

/// Part names as written in `template.ron`.
pub const PARTS: &[(&str, Part)] = &[
    ("eye_l", Part::EyeL),
    ("eye_r", Part::EyeR),
    ("brow_l", Part::BrowL),
    ("brow_r", Part::BrowR),
    ("nose", Part::Nose),
    ("mouth", Part::Mouth),
    ("contour", Part::Contour),
    ("hair", Part::Hair),
    ("ears", Part::Ears),
    ("neck", Part::Neck),
    ("other", Part::Other),
];

/// Role names as written in `template.ron`.
pub const ROLES: &[(&str, Role)] = &[
    ("outline", Role::Outline),
    ("fill", Role::Fill),
    ("shading", Role::Shading),
    ("highlight", Role::Highlight),
    ("detail", Role::Detail),
];

/// Fill class names as written in `template.ron`.
pub const FILLS: &[(&str, FillClass)] = &[
    ("skin", FillClass::Skin),
    ("skin_shadow", FillClass::SkinShadow),
    ("hair", FillClass::Hair),
    ("hair_shadow", FillClass::HairShadow),
    ("lips", FillClass::Lips),
    ("mouth_interior", FillClass::MouthInterior),
    ("teeth", FillClass::Teeth),
    ("sclera", FillClass::Sclera),
    ("iris", FillClass::Iris),
    ("pupil", FillClass::Pupil),
    ("highlight", FillClass::Highlight),
    ("brow", FillClass::Brow),
    ("cloth", FillClass::Cloth),
    ("blush", FillClass::Blush),
];

/// True for roles that describe a closed region with a fill class.
pub fn is_region(role: Role) -> bool {
    matches!(role, Role::Fill | Role::Shading | Role::Highlight)
}
