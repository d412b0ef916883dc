//! The error a style returns. Messages are for end users: complete sentences, no jargon.

/// Result alias of the SDK.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What went wrong in a style or with a scene.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A style failed (bad options, bad canvas, an internal error, ...).
    #[error("style `{style}` failed: {message}")]
    Style {
        /// The style's name.
        style: String,
        /// What went wrong.
        message: String,
    },
    /// A value is well-formed but not acceptable (a scene too large to rasterise, ...).
    #[error("{message}{}", hint_suffix(hint))]
    Invalid {
        /// What is wrong.
        message: String,
        /// How to fix it (may be empty).
        hint: String,
    },
}

fn hint_suffix(hint: &str) -> String {
    if hint.is_empty() {
        String::new()
    } else {
        format!("\n  hint: {hint}")
    }
}

impl Error {
    /// An [`Error::Invalid`] with a hint (possibly empty).
    pub fn invalid(message: impl Into<String>, hint: impl Into<String>) -> Self {
        Error::Invalid {
            message: message.into(),
            hint: hint.into(),
        }
    }
}
