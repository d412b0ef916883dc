//! Landmark sequences: many faces of one scheme, in order.

use std::cmp::Ordering;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::geometry::Shape;

use super::{
    check_count, check_scheme_name, dlib, json, read_face, read_text, Format, ReadOptions,
};

/// A sequence of faces. Invariants: `frames` is not empty, every frame has the scheme's point
/// count, and `names.len() == frames.len()`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sequence {
    /// The faces, in order.
    pub frames: Vec<Shape>,
    /// One name per frame: the file stem (`frame10`), or `stem#k` for frame `k` of a
    /// multi-face file.
    pub names: Vec<String>,
    /// Frames per second, when the source says (JSON sequences only).
    pub fps: Option<f64>,
}

/// Reads a sequence from `spec`, which is one of:
/// - a **directory**: every `.pts`, `.asf`, `.json` and `.xml` file in it (other files, such as
///   images, are ignored), one face each, ordered by [`natural_cmp`] on the file name;
/// - a **list file** (`.txt` or `.lst`): one path per line, relative to the list's folder
///   (`#` starts a comment line; blank lines are skipped; `file.xml#k` selectors allowed);
/// - a **JSON sequence** file (a single-face JSON gives a one-frame sequence);
/// - a **dlib XML** file: its faces, in file order, are the frames.
///
/// Errors: an empty sequence (naming `spec`), any bad frame (naming its file).
pub fn read_sequence(spec: &Path, opts: &ReadOptions) -> Result<Sequence> {
    if std::fs::metadata(spec).is_err() && !spec.to_string_lossy().contains('#') {
        return Err(Error::parse_hint(
            spec,
            None,
            "there is no sequence here (no such folder or file)",
            "give a folder of frame files, a .txt list, a JSON sequence, a dlib .xml or builtin:NAME",
        ));
    }
    if spec.is_dir() {
        return read_sequence_files(&frame_files(spec)?, opts).map_err(|e| empty_hint(e, spec));
    }
    let ext = spec
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "txt" | "lst" => {
            read_sequence_files(&list_files(spec)?, opts).map_err(|e| empty_hint(e, spec))
        }
        "json" => read_json_sequence(spec, opts),
        "xml" => read_xml_sequence(spec, opts),
        _ => {
            let kind = Format::from_path(spec)
                .map(|_| "a single face file, ")
                .unwrap_or_default();
            Err(Error::invalid(
                format!("{}: {kind}not a sequence", spec.display()),
                "a sequence is a directory of frame files, a .txt/.lst list of files, a JSON sequence or a dlib .xml",
            ))
        }
    }
}

/// Reads the given files, one face each (`file#k` selectors allowed), as a sequence named by
/// file stems. Errors name the offending file; an empty list is an error.
pub fn read_sequence_files(files: &[PathBuf], opts: &ReadOptions) -> Result<Sequence> {
    if files.is_empty() {
        return Err(Error::invalid(
            "the sequence has no frames",
            "give at least one landmark file",
        ));
    }
    let mut frames = Vec::with_capacity(files.len());
    let mut names = Vec::with_capacity(files.len());
    for f in files {
        frames.push(read_face(f, opts)?);
        names.push(frame_name(f));
    }
    Ok(Sequence {
        frames,
        names,
        fps: None,
    })
}

/// Adds the sequence's own path to an "empty" error.
fn empty_hint(e: Error, spec: &Path) -> Error {
    match e {
        Error::Invalid { message, .. } if message == "the sequence has no frames" => Error::parse_hint(
            spec,
            None,
            "the sequence has no frames",
            "a sequence directory must hold .pts, .asf, .json or .xml files; a list must name at least one file",
        ),
        other => other,
    }
}

/// The name of a frame read from `f`: its file name without extension (keeping `#k`).
fn frame_name(f: &Path) -> String {
    let name = f
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let (base, sel) = match name.rsplit_once('#') {
        Some((b, k)) if k.parse::<usize>().is_ok() && !f.exists() => {
            (b.to_string(), format!("#{k}"))
        }
        _ => (name, String::new()),
    };
    let stem = Path::new(&base)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or(base);
    stem + &sel
}

/// The landmark files of a directory, in natural name order. A landmark-named entry that is
/// not a regular file (a dangling link, a FIFO, a device, a folder named `x.pts`) is an error
/// naming it: dropping it silently would make a shorter animation without a word.
fn frame_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))? {
        let p = entry.map_err(|e| Error::io(dir, e))?.path();
        if Format::from_path(&p).is_err() {
            continue; // images, notes, ...
        }
        crate::limits::check_file(&p, crate::limits::FileKind::Landmarks)?;
        files.push(p);
        if files.len() > crate::limits::MAX_FRAMES {
            return Err(too_many(dir));
        }
    }
    files.sort_by(|a, b| {
        natural_cmp(
            &a.file_name().unwrap_or_default().to_string_lossy(),
            &b.file_name().unwrap_or_default().to_string_lossy(),
        )
    });
    Ok(files)
}

fn too_many(spec: &Path) -> Error {
    Error::parse_hint(
        spec,
        None,
        format!(
            "the sequence has more than {} frames",
            crate::limits::MAX_FRAMES
        ),
        "split it into shorter sequences",
    )
}

/// The files named by a list file, resolved against its folder.
fn list_files(list: &Path) -> Result<Vec<PathBuf>> {
    let text = super::read_text_as(list, crate::limits::FileKind::List)?;
    let dir = list.parent().unwrap_or(Path::new(""));
    let files: Vec<PathBuf> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            if Path::new(l).is_absolute() {
                PathBuf::from(l)
            } else {
                dir.join(l)
            }
        })
        .collect();
    if files.len() > crate::limits::MAX_FRAMES {
        return Err(too_many(list));
    }
    Ok(files)
}

fn read_json_sequence(spec: &Path, opts: &ReadOptions) -> Result<Sequence> {
    let stem = frame_name(spec);
    match json::parse_json(&read_text(spec)?, spec)? {
        json::JsonLandmarks::Face { scheme, shape, .. } => {
            check_scheme_name(scheme.as_deref(), &opts.scheme, spec)?;
            check_count(&shape, &opts.scheme, spec)?;
            Ok(Sequence {
                frames: vec![shape],
                names: vec![stem],
                fps: None,
            })
        }
        json::JsonLandmarks::Sequence {
            scheme,
            frames,
            fps,
        } => {
            check_scheme_name(scheme.as_deref(), &opts.scheme, spec)?;
            multi(frames, spec, &stem, opts, fps)
        }
    }
}

fn read_xml_sequence(spec: &Path, opts: &ReadOptions) -> Result<Sequence> {
    let faces = dlib::parse_dlib_xml(&read_text(spec)?, spec)?;
    multi(
        faces.into_iter().map(|f| f.shape).collect(),
        spec,
        &frame_name(spec),
        opts,
        None,
    )
}

/// A sequence from the frames of one file, each checked (errors name `spec#k`).
fn multi(
    frames: Vec<Shape>,
    spec: &Path,
    stem: &str,
    opts: &ReadOptions,
    fps: Option<f64>,
) -> Result<Sequence> {
    if frames.is_empty() {
        return Err(Error::parse_hint(
            spec,
            None,
            "the sequence has no frames",
            "add at least one frame",
        ));
    }
    for (k, f) in frames.iter().enumerate() {
        check_count(
            f,
            &opts.scheme,
            Path::new(&format!("{}#{k}", spec.display())),
        )?;
    }
    let names = (0..frames.len()).map(|k| format!("{stem}#{k}")).collect();
    Ok(Sequence { frames, names, fps })
}

/// Natural order of names: runs of ASCII digits compare as numbers (`frame2 < frame10`), the
/// rest compares character by character. Ties between equal numbers with different leading
/// zeros (`f01` vs `f1`) are broken by the plain string order, so the order is total and
/// consistent with equality.
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (mut x, mut y) = (a.as_bytes(), b.as_bytes());
    loop {
        match (x.first(), y.first()) {
            (None, None) => return a.cmp(b),
            (None, Some(_)) => return Ordering::Less,
            (Some(_), None) => return Ordering::Greater,
            (Some(c), Some(d)) if c.is_ascii_digit() && d.is_ascii_digit() => {
                let (nx, rx) = split_digits(x);
                let (ny, ry) = split_digits(y);
                let (tx, ty) = (trim_zeros(nx), trim_zeros(ny));
                let ord = tx.len().cmp(&ty.len()).then_with(|| tx.cmp(ty));
                if ord != Ordering::Equal {
                    return ord;
                }
                (x, y) = (rx, ry);
            }
            (Some(c), Some(d)) => {
                if c != d {
                    return c.cmp(d);
                }
                (x, y) = (&x[1..], &y[1..]);
            }
        }
    }
}

fn split_digits(s: &[u8]) -> (&[u8], &[u8]) {
    let n = s.iter().take_while(|c| c.is_ascii_digit()).count();
    s.split_at(n)
}

fn trim_zeros(s: &[u8]) -> &[u8] {
    let n = s.iter().take_while(|&&c| c == b'0').count();
    &s[n..]
}
