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
        /// How to fix it, when we can tell.
        hint: Option<String>,
    },
}

fn hint_suffix(hint: &Option<String>) -> String {
    hint.as_ref()
        .map(|h| format!("\n  hint: {h}"))
        .unwrap_or_default()
}

impl Error {
    /// An [`Error::Invalid`] with a hint (an empty or blank hint is none).
    pub fn invalid(message: impl Into<String>, hint: impl Into<String>) -> Self {
        let hint = hint.into();
        Error::Invalid {
            message: message.into(),
            hint: (!hint.trim().is_empty()).then_some(hint),
        }
    }

    /// An [`Error::Invalid`] without a hint.
    pub fn invalid_no_hint(message: impl Into<String>) -> Self {
        Error::Invalid {
            message: message.into(),
            hint: None,
        }
    }
}
