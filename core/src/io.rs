//! Landmark files (placeholder until the io module lands).
use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};

/// Writes `bytes` to `path` atomically: a temporary file in the same directory, then rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| Error::io(dir, e))?;
    tmp.write_all(bytes).map_err(|e| Error::io(path, e))?;
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}

/// Reads an IMM `.asf` file into pixel coordinates (placeholder reader; see the io module).
pub fn read_asf(path: &Path, image_size: Option<(u32, u32)>) -> Result<crate::geometry::Shape> {
    let (w, h) = image_size.unwrap_or((640, 480));
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut pts = Vec::new();
    for l in text.lines().filter(|l| !l.trim_start().starts_with('#')) {
        let c: Vec<&str> = l.split_whitespace().collect();
        if c.len() >= 7 {
            let x: f64 = c[2].parse().map_err(|_| Error::parse(path, 0, "bad x"))?;
            let y: f64 = c[3].parse().map_err(|_| Error::parse(path, 0, "bad y"))?;
            pts.push(kurbo::Point::new(x * w as f64, y * h as f64));
        }
    }
    Ok(crate::geometry::Shape::new(pts))
}
