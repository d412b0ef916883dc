//! The `template.ron` side: the raw (unchecked) metadata as written by the artist, and
//! [`Lines`], where its parts are (for semantic diagnostics), located through `ron`.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt;
use std::rc::Rc;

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

/// Where the parts of a `template.ron` are: lines of its top-level fields, of each `betas` and
/// `strokes` entry and of each field inside a stroke. Built once from the text by `ron` itself
/// (every value is kept as a `RawValue` borrowed from the text, whose position is exact), so
/// comments, strings and nesting are read as `ron` reads them — no scanning of the text by hand.
/// Lines are 1-based; 0 means unknown (the text does not parse, or the part is absent).
#[derive(Clone, Debug, Default)]
pub(crate) struct Lines {
    fields: BTreeMap<String, usize>,
    betas: Vec<(String, usize)>,
    strokes: Vec<StrokeLines>,
}

/// The lines of one `strokes` entry: its key's, and those of its fields' values.
#[derive(Clone, Debug, Default)]
struct StrokeLines {
    id: String,
    line: usize,
    fields: BTreeMap<&'static str, usize>,
}

thread_local! {
    /// The last text indexed and its lines: an SVG saved alone (`--watch`, the preview, a
    /// lint of several SVG versions) is checked against the same `template.ron` again.
    static LAST_LINES: RefCell<Option<(String, Rc<Lines>)>> = const { RefCell::new(None) };
}

impl Lines {
    /// [`Lines::new`], reusing the index of the previous call on this thread when `text` is
    /// the same.
    pub(crate) fn of(text: &str) -> Rc<Lines> {
        if let Some(l) = LAST_LINES.with(|c| {
            c.borrow()
                .as_ref()
                .filter(|(t, _)| t == text)
                .map(|(_, l)| Rc::clone(l))
        }) {
            return l;
        }
        let lines = Rc::new(Lines::new(text));
        LAST_LINES.with(|c| *c.borrow_mut() = Some((text.to_string(), Rc::clone(&lines))));
        lines
    }

    /// The lines of `text` (a `template.ron`; a leading byte-order mark is skipped).
    pub(crate) fn new(text: &str) -> Lines {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let Ok(t) = crate::ron_text::parse::<located::Template>(text, std::path::Path::new(""), "")
        else {
            return Lines::default();
        };
        let index = crate::ron_text::LineIndex::new(text);
        let line = |raw: &ron::value::RawValue| {
            let part = raw.get_ron().trim_start();
            let start = text.as_ptr() as usize;
            let at = part.as_ptr() as usize;
            if at < start || at > start + text.len() {
                0
            } else {
                index.line(at - start)
            }
        };
        let name = |raw: &ron::value::RawValue| {
            ron::from_str::<String>(raw.get_ron())
                .or_else(|_| ron::from_str::<Ident>(raw.get_ron()).map(|i| i.0))
                .unwrap_or_default()
        };
        let mut fields = BTreeMap::new();
        for (key, raw) in [
            ("name", t.name),
            ("kind", t.kind),
            ("description", t.description),
            ("scheme", t.scheme),
            ("tags", t.tags),
            ("anchors", t.anchors),
            ("palette", t.palette),
            ("defaults", t.defaults),
        ] {
            if let Some(raw) = raw {
                fields.insert(key.to_string(), line(raw));
            }
        }
        let mut betas = vec![];
        if let Some(b) = t.betas {
            fields.insert("betas".to_string(), line(b));
            betas = located::entries::<&ron::value::RawValue>(b)
                .iter()
                .map(|(k, _)| (name(k), line(k)))
                .collect();
        }
        let mut strokes = vec![];
        if let Some(s) = t.strokes {
            fields.insert("strokes".to_string(), line(s));
            strokes = located::entries::<located::Stroke>(s)
                .iter()
                .map(|(k, v)| StrokeLines {
                    id: name(k),
                    line: line(k),
                    fields: v
                        .fields()
                        .into_iter()
                        .filter_map(|(f, raw)| Some((f, line(raw?))))
                        .collect(),
                })
                .collect();
        }
        Lines {
            fields,
            betas,
            strokes,
        }
    }

    /// Line of the top-level field `field` (`name`, `scheme`, ...), or 0.
    pub(crate) fn field(&self, field: &str) -> usize {
        self.fields.get(field).copied().unwrap_or(0)
    }

    /// Line of the `betas` entry `name` (falls back to the line of `betas`).
    pub(crate) fn beta(&self, name: &str) -> usize {
        self.betas
            .iter()
            .find(|(n, _)| n == name)
            .map_or_else(|| self.field("betas"), |(_, l)| *l)
    }

    /// Line of the (first) `strokes` entry `id`, or 0.
    pub(crate) fn stroke(&self, id: &str) -> usize {
        self.strokes
            .iter()
            .find(|s| s.id == id)
            .map_or(0, |s| s.line)
    }

    /// Line of field `field` inside the `strokes` entry `id` (falls back to the entry's line).
    pub(crate) fn stroke_field(&self, id: &str, field: &str) -> usize {
        match self.strokes.iter().find(|s| s.id == id) {
            Some(s) => s.fields.get(field).copied().unwrap_or(s.line),
            None => 0,
        }
    }

    /// Line of the second entry of stroke `id` (one listed twice), or 0.
    pub(crate) fn second_stroke(&self, id: &str) -> usize {
        self.strokes
            .iter()
            .filter(|s| s.id == id)
            .nth(1)
            .map_or(0, |s| s.line)
    }
}

/// The shape of `template.ron` with every value borrowed from the text, for [`Lines`].
mod located {
    use std::fmt;
    use std::marker::PhantomData;

    use ron::value::RawValue;
    use serde::de::{MapAccess, Visitor};
    use serde::{Deserialize, Deserializer};

    #[derive(Deserialize)]
    #[serde(rename = "Template")]
    pub(super) struct Template<'a> {
        #[serde(borrow, default)]
        pub name: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub kind: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub description: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub scheme: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub tags: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub anchors: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub palette: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub defaults: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub betas: Option<&'a RawValue>,
        #[serde(borrow, default)]
        pub strokes: Option<&'a RawValue>,
    }

    #[derive(Deserialize)]
    pub(super) struct Stroke<'a> {
        #[serde(borrow, default)]
        part: Option<&'a RawValue>,
        #[serde(borrow, default)]
        role: Option<&'a RawValue>,
        #[serde(borrow, default)]
        order: Option<&'a RawValue>,
        #[serde(borrow, default)]
        width: Option<&'a RawValue>,
        #[serde(borrow, default)]
        taper: Option<&'a RawValue>,
        #[serde(borrow, default)]
        closed: Option<&'a RawValue>,
        #[serde(borrow, default)]
        fill: Option<&'a RawValue>,
        #[serde(borrow, default)]
        passes: Option<&'a RawValue>,
    }

    impl<'a> Stroke<'a> {
        pub(super) fn fields(&self) -> [(&'static str, Option<&'a RawValue>); 8] {
            [
                ("part", self.part),
                ("role", self.role),
                ("order", self.order),
                ("width", self.width),
                ("taper", self.taper),
                ("closed", self.closed),
                ("fill", self.fill),
                ("passes", self.passes),
            ]
        }
    }

    /// A RON map as its entries in file order (a key given twice stays twice), each key kept
    /// as borrowed raw text.
    pub(super) struct Entries<'a, V> {
        pub entries: Vec<(&'a RawValue, V)>,
    }

    /// The entries of the map `raw` (borrowed from the same text, so positions stay exact).
    pub(super) fn entries<'a, V: Deserialize<'a>>(raw: &'a RawValue) -> Vec<(&'a RawValue, V)> {
        crate::ron_text::parse::<Entries<'a, V>>(raw.get_ron(), std::path::Path::new(""), "")
            .map(|e| e.entries)
            .unwrap_or_default()
    }

    impl<'de: 'a, 'a, V: Deserialize<'de>> Deserialize<'de> for Entries<'a, V> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            struct Vis<'a, V>(PhantomData<(&'a (), V)>);
            impl<'de: 'a, 'a, V: Deserialize<'de>> Visitor<'de> for Vis<'a, V> {
                type Value = Entries<'a, V>;
                fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                    f.write_str("a map")
                }
                fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
                    let mut entries = Vec::new();
                    while let Some(e) = m.next_entry::<&'de RawValue, V>()? {
                        entries.push(e);
                    }
                    Ok(Entries { entries })
                }
            }
            d.deserialize_map(Vis(PhantomData))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: &str = "Template(\n  name: \"x\",\n  // part: nope\n  strokes: {\n    \"a\": (part: eye_l,\n       role: fill),\n    \"b\": (part: nose, role: outline),\n  },\n)\n";

    #[test]
    fn finds_lines_of_keys_and_fields() {
        let l = Lines::new(T);
        assert_eq!(l.field("name"), 2);
        assert_eq!(l.field("strokes"), 4);
        assert_eq!(l.stroke("a"), 5);
        assert_eq!(l.stroke_field("a", "role"), 6);
        assert_eq!(l.stroke_field("b", "role"), 7);
        // `fill` is absent in b's entry: falls back to the entry line, not a's or later text.
        assert_eq!(l.stroke_field("b", "fill"), 7);
        assert_eq!(l.stroke("zzz"), 0);
        assert_eq!(l.field("betas"), 0);
    }

    #[test]
    fn the_reused_index_is_that_of_the_text_asked_for() {
        let other = T.replace("  name: \"x\",\n", "\n\n  name: \"x\",\n");
        for text in [T, &other, T, T, &other] {
            let (cached, fresh) = (Lines::of(text), Lines::new(text));
            for f in ["name", "strokes"] {
                assert_eq!(cached.field(f), fresh.field(f), "{f}");
            }
            assert_eq!(
                cached.stroke_field("a", "role"),
                fresh.stroke_field("a", "role")
            );
        }
        assert_eq!(Lines::of(&other).field("name"), 4);
        assert_eq!(Lines::of(T).field("name"), 2);
    }

    #[test]
    fn comments_strings_and_duplicates_are_read_as_ron_reads_them() {
        let t = "\u{feff}Template(\n  /* name: \"no\", strokes: */ name: \"x\",\n  description: \"role: x, part: y\",\n  betas: {\n   eye_l: 1.0,\n   \"mouth\": 2.0 },\n  strokes: {\n    \"a\": (part: eye_l, role: fill),\n    \"a\": (role: outline,\n      part: nose),\n  },\n)\n";
        let l = Lines::new(t);
        assert_eq!(l.field("name"), 2);
        assert_eq!(l.field("description"), 3);
        assert_eq!(l.beta("eye_l"), 5);
        assert_eq!(l.beta("mouth"), 6);
        assert_eq!(l.beta("nose"), 4);
        assert_eq!(l.stroke("a"), 8);
        assert_eq!(l.second_stroke("a"), 9);
        assert_eq!(l.stroke_field("a", "role"), 8);
        assert_eq!(Lines::new("not ron (").field("name"), 0);
    }

    #[test]
    fn idents_keep_their_spelling() {
        let s: RawStroke = ron::from_str("(part: eyel, role: fill, fill: Some(skinn))").unwrap();
        assert_eq!(s.part.0, "eyel");
        assert_eq!(s.fill.unwrap().0, "skinn");
    }
}
