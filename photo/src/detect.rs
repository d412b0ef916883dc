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
    /// Tilted heads: besides the upright search, the image is also searched turned by
    /// −`tilt` and +`tilt` degrees (SeetaFace's frontal cascade misses heads tilted by about
    /// 15° or more); 0 searches upright faces only (3× faster).
    pub tilt: f64,
}

impl Default for DetectOptions {
    fn default() -> Self {
        DetectOptions {
            min_face: 80,
            work_pixels: 1_000_000,
            threshold: 2.0,
            correction: BoxCorrection::DLIB,
            tilt: 15.0,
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
    /// With `opts.tilt` > 0 the image is also searched turned both ways; a face found tilted
    /// that overlaps one found upright (or a better tilted one) is the same face and is
    /// dropped, so upright faces keep the upright boxes the landmark model was trained with.
    pub fn detect(&self, img: &GreyImage, opts: &DetectOptions) -> Vec<Detection> {
        // rustface scans its 40-pixel window from full resolution whatever the smallest face
        // asked for, so the image is scaled here: a face of `min_face` pixels becomes 40, and
        // large photos are capped at `work_pixels`
        let n = (img.width * img.height) as f64;
        let f = (WINDOW / opts.min_face.max(20) as f64)
            .min((opts.work_pixels as f64 / n).sqrt())
            .min(1.0);
        let small;
        let work = if f < 1.0 {
            small = resize(img, f);
            &small
        } else {
            img
        };
        if work.width < 40 || work.height < 40 {
            return Vec::new();
        }
        let mut upright = self.scan(work, f, 0.0, opts);
        upright.sort_by(|a, b| b.score.total_cmp(&a.score));
        if opts.tilt <= 0.0 {
            return upright;
        }
        let mut tilted: Vec<Detection> = [-opts.tilt, opts.tilt]
            .into_iter()
            .flat_map(|a| self.scan(&rotate(work, a), f, a, opts))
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

    /// One rustface search of `work` (the photo scaled by `f`, turned by `angle` degrees),
    /// boxes mapped back to the photo.
    fn scan(&self, work: &GreyImage, f: f64, angle: f64, opts: &DetectOptions) -> Vec<Detection> {
        let mut det = rustface::create_detector_with_model(self.model.clone());
        det.set_score_thresh(opts.threshold);
        det.set_pyramid_scale_factor(0.8);
        det.set_slide_window_step(4, 4);
        let data = rustface::ImageData::new(&work.pixels, work.width as u32, work.height as u32);
        let (cx, cy) = (work.width as f64 / 2.0, work.height as f64 / 2.0);
        det.detect(&data)
            .into_iter()
            .map(|fi| {
                let b = fi.bbox();
                let (x, y) = (b.x() as f64, b.y() as f64);
                let (w, h) = (b.width() as f64, b.height() as f64);
                // the box's centre in the unturned work image
                let [ux, uy] = turn([x + w / 2.0 - cx, y + h / 2.0 - cy], angle);
                let raw = [
                    (ux + cx - w / 2.0) / f,
                    (uy + cy - h / 2.0) / f,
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
