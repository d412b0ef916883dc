//! Synthetic expressions from FACS action units, as displacement fields on iBUG-68 landmarks.
//!
//! Each action unit (Ekman & Friesen's Facial Action Coding System) is a displacement of the
//! landmarks it moves, written in millimetres *of the mean face* and applied in the face's own
//! frame: lateral/medial along the exocanthion axis (36 → 45), up/down along its normal, scaled
//! by `IOD / 89.5 mm` where IOD is the face's ex–ex distance. So an AU scales and rotates with
//! the face. The magnitudes are modelling assumptions (plausible apex displacements, a few mm),
//! not measurements: **all expressions here are synthetic.**
//!
//! Superposition: `shape = neutral + Σ_AU intensity·gain_AU·cartoon_AU·side_gain·d_AU` (the
//! cartoon scale [`ActionUnit::cartoon_scale`] makes the apexes legible at a glance), then eye closure
//! (AU43/45) moves both lids of each eye towards their meeting line, and finally a fold guard
//! keeps the upper lids above the lower ones and the inner lips inside the outer ones
//! (it only acts on orderings the neutral itself satisfies).

use kurbo::{Point, Vec2};

use crate::error::{Error, Result};
use crate::geometry::Shape;

/// FACS action units modelled by the synthetic population (numbers are FACS codes). Their
/// displacement fields are synthetic modelling assumptions, not measurements.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ActionUnit {
    /// AU1, inner brow raiser (frontalis, medial).
    InnerBrowRaiser,
    /// AU2, outer brow raiser (frontalis, lateral).
    OuterBrowRaiser,
    /// AU4, brow lowerer (corrugator, depressor glabellae): brows down and together.
    BrowLowerer,
    /// AU5, upper lid raiser (levator palpebrae).
    UpperLidRaiser,
    /// AU6, cheek raiser (orbicularis oculi, orbital): lower lids and cheeks up.
    CheekRaiser,
    /// AU7, lid tightener (orbicularis oculi, palpebral): lids narrow.
    LidTightener,
    /// AU9, nose wrinkler (levator labii superioris alaeque nasi).
    NoseWrinkler,
    /// AU10, upper lip raiser (levator labii superioris).
    UpperLipRaiser,
    /// L10, the upper lip raiser on the subject's left side only (a sneer): the upper lip
    /// lifts off the teeth on one side.
    UnilateralUpperLipRaiser,
    /// AU12, lip corner puller (zygomaticus major): corners up and out.
    LipCornerPuller,
    /// AU15, lip corner depressor (depressor anguli oris).
    LipCornerDepressor,
    /// AU16, lower lip depressor (depressor labii inferioris): the lower lip drops off the
    /// lower teeth.
    LowerLipDepressor,
    /// AU17, chin raiser (mentalis): chin and lower lip up.
    ChinRaiser,
    /// AU18, lip pucker (incisivii): mouth narrows, lips round.
    LipPucker,
    /// AU20, lip stretcher (risorius): corners pulled sideways.
    LipStretcher,
    /// AU23, lip tightener (orbicularis oris): lips narrow and thin.
    LipTightener,
    /// AU25, lips part.
    LipsPart,
    /// AU26, jaw drop.
    JawDrop,
    /// AU43, eyes closed (sustained).
    EyesClosed,
    /// AU45, blink (the same closure, brief).
    Blink,
}

impl ActionUnit {
    /// Every modelled AU, in FACS order. Invariant: `ALL[i].index() == i`.
    pub const ALL: [ActionUnit; 20] = [
        ActionUnit::InnerBrowRaiser,
        ActionUnit::OuterBrowRaiser,
        ActionUnit::BrowLowerer,
        ActionUnit::UpperLidRaiser,
        ActionUnit::CheekRaiser,
        ActionUnit::LidTightener,
        ActionUnit::NoseWrinkler,
        ActionUnit::UpperLipRaiser,
        ActionUnit::UnilateralUpperLipRaiser,
        ActionUnit::LipCornerPuller,
        ActionUnit::LipCornerDepressor,
        ActionUnit::LowerLipDepressor,
        ActionUnit::ChinRaiser,
        ActionUnit::LipPucker,
        ActionUnit::LipStretcher,
        ActionUnit::LipTightener,
        ActionUnit::LipsPart,
        ActionUnit::JawDrop,
        ActionUnit::EyesClosed,
        ActionUnit::Blink,
    ];

    /// Number of modelled AUs.
    pub const COUNT: usize = 20;

    /// Position in [`ActionUnit::ALL`] (and in [`Gains::au`]).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The FACS number (AU1 → 1, ..., AU45 → 45; the unilateral L10 → 10).
    pub fn code(self) -> u32 {
        [
            1, 2, 4, 5, 6, 7, 9, 10, 10, 12, 15, 16, 17, 18, 20, 23, 25, 26, 43, 45,
        ][self.index()]
    }

    /// The AU with FACS number `code`, if modelled (10 is the bilateral AU10).
    pub fn from_code(code: u32) -> Option<ActionUnit> {
        ActionUnit::ALL.into_iter().find(|a| a.code() == code)
    }

    /// Weight of the AU on side `s` of the face (−1 subject right, +1 subject left, 0
    /// midline): 1 for bilateral AUs; the unilateral L10 moves the subject's left and the
    /// midline only.
    fn side_weight(self, s: f64) -> f64 {
        match self {
            ActionUnit::UnilateralUpperLipRaiser if s < 0.0 => 0.0,
            _ => 1.0,
        }
    }

    /// True for the eye-closure AUs (43, 45), applied after the others.
    fn closes_eyes(self) -> bool {
        matches!(self, ActionUnit::EyesClosed | ActionUnit::Blink)
    }

    /// The cartoon apex scale of the AU: how much stronger than the mean-face field of
    /// [`ActionUnit::field`] the builtin expressions (and the bundled synthetic population, so
    /// that the transfer can reproduce them) move. Cartoonists let the brows and the eyes carry
    /// an expression: brows and lids get the largest scales (≈ 1.8–2.3×, an inner brow raise of
    /// ≈ 14 mm of the mean face, an upper-lid raise of ≈ 5 mm that shows the white above the
    /// iris), the mouth a smaller one. Modelling choices for legibility, not measurements.
    pub fn cartoon_scale(self) -> f64 {
        use ActionUnit::*;
        match self {
            InnerBrowRaiser => 2.7,
            OuterBrowRaiser => 1.8,
            BrowLowerer => 2.2,
            UpperLidRaiser => 2.6,
            CheekRaiser => 2.2,
            LidTightener => 1.7,
            NoseWrinkler => 2.0,
            UpperLipRaiser | UnilateralUpperLipRaiser => 1.4,
            LipCornerPuller => 1.8,
            LipCornerDepressor => 2.0,
            LowerLipDepressor => 1.3,
            LipStretcher => 1.8,
            LipTightener => 1.2,
            LipsPart => 1.5,
            ChinRaiser | LipPucker | JawDrop | EyesClosed | Blink => 1.0,
        }
    }

    /// Apex displacements of the AU on the subject's RIGHT side (image left) and the midline,
    /// as `(point, lateral mm, down mm)`; the left side is mirrored through the ibug68 mirror
    /// pairs (lateral stays lateral). Modelling assumptions, see the module docs.
    fn field(self) -> &'static [(usize, f64, f64)] {
        use ActionUnit::*;
        match self {
            InnerBrowRaiser => &[
                (21, 0.3, -6.0),
                (20, 0.2, -4.5),
                (19, 0.0, -2.5),
                (18, 0.0, -1.0),
                (17, 0.0, -0.2),
            ],
            OuterBrowRaiser => &[
                (17, 0.0, -5.0),
                (18, 0.0, -5.5),
                (19, 0.0, -4.0),
                (20, 0.0, -2.0),
                (21, 0.0, -0.5),
                (37, 0.0, -0.4),
                (38, 0.0, -0.3),
            ],
            // The corrugator pulls the brow's inner half down and in; the tail hardly moves,
            // so the brows knit into a V.
            BrowLowerer => &[
                (21, -3.0, 5.0),
                (20, -2.2, 3.9),
                (19, -1.2, 2.5),
                (18, -0.4, 1.1),
                (17, 0.0, 0.2),
                (37, 0.0, 0.8),
                (38, 0.0, 0.8),
                (27, 0.0, 0.8),
            ],
            UpperLidRaiser => &[
                (37, 0.0, -2.6),
                (38, 0.0, -2.4),
                (36, 0.0, -0.3),
                (39, 0.0, -0.1),
            ],
            CheekRaiser => &[
                (40, 0.0, -1.6),
                (41, 0.0, -1.8),
                (36, 0.3, -0.6),
                (37, 0.0, 0.4),
                (38, 0.0, 0.3),
                (1, 0.4, -1.0),
                (2, 0.5, -1.5),
                (3, 0.4, -1.2),
                (31, 0.3, -0.5),
                (48, 0.3, -0.6),
            ],
            LidTightener => &[
                (40, 0.0, -2.0),
                (41, 0.0, -1.7),
                (37, 0.0, 1.0),
                (38, 0.0, 1.0),
                (36, -0.3, 0.0),
                (39, 0.2, 0.0),
            ],
            // The procerus lowers the whole brow evenly (flat, not the V of AU4).
            NoseWrinkler => &[
                (21, 0.0, 1.7),
                (20, 0.0, 1.8),
                (19, 0.0, 1.8),
                (18, 0.0, 1.6),
                (17, 0.0, 1.2),
                (28, 0.0, -0.8),
                (29, 0.0, -1.2),
                (30, 0.0, -1.6),
                (31, 1.0, -2.6),
                (32, 0.5, -2.2),
                (33, 0.0, -1.8),
                (40, 0.0, -1.0),
                (41, 0.0, -0.8),
                (49, 0.0, -1.6),
                (50, 0.0, -2.0),
                (51, 0.0, -2.0),
                (61, 0.0, -1.6),
                (62, 0.0, -1.6),
                (48, 0.0, -0.5),
                (60, 0.0, -0.5),
            ],
            UpperLipRaiser => &[
                (49, 0.3, -2.5),
                (50, 0.0, -3.2),
                (51, 0.0, -3.0),
                (61, 0.0, -2.6),
                (62, 0.0, -2.6),
                (48, 0.0, -0.8),
                (60, 0.0, -1.2),
                (31, 0.5, -1.0),
                (32, 0.2, -0.8),
                (33, 0.0, -0.6),
            ],
            LipCornerPuller => &[
                (48, 4.5, -3.5),
                (60, 4.2, -3.3),
                (49, 2.5, -2.0),
                (59, 2.5, -2.6),
                (61, 1.6, -1.2),
                (67, 1.6, -1.4),
                (50, 1.0, -0.9),
                (58, 1.0, -1.2),
                (51, 0.0, -0.5),
                (57, 0.0, -0.6),
                (62, 0.0, -0.5),
                (66, 0.0, -0.6),
                (31, 0.6, -0.5),
                (3, 0.4, -0.4),
                (4, 0.4, -0.3),
            ],
            // One side of the upper lip lifts off the teeth (the other side and the corner
            // stay), the nose wing on that side rises with it.
            UnilateralUpperLipRaiser => &[
                (49, 0.4, -4.2),
                (50, 0.0, -4.6),
                (51, 0.0, -2.6),
                (61, 0.0, -4.4),
                (62, 0.0, -2.2),
                (60, 0.0, -1.4),
                (48, 0.0, -0.6),
                (31, 0.3, -1.6),
                (32, 0.0, -1.0),
                (33, 0.0, -0.4),
            ],
            LowerLipDepressor => &[
                (57, 0.0, 2.6),
                (58, 0.2, 2.5),
                (59, 0.3, 1.8),
                (66, 0.0, 2.8),
                (67, 0.2, 2.5),
                (60, 0.0, 0.2),
                (48, 0.0, 0.3),
                (8, 0.0, 0.6),
                (7, 0.0, 0.5),
            ],
            LipCornerDepressor => &[
                (48, -0.8, 3.5),
                (60, -0.8, 3.3),
                (49, -0.3, 2.0),
                (59, -0.4, 2.2),
                (61, 0.0, 1.2),
                (67, 0.0, 1.3),
                (50, 0.0, 0.6),
                (58, 0.0, 1.0),
                (57, 0.0, 0.5),
                (66, 0.0, 0.4),
                (6, 0.0, 0.5),
                (5, 0.0, 0.3),
            ],
            ChinRaiser => &[
                (57, 0.0, -2.5),
                (58, 0.0, -2.3),
                (59, 0.0, -1.6),
                (48, 0.0, 0.3),
                (60, 0.0, 0.0),
                (49, 0.0, -0.8),
                (50, 0.0, -1.0),
                (51, 0.0, -1.0),
                (61, 0.0, -0.9),
                (62, 0.0, -0.9),
                (67, 0.0, -0.9),
                (66, 0.0, -0.9),
                (8, 0.0, -2.5),
                (7, 0.0, -2.4),
                (6, 0.0, -1.5),
                (5, 0.0, -0.6),
            ],
            LipPucker => &[
                (48, -5.5, 0.0),
                (60, -4.5, 0.0),
                (49, -3.0, -0.5),
                (59, -3.0, 0.5),
                (61, -1.8, -0.8),
                (67, -1.8, 0.8),
                (50, -1.0, -0.6),
                (58, -1.0, 0.6),
                (51, 0.0, -0.6),
                (57, 0.0, 0.6),
                (62, 0.0, -0.8),
                (66, 0.0, 0.8),
            ],
            LipStretcher => &[
                (48, 4.0, 1.0),
                (60, 3.8, 1.0),
                (49, 2.5, 0.6),
                (59, 2.5, 0.4),
                (61, 1.5, 0.3),
                (67, 1.5, 0.3),
                (50, 0.8, 0.6),
                (58, 0.8, -0.5),
                (51, 0.0, 0.8),
                (57, 0.0, -0.8),
                (4, 0.5, 0.0),
                (5, 0.5, 0.0),
            ],
            LipTightener => &[
                (48, -2.0, 0.0),
                (60, -1.8, 0.0),
                (49, -1.2, 1.2),
                (59, -1.2, -1.4),
                (50, -0.5, 1.5),
                (58, -0.5, -1.8),
                (51, 0.0, 1.5),
                (57, 0.0, -2.0),
                (61, -0.8, 0.0),
                (67, -0.8, 0.0),
            ],
            LipsPart => &[
                (61, 0.0, -1.4),
                (62, 0.0, -1.5),
                (67, 0.0, 2.3),
                (66, 0.0, 2.5),
                (49, 0.0, -0.3),
                (50, 0.0, -0.5),
                (51, 0.0, -0.5),
                (59, 0.0, 1.6),
                (58, 0.0, 2.0),
                (57, 0.0, 2.0),
            ],
            JawDrop => &[
                (8, 0.0, 12.0),
                (7, -0.3, 11.5),
                (6, -0.8, 10.0),
                (5, -1.0, 8.0),
                (4, -1.0, 5.5),
                (3, -0.6, 3.0),
                (2, -0.2, 1.2),
                (1, 0.0, 0.3),
                (57, 0.0, 10.0),
                (58, 0.0, 9.6),
                (59, -0.6, 7.0),
                (66, 0.0, 11.0),
                (67, -0.3, 10.5),
                (60, -1.0, 3.0),
                (48, -1.5, 3.5),
                (49, 0.0, 0.3),
                (61, 0.0, -0.4),
                (62, 0.0, -0.5),
            ],
            EyesClosed | Blink => &[],
        }
    }
}

impl std::fmt::Display for ActionUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "AU{}", self.code())
    }
}

/// Person-specific expressiveness of a (synthetic) face. Invariant: gains are finite and ≥ 0; `|asymmetry| < 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct Gains {
    /// Gain of each AU, indexed by [`ActionUnit::index`]; 1 = the mean-face magnitude.
    pub au: [f64; ActionUnit::COUNT],
    /// Left/right asymmetry `a`: the subject's left side moves by `1 + a`, the right by
    /// `1 − a`, the midline by 1.
    pub asymmetry: f64,
}

impl Default for Gains {
    /// Unit gains, no asymmetry.
    fn default() -> Self {
        Gains {
            au: [1.0; ActionUnit::COUNT],
            asymmetry: 0.0,
        }
    }
}

impl Gains {
    /// Unit gains, no asymmetry (same as [`Default`]).
    pub fn unit() -> Gains {
        Gains::default()
    }

    /// The gain of one AU (clamped to `[0, 4]`, NaN → 1).
    pub fn of(&self, au: ActionUnit) -> f64 {
        let g = self.au[au.index()];
        if g.is_nan() {
            1.0
        } else {
            g.clamp(0.0, 4.0)
        }
    }

    fn side(&self, s: f64) -> f64 {
        let a = if self.asymmetry.is_finite() {
            self.asymmetry.clamp(-0.9, 0.9)
        } else {
            0.0
        };
        1.0 + a * s
    }
}

/// ibug68 mirror pairs `(image left = subject right, image right = subject left)`; the order
/// within each pair matters (it defines [`side_of`]).
const MIRROR: [(usize, usize); 29] = [
    (0, 16),
    (1, 15),
    (2, 14),
    (3, 13),
    (4, 12),
    (5, 11),
    (6, 10),
    (7, 9),
    (17, 26),
    (18, 25),
    (19, 24),
    (20, 23),
    (21, 22),
    (31, 35),
    (32, 34),
    (36, 45),
    (37, 44),
    (38, 43),
    (39, 42),
    (40, 47),
    (41, 46),
    (48, 54),
    (49, 53),
    (50, 52),
    (59, 55),
    (58, 56),
    (60, 64),
    (61, 63),
    (67, 65),
];

/// The mirror of point `i` (itself on the midline).
fn mirror_of(i: usize) -> usize {
    MIRROR
        .iter()
        .find_map(|&(a, b)| {
            if a == i {
                Some(b)
            } else if b == i {
                Some(a)
            } else {
                None
            }
        })
        .unwrap_or(i)
}

/// Side of point `i`: −1 subject right (image left), +1 subject left, 0 midline.
fn side_of(i: usize) -> f64 {
    match MIRROR.iter().find(|&&(a, b)| a == i || b == i) {
        Some(&(a, _)) if a == i => -1.0,
        Some(_) => 1.0,
        None => 0.0,
    }
}

/// The face frame of a shape: origin, lateral unit vector `ex` (image left → right along
/// 36 → 45), downward normal `ey`, and the scale `IOD / 89.5 mm`.
struct Frame {
    ex: Vec2,
    ey: Vec2,
    scale: f64,
}

impl Frame {
    fn of(s: &Shape) -> Option<Frame> {
        let d = s.points[45] - s.points[36];
        let iod = d.hypot();
        if !(iod.is_finite() && iod > 1e-9) {
            return None;
        }
        let ex = d / iod;
        Some(Frame {
            ex,
            ey: Vec2::new(-ex.y, ex.x),
            scale: iod / 89.5,
        })
    }

    /// Coordinate along the downward normal.
    fn down(&self, p: Point) -> f64 {
        p.to_vec2().dot(self.ey)
    }
}

/// Applies synthetic action-unit displacements to a neutral ibug68 face:
/// `neutral + Σ clamp(intensity, 0, 1)·gain·side_gain·d_AU`, then eye closure and the fold
/// guard (module docs). Invariants: all intensities 0 ⇒ exactly `neutral`; the result has the
/// neutral's point count. A shape that is not a finite 68-point face is returned unchanged
/// (use [`try_apply_action_units`] to get an error instead).
pub fn apply_action_units(neutral: &Shape, aus: &[(ActionUnit, f64)], gains: &Gains) -> Shape {
    try_apply_action_units(neutral, aus, gains).unwrap_or_else(|_| neutral.clone())
}

/// [`apply_action_units`], with an [`Error::Invalid`] for a neutral that is not a finite
/// 68-point face with distinct outer eye corners.
pub fn try_apply_action_units(
    neutral: &Shape,
    aus: &[(ActionUnit, f64)],
    gains: &Gains,
) -> Result<Shape> {
    if neutral.len() != 68 || !neutral.is_finite() {
        return Err(Error::invalid(
            format!(
                "action units need a finite 68-point ibug68 face, got {} points",
                neutral.len()
            ),
            "convert the landmarks to the ibug68 scheme first",
        ));
    }
    let frame = Frame::of(neutral).ok_or_else(|| {
        Error::invalid(
            "the face's outer eye corners (points 36 and 45) coincide",
            "check the landmarks",
        )
    })?;
    let intensity = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    if aus.iter().all(|&(_, v)| intensity(v) == 0.0) {
        return Ok(neutral.clone());
    }
    let mut d = vec![Vec2::ZERO; 68];
    let mut closure = 0.0f64;
    // AU1+4 (the worried brow of fear and sadness): the frontalis holds the inner brow up, so
    // the corrugator of AU4 only pulls it towards the midline there (FACS: in 1+4 the inner
    // corners rise and draw together, the brow kinks); its lowering is kept on the tail.
    let inner_raise = aus
        .iter()
        .filter(|(a, _)| *a == ActionUnit::InnerBrowRaiser)
        .map(|&(_, v)| intensity(v))
        .sum::<f64>()
        .min(1.0);
    let held_up = |au: ActionUnit, i: usize| match (au, i) {
        (ActionUnit::BrowLowerer, 21) => 1.0 - 0.9 * inner_raise,
        (ActionUnit::BrowLowerer, 20) => 1.0 - 0.75 * inner_raise,
        (ActionUnit::BrowLowerer, 19) => 1.0 - 0.4 * inner_raise,
        // ... and with the brows it holds up the lid folds they would push down.
        (ActionUnit::BrowLowerer, 37 | 38) => 1.0 - 0.6 * inner_raise,
        _ => 1.0,
    };
    for &(au, v) in aus {
        let w = intensity(v) * gains.of(au) * au.cartoon_scale();
        if au.closes_eyes() {
            closure += w;
            continue;
        }
        for &(i, lat, down) in au.field() {
            let down = down * held_up(au, i);
            for (j, s) in [(i, side_of(i)), (mirror_of(i), side_of(mirror_of(i)))] {
                // Lateral points away from the midline: −ex on the image left.
                let lateral = if s < 0.0 { -frame.ex } else { frame.ex };
                let w = w * au.side_weight(s);
                d[j] += (lateral * lat + frame.ey * down) * (frame.scale * w * gains.side(s));
                if j == i && mirror_of(i) == i {
                    break;
                }
            }
        }
    }
    let mut out = neutral.add_displacements(&d);
    close_eyes(&mut out, closure.min(1.0));
    guard_folds(neutral, &mut out, &frame);
    Ok(out)
}

/// Upper-lid / lower-lid point pairs of both eyes.
const LIDS: [(usize, usize); 4] = [(37, 41), (38, 40), (43, 47), (44, 46)];

/// Eye closure `c ∈ [0, 1]`: each upper-lid point moves by `c·(m − u)` and each lower-lid point
/// by `c·(m − l)`, where the meeting point `m = l + 0.15·(u − l)` (the lower lid rises 15 % of
/// the opening, the upper lid covers the rest). At `c = 1` the lids coincide.
fn close_eyes(s: &mut Shape, c: f64) {
    if c <= 0.0 {
        return;
    }
    for (u, l) in LIDS {
        let (pu, pl) = (s.points[u], s.points[l]);
        let m = pl.lerp(pu, 0.15);
        s.points[u] = pu.lerp(m, c);
        s.points[l] = pl.lerp(m, c);
    }
}

/// Inner-lip (upper, lower) pairs and (outer, inner) containment pairs: outer-upper above
/// inner-upper, outer-lower below inner-lower.
const INNER_LIPS: [(usize, usize); 3] = [(61, 67), (62, 66), (63, 65)];
const OUTER_UPPER: [(usize, usize); 3] = [(50, 61), (51, 62), (52, 63)];
const OUTER_LOWER: [(usize, usize); 3] = [(58, 67), (57, 66), (56, 65)];

/// Enforces `down(a) ≤ down(b)` for each ordered pair that the neutral satisfies: a violating
/// pair is moved, along the face normal, to the average of their `down` coordinates.
fn guard_folds(neutral: &Shape, s: &mut Shape, f: &Frame) {
    let pairs = LIDS.iter().chain(&INNER_LIPS).chain(&OUTER_UPPER);
    let lower: Vec<(usize, usize)> = OUTER_LOWER.iter().map(|&(o, i)| (i, o)).collect();
    for &(a, b) in pairs.chain(lower.iter()) {
        if f.down(neutral.points[a]) > f.down(neutral.points[b]) {
            continue;
        }
        let (da, db) = (f.down(s.points[a]), f.down(s.points[b]));
        if da > db {
            let mid = 0.5 * (da + db);
            s.points[a] += f.ey * (mid - da);
            s.points[b] += f.ey * (mid - db);
        }
    }
    guard_lid_curves(s, f);
}

/// Each eye's `(upper chain corner → corner, lower interior points)` and the reverse.
const LID_CHAINS: [([usize; 4], [usize; 2]); 4] = [
    ([36, 37, 38, 39], [41, 40]),
    ([42, 43, 44, 45], [47, 46]),
    ([36, 41, 40, 39], [37, 38]),
    ([42, 47, 46, 45], [43, 44]),
];

/// The lids never cross: a lower-lid point above the upper lid's polyline (at its own lateral
/// position) is moved down onto it, an upper-lid point below the lower lid's up onto that. (The
/// pairwise guard alone misses crossings near the corners, where the lid points are not
/// above each other.)
fn guard_lid_curves(s: &mut Shape, f: &Frame) {
    let lat = |p: Point| p.to_vec2().dot(f.ex);
    for (k, (chain, inner)) in LID_CHAINS.iter().enumerate() {
        let upper_chain = k < 2;
        let mut pts: Vec<(f64, f64)> = chain
            .iter()
            .map(|&i| (lat(s.points[i]), f.down(s.points[i])))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let at = |x: f64| {
            if x <= pts[0].0 {
                return pts[0].1;
            }
            for w in pts.windows(2) {
                if x <= w[1].0 {
                    let t = if w[1].0 > w[0].0 {
                        (x - w[0].0) / (w[1].0 - w[0].0)
                    } else {
                        0.0
                    };
                    return w[0].1 + t * (w[1].1 - w[0].1);
                }
            }
            pts[pts.len() - 1].1
        };
        for &i in inner {
            let p = s.points[i];
            let (d, limit) = (f.down(p), at(lat(p)));
            // A lower-lid point may not rise above the upper lid, nor an upper one sink below
            // the lower lid.
            // They are put a hair (0.01 mm) on their own side, so touching lids stay a simple
            // curve despite rounding.
            let hair = 0.01 * f.scale;
            let (crosses, to) = if upper_chain {
                (d < limit, limit + hair)
            } else {
                (d > limit, limit - hair)
            };
            if crosses {
                s.points[i] += f.ey * (to - d);
            }
        }
    }
}

/// Names of the synthetic prototype expressions each synthetic person has at apex (EMFACS-style AU
/// combinations, see [`expression_aus`]); the `talk_*` entries are visemes of the talk cycle.
pub const EXPRESSIONS: &[&str] = &[
    "happy", "sad", "surprise", "anger", "disgust", "fear", "blink", "talk_a", "talk_e", "talk_o",
    "talk_m",
];

/// Expressions each person also has at half intensity, named `<name>_half`.
pub const HALF_EXPRESSIONS: &[&str] = &["happy", "sad", "surprise", "anger"];

/// The AU combination of a prototype expression at apex (EMFACS-style):
/// happy 6+12+25+26 (an open smile), sad 1+4+15+17 with drooping lids (43 at 0.2),
/// surprise 1+2+5+26+25+18, anger 4+5+7+10+16+25+20+15 (a snarl), disgust 9+L10+10+7+6+15+17,
/// fear 1+2+4+5+20+16+10+25+26,
/// blink 45; visemes: talk_a 25+26, talk_e 25+20+26,
/// talk_o 25+18+26, talk_m 23+17. A `_half` suffix halves every intensity.
/// Unknown names give an [`Error::Invalid`] listing the known ones.
pub fn expression_aus(name: &str) -> Result<Vec<(ActionUnit, f64)>> {
    use ActionUnit::*;
    if let Some(base) = name.strip_suffix("_half") {
        return Ok(expression_aus(base)?
            .into_iter()
            .map(|(a, v)| (a, 0.5 * v))
            .collect());
    }
    let aus: &[(ActionUnit, f64)] = match name {
        "happy" => &[
            (CheekRaiser, 1.0),
            (LipCornerPuller, 1.0),
            (LipsPart, 1.0),
            (JawDrop, 0.15),
        ],
        "sad" => &[
            (InnerBrowRaiser, 1.0),
            (BrowLowerer, 0.5),
            (LipCornerDepressor, 1.0),
            (ChinRaiser, 0.5),
            (EyesClosed, 0.2),
        ],
        // Surprise: brows arched high and smooth, white above the iris, the jaw dropped
        // into a round "O" (a slight pucker keeps the corners in).
        "surprise" => &[
            (InnerBrowRaiser, 1.0),
            (OuterBrowRaiser, 1.0),
            (UpperLidRaiser, 1.0),
            (JawDrop, 1.0),
            (LipsPart, 0.8),
            (LipPucker, 0.35),
        ],
        // Anger: brows down and knitted into a V, a hard stare over tensed lower lids, and
        // the snarl: both lips pulled off clenched teeth (the jaw stays shut).
        "anger" => &[
            (BrowLowerer, 1.0),
            (UpperLidRaiser, 0.5),
            (LidTightener, 1.0),
            (UpperLipRaiser, 1.0),
            (LowerLipDepressor, 0.9),
            (LipsPart, 0.3),
            (LipStretcher, 0.35),
            (LipCornerDepressor, 0.35),
        ],
        // Disgust: the wrinkled nose, brows lowered flat, narrowed eyes, a one-sided sneer of
        // the upper lip and the lower lip pushed up, corners down.
        "disgust" => &[
            (NoseWrinkler, 1.0),
            (UnilateralUpperLipRaiser, 1.0),
            (UpperLipRaiser, 0.3),
            (LidTightener, 0.6),
            (CheekRaiser, 0.3),
            (LipCornerDepressor, 0.8),
            (ChinRaiser, 0.8),
        ],
        // Fear: brows raised AND drawn together (1+4: the inner corners up, a worried kink),
        // the white above the iris, the mouth stretched wide with the corners pulled back,
        // lips tense off the teeth, the jaw only a little open (not the "O" of surprise).
        "fear" => &[
            (InnerBrowRaiser, 1.0),
            (OuterBrowRaiser, 0.3),
            (BrowLowerer, 0.7),
            (UpperLidRaiser, 1.0),
            (LipStretcher, 1.0),
            (LowerLipDepressor, 0.8),
            (UpperLipRaiser, 0.3),
            (LipsPart, 0.8),
            (JawDrop, 0.25),
        ],
        "blink" => &[(Blink, 1.0)],
        "talk_a" => &[(LipsPart, 1.0), (JawDrop, 0.7)],
        "talk_e" => &[(LipsPart, 0.8), (LipStretcher, 0.7), (JawDrop, 0.25)],
        "talk_o" => &[(LipsPart, 0.7), (LipPucker, 1.0), (JawDrop, 0.4)],
        "talk_m" => &[(LipTightener, 0.6), (ChinRaiser, 0.3)],
        _ => {
            return Err(Error::invalid(
                format!("unknown expression `{name}`"),
                format!(
                    "known expressions: {} (optionally with a `_half` suffix)",
                    EXPRESSIONS.join(", ")
                ),
            ))
        }
    };
    Ok(aus.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sides_and_mirrors_match_the_mean_face_geometry() {
        let f = super::super::mean_face();
        for i in 0..68 {
            let x = f.points[i].x - 256.0;
            let want = if x < -1e-6 {
                -1.0
            } else if x > 1e-6 {
                1.0
            } else {
                0.0
            };
            assert_eq!(side_of(i), want, "side of point {i}");
            let j = mirror_of(i);
            assert!((f.points[j].x - 256.0 + x).abs() < 1e-9, "mirror of {i}");
        }
    }
}
