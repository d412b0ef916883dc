//! facetoon JSON landmark files (format described in the [module docs](super)).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::Shape;

/// A parsed facetoon JSON file: one face, or a sequence of frames.
#[derive(Clone, Debug, PartialEq)]
pub enum JsonLandmarks {
    /// `{"scheme": ..., "points": [[x, y], ...], "image_size": [w, h]?}`.
    Face {
        /// The scheme name written in the file, if any.
        scheme: Option<String>,
        /// The points.
        shape: Shape,
        /// `(width, height)` of the image, if given.
        image_size: Option<(u32, u32)>,
    },
    /// `{"scheme": ..., "frames": [[[x, y], ...], ...], "fps": 24?}`.
    Sequence {
        /// The scheme name written in the file, if any.
        scheme: Option<String>,
        /// The frames, in order.
        frames: Vec<Shape>,
        /// Frames per second, if given.
        fps: Option<f64>,
    },
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FaceJson {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    scheme: Option<String>,
    points: Vec<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    image_size: Option<[u32; 2]>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SequenceJson {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    scheme: Option<String>,
    frames: Vec<Vec<[f64; 2]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fps: Option<f64>,
}

const HINT: &str = "a facetoon JSON face is {\"scheme\": \"ibug68\", \"points\": [[x, y], ...]}; a sequence is {\"scheme\": \"ibug68\", \"frames\": [[[x, y], ...], ...], \"fps\": 24}";

/// Parses facetoon JSON text; `file` names the source in errors.
pub fn parse_json(text: &str, file: &Path) -> Result<JsonLandmarks> {
    let err =
        |e: serde_json::Error| Error::parse_hint(file, e.line(), format!("bad JSON: {e}"), HINT);
    let value: serde_json::Value = serde_json::from_str(text).map_err(err)?;
    let is_seq = value.get("frames").is_some();
    if !is_seq && value.get("points").is_none() {
        return Err(Error::parse_hint(
            file,
            None,
            "the JSON object has neither `points` nor `frames`",
            HINT,
        ));
    }
    let nonfinite = || {
        Error::parse_hint(
            file,
            None,
            format!(
                "a coordinate is not a finite number of pixels within ±{}",
                crate::limits::MAX_COORD
            ),
            "coordinates are pixels, e.g. 212.5; check the file for a typo",
        )
    };
    let bounded = |s: &Shape| {
        s.points
            .iter()
            .all(|p| crate::limits::check_coord(p.x) && crate::limits::check_coord(p.y))
    };
    if is_seq {
        let s: SequenceJson = serde_json::from_value(value).map_err(err)?;
        if s.frames.len() > crate::limits::MAX_FRAMES {
            return Err(Error::parse_hint(
                file,
                None,
                format!(
                    "the sequence has {} frames; at most {} are read",
                    s.frames.len(),
                    crate::limits::MAX_FRAMES
                ),
                "split it into shorter sequences",
            ));
        }
        let frames: Vec<Shape> = s.frames.iter().map(|f| Shape::from_xy(f)).collect();
        if !frames.iter().all(bounded) {
            return Err(nonfinite());
        }
        if let Some(fps) = s.fps {
            if !(fps.is_finite() && fps > 0.0) {
                return Err(Error::parse_hint(
                    file,
                    None,
                    format!("fps must be a positive number, found {fps}"),
                    HINT,
                ));
            }
        }
        Ok(JsonLandmarks::Sequence {
            scheme: s.scheme,
            frames,
            fps: s.fps,
        })
    } else {
        let f: FaceJson = serde_json::from_value(value).map_err(err)?;
        let shape = Shape::from_xy(&f.points);
        if !bounded(&shape) {
            return Err(nonfinite());
        }
        Ok(JsonLandmarks::Face {
            scheme: f.scheme,
            shape,
            image_size: f.image_size.map(|[w, h]| (w, h)),
        })
    }
}

/// The JSON text of one face (pretty-printed, one point per line is not guaranteed).
pub fn format_face_json(shape: &Shape, scheme: &str, image_size: Option<(u32, u32)>) -> String {
    let f = FaceJson {
        scheme: Some(scheme.to_string()),
        points: shape.to_xy(),
        image_size: image_size.map(|(w, h)| [w, h]),
    };
    serde_json::to_string(&f).expect("finite numbers serialise") + "\n"
}

/// The JSON text of a sequence.
pub fn format_sequence_json(frames: &[Shape], scheme: &str, fps: Option<f64>) -> String {
    let s = SequenceJson {
        scheme: Some(scheme.to_string()),
        frames: frames.iter().map(Shape::to_xy).collect(),
        fps,
    };
    serde_json::to_string(&s).expect("finite numbers serialise") + "\n"
}
