//! The seven facial components of the method (which landmark group a stroke follows).

use serde::{Deserialize, Serialize};

/// The seven facial components of the method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Component {
    /// The subject's left eye (image right).
    EyeL,
    /// The subject's right eye (image left).
    EyeR,
    /// The subject's left eyebrow (image right).
    BrowL,
    /// The subject's right eyebrow (image left).
    BrowR,
    /// The nose (bridge and base).
    Nose,
    /// The mouth (outer and, where the scheme has it, inner lip line).
    Mouth,
    /// The face contour (jaw line).
    Contour,
}

impl Component {
    /// All seven components, in a fixed order.
    pub const ALL: [Component; 7] = [
        Component::EyeL,
        Component::EyeR,
        Component::BrowL,
        Component::BrowR,
        Component::Nose,
        Component::Mouth,
        Component::Contour,
    ];

    /// The snake_case name used in files (`eye_l`, ..., `contour`).
    pub fn name(self) -> &'static str {
        match self {
            Component::EyeL => "eye_l",
            Component::EyeR => "eye_r",
            Component::BrowL => "brow_l",
            Component::BrowR => "brow_r",
            Component::Nose => "nose",
            Component::Mouth => "mouth",
            Component::Contour => "contour",
        }
    }

    /// Parses a snake_case name.
    pub fn from_name(s: &str) -> Option<Component> {
        Component::ALL.into_iter().find(|c| c.name() == s)
    }
}

impl std::fmt::Display for Component {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
