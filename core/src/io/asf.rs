//! IMM / AAM-API `.asf` shape files.
//!
//! ```text
//! # comment lines start with '#'
//! 58                                   <- number of points
//! 0  4  0.35763609  0.64077979  0  0  1    <- path type x_rel y_rel point# from to [u1 u2 u3]
//! ...
//! 01-1m.jpg                            <- host image, the last non-comment line
//! ```
//!
//! Columns are whitespace-separated; a point line has 7 columns, or 10 with three trailing
//! user fields (both occur in the IMM database). Only `x_rel`, `y_rel` and `point#` are used:
//! `point#` must equal the line's 0-based index.
//!
//! **Coordinates are relative** to the image, from its top-left corner: pixel
//! `x = x_rel · width`, `y = y_rel · height`. So reading needs the image size (see
//! [`super::ReadOptions`]). **Range policy:** relative coordinates must lie in
//! `[-ASF_SLACK, 1 + ASF_SLACK]`; a face cut by the frame may put a point a little outside the
//! image, but anything further out is almost surely a file holding pixel coordinates, and is
//! an error (not a warning: a silently wrong scale would poison every later step).

use std::path::Path;

use kurbo::Point;

use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::scheme::Scheme;

use super::parse_coord;
use super::pts::short;

/// How far outside `[0, 1]` a relative coordinate may lie (5% of the image size).
pub const ASF_SLACK: f64 = 0.05;

/// The contents of an `.asf` file before scaling to pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct AsfFile {
    /// Relative coordinates in `[-ASF_SLACK, 1 + ASF_SLACK]`, in file order.
    pub relative: Vec<Point>,
    /// The host-image line (e.g. `01-1m.jpg`), if the file has one.
    pub host_image: Option<String>,
}

impl AsfFile {
    /// The points in pixels: `(x_rel · w, y_rel · h)`.
    pub fn to_pixels(&self, (w, h): (u32, u32)) -> Shape {
        Shape::new(
            self.relative
                .iter()
                .map(|p| Point::new(p.x * w as f64, p.y * h as f64))
                .collect(),
        )
    }
}

/// Parses `.asf` text; `file` names the source in errors.
pub fn parse_asf(text: &str, file: &Path) -> Result<AsfFile> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((count_no, count_line)) = lines.next() else {
        return Err(Error::parse_hint(
            file,
            None,
            "the file is empty (no point-count line)",
            "an .asf file starts with the number of points, then one line per point",
        ));
    };
    let n: usize = count_line.parse().map_err(|_| {
        Error::parse_hint(
            file,
            count_no,
            format!(
                "expected the number of points, found `{}`",
                short(count_line)
            ),
            "the first line that is not a `#` comment must hold the point count",
        )
    })?;
    let mut relative = Vec::with_capacity(n.min(10_000));
    let mut last_no = count_no;
    for k in 0..n {
        let Some((no, line)) = lines.next() else {
            return Err(Error::parse_hint(
                file,
                last_no,
                format!("the file ends after {k} of {n} points"),
                "the file looks truncated",
            ));
        };
        last_no = no;
        relative.push(parse_point_line(line, k, file, no)?);
    }
    let host_image = lines.next().map(|(no, line)| (no, line.to_string()));
    if let Some((no, line)) = lines.next() {
        let host = host_image.as_ref().map(|h| h.1.as_str()).unwrap_or("");
        return Err(Error::parse_hint(
            file,
            no,
            format!(
                "unexpected line `{}` after the host image line `{}`",
                short(line),
                short(host)
            ),
            "the point count may be too small; an .asf file ends with the host image name",
        ));
    }
    if let Some((no, host)) = &host_image {
        if host.split_whitespace().count() >= 7 {
            return Err(Error::parse_hint(
                file,
                *no,
                format!("found more point lines than the {n} points the count line announces"),
                "fix the point-count line",
            ));
        }
    }
    Ok(AsfFile {
        relative,
        host_image: host_image.map(|h| h.1),
    })
}

/// Parses the `k`-th point line.
fn parse_point_line(line: &str, k: usize, file: &Path, no: usize) -> Result<Point> {
    let toks: Vec<&str> = line.split_whitespace().collect();
    if toks.len() != 7 && toks.len() != 10 {
        return Err(Error::parse_hint(
            file,
            no,
            format!(
                "a point line has 7 or 10 columns, this one has {}: `{}`",
                toks.len(),
                short(line)
            ),
            "columns are: path type x_rel y_rel point# from to [user1 user2 user3]",
        ));
    }
    let x = parse_coord(toks[2], file, no)?;
    let y = parse_coord(toks[3], file, no)?;
    if toks[4].parse::<usize>().ok() != Some(k) {
        return Err(Error::parse_hint(
            file,
            no,
            format!("point# is `{}` but this is point {k}", short(toks[4])),
            "point lines must be in order, numbered from 0",
        ));
    }
    let ok = |v: f64| (-ASF_SLACK..=1.0 + ASF_SLACK).contains(&v);
    if !ok(x) || !ok(y) {
        return Err(Error::parse_hint(
            file,
            no,
            format!("relative coordinates ({x}, {y}) are outside [0, 1]"),
            ".asf coordinates are fractions of the image width and height; this file may hold pixel coordinates",
        ));
    }
    Ok(Point::new(x, y))
}

/// Formats `shape` (pixels) as `.asf` text for an image of `size` named `host_image`.
///
/// The `path#` column is the index of the scheme curve holding the point (the order of
/// components and curves in `scheme`), `type` is 0 on closed curves and 4 on open ones, and
/// `from`/`to` link each point to its curve neighbours (ends of open curves link to
/// themselves), as the AAM-API writes them. Points in no curve get their own path.
pub fn format_asf(shape: &Shape, scheme: &Scheme, size: (u32, u32), host_image: &str) -> String {
    let links = point_links(scheme, shape.len());
    let mut s = String::from("######################################################################\n#\n#    AAM Shape File  -  written by facetoon\n#\n######################################################################\n\n#\n# number of model points\n#\n");
    s.push_str(&format!("{}\n\n#\n# model points\n#\n# format: <path#> <type> <x rel.> <y rel.> <point#> <connects from> <connects to>\n#\n", shape.len()));
    let (w, h) = (size.0.max(1) as f64, size.1.max(1) as f64);
    for (i, p) in shape.points.iter().enumerate() {
        let (path, kind, from, to) = links[i];
        s.push_str(&format!(
            "{path} \t{kind} \t{:.8} \t{:.8} \t{i} \t{from} \t{to}\n",
            p.x / w,
            p.y / h
        ));
    }
    s.push_str("\n#\n# host image\n#\n");
    s.push_str(host_image);
    s.push('\n');
    s
}

/// `(path, type, from, to)` for every point index below `n`.
fn point_links(scheme: &Scheme, n: usize) -> Vec<(usize, u8, usize, usize)> {
    let mut links: Vec<Option<(usize, u8, usize, usize)>> = vec![None; n];
    let mut path = 0;
    for def in &scheme.components {
        for curve in &def.curves {
            let m = curve.points.len();
            for (j, &i) in curve.points.iter().enumerate() {
                if i >= n || links[i].is_some() {
                    continue;
                }
                let (from, to) = if curve.closed {
                    (curve.points[(j + m - 1) % m], curve.points[(j + 1) % m])
                } else {
                    (
                        curve.points[j.saturating_sub(1)],
                        curve.points[(j + 1).min(m - 1)],
                    )
                };
                links[i] = Some((path, if curve.closed { 0 } else { 4 }, from, to));
            }
            path += 1;
        }
    }
    links
        .into_iter()
        .enumerate()
        .map(|(i, l)| {
            l.unwrap_or_else(|| {
                path += 1;
                (path - 1, 4, i, i)
            })
        })
        .collect()
}
