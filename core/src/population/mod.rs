//! The bundled default population — **entirely synthetic**.
//!
//! facetoon needs a database of people showing expressions (for the expression transfer) and
//! a performer to drive builtin animations. So that it runs with no data of the user's, this
//! module *synthesises* them; no landmark of any real person or dataset is stored or copied.
//!
//! - [`mean_face`]: a mean neutral frontal iBUG-68 face constructed from published facial
//!   anthropometry (Farkas' norms; the numbers are listed in [`MEASURES`] and
//!   [`anthropometry`]). Validated, not fitted: `tests/population_validation.rs` compares it
//!   after similarity Procrustes with real 68-point faces and reports the error.
//! - [`generate`] / [`default_population`]: synthetic identities varying the mean face's
//!   measures with their anthropometric SDs (plus small asymmetry), each with every prototype
//!   expression of [`EXPRESSIONS`] built from FACS action units ([`apply_action_units`]).
//! - [`builtin_sequence`]: synthetic performances (neutral → apex → neutral, with a little
//!   rigid head motion) by a synthetic [`performer_neutral`], in a 512 × 512 pixel frame.
//! - [`sample_face`]: the default synthetic target face.
//!
//! Everything is deterministic: a seed fully determines a population (SplitMix64, no external
//! RNG), on every platform.

pub mod action_units;
pub mod anthropometry;
mod curves;
mod rng;

use std::sync::OnceLock;

use kurbo::{Affine, Vec2};

pub use action_units::{
    apply_action_units, expression_aus, try_apply_action_units, ActionUnit, Gains, EXPRESSIONS,
    HALF_EXPRESSIONS,
};
pub use anthropometry::{to_pixels, Identity, Measure, MEASURES, ORIGIN_PX, PX_PER_MM};

use crate::error::{Error, Result};
use crate::geometry::Shape;
use rng::{mix, SplitMix64};

/// Seed of the [`default_population`] (synthetic).
pub const DEFAULT_SEED: u64 = 0xFACE_700B_2024_0001;
/// Number of people in the [`default_population`] (synthetic).
pub const DEFAULT_PEOPLE: usize = 40;
/// Seed of the synthetic performer of the builtin sequences (not a population seed).
const PERFORMER_SEED: u64 = 0x9E4F_0A3E_5EED_0002;
/// Seed of the synthetic default target face.
const SAMPLE_SEED: u64 = 0x5A3F_1EFA_CE00_0003;

/// A synthetic population. Invariant: people are in generation order with distinct ids.
#[derive(Clone, Debug, PartialEq)]
pub struct Population {
    /// The synthetic people.
    pub people: Vec<Person>,
}

/// One synthetic person: a neutral face and the same face with each expression, all ibug68
/// shapes in the 512 × 512 pixel frame. Invariant: every expression shape has 68 points and
/// equals `apply_action_units(neutral, expression_aus(name), gains)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Person {
    /// Identifier, `synthetic_000`, `synthetic_001`, ...
    pub id: String,
    /// The neutral face.
    pub neutral: Shape,
    /// `(name, shape)` for every [`EXPRESSIONS`] name at apex, then every
    /// [`HALF_EXPRESSIONS`] name as `<name>_half`.
    pub expressions: Vec<(String, Shape)>,
    /// The person's expressiveness (AU gains and left/right asymmetry).
    pub gains: Gains,
}

/// The synthetic mean neutral frontal face (ibug68, 512 × 512 pixel frame, mean zy–zy = 260 px):
/// [`Identity::mean`] built by [`Identity::shape_mm`] and mapped by [`to_pixels`].
pub fn mean_face() -> Shape {
    to_pixels(&Identity::mean().shape_mm())
}

/// Seed of person `index` of a population seeded `seed`: a SplitMix64 hash, so person `i` is
/// the same whatever `n_people` is (populations with one seed are prefixes of each other).
fn person_seed(seed: u64, index: usize) -> u64 {
    mix(seed ^ mix(index as u64 + 1))
}

/// Person-specific expressiveness drawn from `seed`: each AU gain `exp(0.18·z)` and the
/// asymmetry `0.07·z`, with `z` standard normal truncated at ±2 (gains 0.70–1.43, asymmetry
/// within ±0.14). Modelling assumptions.
fn gains_from_seed(seed: u64) -> Gains {
    let mut rng = SplitMix64::new(mix(seed ^ 0x6A1E_5000));
    // The AUs added later (L10, AU16) draw after the asymmetry, so that the older gains of
    // every person stay what they were.
    let later = [
        ActionUnit::UnilateralUpperLipRaiser,
        ActionUnit::LowerLipDepressor,
    ];
    let mut au = [1.0; ActionUnit::COUNT];
    for a in ActionUnit::ALL.into_iter().filter(|a| !later.contains(a)) {
        au[a.index()] = (0.18 * rng.normal(2.0)).exp();
    }
    let asymmetry = 0.07 * rng.normal(2.0);
    for a in later {
        au[a.index()] = (0.18 * rng.normal(2.0)).exp();
    }
    Gains { au, asymmetry }
}

/// A synthetic person from an identity seed: neutral, gains, every expression.
fn person(id: String, seed: u64) -> Person {
    let neutral = to_pixels(&Identity::from_seed(seed).shape_mm());
    let gains = gains_from_seed(seed);
    let mut expressions = Vec::new();
    let names = EXPRESSIONS.iter().map(|s| s.to_string());
    for name in names.chain(HALF_EXPRESSIONS.iter().map(|s| format!("{s}_half"))) {
        let aus = expression_aus(&name).expect("builtin expression names are known");
        expressions.push((name, apply_action_units(&neutral, &aus, &gains)));
    }
    Person {
        id,
        neutral,
        expressions,
        gains,
    }
}

/// Generates `n_people` **synthetic** people (no real person's data) from `seed`. Deterministic: equal arguments give
/// equal populations, and `generate(n, s)` is a prefix of `generate(m, s)` for `n ≤ m`.
pub fn generate(n_people: usize, seed: u64) -> Population {
    let people = (0..n_people)
        .map(|i| person(format!("synthetic_{i:03}"), person_seed(seed, i)))
        .collect();
    Population { people }
}

/// The bundled synthetic population: `generate(DEFAULT_PEOPLE, DEFAULT_SEED)`, computed once.
pub fn default_population() -> &'static Population {
    static POP: OnceLock<Population> = OnceLock::new();
    POP.get_or_init(|| generate(DEFAULT_PEOPLE, DEFAULT_SEED))
}

/// The synthetic performer's neutral face (512 × 512 pixel frame). Its seed is not a
/// population seed, so the performer is not in any generated population.
pub fn performer_neutral() -> Shape {
    to_pixels(&Identity::from_seed(PERFORMER_SEED).shape_mm())
}

/// The performer's gains: slightly more expressive than average (1.1), mild asymmetry.
fn performer_gains() -> Gains {
    Gains {
        au: [1.1; ActionUnit::COUNT],
        asymmetry: 0.04,
    }
}

/// The default synthetic target face (not the performer, not in any population), in the
/// 512 × 512 pixel frame with its landmark box centred and its width (0–16) scaled to 260 px.
pub fn sample_face() -> Shape {
    let s = Identity::from_seed(SAMPLE_SEED).shape_mm();
    let width = s.points[0].distance(s.points[16]);
    let b = s.bounds().unwrap_or_default();
    let k = 260.0 / width;
    let a = Affine::translate((256.0, 256.0))
        * Affine::scale(k)
        * Affine::translate(-b.center().to_vec2());
    s.transformed(a)
}

/// Names of the builtin **synthetic** sequences (performed by the synthetic performer).
pub const BUILTIN_SEQUENCES: &[&str] = &[
    "happy", "sad", "surprise", "anger", "disgust", "fear", "blink", "talk",
];

/// Keyframes of a builtin sequence: `(frame count, [(expression or "neutral", hold)])`.
fn plan(name: &str) -> Option<(usize, &'static [&'static str])> {
    Some(match name {
        "happy" => (37, &["happy"]),
        "sad" => (41, &["sad"]),
        "surprise" => (33, &["surprise"]),
        "anger" => (37, &["anger"]),
        "disgust" => (37, &["disgust"]),
        "fear" => (37, &["fear"]),
        "blink" => (11, &["blink"]),
        "talk" => (
            73,
            &["talk_a", "talk_m", "talk_e", "talk_o", "talk_a", "talk_m"],
        ),
        _ => return None,
    })
}

/// A builtin synthetic sequence by name (`happy` or `builtin:happy`; see [`BUILTIN_SEQUENCES`]):
/// the performer going neutral → apex → neutral (talk: through a cycle of visemes), with
/// smooth easing `w(t) = sin²(πt)` so the middle frame is the apex, plus a small rigid head
/// motion (see [`head_motion`]). Frame 0 is exactly [`performer_neutral`]; shapes are in
/// pixel coordinates of a 512 × 512 image. Unknown names give an [`Error::Invalid`].
pub fn builtin_sequence(name: &str) -> Result<Vec<Shape>> {
    let key = name.strip_prefix("builtin:").unwrap_or(name);
    let (frames, keys) = plan(key).ok_or_else(|| {
        Error::invalid(
            format!("unknown builtin sequence `{name}`"),
            format!(
                "builtin sequences are {} (optionally prefixed `builtin:`)",
                BUILTIN_SEQUENCES.join(", ")
            ),
        )
    })?;
    let neutral = performer_neutral();
    let gains = performer_gains();
    let pivot = neutral.centroid();
    let mut out = Vec::with_capacity(frames);
    for f in 0..frames {
        let t = f as f64 / (frames - 1) as f64;
        let aus = if keys.len() == 1 {
            scaled(keys[0], ease(t))
        } else {
            viseme_blend(keys, t)
        };
        let face = apply_action_units(&neutral, &aus, &gains);
        out.push(if f == 0 {
            face
        } else {
            face.transformed(head_motion(t, pivot))
        });
    }
    Ok(out)
}

/// `w(t) = sin²(πt)`: 0 at both ends, 1 at `t = ½`, zero slope at the ends and the apex.
fn ease(t: f64) -> f64 {
    (std::f64::consts::PI * t).sin().powi(2)
}

/// The AUs of expression `name` scaled by `w`.
fn scaled(name: &str, w: f64) -> Vec<(ActionUnit, f64)> {
    expression_aus(name)
        .unwrap_or_default()
        .into_iter()
        .map(|(a, v)| (a, v * w))
        .collect()
}

/// Talk: the visemes `keys` are spread over `t ∈ [0, 1]` with neutral at both ends; between
/// consecutive keys the AU intensities cross-fade with a smoothstep.
fn viseme_blend(keys: &[&str], t: f64) -> Vec<(ActionUnit, f64)> {
    let n = keys.len() + 1; // intervals: neutral, keys..., neutral
    let x = t * n as f64;
    let i = (x.floor() as usize).min(n - 1);
    let u = x - i as f64;
    let s = u * u * (3.0 - 2.0 * u);
    let key = |k: usize| {
        if k == 0 || k > keys.len() {
            None
        } else {
            Some(keys[k - 1])
        }
    };
    let mut aus = key(i).map(|k| scaled(k, 1.0 - s)).unwrap_or_default();
    aus.extend(key(i + 1).map(|k| scaled(k, s)).unwrap_or_default());
    aus
}

/// The synthetic rigid (similarity) head motion of the builtin sequences at `t ∈ [0, 1]` about `pivot`: a tilt of up to ≈ 3°,
/// a nod approximated by up to 6 px of vertical travel and ±1.5 % scale, and up to 5 px of
/// sideways drift. Identity at `t = 0`.
pub fn head_motion(t: f64, pivot: kurbo::Point) -> Affine {
    use std::f64::consts::PI;
    let tilt = 3.0f64.to_radians() * (1.3 * PI * t).sin();
    let scale = 1.0 + 0.015 * (PI * t).sin();
    let shift = Vec2::new(
        5.0 * (0.8 * PI * t).sin(),
        3.0 * (1.0 - (2.0 * PI * t).cos()),
    );
    Affine::translate(pivot.to_vec2() + shift)
        * Affine::rotate(tilt)
        * Affine::scale(scale)
        * Affine::translate(-pivot.to_vec2())
}
