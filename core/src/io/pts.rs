//! ISBE/iBUG `.pts` files ("version 1").
//!
//! ```text
//! version: 1
//! n_points: 68
//! {
//! 357.417253 308.455774
//! ...
//! }
//! ```
//!
//! Coordinates are pixels, `x` right and `y` down. **Convention:** 300-W annotations count
//! pixels from 1 (Matlab style); facetoon reads and writes the numbers *as they are*, with no
//! 1-pixel shift, so a read followed by a write reproduces the file's values. A shift of one
//! pixel is far below annotation noise, and every consumer in facetoon works relative to the
//! face (its inter-ocular distance), never to the image border.

use std::path::Path;

use crate::error::{Error, Result};
use crate::geometry::Shape;

use super::parse_coord;

/// Parses `.pts` text. `file` names the source in errors.
///
/// Accepted: a `version:` line (optional, must be `1`), an `n_points:` line (required), `{`,
/// exactly `n_points` lines of two finite numbers, `}`. Blank lines are skipped anywhere;
/// nothing but blank lines may follow `}`.
pub fn parse_pts(text: &str, file: &Path) -> Result<Shape> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let mut n_points = None;
    let mut last_line = 0;
    // Header up to `{`.
    loop {
        let Some((no, line)) = lines.next() else {
            let what = if last_line == 0 {
                "the file is empty"
            } else {
                "the file ends before `{`"
            };
            return Err(Error::parse_hint(
                file,
                last_line,
                format!("not a .pts file: {what}"),
                "a .pts file starts with `version: 1`, `n_points: N`, then `{`",
            ));
        };
        last_line = no;
        if line == "{" {
            break;
        }
        let (key, value) = line.split_once(':').ok_or_else(|| {
            Error::parse_hint(
                file,
                no,
                format!("expected `key: value` or `{{`, found `{}`", short(line)),
                "a .pts header is `version: 1` and `n_points: N`, followed by a line with `{`",
            )
        })?;
        let value = value.trim();
        match key.trim() {
            "version" => {
                if value != "1" {
                    return Err(Error::parse(
                        file,
                        no,
                        format!(
                            "unsupported .pts version `{}`; only version 1 is known",
                            short(value)
                        ),
                    ));
                }
            }
            "n_points" => {
                let n: usize = value.parse().map_err(|_| {
                    Error::parse(
                        file,
                        no,
                        format!("n_points must be a whole number, found `{}`", short(value)),
                    )
                })?;
                n_points = Some(n);
            }
            other => {
                return Err(Error::parse(
                    file,
                    no,
                    format!("unknown .pts header key `{}`", short(other)),
                ));
            }
        }
    }
    let n = n_points.ok_or_else(|| {
        Error::parse_hint(
            file,
            last_line,
            "the header has no `n_points:` line",
            "add `n_points: N` before `{`",
        )
    })?;
    let mut points = Vec::with_capacity(n.min(10_000));
    loop {
        let Some((no, line)) = lines.next() else {
            return Err(Error::parse_hint(
                file,
                last_line,
                format!(
                    "the file ends after {} of {n} points, with no closing `}}`",
                    points.len()
                ),
                "the file looks truncated",
            ));
        };
        last_line = no;
        if line == "}" {
            break;
        }
        if points.len() == n {
            return Err(Error::parse_hint(
                file,
                no,
                format!("expected `}}` after {n} points, found `{}`", short(line)),
                "n_points is smaller than the number of point lines; fix n_points",
            ));
        }
        points.push(parse_xy_line(line, file, no)?);
    }
    if points.len() != n {
        return Err(Error::parse_hint(
            file,
            last_line,
            format!(
                "n_points says {n} but the file lists {} points",
                points.len()
            ),
            "fix n_points or add the missing point lines",
        ));
    }
    if let Some((no, line)) = lines.next() {
        return Err(Error::parse(
            file,
            no,
            format!("unexpected text after `}}`: `{}`", short(line)),
        ));
    }
    Ok(Shape::new(points))
}

/// Parses a line of exactly two numbers `x y`.
fn parse_xy_line(line: &str, file: &Path, no: usize) -> Result<kurbo::Point> {
    let toks: Vec<&str> = line.split_whitespace().collect();
    if toks.len() != 2 {
        return Err(Error::parse_hint(
            file,
            no,
            format!(
                "expected two numbers `x y`, found {} fields in `{}`",
                toks.len(),
                short(line)
            ),
            "each point line holds `x y`; the closing `}` may be missing",
        ));
    }
    Ok(kurbo::Point::new(
        parse_coord(toks[0], file, no)?,
        parse_coord(toks[1], file, no)?,
    ))
}

/// Formats `shape` as `.pts` text (version 1). Numbers are written with up to 6 decimals,
/// so reading the text back gives each coordinate within 5e-7.
pub fn format_pts(shape: &Shape) -> String {
    let mut s = format!("version: 1\nn_points: {}\n{{\n", shape.len());
    for p in &shape.points {
        s.push_str(&format!("{} {}\n", fmt_num(p.x), fmt_num(p.y)));
    }
    s.push_str("}\n");
    s
}

/// A number with at most 6 decimals and no trailing zeros.
pub(crate) fn fmt_num(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// The first 40 characters of `s`, for error messages.
pub(crate) fn short(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if s.chars().count() > 40 {
        out.push('…');
    }
    out
}
