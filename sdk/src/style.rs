//! The style-plugin boundary. A style consumes warped stroke templates ([`Stroke`]s) and returns
//! a vector [`Scene`]. The boundary is deliberately narrow (plain data in, plain data out) so it
//! maps onto a C ABI for dynamically loaded plugins.

use std::collections::BTreeMap;

use kurbo::BezPath;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::scene::{Color, Scene};
use crate::Component;

/// What part of the head a stroke belongs to: one of the seven landmark components, or a
/// non-landmark part that follows the head rigidly.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Part {
    /// Subject's left eye.
    EyeL,
    /// Subject's right eye.
    EyeR,
    /// Subject's left brow.
    BrowL,
    /// Subject's right brow.
    BrowR,
    /// Nose.
    Nose,
    /// Mouth.
    Mouth,
    /// Face contour.
    Contour,
    /// Hair (rigid with the head).
    Hair,
    /// Ears (rigid with the head).
    Ears,
    /// Neck and shoulders (rigid with the head).
    Neck,
    /// Anything else (rigid with the head).
    Other,
}

impl Part {
    /// The landmark component this part follows, if any.
    pub fn component(self) -> Option<Component> {
        Some(match self {
            Part::EyeL => Component::EyeL,
            Part::EyeR => Component::EyeR,
            Part::BrowL => Component::BrowL,
            Part::BrowR => Component::BrowR,
            Part::Nose => Component::Nose,
            Part::Mouth => Component::Mouth,
            Part::Contour => Component::Contour,
            Part::Hair | Part::Ears | Part::Neck | Part::Other => return None,
        })
    }
}

/// What a stroke is for; styles treat roles differently.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// A contour line.
    Outline,
    /// A closed region to fill (skin, hair mass, iris, lips...).
    Fill,
    /// A shadow region (hatched by sketch, cel-shaded by cartoon).
    Shading,
    /// A highlight region (eye glint, lip shine).
    Highlight,
    /// A small detail line (crease, lash, nostril).
    Detail,
}

/// The fill class of a region, which picks its colour from the [`Palette`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FillClass {
    /// Skin.
    Skin,
    /// Skin in shadow.
    SkinShadow,
    /// Hair.
    Hair,
    /// Hair in shadow.
    HairShadow,
    /// Lips.
    Lips,
    /// Mouth interior.
    MouthInterior,
    /// Teeth.
    Teeth,
    /// White of the eye.
    Sclera,
    /// Iris.
    Iris,
    /// Pupil.
    Pupil,
    /// Eye glint / lip shine.
    Highlight,
    /// Eyebrow mass.
    Brow,
    /// Clothing.
    Cloth,
    /// Cheek blush.
    Blush,
}

/// The colours of a character, given by the template (styles may ignore or remap them).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Palette {
    /// Skin.
    pub skin: Color,
    /// Skin in shadow.
    pub skin_shadow: Color,
    /// Hair.
    pub hair: Color,
    /// Hair in shadow.
    pub hair_shadow: Color,
    /// Lips.
    pub lips: Color,
    /// Mouth interior.
    pub mouth_interior: Color,
    /// Teeth.
    pub teeth: Color,
    /// Sclera.
    pub sclera: Color,
    /// Iris.
    pub iris: Color,
    /// Pupil.
    pub pupil: Color,
    /// Highlight.
    pub highlight: Color,
    /// Brows.
    pub brow: Color,
    /// Clothing.
    pub cloth: Color,
    /// Blush.
    pub blush: Color,
    /// Lines (outlines, details).
    pub line: Color,
    /// Background.
    pub background: Color,
}

impl Default for Palette {
    fn default() -> Self {
        Palette {
            skin: Color::rgb(0xf2, 0xd0, 0xb4),
            skin_shadow: Color::rgb(0xd9, 0xa8, 0x8c),
            hair: Color::rgb(0x4a, 0x32, 0x25),
            hair_shadow: Color::rgb(0x2e, 0x1e, 0x16),
            lips: Color::rgb(0xc8, 0x6b, 0x6b),
            mouth_interior: Color::rgb(0x5a, 0x1e, 0x22),
            teeth: Color::rgb(0xfa, 0xf7, 0xf0),
            sclera: Color::rgb(0xfb, 0xfb, 0xf8),
            iris: Color::rgb(0x5b, 0x7a, 0x99),
            pupil: Color::rgb(0x15, 0x12, 0x12),
            highlight: Color::WHITE,
            brow: Color::rgb(0x3b, 0x28, 0x1e),
            cloth: Color::rgb(0x3d, 0x5a, 0x80),
            blush: Color::rgb(0xf0, 0xa0, 0x98),
            line: Color::rgb(0x2a, 0x1d, 0x18),
            background: Color::rgb(0xf6, 0xf1, 0xe7),
        }
    }
}

impl Palette {
    /// The colour of a fill class.
    pub fn color(&self, class: FillClass) -> Color {
        match class {
            FillClass::Skin => self.skin,
            FillClass::SkinShadow => self.skin_shadow,
            FillClass::Hair => self.hair,
            FillClass::HairShadow => self.hair_shadow,
            FillClass::Lips => self.lips,
            FillClass::MouthInterior => self.mouth_interior,
            FillClass::Teeth => self.teeth,
            FillClass::Sclera => self.sclera,
            FillClass::Iris => self.iris,
            FillClass::Pupil => self.pupil,
            FillClass::Highlight => self.highlight,
            FillClass::Brow => self.brow,
            FillClass::Cloth => self.cloth,
            FillClass::Blush => self.blush,
        }
    }
}

/// One warped stroke of a template, in output (scene) coordinates, with its rendering rules.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stroke {
    /// The SVG path id it came from (stable across frames: seed randomness with it).
    pub id: String,
    /// Geometry in scene units.
    pub path: BezPath,
    /// Which part of the head.
    pub part: Part,
    /// What it is for.
    pub role: Role,
    /// Drawing order (lower first).
    pub order: i32,
    /// Nominal line width in scene units (already scaled to the output).
    pub width: f64,
    /// Pressure taper in [0, 1]: 0 constant width, 1 tapering to a point at both ends.
    pub taper: f64,
    /// True for a closed curve.
    pub closed: bool,
    /// Fill class of a region (roles `fill`, `shading`, `highlight`).
    pub fill: Option<FillClass>,
    /// Style passes this stroke takes part in (e.g. `"outline"`, `"fill"`, `"hatch"`);
    /// empty means every pass the style has for its role.
    pub passes: Vec<String>,
    /// Where the stroke may show (scene units), set by the rig: irises, pupils, glints and
    /// the white of the eye are clipped to the opening between the lids, teeth to the
    /// inner-lip opening. Styles clip everything they draw for the stroke to it
    /// ([`kit::draw_clipped`]); `None` = unclipped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip: Option<BezPath>,
}

/// Everything a style sees for one frame.
#[derive(Clone, Debug)]
pub struct StyleInput<'a> {
    /// The warped strokes, in template order.
    pub strokes: &'a [Stroke],
    /// Canvas width in scene units (pixels).
    pub width: f64,
    /// Canvas height.
    pub height: f64,
    /// The face's size in scene units (outer-eye-corner distance); scale style details by it.
    pub face_scale: f64,
    /// The character's colours.
    pub palette: &'a Palette,
    /// Seed for all randomness. Same seed ⇒ same output; styles must not vary it per frame.
    pub seed: u64,
    /// Frame index in an animation (0 for a still).
    pub frame: usize,
    /// Style options as RON text (a style preset's `options`), empty for the defaults.
    pub options: &'a str,
}

/// A style plugin. Implementations must be deterministic in `(input, seed)` and must not panic
/// on any input (return an error instead).
pub trait Style: Send + Sync {
    /// Short name (`sketch`, `cartoon`, `ink`).
    fn name(&self) -> &str;
    /// One line for `--help` and listings.
    fn description(&self) -> &str;
    /// Renders one frame.
    fn render(&self, input: &StyleInput<'_>) -> Result<Scene>;
    /// Per-component TPS smoothing β this style prefers (overrides the template's defaults).
    fn beta_overrides(&self) -> BTreeMap<Component, f64> {
        BTreeMap::new()
    }
    /// The style's acting curve: per-component gains on each frame's motion from the neutral
    /// face, applied before the animation warp (1 = as transferred; a component left out
    /// keeps 1), so a cartoon can act bigger than an ink portrait from the same performance.
    /// Presets override it (`acting: {brow_l: 1.6}`); gains are in [`ACTING_RANGE`].
    fn acting(&self) -> BTreeMap<Component, f64> {
        BTreeMap::new()
    }
}

impl<T: Style + ?Sized> Style for Box<T> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn description(&self) -> &str {
        (**self).description()
    }
    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        (**self).render(input)
    }
    fn beta_overrides(&self) -> BTreeMap<Component, f64> {
        (**self).beta_overrides()
    }
    fn acting(&self) -> BTreeMap<Component, f64> {
        (**self).acting()
    }
}

/// Allowed acting gains (inclusive): 0 freezes a part, 4 is the most a face survives.
pub const ACTING_RANGE: (f64, f64) = (0.0, 4.0);

/// Helpers every style plugin needs, so each plugin holds only its look.
pub mod kit {
    use std::panic::{catch_unwind, AssertUnwindSafe};

    use serde::de::DeserializeOwned;

    use super::{Stroke, StyleInput};
    use crate::error::{Error, Result};
    use crate::scene::Scene;

    /// An [`Error::Style`] of style `style`.
    pub fn error(style: &str, message: String) -> Error {
        Error::Style {
            style: style.to_string(),
            message,
        }
    }

    /// Runs a style's drawing function, turning a panic into an [`Error::Style`]: the plugin
    /// boundary never unwinds (a requirement for C-ABI plugins).
    pub fn guarded(style: &str, draw: impl FnOnce() -> Result<Scene>) -> Result<Scene> {
        catch_unwind(AssertUnwindSafe(draw))
            .unwrap_or_else(|_| Err(error(style, "internal error while drawing".to_string())))
    }

    /// Parses RON options: empty text gives the defaults, and the outer parentheses may be
    /// left off (`line_scale: 2.0` = `(line_scale: 2.0)`). Validation is the caller's.
    pub fn parse_options<T: DeserializeOwned + Default>(style: &str, text: &str) -> Result<T> {
        // Errors name the option, what was expected and the line (see `kit_options`).
        crate::kit_options::parse(style, text)
    }

    /// Checks that the canvas size and face scale are positive, finite numbers.
    pub fn check_canvas(style: &str, input: &StyleInput<'_>) -> Result<()> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !ok(input.width) || !ok(input.height) || !ok(input.face_scale) {
            return Err(error(
                style,
                format!(
                    "the canvas ({} × {}) and face scale ({}) must be positive numbers",
                    input.width, input.height, input.face_scale
                ),
            ));
        }
        Ok(())
    }

    /// True when the stroke takes part in pass `name`: listed in its `passes`, or `default`
    /// (the role's usual passes) when the list is empty.
    pub fn in_pass(s: &Stroke, name: &str, default: bool) -> bool {
        if s.passes.is_empty() {
            default
        } else {
            s.passes.iter().any(|p| p == name)
        }
    }

    /// Runs `draw` (which adds the items of one stroke to `scene`) and clips those items to
    /// the stroke's [`Stroke::clip`], if any.
    pub fn draw_clipped(scene: &mut Scene, s: &Stroke, draw: impl FnOnce(&mut Scene)) {
        let start = scene.items.len();
        draw(scene);
        if let Some(c) = &s.clip {
            scene.clip_from(start, c);
        }
    }

    /// Scene order of a stroke's layer: `order · 4 + layer`, saturating, so a style can put up
    /// to four layers (fill, shading, lines, details) per stroke without reordering strokes.
    pub fn item_order(stroke: &Stroke, layer: i32) -> i32 {
        stroke.order.saturating_mul(4).saturating_add(layer)
    }
}
