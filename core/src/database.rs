//! The expression database: example pairs `(person, label, neutral S_N, expressional S_E)` of
//! one scheme, from which the local personalised adjustment (eq. 3–4) draws its neighbours.
//!
//! Invariant: every shape has the scheme's point count; `S_N` and `S_E` of a pair belong to the
//! same person.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::scheme::{Component, Scheme};
use crate::transfer::Stage;

/// One example pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Example {
    /// Who (pairs of one person share this id).
    pub person: String,
    /// Expression label (`smile`, `arbitrary`, `happy`, ...).
    pub label: String,
    /// The person's neutral shape `S_N`.
    pub neutral: Shape,
    /// The same person's expressional shape `S_E`.
    pub expression: Shape,
}

/// A set of example pairs in one scheme.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpressionDb {
    /// Name of the scheme every shape is in.
    pub scheme: String,
    /// The pairs.
    pub examples: Vec<Example>,
    /// Full mode's stage per component, chosen by leave-one-person-out validation at build
    /// time ([`crate::eval::choose_stages`]); empty means the local step everywhere.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub stages: BTreeMap<Component, Stage>,
}

impl ExpressionDb {
    /// An empty database for a scheme.
    pub fn new(scheme: &str) -> ExpressionDb {
        ExpressionDb {
            scheme: scheme.to_string(),
            examples: Vec::new(),
            stages: BTreeMap::new(),
        }
    }

    /// The distinct person ids, sorted.
    pub fn persons(&self) -> BTreeSet<&str> {
        self.examples.iter().map(|e| e.person.as_str()).collect()
    }

    /// The distinct labels, sorted.
    pub fn labels(&self) -> BTreeSet<&str> {
        self.examples.iter().map(|e| e.label.as_str()).collect()
    }

    /// The database without one person's pairs (leave-one-subject-out).
    pub fn without_person(&self, person: &str) -> ExpressionDb {
        self.filtered(|e| e.person != person)
    }

    /// The pairs with the given label only.
    pub fn with_label(&self, label: &str) -> ExpressionDb {
        self.filtered(|e| e.label == label)
    }

    fn filtered(&self, keep: impl Fn(&Example) -> bool) -> ExpressionDb {
        ExpressionDb {
            scheme: self.scheme.clone(),
            examples: self.examples.iter().filter(|e| keep(e)).cloned().collect(),
            stages: self.stages.clone(),
        }
    }

    /// The database plus one identity pair `(S_N, S_N)` labelled `neutral` per person, so the
    /// local adjustment can represent "no motion" for a component.
    pub fn with_identity_pairs(&self) -> ExpressionDb {
        let mut out = self.clone();
        let mut seen: BTreeSet<String> = self
            .examples
            .iter()
            .filter(|e| e.label == "neutral")
            .map(|e| e.person.clone())
            .collect();
        for e in &self.examples {
            if seen.insert(e.person.clone()) {
                out.examples.push(Example {
                    person: e.person.clone(),
                    label: "neutral".into(),
                    neutral: e.neutral.clone(),
                    expression: e.neutral.clone(),
                });
            }
        }
        out
    }

    /// All training shapes for the shape model: each person's neutral once, and every
    /// expressional shape.
    pub fn training_shapes(&self) -> Vec<Shape> {
        let mut seen = BTreeSet::new();
        let mut out = Vec::new();
        for e in &self.examples {
            if seen.insert(e.person.as_str()) {
                out.push(e.neutral.clone());
            }
            out.push(e.expression.clone());
        }
        out
    }

    /// Checks every shape against the scheme.
    pub fn validate(&self, scheme: &Scheme) -> Result<()> {
        if scheme.name != self.scheme {
            return Err(Error::invalid(
                format!(
                    "the database is in scheme `{}`, not `{}`",
                    self.scheme, scheme.name
                ),
                "build the database in the scheme of the faces you transfer, or set the `scheme` setting",
            ));
        }
        for e in &self.examples {
            scheme.check_shape(&e.neutral, &format!("neutral of {}/{}", e.person, e.label))?;
            scheme.check_shape(
                &e.expression,
                &format!("expression of {}/{}", e.person, e.label),
            )?;
        }
        Ok(())
    }

    /// Saves as RON, atomically.
    pub fn save(&self, path: &Path) -> Result<()> {
        let text =
            ron::ser::to_string_pretty(self, ron::ser::PrettyConfig::default().depth_limit(3))
                .map_err(|e| Error::invalid_no_hint(format!("cannot serialise database: {e}")))?;
        crate::io::write_atomic(path, text.as_bytes())
    }

    /// Loads a database saved by [`ExpressionDb::save`] and checks it against its scheme.
    pub fn load(path: &Path) -> Result<ExpressionDb> {
        let text = crate::limits::read_text(path, crate::limits::FileKind::Database)?;
        ExpressionDb::from_ron(&text, path)
    }

    /// Parses database RON text (`path` names it in errors) and checks it against its
    /// scheme when that is a builtin one.
    pub fn from_ron(text: &str, path: &Path) -> Result<ExpressionDb> {
        let db: ExpressionDb =
            crate::ron_text::parse(text, path, "create databases with `facetoon db build`")?;
        if let Ok(scheme) = Scheme::builtin(&db.scheme) {
            db.validate(&scheme)
                .map_err(|e| Error::parse(path, None, e.to_string()))?;
        }
        Ok(db)
    }

    /// A human summary (`facetoon db info`).
    pub fn info(&self) -> String {
        let mut s = format!(
            "scheme: {}\npairs: {}\npersons: {}\nlabels:",
            self.scheme,
            self.examples.len(),
            self.persons().len()
        );
        for l in self.labels() {
            let n = self.examples.iter().filter(|e| e.label == l).count();
            s.push_str(&format!(" {l} ({n})"));
        }
        s
    }
}

/// IMM face database files of a directory, by subject id (`"01"`) and photo type (1–6).
/// File names are `SS-Tg.asf` (see `../shared/data/imm_face_db/PROVENANCE.md`).
pub fn imm_files(
    dir: &Path,
) -> Result<std::collections::BTreeMap<String, std::collections::BTreeMap<u8, std::path::PathBuf>>>
{
    let mut out: std::collections::BTreeMap<
        String,
        std::collections::BTreeMap<u8, std::path::PathBuf>,
    > = Default::default();
    let entries = std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?;
    for entry in entries {
        let path = entry.map_err(|e| Error::io(dir, e))?.path();
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        let Some(stem) = name.strip_suffix(".asf") else {
            continue;
        };
        let mut parts = stem.split('-');
        let (Some(subject), Some(rest)) = (parts.next(), parts.next()) else {
            continue;
        };
        let Some(kind) = rest.chars().next().and_then(|c| c.to_digit(10)) else {
            continue;
        };
        out.entry(subject.to_string())
            .or_default()
            .insert(kind as u8, path.clone());
    }
    if out.is_empty() {
        return Err(Error::invalid(
            format!(
                "{} holds no IMM .asf files (named like 01-1m.asf)",
                dir.display()
            ),
            "point the `imm` setting at the folder of the IMM face database",
        ));
    }
    Ok(out)
}

/// Builds a database from an IMM folder: per subject, the pairs neutral (type 1) → smile
/// (type 2, label `smile`) and neutral → arbitrary expression (type 6, label `arbitrary`).
/// Subjects in `exclude` are left out.
pub fn build_imm(dir: &Path, exclude: &BTreeSet<String>) -> Result<ExpressionDb> {
    let mut db = ExpressionDb::new("imm58");
    let opts = crate::io::ReadOptions::new(Scheme::builtin("imm58")?);
    for (subject, files) in imm_files(dir)? {
        if exclude.contains(&subject) {
            continue;
        }
        let Some(neutral) = files.get(&1) else {
            continue;
        };
        let neutral = crate::io::read_face(neutral, &opts)?;
        for (kind, label) in [(2u8, "smile"), (6u8, "arbitrary")] {
            if let Some(p) = files.get(&kind) {
                let expression = crate::io::read_face(p, &opts)?;
                db.examples.push(Example {
                    person: subject.clone(),
                    label: label.into(),
                    neutral: neutral.clone(),
                    expression,
                });
            }
        }
    }
    db.validate(&Scheme::builtin("imm58")?)?;
    Ok(db)
}

/// Parses a subject list like `3,7-9` into zero-padded ids (`03, 07, 08, 09`).
pub fn parse_subject_list(s: &str) -> Result<BTreeSet<String>> {
    let mut out = BTreeSet::new();
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let bad = || {
            Error::invalid(
                format!("`{part}` is not a subject number or range"),
                "write e.g. 3,7-9",
            )
        };
        let (a, b) = match part.split_once('-') {
            Some((a, b)) => (
                a.trim().parse::<u32>().map_err(|_| bad())?,
                b.trim().parse::<u32>().map_err(|_| bad())?,
            ),
            None => {
                let v = part.parse::<u32>().map_err(|_| bad())?;
                (v, v)
            }
        };
        if a > b {
            return Err(bad());
        }
        out.extend((a..=b).map(|v| format!("{v:02}")));
    }
    Ok(out)
}

impl ExpressionDb {
    /// The database of a (synthetic) population: every person's expressions as pairs from their
    /// neutral.
    pub fn from_population(pop: &crate::population::Population) -> ExpressionDb {
        let mut db = ExpressionDb::new("ibug68");
        for p in &pop.people {
            for (label, shape) in &p.expressions {
                db.examples.push(Example {
                    person: p.id.clone(),
                    label: label.clone(),
                    neutral: p.neutral.clone(),
                    expression: shape.clone(),
                });
            }
        }
        db
    }
}
