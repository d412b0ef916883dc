//! [`kit::parse_options`](crate::kit::parse_options): a style's RON options read with errors
//! for people. Every problem names the option (and for a misspelt one says "did you mean"),
//! says what was expected in words, and gives the line in the options text. The option at
//! fault is located through `ron` itself (the options are read a second time as borrowed
//! `name: value` entries whose positions are exact), never by scanning the text by hand.

use std::fmt;

use ron::error::{Position, SpannedError};
use ron::value::RawValue;
use serde::de::{DeserializeOwned, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::error::{Error, Result};

/// Parses RON options (see [`crate::kit::parse_options`]).
pub(crate) fn parse<T: DeserializeOwned + Default>(style: &str, text: &str) -> Result<T> {
    let t = text.trim();
    if t.is_empty() {
        return Ok(T::default());
    }
    // Wrapping adds one character on the first line: lines in `src` are lines in `text`.
    let src = if t.starts_with('(') || t.starts_with("Options") {
        text.to_string()
    } else {
        format!("({text})")
    };
    ron::from_str(&src).map_err(|e| Error::Style {
        style: style.to_string(),
        message: explain(&src, &e),
    })
}

/// The options as `name: value` entries borrowed from the text (so their positions are exact).
struct Entries<'a>(Vec<(&'a str, &'a RawValue)>);

impl<'de> Deserialize<'de> for Entries<'de> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Entries<'de>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("options as (name: value, ...)")
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                mut m: A,
            ) -> std::result::Result<Entries<'de>, A::Error> {
                let mut out = Vec::new();
                while let Some(e) = m.next_entry::<&'de str, &'de RawValue>()? {
                    out.push(e);
                }
                Ok(Entries(out))
            }
        }
        d.deserialize_any(V)
    }
}

/// Line and column of byte `at` of `src`, counted as `ron` counts them (1-based, columns in
/// characters), so they compare with the positions of its errors.
fn position(src: &str, at: usize) -> Position {
    let before = &src[..at];
    let line = 1 + before.chars().filter(|&c| c == '\n').count();
    let col = 1 + before.chars().rev().take_while(|&c| c != '\n').count();
    Position { line, col }
}

/// Byte offset of `part` (a slice borrowed from `src`) in `src`.
fn offset(src: &str, part: &str) -> Option<usize> {
    let start = src.as_ptr() as usize;
    let at = part.as_ptr() as usize;
    (at >= start && at + part.len() <= start + src.len()).then(|| at - start)
}

/// The option whose entry the error at `at` lies in: the last one whose name starts before it.
fn option_at(src: &str, at: Position) -> Option<(String, Position)> {
    let entries: Entries = ron::from_str(src).ok()?;
    let before = |p: &Position| (p.line, p.col) <= (at.line, at.col);
    entries
        .0
        .iter()
        .filter_map(|(k, _)| Some((k.to_string(), position(src, offset(src, k)?))))
        .rfind(|(_, p)| before(p))
}

/// What went wrong, for people: the option, what was expected, where (line in the options).
fn explain(src: &str, e: &SpannedError) -> String {
    use ron::Error as E;
    let line = |l: usize| format!(" (line {} of the options)", l.max(1));
    match &e.code {
        E::NoSuchStructField {
            expected, found, ..
        } => format!(
            "unknown option `{found}`{}: {}",
            line(e.span.start.line),
            suggest(found, expected)
        ),
        E::DuplicateStructField { field, .. } => format!(
            "option `{field}` is given twice{}: keep one",
            line(e.span.start.line)
        ),
        E::MissingStructField { field, .. } => {
            format!("option `{field}` is missing: add `{field}: ...`")
        }
        E::ExceededRecursionLimit => format!(
            "the options are nested too deeply{}: options are `name: value` pairs; look for unclosed brackets",
            line(e.span.start.line)
        ),
        code => {
            let what = expected(code);
            match option_at(src, e.span.start) {
                Some((name, at)) => format!(
                    "option `{name}`{}: {what}",
                    line(at.line)
                ),
                None => format!(
                    "cannot read the options{}: {what}; write them as (name: value, ...), e.g. (line_scale: 1.5)",
                    line(e.span.start.line)
                ),
            }
        }
    }
}

/// A `ron` error as what was expected, in words.
fn expected(code: &ron::Error) -> String {
    use ron::Error as E;
    match code {
        E::ExpectedFloat => "expected a number, e.g. 0.5".to_string(),
        E::ExpectedInteger => "expected a whole number, e.g. 3".to_string(),
        E::ExpectedBoolean => "expected `true` or `false`".to_string(),
        E::ExpectedString | E::ExpectedStringEnd => {
            "expected text in double quotes, e.g. \"#202020\"".to_string()
        }
        E::ExpectedOption => "expected `Some(...)` or `None`".to_string(),
        E::ExpectedArray | E::ExpectedArrayEnd => "expected a list, e.g. [1, 2]".to_string(),
        E::InvalidValueForType { expected, found } => {
            format!("expected {expected}, found {found}")
        }
        E::NoSuchEnumVariant {
            expected, found, ..
        } => format!("unknown value `{found}`: {}", suggest(found, expected)),
        E::Message(m) => m.clone(),
        other => {
            let s = other.to_string();
            let mut c = s.chars();
            match c.next() {
                Some(f) => f.to_lowercase().chain(c).collect(),
                None => s,
            }
        }
    }
}

/// "did you mean `x`?" for a misspelt name, else the list of accepted names.
fn suggest(found: &str, expected: &[&str]) -> String {
    let best = expected
        .iter()
        .map(|e| {
            (
                strsim::damerau_levenshtein(&found.to_lowercase(), &e.to_lowercase()),
                e,
            )
        })
        .min_by_key(|(d, _)| *d);
    match best {
        Some((d, e)) if d <= found.chars().count().div_ceil(3).max(1) => {
            format!("did you mean `{e}`?")
        }
        _ if expected.is_empty() => "this style takes no options".to_string(),
        _ => format!(
            "options are {}",
            expected
                .iter()
                .map(|e| format!("`{e}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use crate::kit::parse_options;

    #[derive(Debug, Default, Deserialize, PartialEq)]
    #[serde(default, deny_unknown_fields)]
    struct Options {
        line_scale: f64,
        rows: u32,
        outline: bool,
        ink: String,
    }

    fn err(text: &str) -> String {
        match parse_options::<Options>("demo", text) {
            Err(crate::Error::Style { style, message }) => {
                assert_eq!(style, "demo");
                message
            }
            other => panic!("{text:?} gave {other:?}"),
        }
    }

    #[test]
    fn good_options_parse_with_or_without_parentheses() {
        let want = Options {
            line_scale: 2.0,
            rows: 3,
            outline: true,
            ink: "#000000".into(),
        };
        let t = "line_scale: 2.0, rows: 3, outline: true, ink: \"#000000\"";
        assert_eq!(parse_options::<Options>("demo", t).unwrap(), want);
        assert_eq!(
            parse_options::<Options>("demo", &format!("({t})")).unwrap(),
            want
        );
        assert_eq!(
            parse_options::<Options>("demo", "  \n").unwrap(),
            Options::default()
        );
    }

    #[test]
    fn unknown_option_gets_did_you_mean_and_line() {
        let m = err("line_scale: 2.0,\n  rwos: 3");
        assert!(m.contains("unknown option `rwos`"), "{m}");
        assert!(m.contains("did you mean `rows`?"), "{m}");
        assert!(m.contains("line 2 of the options"), "{m}");
        let m = err("zzzzzz: 1");
        assert!(m.contains("options are `line_scale`, `rows`"), "{m}");
    }

    #[test]
    fn wrong_types_name_the_option_and_what_was_expected() {
        let m = err("line_scale: 2.0,\n\n ink: \"#fff\",\n rows: \"three\"");
        assert!(
            m.starts_with("option `rows` (line 4 of the options)"),
            "{m}"
        );
        assert!(m.contains("whole number") || m.contains("expected"), "{m}");
        assert!(!m.contains("Expected"), "{m}");
        let m = err("(outline: 1)");
        assert!(m.starts_with("option `outline` (line 1"), "{m}");
        assert!(m.contains("`true` or `false`"), "{m}");
        let m = err("line_scale: \"big\"");
        assert!(m.starts_with("option `line_scale`"), "{m}");
        assert!(m.contains("number"), "{m}");
        let m = err("ink: 3");
        assert!(
            m.starts_with("option `ink`") && m.contains("double quotes"),
            "{m}"
        );
    }

    #[test]
    fn duplicates_and_syntax_errors_are_explained() {
        let m = err("rows: 1,\nrows: 2");
        assert!(
            m.contains("`rows` is given twice") && m.contains("line 2"),
            "{m}"
        );
        let m = err("rows: 1,, rows");
        assert!(m.contains("line 1 of the options"), "{m}");
        let deep = format!("rows: {}1{}", "[".repeat(300), "]".repeat(300));
        let m = err(&deep);
        assert!(!m.contains("recursion_limit"), "{m}");
    }
}
