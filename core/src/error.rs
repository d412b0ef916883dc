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

/// How messages name a front end's settings: as "the `name` setting", the setting's name in
/// snake_case (`scheme`, `image_size`, `fps`, ...). Core knows no command line; a front end
/// shows each reference in its own terms with [`render_settings`] (the facetoon command line
/// as its flag: `--image-size`). (A style's own options are named "option `name`" and are
/// not settings.)
pub fn setting(name: &str) -> String {
    format!("the `{name}` setting")
}

/// `text` with every "the `name` setting" (see [`setting`]) replaced by `show(name)`.
pub fn render_settings(text: &str, show: impl Fn(&str) -> String) -> String {
    const OPEN: &str = "the `";
    const CLOSE: &str = "` setting";
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(OPEN) {
        let after = &rest[i + OPEN.len()..];
        let name_len = after
            .bytes()
            .take_while(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || *b == b'_')
            .count();
        if name_len > 0 && after[name_len..].starts_with(CLOSE) {
            out.push_str(&rest[..i]);
            out.push_str(&show(&after[..name_len]));
            rest = &after[name_len + CLOSE.len()..];
        } else {
            out.push_str(&rest[..i + OPEN.len()]);
            rest = after;
        }
    }
    out.push_str(rest);
    out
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
        // setting references, shown by a front end in its own terms
        let hint = format!("give {} (WxH), or {}", setting("image_size"), setting("x"));
        assert_eq!(
            hint,
            "give the `image_size` setting (WxH), or the `x` setting"
        );
        let flags = render_settings(&hint, |n| format!("--{}", n.replace('_', "-")));
        assert_eq!(flags, "give --image-size (WxH), or --x");
        for plain in [
            "no setting here",
            "unknown option `x`",
            "the `Not_snake` setting",
            "the `` setting, the `a",
            "",
        ] {
            assert_eq!(render_settings(plain, |_| "!".into()), plain);
        }
        // the SDK's error keeps its hint (or its absence) across the conversion
        let e: Error = facetoon_sdk::Error::invalid("x", "").into();
        assert!(matches!(e, Error::Invalid { hint: None, .. }));
    }
}
