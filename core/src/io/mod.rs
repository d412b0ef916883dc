//! Landmark files: reading and writing faces and sequences.
//!
//! # Formats (chosen by file extension)
//! | extension | format | coordinates |
//! |---|---|---|
//! | `.pts` | ISBE/iBUG "version 1" ([`pts`]) | pixels, read and written **as is** (300-W files count from 1; no shift is applied) |
//! | `.asf` | IMM / AAM-API shape file ([`asf`]) | relative to the image size, which comes from [`ReadOptions::image_size`], else the image beside the file |
//! | `.xml` | dlib imglab dataset ([`dlib`]) | integer pixels; `file.xml#k` picks face `k` (0-based, in file order; default 0) |
//! | `.json` | facetoon JSON ([`json`]) | pixels |
//!
//! # facetoon JSON
//! One face:
//! ```json
//! {"scheme": "ibug68", "points": [[x, y], ...], "image_size": [w, h]}
//! ```
//! A sequence (what `facetoon transfer` writes):
//! ```json
//! {"scheme": "ibug68", "frames": [[[x, y], ...], ...], "fps": 24}
//! ```
//! Points are pixels, x right, y down, in the scheme's point order. `image_size` and `fps`
//! are optional; `scheme` is optional on reading (when present it must name the scheme the
//! caller reads with) and always written. Unknown keys are errors (they are usually typos).
//! `file.json#k` picks frame `k` of a sequence file.
//!
//! # Errors
//! Every malformed input gives [`Error::Parse`] with the file, the 1-based line when known,
//! what is wrong and how to fix it: empty or truncated files, non-numeric or non-finite
//! numbers, missing braces, relative coordinates outside `[0, 1]` (see [`asf::ASF_SLACK`]),
//! bad XML, and a point count that does not match the scheme. Parsers never panic.
//!
//! # Sequences
//! See [`read_sequence`]: a directory of frame files (natural name order), a `.txt`/`.lst`
//! list, a JSON sequence, or a dlib XML whose faces are the frames.
//!
//! All writes go through [`write_atomic`].

pub mod asf;
pub mod dlib;
pub mod json;
pub mod pts;
mod sequence;

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::limits::{self, FileKind};
use crate::ron_text;
use crate::scheme::Scheme;

pub use dlib::DlibFace;
pub use sequence::{natural_cmp, read_sequence, read_sequence_files, Sequence};

/// How to read landmark files.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadOptions {
    /// The scheme the landmarks are in; every face read is checked against its point count.
    pub scheme: Scheme,
    /// `(width, height)` in pixels for `.asf` files (relative coordinates). When `None`, the
    /// size is read from the image beside the file (the name on its last line, else the same
    /// stem with an image extension). When given, it wins over the image.
    pub image_size: Option<(u32, u32)>,
}

impl ReadOptions {
    /// Options for `scheme`, with no image size.
    pub fn new(scheme: Scheme) -> Self {
        ReadOptions {
            scheme,
            image_size: None,
        }
    }
}

/// Extra information some formats need when writing.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WriteOptions {
    /// `(width, height)`: required for `.asf` (relative coordinates), recorded in `.json` and
    /// `.xml` when given.
    pub image_size: Option<(u32, u32)>,
    /// The host image named in `.asf` and `.xml` files; default: the output's stem + `.jpg`.
    pub image: Option<PathBuf>,
}

/// The landmark file formats, by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `.pts`
    Pts,
    /// `.asf`
    Asf,
    /// `.xml` (dlib)
    DlibXml,
    /// `.json` (facetoon)
    Json,
}

impl Format {
    /// The format of `path` by its (case-insensitive) extension.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        match ext.as_str() {
            "pts" => Ok(Format::Pts),
            "asf" => Ok(Format::Asf),
            "xml" => Ok(Format::DlibXml),
            "json" => Ok(Format::Json),
            _ => Err(Error::invalid(
                format!("{}: unknown landmark file type `.{ext}`", path.display()),
                "landmark files are .pts (iBUG), .asf (IMM), .xml (dlib) or .json (facetoon)",
            )),
        }
    }
}

/// Writes `bytes` to `path` atomically: into a temporary file in the target's directory, which
/// is flushed and then renamed over `path`. Readers see the old file or the new one, never a
/// part. The new file gets the old file's permissions, or `0644` for a new file. A symlink at
/// `path` is followed (its target is replaced); a device, FIFO, socket or folder at `path` is
/// refused, never replaced (see [`crate::output::resolve_output`]). Errors name `path`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dest = crate::output::resolve_output(path, false)?;
    let mut staged = crate::output::Staged::new();
    staged.bytes(&dest, bytes)?;
    staged.commit()
}

/// Parses a coordinate token: a finite decimal number. `file`/`line` locate errors.
pub(crate) fn parse_coord(tok: &str, file: &Path, line: usize) -> Result<f64> {
    let v: f64 = tok.parse().map_err(|_| {
        Error::parse_hint(
            file,
            line,
            format!("`{}` is not a number", pts::short(tok)),
            "coordinates are decimal numbers such as 12.5",
        )
    })?;
    if !v.is_finite() {
        return Err(Error::parse_hint(
            file,
            line,
            format!("coordinate `{}` is not finite", pts::short(tok)),
            "coordinates must be finite numbers",
        ));
    }
    if !limits::check_coord(v) {
        return Err(Error::parse_hint(
            file,
            line,
            format!("coordinate `{}` is far outside any image", pts::short(tok)),
            format!(
                "coordinates are pixels, at most {} in size; check the file for a typo",
                limits::MAX_COORD
            ),
        ));
    }
    Ok(v)
}

/// Parses `WxH` (e.g. `640x480`) as `(width, height)`, both positive.
pub fn parse_image_size(s: &str) -> Result<(u32, u32)> {
    let bad = || {
        Error::invalid(
            format!("`{s}` is not an image size"),
            "write WIDTHxHEIGHT, e.g. 640x480",
        )
    };
    let (w, h) = s.trim().split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}

/// Splits a `file#k` selector: `(file, Some(k))` when `path` does not exist as written, ends in
/// `#` followed by digits, and the part before exists or has a known extension.
pub fn split_selector(path: &Path) -> (PathBuf, Option<usize>) {
    let s = path.to_string_lossy();
    if !path.exists() {
        if let Some((file, k)) = s.rsplit_once('#') {
            if let Ok(k) = k.parse::<usize>() {
                return (PathBuf::from(file), Some(k));
            }
        }
    }
    (path.to_path_buf(), None)
}

/// Reads the landmark file at `path` as text (UTF-8 with or without a byte-order mark, or
/// ISO-8859-1 when not UTF-8; UTF-16 is named), within [`crate::limits`].
fn read_text(path: &Path) -> Result<String> {
    read_text_as(path, FileKind::Landmarks)
}

/// [`read_text`] for a file of `kind`.
pub(crate) fn read_text_as(path: &Path, kind: FileKind) -> Result<String> {
    let bytes = limits::read(path, kind)?;
    if ron_text::is_utf16(&bytes) {
        return Err(ron_text::utf16_error(path));
    }
    Ok(dlib::decode_text(&ron_text::strip_bom(bytes)))
}

/// Reads one face. The format comes from the extension (see the [module docs](self)); `path`
/// may end in `#k` to pick face `k` of a dlib XML or frame `k` of a JSON sequence. The face
/// is checked against `opts.scheme`: point count (the error suggests a builtin scheme of the
/// right size) and finite coordinates.
pub fn read_face(path: &Path, opts: &ReadOptions) -> Result<Shape> {
    let (file, pick) = split_selector(path);
    let format = Format::from_path(&file)?;
    let text = read_text(&file)?;
    let shape = match format {
        Format::Pts => {
            no_selector(pick, path)?;
            pts::parse_pts(&text, &file)?
        }
        Format::Asf => {
            no_selector(pick, path)?;
            let asf = asf::parse_asf(&text, &file)?;
            let size = asf_image_size(&file, asf.host_image.as_deref(), opts.image_size)?;
            asf.to_pixels(size)
        }
        Format::DlibXml => {
            let faces = dlib::parse_dlib_xml(&text, &file)?;
            pick_one(
                faces.into_iter().map(|f| f.shape).collect(),
                pick,
                &file,
                "face",
            )?
        }
        Format::Json => match json::parse_json(&text, &file)? {
            json::JsonLandmarks::Face { scheme, shape, .. } => {
                no_selector(pick, path)?;
                check_scheme_name(scheme.as_deref(), &opts.scheme, &file)?;
                shape
            }
            json::JsonLandmarks::Sequence { scheme, frames, .. } => {
                check_scheme_name(scheme.as_deref(), &opts.scheme, &file)?;
                pick_one(frames, pick, &file, "frame")?
            }
        },
    };
    check_count(&shape, &opts.scheme, path)?;
    Ok(shape)
}

/// Every face of a dlib XML file (image, box, shape), unchecked against any scheme.
pub fn read_dlib_xml(path: &Path) -> Result<Vec<DlibFace>> {
    dlib::parse_dlib_xml(&read_text(path)?, path)
}

/// Writes faces as a dlib XML dataset (atomically).
pub fn write_dlib_xml(path: &Path, faces: &[DlibFace]) -> Result<()> {
    write_atomic(path, dlib::format_dlib_xml(faces).as_bytes())
}

/// Writes one face, format by extension, with default [`WriteOptions`] (so `.asf` fails:
/// it needs an image size; use [`write_face_with`]).
pub fn write_face(path: &Path, shape: &Shape, scheme: &Scheme) -> Result<()> {
    write_face_with(path, shape, scheme, &WriteOptions::default())
}

/// Writes one face, format by extension, atomically. `shape` must fit `scheme`.
pub fn write_face_with(
    path: &Path,
    shape: &Shape,
    scheme: &Scheme,
    opts: &WriteOptions,
) -> Result<()> {
    scheme.check_shape(shape, &path.display().to_string())?;
    let host = || {
        opts.image.clone().unwrap_or_else(|| {
            PathBuf::from(format!(
                "{}.jpg",
                path.file_stem().unwrap_or_default().to_string_lossy()
            ))
        })
    };
    let text = match Format::from_path(path)? {
        Format::Pts => pts::format_pts(shape),
        Format::Json => json::format_face_json(shape, &scheme.name, opts.image_size),
        Format::Asf => {
            let size = opts.image_size.ok_or_else(|| {
                Error::invalid(
                    format!("{}: an .asf file stores coordinates relative to the image, so it needs the image size", path.display()),
                    "give the `image_size` setting (WxH), or write .pts or .json instead",
                )
            })?;
            asf::format_asf(shape, scheme, size, &host().to_string_lossy())
        }
        Format::DlibXml => {
            let rect = shape.bounds().unwrap_or_default();
            let face = DlibFace {
                image: host(),
                image_size: opts.image_size,
                rect,
                shape: shape.clone(),
            };
            dlib::format_dlib_xml(&[face])
        }
    };
    write_atomic(path, text.as_bytes())
}

/// Writes a sequence as facetoon JSON (atomically).
pub fn write_sequence_json(
    path: &Path,
    frames: &[Shape],
    scheme: &Scheme,
    fps: Option<f64>,
) -> Result<()> {
    for (k, f) in frames.iter().enumerate() {
        scheme.check_shape(f, &format!("frame {k}"))?;
    }
    write_atomic(
        path,
        json::format_sequence_json(frames, &scheme.name, fps).as_bytes(),
    )
}

fn no_selector(pick: Option<usize>, path: &Path) -> Result<()> {
    match pick {
        None => Ok(()),
        Some(_) => Err(Error::invalid(
            format!(
                "{}: `#k` selects a face only in .xml and .json sequence files",
                path.display()
            ),
            "remove the `#k` suffix",
        )),
    }
}

fn pick_one(mut items: Vec<Shape>, pick: Option<usize>, file: &Path, what: &str) -> Result<Shape> {
    let k = pick.unwrap_or(0);
    if k >= items.len() {
        let hint = if items.is_empty() {
            format!("the file holds no {what}")
        } else {
            format!(
                "the file holds {} {what}s: use #0 to #{}",
                items.len(),
                items.len() - 1
            )
        };
        return Err(Error::parse_hint(
            file,
            None,
            format!("there is no {what} #{k}"),
            hint,
        ));
    }
    Ok(items.swap_remove(k))
}

fn check_scheme_name(found: Option<&str>, scheme: &Scheme, file: &Path) -> Result<()> {
    match found {
        Some(name) if name != scheme.name => Err(Error::parse_hint(
            file,
            None,
            format!(
                "the file is in scheme `{name}`, but scheme `{}` was asked for",
                scheme.name
            ),
            format!("set the `scheme` setting to {name}"),
        )),
        _ => Ok(()),
    }
}

/// Checks the point count of a face read from `file` against `scheme`.
pub(crate) fn check_count(shape: &Shape, scheme: &Scheme, file: &Path) -> Result<()> {
    if shape.len() == scheme.size {
        return Ok(());
    }
    let suggestion = Scheme::BUILTIN
        .iter()
        .filter_map(|n| Scheme::builtin(n).ok())
        .find(|s| s.size == shape.len())
        .map(|s| format!("set the `scheme` setting to {}", s.name))
        .unwrap_or_else(|| "set the `scheme` setting to the scheme the landmarks were annotated in (a builtin name or a .ron file)".into());
    let hint = if shape.is_empty() {
        "the file has no landmarks (a dlib box without parts?)".to_string()
    } else {
        suggestion
    };
    Err(Error::parse_hint(
        file,
        None,
        format!(
            "the file has {} points, but scheme `{}` has {}",
            shape.len(),
            scheme.name,
            scheme.size
        ),
        hint,
    ))
}

/// Image extensions tried beside an `.asf` file.
const IMAGE_EXTS: &[&str] = &[
    "jpg", "jpeg", "png", "bmp", "ppm", "pgm", "tif", "tiff", "webp", "JPG", "PNG",
];

/// The pixel size for an `.asf` file: `given`, else the host image (relative to the file's
/// folder), else the file's stem with an image extension; an error when none is found.
fn asf_image_size(
    file: &Path,
    host: Option<&str>,
    given: Option<(u32, u32)>,
) -> Result<(u32, u32)> {
    if let Some(s) = given {
        return Ok(s);
    }
    let dir = file.parent().unwrap_or(Path::new(""));
    let mut candidates: Vec<PathBuf> = host.map(|h| dir.join(h)).into_iter().collect();
    candidates.extend(IMAGE_EXTS.iter().map(|e| file.with_extension(e)));
    if let Some(c) = candidates.iter().find(|c| c.is_file()) {
        return image_size(c);
    }
    Err(Error::parse_hint(
        file,
        None,
        "an .asf file holds relative coordinates, and no image was found to give the pixel size",
        format!(
            "put the image beside the file{}, or give the `image_size` setting (WxH)",
            host.map(|h| format!(" (named `{h}` on its last line)"))
                .unwrap_or_default()
        ),
    ))
}

/// The `(width, height)` of an image file, read from its header.
pub fn image_size(path: &Path) -> Result<(u32, u32)> {
    limits::check_file(path, FileKind::Image)?;
    let s = imagesize::size(path).map_err(|e| {
        Error::parse_hint(
            path,
            None,
            format!("cannot read the image size: {e}"),
            "use a JPEG or PNG image, or give the `image_size` setting (WxH)",
        )
    })?;
    let (w, h) = (u32::try_from(s.width), u32::try_from(s.height));
    match (w, h) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(Error::parse(
            path,
            None,
            format!("the image size {}x{} is not usable", s.width, s.height),
        )),
    }
}
