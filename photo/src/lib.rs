//! Faces from photographs, in pure Rust: dlib's 68-landmark model (an ensemble of regression
//! trees) read from its `.dat` file and run with dlib's arithmetic, a face detector, the
//! discovery of the model on the machine, colours sampled from the photo and One-Euro
//! smoothing of landmarks over video frames.
//!
//! This crate does not depend on `facetoon-core`: it returns plain `[f64; 2]` points, boxes and
//! RGB triples, and the command line turns them into facetoon's types.
#![warn(missing_docs)]

pub mod asm;
pub mod describe;
pub mod detect;
pub mod dlib_format;
pub mod draw;
pub mod ert;
pub mod hair_model;
pub mod image_io;
pub mod jpeg;
pub mod model;
pub mod palette;
pub mod probes;
pub mod segment;
pub mod sex;
pub mod smooth;
pub mod tfjs;

use std::path::PathBuf;

pub use ert::ShapePredictor;
pub use image;
pub use image_io::GreyImage;

/// What can go wrong with a photo or a model.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read.
    #[error("{path}: {err}", path = .0.display(), err = .1)]
    Io(PathBuf, std::io::Error),
    /// The landmark model is malformed or of an unexpected kind.
    #[error("landmark model: {0}")]
    Model(String),
    /// The landmark model was not found anywhere.
    #[error("{0}")]
    ModelMissing(String),
    /// The image could not be used.
    #[error("{0}")]
    Image(String),
    /// No face was found in the image.
    #[error("{0}")]
    NoFace(String),
}

impl Error {
    /// Prefixes an image error with the file it came from.
    pub fn in_file(self, path: &std::path::Path) -> Self {
        match self {
            Error::Image(m) => Error::Image(format!("{}: {m}", path.display())),
            Error::NoFace(m) => Error::NoFace(format!("{}: {m}", path.display())),
            e => e,
        }
    }
}

/// A face box in dlib's convention: inclusive pixel bounds (`right = left + width − 1`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceBox {
    /// Leftmost column.
    pub left: i64,
    /// Top row.
    pub top: i64,
    /// Rightmost column (inclusive).
    pub right: i64,
    /// Bottom row (inclusive).
    pub bottom: i64,
}

impl FaceBox {
    /// A box from its top-left corner and size, as dlib's XML files give it.
    pub fn from_xywh(left: i64, top: i64, width: i64, height: i64) -> Self {
        FaceBox {
            left,
            top,
            right: left + width - 1,
            bottom: top + height - 1,
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> i64 {
        self.right - self.left + 1
    }

    /// Height in pixels.
    pub fn height(&self) -> i64 {
        self.bottom - self.top + 1
    }

    /// Area in pixels.
    pub fn area(&self) -> i64 {
        self.width() * self.height()
    }
}

/// One face in a photo: its box, the detector's score and the 68 landmarks in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    /// The box given to the landmark model (dlib's convention).
    pub rect: FaceBox,
    /// The detector's confidence (0 for a box that was given, not detected).
    pub score: f64,
    /// The landmarks, in pixel coordinates of the (upright) photo.
    pub points: Vec<[f64; 2]>,
}

/// Where a photo's colours come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PaletteChoice {
    /// Sampled from the photo (skin, hair, brows, iris, lips).
    #[default]
    Photo,
    /// The artist's colours of the template.
    Template,
}

impl std::str::FromStr for PaletteChoice {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        match s {
            "photo" => Ok(PaletteChoice::Photo),
            "template" => Ok(PaletteChoice::Template),
            other => Err(Error::Image(format!(
                "unknown palette `{other}`: use photo or template"
            ))),
        }
    }
}

/// The settings of a photo run, given explicitly to each call (nothing is kept
/// process-wide): where the landmark model is, how faces are detected, where the colours
/// come from and whether tracked landmarks are smoothed.
#[derive(Clone, Debug, Default)]
pub struct PhotoOptions {
    /// The landmark model file (else found by [`model::find`]).
    pub landmark_model: Option<PathBuf>,
    /// Face detection settings.
    pub detect: detect::DetectOptions,
    /// Where a photo face's colours come from.
    pub palette: PaletteChoice,
    /// Smooth landmarks tracked over video frames (One-Euro filter).
    pub smooth: bool,
}

/// Face detector and landmark model together.
pub struct Landmarker {
    /// The landmark model.
    pub predictor: ShapePredictor,
    /// The face detector.
    pub detector: detect::FaceDetector,
    /// Detection settings.
    pub options: detect::DetectOptions,
}

impl Landmarker {
    /// Loads the landmark model found by [`model::find`].
    pub fn load(model_file: Option<&std::path::Path>) -> Result<Self, Error> {
        let path = model::find(model_file)?;
        Ok(Landmarker {
            predictor: ShapePredictor::load(&path)?,
            detector: detect::FaceDetector::new(),
            options: detect::DetectOptions::default(),
        })
    }

    /// The landmark model of `opts` (see [`Landmarker::load`]), detecting with `opts.detect`.
    pub fn with_options(opts: &PhotoOptions) -> Result<Self, Error> {
        let mut lm = Self::load(opts.landmark_model.as_deref())?;
        lm.options = opts.detect;
        Ok(lm)
    }

    /// Every face in the image, largest first (detected with `self.options`).
    pub fn faces(&self, grey: &GreyImage) -> Vec<Face> {
        self.faces_with(grey, &self.options)
    }

    /// Every face in the image, largest first, detected with `opts`.
    pub fn faces_with(&self, grey: &GreyImage, opts: &detect::DetectOptions) -> Vec<Face> {
        let mut faces: Vec<Face> = self
            .detector
            .detect(grey, opts)
            .into_iter()
            .map(|d| Face {
                rect: d.rect,
                score: d.score,
                points: self.landmarks(grey, &d),
            })
            .collect();
        faces.sort_by_key(|f| std::cmp::Reverse(f.rect.area()));
        faces
    }

    /// The 68 landmarks of a detection. A tilted face is turned upright first (a crop around
    /// it, turned by the detection's angle), its landmarks found there and turned back.
    pub fn landmarks(&self, grey: &GreyImage, d: &detect::Detection) -> Vec<[f64; 2]> {
        if d.angle == 0.0 {
            return self.predictor.predict(grey, &d.rect);
        }
        let r = d.rect;
        let centre = [
            (r.left + r.right) as f64 / 2.0,
            (r.top + r.bottom) as f64 / 2.0,
        ];
        // room for the feature pixels, which reach beyond the box
        let side = (3 * r.width().max(r.height())).max(8) as usize;
        let crop = detect::rotated_crop(grey, centre, d.angle, side, side);
        let o = side as f64 / 2.0;
        let local = FaceBox::from_xywh(
            (o - r.width() as f64 / 2.0).round() as i64,
            (o - r.height() as f64 / 2.0).round() as i64,
            r.width(),
            r.height(),
        );
        // crop pixel p shows the photo at centre + turn(p − (o, o))
        self.predictor
            .predict(&crop, &local)
            .into_iter()
            .map(|p| {
                let [x, y] = detect::turn([p[0] - o, p[1] - o], d.angle);
                [centre[0] + x, centre[1] + y]
            })
            .collect()
    }

    /// The largest face in the image, or a clear error when there is none (detected with
    /// `self.options`).
    pub fn largest_face(&self, grey: &GreyImage) -> Result<Face, Error> {
        self.largest_face_with(grey, &self.options)
    }

    /// The largest face in the image detected with `opts`, or a clear error when there is
    /// none.
    pub fn largest_face_with(
        &self,
        grey: &GreyImage,
        opts: &detect::DetectOptions,
    ) -> Result<Face, Error> {
        self.faces_with(grey, opts).into_iter().next().ok_or_else(|| {
            Error::NoFace(format!(
                "no face found in the {}×{} image; use a photo with a frontal face at least {} pixels wide",
                grey.width, grey.height, opts.min_face
            ))
        })
    }

    /// The landmarks of the face in a given box (for tracking: the previous frame's box).
    pub fn face_in(&self, grey: &GreyImage, rect: FaceBox) -> Face {
        Face {
            rect,
            score: 0.0,
            points: self.predictor.predict(grey, &rect),
        }
    }
}
