//! Face detection with the `rustface` crate (SeetaFace's funnel-structured cascade, whose
//! model that package ships and this crate embeds), its boxes corrected to the boxes dlib's
//! landmark model was trained with.
//!
//! SeetaFace boxes are tighter and sit higher on the face than dlib's HOG boxes; the ERT needs
//! dlib's. The correction ([`BoxCorrection::DLIB`]) was measured on the shared dlib example
//! faces, whose XML boxes are dlib's (see the test `detector_boxes_match_dlib_boxes`).

use crate::image_io::GreyImage;
use crate::FaceBox;

/// rustface's detection window, in pixels.
const WINDOW: f64 = 40.0;

static MODEL: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/seeta_fd_frontal_v1.0.bin"));

thread_local! {
    /// This thread's rustface detector (of the one embedded model), built on first use.
    static DETECTOR: std::cell::RefCell<Option<Box<dyn rustface::Detector>>> =
        const { std::cell::RefCell::new(None) };
}

/// A detected face: the box in dlib's convention and the detector's score.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Detection {
    /// The box to give the landmark model (corrected to dlib's boxes). For a face found
    /// tilted (`angle` ≠ 0) it is the box of the face made upright, placed at the face's
    /// centre in the photo.
    pub rect: FaceBox,
    /// The detector's raw box `(x, y, width, height)`, before correction (for a tilted face,
    /// the upright box's size around the face's centre in the photo).
    pub raw: [f64; 4],
    /// The detector's confidence (higher is surer).
    pub score: f64,
    /// The face's in-plane tilt in degrees (0 for upright faces): the photo turned by this
    /// angle about the box centre (positive turns the image content clockwise on screen,
    /// y pointing down) shows the face upright in `rect`.
    pub angle: f64,
}

/// Maps a detector box to a dlib box: the centre moves by `(dx, dy)` box widths and the side is
/// scaled by `scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxCorrection {
    /// Horizontal shift of the centre, in detector box widths.
    pub dx: f64,
    /// Vertical shift of the centre, in detector box widths.
    pub dy: f64,
    /// dlib side / detector side.
    pub scale: f64,
}

impl BoxCorrection {
    /// No correction.
    pub const NONE: BoxCorrection = BoxCorrection {
        dx: 0.0,
        dy: 0.0,
        scale: 1.0,
    };
    /// SeetaFace → dlib boxes, measured on the 41 dlib example faces that SeetaFace finds
    /// (mean centre shift −0.013 ± 0.079 widths across, +0.082 ± 0.066 down; side ratio
    /// 0.995 ± 0.098): dlib's box sits 8 % of a width lower, at the same size.
    pub const DLIB: BoxCorrection = BoxCorrection {
        dx: 0.0,
        dy: 0.08,
        scale: 1.0,
    };

    /// The dlib box for a detector box `(x, y, w, h)`.
    pub fn apply(&self, raw: [f64; 4]) -> FaceBox {
        let [x, y, w, h] = raw;
        let side = (w + h) / 2.0;
        let cx = x + w / 2.0 + self.dx * side;
        let cy = y + h / 2.0 + self.dy * side;
        let s = side * self.scale;
        let left = (cx - s / 2.0).round() as i64;
        let top = (cy - s / 2.0).round() as i64;
        let n = s.round().max(1.0) as i64;
        FaceBox::from_xywh(left, top, n, n)
    }
}

/// Detection settings.
#[derive(Clone, Copy, Debug)]
pub struct DetectOptions {
    /// Smallest face searched for, in pixels of the original image (dlib's HOG detector,
    /// without upsampling, finds faces from 80 pixels).
    pub min_face: u32,
    /// Images of more pixels are searched at a scale with this many (faster; boxes are mapped
    /// back to full resolution).
    pub work_pixels: u32,
    /// Score threshold of the detector (SeetaFace's default is 2).
    pub threshold: f64,
    /// How detector boxes become dlib boxes.
    pub correction: BoxCorrection,
    /// Tilted heads: the image is also searched turned by −`tilt` and +`tilt` degrees
    /// (SeetaFace's frontal cascade misses heads tilted by about 15° or more); 0 searches
    /// upright faces only. Each turned pass costs about as much as the upright one.
    pub tilt: f64,
    /// When the turned passes run: `false` (the default) only when the upright pass finds
    /// no face, so an upright portrait costs one pass and a lone tilted head is still found
    /// (in a group photo the largest *upright* face is then the one chosen); `true` always,
    /// for every face of a group photo, tilted ones beside upright ones (`facetoon detect
    /// --all`).
    pub tilt_always: bool,
}

impl Default for DetectOptions {
    fn default() -> Self {
        DetectOptions {
            min_face: 80,
            work_pixels: 1_000_000,
            threshold: 2.0,
            correction: BoxCorrection::DLIB,
            tilt: 15.0,
            tilt_always: false,
        }
    }
}

/// The face detector (cheap to clone the model into; create once, use many times).
pub struct FaceDetector {
    model: rustface::Model,
}

impl Default for FaceDetector {
    fn default() -> Self {
        Self::new()
    }
}

impl FaceDetector {
    /// The detector with its embedded model.
    pub fn new() -> Self {
        let model = rustface::read_model(std::io::Cursor::new(MODEL))
            .expect("the embedded SeetaFace model is valid");
        FaceDetector { model }
    }

    /// Every face found, best score first.
    ///
    /// With `opts.tilt` > 0 the image is also searched turned both ways (for which faces: see
    /// [`DetectOptions::tilt_always`]); a face found tilted
    /// that overlaps one found upright (or a better tilted one) is the same face and is
    /// dropped, so upright faces keep the upright boxes the landmark model was trained with.
    pub fn detect(&self, img: &GreyImage, opts: &DetectOptions) -> Vec<Detection> {
        let Some((work, f)) = scaled(img, opts.min_face, opts.work_pixels) else {
            return Vec::new();
        };
        let centre = [work.width as f64 / 2.0, work.height as f64 / 2.0];
        let mut upright = self.scan(&work, f, 0.0, centre, opts);
        upright.sort_by(|a, b| b.score.total_cmp(&a.score));
        if opts.tilt <= 0.0 {
            return upright;
        }
        // the turned passes: for every face (`tilt_always`), or for a tilted head when no
        // upright face is found (one-face commands take the largest upright face)
        if !opts.tilt_always && !upright.is_empty() {
            return upright;
        }
        // the middle of each upright face is blanked: a tilted find there would overlap it
        // and be dropped, and the face's many near-misses would cost the turned passes
        // (rustface's later stages run per candidate window) a third of a scan
        let mut twork = work;
        for d in &upright {
            blank(twork.to_mut(), d.raw, f, BLANKED);
        }
        let centre = [twork.width as f64 / 2.0, twork.height as f64 / 2.0];
        let mut tilted: Vec<Detection> = [-opts.tilt, opts.tilt]
            .into_iter()
            .flat_map(|a| self.scan(&rotate(&twork, a), f, a, centre, opts))
            .collect();
        tilted.sort_by(|a, b| b.score.total_cmp(&a.score));
        let mut out = upright;
        for t in tilted {
            if out.iter().all(|d| overlap(&d.rect, &t.rect) < 0.3) {
                out.push(t);
            }
        }
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        out
    }

    /// One rustface search of `turned`, a view of the photo scaled by `f` and turned by
    /// `angle` degrees about `origin` (in the scaled photo's pixels), which it shows at its
    /// centre; boxes mapped back to the photo.
    fn scan(
        &self,
        turned: &GreyImage,
        f: f64,
        angle: f64,
        origin: [f64; 2],
        opts: &DetectOptions,
    ) -> Vec<Detection> {
        let data =
            rustface::ImageData::new(&turned.pixels, turned.width as u32, turned.height as u32);
        let (cx, cy) = (turned.width as f64 / 2.0, turned.height as f64 / 2.0);
        // a rustface detector costs a few milliseconds to build (a copy of the model and its
        // buffers), as much as a scan of a small image: one per thread, kept (its scans keep
        // no state from one image to the next; the settings are set on every call)
        let found = DETECTOR.with(|cell| {
            let mut cell = cell.borrow_mut();
            let det = cell
                .get_or_insert_with(|| rustface::create_detector_with_model(self.model.clone()));
            det.set_score_thresh(opts.threshold);
            det.set_pyramid_scale_factor(0.8);
            det.set_slide_window_step(4, 4);
            det.detect(&data)
        });
        found
            .into_iter()
            .map(|fi| {
                let b = fi.bbox();
                let (x, y) = (b.x() as f64, b.y() as f64);
                let (w, h) = (b.width() as f64, b.height() as f64);
                // the box's centre in the unturned scaled photo
                let [ux, uy] = turn([x + w / 2.0 - cx, y + h / 2.0 - cy], angle);
                let raw = [
                    (ux + origin[0] - w / 2.0) / f,
                    (uy + origin[1] - h / 2.0) / f,
                    w / f,
                    h / f,
                ];
                // the correction acts in the face's upright frame: its centre shift turns
                let side = (w + h) / 2.0 / f;
                let [sx, sy] = turn(
                    [opts.correction.dx * side, opts.correction.dy * side],
                    angle,
                );
                let shifted = [
                    raw[0] + sx - opts.correction.dx * side,
                    raw[1] + sy - opts.correction.dy * side,
                    raw[2],
                    raw[3],
                ];
                Detection {
                    rect: opts.correction.apply(shifted),
                    raw,
                    score: fi.score(),
                    angle,
                }
            })
            .collect()
    }
}

/// `v` turned by `deg` degrees the way [`rotate`] maps output to source pixels:
/// `(x, y) → (x cos − y sin, x sin + y cos)`.
pub fn turn(v: [f64; 2], deg: f64) -> [f64; 2] {
    let (s, c) = deg.to_radians().sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The image turned by `deg` degrees about its centre, same size (bilinear; outside reads 0):
/// output pixel `p` shows the source at `centre + turn(p − centre, deg)`.
pub fn rotate(img: &GreyImage, deg: f64) -> GreyImage {
    let c = [img.width as f64 / 2.0, img.height as f64 / 2.0];
    rotated_crop(img, c, deg, img.width, img.height)
}

/// A `width × height` view of `img` turned by `deg` degrees: output pixel `p` shows the source
/// at `centre + turn(p − (width/2, height/2), deg)` (bilinear; outside the image reads 0).
pub fn rotated_crop(
    img: &GreyImage,
    centre: [f64; 2],
    deg: f64,
    width: usize,
    height: usize,
) -> GreyImage {
    let (s, c) = deg.to_radians().sin_cos();
    let (ox, oy) = (width as f64 / 2.0, height as f64 / 2.0);
    let mut pixels = vec![0u8; width * height];
    let (iw, ih) = (img.width as i64, img.height as i64);
    let at = |x: i64, y: i64| -> u32 {
        if x < 0 || y < 0 || x >= iw || y >= ih {
            0
        } else {
            img.pixels[(y * iw + x) as usize] as u32
        }
    };
    for y in 0..height {
        let dy = y as f64 - oy;
        for x in 0..width {
            let dx = x as f64 - ox;
            let sx = c * dx - s * dy + centre[0];
            let sy = s * dx + c * dy + centre[1];
            let (x0, y0) = (sx.floor(), sy.floor());
            // 8-bit fixed-point weights
            let fx = ((sx - x0) * 256.0) as u32;
            let fy = ((sy - y0) * 256.0) as u32;
            let (x0, y0) = (x0 as i64, y0 as i64);
            let top = at(x0, y0) * (256 - fx) + at(x0 + 1, y0) * fx;
            let bottom = at(x0, y0 + 1) * (256 - fx) + at(x0 + 1, y0 + 1) * fx;
            pixels[y * width + x] = ((top * (256 - fy) + bottom * fy + (1 << 15)) >> 16) as u8;
        }
    }
    GreyImage {
        width,
        height,
        pixels,
    }
}

/// The image scaled so that a face of `min_face` pixels fills rustface's 40-pixel window
/// (rustface scans that window from full resolution whatever the smallest face asked for),
/// and to at most `work_pixels`; never enlarged. `None` when it is smaller than the window.
fn scaled(
    img: &GreyImage,
    min_face: u32,
    work_pixels: u32,
) -> Option<(std::borrow::Cow<'_, GreyImage>, f64)> {
    let n = (img.width * img.height) as f64;
    let f = (WINDOW / min_face.max(20) as f64)
        .min((work_pixels as f64 / n).sqrt())
        .min(1.0);
    let work = if f < 1.0 {
        std::borrow::Cow::Owned(resize(img, f))
    } else {
        std::borrow::Cow::Borrowed(img)
    };
    (work.width >= 40 && work.height >= 40).then_some((work, f))
}

/// The share of an upright face's box (its middle, per side) that the turned passes blank.
const BLANKED: f64 = 0.5;

/// Fills the middle `share` (per side) of the photo box `raw` (`x, y, w, h`), in an image scaled
/// by `f`, with flat grey.
fn blank(img: &mut GreyImage, raw: [f64; 4], f: f64, share: f64) {
    let [x, y, w, h] = raw.map(|v| v * f);
    let (mx, my) = (w * (1.0 - share) / 2.0, h * (1.0 - share) / 2.0);
    let clampx = |v: f64| (v.round().max(0.0) as usize).min(img.width);
    let clampy = |v: f64| (v.round().max(0.0) as usize).min(img.height);
    let (x0, x1) = (clampx(x + mx), clampx(x + w - mx));
    let (y0, y1) = (clampy(y + my), clampy(y + h - my));
    for row in y0..y1 {
        img.pixels[row * img.width + x0..row * img.width + x1].fill(128);
    }
}

/// Intersection over the smaller box's area.
fn overlap(a: &FaceBox, b: &FaceBox) -> f64 {
    let w = (a.right.min(b.right) - a.left.max(b.left) + 1).max(0);
    let h = (a.bottom.min(b.bottom) - a.top.max(b.top) + 1).max(0);
    (w * h) as f64 / a.area().min(b.area()).max(1) as f64
}

/// Area-averaging downscale by `f` < 1 (box filter over the source pixels each output covers).
fn resize(img: &GreyImage, f: f64) -> GreyImage {
    let w = ((img.width as f64 * f).round() as usize).max(1);
    let h = ((img.height as f64 * f).round() as usize).max(1);
    let sx = img.width as f64 / w as f64;
    let sy = img.height as f64 / h as f64;
    let mut pixels = vec![0u8; w * h];
    for y in 0..h {
        let y0 = (y as f64 * sy) as usize;
        let y1 = (((y + 1) as f64 * sy) as usize).clamp(y0 + 1, img.height);
        for x in 0..w {
            let x0 = (x as f64 * sx) as usize;
            let x1 = (((x + 1) as f64 * sx) as usize).clamp(x0 + 1, img.width);
            let mut s = 0u32;
            for yy in y0..y1 {
                let row = &img.pixels[yy * img.width..];
                for v in &row[x0..x1] {
                    s += *v as u32;
                }
            }
            pixels[y * w + x] = (s / ((y1 - y0) * (x1 - x0)) as u32) as u8;
        }
    }
    GreyImage {
        width: w,
        height: h,
        pixels,
    }
}
