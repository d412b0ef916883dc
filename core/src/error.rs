//! One error type for the whole engine. Every variant says *where* (file, line when known),
//! *what* is wrong, and, where we can tell, *how to fix it*.

use std::path::PathBuf;

/// Result alias used throughout facetoon-core.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Errors of facetoon-core. Messages are meant for end users: complete sentences, no jargon.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// A file's contents are malformed.
    #[error("{}{}: {message}{}", file.display(), line_suffix(*line), hint_suffix(hint))]
    Parse {
        /// The file (or a pseudo-name such as `builtin:ibug68`).
        file: PathBuf,
        /// The 1-based line, when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
        /// How to fix it, when we can tell.
        hint: Option<String>,
    },
    /// A value is well-formed but not acceptable (wrong point count, unknown name, ...).
    #[error("{message}{}", hint_suffix(hint))]
    Invalid {
        /// What is wrong.
        message: String,
        /// How to fix it, when we can tell.
        hint: Option<String>,
    },
    /// A numerical step failed (singular system, no convergence, ...).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A style plugin failed.
    #[error("style `{style}` failed: {message}")]
    Style {
        /// The style's name.
        style: String,
        /// What went wrong.
        message: String,
    },
}

fn line_suffix(line: Option<usize>) -> String {
    line.map(|l| format!(":{l}")).unwrap_or_default()
}

fn hint_suffix(hint: &Option<String>) -> String {
    hint.as_ref()
        .map(|h| format!("\n  hint: {h}"))
        .unwrap_or_default()
}

/// Lines are 1-based: a line of 0 (a computed "no line") is no line.
fn known_line(line: impl Into<Option<usize>>) -> Option<usize> {
    line.into().filter(|&l| l > 0)
}

/// A hint that says nothing (empty or blank) is no hint.
fn known_hint(hint: impl Into<String>) -> Option<String> {
    let h = hint.into();
    (!h.trim().is_empty()).then_some(h)
}

impl Error {
    /// A [`Error::Parse`] at a 1-based `line` (`None` when unknown), with no hint.
    pub fn parse(
        file: impl Into<PathBuf>,
        line: impl Into<Option<usize>>,
        message: impl Into<String>,
    ) -> Self {
        Error::Parse {
            file: file.into(),
            line: known_line(line),
            message: message.into(),
            hint: None,
        }
    }

    /// A [`Error::Parse`] at a 1-based `line` (`None` when unknown), with a hint.
    pub fn parse_hint(
        file: impl Into<PathBuf>,
        line: impl Into<Option<usize>>,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        Error::Parse {
            file: file.into(),
            line: known_line(line),
            message: message.into(),
            hint: known_hint(hint),
        }
    }

    /// An [`Error::Invalid`] with a hint.
    pub fn invalid(message: impl Into<String>, hint: impl Into<String>) -> Self {
        Error::Invalid {
            message: message.into(),
            hint: known_hint(hint),
        }
    }

    /// An [`Error::Invalid`] without a hint.
    pub fn invalid_no_hint(message: impl Into<String>) -> Self {
        Error::Invalid {
            message: message.into(),
            hint: None,
        }
    }

    /// An [`Error::Io`] for `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}

impl From<facetoon_sdk::Error> for Error {
    fn from(e: facetoon_sdk::Error) -> Self {
        match e {
            facetoon_sdk::Error::Style { style, message } => Error::Style { style, message },
            facetoon_sdk::Error::Invalid { message, hint } => Error::Invalid { message, hint },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No sentinels: an unknown line and an absent hint are `None`, and the message shows
    /// neither (`file: message`, no `:0`, no empty hint line).
    #[test]
    fn unknown_lines_and_absent_hints_are_none() {
        let e = Error::parse("a.ron", None, "bad");
        assert!(
            matches!(
                &e,
                Error::Parse {
                    line: None,
                    hint: None,
                    ..
                }
            ),
            "{e:?}"
        );
        assert_eq!(e.to_string(), "a.ron: bad");
        // a computed line of 0 and a blank hint are none too
        let e = Error::parse_hint("a.ron", 0, "bad", "  ");
        assert!(
            matches!(
                &e,
                Error::Parse {
                    line: None,
                    hint: None,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = Error::parse_hint("a.ron", 3, "bad", "write `x`");
        assert!(
            matches!(&e, Error::Parse { line: Some(3), hint: Some(h), .. } if h == "write `x`"),
            "{e:?}"
        );
        assert_eq!(e.to_string(), "a.ron:3: bad\n  hint: write `x`");
        let e = Error::invalid_no_hint("too big");
        assert!(matches!(&e, Error::Invalid { hint: None, .. }));
        assert_eq!(e.to_string(), "too big");
        assert_eq!(
            Error::invalid("too big", "use less").to_string(),
            "too big\n  hint: use less"
        );
        // the SDK's error keeps its hint (or its absence) across the conversion
        let e: Error = facetoon_sdk::Error::invalid("x", "").into();
        assert!(matches!(e, Error::Invalid { hint: None, .. }));
    }
}
