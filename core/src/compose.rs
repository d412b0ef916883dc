//! Characters composed from parts: a head (a whole template, chosen by facial geometry) whose
//! hair, facial hair, glasses, brows and neckline are swapped for parts from the libraries in
//! `templates/parts/<kind>/<name>/` (see `templates/parts/README.md`).
//!
//! A part is a template folder (`template.svg` + `template.ron`, linted by the same checks) with
//! a `kind:` ([`crate::template::PART_KINDS`]) and its own anchors on the same landmark scheme.
//! [`compose`] brings every part stroke into the head's frame with the thin-plate spline that
//! maps the part's anchors onto the head's (exact for strokes bound to a component — a beard's
//! `contour`, a moustache's `mouth` — and strongly smoothed, nearly affine, for the strokes that
//! follow the head rigidly: hair, glasses, necklines), so that a part drawn on one head sits on
//! any other. The composed template is an ordinary [`Template`]: the rig animates each stroke by
//! its `part`, so hair stays rigid with the head, facial hair follows the jaw and mouth warps and
//! glasses (part `other`) ride on the stable points (eye corners and nose).
//!
//! What a part replaces in the head: **hair** every stroke of part `hair`; **facial hair** the
//! strokes whose id names facial hair ([`FACIAL_HAIR_WORDS`]); **brows** the `brow_l`/`brow_r`
//! strokes; **neckline** the `neck` strokes other than the neck itself (`neck`, `neck_*`);
//! **glasses** the strokes whose id contains `glasses`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::pipeline::RIGID_FIT_BETA;
use crate::procrustes;
use crate::style::{Part, Stroke};
use crate::template::{self, Template, PART_KINDS};
use crate::tps::Tps;

/// Words that mark a head's own facial-hair strokes (replaced by a facial-hair part).
pub const FACIAL_HAIR_WORDS: &[&str] = &["stubble", "beard", "moustache", "soul_patch", "goatee"];

/// The part libraries: every part of every kind, loaded and checked.
#[derive(Clone, Debug, Default)]
pub struct Library {
    /// The parts, sorted by kind then name.
    pub parts: Vec<Template>,
}

/// The parts folder of a templates folder: `<templates>/parts`.
pub fn parts_root(templates_root: &Path) -> PathBuf {
    templates_root.join("parts")
}

/// Every part folder under `root` (`<root>/<kind>/<name>/template.ron`), sorted.
pub fn part_dirs(root: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for kind in PART_KINDS {
        let Ok(rd) = std::fs::read_dir(root.join(kind)) else {
            continue;
        };
        let mut dirs: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join(template::RON_FILE).is_file())
            .collect();
        dirs.sort();
        out.extend(dirs);
    }
    out
}

impl Library {
    /// Loads the parts under `root` (a missing folder is an empty library). Fails on the first
    /// part that does not load, or one whose `kind` is not the folder it sits in.
    pub fn load(root: &Path) -> Result<Library> {
        let mut parts = Vec::new();
        for dir in part_dirs(root) {
            let t = Template::load(&dir)?;
            let folder = dir
                .parent()
                .and_then(|p| p.file_name())
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or_default();
            if t.kind != folder {
                return Err(Error::invalid(
                    format!(
                        "{}: part `{}` says kind `{}` but sits in `{folder}/`",
                        dir.join(template::RON_FILE).display(),
                        t.name,
                        t.kind
                    ),
                    format!("set kind: \"{folder}\" or move the folder"),
                ));
            }
            parts.push(t);
        }
        parts.sort_by(|a, b| (&a.kind, &a.name).cmp(&(&b.kind, &b.name)));
        Ok(Library { parts })
    }

    /// The parts of one kind.
    pub fn of_kind<'a>(&'a self, kind: &'a str) -> impl Iterator<Item = &'a Template> + 'a {
        self.parts.iter().filter(move |p| p.kind == kind)
    }

    /// The part `name` of `kind`.
    pub fn get(&self, kind: &str, name: &str) -> Option<&Template> {
        self.parts.iter().find(|p| p.kind == kind && p.name == name)
    }

    /// The names of the parts of `kind`.
    pub fn names(&self, kind: &str) -> Vec<&str> {
        self.parts
            .iter()
            .filter(|p| p.kind == kind)
            .map(|p| p.name.as_str())
            .collect()
    }
}

/// What one slot of the character gets.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Slot {
    /// The head's own drawing.
    #[default]
    Keep,
    /// Nothing (e.g. no glasses, clean-shaven).
    Remove,
    /// The part of this name.
    Part(String),
}

/// The parts chosen for a character, per kind (absent kinds keep the head's own).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// Slot per part kind.
    pub slots: BTreeMap<String, Slot>,
}

impl Selection {
    /// The slot of `kind`.
    pub fn slot(&self, kind: &str) -> &Slot {
        static KEEP: Slot = Slot::Keep;
        self.slots.get(kind).unwrap_or(&KEEP)
    }

    /// Sets the slot of `kind`.
    pub fn set(&mut self, kind: &str, slot: Slot) {
        self.slots.insert(kind.to_string(), slot);
    }

    /// True when every slot keeps the head's own drawing.
    pub fn is_plain(&self) -> bool {
        self.slots.values().all(|s| *s == Slot::Keep)
    }

    /// A short name of the composition, e.g. `ben+curly+beard`.
    pub fn label(&self, head: &str) -> String {
        let mut s = head.to_string();
        for (kind, slot) in &self.slots {
            match slot {
                Slot::Keep => {}
                Slot::Remove => s.push_str(&format!("-{kind}")),
                Slot::Part(n) => s.push_str(&format!("+{n}")),
            }
        }
        s
    }
}

/// True when the head's stroke `s` is what a part of `kind` replaces.
pub fn replaced_by(kind: &str, s: &Stroke) -> bool {
    match kind {
        "hair" => s.part == Part::Hair,
        "facial_hair" => FACIAL_HAIR_WORDS.iter().any(|w| s.id.contains(w)),
        "brows" => matches!(s.part, Part::BrowL | Part::BrowR),
        "neckline" => s.part == Part::Neck && !(s.id == "neck" || s.id.starts_with("neck_")),
        "glasses" => s.id.contains("glasses"),
        _ => false,
    }
}

/// The head with the selected parts: the replaced strokes removed, each part's strokes mapped
/// into the head's frame (ids prefixed `<part>-`), all in drawing order. The name becomes
/// [`Selection::label`]; the head's palette, anchors, tags and betas are kept. Errors name a
/// part that is not in the library or not drawn on the head's scheme.
pub fn compose(head: &Template, lib: &Library, sel: &Selection) -> Result<Template> {
    let mut out = head.clone();
    for (kind, slot) in &sel.slots {
        if !PART_KINDS.contains(&kind.as_str()) {
            return Err(Error::invalid(
                format!("unknown part kind `{kind}`"),
                format!("kinds are {}", PART_KINDS.join(", ")),
            ));
        }
        if *slot == Slot::Keep {
            continue;
        }
        out.strokes.retain(|s| !replaced_by(kind, s));
        let Slot::Part(name) = slot else { continue };
        let part = lib.get(kind, name).ok_or_else(|| {
            Error::invalid(
                format!("no {kind} part named `{name}`"),
                format!("{kind} parts are {}", lib.names(kind).join(", ")),
            )
        })?;
        out.strokes.extend(place(part, head)?);
    }
    // Stable sort: equal orders keep the head's strokes first, then the parts in slot order.
    out.strokes.sort_by_key(|s| s.order);
    out.name = sel.label(&head.name);
    Ok(out)
}

/// The strokes of `part` in the frame of `head` (see the module documentation).
pub fn place(part: &Template, head: &Template) -> Result<Vec<Stroke>> {
    if part.scheme != head.scheme || part.anchors.len() != head.anchors.len() {
        return Err(Error::invalid(
            format!(
                "part `{}` ({}) is drawn on scheme `{}`, head `{}` on `{}`",
                part.name, part.kind, part.scheme, head.name, head.scheme
            ),
            "draw the part's anchors on the head's scheme",
        ));
    }
    let src = &part.anchors.points;
    let dst = &head.anchors.points;
    let exact = Tps::new(src, 0.0)?.fit(dst)?;
    let rigid = Tps::new(src, RIGID_FIT_BETA)?.fit(dst)?;
    let scale = procrustes::align(src, dst).scale();
    let tolerance = 1e-3 * head.view_box.width().max(1.0);
    Ok(part
        .strokes
        .iter()
        .map(|s| {
            let warp = if s.part.component().is_some() {
                &exact
            } else {
                &rigid
            };
            Stroke {
                id: format!("{}-{}", part.name, s.id),
                path: warp.warp_path(&s.path, tolerance),
                width: s.width * scale,
                ..s.clone()
            }
        })
        .collect())
}
