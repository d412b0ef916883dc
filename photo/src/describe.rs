//! What a photo says about a person's appearance: hair length and colour, facial hair,
//! glasses, skin colour and the face shape, read with classical image analysis from regions
//! that the 68 iBUG landmarks define.
//!
//! # Method
//!
//! All lengths are in units of the face: `w` is the distance between the outer contour points
//! 0 and 16, `h` the height from the mean brow line to the chin (point 8). Colours are compared
//! in CIE Lab (ΔE is the Euclidean distance).
//!
//! * **References.** The *skin* reference is the median colour of the upper cheeks (below the
//!   eyes, above the nose base, inside the contour), where neither beards nor hair reach. The
//!   *background* references are the median of the photo's two top corners (each a fifth of the
//!   width, a twentieth of the height) and the medians of its left and right edges (each a
//!   twentieth of the width) in four bands from the top to the chin, which a portrait leaves
//!   free (several, because the light on a backdrop falls off towards the corners). A
//!   reference within ΔE 15 of the skin is left out: at a photo's edge that is usually a
//!   neighbour's face, and a backdrop of skin colour cannot be told from skin anyway.
//! * **Pixel classes** ([`PixelClass`], [`pixel_classes`]). A pixel is *background* when it is
//!   within ΔE 8 of a background reference or of its hue (its chroma projected on the
//!   reference's chroma direction is more than a third of the reference's chroma: IMM's
//!   teal board, dark or lit; only for a background hue unlike the skin's, as a warm backdrop
//!   shares the hue of skin and brown hair); *skin* when it is within ΔE 10 of the skin or of
//!   the skin's hue (within 25°) with more than 0.55 of its chroma and 0.6 of its lightness (skin in shadow:
//!   ears, neck); *hair* when it is neither and darker than the skin by more than 12 L, or warm
//!   and light (blond: Lab b > 8, a > 0, chroma above 0.4 of the skin's), or neutral (chroma
//!   below 0.3 of the skin's: grey and white hair; in a photo without colour, lighter than the
//!   skin by more than 10 L); else *other* (coloured clothes).
//! * **The hair region** is grown from the crown: the hair-class pixels of the crown band are
//!   the seeds, their median colour the person's hair colour, and the hair every pixel
//!   connected to a seed through pixels that are neither background nor skin (or nearer the
//!   hair's colour than the skin's: blond hair) within three spreads of the hair colour. A
//!   busy background holds every colour, but seldom one connected to the crown in the hair's
//!   own colour. Hair shares below are shares of this region.
//! * **Hair length.** The hair share of bands outside the jaw contour (0.04–0.22 `w`
//!   outwards): from the nose tip to the lower lip, beside the lower face, where short hair
//!   never reaches and clothes do not yet. `long` when both sides are mostly hair, `medium` when
//!   one side holds enough, `bald` when the crown band (0.55–0.95 `h` above the brows, between
//!   the outer brow ends) holds little hair, else `short`.
//! * **Hair colour** is read at the *hairline*: in each pixel column over the middle of the
//!   brows, going up the forehead, the first run of pixels that are not skin (0.03 `h` long),
//!   and 0.08 `h` of pixels above it — the hair sits on the forehead, whatever the background
//!   beyond ([`Features::hairline_lab`]). Its lightness and chroma relative to the skin's give
//!   the class ([`hairline_colour_class`]). Where no hairline is found (a third of the columns
//!   at least) and in grey photos, the highlights below are used.
//! * **Hair highlights.** The hair-class pixels of the head above the brows (0.15–1.1 `h` above
//!   the brow line, from 0.05 `w` outside the outer brow ends) on the hair region or within
//!   0.03 `w` of it give the median and the *highlights*:
//!   the mean of the pixels between the 70th and 95th percentile of lightness, where the
//!   hair's own colour shows (the shadows between strands are near black for every colour).
//!   The highlights are read relative to the skin (which undoes dim light and the camera's
//!   exposure): `grey` for low chroma and light, `red` for a red-orange hue (0–50°) with a
//!   chroma above 0.7 of the skin's, `blond` for a lightness above a share of the skin's,
//!   `black` for dark highlights without yellow (Lab b below a threshold: black hair's shine is
//!   neutral, brown hair's is warm), else `brown`. A photo without colour (R = G = B
//!   everywhere) is marked `greyscale`, and its hair colour comes from lightness alone.
//! * **Facial hair.** Three regions of the lower face are compared with the skin reference:
//!   the upper lip (between the nose base and the top lip), the chin (below the lower lip,
//!   above the chin contour) and the jaws (from the mouth corners out to the contour). Each gets
//!   its darkening (reference L minus the region's median L) and its texture (mean absolute
//!   difference of neighbouring lightness, divided by the reference's). A `moustache` darkens
//!   the upper lip more than the chin, a `beard` darkens or roughens the chin strongly,
//!   `stubble` a little, else `none`. (The jaw measurements are reported but not used: the
//!   tuning found them no help on IMM.)
//! * **Glasses** are edges where skin has none: the strength of vertical lightness gradients
//!   (horizontal edges: frame tops and bottoms) across the nose bridge between the inner eye
//!   corners, and of gradients over the outer eye sides, each divided by the cheek texture.
//! * **Face shape** comes from the landmarks only: the length-to-width ratio (brows to chin
//!   over `w`, with the forehead assumed proportional) and the jaw ratio (the contour's width
//!   at the mouth, points 4–12, over `w`): `long`, `round`, `square` or `oval`.
//!
//! The thresholds are in [`Thresholds`]; the defaults were found by a grid search on the
//! odd-numbered IMM people (hair on their neutral and smile photos, facial hair on the neutral
//! ones), each hair threshold placed in the middle of the range that scores best, and checked
//! on the even-numbered ones (the hairline's colour thresholds, in [`hairline_colour_class`],
//! were placed by hand on IMM and three sets of other photos) (see `photo/tests/describe.rs` and the README, section
//! "Likeness").

use image::RgbImage;
use serde::Serialize;

use crate::palette::{lab_to_srgb, srgb_to_lab};

/// Hair length classes.
pub const HAIR_LENGTHS: [&str; 4] = ["bald", "short", "medium", "long"];
/// Hair colour classes.
pub const HAIR_COLOURS: [&str; 5] = ["black", "brown", "blond", "red", "grey"];
/// Facial hair classes.
pub const FACIAL_HAIR: [&str; 4] = ["none", "stubble", "moustache", "beard"];
/// Face shape classes.
pub const FACE_SHAPES: [&str; 4] = ["oval", "round", "square", "long"];

/// What [`describe`] reads from a photo.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Description {
    /// `bald`, `short`, `medium` or `long`.
    pub hair_length: String,
    /// `black`, `brown`, `blond`, `red` or `grey`.
    pub hair_colour: String,
    /// `curly` or `straight` (straight includes wavy), read by a probe on the face
    /// descriptor ([`crate::probes::curly`]); `None` without the face-recognition network.
    pub hair_texture: Option<String>,
    /// The curly probe's probability (`curly` above [`crate::probes::CURLY_ABOVE`]).
    pub curly_probability: Option<f64>,
    /// A short-haired man's hairline: `receding` or `full`, read by a probe on the face
    /// descriptor and the forehead's measurements ([`crate::probes::receding`]); `None` for
    /// other hair, for women, and without the face-recognition network and the face parser.
    pub hairline: Option<String>,
    /// The receding probe's probability (`receding` above [`crate::probes::RECEDING_ABOVE`]).
    pub receding_probability: Option<f64>,
    /// The hair's median colour above the brows (sRGB), if any hair was seen.
    pub hair_rgb: Option<[u8; 3]>,
    /// `none`, `stubble`, `moustache` or `beard`.
    pub facial_hair: String,
    /// Whether glasses were seen.
    pub glasses: bool,
    /// The upper cheeks' median colour (sRGB).
    pub skin_rgb: Option<[u8; 3]>,
    /// The person's skin tone on the labellers' scale, 1 (very fair) to 6 (dark brown), to a
    /// tenth, read by a probe on the face descriptor and the photo's cheek and eye-white
    /// colours ([`crate::probes::skin_tone`]): what the drawing's skin lightness follows
    /// (README, "Palette"). `None` without the face-recognition network and on grey photos.
    pub skin_tone: Option<f64>,
    /// `oval`, `round`, `square` or `long`, from the landmarks.
    pub face_shape: String,
    /// True when the photo has no colour (its hair colour is read from lightness only).
    pub greyscale: bool,
    /// `female` or `male`, as the sex network sees the face (none without the network).
    pub sex: Option<String>,
    /// The sex network's probability that the face is a woman's.
    pub female_probability: Option<f64>,
    /// The networks used (`person mask (selfie)`, `sex (faceres)`); without them the reading
    /// is colour analysis alone.
    pub networks: Vec<String>,
    /// Why a network was not used (its model not installed, or it failed on this photo).
    pub notes: Vec<String>,
    /// The measurements the classes were decided from.
    pub features: Features,
}

/// The measurements behind a [`Description`] (shares are 0–1, darkenings in Lab L units,
/// textures relative to the cheek's).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Features {
    /// Share of hair pixels in the crown band.
    pub crown_hair: f64,
    /// Share of hair pixels beside the face from the brows to the nose tip (the smaller
    /// of the two sides).
    pub upper_sides_hair: f64,
    /// Share of hair pixels beside the face from the nose tip to the lower lip (the smaller
    /// of the two sides).
    pub lower_sides_hair: f64,
    /// The same on the side with more hair.
    pub lower_side_hair_max: f64,
    /// Hair shares of the six side bands: left and right beside the face from the brows to
    /// the nose tip, from the nose tip to the lower lip, from the lower lip to 0.25 `h` below
    /// the chin.
    pub sides: [f64; 6],
    /// Lab of the hair above the brows (median).
    pub hair_lab: Option<[f64; 3]>,
    /// Lab of the hair's highlights (the mean of its pixels between the 70th and the 95th
    /// percentile of lightness).
    pub hair_highlight: Option<[f64; 3]>,
    /// Lab of the hair just above the hairline (median): in each pixel column over the
    /// middle of the brows, the first run of non-skin pixels going up the forehead, and 0.08
    /// `h` above it. `None` when fewer than a third of the columns reach a hairline.
    pub hairline_lab: Option<[f64; 3]>,
    /// The hairline's median height above the brow line, in `h` (where found).
    pub hairline_height: Option<f64>,
    /// Lab of the background reference of the top corners.
    pub back_lab: Option<[f64; 3]>,
    /// Lab of the skin reference.
    pub skin_lab: Option<[f64; 3]>,
    /// Darkening of the upper lip.
    pub lip_dark: f64,
    /// Darkening of the chin.
    pub chin_dark: f64,
    /// Darkening of the jaws (the lighter of the two).
    pub jaw_dark: f64,
    /// Texture of the upper lip.
    pub lip_texture: f64,
    /// Texture of the chin.
    pub chin_texture: f64,
    /// Texture of the jaws (the smoother of the two).
    pub jaw_texture: f64,
    /// Horizontal-edge strength across the nose bridge.
    pub bridge_edges: f64,
    /// Edge strength at the outer sides of the eyes.
    pub temple_edges: f64,
    /// Face length over width.
    pub length_ratio: f64,
    /// Jaw width at the mouth over face width.
    pub jaw_ratio: f64,
    /// With a person mask: the share of the person's pixels that are not skin in the side
    /// bands of [`Features::sides`] (left and right, brows to nose, nose to mouth, mouth to
    /// 0.25 `h` below the chin), and below the chin (0.25–0.6 `h`).
    pub person_sides: Option<[f64; 8]>,
    /// With a person mask: the share of the crown band that is person and not skin.
    pub person_crown: Option<f64>,
    /// With a person mask: the median Lab of the person's pixels in the crown band (hair, or
    /// a bald scalp), and the share of them that are skin.
    pub person_crown_lab: Option<([f64; 3], f64)>,
    /// With a person mask: the median Lab of the person's non-skin pixels above the brows
    /// (0.15–1.1 `h`, from 0.05 `w` outside the outer brow ends), and their highlights (70th to
    /// 95th percentile of lightness).
    pub person_hair: Option<([f64; 3], [f64; 3])>,
    /// With a person mask: statistics of three hair samples, for the hair colour classifier
    /// ([`HairStats`]).
    pub hair_stats: Option<HairStats>,
    /// Lab of the eye whites (the palette's sclera), the photo's white reference.
    pub sclera_lab: Option<[f64; 3]>,
    /// Lab of the palette's skin (the lower cheeks, [`crate::palette::sample`]): the colour
    /// the drawing's skin starts from.
    #[serde(default)]
    pub cheek_lab: Option<[f64; 3]>,
    /// The sex network's face descriptor (FaceRes), when it ran.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub descriptor: Option<Vec<f32>>,
    /// What the face parser's classes give, when it ran ([`ParseFeatures`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parse: Option<ParseFeatures>,
}

/// Measurements of the face parser's classes ([`crate::parse`]) around the face, over the
/// parsed cells that fall inside the photo. The geometry is the landmarks': `w` the face's
/// width (contour points 0 to 16), `h` its height from the brows' mean row to the chin
/// (point 8), `cx` its middle.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct ParseFeatures {
    /// The crown box (between the outer brow ends, from 1.0 to 0.2 `h` above the brows): its
    /// shares of hair, of skin and of hat.
    pub crown: [f64; 3],
    /// The hair share beside the face (0.45–1.1 `w` from `cx`, both sides) in five bands: the
    /// brows to the nose tip (point 33), the nose tip to the chin, then three bands of
    /// 0.35 `h` below the chin.
    pub sides: [f64; 5],
    /// The share of each of the five bands that lies inside the photo.
    pub sides_visible: [f64; 5],
    /// How far down the hair reaches: the 95th percentile of the hair's rows (within 1.1 `w`
    /// of `cx`), in `h` from the chin (negative above it); -2 without hair.
    pub lowest: f64,
    /// The hair's area over the face skin's (classes hair and skin).
    pub hair_to_skin: f64,
    /// Colour statistics of the hair's pixels (the hair class, eroded by 3 cells so its
    /// blended edge is left out); its share is of the parsed cells in the photo.
    pub hair: Option<SampleStats>,
    /// The median Lab of the face skin's pixels (the skin class, eroded alike).
    pub skin: Option<[f64; 3]>,
    /// The top of the shoulders: the 10th percentile row of the clothes cells beside the face
    /// and below the chin (0.45–1.3 `w` from `cx`), in `h` below the chin; `None` under 20
    /// such cells.
    pub shoulder: Option<f64>,
    /// The hair share beside the face (0.45–1.1 `w` from `cx`) from [`shoulder`](Self::shoulder)
    /// to 0.35 `h` below it: hair that reaches the shoulders (0 without shoulders).
    pub hair_at_shoulder: f64,
    /// The parser's own features of the hair ([`crate::parse::Parse::hair_deep`]).
    pub hair_deep: Option<Vec<f32>>,
    /// The parser's features of the lower face ([`crate::parse::Parse::lower_deep`]).
    pub lower_deep: Option<Vec<f32>>,
    /// The parser's features above the upper lip ([`crate::parse::Parse::lip_deep`]).
    pub lip_deep: Option<Vec<f32>>,
}

/// Measures [`ParseFeatures`] of the face with landmarks `pts` in `img` from its parse.
pub fn parse_features(
    img: &RgbImage,
    pts: &[[f64; 2]],
    parse: &crate::parse::Parse,
) -> ParseFeatures {
    use crate::parse::{CLOTHES, HAIR, HAT, SKIN};
    let n = parse.side;
    // a class kept where the cells 3 away in the four directions hold it too
    let eroded = |class: u8| -> Vec<bool> {
        let c = &parse.classes;
        let mut out = vec![false; n * n];
        for y in 3..n.saturating_sub(3) {
            for x in 3..n - 3 {
                let i = y * n + x;
                out[i] = c[i] == class
                    && c[i - 3] == class
                    && c[i + 3] == class
                    && c[i - 3 * n] == class
                    && c[i + 3 * n] == class;
            }
        }
        out
    };
    let (hair_core, skin_core) = (eroded(HAIR), eroded(SKIN));
    let w = dist(pts[0], pts[16]).max(1.0);
    let brow_y = pts[17..27].iter().map(|q| q[1]).sum::<f64>() / 10.0 + 0.5;
    let chin = pts[8][1] + 0.5;
    let h = (chin - brow_y).max(1.0);
    let cx = (pts[0][0] + pts[16][0]) / 2.0 + 0.5;
    let nose = pts[33][1] + 0.5;
    let (bx0, bx1) = (pts[17][0] + 0.5, pts[26][0] + 0.5);
    let bands = [
        (brow_y, nose),
        (nose, chin),
        (chin, chin + 0.35 * h),
        (chin + 0.35 * h, chin + 0.7 * h),
        (chin + 0.7 * h, chin + 1.05 * h),
    ];
    let [x0, y0, x1, _] = parse.region;
    let cell = (x1 - x0) / n as f64;
    let mut crown = [0usize; 4]; // cells, hair, skin, hat
    let mut side = [[0usize; 3]; 5]; // cells, in the photo, hair
    let mut hair_rows = Vec::new();
    let (mut hair_cells, mut skin_cells) = (0usize, 0usize);
    let (mut hair_px, mut skin_px) = (Vec::new(), Vec::new());
    let mut in_photo = 0usize;
    let mut clothes_rows = Vec::new();
    for gy in 0..n {
        let y = y0 + (gy as f64 + 0.5) * cell;
        for gx in 0..n {
            let x = x0 + (gx as f64 + 0.5) * cell;
            let class = parse.class_at(x, y);
            let dx = (x - cx).abs();
            if (0.45 * w..1.1 * w).contains(&dx) {
                if let Some(k) = bands.iter().position(|&(a, b)| (a..b).contains(&y)) {
                    side[k][0] += 1;
                    if let Some(c) = class {
                        side[k][1] += 1;
                        side[k][2] += usize::from(c == HAIR);
                    }
                }
            }
            let Some(c) = class else { continue };
            in_photo += 1;
            if (bx0..bx1).contains(&x) && (brow_y - 1.0 * h..brow_y - 0.2 * h).contains(&y) {
                crown[0] += 1;
                crown[1] += usize::from(c == HAIR);
                crown[2] += usize::from(c == SKIN);
                crown[3] += usize::from(c == HAT);
            }
            let i = gy * n + gx;
            if c == CLOTHES && y > chin && (0.45 * w..1.3 * w).contains(&dx) {
                clothes_rows.push(y);
            }
            if c == HAIR {
                hair_cells += 1;
                if dx < 1.1 * w {
                    hair_rows.push(y);
                }
            }
            skin_cells += usize::from(c == SKIN);
            let px = (x.floor() as u32, y.floor() as u32);
            if hair_core[i] {
                hair_px.push(px);
            }
            if skin_core[i] {
                skin_px.push(px);
            }
        }
    }
    let share = |a: usize, b: usize| if b == 0 { 0.0 } else { a as f64 / b as f64 };
    clothes_rows.sort_by(|a, b| a.total_cmp(b));
    let shoulder_row = (clothes_rows.len() >= 20)
        .then(|| clothes_rows[((clothes_rows.len() - 1) as f64 * 0.1).round() as usize]);
    let mut at_shoulder = [0usize; 2]; // cells in the photo, hair
    if let Some(top) = shoulder_row {
        for gy in 0..n {
            let y = y0 + (gy as f64 + 0.5) * cell;
            if !(top..top + 0.35 * h).contains(&y) {
                continue;
            }
            for gx in 0..n {
                let x = x0 + (gx as f64 + 0.5) * cell;
                if !(0.45 * w..1.1 * w).contains(&(x - cx).abs()) {
                    continue;
                }
                if let Some(c) = parse.class_at(x, y) {
                    at_shoulder[0] += 1;
                    at_shoulder[1] += usize::from(c == HAIR);
                }
            }
        }
    }
    hair_rows.sort_by(|a, b| a.total_cmp(b));
    let lowest = match hair_rows.len() {
        0 => -2.0,
        k => (hair_rows[((k - 1) as f64 * 0.95).round() as usize] - chin) / h,
    };
    let lab = Lab::new(img);
    ParseFeatures {
        crown: [
            share(crown[1], crown[0]),
            share(crown[2], crown[0]),
            share(crown[3], crown[0]),
        ],
        sides: side.map(|s| share(s[2], s[1])),
        sides_visible: side.map(|s| share(s[1], s[0])),
        lowest,
        hair_to_skin: share(hair_cells, skin_cells.max(1)),
        hair: SampleStats::of(&lab, &hair_px, in_photo),
        skin: lab.median(&skin_px),
        shoulder: shoulder_row.map(|r| (r - chin) / h),
        hair_at_shoulder: share(at_shoulder[1], at_shoulder[0]),
        hair_deep: parse.hair_deep.clone(),
        lower_deep: parse.lower_deep.clone(),
        lip_deep: parse.lip_deep.clone(),
    }
}

/// Colour statistics of the person's hair, in three samples: `above`, the person's non-skin
/// pixels above the brows (as [`Features::person_hair`]); `clean`, those of them farther
/// than ΔE 12 from the cheeks' skin and from the forehead's (when the forehead is skin:
/// within ΔE 20 of the cheeks); `sides`, the person's non-skin pixels beside the face from
/// the brows to the mouth (0.04–0.22 face widths outside the contour), also farther than ΔE
/// 12 from the skin.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct HairStats {
    /// The `above` sample's statistics.
    pub above: Option<SampleStats>,
    /// The `clean` sample's statistics.
    pub clean: Option<SampleStats>,
    /// The `sides` sample's statistics.
    pub sides: Option<SampleStats>,
}

/// Statistics of a sample of pixels (at least 12).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SampleStats {
    /// The sample's share of its region's pixels.
    pub share: f64,
    /// Lightness at the 10th, 25th, 50th, 75th and 90th percentiles.
    pub l: [f64; 5],
    /// Median a and b.
    pub ab: [f64; 2],
    /// Mean a and b of the lighter half (above the median lightness).
    pub ab_light: [f64; 2],
    /// Up to [`SAMPLE_PIXELS`] of the sample's Lab values, evenly spaced in lightness order
    /// (not serialised).
    #[serde(skip)]
    pub pixels: Vec<[f32; 3]>,
}

/// The most pixels [`SampleStats::pixels`] keeps.
pub const SAMPLE_PIXELS: usize = 400;

impl SampleStats {
    fn of(lab: &Lab, px: &[(u32, u32)], region: usize) -> Option<SampleStats> {
        if px.len() < 12 {
            return None;
        }
        let mut v: Vec<[f64; 3]> = px.iter().map(|&(x, y)| lab.at(x, y)).collect();
        v.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let n = v.len();
        let q = |f: f64| v[((n - 1) as f64 * f).round() as usize][0];
        let med = |k: usize| {
            let mut c: Vec<f64> = v.iter().map(|p| p[k]).collect();
            c.sort_by(|a, b| a.total_cmp(b));
            c[n / 2]
        };
        let light = &v[n / 2..];
        let mean = |k: usize| light.iter().map(|p| p[k]).sum::<f64>() / light.len() as f64;
        Some(SampleStats {
            share: n as f64 / region.max(1) as f64,
            l: [q(0.1), q(0.25), q(0.5), q(0.75), q(0.9)],
            ab: [med(1), med(2)],
            ab_light: [mean(1), mean(2)],
            pixels: (0..n.min(SAMPLE_PIXELS))
                .map(|i| {
                    let p = v[i * n / n.min(SAMPLE_PIXELS)];
                    [p[0] as f32, p[1] as f32, p[2] as f32]
                })
                .collect(),
        })
    }
}

/// The decision thresholds of [`describe`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thresholds {
    /// Crown hair share below which the head is bald.
    pub bald_crown: f64,
    /// Hair share beside the lower face (on the side with less) above which hair is long.
    pub long_sides: f64,
    /// Hair share beside the lower face (on the side with more) above which hair is (at
    /// least) medium.
    pub medium_sides: f64,
    /// Upper-lip darkening beyond the chin's above which there is a moustache.
    pub moustache_margin: f64,
    /// Chin darkening above which there is a beard.
    pub beard_dark: f64,
    /// Chin texture above which there is a beard.
    pub beard_texture: f64,
    /// Chin darkening above which there is stubble.
    pub stubble_dark: f64,
    /// Chin texture above which there is stubble.
    pub stubble_texture: f64,
    /// Yellowness (Lab b) of the hair's highlights below which dark hair is black (for faces
    /// without a hairline and grey photos; tuned on IMM with the highlights, before the
    /// hairline reading).
    pub black_hair: f64,
    /// Hair highlights' lightness relative to the skin's above which hair is blond (as
    /// `black_hair`, for faces without a hairline).
    pub blond_hair: f64,
    /// Bridge edge strength above which there are glasses.
    pub glasses_edges: f64,
    /// With the person mask and the sex: the crown's non-skin share below which a man's head
    /// is bald.
    pub person_bald: f64,
    /// With the person mask and the sex: the share of the person's pixels in the crown band
    /// that are skin above which a man's head is bald (a scalp, lit or not).
    pub person_bald_skin: f64,
    /// With the person mask and the sex: the non-skin share of every side band (nose to 0.25
    /// `h` below the chin, both sides) above which a man's hair is long.
    pub person_long: f64,
    /// With the person mask and the sex: the non-skin share of one side (nose to mouth) above
    /// which a man's hair is medium.
    pub person_medium: f64,
    /// With the person mask alone: the crown's share below which the head is bald.
    pub person_bald_alone: f64,
    /// With the person mask alone: the share of both sides (nose to mouth) above which the
    /// hair is long.
    pub person_long_alone: f64,
    /// With the person mask: the hair highlights' chroma (relative to the skin's) below which,
    /// with a lightness above `grey_light` of the skin's, the hair is grey.
    pub grey_chroma: f64,
    /// See `grey_chroma`.
    pub grey_light: f64,
    /// Whether the learned readings decide the hair colour and a man's hair length
    /// ([`crate::hair_model`]) and a woman's ([`crate::probes::female_hair_length`]) where
    /// their inputs were measured (with the person mask, the sex estimate and its
    /// descriptor); the rules above decide the rest.
    pub learned: bool,
}

impl Default for Thresholds {
    /// The thresholds tuned on the odd-numbered IMM people (`photo/tests/describe.rs`). No
    /// IMM person is bald, so `bald_crown` came out 0 (baldness is never reported); the glasses
    /// threshold is set by judgement (nobody in IMM wears glasses).
    fn default() -> Self {
        Thresholds {
            bald_crown: 0.0,
            long_sides: 0.5,
            medium_sides: 0.32,
            moustache_margin: 0.0,
            beard_dark: 14.0,
            beard_texture: 1.25,
            stubble_dark: 20.0,
            stubble_texture: 1.05,
            black_hair: 3.0,
            blond_hair: 0.44,
            glasses_edges: 2.5,
            person_bald: 0.02,
            person_bald_skin: 0.6,
            person_long: 0.95,
            person_medium: 0.8,
            person_bald_alone: 0.03,
            person_long_alone: 0.55,
            grey_chroma: 0.2,
            grey_light: 0.8,
            learned: false,
        }
    }
}

impl Thresholds {
    /// The thresholds of a reading with the networks ([`Reader`]): the colour-only defaults,
    /// with facial hair (read on men only) placed by a grid search on 156 faces of five sets
    /// (IMM's neutral photos, the shared photos, face-api.js's, face_recognition's and
    /// deepface's photos; `photo/tests/describe_unseen.rs`), and the person-mask thresholds
    /// on those and the first fresh set (219 faces; the first fresh set was measured once
    /// before, see the README). The second fresh set, which the README reports as the
    /// measure, was used for none of them. (Refitting the colour thresholds on the six sets
    /// was tried and dropped: left out one set at a time, the refitted thresholds agreed
    /// with fewer of its faces than these, 111 against 123 of 204.)
    pub fn with_networks() -> Thresholds {
        Thresholds {
            beard_dark: 14.0,
            beard_texture: 1.5,
            moustache_margin: 15.0,
            stubble_dark: 25.0,
            stubble_texture: 1.15,
            learned: true,
            ..Thresholds::default()
        }
    }
}

/// Describes the face with the iBUG-68 landmarks `pts` (pixels) in `img`, with the default
/// thresholds.
///
/// # Panics
/// If `pts` has fewer than 68 points.
pub fn describe(img: &RgbImage, pts: &[[f64; 2]]) -> Description {
    describe_with(img, pts, None)
}

/// Describes the face as [`describe`] does, with the person mask of [`measure_with`].
///
/// # Panics
/// If `pts` has fewer than 68 points, or `person` is not of `img`'s size.
pub fn describe_with(img: &RgbImage, pts: &[[f64; 2]], person: Option<&[f32]>) -> Description {
    classify(
        &measure_with(img, pts, person),
        is_greyscale(img),
        &Thresholds::default(),
    )
}

/// What reads faces: the colour analysis, with the person-segmentation and sex networks when
/// their models are installed ([`crate::tfjs::find_model`]; `scripts/fetch-models`). With the
/// person mask, hair is told from the background by the network instead of by colour, and
/// hair length and colour are read from the person's pixels that are not skin; with the sex
/// network, a face it is sure is a woman's (probability above [`SURE_FEMALE`]) is read with no
/// facial hair, and the sex is reported for choosing the head.
#[derive(Debug, Default)]
pub struct Reader {
    segmenter: Option<crate::segment::Segmenter>,
    sex: Option<crate::sex::SexEstimator>,
    parser: Option<crate::parse::FaceParser>,
    /// Why a network is missing.
    missing: Vec<String>,
    /// Whether the hand-placed rules alone decide (no learned reading).
    rules_only: bool,
}

/// With the face parser: the crown's hair share below which, with its skin share above
/// [`PARSE_BALD_SKIN`], a man's head is bald whatever the length classifier reads. Placed on
/// the 701 faces of thirteen sets (the classifier left out a set at a time): 29 faces read
/// bald, 21 of the 27 bald heads among them, where the classifier alone reads 17 bald, 12
/// rightly; lengths agree 595 times against 589.
pub const PARSE_BALD_HAIR: f64 = 0.05;
/// See [`PARSE_BALD_HAIR`].
pub const PARSE_BALD_SKIN: f64 = 0.35;

/// The sex network's probability above which a face is read as a woman's for facial hair.
pub const SURE_FEMALE: f64 = 0.8;

impl Reader {
    /// A reader with every network whose model is installed (the others noted, not fatal).
    pub fn new() -> Reader {
        let mut missing = Vec::new();
        let segmenter = crate::segment::Segmenter::load(None)
            .map_err(|e| missing.push(format!("no person mask: {e}")))
            .ok();
        let sex = crate::sex::SexEstimator::load(crate::sex::DEFAULT_NET, None)
            .map_err(|e| missing.push(format!("no sex estimate: {e}")))
            .ok();
        let parser = crate::parse::FaceParser::load(None)
            .map_err(|e| missing.push(format!("no face parsing: {e}")))
            .ok();
        Reader {
            segmenter,
            sex,
            parser,
            missing,
            rules_only: false,
        }
    }

    /// The same reader with the hand-placed rules alone deciding (the learned readings of
    /// [`crate::hair_model`] left out), for comparison.
    pub fn rules_only(mut self) -> Reader {
        self.rules_only = true;
        self
    }

    /// A reader with colour analysis only (no network), as [`describe`] reads.
    pub fn colour_only() -> Reader {
        Reader::default()
    }

    /// Whether the person-segmentation network is loaded.
    pub fn has_person_mask(&self) -> bool {
        self.segmenter.is_some()
    }

    /// Whether the sex network is loaded.
    pub fn has_sex(&self) -> bool {
        self.sex.is_some()
    }

    /// The face's parse ([`crate::parse`]), when the face parser is loaded and runs.
    pub fn face_parse(&self, img: &RgbImage, pts: &[[f64; 2]]) -> Option<crate::parse::Parse> {
        self.parser.as_ref()?.parse(img, pts).ok()
    }

    /// Describes the face with the iBUG-68 landmarks `pts` (pixels) in `img`.
    ///
    /// # Panics
    /// If `pts` has fewer than 68 points.
    pub fn describe(&self, img: &RgbImage, pts: &[[f64; 2]]) -> Description {
        let mut notes = self.missing.clone();
        let mut networks = Vec::new();
        let person = self
            .segmenter
            .as_ref()
            .and_then(|s| match person_pixels(s, img, pts) {
                Ok(m) => {
                    networks.push("person mask (selfie)".to_string());
                    Some(m)
                }
                Err(e) => {
                    notes.push(format!("no person mask: {e}"));
                    None
                }
            });
        let sex = self.sex.as_ref().and_then(|s| match s.estimate(img, pts) {
            Ok(e) => {
                networks.push(format!("sex ({})", e.net.model_name()));
                Some(e)
            }
            Err(e) => {
                notes.push(format!("no sex estimate: {e}"));
                None
            }
        });
        let mut t = if networks.is_empty() {
            Thresholds::default()
        } else {
            Thresholds::with_networks()
        };
        t.learned &= !self.rules_only;
        let mut features = measure_with(img, pts, person.as_deref());
        features.descriptor = sex.as_ref().and_then(|e| e.descriptor.clone());
        features.parse = self.parser.as_ref().and_then(|p| match p.parse(img, pts) {
            Ok(parse) => {
                networks.push("face parsing (BiSeNet)".to_string());
                Some(parse_features(img, pts, &parse))
            }
            Err(e) => {
                notes.push(format!("no face parsing: {e}"));
                None
            }
        });
        let mut d = classify_with(&features, is_greyscale(img), sex.map(|e| e.female), &t);
        d.networks = networks;
        d.notes = notes;
        d
    }
}

impl Reader {
    /// The pixels the hair colour is read from, with the person mask when the network is
    /// installed (the person's pixels above the brows that are not skin), else the grown
    /// hair's: for pictures of what `describe` reads.
    pub fn hair_colour_pixels(&self, img: &RgbImage, pts: &[[f64; 2]]) -> Vec<(u32, u32)> {
        let person = self
            .segmenter
            .as_ref()
            .and_then(|s| person_pixels(s, img, pts).ok());
        hair_colour_pixels(img, pts, person.as_deref())
    }
}

/// See [`Reader::hair_colour_pixels`].
fn hair_colour_pixels(img: &RgbImage, pts: &[[f64; 2]], person: Option<&[f32]>) -> Vec<(u32, u32)> {
    let mut lab = Lab::new(img);
    lab.person = person.map(|m| m.to_vec());
    let (skin, _) = skin_ref(&lab, pts);
    let refs = Refs {
        skin,
        back: back_refs(&lab, pts, skin),
    };
    let w = dist(pts[0], pts[16]).max(1.0);
    let brow_y = pts[17..27].iter().map(|q| q[1]).sum::<f64>() / 10.0;
    let h = (pts[8][1] - brow_y).max(1.0);
    let (bx0, bx1) = (pts[17][0] - 0.05 * w, pts[26][0] + 0.05 * w);
    let (y0, y1) = (brow_y - 1.1 * h, brow_y - 0.15 * h);
    let head = lab.region(&[[bx0, y0], [bx1, y0], [bx1, y1], [bx0, y1]]);
    head.into_iter()
        .filter(|&(x, y)| match &lab.person {
            Some(m) => {
                m[(y * lab.w + x) as usize] >= 0.5 && refs.class_at(&lab, x, y) != PixelClass::Skin
            }
            None => refs.class_at(&lab, x, y) == PixelClass::Hair,
        })
        .collect()
}

/// The square region the person mask is computed over: centred on the face (between contour
/// points 0 and 16, 0.3 brow-to-chin heights below the brows), 3.2 face widths on a side,
/// which holds the head and the hair down to the shoulders.
pub fn person_region(pts: &[[f64; 2]]) -> [f64; 4] {
    let w = dist(pts[0], pts[16]).max(1.0);
    let brow_y = pts[17..27].iter().map(|q| q[1]).sum::<f64>() / 10.0;
    let h = (pts[8][1] - brow_y).max(1.0);
    // landmarks count pixel centres; the mask's coordinates are continuous (+ 0.5)
    let (cx, cy) = ((pts[0][0] + pts[16][0]) / 2.0 + 0.5, brow_y + 0.3 * h + 0.5);
    let half = 1.6 * w;
    [cx - half, cy - half, cx + half, cy + half]
}

/// The person probability of every pixel of `img` (row-major; 0 outside [`person_region`]).
fn person_pixels(
    seg: &crate::segment::Segmenter,
    img: &RgbImage,
    pts: &[[f64; 2]],
) -> Result<Vec<f32>, crate::tfjs::Error> {
    let region = person_region(pts);
    let mask = seg.person_mask(img, region)?;
    let (w, h) = (img.width() as usize, img.height() as usize);
    let mut out = vec![0f32; w * h];
    let xa = region[0].floor().max(0.0) as usize;
    let xb = (region[2].ceil().max(0.0) as usize).min(w);
    let ya = region[1].floor().max(0.0) as usize;
    let yb = (region[3].ceil().max(0.0) as usize).min(h);
    for y in ya..yb {
        for x in xa..xb {
            out[y * w + x] = mask.at(x as f64 + 0.5, y as f64 + 0.5) as f32;
        }
    }
    Ok(out)
}

/// True when every pixel (of a sparse grid) has R = G = B within 3.
pub fn is_greyscale(img: &RgbImage) -> bool {
    let step = ((img.width() * img.height()) as usize / 5000).max(1);
    img.pixels().step_by(step).all(|p| {
        let [r, g, b] = p.0;
        r.abs_diff(g) <= 3 && g.abs_diff(b) <= 3 && r.abs_diff(b) <= 3
    })
}

/// Lab image for region statistics.
struct Lab {
    w: u32,
    h: u32,
    px: Vec<[f64; 3]>,
    /// The person's probability per pixel (row-major), when a person mask was given.
    person: Option<Vec<f32>>,
}

impl Lab {
    fn new(img: &RgbImage) -> Lab {
        Lab {
            w: img.width(),
            h: img.height(),
            px: img.pixels().map(|p| srgb_to_lab(p.0)).collect(),
            person: None,
        }
    }
    fn at(&self, x: u32, y: u32) -> [f64; 3] {
        self.px[(y * self.w + x) as usize]
    }
    /// Pixel coordinates whose centres are inside `poly` (even-odd rule).
    fn region(&self, poly: &[[f64; 2]]) -> Vec<(u32, u32)> {
        let (x0, x1, y0, y1) = bounds(poly);
        let mut out = Vec::new();
        let xa = x0.floor().max(0.0) as i64;
        let xb = (x1.ceil() as i64).min(self.w as i64 - 1);
        let ya = y0.floor().max(0.0) as i64;
        let yb = (y1.ceil() as i64).min(self.h as i64 - 1);
        for y in ya..=yb {
            for x in xa..=xb {
                if inside(poly, [x as f64, y as f64]) {
                    out.push((x as u32, y as u32));
                }
            }
        }
        out
    }
    fn median(&self, px: &[(u32, u32)]) -> Option<[f64; 3]> {
        if px.len() < 12 {
            return None;
        }
        let mut out = [0.0; 3];
        for (k, o) in out.iter_mut().enumerate() {
            let mut v: Vec<f64> = px.iter().map(|&(x, y)| self.at(x, y)[k]).collect();
            v.sort_by(|a, b| a.total_cmp(b));
            *o = v[v.len() / 2];
        }
        Some(out)
    }
    /// Mean absolute lightness difference to the right and lower neighbours.
    fn texture(&self, px: &[(u32, u32)]) -> f64 {
        let mut s = 0.0;
        let mut n = 0usize;
        for &(x, y) in px {
            if x + 1 < self.w && y + 1 < self.h {
                let l = self.at(x, y)[0];
                s += (self.at(x + 1, y)[0] - l).abs() + (self.at(x, y + 1)[0] - l).abs();
                n += 1;
            }
        }
        if n == 0 {
            0.0
        } else {
            s / n as f64
        }
    }
    /// Mean absolute vertical lightness gradient (horizontal edges), over 2 pixels.
    fn horizontal_edges(&self, px: &[(u32, u32)]) -> f64 {
        let mut s = 0.0;
        let mut n = 0usize;
        for &(x, y) in px {
            if y >= 1 && y + 1 < self.h {
                s += (self.at(x, y + 1)[0] - self.at(x, y - 1)[0]).abs();
                n += 1;
            }
        }
        if n == 0 {
            0.0
        } else {
            s / n as f64
        }
    }
}

fn bounds(poly: &[[f64; 2]]) -> (f64, f64, f64, f64) {
    poly.iter().fold(
        (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
        |(a, b, c, d), p| (a.min(p[0]), b.max(p[0]), c.min(p[1]), d.max(p[1])),
    )
}

pub(crate) fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
        {
            c = !c;
        }
    }
    c
}

fn de(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// What a pixel looks like to the hair analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelClass {
    /// Close to the background reference, or of its hue (IMM's teal board).
    Background,
    /// Of the skin's hue and chroma (also in shadow: ears, neck).
    Skin,
    /// Neither, and darker than the skin, or of a warm, light colour (blond), or neutral
    /// (grey or white).
    Hair,
    /// Anything else (clothes lighter than the skin, highlights).
    Other,
}

/// The references of the hair analysis: the skin's Lab and the background's (the photo's top
/// corners, and its left and right edges in bands down to the chin, for backgrounds whose
/// light varies).
#[derive(Clone, Debug)]
struct Refs {
    skin: Option<[f64; 3]>,
    back: Vec<[f64; 3]>,
}

impl Refs {
    /// The class of pixel `(x, y)`: with a person mask, background is what the mask leaves out
    /// (probability below one half) and the colour decides among the rest; without one, the
    /// colour decides all ([`Refs::class`]).
    fn class_at(&self, lab: &Lab, x: u32, y: u32) -> PixelClass {
        let c = lab.at(x, y);
        match &lab.person {
            Some(m) if m[(y * lab.w + x) as usize] < 0.5 => PixelClass::Background,
            Some(_) => self.class_of(c, false),
            None => self.class_of(c, true),
        }
    }

    fn class(&self, c: [f64; 3]) -> PixelClass {
        self.class_of(c, true)
    }

    /// The class of colour `c`, comparing it with the background references when `back`.
    fn class_of(&self, c: [f64; 3], back: bool) -> PixelClass {
        let chroma = |c: [f64; 3]| c[1].hypot(c[2]);
        for &b in self.back.iter().filter(|_| back) {
            if de(c, b) < 8.0 {
                return PixelClass::Background;
            }
            // of the background's hue: the projection of the pixel's chroma on the
            // background's chroma direction is more than a third of the background's chroma
            // (only for a background whose hue is unlike the skin's: a warm backdrop shares
            // the hue of skin and brown hair)
            let bc = chroma(b);
            let unlike_skin = self.skin.is_none_or(|s| s[1] * b[1] + s[2] * b[2] < 0.0);
            if unlike_skin && bc > 5.0 && (c[1] * b[1] + c[2] * b[2]) / bc > bc / 3.0 {
                return PixelClass::Background;
            }
        }
        let Some(s) = self.skin else {
            return PixelClass::Hair;
        };
        let (sc, cc) = (chroma(s), chroma(c));
        let hue_diff = {
            let d = (c[2].atan2(c[1]) - s[2].atan2(s[1])).to_degrees().abs();
            d.min(360.0 - d)
        };
        // (in a photo without colour the skin has no hue or chroma to compare with)
        let grey_photo = sc < 2.0;
        if de(c, s) < 10.0
            || (!grey_photo && hue_diff < 25.0 && cc > 0.55 * sc && c[0] > 0.6 * s[0])
        {
            return PixelClass::Skin;
        }
        // dark, warm and light (blond), or neutral (grey and white hair); in a photo without
        // colour, a pixel clearly lighter than the skin is grey or white hair
        if c[0] < s[0] - 12.0
            || (c[2] > 8.0 && c[1] > 0.0 && cc > 0.4 * sc)
            || (!grey_photo && cc < 0.3 * sc)
            || (grey_photo && c[0] > s[0] + 10.0)
        {
            PixelClass::Hair
        } else {
            PixelClass::Other
        }
    }
}

/// The skin reference (median Lab of the upper cheeks) and the cheek pixels.
fn skin_ref(lab: &Lab, pts: &[[f64; 2]]) -> (Option<[f64; 3]>, Vec<(u32, u32)>) {
    let poly = |idx: &[usize]| idx.iter().map(|&i| pts[i]).collect::<Vec<_>>();
    let mut cheeks = lab.region(&poly(&[41, 40, 39, 31, 2, 1]));
    cheeks.extend(lab.region(&poly(&[46, 47, 42, 35, 14, 15])));
    (lab.median(&cheeks), cheeks)
}

/// The background references: the median of the photo's two top corners (each a fifth of the
/// width, a twentieth of the height), then the medians of its left and right edges (each a
/// twentieth of the width) in four bands from the top to the chin.
fn back_refs(lab: &Lab, pts: &[[f64; 2]], skin: Option<[f64; 3]>) -> Vec<[f64; 3]> {
    let (iw, ih) = (lab.w as f64, lab.h as f64);
    let rect =
        |x0: f64, x1: f64, y0: f64, y1: f64| lab.region(&[[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);
    let mut out = Vec::new();
    let mut corners = rect(0.0, iw * 0.2, 0.0, ih * 0.05);
    corners.extend(rect(iw * 0.8, iw, 0.0, ih * 0.05));
    out.extend(lab.median(&corners));
    let chin = pts[8][1].clamp(ih * 0.1, ih);
    for k in 0..4 {
        let (y0, y1) = (chin * k as f64 / 4.0, chin * (k + 1) as f64 / 4.0);
        out.extend(lab.median(&rect(0.0, iw * 0.05, y0, y1)));
        out.extend(lab.median(&rect(iw * 0.95, iw, y0, y1)));
    }
    // a reference near the skin's colour is a person (a neighbour at the photo's edge), or a
    // backdrop that colour cannot tell from skin: left out
    out.retain(|&b| skin.is_none_or(|s| de(b, s) >= 15.0));
    out
}

/// The hair of the head: grown from the crown. The *seeds* are the crown band's hair-class
/// pixels (0.55–0.95 brow-to-chin heights above the brows, between the outer brow ends); their
/// median colour is the person's hair colour, their median distance from it the hair's spread.
/// The hair is every pixel connected to a seed (8-neighbours) through pixels that are not
/// background, not skin (unless nearer the hair's colour than the skin's: blond hair) and
/// within [`HAIR_SPREAD`] spreads (ΔE 10–30) of the hair colour,
/// inside the head's surroundings (1.3 face widths either side of the face's centre, from 1.4
/// heights above the brows to 0.6 below the chin). Busy backgrounds hold every colour, but
/// seldom one connected to the crown in the hair's own colour.
struct Hair {
    /// Row-major, one flag per pixel.
    mask: Vec<bool>,
}

/// How many of the crown hair's spreads (median ΔE from its median colour) a pixel may be
/// from that colour to be grown into the hair.
const HAIR_SPREAD: f64 = 3.0;

fn grow_hair(lab: &Lab, pts: &[[f64; 2]], refs: &Refs) -> Hair {
    let p = |i: usize| pts[i];
    let w = dist(p(0), p(16)).max(1.0);
    let brow_y = pts[17..27].iter().map(|q| q[1]).sum::<f64>() / 10.0;
    let h = (p(8)[1] - brow_y).max(1.0);
    let (bx0, bx1) = (p(17)[0], p(26)[0]);
    let crown = lab.region(&[
        [bx0, brow_y - 0.95 * h],
        [bx1, brow_y - 0.95 * h],
        [bx1, brow_y - 0.55 * h],
        [bx0, brow_y - 0.55 * h],
    ]);
    let class = |x: u32, y: u32| refs.class_at(lab, x, y);
    let seeds: Vec<(u32, u32)> = crown
        .iter()
        .copied()
        .filter(|&(x, y)| class(x, y) == PixelClass::Hair)
        .collect();
    let mut mask = vec![false; (lab.w * lab.h) as usize];
    if let Some(m) = lab.median(&seeds) {
        let mut d: Vec<f64> = seeds.iter().map(|&(x, y)| de(lab.at(x, y), m)).collect();
        d.sort_by(|a, b| a.total_cmp(b));
        let limit = (HAIR_SPREAD * d[d.len() / 2]).clamp(10.0, 30.0);
        let cx = (p(0)[0] + p(16)[0]) / 2.0;
        let x0 = (cx - 1.3 * w).max(0.0) as u32;
        let x1 = ((cx + 1.3 * w).max(0.0) as u32).min(lab.w - 1);
        let y0 = (brow_y - 1.4 * h).max(0.0) as u32;
        let y1 = ((p(8)[1] + 0.6 * h).max(0.0) as u32).min(lab.h - 1);
        let ok = |x: u32, y: u32| {
            (x0..=x1).contains(&x) && (y0..=y1).contains(&y) && {
                let c = lab.at(x, y);
                let dm = de(c, m);
                // blond hair can pass for skin: kept when nearer the hair's colour
                dm < limit
                    && match class(x, y) {
                        PixelClass::Background => false,
                        PixelClass::Skin => refs.skin.is_some_and(|s| dm < de(c, s)),
                        _ => true,
                    }
            }
        };
        let mut stack: Vec<(u32, u32)> = Vec::new();
        for &(x, y) in &seeds {
            if ok(x, y) && !mask[(y * lab.w + x) as usize] {
                mask[(y * lab.w + x) as usize] = true;
                stack.push((x, y));
            }
        }
        while let Some((x, y)) = stack.pop() {
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if nx < 0 || ny < 0 || nx >= lab.w as i64 || ny >= lab.h as i64 {
                        continue;
                    }
                    let (nx, ny) = (nx as u32, ny as u32);
                    let i = (ny * lab.w + nx) as usize;
                    if !mask[i] && ok(nx, ny) {
                        mask[i] = true;
                        stack.push((nx, ny));
                    }
                }
            }
        }
    }
    Hair { mask }
}

/// Summed-area table of a `w × h` mask: entry `(y, x)` of the `(w + 1) × (h + 1)` table
/// counts the set pixels above and left of `(x, y)`.
fn integral(mask: &[bool], w: usize, h: usize) -> Vec<u32> {
    let mut t = vec![0u32; (w + 1) * (h + 1)];
    for y in 0..h {
        let mut row = 0u32;
        for x in 0..w {
            row += u32::from(mask[y * w + x]);
            t[(y + 1) * (w + 1) + x + 1] = t[y * (w + 1) + x + 1] + row;
        }
    }
    t
}

/// The [`PixelClass`] of every pixel (row-major), as the hair analysis of [`measure`] sees it
/// (for looking at what it does).
///
/// # Panics
/// If `pts` has fewer than 68 points.
pub fn pixel_classes(img: &RgbImage, pts: &[[f64; 2]]) -> Vec<PixelClass> {
    assert!(pts.len() >= 68, "68 landmarks needed");
    let lab = Lab::new(img);
    let skin = skin_ref(&lab, pts).0;
    let refs = Refs {
        skin,
        back: back_refs(&lab, pts, skin),
    };
    let hair = grow_hair(&lab, pts, &refs);
    lab.px
        .iter()
        .zip(&hair.mask)
        .map(|(&c, &is_hair)| match refs.class(c) {
            _ if is_hair => PixelClass::Hair,
            PixelClass::Hair => PixelClass::Other,
            k => k,
        })
        .collect()
}

/// Measures the [`Features`] of the face with landmarks `pts` in `img`.
///
/// # Panics
/// If `pts` has fewer than 68 points.
pub fn measure(img: &RgbImage, pts: &[[f64; 2]]) -> Features {
    measure_with(img, pts, None)
}

/// Measures the [`Features`] of the face with landmarks `pts` in `img`, with the person's
/// probability per pixel `person` (row-major, `img`'s size; from
/// [`crate::segment::person_mask`]) when given: pixels it leaves out are background,
/// whatever their colour.
///
/// # Panics
/// If `pts` has fewer than 68 points, or `person` is not of `img`'s size.
pub fn measure_with(img: &RgbImage, pts: &[[f64; 2]], person: Option<&[f32]>) -> Features {
    assert!(pts.len() >= 68, "68 landmarks needed");
    let mut lab = Lab::new(img);
    if let Some(m) = person {
        assert_eq!(
            m.len(),
            lab.px.len(),
            "person mask of the image's size needed"
        );
        lab.person = Some(m.to_vec());
    }
    let lab = lab;
    let p = |i: usize| pts[i];
    let poly = |idx: &[usize]| idx.iter().map(|&i| pts[i]).collect::<Vec<_>>();
    let w = dist(p(0), p(16)).max(1.0);
    let brow_y = pts[17..27].iter().map(|q| q[1]).sum::<f64>() / 10.0;
    let h = (p(8)[1] - brow_y).max(1.0);

    // references: upper cheeks (skin) and the photo's top corners (background)
    let (skin, cheeks) = skin_ref(&lab, pts);
    let back_all = back_refs(&lab, pts, skin);
    let back = back_all.first().copied();
    let refs = Refs {
        skin,
        back: back_all,
    };
    let hair = grow_hair(&lab, pts, &refs);
    let is_hair = |&(x, y): &(u32, u32)| hair.mask[(y * lab.w + x) as usize];
    // the hair's colour is read from hair-class pixels on the grown hair or within 0.03 face
    // widths of it (its highlights, which the growing leaves out, lie within the hair)
    let near = integral(&hair.mask, lab.w as usize, lab.h as usize);
    let r = (0.03 * w).max(2.0) as i64;
    let near_hair = |x: u32, y: u32| {
        let (x, y) = (x as i64, y as i64);
        let (x0, x1) = ((x - r).max(0), (x + r + 1).min(lab.w as i64));
        let (y0, y1) = ((y - r).max(0), (y + r + 1).min(lab.h as i64));
        let at = |x: i64, y: i64| near[(y * (lab.w as i64 + 1) + x) as usize];
        at(x1, y1) + at(x0, y0) > at(x0, y1) + at(x1, y0)
    };
    let share = |px: &[(u32, u32)]| {
        if px.is_empty() {
            0.0
        } else {
            px.iter().filter(|q| is_hair(q)).count() as f64 / px.len() as f64
        }
    };

    // the head above the brows: the crown band for the coverage, the whole for the colour
    let (bx0, bx1) = (p(17)[0], p(26)[0]);
    let rect =
        |x0: f64, x1: f64, y0: f64, y1: f64| lab.region(&[[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);
    let crown = rect(bx0, bx1, brow_y - 0.95 * h, brow_y - 0.55 * h);
    let crown_hair = share(&crown);
    let head: Vec<(u32, u32)> = rect(
        bx0 - 0.05 * w,
        bx1 + 0.05 * w,
        brow_y - 1.1 * h,
        brow_y - 0.15 * h,
    )
    .into_iter()
    .filter(|&(x, y)| refs.class_at(&lab, x, y) == PixelClass::Hair && near_hair(x, y))
    .collect();
    let (hair_lab, hair_highlight) = if head.len() >= 12 {
        // highlights: the hair pixels between the 70th and 95th percentile of lightness
        let mut v: Vec<[f64; 3]> = head.iter().map(|&(x, y)| lab.at(x, y)).collect();
        v.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let hi = &v[v.len() * 70 / 100..v.len() * 95 / 100];
        let mut m = [0.0; 3];
        for c in hi {
            for k in 0..3 {
                m[k] += c[k] / hi.len() as f64;
            }
        }
        (lab.median(&head), Some(m))
    } else {
        (None, None)
    };

    let (hairline_lab, hairline_height) = hairline(&lab, &refs, pts, brow_y, h);

    // the contour's x at height y (below the chin: points 6 and 10)
    let side_row = |left: bool, y: f64| {
        let idx: Vec<usize> = if left {
            (0..=8).collect()
        } else {
            (8..=16).collect()
        };
        let mut best = if left { p(0)[0] } else { p(16)[0] };
        for k in 0..idx.len() - 1 {
            let (a, b) = (p(idx[k]), p(idx[k + 1]));
            if (a[1] - y) * (b[1] - y) <= 0.0 && (a[1] - b[1]).abs() > 1e-9 {
                let t = (y - a[1]) / (b[1] - a[1]);
                best = a[0] + t * (b[0] - a[0]);
            }
        }
        if y > p(8)[1] {
            best = if left { p(6)[0] } else { p(10)[0] };
        }
        best
    };
    // side bands outside the contour, from `i` to `o` face widths outwards
    let band = |left: bool, y0: f64, y1: f64, i: f64, o: f64| {
        let s = if left { -1.0 } else { 1.0 };
        let (e0, e1) = (side_row(left, y0), side_row(left, y1));
        lab.region(&[
            [e0 + s * i * w, y0],
            [e0 + s * o * w, y0],
            [e1 + s * o * w, y1],
            [e1 + s * i * w, y1],
        ])
    };
    let side = |left: bool, y0: f64, y1: f64| band(left, y0, y1, 0.04, 0.22);
    let nose_y = p(30)[1];
    let mouth_y = p(57)[1];
    let low_end = p(8)[1] + 0.25 * h;
    let sides = [
        share(&side(true, brow_y, nose_y)),
        share(&side(false, brow_y, nose_y)),
        share(&side(true, nose_y, mouth_y)),
        share(&side(false, nose_y, mouth_y)),
        share(&side(true, mouth_y, low_end)),
        share(&side(false, mouth_y, low_end)),
    ];
    let upper_sides_hair = sides[0].min(sides[1]);
    let lower_sides_hair = sides[2].min(sides[3]);
    let lower_side_hair_max = sides[2].max(sides[3]);

    // with a person mask: what of the person is not skin
    let not_skin = |&(x, y): &(u32, u32)| {
        lab.person
            .as_ref()
            .is_some_and(|m| m[(y * lab.w + x) as usize] >= 0.5)
            && refs.class_at(&lab, x, y) != PixelClass::Skin
    };
    let person_share = |px: &[(u32, u32)]| {
        let n = px
            .iter()
            .filter(|&&(x, y)| lab.person.as_ref().unwrap()[(y * lab.w + x) as usize] >= 0.5)
            .count();
        if n == 0 {
            0.0
        } else {
            px.iter().filter(|q| not_skin(q)).count() as f64 / px.len() as f64
        }
    };
    let mut crown_lab = None;
    let mut hair_stats = None;
    let (person_sides, person_crown, person_hair) = if lab.person.is_some() {
        let below = p(8)[1] + 0.6 * h;
        let sides = [
            person_share(&side(true, brow_y, nose_y)),
            person_share(&side(false, brow_y, nose_y)),
            person_share(&side(true, nose_y, mouth_y)),
            person_share(&side(false, nose_y, mouth_y)),
            person_share(&side(true, mouth_y, low_end)),
            person_share(&side(false, mouth_y, low_end)),
            person_share(&band(true, low_end, below, 0.0, 0.2)),
            person_share(&band(false, low_end, below, 0.0, 0.2)),
        ];
        let above: Vec<(u32, u32)> = rect(
            bx0 - 0.05 * w,
            bx1 + 0.05 * w,
            brow_y - 1.1 * h,
            brow_y - 0.15 * h,
        )
        .into_iter()
        .filter(not_skin)
        .collect();
        let hair = lab.median(&above).map(|m| {
            let mut v: Vec<[f64; 3]> = above.iter().map(|&(x, y)| lab.at(x, y)).collect();
            v.sort_by(|a, b| a[0].total_cmp(&b[0]));
            let hi = &v[v.len() * 70 / 100..v.len() * 95 / 100];
            let mut hl = [0.0; 3];
            for c in hi {
                for k in 0..3 {
                    hl[k] += c[k] / hi.len() as f64;
                }
            }
            (m, hl)
        });
        let on_person = |&(x, y): &(u32, u32)| {
            lab.person
                .as_ref()
                .is_some_and(|m| m[(y * lab.w + x) as usize] >= 0.5)
        };
        let head: Vec<(u32, u32)> = crown.iter().copied().filter(on_person).collect();
        let skin_share = if head.is_empty() {
            0.0
        } else {
            head.iter()
                .filter(|&&(x, y)| refs.class_at(&lab, x, y) == PixelClass::Skin)
                .count() as f64
                / head.len() as f64
        };
        crown_lab = lab.median(&head).map(|m| (m, skin_share));
        // the hair colour samples (HairStats)
        let region_above = rect(
            bx0 - 0.05 * w,
            bx1 + 0.05 * w,
            brow_y - 1.1 * h,
            brow_y - 0.15 * h,
        )
        .len();
        let (mx0, mx1) = (p(19)[0], p(24)[0]);
        let forehead = lab.median(&rect(mx0, mx1, brow_y - 0.3 * h, brow_y - 0.1 * h));
        let far = |&(x, y): &(u32, u32)| {
            let c = lab.at(x, y);
            skin.is_none_or(|s| de(c, s) > 12.0)
                && forehead
                    .filter(|&fh| skin.is_none_or(|s| de(fh, s) < 20.0))
                    .is_none_or(|fh| de(c, fh) > 12.0)
        };
        let clean: Vec<(u32, u32)> = above.iter().copied().filter(far).collect();
        let mut side_region = side(true, brow_y, mouth_y);
        side_region.extend(side(false, brow_y, mouth_y));
        let side_px: Vec<(u32, u32)> = side_region
            .iter()
            .copied()
            .filter(not_skin)
            .filter(|&(x, y)| skin.is_none_or(|s| de(lab.at(x, y), s) > 12.0))
            .collect();
        hair_stats = Some(HairStats {
            above: SampleStats::of(&lab, &above, region_above),
            clean: SampleStats::of(&lab, &clean, region_above),
            sides: SampleStats::of(&lab, &side_px, side_region.len()),
        });
        (Some(sides), Some(share_of(&crown, &not_skin)), hair)
    } else {
        (None, None, None)
    };

    // facial hair
    let lip = lab.region(&poly(&[31, 32, 33, 34, 35, 53, 52, 51, 50, 49]));
    let chin = lab.region(&poly(&[59, 58, 57, 56, 55, 10, 9, 8, 7, 6]));
    let jaw_l = lab.region(&poly(&[3, 4, 5, 59, 48]));
    let jaw_r = lab.region(&poly(&[13, 12, 11, 55, 54]));
    let sl = skin.map_or(50.0, |s| s[0]);
    let dark = |px: &[(u32, u32)]| lab.median(px).map_or(0.0, |m| sl - m[0]);
    let ref_tex = lab.texture(&cheeks).max(0.5);
    let tex = |px: &[(u32, u32)]| lab.texture(px) / ref_tex;

    // glasses: horizontal edges across the bridge and at the outer eye sides
    let bridge = lab.region(&[
        [p(39)[0], p(27)[1] - 0.05 * h],
        [p(42)[0], p(27)[1] - 0.05 * h],
        [p(42)[0], p(28)[1]],
        [p(39)[0], p(28)[1]],
    ]);
    let ew = dist(p(36), p(39));
    let temple = |a: usize, s: f64| {
        let q = p(a);
        lab.region(&[
            [q[0] + s * 0.1 * ew, q[1] - 0.6 * ew],
            [q[0] + s * 0.6 * ew, q[1] - 0.6 * ew],
            [q[0] + s * 0.6 * ew, q[1] + 0.6 * ew],
            [q[0] + s * 0.1 * ew, q[1] + 0.6 * ew],
        ])
    };
    let ref_edges = lab.horizontal_edges(&cheeks).max(0.5);
    let temple_edges = (lab.horizontal_edges(&temple(36, -1.0))
        + lab.horizontal_edges(&temple(45, 1.0)))
        / 2.0
        / ref_edges;

    let colours = crate::palette::sample(img, pts);
    Features {
        crown_hair,
        upper_sides_hair,
        lower_sides_hair,
        lower_side_hair_max,
        sides,
        hair_lab,
        hair_highlight,
        hairline_lab,
        hairline_height,
        back_lab: back,
        skin_lab: skin,
        lip_dark: dark(&lip),
        chin_dark: dark(&chin),
        jaw_dark: dark(&jaw_l).min(dark(&jaw_r)),
        lip_texture: tex(&lip),
        chin_texture: tex(&chin),
        jaw_texture: tex(&jaw_l).min(tex(&jaw_r)),
        bridge_edges: lab.horizontal_edges(&bridge) / ref_edges,
        temple_edges,
        length_ratio: h * 1.3 / w,
        jaw_ratio: dist(p(4), p(12)) / w,
        person_sides,
        person_crown,
        person_crown_lab: crown_lab,
        person_hair,
        hair_stats,
        sclera_lab: colours.sclera.map(srgb_to_lab),
        cheek_lab: colours.skin.map(srgb_to_lab),
        descriptor: None,
        parse: None,
    }
}

/// The share of `px` for which `keep` holds (0 for none).
fn share_of(px: &[(u32, u32)], keep: &dyn Fn(&(u32, u32)) -> bool) -> f64 {
    if px.is_empty() {
        0.0
    } else {
        px.iter().filter(|q| keep(q)).count() as f64 / px.len() as f64
    }
}

/// The hair seen just above the hairline: in each pixel column between the middles of the
/// two brows (points 19 and 24), going up the forehead from 0.2 `h` above the brow line to 1.0
/// `h`, the first run of pixels that are not skin (0.03 `h` long; skin as the pixel classes
/// have it, but no darker than 0.75 of the skin reference) is the hairline; the pixels from
/// there to 0.08 `h` above it are hair, whatever the background beyond (the hair sits on the
/// forehead). Returns their median Lab and the hairline's median height above the brow line
/// (in `h`), if at least a third of the columns found one.
fn hairline(
    lab: &Lab,
    refs: &Refs,
    pts: &[[f64; 2]],
    brow_y: f64,
    h: f64,
) -> (Option<[f64; 3]>, Option<f64>) {
    let (x0, x1) = (pts[19][0].min(pts[24][0]), pts[19][0].max(pts[24][0]));
    let xa = x0.ceil().max(0.0) as i64;
    let xb = (x1.floor() as i64).min(lab.w as i64 - 1);
    let start = (brow_y - 0.2 * h).round() as i64;
    let stop = ((brow_y - 1.0 * h).round() as i64).max(0);
    let run = ((0.03 * h).round() as i64).max(2);
    let depth = ((0.08 * h).round() as i64).max(3);
    if xa > xb || start >= lab.h as i64 || start <= stop {
        return (None, None);
    }
    // the forehead is lit like the cheeks: skin here is what the pixel classes call skin, but
    // at no less than 0.75 of the reference's lightness (not the deep shadow they allow, into
    // which light brown hair would pass)
    let Some(s) = refs.skin else {
        return (None, None);
    };
    let skin = |x: i64, y: i64| {
        let c = lab.at(x as u32, y as u32);
        refs.class_at(lab, x as u32, y as u32) == PixelClass::Skin
            && (de(c, s) < 10.0 || c[0] >= 0.75 * s[0])
    };
    let mut px = Vec::new();
    let mut heights = Vec::new();
    let columns = xb - xa + 1;
    for x in xa..=xb {
        let mut y = start.min(lab.h as i64 - 1);
        let mut found = None;
        while y - run >= stop {
            if (0..run).all(|k| !skin(x, y - k)) {
                found = Some(y);
                break;
            }
            y -= 1;
        }
        let Some(y) = found else { continue };
        heights.push((brow_y - y as f64) / h);
        for yy in (y - depth).max(0)..=y {
            px.push((x as u32, yy as u32));
        }
    }
    if (heights.len() as i64) * 3 < columns {
        return (None, None);
    }
    heights.sort_by(f64::total_cmp);
    (lab.median(&px), Some(heights[heights.len() / 2]))
}

/// The hair colour class of the hair's highlights' Lab colour `c` seen beside skin of Lab
/// colour `skin` (lightness and chroma are compared relative to the skin's, which undoes dim
/// light; `greyscale`: from lightness only). `black`: the highlights' yellowness (Lab b) below
/// which dark hair is black; `blond`: the lightness relative to the skin's above which hair is
/// blond.
pub fn hair_colour_class(
    c: [f64; 3],
    skin: [f64; 3],
    greyscale: bool,
    black: f64,
    blond: f64,
) -> &'static str {
    let l = c[0] / skin[0].max(1.0);
    let chroma = c[1].hypot(c[2]);
    let rel_chroma = chroma / skin[1].hypot(skin[2]).max(1.0);
    let hue = c[2].atan2(c[1]).to_degrees();
    if greyscale {
        return if l < 0.25 {
            "black"
        } else if l < blond {
            "brown"
        } else {
            "blond"
        };
    }
    if chroma < 6.0 && l > 0.5 {
        "grey"
    } else if rel_chroma > 0.7 && (0.0..50.0).contains(&hue) && l < 0.8 {
        "red"
    } else if l > blond {
        "blond"
    } else if c[2] < black && l < 0.3 {
        "black"
    } else {
        "brown"
    }
}

/// The hair colour class of the hair just above the hairline, of Lab colour `c`, beside skin
/// of Lab colour `skin` (in a colour photo). Lightness and chroma are read relative to the
/// skin's, which undoes the light and the camera's exposure: `grey` for light (above 0.75 of
/// the skin's lightness) and pale hair (below 0.5 of its chroma); `red` for a red-orange hue
/// (0–50°) more saturated than 0.85 of the skin and not light; `blond` for light (above
/// 0.55) and coloured hair (above 0.55 of the skin's chroma); `black` for dark (below 0.5)
/// and pale hair (below 0.45); else `brown`. The values were placed by hand from the hairline
/// readings of the IMM photos and of the three sets of unseen photos in
/// `photo/tests/describe_unseen.rs` (see the README, section "Likeness").
pub fn hairline_colour_class(c: [f64; 3], skin: [f64; 3]) -> &'static str {
    let l = c[0] / skin[0].max(1.0);
    let chroma = c[1].hypot(c[2]) / skin[1].hypot(skin[2]).max(1.0);
    let hue = c[2].atan2(c[1]).to_degrees();
    if l > 0.75 && chroma < 0.5 {
        "grey"
    } else if chroma > 0.85 && (0.0..50.0).contains(&hue) && l < 0.8 {
        "red"
    } else if l > 0.55 && chroma > 0.55 {
        "blond"
    } else if l < 0.5 && chroma < 0.45 {
        "black"
    } else {
        "brown"
    }
}

/// The face shape class of the landmark ratios.
pub fn face_shape_class(length_ratio: f64, jaw_ratio: f64) -> &'static str {
    if length_ratio > 1.42 {
        "long"
    } else if jaw_ratio > 0.86 {
        "square"
    } else if length_ratio < 1.30 {
        "round"
    } else {
        "oval"
    }
}

/// Decides the classes from the measurements.
pub fn classify(f: &Features, greyscale: bool, t: &Thresholds) -> Description {
    classify_with(f, greyscale, None, t)
}

/// Decides the classes from the measurements and the sex network's probability that the face
/// is a woman's (`female`), when there is one. With the person mask's measurements
/// ([`Features::person_sides`]), hair length and the grey of the hair come from them.
pub fn classify_with(
    f: &Features,
    greyscale: bool,
    female: Option<f64>,
    t: &Thresholds,
) -> Description {
    let sure_female = female.is_some_and(|p| p > SURE_FEMALE);
    // the learned readings, where their inputs were measured
    let learned_length = female
        .filter(|&p| t.learned && p <= 0.5)
        .and_then(|_| crate::hair_model::male_hair_length(f, female))
        .map(|r| r.0);
    // a woman's: the descriptor's probe
    let learned_female_length = f
        .descriptor
        .as_deref()
        .filter(|_| t.learned && female.is_some_and(|p| p > 0.5))
        .and_then(crate::probes::female_hair_length)
        .and_then(|p| {
            p.into_iter()
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(c, _)| c)
        });
    // with the face parser: one reading of every face's length, and a man's head bald where
    // the parser finds the crown bare (no hair, mostly skin)
    let learned_parse_length = female
        .filter(|_| t.learned)
        .and_then(|_| crate::hair_model::hair_length(f, female))
        .map(|r| r.0)
        .map(|l| match &f.parse {
            Some(p)
                if !female.is_some_and(|p| p > 0.5)
                    && p.crown[0] < PARSE_BALD_HAIR
                    && p.crown[1] > PARSE_BALD_SKIN =>
            {
                "bald"
            }
            _ => l,
        });
    let learned_colour = (t.learned && !greyscale)
        .then(|| crate::hair_model::hair_colour(f))
        .flatten()
        .map(|r| r.0);
    let hair_length = match (f.person_crown, f.person_sides) {
        // with the face parser (and the person mask and the sex): its learned reading of every
        // face's length ([`crate::hair_model::hair_length`]); without it, with the person mask:
        // the crown's and the sides' non-skin share of the person
        // and the sex: a woman's hair is the descriptor probe's length, else long (tied back,
        // it hides behind the head, and the labels count it long), a man's is the learned
        // reading's, else bald when the crown holds no hair or is mostly
        // skin, long when every side band is hair, medium when a side beside the nose and
        // mouth mostly is
        (Some(crown), Some(ps)) if female.is_some() => {
            let sides = ps[2].min(ps[3]).min(ps[4]).min(ps[5]);
            if let Some(l) = learned_parse_length {
                l
            } else if female.is_some_and(|p| p > 0.5) {
                learned_female_length.unwrap_or("long")
            } else if let Some(l) = learned_length {
                l
            } else if crown < t.person_bald
                || f.person_crown_lab
                    .is_some_and(|(_, skin)| skin > t.person_bald_skin)
            {
                "bald"
            } else if sides > t.person_long {
                "long"
            } else if ps[2].max(ps[3]) > t.person_medium {
                "medium"
            } else {
                "short"
            }
        }
        // without the sex: the crown, and both sides beside the nose and mouth for long
        (Some(crown), Some(ps)) => {
            if crown < t.person_bald_alone {
                "bald"
            } else if ps[2].min(ps[3]) > t.person_long_alone {
                "long"
            } else {
                "short"
            }
        }
        _ => {
            if f.crown_hair < t.bald_crown {
                "bald"
            } else if f.lower_sides_hair > t.long_sides {
                "long"
            } else if f.lower_side_hair_max > t.medium_sides {
                "medium"
            } else {
                "short"
            }
        }
    };
    let skin = f.skin_lab.unwrap_or([50.0, 15.0, 10.0]);
    // grey hair shows in the person's hair highlights (the hairline is often a darker root)
    let grey = f.person_hair.is_some_and(|(_, hl)| {
        let l = hl[0] / skin[0].max(1.0);
        let chroma = hl[1].hypot(hl[2]) / skin[1].hypot(skin[2]).max(1.0);
        !greyscale && chroma < t.grey_chroma && l > t.grey_light
    });
    // so does blond (light, coloured and yellow highlights over hair that is not dark)
    let blond = f.person_hair.is_some_and(|(m, hl)| {
        let rel_l = |c: [f64; 3]| c[0] / skin[0].max(1.0);
        let chroma = hl[1].hypot(hl[2]) / skin[1].hypot(skin[2]).max(1.0);
        let hue = hl[2].atan2(hl[1]).to_degrees();
        !greyscale && rel_l(hl) > 0.6 && chroma > 0.4 && hue > 65.0 && rel_l(m) > 0.3
    });
    let hair_colour = match (f.hairline_lab, f.hair_highlight) {
        _ if learned_colour.is_some() => learned_colour.unwrap_or("brown"),
        _ if grey => "grey",
        _ if blond => "blond",
        (Some(c), _) if !greyscale => hairline_colour_class(c, skin),
        (_, Some(c)) => hair_colour_class(c, skin, greyscale, t.black_hair, t.blond_hair),
        _ => "brown",
    };
    let beard = f.chin_dark > t.beard_dark || f.chin_texture > t.beard_texture;
    // with the face descriptor, the probes read facial hair and glasses
    let probed_facial = f.descriptor.as_deref().and_then(|d| {
        let with_face = f.parse.as_ref().and_then(|p| {
            crate::probes::facial_hair_with_face(
                d,
                p.lower_deep.as_deref()?,
                p.lip_deep.as_deref()?,
            )
        });
        with_face.or_else(|| crate::probes::facial_hair(d))
    });
    let probed_glasses = f.descriptor.as_deref().and_then(crate::probes::glasses);
    let curly = f
        .descriptor
        .as_deref()
        .and_then(crate::probes::curly)
        .filter(|_| hair_length != "bald");
    let receding = match (&f.descriptor, &f.parse) {
        (Some(d), Some(p)) if hair_length == "short" && female.is_some_and(|v| v <= 0.5) => {
            crate::probes::receding(
                d,
                crate::probes::HairlineGeometry {
                    hairline_height: f.hairline_height.unwrap_or(0.0),
                    crown_hair: f.crown_hair,
                    parsed_crown_hair: p.crown[0],
                    parsed_crown_skin: p.crown[1],
                },
            )
        }
        _ => None,
    };
    let facial_hair = if sure_female {
        "none"
    } else if let Some(p) = &probed_facial {
        p.iter()
            .fold(
                ("none", f64::MIN),
                |b, &(c, v)| if v > b.1 { (c, v) } else { b },
            )
            .0
    } else if !beard && f.lip_dark - f.chin_dark > t.moustache_margin && f.lip_dark > t.stubble_dark
    {
        "moustache"
    } else if beard {
        "beard"
    } else if f.chin_dark > t.stubble_dark || f.chin_texture > t.stubble_texture {
        "stubble"
    } else {
        "none"
    };
    Description {
        hair_length: hair_length.into(),
        hair_colour: hair_colour.into(),
        hair_texture: curly.map(|p| {
            if p > crate::probes::CURLY_ABOVE {
                "curly"
            } else {
                "straight"
            }
            .to_string()
        }),
        curly_probability: curly,
        hairline: receding.map(|p| {
            if p > crate::probes::RECEDING_ABOVE {
                "receding"
            } else {
                "full"
            }
            .to_string()
        }),
        receding_probability: receding,
        // the face parser's hair pixels where it ran (the hair's own), else the hairline's
        hair_rgb: f
            .parse
            .as_ref()
            .and_then(|p| p.hair.as_ref())
            .map(|h| [h.l[2], h.ab[0], h.ab[1]])
            .or(f.hairline_lab.filter(|_| !greyscale))
            .or(f.hair_lab)
            .map(lab_to_srgb),
        facial_hair: facial_hair.into(),
        glasses: probed_glasses.map_or(f.bridge_edges > t.glasses_edges, |p| p > 0.5),
        skin_rgb: f.skin_lab.map(lab_to_srgb),
        skin_tone: match (&f.descriptor, f.cheek_lab) {
            (Some(d), Some(c)) if !greyscale => {
                crate::probes::skin_tone(d, c, f.sclera_lab).map(|t| (t * 10.0).round() / 10.0)
            }
            _ => None,
        },
        face_shape: face_shape_class(f.length_ratio, f.jaw_ratio).into(),
        greyscale,
        sex: female.map(|p| if p > 0.5 { "female" } else { "male" }.to_string()),
        female_probability: female,
        networks: Vec::new(),
        notes: Vec::new(),
        features: f.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgb;

    /// A 400×400 face from dlib's mean shape: background, skin over the face and forehead,
    /// hair painted on the crown (and beside the face down to the shoulders when `long`),
    /// and optionally a dark chin.
    /// A parse of `pts`'s region whose classes follow `class(x, y)` (image coordinates).
    fn parse_by(
        img: &RgbImage,
        pts: &[[f64; 2]],
        class: impl Fn(f64, f64) -> u8,
    ) -> crate::parse::Parse {
        let region = crate::parse::region(pts);
        let side = 128;
        let cell = (region[2] - region[0]) / side as f64;
        let mut classes = Vec::with_capacity(side * side);
        for gy in 0..side {
            for gx in 0..side {
                let (x, y) = (
                    region[0] + (gx as f64 + 0.5) * cell,
                    region[1] + (gy as f64 + 0.5) * cell,
                );
                classes.push(class(x, y));
            }
        }
        crate::parse::Parse {
            region,
            side,
            classes,
            image: img.dimensions(),
            hair_deep: None,
            lower_deep: None,
            lip_deep: None,
        }
    }

    #[test]
    fn a_bare_crown_in_the_parse_reads_bald() {
        let mut f = Features {
            skin_lab: Some([60.0, 15.0, 18.0]),
            person_sides: Some([0.3; 8]),
            person_crown: Some(0.8),
            hair_stats: Some(HairStats::default()),
            parse: Some(ParseFeatures {
                crown: [0.01, 0.8, 0.0],
                ..ParseFeatures::default()
            }),
            ..Features::default()
        };
        let t = Thresholds::with_networks();
        assert!(crate::hair_model::hair_length(&f, Some(0.1)).is_some());
        assert_eq!(classify_with(&f, false, Some(0.1), &t).hair_length, "bald");
        // not for a woman, nor without the learned readings
        assert_ne!(classify_with(&f, false, Some(0.9), &t).hair_length, "bald");
        let rules = Thresholds {
            learned: false,
            ..t
        };
        assert_ne!(
            classify_with(&f, false, Some(0.1), &rules).hair_length,
            "bald"
        );
        // hair on the crown: the classifier decides
        f.parse.as_mut().unwrap().crown = [0.9, 0.05, 0.0];
        let read = classify_with(&f, false, Some(0.1), &t).hair_length;
        let learned = crate::hair_model::hair_length(&f, Some(0.1)).unwrap().0;
        assert_eq!(read, learned);
    }

    #[test]
    fn parse_features_measure_the_hair_classes_against_the_face() {
        use crate::parse::{HAIR, SKIN};
        let (face, pts) = painted([60, 40, 30], false, false);
        // room below the chin for every band
        let mut img = RgbImage::from_pixel(400, 900, Rgb([150, 190, 230]));
        image::imageops::replace(&mut img, &face, 0, 0);
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0 + 0.5;
        let chin = pts[8][1] + 0.5;
        let h = chin - brow_y;
        let cx = (pts[0][0] + pts[16][0]) / 2.0 + 0.5;
        let w = dist(pts[0], pts[16]);
        // short hair: everything above 0.1 h over the brows is hair, the rest skin
        let top = brow_y - 0.1 * h;
        let short = parse_by(&img, &pts, |_, y| if y < top { HAIR } else { SKIN });
        let f = parse_features(&img, &pts, &short);
        assert_eq!(f.crown, [1.0, 0.0, 0.0]);
        assert_eq!(f.sides, [0.0; 5]);
        // the 95th percentile of the hair's rows: just above `top` (the hair runs from the
        // region's top to it, and 5 % of that span lies lower)
        let want = (top - chin) / h;
        let span = (top - short.region[1]) / h;
        assert!(
            f.lowest < want && f.lowest > want - 0.06 * span,
            "{} against {want}",
            f.lowest
        );
        // long hair: beside the face (beyond 0.45 w) hair down to 0.5 h below the chin
        let long = parse_by(&img, &pts, |x, y| {
            if y < top || ((x - cx).abs() >= 0.45 * w && y < chin + 0.5 * h) {
                HAIR
            } else {
                SKIN
            }
        });
        let f = parse_features(&img, &pts, &long);
        for k in 0..3 {
            assert!(f.sides[k] > 0.97, "band {k}: {:?}", f.sides);
        }
        // the fourth band (0.35–0.7 h below the chin) is hair in its upper 0.15 of 0.35
        assert!((f.sides[3] - 0.15 / 0.35).abs() < 0.06, "{:?}", f.sides);
        assert_eq!(f.sides[4], 0.0);
        // the hair's lowest rows (its 95th percentile, most of the hair being the crown's)
        // are below the chin, and not below the hair's end
        assert!(f.lowest > 0.2 && f.lowest <= 0.5, "{}", f.lowest);
        assert!(f.hair_to_skin > 0.0);
        // the bands lie inside this 400 × 900 photo but for their outer edges (1.1 w from the
        // face's middle reaches past the sides)
        assert!(
            f.sides_visible.iter().all(|&v| v > 0.9 && v < 1.0),
            "{:?}",
            f.sides_visible
        );
        // the hair sample's colour is the painted crown's (dark brown) when the hair class
        // covers the painted crown
        let (l, r) = (pts[0][0], pts[16][0]);
        let crown = parse_by(&img, &pts, |x, y| {
            let painted =
                x >= l - 10.0 && x <= r + 10.0 && y < brow_y - 0.5 * h && y > brow_y - 1.2 * h;
            if painted {
                HAIR
            } else {
                SKIN
            }
        });
        let hair = parse_features(&img, &pts, &crown)
            .hair
            .expect("a hair sample");
        let want = srgb_to_lab([60, 40, 30]);
        assert!((hair.l[2] - want[0]).abs() < 1.0, "{hair:?}");
    }

    #[test]
    fn parse_features_find_the_shoulders_and_the_hair_on_them() {
        use crate::parse::{CLOTHES, HAIR, SKIN};
        let (face, pts) = painted([60, 40, 30], false, false);
        let mut img = RgbImage::from_pixel(400, 900, Rgb([150, 190, 230]));
        image::imageops::replace(&mut img, &face, 0, 0);
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0 + 0.5;
        let chin = pts[8][1] + 0.5;
        let h = chin - brow_y;
        let top = brow_y - 0.1 * h;
        let cx = (pts[0][0] + pts[16][0]) / 2.0 + 0.5;
        let w = dist(pts[0], pts[16]);
        // clothes from 0.5 h below the chin, hair above `top`, skin between; with `hanging`
        // hair also hangs beside the face (0.45–0.7 w from its middle) over the shoulders
        let shoulders = chin + 0.5 * h;
        let parse = |hanging: bool| {
            parse_by(&img, &pts, move |x, y| {
                let dx = (x - cx).abs();
                if y < top || (hanging && (0.45 * w..0.7 * w).contains(&dx) && y < shoulders + h) {
                    HAIR
                } else if y >= shoulders {
                    CLOTHES
                } else {
                    SKIN
                }
            })
        };
        let f = parse_features(&img, &pts, &parse(false));
        // the shoulders' top is the clothes' first rows (the 10th percentile lies just below)
        let got = f.shoulder.expect("clothes beside the face");
        let want = (shoulders - chin) / h;
        assert!(got >= want && got < want + 0.1, "{got} against {want}");
        assert_eq!(f.hair_at_shoulder, 0.0);
        // the hair's lowest reach is above the shoulders
        assert!(f.lowest < got);
        let g = parse_features(&img, &pts, &parse(true));
        // hair over the shoulders: part of the band beside the face, and reaching below
        // the shoulders' top
        assert!(
            g.hair_at_shoulder > 0.2 && g.hair_at_shoulder < 1.0,
            "{}",
            g.hair_at_shoulder
        );
        assert!(
            g.lowest > g.shoulder.unwrap(),
            "{} {:?}",
            g.lowest,
            g.shoulder
        );
        // and no parse without clothes: no shoulders
        let bare = parse_by(&img, &pts, |_, y| if y < top { HAIR } else { SKIN });
        assert_eq!(parse_features(&img, &pts, &bare).shoulder, None);
    }

    fn painted(hair: [u8; 3], long: bool, beard: bool) -> (RgbImage, Vec<[f64; 2]>) {
        let pts = crate::palette::tests::mean_face(400.0);
        let mut img = RgbImage::from_pixel(400, 400, Rgb([150, 190, 230]));
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
        let h = pts[8][1] - brow_y;
        let (l, r) = (pts[0][0], pts[16][0]);
        let skin = [225, 175, 145];
        let mut face: Vec<[f64; 2]> = pts[0..17].to_vec();
        face.push([r, brow_y - 0.6 * h]);
        face.push([l, brow_y - 0.6 * h]);
        for y in 0..400u32 {
            for x in 0..400u32 {
                let (xf, yf) = (x as f64, y as f64);
                let in_face = inside(&face, [xf, yf]);
                let crown = xf >= l - 10.0
                    && xf <= r + 10.0
                    && yf < brow_y - 0.5 * h
                    && yf > brow_y - 1.2 * h;
                let sides = long
                    && yf >= brow_y - 0.6 * h
                    && xf > l - 0.3 * (r - l)
                    && xf < r + 0.3 * (r - l)
                    && !inside(&face, [xf, yf]);
                if crown || sides {
                    img.put_pixel(x, y, Rgb(hair));
                } else if in_face {
                    img.put_pixel(x, y, Rgb(skin));
                }
            }
        }
        if beard {
            for y in 0..400u32 {
                for x in 0..400u32 {
                    let (xf, yf) = (x as f64, y as f64);
                    if yf > pts[57][1] && yf <= pts[8][1] + 2.0 && xf > pts[5][0] && xf < pts[11][0]
                    {
                        img.put_pixel(x, y, Rgb([60, 40, 30]));
                    }
                }
            }
        }
        (img, pts)
    }

    #[test]
    fn painted_faces_are_described() {
        let (img, pts) = painted([70, 45, 30], false, false);
        let d = describe(&img, &pts);
        assert_eq!(
            (
                d.hair_length.as_str(),
                d.facial_hair.as_str(),
                d.glasses,
                d.greyscale
            ),
            ("short", "none", false, false),
            "{:#?}",
            d.features
        );
        assert_eq!(
            d.skin_rgb.map(|c| c.map(|v| v / 4)),
            Some([225 / 4, 175 / 4, 145 / 4])
        );
        assert_eq!(
            d.hair_rgb,
            Some([70, 45, 30]).map(|c| lab_to_srgb(srgb_to_lab(c)))
        );
        assert_eq!(d.hair_colour, "brown");

        let (img, pts) = painted([70, 45, 30], true, true);
        let d = describe(&img, &pts);
        assert_eq!(
            (d.hair_length.as_str(), d.facial_hair.as_str()),
            ("long", "beard"),
            "{:#?}",
            d.features
        );

        let (img, pts) = painted([8, 6, 5], false, false);
        assert_eq!(describe(&img, &pts).hair_colour, "black");
        let (img, pts) = painted([225, 200, 140], true, false);
        let d = describe(&img, &pts);
        assert_eq!(
            (d.hair_colour.as_str(), d.hair_length.as_str()),
            ("blond", "long"),
            "{:#?}",
            d.features
        );
        let (img, pts) = painted([200, 200, 200], false, false);
        assert_eq!(describe(&img, &pts).hair_colour, "grey");
        let (img, pts) = painted([150, 60, 25], false, false);
        assert_eq!(describe(&img, &pts).hair_colour, "red");
    }

    #[test]
    fn a_grey_photo_is_marked_and_read_by_lightness() {
        let (img, pts) = painted([70, 45, 30], false, false);
        let grey = RgbImage::from_fn(400, 400, |x, y| {
            let p = img.get_pixel(x, y).0;
            let v = ((p[0] as u32 * 3 + p[1] as u32 * 6 + p[2] as u32) / 10) as u8;
            Rgb([v, v, v])
        });
        assert!(!is_greyscale(&img) && is_greyscale(&grey));
        let d = describe(&grey, &pts);
        assert!(d.greyscale);
        assert_eq!(d.hair_colour, "brown", "{:?}", d.features.hair_lab);
    }

    #[test]
    fn pixel_classes_separate_hair_skin_and_background() {
        let (mut img, pts) = painted([70, 45, 30], false, false);
        // a shadowed ear beside the face: the skin's colour at 0.7 of its light
        let ear = ((pts[0][0] - 6.0) as u32, pts[1][1] as u32);
        img.put_pixel(ear.0, ear.1, Rgb([158, 123, 102]));
        // a darker patch of the backdrop (its light falls off) far from the face
        img.put_pixel(5, 390, Rgb([60, 80, 100]));
        let c = pixel_classes(&img, &pts);
        let at = |x: u32, y: u32| c[(y * 400 + x) as usize];
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
        let h = pts[8][1] - brow_y;
        assert_eq!(
            at(pts[27][0] as u32, (brow_y - 0.8 * h) as u32),
            PixelClass::Hair
        );
        assert_eq!(
            at(pts[29][0] as u32 - 30, pts[29][1] as u32),
            PixelClass::Skin
        );
        assert_eq!(at(ear.0, ear.1), PixelClass::Skin);
        assert_eq!(at(5, 5), PixelClass::Background);
        assert_eq!(at(5, 390), PixelClass::Background);
    }

    /// The hair is the region grown from the crown: a patch of the hair's colour that does
    /// not touch the head is not hair; a warm backdrop of the skin's hue does not swallow the
    /// face; white hair in a grey photo is hair.
    #[test]
    fn the_hair_is_grown_from_the_crown() {
        let (mut img, pts) = painted([70, 45, 30], false, false);
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
        let h = pts[8][1] - brow_y;
        let crown = (pts[27][0] as u32, (brow_y - 0.8 * h) as u32);
        // a dark patch of the hair's colour beside the lower face, apart from the head
        let patch = ((pts[4][0] - 30.0) as u32, pts[4][1] as u32);
        for y in patch.1 - 6..patch.1 + 6 {
            for x in patch.0 - 6..patch.0 + 6 {
                img.put_pixel(x, y, Rgb([70, 45, 30]));
            }
        }
        let c = pixel_classes(&img, &pts);
        let at = |c: &[PixelClass], (x, y): (u32, u32)| c[(y * 400 + x) as usize];
        assert_eq!(at(&c, crown), PixelClass::Hair);
        assert_ne!(at(&c, patch), PixelClass::Hair);
        // a warm backdrop near the skin's hue: the cheek stays skin, the crown hair
        let cheek = (pts[29][0] as u32 - 30, pts[29][1] as u32);
        let backdrop = Rgb([200, 150, 110]);
        let mut warm = img.clone();
        for (x, y, p) in warm.enumerate_pixels_mut() {
            if *p == Rgb([150, 190, 230]) && (x, y) != cheek {
                *p = backdrop;
            }
        }
        let c = pixel_classes(&warm, &pts);
        assert_eq!(at(&c, cheek), PixelClass::Skin);
        assert_eq!(at(&c, crown), PixelClass::Hair);
        // white hair in a grey photo
        let (img, pts) = painted([235, 235, 235], false, false);
        let grey = RgbImage::from_fn(400, 400, |x, y| {
            let p = img.get_pixel(x, y).0;
            let v = ((p[0] as u32 * 3 + p[1] as u32 * 6 + p[2] as u32) / 10) as u8;
            Rgb([v, v, v])
        });
        let c = pixel_classes(&grey, &pts);
        assert_eq!(at(&c, crown), PixelClass::Hair);
        assert_eq!(at(&c, cheek), PixelClass::Skin);
    }

    #[test]
    fn hair_colour_classes_read_the_highlights_against_the_skin() {
        let skin = [50.0, 20.0, 10.0];
        let class = |c: [f64; 3]| hair_colour_class(c, skin, false, 2.5, 0.44);
        // dim IMM-like highlights: dark and neutral is black, dark and warm is brown
        assert_eq!(class([9.0, 3.0, 1.0]), "black");
        assert_eq!(class([9.0, 6.0, 5.0]), "brown");
        // light relative to the skin is blond, whatever the exposure
        assert_eq!(class([25.0, 8.0, 12.0]), "blond");
        assert_eq!(
            hair_colour_class([50.0, 8.0, 12.0], [100.0, 20.0, 10.0], false, 2.5, 0.44),
            "blond"
        );
        // red-orange with a chroma near the skin's, grey: light and without chroma
        assert_eq!(class([20.0, 16.0, 11.0]), "red");
        assert_eq!(class([40.0, 1.0, 2.0]), "grey");
        // a grey photo: lightness only
        assert_eq!(
            hair_colour_class([5.0, 0.0, 0.0], [50.0, 0.0, 0.0], true, 2.5, 0.44),
            "black"
        );
        assert_eq!(
            hair_colour_class([30.0, 0.0, 0.0], [50.0, 0.0, 0.0], true, 2.5, 0.44),
            "blond"
        );
    }

    /// The hairline is where the forehead's skin ends going up: on the painted face the hair
    /// starts 0.5 `h` above the brow line, and its colour is read there even when the
    /// background above the head is nearer black than the hair (a busy or dark backdrop).
    #[test]
    fn the_hairline_is_read_on_the_forehead() {
        let (mut img, pts) = painted([150, 110, 60], false, false);
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
        let h = pts[8][1] - brow_y;
        // a black backdrop from 0.62 h above the brows: above the hair band's first 0.08 h
        for y in 0..(brow_y - 0.62 * h) as u32 {
            for x in 0..400 {
                img.put_pixel(x, y, Rgb([10, 10, 10]));
            }
        }
        let f = measure(&img, &pts);
        let height = f.hairline_height.expect("a hairline");
        assert!((height - 0.5).abs() < 0.02, "hairline at {height} h");
        let want = srgb_to_lab([150, 110, 60]);
        let got = f.hairline_lab.unwrap();
        assert!(de(got, want) < 0.5, "{got:?} against {want:?}");
        // a bald head (skin up to the top of the photo): no hairline
        let (mut bald, pts) = painted([150, 110, 60], false, false);
        for y in 0..(brow_y - 0.15 * h) as u32 {
            for x in (pts[0][0] as u32)..=(pts[16][0] as u32) {
                bald.put_pixel(x, y, Rgb([225, 175, 145]));
            }
        }
        assert_eq!(measure(&bald, &pts).hairline_lab, None);
    }

    #[test]
    fn hairline_colour_classes_read_lightness_and_chroma_against_the_skin() {
        // skin of chroma 20 (a 16, b 12), lightness 60
        let skin = [60.0, 16.0, 12.0];
        let class = |l: f64, chroma: f64, hue: f64| {
            let r = hue.to_radians();
            hairline_colour_class([l, chroma * r.cos(), chroma * r.sin()], skin)
        };
        // relative lightness 0.3, relative chroma 0.3 / 0.6: black / brown
        assert_eq!(class(18.0, 6.0, 60.0), "black");
        assert_eq!(class(18.0, 12.0, 60.0), "brown");
        // light and coloured: blond; light and pale: grey (also lighter than the skin)
        assert_eq!(class(40.0, 16.0, 70.0), "blond");
        assert_eq!(class(50.0, 6.0, 70.0), "grey");
        assert_eq!(class(75.0, 4.0, 70.0), "grey");
        // saturated red-orange, not light: red; the same saturation at a yellow hue: blond
        assert_eq!(class(30.0, 20.0, 40.0), "red");
        assert_eq!(class(40.0, 20.0, 70.0), "blond");
        // the same hair under twice the light (skin and hair scale together): the same class
        let bright = [skin[0] * 1.5, skin[1] * 1.5, skin[2] * 1.5];
        assert_eq!(hairline_colour_class([27.0, 4.5, 7.8], bright), "black");
        assert_eq!(hairline_colour_class([18.0, 3.0, 5.2], skin), "black");
    }

    #[test]
    fn face_shapes_follow_the_ratios() {
        assert_eq!(face_shape_class(1.5, 0.8), "long");
        assert_eq!(face_shape_class(1.35, 0.9), "square");
        assert_eq!(face_shape_class(1.2, 0.8), "round");
        assert_eq!(face_shape_class(1.35, 0.8), "oval");
    }
}
