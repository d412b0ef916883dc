//! Plugin folders: `plugins/<name>/plugin.ron` says what the plugin is, which parameters its
//! options have, and where its code is — compiled into facetoon (`builtin: "sketch"`) or a
//! library built beside it (one file name per OS, relative to the folder):
//!
//! ```ron
//! Plugin(
//!     name: "halftone",
//!     version: "0.1.0",
//!     description: "Screen-printed comic: halftone dots, bold ink lines",
//!     abi: 1,
//!     library: (
//!         linux: "../../target/release/libfacetoon_halftone.so",
//!         macos: "../../target/release/libfacetoon_halftone.dylib",
//!         windows: "../../target/release/facetoon_halftone.dll",
//!     ),
//!     parameters: [
//!         (name: "dot_spacing", type: float, default: 0.045, range: (0.01, 0.2),
//!          doc: "distance between halftone dots (× face)"),
//!     ],
//! )
//! ```
//!
//! Invariants of a loaded [`Manifest`]: exactly one of `builtin` and `library` is given;
//! parameter names are unique; every default has its parameter's type and lies in its range.

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::ron_text;
use crate::scene::Color;

/// The manifest's file name inside a plugin folder.
pub const FILE_NAME: &str = "plugin.ron";

/// A parameter's type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ParamType {
    /// A number (integers are accepted).
    Float,
    /// A whole number.
    Int,
    /// `true` or `false`.
    Bool,
    /// A colour, `"#rrggbb"` or `"#rrggbbaa"`.
    Color,
    /// Any text.
    Text,
}

impl ParamType {
    /// The name used in manifests.
    pub fn name(self) -> &'static str {
        match self {
            ParamType::Float => "float",
            ParamType::Int => "int",
            ParamType::Bool => "bool",
            ParamType::Color => "color",
            ParamType::Text => "text",
        }
    }
}

/// A parameter's value (a default, or an option given by a preset).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum ParamValue {
    /// `true`/`false`.
    Bool(bool),
    /// An integer.
    Int(i64),
    /// A number.
    Float(f64),
    /// Text (or a colour).
    Text(String),
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Int(i) => write!(f, "{i}"),
            ParamValue::Float(x) => write!(f, "{x}"),
            ParamValue::Text(s) => write!(f, "{s:?}"),
        }
    }
}

/// One declared parameter of a plugin's options.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Param {
    /// The option's name (a field of the plugin's options).
    pub name: String,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: ParamType,
    /// Its default value.
    pub default: ParamValue,
    /// Inclusive range of a number, if bounded.
    #[serde(default)]
    pub range: Option<(f64, f64)>,
    /// One line saying what it does.
    pub doc: String,
}

impl Param {
    /// Checks a value against the type and range; the error says what is expected.
    pub fn check(&self, v: &ParamValue) -> std::result::Result<(), String> {
        let number = match (self.kind, v) {
            (ParamType::Float, ParamValue::Float(x)) => Some(*x),
            (ParamType::Float | ParamType::Int, ParamValue::Int(i)) => Some(*i as f64),
            (ParamType::Bool, ParamValue::Bool(_)) | (ParamType::Text, ParamValue::Text(_)) => None,
            (ParamType::Color, ParamValue::Text(s)) if Color::from_hex(s).is_some() => None,
            (kind, v) => {
                return Err(format!(
                    "`{}` must be of type {}, not {v}{}",
                    self.name,
                    kind.name(),
                    if kind == ParamType::Color {
                        " (write \"#rrggbb\")"
                    } else {
                        ""
                    }
                ))
            }
        };
        if let (Some(x), Some((lo, hi))) = (number, self.range) {
            if !(x >= lo && x <= hi) {
                return Err(format!("`{}` = {x} is outside {lo}..={hi}", self.name));
            }
        }
        Ok(())
    }
}

/// Library file names per OS, relative to the plugin folder.
#[derive(Clone, Debug, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Libraries {
    /// Linux (`.so`).
    #[serde(default)]
    pub linux: Option<String>,
    /// macOS (`.dylib`).
    #[serde(default)]
    pub macos: Option<String>,
    /// Windows (`.dll`).
    #[serde(default)]
    pub windows: Option<String>,
}

impl Libraries {
    /// The entry for `os` (`std::env::consts::OS`).
    pub fn for_os(&self, os: &str) -> Option<&str> {
        match os {
            "linux" => self.linux.as_deref(),
            "macos" => self.macos.as_deref(),
            "windows" => self.windows.as_deref(),
            _ => None,
        }
    }

    /// The OSes that have an entry.
    pub fn oses(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        for (os, e) in [
            ("linux", &self.linux),
            ("macos", &self.macos),
            ("windows", &self.windows),
        ] {
            if e.is_some() {
                v.push(os);
            }
        }
        v
    }
}

/// Where a plugin's code is.
#[derive(Clone, Debug, PartialEq)]
pub enum Code {
    /// Compiled into facetoon under this name.
    Builtin(String),
    /// A dynamic library per OS.
    Library(Libraries),
}

/// A loaded `plugin.ron`.
#[derive(Clone, Debug, PartialEq)]
pub struct Manifest {
    /// Plugin name.
    pub name: String,
    /// Plugin version (free text, e.g. `0.1.0`).
    pub version: String,
    /// One line for listings.
    pub description: String,
    /// The ABI version it was built for.
    pub abi: u32,
    /// Declared parameters of its options.
    pub parameters: Vec<Param>,
    /// Its code.
    pub code: Code,
    /// The folder it was read from.
    pub dir: PathBuf,
}

#[derive(Deserialize)]
#[serde(rename = "Plugin", deny_unknown_fields)]
struct Raw<'a> {
    #[serde(borrow)]
    name: Cow<'a, str>,
    version: String,
    #[serde(default)]
    description: String,
    abi: u32,
    #[serde(default)]
    parameters: Vec<Param>,
    #[serde(default, borrow)]
    builtin: Option<Cow<'a, str>>,
    #[serde(default)]
    library: Option<Libraries>,
}

const SHAPE_HINT: &str = "a plugin manifest is Plugin(name: \"...\", version: \"0.1.0\", abi: 1, \
     library: (linux: \"...so\"), parameters: [...]); see plugins/README.md";

impl Manifest {
    /// True when `dir` holds a `plugin.ron`.
    pub fn is_plugin_dir(dir: &Path) -> bool {
        dir.join(FILE_NAME).is_file()
    }

    /// Loads `dir/plugin.ron`.
    pub fn load(dir: &Path) -> Result<Manifest> {
        let path = dir.join(FILE_NAME);
        let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
        let text = ron_text::decode(bytes, &path)?;
        Manifest::from_ron(&text, &path)
    }

    /// Parses manifest text; `path` (the `plugin.ron`) names it in errors.
    pub fn from_ron(text: &str, path: &Path) -> Result<Manifest> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let raw: Raw = ron_text::parse(text, path, SHAPE_HINT)?;
        let at = |part: &str| ron_text::line_of(text, part);
        let code = match (raw.builtin, raw.library) {
            (Some(b), None) => Code::Builtin(b.into_owned()),
            (None, Some(l)) => Code::Library(l),
            (b, _) => {
                return Err(Error::parse_hint(
                    path,
                    b.as_deref().map_or(0, at),
                    "a plugin needs exactly one of `builtin` and `library`",
                    "write `library: (linux: \"target/release/libNAME.so\")` for a plugin you build, or `builtin: \"sketch\"`",
                ))
            }
        };
        let lines = located(text);
        let mut seen = std::collections::BTreeSet::new();
        for (i, p) in raw.parameters.iter().enumerate() {
            let line = lines.parameters.get(i).copied().unwrap_or(0);
            if !seen.insert(p.name.clone()) {
                return Err(Error::parse(
                    path,
                    line,
                    format!("parameter `{}` is declared twice", p.name),
                ));
            }
            if let Some((lo, hi)) = p.range {
                if lo.partial_cmp(&hi).is_none_or(|o| o.is_gt()) {
                    return Err(Error::parse(
                        path,
                        line,
                        format!("parameter `{}` has an empty range {lo}..={hi}", p.name),
                    ));
                }
            }
            p.check(&p.default).map_err(|m| {
                Error::parse(path, line, format!("the default of `{}`: {m}", p.name))
            })?;
        }
        Ok(Manifest {
            name: raw.name.into_owned(),
            version: raw.version,
            description: raw.description,
            abi: raw.abi,
            parameters: raw.parameters,
            code,
            dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
        })
    }

    /// The manifest's file.
    pub fn path(&self) -> PathBuf {
        self.dir.join(FILE_NAME)
    }

    /// The library for this OS, resolved against the folder.
    pub fn library_path(&self) -> Result<Option<PathBuf>> {
        let Code::Library(libs) = &self.code else {
            return Ok(None);
        };
        let os = std::env::consts::OS;
        match libs.for_os(os) {
            Some(rel) => Ok(Some(self.dir.join(rel))),
            None => Err(Error::invalid(
                format!(
                    "plugin `{}` ({}) has no library for {os}: it was made for {}",
                    self.name,
                    self.path().display(),
                    match libs.oses().as_slice() {
                        [] => "no OS".to_string(),
                        l => l.join(", "),
                    }
                ),
                format!("build the plugin on {os} and add `{os}: \"...\"` to its `library`"),
            )),
        }
    }

    /// The declared parameter `name`.
    pub fn parameter(&self, name: &str) -> Option<&Param> {
        self.parameters.iter().find(|p| p.name == name)
    }
}

/// Lines of the parts of a manifest that later checks point at, located through `ron` (the
/// values are borrowed from the text, so their positions are exact; 0 = unknown).
#[derive(Default)]
pub(crate) struct Lines {
    /// The line of `builtin: ...`.
    pub builtin: usize,
    /// The line of each parameter's `name`, in order.
    pub parameters: Vec<usize>,
}

/// The [`Lines`] of manifest `text`.
pub(crate) fn located(text: &str) -> Lines {
    use ron::value::RawValue;
    #[derive(Deserialize)]
    #[serde(rename = "Plugin")]
    struct Located<'a> {
        #[serde(borrow, default)]
        builtin: Option<&'a RawValue>,
        #[serde(borrow, default)]
        parameters: Vec<LocatedParam<'a>>,
    }
    #[derive(Deserialize)]
    struct LocatedParam<'a> {
        #[serde(borrow)]
        name: &'a RawValue,
    }
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let Ok(l) = ron_text::parse::<Located>(text, Path::new(""), "") else {
        return Lines::default();
    };
    let at = |r: &RawValue| ron_text::line_of(text, r.get_ron().trim_start());
    Lines {
        builtin: l.builtin.map_or(0, at),
        parameters: l.parameters.iter().map(|p| at(p.name)).collect(),
    }
}

/// Options text as `name: value` entries borrowed from the text (positions exact).
struct Entries<'a>(Vec<(&'a str, &'a ron::value::RawValue)>);

impl<'de> Deserialize<'de> for Entries<'de> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Entries<'de>;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("options as (name: value, ...)")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> std::result::Result<Entries<'de>, A::Error> {
                let mut out = Vec::new();
                while let Some(e) = m.next_entry::<&'de str, &'de ron::value::RawValue>()? {
                    out.push(e);
                }
                Ok(Entries(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// Checks RON options text (a preset's `options`) against declared parameters. Returns one
/// `(line offset within the text, message, hint)` per problem: unknown names (with "did you
/// mean"), wrong types and values out of range. Syntax errors are one problem at offset 0.
pub fn check_options(params: &[Param], options: &str) -> Vec<(usize, String, String)> {
    let t = options.trim();
    if t.is_empty() {
        return Vec::new();
    }
    // The untrimmed text (wrapped on its first line): lines in `src` are lines in `options`.
    let src = if t.starts_with('(') {
        options.to_string()
    } else {
        format!("({options})")
    };
    // Where each option's name is, as `ron` reads it (no scanning of the text by hand).
    let key_lines: Vec<(&str, usize)> = ron::from_str::<Entries>(&src)
        .map(|e| {
            e.0.iter()
                .map(|(k, _)| (*k, ron_text::line_of(&src, k)))
                .collect()
        })
        .unwrap_or_default();
    let key_line = |key: &str| {
        key_lines
            .iter()
            .find(|(k, _)| *k == key)
            .map_or(0, |(_, l)| *l)
    };
    let value: ron::Value = match ron::from_str(&src) {
        Ok(v) => v,
        Err(e) => return vec![(0, format!("cannot read the options: {e}"), String::new())],
    };
    let map = match value {
        ron::Value::Map(m) => m,
        ron::Value::Unit => return Vec::new(),
        _ => {
            return vec![(
                0,
                "the options are not a list of `name: value`".to_string(),
                "write options: (name: value, ...)".to_string(),
            )]
        }
    };
    let names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
    let mut out = Vec::new();
    for (k, v) in map.iter() {
        let key = match k {
            ron::Value::String(s) => s.clone(),
            other => format!("{other:?}"),
        };
        let offset = key_line(&key).saturating_sub(1);
        let Some(p) = params.iter().find(|p| p.name == key) else {
            out.push((
                offset,
                format!("unknown option `{key}`"),
                ron_text::suggest(&key, &names, "option"),
            ));
            continue;
        };
        // `Some(x)` (how an optional option is written) is checked as `x`.
        let v = match v {
            ron::Value::Option(Some(inner)) => inner.as_ref(),
            v => v,
        };
        let pv = match v.clone().into_rust::<ParamValue>() {
            Ok(pv) => pv,
            Err(_) => {
                out.push((
                    offset,
                    format!("`{key}` must be of type {}", p.kind.name()),
                    p.doc.clone(),
                ));
                continue;
            }
        };
        if let Err(m) = p.check(&pv) {
            out.push((offset, m, p.doc.clone()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r##"Plugin(
    name: "dots",
    version: "1.2.0",
    description: "test",
    abi: 1,
    library: (linux: "libdots.so", windows: "dots.dll"),
    parameters: [
        (name: "spacing", type: float, default: 0.05, range: (0.01, 0.2), doc: "dot spacing"),
        (name: "rows", type: int, default: 3, range: (1, 9), doc: "rows"),
        (name: "ink", type: color, default: "#112233", doc: "ink colour"),
        (name: "bold", type: bool, default: false, doc: "bold lines"),
    ],
)
"##;

    #[test]
    fn a_manifest_loads_with_its_parameters() {
        let m = Manifest::from_ron(GOOD, Path::new("p/plugin.ron")).unwrap();
        assert_eq!((m.name.as_str(), m.abi), ("dots", 1));
        assert_eq!(m.parameters.len(), 4);
        assert_eq!(m.parameter("rows").unwrap().default, ParamValue::Int(3));
        let Code::Library(l) = &m.code else { panic!() };
        assert_eq!(l.oses(), ["linux", "windows"]);
        assert_eq!(m.dir, Path::new("p"));
    }

    #[test]
    fn bad_manifests_name_file_and_line() {
        let typo = GOOD.replace("description:", "descripton:");
        let e = Manifest::from_ron(&typo, Path::new("x/plugin.ron"))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("x/plugin.ron:4:"), "{e}");
        assert!(e.contains("description"), "{e}");
        let bad_default = GOOD.replace("default: 3,", "default: 30,");
        let e = Manifest::from_ron(&bad_default, Path::new("x/plugin.ron"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(":9:") && e.contains("outside 1..=9"), "{e}");
        let both = GOOD.replace("abi: 1,", "abi: 1, builtin: \"sketch\",");
        let e = Manifest::from_ron(&both, Path::new("x/plugin.ron"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("exactly one of `builtin` and `library`"), "{e}");
    }

    #[test]
    fn options_are_checked_against_parameters_with_lines() {
        let m = Manifest::from_ron(GOOD, Path::new("p/plugin.ron")).unwrap();
        assert!(check_options(&m.parameters, "").is_empty());
        assert!(
            check_options(&m.parameters, "(spacing: 0.1, rows: 2, ink: \"#ffffff\")").is_empty()
        );
        let probs = check_options(
            &m.parameters,
            "(\n  spacng: 0.1,\n  rows: 2.5,\n  ink: \"blue\",\n  bold: true,\n  spacing: 7,\n)",
        );
        let got: Vec<(usize, &str)> = probs.iter().map(|(l, m, _)| (*l, m.as_str())).collect();
        assert!(got.contains(&(1, "unknown option `spacng`")), "{got:?}");
        assert!(probs
            .iter()
            .any(|(l, _, h)| *l == 1 && h.contains("spacing")));
        assert!(
            got.iter()
                .any(|(l, m)| *l == 2 && m.contains("`rows` must be of type int")),
            "{got:?}"
        );
        assert!(
            got.iter()
                .any(|(l, m)| *l == 3 && m.contains("`ink` must be of type color")),
            "{got:?}"
        );
        assert!(
            got.iter()
                .any(|(l, m)| *l == 5 && m.contains("outside 0.01..=0.2")),
            "{got:?}"
        );
        assert_eq!(probs.len(), 4, "{got:?}");
    }
}
