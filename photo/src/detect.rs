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
    /// The box to give the landmark model (corrected to dlib's boxes).
    pub rect: FaceBox,
    /// The detector's raw box `(x, y, width, height)`, before correction.
    pub raw: [f64; 4],
    /// The detector's confidence (higher is surer).
    pub score: f64,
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
}

impl Default for DetectOptions {
    fn default() -> Self {
        DetectOptions {
            min_face: 80,
            work_pixels: 1_000_000,
            threshold: 2.0,
            correction: BoxCorrection::DLIB,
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
        let mut det = rustface::create_detector_with_model(self.model.clone());
        det.set_score_thresh(opts.threshold);
        det.set_pyramid_scale_factor(0.8);
        det.set_slide_window_step(4, 4);
        let data = rustface::ImageData::new(&work.pixels, work.width as u32, work.height as u32);
        let mut out: Vec<Detection> = det
            .detect(&data)
            .into_iter()
            .map(|fi| {
                let b = fi.bbox();
                let raw = [
                    b.x() as f64 / f,
                    b.y() as f64 / f,
                    b.width() as f64 / f,
                    b.height() as f64 / f,
                ];
                Detection {
                    rect: opts.correction.apply(raw),
                    raw,
                    score: fi.score(),
                }
            })
            .collect();
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        out
    }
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
