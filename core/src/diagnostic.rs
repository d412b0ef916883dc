//! Compiler-style diagnostics: one problem in one file, with a stable code, a severity, where
//! it is (line, column and the byte span of the text at fault, each only when known), what is
//! wrong and how to fix it.
//!
//! Every check of `facetoon lint` produces these (templates, schemes, style presets, plugin
//! manifests); [`CODES`] lists every code with a one-line title, so a code never changes
//! meaning. The CLI renders them with `miette` (source snippet, span marked) or as JSON (the
//! field names below).

use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::Error;

/// How bad a [`Diagnostic`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// The file cannot be used (loading it fails); `lint` exits 1.
    Error,
    /// The file loads, but something looks wrong; `lint --deny-warnings` exits 1.
    Warning,
    /// Information about what a check could not look at; never fails.
    Note,
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Note => "note",
        })
    }
}

/// The text at fault: a byte range of the file and the 1-based column (in characters) where it
/// starts. Invariant: `offset + length` lies within the file's text, on `line`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Span {
    /// 1-based column of the first character, counted in characters.
    pub column: usize,
    /// Byte offset of the first character in the file.
    pub offset: usize,
    /// Length in bytes (≥ 1 unless the line is empty).
    pub length: usize,
}

/// One problem. Invariants: `code` is listed in [`CODES`]; `line` is 1-based; a `span` is only
/// present with a `line`, and lies on that line.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Diagnostic {
    /// Stable code (`T022`): `T` templates, `S` schemes, `P` style presets, `M` plugin manifests.
    pub code: &'static str,
    /// Error, warning or note.
    pub severity: Severity,
    /// The file the problem is in.
    pub file: PathBuf,
    /// 1-based line, when the problem has one.
    pub line: Option<usize>,
    /// Column and byte span, when the text at fault is known (see [`Diagnostic::locate`]).
    pub span: Option<Span>,
    /// What is wrong, as one sentence.
    pub message: String,
    /// How to fix it.
    pub help: Option<String>,
}

/// Every diagnostic code with its severity and title (what the rule checks). Codes are never
/// reused for another meaning.
pub const CODES: &[(&str, Severity, &str)] = &[
    (
        "T001",
        Severity::Error,
        "a template file is missing or cannot be read",
    ),
    (
        "T002",
        Severity::Error,
        "template.ron does not parse (syntax, unknown key, wrong type)",
    ),
    (
        "T003",
        Severity::Error,
        "template.svg cannot be used (XML, unsupported element, limits)",
    ),
    (
        "T004",
        Severity::Error,
        "the template's name differs from its folder",
    ),
    (
        "T005",
        Severity::Error,
        "the template's scheme is unknown or unusable",
    ),
    (
        "T006",
        Severity::Error,
        "a TPS smoothing β is invalid or names no component",
    ),
    (
        "T007",
        Severity::Error,
        "the anchors are missing, incomplete, duplicated or not circles",
    ),
    (
        "T008",
        Severity::Error,
        "the anchors are not a usable face (mirrored, upside down, flat)",
    ),
    (
        "T009",
        Severity::Error,
        "a stroke names an unknown part, role or fill class",
    ),
    (
        "T010",
        Severity::Error,
        "a stroke lacks an order, or a region is open or has no fill",
    ),
    ("T011", Severity::Error, "a width or taper is out of range"),
    (
        "T012",
        Severity::Error,
        "a listed stroke is not drawable in template.svg",
    ),
    (
        "T013",
        Severity::Error,
        "a drawing element lies far off the page",
    ),
    (
        "T014",
        Severity::Error,
        "an SVG element has no id or is not listed in template.ron",
    ),
    ("T015", Severity::Error, "a stroke is listed twice"),
    ("T016", Severity::Warning, "a component has no stroke"),
    (
        "T017",
        Severity::Warning,
        "a stroke lies far from its component's anchors",
    ),
    ("T020", Severity::Error, "two anchors coincide"),
    (
        "T021",
        Severity::Error,
        "the anchors make an ill-conditioned TPS system (too close or collinear)",
    ),
    (
        "T022",
        Severity::Error,
        "anchors numbered in the wrong order (left/right swapped, a curve running backwards)",
    ),
    (
        "T023",
        Severity::Error,
        "an anchor lies outside the drawing (viewBox)",
    ),
    (
        "T024",
        Severity::Warning,
        "a stroke folds over under a builtin expression",
    ),
    (
        "T025",
        Severity::Error,
        "the template fails to render in an installed style",
    ),
    (
        "T026",
        Severity::Error,
        "a template's `kind` is neither `template` nor a part kind",
    ),
    (
        "S001",
        Severity::Error,
        "the scheme file does not parse or cannot be read",
    ),
    (
        "S002",
        Severity::Error,
        "the scheme's size or point coverage is invalid",
    ),
    (
        "S003",
        Severity::Error,
        "a component is missing, repeated, or has a bad curve",
    ),
    ("S004", Severity::Error, "a mirror pair is out of range"),
    ("S005", Severity::Error, "a stable point is out of range"),
    (
        "S006",
        Severity::Error,
        "a point name is unknown or out of range",
    ),
    ("S007", Severity::Error, "the scheme's mean face is invalid"),
    (
        "S010",
        Severity::Warning,
        "a mirror pair joins components that are not mirror images",
    ),
    (
        "S011",
        Severity::Warning,
        "a mirror pair is not a mirror image on the scheme's mean face",
    ),
    (
        "S012",
        Severity::Warning,
        "too few stable points, or all in one component",
    ),
    (
        "S013",
        Severity::Warning,
        "the stable points all lie on one line",
    ),
    (
        "S014",
        Severity::Note,
        "points without a mean position were not checked geometrically",
    ),
    (
        "P001",
        Severity::Error,
        "the style preset does not parse or cannot be read",
    ),
    (
        "P002",
        Severity::Error,
        "the style preset names an unknown or unusable plugin",
    ),
    (
        "P003",
        Severity::Error,
        "the plugin rejects the preset's options",
    ),
    (
        "M001",
        Severity::Error,
        "a plugin manifest (plugin.ron) is invalid",
    ),
];

impl Diagnostic {
    /// A diagnostic of `severity` with code `code`, in `file`, with no location yet.
    pub fn new(
        code: &'static str,
        severity: Severity,
        file: impl Into<PathBuf>,
        message: impl Into<String>,
    ) -> Self {
        debug_assert!(
            CODES.iter().any(|(c, _, _)| *c == code),
            "unlisted code {code}"
        );
        Diagnostic {
            code,
            severity,
            file: file.into(),
            line: None,
            span: None,
            message: message.into(),
            help: None,
        }
    }

    /// An error diagnostic.
    pub fn error(code: &'static str, file: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Diagnostic::new(code, Severity::Error, file, message)
    }

    /// A warning diagnostic.
    pub fn warning(
        code: &'static str,
        file: impl Into<PathBuf>,
        message: impl Into<String>,
    ) -> Self {
        Diagnostic::new(code, Severity::Warning, file, message)
    }

    /// A note.
    pub fn note(code: &'static str, file: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Diagnostic::new(code, Severity::Note, file, message)
    }

    /// At 1-based `line` (`None`: the problem has no single line).
    pub fn at_line(mut self, line: impl Into<Option<usize>>) -> Self {
        self.line = line.into().filter(|&l| l > 0);
        if self.line.is_none() {
            self.span = None;
        }
        self
    }

    /// With a help line (an empty text means none).
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        let h = help.into();
        self.help = (!h.trim().is_empty()).then_some(h);
        self
    }

    /// With a help line when there is one.
    pub fn with_help_opt(self, help: Option<String>) -> Self {
        match help {
            Some(h) => self.with_help(h),
            None => self,
        }
    }

    /// With the byte range `start..end` of `text` (the file's text) as the span; sets the line
    /// and column from it. Out-of-range or non-character-boundary ranges are ignored.
    pub fn with_span(mut self, text: &str, start: usize, end: usize) -> Self {
        if start <= end
            && end <= text.len()
            && text.is_char_boundary(start)
            && text.is_char_boundary(end)
        {
            let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
            self.line = Some(text[..start].matches('\n').count() + 1);
            self.span = Some(Span {
                column: text[line_start..start].chars().count() + 1,
                offset: start,
                length: end - start,
            });
        }
        self
    }

    /// True for [`Severity::Error`].
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// Fills in the span from the line when it is not known yet: on the diagnostic's line of
    /// `text` (the file's text), the last `` `word` `` of the message that occurs there, else
    /// the line without its indentation. Does nothing without a line or with a span already.
    pub fn locate(&mut self, text: &str) {
        self.locate_indexed(text, &line_starts(text));
    }

    /// [`Diagnostic::locate`] with the byte offsets of the starts of `text`'s lines built
    /// once ([`line_starts`]): linear time for many diagnostics on one file.
    pub fn locate_indexed(&mut self, text: &str, starts: &[usize]) {
        let (Some(line), None) = (self.line, self.span) else {
            return;
        };
        let Some(&start) = line.checked_sub(1).and_then(|i| starts.get(i)) else {
            return;
        };
        let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        let row = text[start..end].trim_end_matches('\r');
        let quoted: Vec<&str> = self
            .message
            .split('`')
            .skip(1)
            .step_by(2)
            .filter(|w| !w.is_empty())
            .collect();
        let hit = quoted
            .iter()
            .rev()
            .find_map(|w| find_word(row, w).map(|i| (i, w.len())));
        let (at, len) = match hit {
            Some(h) => h,
            None => {
                let indent = row.len() - row.trim_start().len();
                (indent, row.trim().len())
            }
        };
        if row.is_char_boundary(at) && row.is_char_boundary(at + len) {
            self.span = Some(Span {
                column: row[..at].chars().count() + 1,
                offset: start + at,
                length: len,
            });
        }
    }

    /// [`Diagnostic::locate`] reading the file itself (when it can be read as text).
    pub fn locate_in_file(&mut self) {
        if self.line.is_some() && self.span.is_none() {
            if let Ok(t) = std::fs::read_to_string(&self.file) {
                self.locate(&t);
            }
        }
    }

    /// The short form `file:line:column: severity[CODE]: message` (line and column when
    /// known): the first line of each diagnostic in the text output.
    pub fn headline(&self) -> String {
        format!(
            "{}: {}[{}]: {}",
            self.location(),
            self.severity,
            self.code,
            self.message
        )
    }

    /// `file`, `file:line` or `file:line:column`.
    pub fn location(&self) -> String {
        let mut s = self.file.display().to_string();
        if let Some(l) = self.line {
            s += &format!(":{l}");
            if let Some(sp) = self.span {
                s += &format!(":{}", sp.column);
            }
        }
        s
    }
}

/// The byte offsets of the starts of `text`'s lines (line 1 at index 0).
pub fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect()
}

fn find_word(row: &str, word: &str) -> Option<usize> {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let whole = row.match_indices(word).map(|(i, _)| i).find(|&i| {
        let before = row[..i].chars().next_back().is_none_or(|c| !ident(c));
        let after = row[i + word.len()..]
            .chars()
            .next()
            .is_none_or(|c| !ident(c));
        before && after
    });
    whole.or_else(|| row.find(word))
}

/// `file:line:column: severity[CODE]: message` and, with a help, `\n  help: ...`.
impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.headline())?;
        if let Some(h) = &self.help {
            write!(f, "\n  help: {h}")?;
        }
        Ok(())
    }
}

impl From<Diagnostic> for Error {
    fn from(d: Diagnostic) -> Error {
        Error::Parse {
            file: d.file,
            line: d.line,
            message: d.message,
            hint: d.help,
        }
    }
}

/// Sorts diagnostics by file, line and column (problems without a line first in their file).
pub fn sort(diags: &mut [Diagnostic]) {
    diags.sort_by(|a, b| {
        (&a.file, a.line, a.span.map(|s| s.column)).cmp(&(
            &b.file,
            b.line,
            b.span.map(|s| s.column),
        ))
    });
}

/// The diagnostic for an [`Error`] met while reading `file` (parse errors keep their line).
pub fn from_error(code: &'static str, file: &Path, e: Error) -> Diagnostic {
    match e {
        Error::Parse {
            file: f,
            line,
            message,
            hint,
        } => Diagnostic::error(code, f, message)
            .at_line(line)
            .with_help_opt(hint),
        Error::Invalid { message, hint } => {
            Diagnostic::error(code, file, message).with_help_opt(hint)
        }
        other => Diagnostic::error(code, file, other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_marks_the_quoted_word_on_the_line() {
        let text = "A(\n  name: \"x\",\n    stabel: [1],\n)\n";
        let mut d = Diagnostic::error("S001", "a.ron", "unknown key `stabel`").at_line(3);
        d.locate(text);
        let s = d.span.unwrap();
        assert_eq!(
            (s.column, &text[s.offset..s.offset + s.length]),
            (5, "stabel")
        );
        assert_eq!(d.location(), "a.ron:3:5");
        // No quoted word on the line: the line without indentation.
        let mut d = Diagnostic::error("S001", "a.ron", "bad").at_line(2);
        d.locate(text);
        let s = d.span.unwrap();
        assert_eq!(&text[s.offset..s.offset + s.length], "name: \"x\",");
        assert_eq!(s.column, 3);
        // A line past the end: nothing.
        let mut d = Diagnostic::error("S001", "a.ron", "bad").at_line(40);
        d.locate(text);
        assert_eq!(d.span, None);
        assert_eq!(d.headline(), "a.ron:40: error[S001]: bad");
    }

    #[test]
    fn codes_are_unique() {
        let mut seen = std::collections::BTreeSet::new();
        for (c, _, _) in CODES {
            assert!(seen.insert(*c), "{c} twice");
        }
    }

    #[test]
    fn no_sentinels() {
        let d = Diagnostic::error("T001", "x", "m").at_line(0).with_help("");
        assert_eq!((d.line, d.help), (None, None));
    }
}
