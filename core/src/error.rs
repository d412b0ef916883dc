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
    /// A file's contents are malformed. `line` is 1-based; 0 when unknown.
    #[error("{}{}: {message}{}", file.display(), line_suffix(*line), hint_suffix(hint))]
    Parse {
        /// The file (or a pseudo-name such as `builtin:ibug68`).
        file: PathBuf,
        /// 1-based line, 0 if unknown.
        line: usize,
        /// What is wrong.
        message: String,
        /// How to fix it (may be empty).
        hint: String,
    },
    /// A value is well-formed but not acceptable (wrong point count, unknown name, ...).
    #[error("{message}{}", hint_suffix(hint))]
    Invalid {
        /// What is wrong.
        message: String,
        /// How to fix it (may be empty).
        hint: String,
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

fn line_suffix(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(":{line}")
    }
}

fn hint_suffix(hint: &str) -> String {
    if hint.is_empty() {
        String::new()
    } else {
        format!("\n  hint: {hint}")
    }
}

impl Error {
    /// A [`Error::Parse`] with no hint.
    pub fn parse(file: impl Into<PathBuf>, line: usize, message: impl Into<String>) -> Self {
        Error::Parse {
            file: file.into(),
            line,
            message: message.into(),
            hint: String::new(),
        }
    }

    /// A [`Error::Parse`] with a hint.
    pub fn parse_hint(
        file: impl Into<PathBuf>,
        line: usize,
        message: impl Into<String>,
        hint: impl Into<String>,
    ) -> Self {
        Error::Parse {
            file: file.into(),
            line,
            message: message.into(),
            hint: hint.into(),
        }
    }

    /// An [`Error::Invalid`] with a hint (possibly empty).
    pub fn invalid(message: impl Into<String>, hint: impl Into<String>) -> Self {
        Error::Invalid {
            message: message.into(),
            hint: hint.into(),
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
