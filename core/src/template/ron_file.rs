//! The `template.ron` side: the raw (unchecked) metadata as written by the artist, and helpers
//! that find the line of a key in the RON text for semantic diagnostics.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{EnumAccess, VariantAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::scene::Color;
use crate::style::Palette;

/// A bare RON identifier (`eye_l`, `fill`, `skin`) kept as text, so that a misspelt name gets a
/// template-specific message instead of serde's generic one.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Ident(pub String);

impl<'de> Deserialize<'de> for Ident {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Ident;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a bare name such as `eye_l`")
            }
            fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Ident, A::Error> {
                let (name, variant): (Name, _) = data.variant()?;
                variant.unit_variant()?;
                Ok(Ident(name.0))
            }
        }
        d.deserialize_enum("Ident", &[], V)
    }
}

/// A variant name, read with `deserialize_identifier` (what ron gives bare names to).
struct Name(String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Name;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a bare name")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Name, E> {
                Ok(Name(s.to_string()))
            }
        }
        d.deserialize_identifier(V)
    }
}

/// Where the anchors come from.
#[derive(Clone, Debug, Deserialize)]
pub(crate) enum RawAnchors {
    /// The id (or Inkscape label) of the SVG group holding circles `lm00`...
    Layer(String),
    /// The points themselves, in SVG user units.
    Points(Vec<(f64, f64)>),
}

/// Stroke defaults.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawDefaults {
    pub width: Option<f64>,
    pub taper: Option<f64>,
}

/// One `strokes` entry.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawStroke {
    pub part: Ident,
    pub role: Ident,
    pub order: Option<i32>,
    pub width: Option<f64>,
    pub taper: Option<f64>,
    pub closed: Option<bool>,
    #[serde(default)]
    pub fill: Option<Ident>,
    #[serde(default)]
    pub passes: Vec<String>,
}

/// The palette as written: every field optional, unknown fields rejected (a typo would
/// otherwise silently fall back to the default colour).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPalette {
    skin: Option<Color>,
    skin_shadow: Option<Color>,
    hair: Option<Color>,
    hair_shadow: Option<Color>,
    lips: Option<Color>,
    mouth_interior: Option<Color>,
    teeth: Option<Color>,
    sclera: Option<Color>,
    iris: Option<Color>,
    pupil: Option<Color>,
    highlight: Option<Color>,
    brow: Option<Color>,
    cloth: Option<Color>,
    blush: Option<Color>,
    line: Option<Color>,
    background: Option<Color>,
}

impl RawPalette {
    /// The palette: given fields over [`Palette::default`].
    pub fn resolve(&self) -> Palette {
        let d = Palette::default();
        Palette {
            skin: self.skin.unwrap_or(d.skin),
            skin_shadow: self.skin_shadow.unwrap_or(d.skin_shadow),
            hair: self.hair.unwrap_or(d.hair),
            hair_shadow: self.hair_shadow.unwrap_or(d.hair_shadow),
            lips: self.lips.unwrap_or(d.lips),
            mouth_interior: self.mouth_interior.unwrap_or(d.mouth_interior),
            teeth: self.teeth.unwrap_or(d.teeth),
            sclera: self.sclera.unwrap_or(d.sclera),
            iris: self.iris.unwrap_or(d.iris),
            pupil: self.pupil.unwrap_or(d.pupil),
            highlight: self.highlight.unwrap_or(d.highlight),
            brow: self.brow.unwrap_or(d.brow),
            cloth: self.cloth.unwrap_or(d.cloth),
            blush: self.blush.unwrap_or(d.blush),
            line: self.line.unwrap_or(d.line),
            background: self.background.unwrap_or(d.background),
        }
    }
}

/// The whole `template.ron`.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename = "Template", deny_unknown_fields)]
pub(crate) struct RawTemplate {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub scheme: String,
    #[serde(default)]
    pub tags: Vec<String>,
    /// `template` (a whole character, the default) or a part kind ([`super::PART_KINDS`]).
    #[serde(default)]
    pub kind: Option<String>,
    pub anchors: RawAnchors,
    #[serde(default)]
    pub palette: RawPalette,
    #[serde(default)]
    pub betas: BTreeMap<Ident, f64>,
    #[serde(default)]
    pub defaults: RawDefaults,
    #[serde(deserialize_with = "strokes_and_duplicates")]
    pub strokes: BTreeMap<String, RawStroke>,
    /// Stroke ids listed more than once (a RON map would silently keep the last).
    #[serde(skip)]
    pub duplicates: Vec<String>,
}

/// The strokes map; ids given twice are recorded in a thread-local list read by
/// [`take_duplicates`] (serde gives a field no access to its siblings).
fn strokes_and_duplicates<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<BTreeMap<String, RawStroke>, D::Error> {
    struct V;
    impl<'de> Visitor<'de> for V {
        type Value = BTreeMap<String, RawStroke>;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a map of SVG ids to strokes")
        }
        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut m: A,
        ) -> Result<Self::Value, A::Error> {
            let mut out = BTreeMap::new();
            while let Some((k, v)) = m.next_entry::<String, RawStroke>()? {
                if out.insert(k.clone(), v).is_some() {
                    DUPLICATES.with(|d| d.borrow_mut().push(k));
                }
            }
            Ok(out)
        }
    }
    d.deserialize_map(V)
}

thread_local! {
    static DUPLICATES: std::cell::RefCell<Vec<String>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Clears the record of duplicate stroke ids (call before parsing).
pub(crate) fn reset_duplicates() {
    DUPLICATES.with(|d| d.borrow_mut().clear());
}

/// The stroke ids found twice by the last parse.
pub(crate) fn take_duplicates() -> Vec<String> {
    DUPLICATES.with(|d| std::mem::take(&mut *d.borrow_mut()))
}

/// Byte offset of the start of a comment-free "key:" occurrence of `key` (bare or quoted) at
/// or after `from`, if any.
fn find_key(text: &str, key: &str, from: usize) -> Option<usize> {
    let quoted = format!("\"{key}\"");
    let mut pos = from;
    while pos < text.len() {
        let rest = &text[pos..];
        let (i, len) = match (rest.find(&quoted), find_bare(rest, key)) {
            (Some(a), Some(b)) if a <= b => (a, quoted.len()),
            (_, Some(b)) => (b, key.len()),
            (Some(a), None) => (a, quoted.len()),
            (None, None) => return None,
        };
        let at = pos + i;
        let after = text[at + len..].trim_start();
        if after.starts_with(':') && !in_comment(text, at) {
            return Some(at);
        }
        pos = at + len;
    }
    None
}

/// Offset of `key` in `s` as a whole identifier (not part of a longer name).
fn find_bare(s: &str, key: &str) -> Option<usize> {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = s[from..].find(key) {
        let at = from + i;
        let before = s[..at].chars().next_back();
        let after = s[at + key.len()..].chars().next();
        if !before.is_some_and(|c| is_ident(c) || c == '"') && !after.is_some_and(is_ident) {
            return Some(at);
        }
        from = at + key.len();
    }
    None
}

/// True when byte `at` lies after a `//` on its line.
fn in_comment(text: &str, at: usize) -> bool {
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    text[line_start..at].contains("//")
}

/// 1-based line of byte offset `at`.
pub(crate) fn line_of(text: &str, at: usize) -> usize {
    text[..at.min(text.len())].matches('\n').count() + 1
}

/// Line of the top-level field `field` (`name`, `scheme`, ...), or 0.
pub(crate) fn field_line(text: &str, field: &str) -> usize {
    find_key(text, field, 0).map_or(0, |at| line_of(text, at))
}

/// Line of the `strokes` entry `id`, or 0.
pub(crate) fn stroke_line(text: &str, id: &str) -> usize {
    stroke_at(text, id).map_or(0, |at| line_of(text, at))
}

fn stroke_at(text: &str, id: &str) -> Option<usize> {
    let strokes = find_key(text, "strokes", 0).unwrap_or(0);
    let quoted = format!("\"{id}\"");
    let mut pos = strokes;
    while let Some(i) = text[pos..].find(&quoted) {
        let at = pos + i;
        if text[at + quoted.len()..].trim_start().starts_with(':') && !in_comment(text, at) {
            return Some(at);
        }
        pos = at + quoted.len();
    }
    None
}

/// Line of field `field` inside the `strokes` entry `id` (falls back to the entry's line).
pub(crate) fn stroke_field_line(text: &str, id: &str, field: &str) -> usize {
    let Some(at) = stroke_at(text, id) else {
        return 0;
    };
    // The entry ends at its matching ')' — search only up to there.
    let end = entry_end(text, at).unwrap_or(text.len());
    match find_key(&text[..end], field, at + id.len() + 2) {
        Some(f) => line_of(text, f),
        None => line_of(text, at),
    }
}

/// Offset just past the parenthesised value that follows the key at `at`.
fn entry_end(text: &str, at: usize) -> Option<usize> {
    let open = at + text[at..].find('(')?;
    let mut depth = 0usize;
    for (i, c) in text[open..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(open + i + 1);
                }
            }
            _ => {}
        }
    }
    None
}

/// Line of the second entry of stroke `id` (one listed twice), or 0.
pub(crate) fn second_stroke_line(text: &str, id: &str) -> usize {
    let quoted = format!("\"{id}\"");
    text.match_indices(&quoted)
        .map(|(i, _)| i)
        .filter(|&i| text[i + quoted.len()..].trim_start().starts_with(':') && !in_comment(text, i))
        .nth(1)
        .map_or(0, |at| line_of(text, at))
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: &str = "Template(\n  name: \"x\",\n  // part: nope\n  strokes: {\n    \"a\": (part: eye_l,\n       role: fill),\n    \"b\": (part: nose, role: outline),\n  },\n)\n";

    #[test]
    fn finds_lines_of_keys_and_fields() {
        assert_eq!(field_line(T, "name"), 2);
        assert_eq!(field_line(T, "strokes"), 4);
        assert_eq!(stroke_line(T, "a"), 5);
        assert_eq!(stroke_field_line(T, "a", "role"), 6);
        assert_eq!(stroke_field_line(T, "b", "role"), 7);
        // `fill` is absent in b's entry: falls back to the entry line, not a's or later text.
        assert_eq!(stroke_field_line(T, "b", "fill"), 7);
        assert_eq!(stroke_line(T, "zzz"), 0);
    }

    #[test]
    fn idents_keep_their_spelling() {
        let s: RawStroke = ron::from_str("(part: eyel, role: fill, fill: Some(skinn))").unwrap();
        assert_eq!(s.part.0, "eyel");
        assert_eq!(s.fill.unwrap().0, "skinn");
    }
}
