//! Reading the RON files users write (style presets, schemes, templates, databases): text
//! decoding, parsing through `ron` with errors for people, and line numbers of values.
//!
//! - [`decode`]: UTF-8 with or without a byte-order mark; UTF-16 (with a BOM, or detected by its
//!   NUL bytes) is named as such instead of showing as garbage.
//! - [`parse`]: `ron` with the `implicit_some` extension; every error names the file and line,
//!   says what was expected in words, and for a misspelt field or variant says "did you mean".
//!   Types parsed here use `#[serde(deny_unknown_fields)]`, so a misspelt key is an error.
//! - [`line_of`]: the 1-based line of a slice borrowed from the parsed text (values kept as
//!   borrowed `ron::value::RawValue` or `&str` know where they came from), so later checks can
//!   point at the line without scanning the RON by hand.

use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, Result};

/// Decodes a user's text file: strips a UTF-8 byte-order mark; refuses UTF-16 and other
/// non-UTF-8 text with a message that names the encoding and the file.
pub fn decode(bytes: Vec<u8>, path: &Path) -> Result<String> {
    if is_utf16(&bytes) {
        return Err(utf16_error(path));
    }
    let bytes = strip_bom(bytes);
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count();
        Error::parse_hint(
            path,
            line,
            "the file is not UTF-8 text",
            "save it as UTF-8 (in most editors: File ▸ Save with Encoding ▸ UTF-8)",
        )
    })
}

/// True when `bytes` look like UTF-16 (a UTF-16 byte-order mark, or many NUL bytes at the
/// start, which text never has).
pub fn is_utf16(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0xff, 0xfe])
        || bytes.starts_with(&[0xfe, 0xff])
        || (bytes.len() >= 4
            && bytes.iter().take(64).filter(|&&b| b == 0).count() * 4 >= bytes.len().min(64))
}

/// The error for a UTF-16 (or binary) file.
pub fn utf16_error(path: &Path) -> Error {
    Error::parse_hint(
        path,
        None,
        "the file is UTF-16 text (or binary), not UTF-8",
        "save it as UTF-8 (in most editors: File ▸ Save with Encoding ▸ UTF-8)",
    )
}

/// `bytes` without a leading UTF-8 byte-order mark.
pub fn strip_bom(bytes: Vec<u8>) -> Vec<u8> {
    match bytes.strip_prefix(&[0xef, 0xbb, 0xbf]) {
        Some(rest) => rest.to_vec(),
        None => bytes,
    }
}

/// Parses `text` (the contents of `path`) as RON into `T`. `hint` is shown with syntax errors
/// (say what the file should look like).
pub fn parse<'a, T: Deserialize<'a>>(text: &'a str, path: &Path, hint: &str) -> Result<T> {
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .from_str(text)
        .map_err(|e| spanned_error(e, path, hint))
}

/// An error of `ron` as an [`Error::Parse`] for people.
pub fn spanned_error(e: ron::error::SpannedError, path: &Path, hint: &str) -> Error {
    let line = e.span.start.line.max(1);
    let (message, specific_hint) = describe(&e.code);
    let hint = specific_hint.unwrap_or_else(|| hint.to_string());
    Error::parse_hint(path, line, message, hint)
}

/// What a `ron` error means, in words, and a hint when the error itself suggests one.
fn describe(code: &ron::Error) -> (String, Option<String>) {
    use ron::Error as E;
    let outer = |o: &Option<String>| o.as_ref().map(|o| format!(" in `{o}`")).unwrap_or_default();
    match code {
        E::NoSuchStructField {
            expected,
            found,
            outer: o,
        } => (
            format!("unknown key `{found}`{}", outer(o)),
            Some(suggest(found, expected, "key")),
        ),
        E::NoSuchEnumVariant {
            expected,
            found,
            outer: o,
        } => (
            format!("unknown value `{found}`{}", outer(o)),
            Some(suggest(found, expected, "value")),
        ),
        E::MissingStructField { field, outer: o } => (
            format!("the key `{field}` is missing{}", outer(o)),
            Some(format!("add `{field}: ...`")),
        ),
        E::DuplicateStructField { field, outer: o } => (
            format!("the key `{field}` is given twice{}", outer(o)),
            Some("keep one of them".to_string()),
        ),
        E::ExceededRecursionLimit => (
            "the file is nested too deeply".to_string(),
            Some(
                "brackets nest at most a few levels in facetoon files; look for unclosed brackets"
                    .to_string(),
            ),
        ),
        E::Message(m) => (m.clone(), None),
        other => (other.to_string(), None),
    }
}

/// "did you mean `x`?" for a misspelt name, else the list of accepted names.
pub fn suggest(found: &str, expected: &[&str], what: &str) -> String {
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
        _ if expected.is_empty() => format!("no {what}s are accepted here"),
        _ => format!(
            "accepted {what}s: {}",
            expected
                .iter()
                .map(|e| format!("`{e}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The name of the file's root struct (`Scheme` in `Scheme(...)`), as `ron` reads it; `None`
/// when the root has no name or the text is not RON. Lets `lint` tell a scheme from a preset
/// without scanning the text by hand.
pub fn root_struct_name(text: &str) -> Option<String> {
    /// A struct no file names, so `ron` reports the name it finds.
    #[derive(Deserialize)]
    #[serde(rename = "\u{1}")]
    struct Probe {}
    match ron::from_str::<Probe>(text.strip_prefix('\u{feff}').unwrap_or(text)) {
        Err(ron::error::SpannedError {
            code: ron::Error::ExpectedDifferentStructName { found, .. },
            ..
        }) => Some(found),
        _ => None,
    }
}

/// 1-based line in `text` where `part` starts. `part` must be a slice borrowed from `text`
/// (as `ron` gives for borrowed strings and raw values); otherwise 0 (unknown).
pub fn line_of(text: &str, part: &str) -> usize {
    let start = text.as_ptr() as usize;
    let at = part.as_ptr() as usize;
    if at < start || at + part.len() > start + text.len() {
        return 0;
    }
    let offset = at - start;
    1 + text.as_bytes()[..offset]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// Line numbers of byte offsets in one text, built once (linear time) and looked up by binary
/// search, so asking for the line of every element of a large file stays linear overall.
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    /// The index of `text`.
    pub fn new(text: &str) -> LineIndex {
        let mut starts = vec![0];
        starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        LineIndex { starts }
    }

    /// The 1-based line of byte offset `at`.
    pub fn line(&self, at: usize) -> usize {
        self.starts.partition_point(|&s| s <= at)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct T<'a> {
        name: String,
        #[serde(borrow)]
        options: Option<&'a ron::value::RawValue>,
    }

    #[test]
    fn unknown_keys_name_line_and_suggest() {
        let text = "/* β comment */\n(\n  name: \"a\",\n  optoins: (x: 1),\n)";
        match parse::<T>(text, Path::new("p.ron"), "") {
            Err(Error::Parse {
                line,
                message,
                hint,
                ..
            }) => {
                assert_eq!(line, Some(4));
                assert!(message.contains("optoins"), "{message}");
                assert_eq!(hint.as_deref(), Some("did you mean `options`?"));
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn line_index_matches_counting() {
        let text = "a\nbb\n\nccc";
        let ix = LineIndex::new(text);
        for at in 0..=text.len() {
            assert_eq!(ix.line(at), 1 + text[..at].matches('\n').count(), "{at}");
        }
    }

    #[test]
    fn raw_values_know_their_line() {
        let text = "(\n  name: \"a\",\n\n  options: (x: \"é\"),\n)";
        let t: T = parse(text, Path::new("p.ron"), "").unwrap();
        let raw = t.options.unwrap();
        assert_eq!(line_of(text, raw.get_ron().trim_start()), 4);
        assert_eq!(line_of(text, "elsewhere"), 0);
    }

    #[test]
    fn root_struct_names_are_read_by_ron() {
        assert_eq!(
            root_struct_name("// c\nScheme(name: \"x\", size: 2)").as_deref(),
            Some("Scheme")
        );
        assert_eq!(
            root_struct_name("StylePreset(name: \"β\")").as_deref(),
            Some("StylePreset")
        );
        assert_eq!(root_struct_name("(name: \"x\")"), None);
        assert_eq!(root_struct_name("[1, 2"), None);
    }

    #[test]
    fn decode_handles_bom_and_names_utf16() {
        let mut bom = vec![0xef, 0xbb, 0xbf];
        bom.extend_from_slice(b"(name: \"a\")");
        assert_eq!(decode(bom, Path::new("a.ron")).unwrap(), "(name: \"a\")");
        let utf16: Vec<u8> = "(name: \"a\")"
            .encode_utf16()
            .flat_map(|u| u.to_le_bytes())
            .collect();
        let e = decode(utf16, Path::new("a.ron")).unwrap_err().to_string();
        assert!(e.contains("UTF-16") && e.contains("a.ron"), "{e}");
        let e = decode(b"ok\n\xff\xfe bad".to_vec(), Path::new("b.ron"));
        // starts with text, so not taken for UTF-16; invalid UTF-8 on line 2
        assert!(
            matches!(e, Err(Error::Parse { line: Some(2), .. })),
            "{e:?}"
        );
    }

    #[test]
    fn recursion_limit_is_explained_without_developer_advice() {
        let deep = format!(
            "(name: \"a\", options: {}{})",
            "(".repeat(200),
            ")".repeat(200)
        );
        let e = parse::<T>(&deep, Path::new("d.ron"), "")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("nested too deeply") && !e.contains("recursion_limit"),
            "{e}"
        );
    }
}
