//! Declarative style presets: `styles/<name>.ron`, so artists make new looks without
//! recompiling. A preset names a style plugin and gives its options (and, optionally,
//! animation β overrides):
//!
//! ```ron
//! StylePreset(
//!     name: "soft-pencil",
//!     description: "Light, airy graphite with sparse hatching",
//!     plugin: "sketch",
//!     options: (outline_passes: 2, hatch_spacing: 0.04, tone: 0.8),
//!     betas: {brow_l: 4.0, brow_r: 4.0},
//! )
//! ```
//!
//! `options` is the plugin's own options struct, passed to it verbatim as RON text (see each
//! plugin's `Options`); the plugin validates it. Invariant of a loaded preset: `name` equals
//! the file stem and every β is finite and ≥ 0.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::scheme::Component;

/// A loaded style preset.
#[derive(Clone, Debug, PartialEq)]
pub struct StylePreset {
    /// Preset name (the file stem).
    pub name: String,
    /// One line for listings.
    pub description: String,
    /// The style plugin it configures (`sketch`, `cartoon`, `ink`).
    pub plugin: String,
    /// The plugin's options as RON text (empty for the defaults).
    pub options: String,
    /// 1-based line of `options:` in the file (0 when absent), for diagnostics.
    pub options_line: usize,
    /// 1-based line of `plugin:` in the file, for diagnostics.
    pub plugin_line: usize,
    /// Animation β overrides per component.
    pub betas: BTreeMap<Component, f64>,
    /// The file it was read from.
    pub path: PathBuf,
}

#[derive(Deserialize)]
#[serde(rename = "StylePreset")]
struct Raw {
    name: String,
    #[serde(default)]
    description: String,
    plugin: String,
    #[serde(default)]
    #[allow(dead_code)] // parsed to check its syntax; the text itself is passed on
    options: Option<ron::Value>,
    #[serde(default)]
    betas: BTreeMap<Component, f64>,
}

impl StylePreset {
    /// Loads and checks a preset file.
    pub fn load(path: &Path) -> Result<StylePreset> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        StylePreset::from_ron(&text, path)
    }

    /// Parses preset RON text; `path` names it in errors and gives the expected name.
    pub fn from_ron(text: &str, path: &Path) -> Result<StylePreset> {
        let ron_options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let raw: Raw = ron_options.from_str(text).map_err(|e| {
            Error::parse_hint(
                path,
                e.span.start.line,
                e.code.to_string(),
                "a preset is StylePreset(name: \"...\", plugin: \"sketch\", options: (...)); see styles/README.md",
            )
        })?;
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if raw.name != stem {
            return Err(Error::parse_hint(
                path,
                key_line(text, "name"),
                format!(
                    "the preset is named `{}` but its file is `{stem}.ron`",
                    raw.name
                ),
                "make the name equal the file name",
            ));
        }
        if let Some((c, b)) = raw
            .betas
            .iter()
            .find(|(_, b)| !(b.is_finite() && **b >= 0.0))
        {
            return Err(Error::parse_hint(
                path,
                key_line(text, "betas"),
                format!("β of `{c}` must be a finite number ≥ 0, got {b}"),
                "large β keeps a part rigid (brows), small β lets it bend (mouth)",
            ));
        }
        let (options, options_line) = match options_text(text) {
            Some((t, line)) => (t, line),
            None => (String::new(), 0),
        };
        Ok(StylePreset {
            name: raw.name,
            description: raw.description,
            plugin: raw.plugin,
            options,
            options_line,
            plugin_line: key_line(text, "plugin"),
            betas: raw.betas,
            path: path.to_path_buf(),
        })
    }
}

/// Every `*.ron` preset in a folder, sorted by name.
pub fn load_all(dir: &Path) -> Result<Vec<StylePreset>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    files.sort();
    files.iter().map(|p| StylePreset::load(p)).collect()
}

/// The bundled presets folder: env `FACETOON_STYLES`, else `<workspace>/styles`.
pub fn default_root() -> PathBuf {
    std::env::var_os("FACETOON_STYLES")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../styles")))
}

/// 1-based line of the first top-level `key:` in `text` (0 when absent).
fn key_line(text: &str, key: &str) -> usize {
    top_level_key(text, key).map_or(0, |at| text[..at].lines().count().max(1))
}

/// Byte offset of `key` followed by `:` at nesting depth 1 (inside `StylePreset(...)`),
/// outside strings and comments.
fn top_level_key(text: &str, key: &str) -> Option<usize> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0, 0i32);
    while i < b.len() {
        match b[i] {
            b'"' => i = skip_string(b, i),
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ if depth == 1 && text[i..].starts_with(key) => {
                let before_ok = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
                let rest = text[i + key.len()..].trim_start();
                if before_ok && rest.starts_with(':') {
                    return Some(i);
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// Index of the closing quote of the string starting at `i`.
fn skip_string(b: &[u8], mut i: usize) -> usize {
    i += 1;
    while i < b.len() && b[i] != b'"' {
        if b[i] == b'\\' {
            i += 1;
        }
        i += 1;
    }
    i
}

/// The text of the top-level `options: (...)` value (balanced brackets) and its line.
fn options_text(text: &str) -> Option<(String, usize)> {
    let at = top_level_key(text, "options")?;
    let colon = at + text[at..].find(':')?;
    let b = text.as_bytes();
    let start = colon + 1 + text[colon + 1..].find(|c: char| !c.is_whitespace())?;
    let mut depth = 0i32;
    let mut i = start;
    while i < b.len() {
        match b[i] {
            b'"' => i = skip_string(b, i),
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => {
                depth -= 1;
                if depth == 0 {
                    let line = text[..at].lines().count().max(1);
                    return Some((text[start..=i].to_string(), line));
                }
            }
            b',' if depth == 0 => break,
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r##"// a comment with options: (nope)
StylePreset(
    name: "soft",
    description: "test (with parens) and options: inside a string",
    plugin: "sketch",
    options: (outline_passes: 2, paper: "#ffffff", nested: (a: [1, 2])),
    betas: {brow_l: 4.0},
)
"##;

    #[test]
    fn options_are_passed_on_verbatim_with_their_line() {
        let p = StylePreset::from_ron(GOOD, Path::new("styles/soft.ron")).unwrap();
        assert_eq!(p.plugin, "sketch");
        assert_eq!(
            p.options,
            "(outline_passes: 2, paper: \"#ffffff\", nested: (a: [1, 2]))"
        );
        assert_eq!((p.options_line, p.plugin_line), (6, 5));
        assert_eq!(p.betas[&Component::BrowL], 4.0);
    }

    #[test]
    fn errors_name_the_line() {
        let wrong_name = GOOD.replace("\"soft\"", "\"hard\"");
        match StylePreset::from_ron(&wrong_name, Path::new("styles/soft.ron")) {
            Err(Error::Parse { line, message, .. }) => {
                assert!(line == 3 && message.contains("hard"))
            }
            other => panic!("{other:?}"),
        }
        let syntax = GOOD.replace("plugin: \"sketch\",", "plugin: \"sketch\"");
        match StylePreset::from_ron(&syntax, Path::new("styles/soft.ron")) {
            Err(Error::Parse { line, .. }) => assert!(line >= 5, "line {line}"),
            other => panic!("{other:?}"),
        }
        let beta = GOOD.replace("4.0", "-1.0");
        assert!(matches!(
            StylePreset::from_ron(&beta, Path::new("styles/soft.ron")),
            Err(Error::Parse { line: 7, .. })
        ));
    }

    #[test]
    fn options_may_be_left_out() {
        let p = StylePreset::from_ron(
            "StylePreset(name: \"x\", plugin: \"ink\")",
            Path::new("x.ron"),
        )
        .unwrap();
        assert_eq!((p.options.as_str(), p.options_line), ("", 0));
    }
}
