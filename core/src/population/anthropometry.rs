//! Synthetic faces built from published facial anthropometry.
//!
//! **Everything here is synthetic.** No landmark of any dataset was copied: the mean face is
//! constructed from a handful of anthropometric distances (Farkas' norms) and simple smooth
//! curve models of each component, and synthetic identities vary those distances.
//!
//! ## Sources of the numbers
//! Distances are soft-tissue norms of North-American white young adults (18–25 y) as tabulated
//! by L. G. Farkas, *Anthropometry of the Head and Face*, 2nd ed., Raven Press, 1994, and
//! L. G. Farkas, M. J. Katic, C. R. Forrest, "International anthropometric study of facial
//! morphology in various ethnic groups/races", *J. Craniofac. Surg.* 16(4):615–646, 2005.
//! We pool the sexes: the mean is the average of the male and female means, and the SD is
//! `sqrt(mean(SD²) + (Δ/2)²)` where `Δ` is the male–female difference, so the synthetic
//! population spans both sexes. The values are rounded approximations of the published
//! tables (see [`MEASURES`] for each one, with its male and female values); they are fit for
//! a synthetic default population, not for clinical use. Parameters that anthropometry does
//! not give directly (brow arch, canthal tilt, jaw shape, the landmark conventions of the
//! iBUG contour) are marked as *modelling assumptions*.
//!
//! ## Frame
//! The face is built in millimetres: origin at the midpoint of the two exocanthions, x to the
//! image right, y down (image convention). [`to_pixels`] maps it into the 512 × 512 frame.

use kurbo::{Point, Vec2};

use super::curves::{catmull_rom, resample};
use super::rng::SplitMix64;
use crate::geometry::Shape;

/// One published anthropometric measure: landmarks, sex-pooled mean and SD (mm), and the
/// male/female means behind them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measure {
    /// Short name (Farkas' landmark notation, e.g. `ex-ex`).
    pub name: &'static str,
    /// What it measures, in words.
    pub description: &'static str,
    /// Sex-pooled mean, mm.
    pub mean: f64,
    /// Sex-pooled SD, mm (includes half the sex difference, see the module docs).
    pub sd: f64,
    /// Published male mean, mm (Farkas 1994 / 2005, NAW young adults, rounded).
    pub male: f64,
    /// Published female mean, mm.
    pub female: f64,
}

/// Index of each measure in [`MEASURES`] (and in [`Identity::measures`]).
pub mod m {
    /// Biocular width ex–ex.
    pub const EX_EX: usize = 0;
    /// Intercanthal width en–en.
    pub const EN_EN: usize = 1;
    /// Palpebral fissure height ps–pi.
    pub const PS_PI: usize = 2;
    /// Nasal width al–al.
    pub const AL_AL: usize = 3;
    /// Mouth width ch–ch.
    pub const CH_CH: usize = 4;
    /// Morphological face height n–gn.
    pub const N_GN: usize = 5;
    /// Bizygomatic width zy–zy.
    pub const ZY_ZY: usize = 6;
    /// Mandible width go–go.
    pub const GO_GO: usize = 7;
    /// Nose height n–sn.
    pub const N_SN: usize = 8;
    /// Upper lip height sn–sto.
    pub const SN_STO: usize = 9;
    /// Upper vermilion height ls–sto.
    pub const LS_STO: usize = 10;
    /// Lower vermilion height sto–li.
    pub const STO_LI: usize = 11;
    /// Brow height above the eye axis (modelling assumption, see [`super::MEASURES`]).
    pub const BROW: usize = 12;
}

/// The anthropometric measures that shape a synthetic face (indices in [`m`]).
/// Published values are NAW young adults, male / female means (Farkas 1994; Farkas et al. 2005),
/// rounded; `mean`/`sd` are sex-pooled as described in the module docs.
pub const MEASURES: [Measure; 13] = [
    Measure {
        name: "ex-ex",
        description: "biocular width (exocanthion to exocanthion)",
        mean: 89.5,
        sd: 3.5,
        male: 91.2,
        female: 87.8,
    },
    Measure {
        name: "en-en",
        description: "intercanthal width (endocanthion to endocanthion)",
        mean: 32.6,
        sd: 2.6,
        male: 33.3,
        female: 31.8,
    },
    Measure {
        name: "ps-pi",
        description: "palpebral fissure height (palpebrale superius to inferius)",
        mean: 10.8,
        sd: 1.0,
        male: 10.8,
        female: 10.9,
    },
    Measure {
        name: "al-al",
        description: "nasal width (alare to alare)",
        mean: 33.2,
        sd: 2.7,
        male: 34.9,
        female: 31.4,
    },
    Measure {
        name: "ch-ch",
        description: "mouth width (cheilion to cheilion)",
        mean: 51.8,
        sd: 3.6,
        male: 53.3,
        female: 50.2,
    },
    Measure {
        name: "n-gn",
        description: "morphological face height (nasion to gnathion)",
        mean: 117.1,
        sd: 7.4,
        male: 121.3,
        female: 112.8,
    },
    Measure {
        name: "zy-zy",
        description: "bizygomatic face width (zygion to zygion)",
        mean: 133.5,
        sd: 5.7,
        male: 137.1,
        female: 129.9,
    },
    Measure {
        name: "go-go",
        description: "mandible width (gonion to gonion)",
        mean: 99.0,
        sd: 6.5,
        male: 103.0,
        female: 95.0,
    },
    Measure {
        name: "n-sn",
        description: "nose height (nasion to subnasale)",
        mean: 52.7,
        sd: 3.8,
        male: 54.8,
        female: 50.6,
    },
    Measure {
        name: "sn-sto",
        description: "upper lip height (subnasale to stomion)",
        mean: 21.1,
        sd: 2.4,
        male: 22.3,
        female: 19.9,
    },
    Measure {
        name: "ls-sto",
        description: "upper vermilion height (labiale superius to stomion)",
        mean: 8.7,
        sd: 1.4,
        male: 8.9,
        female: 8.4,
    },
    Measure {
        name: "sto-li",
        description: "lower vermilion height (stomion to labiale inferius)",
        mean: 10.0,
        sd: 1.8,
        male: 10.4,
        female: 9.7,
    },
    // Modelling assumption: the iBUG brow line's head sits ≈ 0.8 × this above the eye axis; 27 mm
    // matches the brow heights of the real 68-point faces in shared/data (see the validation test).
    Measure {
        name: "brow",
        description:
            "brow (landmark line) height above the eye axis at its peak — modelling assumption",
        mean: 27.0,
        sd: 2.5,
        male: 26.5,
        female: 27.5,
    },
];

/// Non-anthropometric shape parameters: (mean, SD). All modelling assumptions.
const CANTHAL_TILT_DEG: (f64, f64) = (4.0, 2.0); // exocanthion above endocanthion
const BROW_ARCH: (f64, f64) = (8.0, 1.5); // mm of arch above the head–tail line
const CHIN_WIDTH: (f64, f64) = (30.0, 4.0); // mm, width of the flattened chin front
const JAW_SQUARENESS: (f64, f64) = (0.5, 0.15); // 0 tapered … 1 square
const LIP_GAP: (f64, f64) = (0.5, 0.25); // mm, inner-lip separation at rest (≥ 0)
/// Asymmetry SDs (mm): eye height, brow height, mouth-corner height (right minus left), and
/// lateral chin deviation. Modelling assumptions of "small natural asymmetry".
const ASYM_SD: [f64; 4] = [0.6, 1.0, 0.6, 1.5];

/// Correlation of every measure with a shared "face size" factor: draws are
/// `z = ρ·z_size + √(1−ρ²)·z_own`, so measures vary independently-ish but big faces tend to be
/// big all over. Each z is finally clamped to ±[`Z_LIMIT`].
const SIZE_RHO: f64 = 0.5;
/// Truncation of every standardised draw: generated faces stay typical (|z| ≤ 2).
pub const Z_LIMIT: f64 = 2.0;

/// The parameters of one synthetic identity (a made-up person, not a measured one). Invariant: every value is within
/// `mean ± Z_LIMIT·SD` of its table entry, and `lip_gap ≥ 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Identity {
    /// The [`MEASURES`], mm, in table order.
    pub measures: [f64; 13],
    /// Canthal tilt, degrees (exocanthion higher than endocanthion).
    pub canthal_tilt_deg: f64,
    /// Brow arch, mm.
    pub brow_arch: f64,
    /// Chin front width, mm.
    pub chin_width: f64,
    /// Jaw squareness in `[0, 1]`.
    pub jaw_squareness: f64,
    /// Inner-lip gap at rest, mm.
    pub lip_gap: f64,
    /// Asymmetries, mm: eye height, brow height, mouth-corner height (subject right minus
    /// left, + = right lower), chin deviation (+ = towards the image right).
    pub asymmetry: [f64; 4],
}

impl Identity {
    /// The mean identity: every parameter at its table mean, no asymmetry.
    pub fn mean() -> Identity {
        Identity {
            measures: MEASURES.map(|m| m.mean),
            canthal_tilt_deg: CANTHAL_TILT_DEG.0,
            brow_arch: BROW_ARCH.0,
            chin_width: CHIN_WIDTH.0,
            jaw_squareness: JAW_SQUARENESS.0,
            lip_gap: LIP_GAP.0,
            asymmetry: [0.0; 4],
        }
    }

    /// A random identity drawn deterministically from `seed` : every standardised draw is `z = ρ·z_size + √(1−ρ²)·z_own` with ρ = 0.5, clamped to ±[`Z_LIMIT`].
    pub fn from_seed(seed: u64) -> Identity {
        let mut rng = SplitMix64::new(seed);
        let size = rng.normal(2.5);
        let mut z = || {
            let own = rng.normal(2.5);
            (SIZE_RHO * size + (1.0 - SIZE_RHO * SIZE_RHO).sqrt() * own).clamp(-Z_LIMIT, Z_LIMIT)
        };
        let measures = MEASURES.map(|m| m.mean + m.sd * z());
        let mut draw = |p: (f64, f64)| p.0 + p.1 * z();
        Identity {
            measures,
            canthal_tilt_deg: draw(CANTHAL_TILT_DEG),
            brow_arch: draw(BROW_ARCH),
            chin_width: draw(CHIN_WIDTH),
            jaw_squareness: draw(JAW_SQUARENESS).clamp(0.0, 1.0),
            lip_gap: draw(LIP_GAP).max(0.0),
            asymmetry: ASYM_SD.map(|sd| sd * rng.normal(Z_LIMIT)),
        }
    }

    fn get(&self, i: usize) -> f64 {
        self.measures[i]
    }

    /// The identity's 68 iBUG landmarks in the millimetre frame (see the module docs).
    pub fn shape_mm(&self) -> Shape {
        let mut p = vec![Point::ORIGIN; 68];
        let v = self.verticals();
        self.contour(&v, &mut p);
        self.brows(&mut p);
        self.nose(&v, &mut p);
        self.eyes(&mut p);
        self.mouth(&v, &mut p);
        self.chin_deviation(&v, &mut p);
        Shape::new(p)
    }

    /// Vertical levels (mm, y down) derived from the height measures.
    fn verticals(&self) -> Verticals {
        // Modelling assumption: nasion (iBUG 27) 4 mm above the exocanthion line.
        let n = -4.0;
        let sn = n + self.get(m::N_SN);
        let sto = sn + self.get(m::SN_STO);
        Verticals {
            n,
            sn,
            sto,
            gn: n + self.get(m::N_GN),
        }
    }

    /// Contour 0–16: a centripetal spline through the face sides at the eye level, cheeks,
    /// gonia, chin corners and gnathion, resampled at equal arc length. iBUG 0/16 sit on the
    /// face outline in front of the ears, wider than zy–zy ([`CONTOUR_TOP_WIDTH`]) and a
    /// little below the eye axis; the outline at the gonia includes the masseter
    /// ([`JAW_SOFT_TISSUE`]). Modelling assumptions.
    fn contour(&self, v: &Verticals, p: &mut [Point]) {
        let w0 = CONTOUR_TOP_WIDTH * self.get(m::ZY_ZY) / 2.0;
        let go = self.get(m::GO_GO) / 2.0 + JAW_SOFT_TISSUE;
        let sq = self.jaw_squareness;
        let y_go = v.sto + 2.0;
        let y0 = CONTOUR_TOP_DROP;
        // The cheek key: squarer jaws keep the side straighter, down to the gonion.
        let cheek = Point::new(w0 - (w0 - go) * (0.3 - 0.3 * (sq - 0.5)), 0.5 * (y0 + y_go));
        // Squarer jaws carry the gonion lower, making a fuller lower face.
        let gonion = Point::new(go, y_go + 8.0 * sq);
        let chin = Point::new(self.chin_width / 2.0, v.gn - 3.5);
        let half = [Point::new(w0, y0), cheek, gonion, chin];
        let mut keys: Vec<Point> = half.iter().map(|q| Point::new(-q.x, q.y)).collect();
        keys.push(Point::new(0.0, v.gn));
        keys.extend(half.iter().rev().copied());
        let pts = resample(&catmull_rom(&keys, 40), 17);
        p[..17].copy_from_slice(&pts);
    }

    /// Brows 17–21 (subject right, image left; 17 outer) and 22–26 (22 inner): five points
    /// from the head (above the endocanthion, 0.5 mm lateral) to the tail (11 mm beyond the
    /// exocanthion), on a line from head height 0.8·brow to tail 0.62·brow with an arch
    /// peaking 62 % of the way out. Modelling assumptions on top of the `brow` measure, set
    /// against the mean of the dlib example faces (brows had been 0.08 eye-distance too low).
    fn brows(&self, p: &mut [Point]) {
        let brow = self.get(m::BROW);
        for side in [-1.0, 1.0] {
            let dy = side * -0.5 * self.asymmetry[1]; // right brow (side −1) lower when > 0
            let head = Point::new(side * (self.get(m::EN_EN) / 2.0 + 0.5), -0.8 * brow + dy);
            let tail = Point::new(side * (self.get(m::EX_EX) / 2.0 + 11.0), -0.62 * brow + dy);
            let a = 0.5f64.ln() / 0.62f64.ln();
            for k in 0..5 {
                let u = k as f64 / 4.0;
                let q = head.lerp(tail, u)
                    - Vec2::new(
                        0.0,
                        self.brow_arch * (std::f64::consts::PI * u.powf(a)).sin(),
                    );
                let idx = if side < 0.0 { 21 - k } else { 22 + k };
                p[idx] = q;
            }
        }
    }

    /// Nose 27–35: bridge 27 (nasion) to 30 (pronasale, projected [`TIP_ABOVE_SN`] of n–sn
    /// above subnasale: in a frontal photograph the underside of the lobule is visible, so the
    /// iBUG tip point sits well above sn), base 31–35 with 33 at subnasale, 32/34 at ±27 % and 31/35 at ±44 % of al–al
    /// (alar base points of the iBUG convention lie inside al–al; modelling assumption).
    fn nose(&self, v: &Verticals, p: &mut [Point]) {
        let al = self.get(m::AL_AL);
        let tip = v.sn - TIP_ABOVE_SN * self.get(m::N_SN);
        for k in 0..4 {
            p[27 + k] = Point::new(0.0, v.n + (tip - v.n) * k as f64 / 3.0);
        }
        p[31] = Point::new(-0.44 * al, v.sn - 3.5);
        p[32] = Point::new(-0.27 * al, v.sn - 0.9);
        p[33] = Point::new(0.0, v.sn);
        p[34] = Point::new(0.27 * al, v.sn - 0.9);
        p[35] = Point::new(0.44 * al, v.sn - 3.5);
    }

    /// Eyes 36–41 (subject right) and 42–47: corners from en–en, ex–ex (moved by the iBUG
    /// corner offsets [`INNER_CORNER_OFFSET`], [`OUTER_CORNER_OFFSET`]) and the canthal tilt;
    /// lids at 1/3 and 2/3 of the fissure, the upper lid rising 62 % and the lower lid
    /// falling 38 % of ps–pi at their peaks (upper peak medial at u = 0.42, lower lateral at
    /// u = 0.58, u from the inner to the outer corner): `h(u) = H·sin(π·u^a)^LID_SHARPNESS`.
    fn eyes(&self, p: &mut [Point]) {
        let half_w = (self.get(m::EX_EX) - self.get(m::EN_EN)) / 2.0
            - INNER_CORNER_OFFSET
            - OUTER_CORNER_OFFSET;
        let drop = half_w * self.canthal_tilt_deg.to_radians().tan();
        let h = self.get(m::PS_PI);
        let prof = |u: f64, peak: f64| {
            (std::f64::consts::PI * u.powf(0.5f64.ln() / peak.ln()))
                .sin()
                .powf(LID_SHARPNESS)
        };
        for side in [-1.0, 1.0] {
            let dy = side * -0.5 * self.asymmetry[0];
            let en = Point::new(
                side * (self.get(m::EN_EN) / 2.0 + INNER_CORNER_OFFSET),
                0.5 * drop + dy,
            );
            let ex = Point::new(
                side * (self.get(m::EX_EX) / 2.0 - OUTER_CORNER_OFFSET),
                -0.5 * drop + dy,
            );
            let up = |u: f64| en.lerp(ex, u) - Vec2::new(0.0, 0.62 * h * prof(u, 0.42));
            let lo = |u: f64| en.lerp(ex, u) + Vec2::new(0.0, 0.38 * h * prof(u, 0.58));
            let (t1, t2) = (1.0 / 3.0, 2.0 / 3.0);
            if side < 0.0 {
                p[36..42].copy_from_slice(&[ex, up(t2), up(t1), en, lo(t1), lo(t2)]);
            } else {
                p[42..48].copy_from_slice(&[en, up(t1), up(t2), ex, lo(t2), lo(t1)]);
            }
        }
    }

    /// Mouth 48–67: corners at ±ch–ch/2 on the stomion line; upper vermilion border
    /// `h(x)` = ls–sto at the midline dip, +1 mm at the Cupid's-bow peaks (±21 % of the
    /// half-width), falling as `1 − t^1.8` to the corners; lower border
    /// `d(x) = sto–li·(1 − (x/half)²)^0.55`; inner corners inset by 8 % of ch–ch; inner lips
    /// `lip_gap` apart. Modelling assumptions on top of the measures.
    fn mouth(&self, v: &Verticals, p: &mut [Point]) {
        let half = self.get(m::CH_CH) / 2.0;
        let (ul, ll) = (self.get(m::LS_STO), self.get(m::STO_LI));
        let peak = 0.21 * half;
        let cdy = 0.5 * self.asymmetry[2];
        // Corners CORNER_LIFT above the stomion, the lip lines bending smoothly to the midline.
        let base = |x: f64| {
            let t = (x / half).clamp(-1.0, 1.0);
            v.sto - CORNER_LIFT * t * t - cdy * t
        };
        let upper = |x: f64| {
            let a = x.abs();
            let hgt = if a <= peak {
                ul + a / peak
            } else {
                (ul + 1.0) * (1.0 - ((a - peak) / (half - peak)).min(1.0).powf(1.8))
            };
            Point::new(x, base(x) - hgt)
        };
        let lower = |x: f64| {
            let t = (x / half).clamp(-1.0, 1.0);
            Point::new(x, base(x) + ll * (1.0 - t * t).powf(0.55))
        };
        let xs_up = [-half, -0.6 * half, -peak, 0.0, peak, 0.6 * half, half];
        for (k, &x) in xs_up.iter().enumerate() {
            p[48 + k] = upper(x);
        }
        for (k, &x) in [0.6 * half, 0.3 * half, 0.0, -0.3 * half, -0.6 * half]
            .iter()
            .enumerate()
        {
            p[55 + k] = lower(x);
        }
        let ih = half - 0.08 * 2.0 * half;
        let g = self.lip_gap / 2.0;
        p[60] = Point::new(-ih, base(-ih));
        p[64] = Point::new(ih, base(ih));
        for (k, &x) in [-0.5 * ih, 0.0, 0.5 * ih].iter().enumerate() {
            p[61 + k] = Point::new(x, base(x) - g);
            p[67 - k] = Point::new(x, base(x) + g);
        }
    }

    /// Chin deviation: shifts the lower face sideways by `asymmetry[3]·s(y)`, `s` a smoothstep
    /// from 0 at the subnasale to 1 at the gnathion (mouth moves ≈ 30 %, chin fully).
    fn chin_deviation(&self, v: &Verticals, p: &mut [Point]) {
        for q in p.iter_mut() {
            let t = ((q.y - v.sn) / (v.gn - v.sn)).clamp(0.0, 1.0);
            q.x += self.asymmetry[3] * t * t * (3.0 - 2.0 * t);
        }
    }
}

/// iBUG landmark conventions vs anthropometric points (modelling assumptions, mm): the iBUG
/// inner eye corner (39/42) marks the visible fissure corner, lateral of the endocanthion
/// (which lies at the caruncle's medial end) ...
pub const INNER_CORNER_OFFSET: f64 = 2.5;
/// ... and the iBUG outer eye corner (36/45) the visible lid junction, medial of the exocanthion.
pub const OUTER_CORNER_OFFSET: f64 = 2.5;
/// Width of the contour's top points (iBUG 0/16) as a multiple of zy–zy.
pub const CONTOUR_TOP_WIDTH: f64 = 1.04;
/// Depth of the contour's top points below the eye axis, mm.
pub const CONTOUR_TOP_DROP: f64 = 6.0;
/// Soft tissue (masseter) added to each side of go–go for the frontal outline, mm.
pub const JAW_SOFT_TISSUE: f64 = 5.0;
/// Height of the projected nose tip (iBUG 30) above subnasale, fraction of n–sn.
pub const TIP_ABOVE_SN: f64 = 0.25;
/// Exponent sharpening the lid profile (iBUG lid points sit on the visible lid margins).
pub const LID_SHARPNESS: f64 = 1.6;
/// Height of the mouth corners above the stomion at rest, mm.
pub const CORNER_LIFT: f64 = 1.0;

/// Vertical levels of one face, mm.
struct Verticals {
    n: f64,
    sn: f64,
    sto: f64,
    gn: f64,
}

/// Pixels per millimetre of the 512 × 512 frame: the mean zy–zy spans 260 px.
pub const PX_PER_MM: f64 = 260.0 / 133.5;
/// Pixel position of the millimetre origin (mid-exocanthion): centres the mean face's
/// landmark box in the 512 × 512 image, a little low to leave room for the forehead.
pub const ORIGIN_PX: (f64, f64) = (256.0, 190.0);

/// Maps a (synthetic) millimetre-frame shape into the 512 × 512 pixel frame: `p_px = ORIGIN_PX + PX_PER_MM·p_mm`.
pub fn to_pixels(mm: &Shape) -> Shape {
    Shape::new(
        mm.points
            .iter()
            .map(|q| Point::new(ORIGIN_PX.0 + PX_PER_MM * q.x, ORIGIN_PX.1 + PX_PER_MM * q.y))
            .collect(),
    )
}
