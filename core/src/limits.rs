//! The limits on what facetoon reads, in one place. Every file a user names (faces,
//! sequences and their lists, schemes, templates, style presets, databases, shape models) is
//! read through [`read`], which:
//!
//! - reads **only regular files**: a folder, FIFO (named pipe), device or socket is refused
//!   with an error naming the file, *before* it is opened (so a FIFO never blocks), and the
//!   file is opened non-blocking and checked again after opening (so swapping a FIFO in
//!   between cannot block either);
//! - caps the size per kind of file ([`FileKind::max_bytes`]), checked on the metadata and
//!   again while reading (a file that grows, or `/dev/zero` behind a symlink, stops at the cap).
//!
//! The other bounds are constants here, used by the parsers and commands:
//!
//! | what | limit |
//! |---|---|
//! | points in a scheme | [`MAX_SCHEME_POINTS`] |
//! | frames in a sequence (files in a folder, lines of a list, frames of a JSON) | [`MAX_FRAMES`] |
//! | output canvas (`--size`) | [`MAX_CANVAS`] pixels |
//! | nesting depth of a template's SVG | [`MAX_SVG_DEPTH`] |
//! | XML nodes in a template's SVG or a dlib XML | [`MAX_XML_NODES`] |
//! | drawable elements (primitives) in a template's SVG | [`MAX_SVG_DRAWABLES`] |
//! | absolute value of a landmark coordinate | [`MAX_COORD`] pixels |
//!
//! XML with a DTD (`<!DOCTYPE ...>`, where internal entities live) is refused in templates
//! and dlib face files: facetoon's files never need one, and entity expansion is how a 1 MB
//! file becomes gigabytes.

use std::io::Read;
use std::path::Path;

use crate::error::{Error, Result};

/// Most points a scheme may have (the largest real schemes have a few hundred).
pub const MAX_SCHEME_POINTS: usize = 10_000;
/// Most frames in a sequence (over 11 hours at 24 frames per second).
pub const MAX_FRAMES: usize = 1_000_000;
/// Largest output canvas side, in pixels (`--size`).
pub const MAX_CANVAS: u32 = 8192;
/// Deepest element nesting in a template's SVG (Inkscape files nest a handful of levels).
pub const MAX_SVG_DEPTH: usize = 256;
/// Most XML nodes (elements, text, attributes' holders) in one XML file.
pub const MAX_XML_NODES: u32 = 4_000_000;
/// Most drawable elements (paths, circles, ...) in a template's SVG.
pub const MAX_SVG_DRAWABLES: usize = 50_000;
/// Largest absolute landmark coordinate, in pixels: faces are drawn on canvases of at most a
/// few thousand pixels, so anything beyond is a broken file (e.g. `1e308`).
pub const MAX_COORD: f64 = 1.0e6;

/// What kind of file is read; decides the size cap and the words in errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// A landmark file (`.pts`, `.asf`, `.xml`, `.json`): one face or a sequence.
    Landmarks,
    /// A `.txt`/`.lst` list of files, or a pair list.
    List,
    /// A scheme `.ron`.
    Scheme,
    /// A template's `template.ron`.
    TemplateRon,
    /// A template's `template.svg`.
    TemplateSvg,
    /// A style preset `.ron`.
    Preset,
    /// An expression database `.ron`.
    Database,
    /// A shape model `.ron`.
    ShapeModel,
    /// An image whose header gives a face's pixel size (only the header is read).
    Image,
}

const MIB: u64 = 1024 * 1024;

impl FileKind {
    /// The largest file of this kind facetoon reads, in bytes.
    pub fn max_bytes(self) -> u64 {
        match self {
            FileKind::Landmarks => 128 * MIB,
            FileKind::List => 16 * MIB,
            FileKind::Scheme => MIB,
            FileKind::TemplateRon => 16 * MIB,
            FileKind::TemplateSvg => 64 * MIB,
            FileKind::Preset => MIB,
            FileKind::Database => 256 * MIB,
            FileKind::ShapeModel => 64 * MIB,
            FileKind::Image => 1024 * MIB,
        }
    }

    /// The kind in words ("landmark file", "scheme", ...).
    pub fn what(self) -> &'static str {
        match self {
            FileKind::Landmarks => "landmark file",
            FileKind::List => "list file",
            FileKind::Scheme => "scheme file",
            FileKind::TemplateRon => "template.ron",
            FileKind::TemplateSvg => "template.svg",
            FileKind::Preset => "style preset",
            FileKind::Database => "expression database",
            FileKind::ShapeModel => "shape model",
            FileKind::Image => "image",
        }
    }

    /// Every kind, for the limits table.
    pub const ALL: [FileKind; 9] = [
        FileKind::Landmarks,
        FileKind::List,
        FileKind::Scheme,
        FileKind::TemplateRon,
        FileKind::TemplateSvg,
        FileKind::Preset,
        FileKind::Database,
        FileKind::ShapeModel,
        FileKind::Image,
    ];
}

/// `n` bytes in words (`16 MiB`, `1.5 KiB`, `12 bytes`).
pub fn human_bytes(n: u64) -> String {
    if n >= MIB {
        format!("{} MiB", n / MIB)
    } else if n >= 1024 {
        format!("{} KiB", n / 1024)
    } else {
        format!("{n} bytes")
    }
}

/// What a non-regular file is, in words.
fn special_kind(ft: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if ft.is_char_device() || ft.is_block_device() {
            return "a device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    if ft.is_dir() {
        return "a folder";
    }
    "not a regular file"
}

fn not_regular(path: &Path, kind: FileKind, ft: &std::fs::FileType) -> Error {
    let hint = if ft.is_dir() {
        format!("give the path of a {} inside it", kind.what())
    } else {
        format!(
            "facetoon reads only regular files; save the {} to disk and give that path",
            kind.what()
        )
    };
    Error::parse_hint(
        path,
        None,
        format!("this is {}, not a {}", special_kind(ft), kind.what()),
        hint,
    )
}

fn too_large(path: &Path, kind: FileKind, len: Option<u64>) -> Error {
    let size = len
        .map(|n| format!(" ({})", human_bytes(n)))
        .unwrap_or_default();
    Error::parse_hint(
        path,
        None,
        format!(
            "the file is too large{size}: a {} is at most {}",
            kind.what(),
            human_bytes(kind.max_bytes())
        ),
        "check that this is the right file",
    )
}

/// Checks, without opening it, that `path` is a regular file (symlinks are followed) of at
/// most `kind`'s size; returns its length.
pub fn check_file(path: &Path, kind: FileKind) -> Result<u64> {
    let meta = std::fs::metadata(path).map_err(|e| missing(path, kind, e))?;
    if !meta.is_file() {
        return Err(not_regular(path, kind, &meta.file_type()));
    }
    if meta.len() > kind.max_bytes() {
        return Err(too_large(path, kind, Some(meta.len())));
    }
    Ok(meta.len())
}

/// An I/O error for people: a missing file (or a dangling link) says so.
fn missing(path: &Path, kind: FileKind, e: std::io::Error) -> Error {
    match e.kind() {
        std::io::ErrorKind::NotFound => {
            let dangling = std::fs::symlink_metadata(path).is_ok();
            let message = if dangling {
                "this is a link to a file that does not exist".to_string()
            } else {
                format!("there is no {} here", kind.what())
            };
            Error::parse_hint(
                path,
                None,
                message,
                "check the path (and the current folder)",
            )
        }
        std::io::ErrorKind::PermissionDenied => Error::parse_hint(
            path,
            None,
            "permission denied",
            "make the file readable (e.g. chmod a+r)",
        ),
        _ => Error::io(path, e),
    }
}

/// Reads the whole of the user's file `path` of kind `kind`, within the limits (see the
/// [module docs](self)). Errors name the file and what is wrong.
pub fn read(path: &Path, kind: FileKind) -> Result<Vec<u8>> {
    let len = check_file(path, kind)?;
    let file = open_nonblocking(path).map_err(|e| missing(path, kind, e))?;
    // The file may have been swapped between the check and the open: check what was opened.
    let meta = file.metadata().map_err(|e| Error::io(path, e))?;
    if !meta.is_file() {
        return Err(not_regular(path, kind, &meta.file_type()));
    }
    let cap = kind.max_bytes();
    let mut bytes = Vec::with_capacity(len.min(cap) as usize);
    file.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > cap {
        return Err(too_large(path, kind, None));
    }
    Ok(bytes)
}

/// Reads a user's text file: [`read`], then UTF-8 decoding with a byte-order mark accepted and
/// UTF-16 named ([`crate::ron_text::decode`]).
pub fn read_text(path: &Path, kind: FileKind) -> Result<String> {
    crate::ron_text::decode(read(path, kind)?, path)
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    use std::os::unix::fs::OpenOptionsExt;
    std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::File::open(path)
}

/// Checks a landmark coordinate read from a file: finite and within [`MAX_COORD`].
pub fn check_coord(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_COORD
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_files_are_read_and_capped() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.ron");
        std::fs::write(&p, b"(x: 1)").unwrap();
        assert_eq!(read(&p, FileKind::Scheme).unwrap(), b"(x: 1)");
        let big = dir.path().join("big.ron");
        std::fs::write(&big, vec![b' '; (MIB + 1) as usize]).unwrap();
        let e = read(&big, FileKind::Scheme).unwrap_err().to_string();
        assert!(
            e.contains("too large") && e.contains("1 MiB") && e.contains("big.ron"),
            "{e}"
        );
    }

    #[test]
    fn folders_missing_files_and_dangling_links_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let e = read(dir.path(), FileKind::Landmarks)
            .unwrap_err()
            .to_string();
        assert!(e.contains("a folder"), "{e}");
        let e = read(&dir.path().join("nope.pts"), FileKind::Landmarks)
            .unwrap_err()
            .to_string();
        assert!(e.contains("no landmark file here"), "{e}");
        #[cfg(unix)]
        {
            let link = dir.path().join("dangling.pts");
            std::os::unix::fs::symlink(dir.path().join("gone.pts"), &link).unwrap();
            let e = read(&link, FileKind::Landmarks).unwrap_err().to_string();
            assert!(e.contains("link to a file that does not exist"), "{e}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn fifos_and_devices_are_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("face.pts");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
        // No writer ever opens the FIFO: a blocking open would hang this test.
        let e = read(&fifo, FileKind::Landmarks).unwrap_err().to_string();
        assert!(e.contains("FIFO"), "{e}");
        let e = read(Path::new("/dev/zero"), FileKind::Landmarks)
            .unwrap_err()
            .to_string();
        assert!(e.contains("a device"), "{e}");
        // /dev/zero behind a symlink is still a device.
        let link = dir.path().join("zero.pts");
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        let e = read(&link, FileKind::Landmarks).unwrap_err().to_string();
        assert!(e.contains("a device"), "{e}");
    }

    #[test]
    fn coordinates_are_bounded() {
        assert!(check_coord(512.0) && check_coord(-1e6));
        assert!(!check_coord(1e308) && !check_coord(f64::NAN) && !check_coord(f64::INFINITY));
    }
}
