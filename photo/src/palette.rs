//! Colours of a person sampled from their photo: skin, hair, brows, iris and lips, each the
//! median (per channel, in CIE Lab) of the pixels of a region defined by the 68 landmarks.

use image::RgbImage;

/// Colours sampled from a photo (8-bit sRGB triples). `None` where the region held too few
/// pixels (e.g. hair above the top of the photo).
#[derive(Clone, Debug, PartialEq)]
pub struct PhotoColors {
    /// Cheeks.
    pub skin: Option<[u8; 3]>,
    /// A band above the forehead.
    pub hair: Option<[u8; 3]>,
    /// Around the brow landmarks.
    pub brow: Option<[u8; 3]>,
    /// The darker part of the eye openings (without the darkest tenth, the pupil).
    pub iris: Option<[u8; 3]>,
    /// Between the outer and the inner lip lines.
    pub lips: Option<[u8; 3]>,
    /// The whites of the eyes (the brightest quarter of the eye openings): the photo's white
    /// reference, for [`PhotoColors::white_balanced`].
    pub sclera: Option<[u8; 3]>,
    /// The clothes: the middle of the chest under the neck, less skin-coloured pixels (none
    /// when the photo ends above the chest or the chest is mostly bare).
    pub cloth: Option<[u8; 3]>,
}

impl PhotoColors {
    /// The colours as if the photo's light were the drawing's, read from the eye whites:
    ///
    /// - a **colour cast** is undone, mildly: each channel is scaled (in linear light) toward
    ///   the eye whites taking the chromaticity of `white`, the luminance kept, each channel's
    ///   factor limited to 0.92–1.08 (the eye sample's tint is as often the lids' as the
    ///   light's: a full correction turned the IMM faces grey);
    /// - **dim light** is lifted: eye whites darker than well-lit ones (relative luminance
    ///   [`SCLERA_Y`], L* ≈ 79) brighten every colour, by at most [`MAX_LIFT`]. Eye whites are
    ///   not made *white*: in photos they sit in the brows' shade, and lifting them to white
    ///   washed every skin out, dark skin most (a brown face drawn peach);
    /// - an eye sample that is not eye white (chroma above [`MAX_SCLERA_CHROMA`] or L* below
    ///   [`MIN_SCLERA_L`]: narrowed or closed eyes, where the sample is lid and lash) undoes no
    ///   cast and lifts by [`MAX_LIFT`], the lift most readable eye whites give;
    /// - a colour pushed past the gamut is scaled back whole, keeping its hue.
    ///
    /// The sclera becomes `white` either way: the drawing's eye whites.
    pub fn white_balanced(&self, white: [u8; 3]) -> PhotoColors {
        let mut out = self.clone();
        out.sclera = Some(white);
        let Some(s) = self.sclera else {
            return out;
        };
        let lab = srgb_to_lab(s);
        let lin = |c: [u8; 3]| [to_linear(c[0]), to_linear(c[1]), to_linear(c[2])];
        let lum = |c: [f64; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        let gain: Vec<f64> = if lab[1].hypot(lab[2]) > MAX_SCLERA_CHROMA || lab[0] < MIN_SCLERA_L {
            vec![MAX_LIFT; 3]
        } else {
            let (sl, wl) = (lin(s), lin(white));
            let (ys, yw) = (lum(sl).max(1e-4), lum(wl).max(1e-4));
            (0..3)
                .map(|k| {
                    let cast = (wl[k] / yw) / (sl[k] / ys).max(1e-4);
                    cast.clamp(0.92, 1.08) * (SCLERA_Y / ys).clamp(1.0, MAX_LIFT)
                })
                .collect()
        };
        let fix = |c: Option<[u8; 3]>| {
            c.map(|c| {
                let v = lin(c);
                let v = [v[0] * gain[0], v[1] * gain[1], v[2] * gain[2]];
                let top = v[0].max(v[1]).max(v[2]).max(1.0);
                [
                    from_linear(v[0] / top),
                    from_linear(v[1] / top),
                    from_linear(v[2] / top),
                ]
            })
        };
        out.skin = fix(self.skin);
        out.hair = fix(self.hair);
        out.brow = fix(self.brow);
        out.iris = fix(self.iris);
        out.lips = fix(self.lips);
        out.cloth = fix(self.cloth);
        out
    }
}

/// The lightness (CIE L*) an artist paints each tone of the labellers' skin scale, 1 (very
/// fair) to 6 (dark brown): the targets the drawn skin is measured against (README,
/// "Palette").
pub const PAINTED_SKIN_L: [f64; 6] = [85.0, 78.0, 70.0, 60.0, 48.0, 35.0];

/// The share of the drawn skin's lightness that comes from the skin tone read
/// ([`skin_as_drawn`]); the rest is the white-balanced photo's. Chosen left out one set at a
/// time on the labelled skin tones (`photo/probes/train_skin.py`).
pub const SKIN_READING_SHARE: f64 = 0.85;

/// [`PAINTED_SKIN_L`] at a tone between 1 and 6 (linear between the tones, clamped).
pub fn painted_skin_lightness(tone: f64) -> f64 {
    let t = tone.clamp(1.0, 6.0) - 1.0;
    let k = (t.floor() as usize).min(4);
    let f = t - k as f64;
    PAINTED_SKIN_L[k] * (1.0 - f) + PAINTED_SKIN_L[k + 1] * f
}

/// The skin drawn for a (white-balanced) photo sample and the skin tone read
/// ([`crate::probes::skin_tone`]): the photo's lightness follows its light as much as the
/// skin (a fair face in shade, a brown face under a flash), so the lightness is mostly the
/// tone's ([`SKIN_READING_SHARE`] of [`painted_skin_lightness`]). The hue is the photo's,
/// within [`SKIN_HUE_DEGREES`], and the chroma follows the lightness halfway (by the square root of the new L* over the
/// old, within 0.7–1.4: dim light darkens a colour's a* and b* with its L*, and a fair face
/// lifted from shade with its dim chroma kept came out grey, with its chroma scaled whole
/// pink), within [`MIN_SKIN_CHROMA`]–[`MAX_SKIN_CHROMA`].
pub fn skin_as_drawn(balanced: [u8; 3], tone: f64) -> [u8; 3] {
    let lab = srgb_to_lab(balanced);
    let l = SKIN_READING_SHARE * painted_skin_lightness(tone) + (1.0 - SKIN_READING_SHARE) * lab[0];
    let c = lab[1].hypot(lab[2]);
    let k = (l / lab[0].max(1.0)).sqrt().clamp(0.7, 1.4);
    let chroma = (c * k).clamp(MIN_SKIN_CHROMA, MAX_SKIN_CHROMA);
    let hue = lab[2].atan2(lab[1]).clamp(
        SKIN_HUE_DEGREES.0.to_radians(),
        SKIN_HUE_DEGREES.1.to_radians(),
    );
    lab_to_srgb([l, chroma * hue.cos(), chroma * hue.sin()])
}

/// The range of skin hues [`skin_as_drawn`] paints (CIE Lab hue angle, degrees): the 10th
/// and 95th percentiles of the photo cheeks' hues over the 649 faces of the ten labelled
/// fresh sets (median 51°). Redder samples (IMM's camera gives 24°) were drawn pink, and
/// yellower ones sallow.
pub const SKIN_HUE_DEGREES: (f64, f64) = (36.0, 65.0);

/// The most colourful skin [`skin_as_drawn`] paints (CIE Lab chroma): a tan's, about
/// sRGB (200, 150, 120) has 27; warm light lifted from shade would otherwise turn orange.
pub const MAX_SKIN_CHROMA: f64 = 27.0;
/// The least colourful skin [`skin_as_drawn`] paints: the 10th percentile of the photo
/// cheeks' chroma over the 649 faces of the ten labelled fresh sets (greyer samples, from
/// dim or cold light, came out grey-beige).
pub const MIN_SKIN_CHROMA: f64 = 14.0;

/// The relative luminance of eye whites in a well-lit photo (L* ≈ 79): darker ones mean dim
/// light, which [`PhotoColors::white_balanced`] lifts.
pub const SCLERA_Y: f64 = 0.55;
/// The most [`PhotoColors::white_balanced`] brightens a photo's colours (linear light), and
/// what it brightens them by when the eye whites cannot be read. Chosen on the sixth fresh
/// set's skin tones (README, "Palette"): of its 44 readable eye samples, 30 ask for this much
/// or more.
pub const MAX_LIFT: f64 = 1.6;
/// Eye samples more colourful than this (CIE Lab chroma) are not eye whites.
pub const MAX_SCLERA_CHROMA: f64 = 12.0;
/// Eye samples darker than this (L*) are not eye whites.
pub const MIN_SCLERA_L: f64 = 20.0;

/// Fewest pixels a region needs for its median.
const MIN_PIXELS: usize = 12;

/// Samples the colours of the face with the iBUG-68 landmarks `pts` (pixels) in `img`.
///
/// # Panics
/// If `pts` has fewer than 68 points.
pub fn sample(img: &RgbImage, pts: &[[f64; 2]]) -> PhotoColors {
    assert!(pts.len() >= 68, "68 landmarks needed");
    let poly = |idx: &[usize]| idx.iter().map(|&i| pts[i]).collect::<Vec<_>>();
    // cheeks: from the jaw to the mouth corner and the nose base
    let mut skin = pixels_in(img, &poly(&[1, 2, 3, 4, 48, 31]), None);
    skin.extend(pixels_in(img, &poly(&[15, 14, 13, 12, 54, 35]), None));
    // lips: inside the outer lip line, outside the inner one
    let outer = poly(&(48..60).collect::<Vec<_>>());
    let inner = poly(&(60..68).collect::<Vec<_>>());
    let lips = pixels_in(img, &outer, Some(&inner));
    // iris: the darker 40 % of the eye openings, less the darkest 10 % (pupil, lashes)
    let mut eyes = pixels_in(img, &poly(&[36, 37, 38, 39, 40, 41]), None);
    eyes.extend(pixels_in(img, &poly(&[42, 43, 44, 45, 46, 47]), None));
    let mut eyes_lab: Vec<[f64; 3]> = eyes.iter().map(|p| srgb_to_lab(*p)).collect();
    eyes_lab.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let n = eyes_lab.len();
    let iris_lab: Vec<[f64; 3]> = eyes_lab[n / 10..(n * 4 / 10).max(n / 10)].to_vec();
    let sclera_lab: Vec<[f64; 3]> = eyes_lab[n * 3 / 4..].to_vec();
    // brows: pixels within a small radius of the brow landmarks
    let w = dist(pts[0], pts[16]);
    let mut brow = Vec::new();
    for p in &pts[17..27] {
        brow.extend(pixels_in_disc(img, *p, w * 0.025));
    }
    // hair: a band above the forehead (0.3 to 0.8 of the brow–chin height above the brows),
    // less the pixels that look like the skin or like the background (the photo's top rows)
    let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
    let h = pts[8][1] - brow_y;
    let (x0, x1) = (
        pts[17][0] + 0.25 * (pts[26][0] - pts[17][0]),
        pts[26][0] - 0.25 * (pts[26][0] - pts[17][0]),
    );
    let band = pixels_in(
        img,
        &[
            [x0, brow_y - 0.8 * h],
            [x1, brow_y - 0.8 * h],
            [x1, brow_y - 0.3 * h],
            [x0, brow_y - 0.3 * h],
        ],
        None,
    );
    let top_rows = ((img.height() as f64 * 0.04).ceil() as u32).max(1);
    let top: Vec<[u8; 3]> = (0..top_rows)
        .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
        .map(|(x, y)| img.get_pixel(x, y).0)
        .collect();
    let skin_lab = median_rgb(&skin).map(srgb_to_lab);
    let back_lab = median_rgb(&top).map(srgb_to_lab);
    let far = |p: &[u8; 3], r: Option<[f64; 3]>| {
        r.is_none_or(|r| {
            let q = srgb_to_lab(*p);
            ((q[0] - r[0]).powi(2) + (q[1] - r[1]).powi(2) + (q[2] - r[2]).powi(2)).sqrt() > 18.0
        })
    };
    let hair: Vec<[u8; 3]> = band
        .into_iter()
        .filter(|p| far(p, skin_lab) && far(p, back_lab))
        .collect();
    // clothes: the middle of the chest, 0.6 to 1.0 of the brow–chin height under the chin and
    // within 0.35 face widths of it (inside the shoulders, where long hair seldom falls),
    // less the skin-coloured pixels (a neckline, a bare chest)
    let chin = pts[8];
    let chest = pixels_in(
        img,
        &[
            [chin[0] - 0.35 * w, chin[1] + 0.6 * h],
            [chin[0] + 0.35 * w, chin[1] + 0.6 * h],
            [chin[0] + 0.35 * w, chin[1] + 1.0 * h],
            [chin[0] - 0.35 * w, chin[1] + 1.0 * h],
        ],
        None,
    );
    let chest_area = 0.7 * w * 0.4 * h;
    let clothed: Vec<[u8; 3]> = chest.iter().copied().filter(|p| far(p, skin_lab)).collect();
    let cloth = (chest.len() as f64 >= chest_area / 2.0 && clothed.len() * 2 >= chest.len())
        .then(|| median_rgb(&clothed))
        .flatten();
    PhotoColors {
        cloth,
        skin: median_rgb(&skin),
        hair: median_rgb(&hair),
        brow: darkest_share(&brow, 0.3),
        iris: (iris_lab.len() >= MIN_PIXELS / 2).then(|| lab_to_srgb(median_lab(&iris_lab))),
        lips: median_rgb(&lips),
        sclera: (sclera_lab.len() >= MIN_PIXELS / 2).then(|| lab_to_srgb(median_lab(&sclera_lab))),
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Pixels whose centres are inside `poly` (even-odd rule) and outside `hole`.
fn pixels_in(img: &RgbImage, poly: &[[f64; 2]], hole: Option<&[[f64; 2]]>) -> Vec<[u8; 3]> {
    let (w, h) = (img.width() as f64, img.height() as f64);
    let xmin = poly
        .iter()
        .map(|p| p[0])
        .fold(f64::MAX, f64::min)
        .max(0.0)
        .floor() as u32;
    let xmax = poly
        .iter()
        .map(|p| p[0])
        .fold(f64::MIN, f64::max)
        .min(w - 1.0)
        .ceil();
    let ymin = poly
        .iter()
        .map(|p| p[1])
        .fold(f64::MAX, f64::min)
        .max(0.0)
        .floor() as u32;
    let ymax = poly
        .iter()
        .map(|p| p[1])
        .fold(f64::MIN, f64::max)
        .min(h - 1.0)
        .ceil();
    let mut out = Vec::new();
    if xmax < 0.0 || ymax < 0.0 {
        return out;
    }
    for y in ymin..=(ymax as u32) {
        for x in xmin..=(xmax as u32) {
            let c = [x as f64, y as f64];
            if inside(poly, c) && !hole.is_some_and(|h| inside(h, c)) {
                out.push(img.get_pixel(x, y).0);
            }
        }
    }
    out
}

fn pixels_in_disc(img: &RgbImage, c: [f64; 2], r: f64) -> Vec<[u8; 3]> {
    let r = r.max(1.0);
    let mut out = Vec::new();
    let (x0, x1) = ((c[0] - r).floor().max(0.0) as i64, (c[0] + r).ceil() as i64);
    let (y0, y1) = ((c[1] - r).floor().max(0.0) as i64, (c[1] + r).ceil() as i64);
    for y in y0..=y1.min(img.height() as i64 - 1) {
        for x in x0..=x1.min(img.width() as i64 - 1) {
            if dist([x as f64, y as f64], c) <= r {
                out.push(img.get_pixel(x as u32, y as u32).0);
            }
        }
    }
    out
}

fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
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

/// The median (in Lab) of the darkest `share` of the pixels: a thin dark structure (a brow)
/// within a disc of mostly skin, whose plain median would be the skin.
fn darkest_share(px: &[[u8; 3]], share: f64) -> Option<[u8; 3]> {
    if px.len() < MIN_PIXELS {
        return None;
    }
    let mut lab: Vec<[f64; 3]> = px.iter().map(|p| srgb_to_lab(*p)).collect();
    lab.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let n = ((lab.len() as f64 * share).ceil() as usize).clamp(1, lab.len());
    Some(lab_to_srgb(median_lab(&lab[..n])))
}

fn median_rgb(px: &[[u8; 3]]) -> Option<[u8; 3]> {
    if px.len() < MIN_PIXELS {
        return None;
    }
    let lab: Vec<[f64; 3]> = px.iter().map(|p| srgb_to_lab(*p)).collect();
    Some(lab_to_srgb(median_lab(&lab)))
}

/// The per-channel median in Lab.
fn median_lab(lab: &[[f64; 3]]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let mut v: Vec<f64> = lab.iter().map(|p| p[k]).collect();
        v.sort_by(|a, b| a.total_cmp(b));
        *o = v[v.len() / 2];
    }
    out
}

fn to_linear(c: u8) -> f64 {
    let c = c as f64 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn from_linear(c: f64) -> u8 {
    let c = if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (c * 255.0).round().clamp(0.0, 255.0) as u8
}

const WHITE: [f64; 3] = [0.95047, 1.0, 1.08883];

/// sRGB (8-bit) to CIE Lab (D65).
pub fn srgb_to_lab(p: [u8; 3]) -> [f64; 3] {
    let (r, g, b) = (to_linear(p[0]), to_linear(p[1]), to_linear(p[2]));
    let x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    let y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    let z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    let f = |t: f64| {
        if t > 216.0 / 24389.0 {
            t.cbrt()
        } else {
            (24389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x / WHITE[0]), f(y / WHITE[1]), f(z / WHITE[2]));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIE Lab (D65) to sRGB (8-bit, clamped).
pub fn lab_to_srgb(lab: [f64; 3]) -> [u8; 3] {
    let fy = (lab[0] + 16.0) / 116.0;
    let fx = fy + lab[1] / 500.0;
    let fz = fy - lab[2] / 200.0;
    let inv = |f: f64| {
        let t = f * f * f;
        if t > 216.0 / 24389.0 {
            t
        } else {
            (116.0 * f - 16.0) * 27.0 / 24389.0
        }
    };
    let (x, y, z) = (inv(fx) * WHITE[0], inv(fy) * WHITE[1], inv(fz) * WHITE[2]);
    let r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
    let g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
    let b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
    [from_linear(r), from_linear(g), from_linear(b)]
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The painted lightness interpolates the table and clamps outside 1–6; the drawn skin
    /// keeps the photo's hue within the skin hues, scales its chroma with its lightness and moves that lightness
    /// the share toward the tone's, whatever
    /// the photo's light (a dim sample of a fair face comes out light, a bright sample of a
    /// dark face dark).
    #[test]
    fn drawn_skin_follows_the_tone_read_and_keeps_the_photos_hue() {
        assert_eq!(painted_skin_lightness(1.0), 85.0);
        assert_eq!(painted_skin_lightness(6.0), 35.0);
        assert_eq!(painted_skin_lightness(0.0), 85.0);
        assert_eq!(painted_skin_lightness(9.0), 35.0);
        assert!((painted_skin_lightness(2.5) - 74.0).abs() < 1e-12);
        assert!((painted_skin_lightness(5.25) - (48.0 * 0.75 + 35.0 * 0.25)).abs() < 1e-12);
        let dim = [125, 66, 50];
        let bright = [236, 196, 178];
        for (sample, tone) in [(dim, 2.0), (bright, 5.0), (dim, 4.0)] {
            let before = srgb_to_lab(sample);
            let after = srgb_to_lab(skin_as_drawn(sample, tone));
            let want = SKIN_READING_SHARE * painted_skin_lightness(tone)
                + (1.0 - SKIN_READING_SHARE) * before[0];
            assert!((after[0] - want).abs() < 0.8, "{after:?} want L* {want}");
            let hue = |c: [f64; 3]| c[2].atan2(c[1]);
            assert!(
                (hue(after) - hue(before)).abs() < 0.08,
                "{before:?} {after:?}"
            );
            assert!(hue(before) > 36f64.to_radians() && hue(before) < 65f64.to_radians());
            let chroma = |c: [f64; 3]| c[1].hypot(c[2]);
            let k = (want / before[0]).sqrt().clamp(0.7, 1.4);
            assert!(
                (chroma(after) - (k * chroma(before)).clamp(MIN_SKIN_CHROMA, MAX_SKIN_CHROMA))
                    .abs()
                    < 2.0,
                "{before:?} {after:?} k {k}"
            );
        }
        // a pink sample (IMM's camera) is drawn at the reddest skin hue, a sallow one at the
        // yellowest
        let pink = srgb_to_lab(skin_as_drawn([164, 110, 109], 1.6));
        assert!(
            (pink[2].atan2(pink[1]).to_degrees() - 36.0).abs() < 2.0,
            "{pink:?}"
        );
        let sallow = srgb_to_lab(skin_as_drawn([170, 160, 110], 3.0));
        assert!(
            (sallow[2].atan2(sallow[1]).to_degrees() - 65.0).abs() < 2.0,
            "{sallow:?}"
        );
        // a grey sample of a fair face in dim light is drawn with a skin's colour
        let grey = srgb_to_lab(skin_as_drawn([95, 80, 71], 2.4));
        assert!(
            (grey[1].hypot(grey[2]) - MIN_SKIN_CHROMA).abs() < 1.5,
            "{grey:?}"
        );
        let fair_in_shade = srgb_to_lab(skin_as_drawn(dim, 2.0))[0];
        let dark_under_flash = srgb_to_lab(skin_as_drawn(bright, 5.0))[0];
        assert!(
            fair_in_shade > dark_under_flash + 10.0,
            "{fair_in_shade} {dark_under_flash}"
        );
    }

    #[test]
    fn lab_round_trips() {
        for p in [
            [0, 0, 0],
            [255, 255, 255],
            [200, 150, 120],
            [30, 60, 200],
            [128, 128, 128],
        ] {
            let q = lab_to_srgb(srgb_to_lab(p));
            for k in 0..3 {
                assert!((p[k] as i32 - q[k] as i32).abs() <= 1, "{p:?} → {q:?}");
            }
        }
        let white = srgb_to_lab([255, 255, 255]);
        assert!((white[0] - 100.0).abs() < 1e-3 && white[1].abs() < 1e-2 && white[2].abs() < 1e-2);
    }

    fn colours(skin: [u8; 3], sclera: [u8; 3]) -> PhotoColors {
        PhotoColors {
            skin: Some(skin),
            hair: Some([40, 30, 25]),
            brow: None,
            iris: None,
            lips: Some([150, 80, 80]),
            sclera: Some(sclera),
            cloth: Some([40, 60, 120]),
        }
    }

    fn luminance(c: [u8; 3]) -> f64 {
        0.2126 * to_linear(c[0]) + 0.7152 * to_linear(c[1]) + 0.0722 * to_linear(c[2])
    }

    #[test]
    fn white_balance_undoes_a_cast_and_keeps_the_skin_tone() {
        let white = [253, 252, 250];
        // well-lit neutral eye whites (L* ≈ 79): nothing changes but the sclera
        let lit = srgb_to_lab_inv_l(79.0);
        let c = colours([120, 80, 60], lit);
        let wb = c.white_balanced(white);
        assert_eq!(wb.sclera, Some(white));
        let (a, b) = (c.skin.unwrap(), wb.skin.unwrap());
        assert!(
            (0..3).all(|k| (a[k] as i32 - b[k] as i32).abs() <= 2),
            "{a:?} → {b:?}"
        );
        // a blue cast (the eye whites bluish): the skin loses blue against red, and its
        // luminance changes by about the lift allowed at most (the cast's factors keep the eye
        // whites' luminance, a coloured skin's nearly)
        let c = colours([150, 110, 110], [155, 160, 178]);
        let (a, b) = (c.skin.unwrap(), c.white_balanced(white).skin.unwrap());
        assert!(
            (b[2] as f64 / b[0] as f64) < (a[2] as f64 / a[0] as f64),
            "{a:?} → {b:?}"
        );
        let ratio = luminance(b) / luminance(a);
        assert!(ratio > 0.8 && ratio <= MAX_LIFT * 1.05, "{ratio}");
        // dim shaded eye whites lift a dark skin by at most MAX_LIFT: it stays dark
        let c = colours([90, 60, 45], [100, 100, 100]);
        let b = c.white_balanced(white).skin.unwrap();
        let ratio = luminance(b) / luminance([90, 60, 45]);
        assert!(ratio > 1.1 && ratio <= MAX_LIFT * 1.02, "{ratio}");
        // a light skin lifted past the gamut keeps its hue (scaled back whole, no clipping
        // to white)
        let c = colours([250, 200, 170], [90, 90, 90]);
        let b = c.white_balanced(white).skin.unwrap();
        assert!(b[0] == 255 && b[2] < 215, "{b:?}");
    }

    #[test]
    fn eye_samples_that_are_not_eye_whites_lift_without_a_cast() {
        // skin-coloured (narrowed eyes: lids) and very dark (closed eyes, lashes) samples: no
        // cast undone (the hue kept), the typical lift
        for sclera in [[176, 130, 109], [24, 7, 7]] {
            let c = colours([150, 100, 75], sclera);
            let wb = c.white_balanced([253, 252, 250]);
            let (a, b) = (c.skin.unwrap(), wb.skin.unwrap());
            let ratio = luminance(b) / luminance(a);
            assert!((ratio - MAX_LIFT).abs() < 0.03, "{ratio}");
            for k in 0..3 {
                let g = to_linear(b[k]) / to_linear(a[k]);
                assert!((g - MAX_LIFT).abs() < 0.05, "{a:?} → {b:?}");
            }
            assert_eq!(wb.sclera, Some([253, 252, 250]));
        }
    }

    /// A neutral grey of lightness `l` (L*).
    fn srgb_to_lab_inv_l(l: f64) -> [u8; 3] {
        lab_to_srgb([l, 0.0, 0.0])
    }

    /// A synthetic face painted region by region: every sampled colour is the painted one.
    #[test]
    fn painted_regions_are_recovered() {
        // landmarks of a face from dlib's mean shape scaled into a 400×400 image
        let pts = crate::palette::tests::mean_face(400.0);
        let mut img = RgbImage::from_pixel(400, 400, image::Rgb([200, 220, 240])); // background
        let skin = [224, 172, 140];
        let lips = [180, 70, 80];
        let iris = [60, 110, 160];
        // skin everywhere below the hair band
        let brow_y = pts[17..27].iter().map(|p| p[1]).sum::<f64>() / 10.0;
        let h = pts[8][1] - brow_y;
        for y in 0..400u32 {
            for x in 0..400 {
                let yf = y as f64;
                if yf >= brow_y - 0.5 * h {
                    img.put_pixel(x, y, image::Rgb(skin));
                } else if yf >= brow_y - 0.95 * h && (100..300).contains(&x) {
                    img.put_pixel(x, y, image::Rgb([90, 60, 30]));
                }
            }
        }
        let paint = |img: &mut RgbImage, poly: &[[f64; 2]], c: [u8; 3]| {
            for y in 0..400 {
                for x in 0..400 {
                    if inside(poly, [x as f64, y as f64]) {
                        img.put_pixel(x, y, image::Rgb(c));
                    }
                }
            }
        };
        let poly = |r: std::ops::Range<usize>| pts[r].to_vec();
        paint(&mut img, &poly(48..60), lips);
        paint(&mut img, &poly(60..68), [20, 10, 10]);
        paint(&mut img, &poly(36..42), iris);
        paint(&mut img, &poly(42..48), iris);
        let c = sample(&img, &pts);
        let close = |a: Option<[u8; 3]>, b: [u8; 3]| {
            let a = a.expect("sampled");
            (0..3).all(|k| (a[k] as i32 - b[k] as i32).abs() <= 1)
        };
        assert!(close(c.skin, skin), "{:?}", c.skin);
        assert!(close(c.lips, lips), "{:?}", c.lips);
        assert!(close(c.iris, iris), "{:?}", c.iris);
        assert!(close(c.hair, [90, 60, 30]), "{:?}", c.hair);
        // white balance: eye whites (here the iris colour is the brightest eye pixel, so
        // the reference is the iris) become the target white
        let wb = c.white_balanced([250, 250, 250]);
        assert_eq!(wb.sclera, Some([250, 250, 250]));
        let s = c.sclera.unwrap();
        assert!(close(Some(s), iris), "{s:?}");
        // the chest here is skin (a bare chest): no clothes colour; a shirt from half the
        // brow–chin height under the chin, with a skin-coloured V-neck, gives the shirt's
        assert_eq!(c.cloth, None);
        let shirt = [40, 70, 130];
        let chin = pts[8];
        // the photo taller, to hold the chest
        let mut tall = RgbImage::from_pixel(400, 700, image::Rgb(skin));
        image::imageops::replace(&mut tall, &img, 0, 0);
        for y in (chin[1] + 0.5 * h) as u32..700 {
            for x in 0..400u32 {
                let v_neck = (x as f64 - chin[0]).abs() < 0.2 * (chin[1] + 0.8 * h - y as f64);
                if !v_neck {
                    tall.put_pixel(x, y, image::Rgb(shirt));
                }
            }
        }
        assert_eq!(sample(&tall, &pts).cloth, Some(shirt));
        // a photo ending at the chin has no chest to read
        let top =
            image::imageops::crop_imm(&tall, 0, 0, 400, (chin[1] + 0.2 * h) as u32).to_image();
        assert_eq!(sample(&top, &pts).cloth, None);
    }

    /// A plausible frontal 68-point face filling about half of a `size`-pixel square.
    pub(crate) fn mean_face(size: f64) -> Vec<[f64; 2]> {
        // dlib's initial shape, rounded (box coordinates 0..1)
        const M: [[f64; 2]; 68] = [
            [0.08, 0.23],
            [0.09, 0.36],
            [0.10, 0.48],
            [0.13, 0.60],
            [0.17, 0.72],
            [0.24, 0.82],
            [0.33, 0.90],
            [0.43, 0.96],
            [0.55, 0.98],
            [0.66, 0.96],
            [0.76, 0.90],
            [0.85, 0.82],
            [0.92, 0.72],
            [0.96, 0.60],
            [0.98, 0.48],
            [0.99, 0.36],
            [1.00, 0.23],
            [0.17, 0.13],
            [0.23, 0.08],
            [0.31, 0.07],
            [0.39, 0.08],
            [0.46, 0.11],
            [0.63, 0.11],
            [0.70, 0.08],
            [0.78, 0.07],
            [0.86, 0.08],
            [0.92, 0.13],
            [0.55, 0.22],
            [0.55, 0.30],
            [0.55, 0.38],
            [0.55, 0.46],
            [0.46, 0.51],
            [0.50, 0.53],
            [0.55, 0.54],
            [0.60, 0.53],
            [0.64, 0.51],
            [0.26, 0.23],
            [0.31, 0.20],
            [0.37, 0.20],
            [0.42, 0.24],
            [0.37, 0.25],
            [0.31, 0.25],
            [0.68, 0.24],
            [0.73, 0.20],
            [0.79, 0.20],
            [0.84, 0.23],
            [0.79, 0.25],
            [0.73, 0.25],
            [0.37, 0.67],
            [0.43, 0.64],
            [0.50, 0.62],
            [0.55, 0.63],
            [0.60, 0.62],
            [0.67, 0.64],
            [0.73, 0.67],
            [0.67, 0.73],
            [0.61, 0.76],
            [0.55, 0.77],
            [0.49, 0.76],
            [0.43, 0.73],
            [0.40, 0.67],
            [0.49, 0.66],
            [0.55, 0.66],
            [0.61, 0.66],
            [0.70, 0.67],
            [0.61, 0.70],
            [0.55, 0.71],
            [0.49, 0.70],
        ];
        M.iter()
            .map(|p| [size * (0.25 + 0.5 * p[0]), size * (0.3 + 0.5 * p[1])])
            .collect()
    }
}
