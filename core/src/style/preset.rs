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
//!     acting: {brow_l: 1.6, brow_r: 1.6, eye_l: 1.3, eye_r: 1.3},
//! )
//! ```
//!
//! `options` is the plugin's own options struct, passed to it verbatim as RON text (see each
//! plugin's `Options`); the plugin validates it. Invariant of a loaded preset: `name` equals
//! the file stem and every β is finite and ≥ 0.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use ron::value::RawValue;
use serde::{Deserialize, Deserializer};

use crate::error::{Error, Result};
use crate::ron_text;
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
    /// 1-based line of the `options` value in the file (0 when absent), for diagnostics.
    pub options_line: usize,
    /// 1-based line of the `plugin` value in the file, for diagnostics.
    pub plugin_line: usize,
    /// Animation β overrides per component.
    pub betas: BTreeMap<Component, f64>,
    /// Acting gains per component (over the plugin's [`crate::style::Style::acting`]), each
    /// in [`crate::style::ACTING_RANGE`].
    pub acting: BTreeMap<Component, f64>,
    /// The file it was read from.
    pub path: PathBuf,
}

/// The file as written. Values whose line later checks report are borrowed from the text,
/// so [`ron_text::line_of`] finds them; nothing scans the RON by hand.
#[derive(Deserialize)]
#[serde(rename = "StylePreset", deny_unknown_fields)]
struct Raw<'a> {
    #[serde(borrow)]
    name: Cow<'a, str>,
    #[serde(default)]
    description: String,
    #[serde(borrow)]
    plugin: Cow<'a, str>,
    #[serde(default, borrow)]
    options: Option<&'a RawValue>,
    #[serde(default)]
    betas: BTreeMap<Component, Beta>,
    #[serde(default)]
    acting: BTreeMap<Component, Gain>,
}

/// An acting gain, in [`crate::style::ACTING_RANGE`], checked while parsing so the error
/// points at the value.
struct Gain(f64);

impl<'de> Deserialize<'de> for Gain {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Gain, D::Error> {
        let g = f64::deserialize(d)?;
        let (lo, hi) = crate::style::ACTING_RANGE;
        if g.is_finite() && (lo..=hi).contains(&g) {
            Ok(Gain(g))
        } else {
            Err(serde::de::Error::custom(format!(
                "an acting gain must be a number from {lo} to {hi}, got {g} (1 = as performed, 1.5 = half as much again, 0 = frozen)"
            )))
        }
    }
}

/// A smoothing β: finite and ≥ 0, checked while parsing so the error points at the value.
struct Beta(f64);

impl<'de> Deserialize<'de> for Beta {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Beta, D::Error> {
        let b = f64::deserialize(d)?;
        if b.is_finite() && b >= 0.0 {
            Ok(Beta(b))
        } else {
            Err(serde::de::Error::custom(format!(
                "β must be a finite number ≥ 0, got {b} (large β keeps a part rigid, small β lets it bend)"
            )))
        }
    }
}

const SHAPE_HINT: &str =
    "a preset is StylePreset(name: \"...\", plugin: \"sketch\", options: (...)); see styles/README.md";

impl StylePreset {
    /// Loads and checks a preset file.
    pub fn load(path: &Path) -> Result<StylePreset> {
        let bytes = crate::limits::read(path, crate::limits::FileKind::Preset)?;
        let text = ron_text::decode(bytes, path)?;
        StylePreset::from_ron(&text, path)
    }

    /// Parses preset RON text; `path` names it in errors and gives the expected name.
    pub fn from_ron(text: &str, path: &Path) -> Result<StylePreset> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let raw: Raw = ron_text::parse(text, path, SHAPE_HINT)?;
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if raw.name != stem {
            return Err(Error::parse_hint(
                path,
                ron_text::line_of(text, &raw.name),
                format!(
                    "the preset is named `{}` but its file is `{stem}.ron`",
                    raw.name
                ),
                "make the name equal the file name",
            ));
        }
        let (options, options_line) = match raw.options {
            Some(o) => {
                let o = o.trim().get_ron();
                (o.to_string(), ron_text::line_of(text, o))
            }
            None => (String::new(), 0),
        };
        Ok(StylePreset {
            plugin_line: ron_text::line_of(text, &raw.plugin),
            name: raw.name.into_owned(),
            description: raw.description,
            plugin: raw.plugin.into_owned(),
            options,
            options_line,
            betas: raw.betas.into_iter().map(|(c, b)| (c, b.0)).collect(),
            acting: raw.acting.into_iter().map(|(c, g)| (c, g.0)).collect(),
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

/// The bundled presets folder: env `FACETOON_STYLES`, else the presets compiled into the
/// program ([`crate::assets`]).
pub fn default_root() -> PathBuf {
    std::env::var_os("FACETOON_STYLES")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::assets::bundled(crate::assets::Kind::Styles))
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
                assert!(line == Some(3) && message.contains("hard"))
            }
            other => panic!("{other:?}"),
        }
        let syntax = GOOD.replace("plugin: \"sketch\",", "plugin: \"sketch\"");
        match StylePreset::from_ron(&syntax, Path::new("styles/soft.ron")) {
            Err(Error::Parse { line, .. }) => assert!(line >= Some(5), "line {line:?}"),
            other => panic!("{other:?}"),
        }
        let beta = GOOD.replace("4.0", "-1.0");
        assert!(matches!(
            StylePreset::from_ron(&beta, Path::new("styles/soft.ron")),
            Err(Error::Parse { line: Some(7), .. })
        ));
    }

    /// Regression (issue 12): a non-ASCII character in a block comment, or an unknown key,
    /// panicked in the hand-written scanner this module had (byte-index slicing).
    #[test]
    fn non_ascii_comments_and_unknown_keys_do_not_panic() {
        let commented = format!("/* β für die Brauen — ß */\n{GOOD}")
            .replace("    plugin:", "    /* größer β: steifer */ plugin:");
        let p = StylePreset::from_ron(&commented, Path::new("styles/soft.ron")).unwrap();
        assert_eq!((p.plugin_line, p.options_line), (6, 7));
        assert!(p.options.starts_with("(outline_passes: 2"));

        let misspelt = GOOD.replace("    options:", "    /* é */ optoins:");
        match StylePreset::from_ron(&misspelt, Path::new("styles/soft.ron")) {
            Err(Error::Parse {
                line,
                message,
                hint,
                ..
            }) => {
                assert_eq!(line, Some(6));
                assert!(message.contains("unknown key `optoins`"), "{message}");
                assert_eq!(hint.as_deref(), Some("did you mean `options`?"));
            }
            other => panic!("{other:?}"),
        }
        // Every byte position of a multi-byte character, in every field position.
        for (i, _) in GOOD.char_indices() {
            let t = format!("{}/*β*/{}", &GOOD[..i], &GOOD[i..]);
            let _ = StylePreset::from_ron(&t, Path::new("styles/soft.ron"));
        }
    }

    #[test]
    fn acting_gains_are_read_and_checked_with_their_line() {
        let t = GOOD.replace(
            "    betas: {brow_l: 4.0},",
            "    betas: {brow_l: 4.0},\n    acting: {brow_l: 1.6, eye_r: 1.3},",
        );
        let p = StylePreset::from_ron(&t, Path::new("styles/soft.ron")).unwrap();
        assert_eq!(p.acting.len(), 2);
        assert_eq!(p.acting[&Component::BrowL], 1.6);
        assert_eq!(p.acting[&Component::EyeR], 1.3);
        assert!(StylePreset::from_ron(GOOD, Path::new("styles/soft.ron"))
            .unwrap()
            .acting
            .is_empty());
        for bad in ["-0.5", "4.5", "NaN"] {
            let t = t.replace("1.6", bad);
            match StylePreset::from_ron(&t, Path::new("styles/soft.ron")) {
                Err(Error::Parse { line, message, .. }) => {
                    assert_eq!(line, Some(8), "{bad}: {message}");
                    assert!(message.contains("acting gain"), "{bad}: {message}");
                }
                other => panic!("{bad}: {other:?}"),
            }
        }
        let unknown = t.replace("eye_r", "nostril");
        assert!(StylePreset::from_ron(&unknown, Path::new("styles/soft.ron")).is_err());
    }

    #[test]
    fn options_after_a_comment_and_bom_are_found() {
        let t = "\u{feff}StylePreset(name: \"x\", plugin: \"ink\",\n options: /* c */ (a: 1))";
        let p = StylePreset::from_ron(t, Path::new("x.ron")).unwrap();
        assert_eq!((p.options.as_str(), p.options_line), ("(a: 1)", 2));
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
