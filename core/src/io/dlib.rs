//! dlib "imglab" XML datasets: several images, several faces (boxes) per image, each with
//! named parts.
//!
//! ```xml
//! <dataset><images>
//!   <image file='a.jpg' width='500' height='375'>
//!     <box top='90' left='194' width='37' height='37'>
//!       <part name='00' x='201' y='107'/> ...
//!     </box>
//!   </image>
//! </images></dataset>
//! ```
//!
//! Coordinates are pixels from the top-left. Parts named by numbers (`00`, `01`, ... as dlib
//! writes them) are put in numeric order and must run from 0 without gaps; other names keep
//! document order. A box without parts (a face-detector dataset) gives an empty shape.
//! **Writing quantises coordinates to whole pixels**, because dlib's loader reads integers:
//! a round trip is exact for integer coordinates and within 0.5 px otherwise.

use std::path::{Path, PathBuf};

use kurbo::{Point, Rect};

use crate::error::{Error, Result};
use crate::geometry::Shape;

use super::pts::short;

/// One face of a dlib XML file.
#[derive(Clone, Debug, PartialEq)]
pub struct DlibFace {
    /// The image file, as written in the XML (relative paths are relative to the XML's folder).
    pub image: PathBuf,
    /// The image's `(width, height)` when the XML gives them.
    pub image_size: Option<(u32, u32)>,
    /// The face box in pixels (`left, top` to `left + width, top + height`).
    pub rect: Rect,
    /// The landmarks in part order (empty when the box has no parts).
    pub shape: Shape,
}

/// Decodes file bytes: UTF-8, or ISO-8859-1 (dlib's declared encoding) when not UTF-8.
pub fn decode_text(bytes: &[u8]) -> String {
    match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| b as char).collect(),
    }
}

/// Parses dlib XML text; `file` names the source in errors.
pub fn parse_dlib_xml(text: &str, file: &Path) -> Result<Vec<DlibFace>> {
    // No DTD: dlib never writes one, and internal entities are how a small file expands to
    // gigabytes. The node cap bounds the memory of the parsed tree.
    let opts = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: crate::limits::MAX_XML_NODES,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(text, opts).map_err(|e| {
        let (message, hint) = match e {
            roxmltree::Error::DtdDetected => (
                "the XML has a DTD (<!DOCTYPE ...>), which facetoon does not read".to_string(),
                "remove the <!DOCTYPE ...> block; dlib datasets do not need one",
            ),
            roxmltree::Error::NodesLimitReached => (
                format!(
                    "the XML has more than {} nodes",
                    crate::limits::MAX_XML_NODES
                ),
                "split the dataset into smaller files",
            ),
            _ => (
                format!("bad XML: {e}"),
                "the file must be a dlib imglab XML dataset",
            ),
        };
        Error::parse_hint(file, e.pos().row as usize, message, hint)
    })?;
    let lines = crate::ron_text::LineIndex::new(text);
    let doc = Doc { doc: &doc, lines };
    let doc = &doc;
    let root = doc.doc.root_element();
    if root.tag_name().name() != "dataset" {
        return Err(Error::parse_hint(
            file,
            line_of(&doc, root),
            format!(
                "the root element is <{}>, not <dataset>",
                short(root.tag_name().name())
            ),
            "the file must be a dlib imglab XML dataset",
        ));
    }
    let mut faces = Vec::new();
    for images in root.children().filter(|n| n.has_tag_name("images")) {
        for image in images.children().filter(|n| n.has_tag_name("image")) {
            parse_image(&doc, image, file, &mut faces)?;
        }
    }
    Ok(faces)
}

/// The parsed document and its line index (built once: lines of every element in linear time).
struct Doc<'a, 'input> {
    doc: &'a roxmltree::Document<'input>,
    lines: crate::ron_text::LineIndex,
}

fn line_of(doc: &Doc, node: roxmltree::Node) -> usize {
    doc.lines.line(node.range().start)
}

fn parse_image(
    doc: &Doc,
    image: roxmltree::Node,
    file: &Path,
    out: &mut Vec<DlibFace>,
) -> Result<()> {
    let line = line_of(doc, image);
    let name = image.attribute("file").ok_or_else(|| {
        Error::parse_hint(
            file,
            line,
            "an <image> has no `file` attribute",
            "write <image file='name.jpg'>",
        )
    })?;
    let dim = |a: &str| -> Result<Option<u32>> {
        image
            .attribute(a)
            .map(|v| {
                v.trim().parse::<u32>().map_err(|_| {
                    Error::parse(
                        file,
                        line,
                        format!("image {a} `{}` is not a whole number", short(v)),
                    )
                })
            })
            .transpose()
    };
    let image_size = match (dim("width")?, dim("height")?) {
        (Some(w), Some(h)) => Some((w, h)),
        _ => None,
    };
    for b in image.children().filter(|n| n.has_tag_name("box")) {
        let line = line_of(doc, b);
        let num = |a: &str| -> Result<f64> {
            let v = b.attribute(a).ok_or_else(|| {
                Error::parse(file, line, format!("a <box> has no `{a}` attribute"))
            })?;
            super::parse_coord(v, file, line)
        };
        let (top, left, w, h) = (num("top")?, num("left")?, num("width")?, num("height")?);
        let shape = parse_parts(doc, b, file)?;
        out.push(DlibFace {
            image: PathBuf::from(name),
            image_size,
            rect: Rect::new(left, top, left + w, top + h),
            shape,
        });
    }
    Ok(())
}

fn parse_parts(doc: &Doc, b: roxmltree::Node, file: &Path) -> Result<Shape> {
    let mut parts: Vec<(String, Point, usize)> = Vec::new();
    for p in b.children().filter(|n| n.has_tag_name("part")) {
        let line = line_of(doc, p);
        let attr = |a: &str| {
            p.attribute(a)
                .ok_or_else(|| Error::parse(file, line, format!("a <part> has no `{a}` attribute")))
        };
        let x = super::parse_coord(attr("x")?, file, line)?;
        let y = super::parse_coord(attr("y")?, file, line)?;
        parts.push((attr("name")?.to_string(), Point::new(x, y), line));
    }
    let numbers: Option<Vec<usize>> = parts
        .iter()
        .map(|(n, _, _)| n.trim().parse::<usize>().ok())
        .collect();
    let Some(numbers) = numbers else {
        return Ok(Shape::new(parts.into_iter().map(|(_, p, _)| p).collect()));
    };
    let mut slots: Vec<Option<Point>> = vec![None; parts.len()];
    for ((_, p, line), k) in parts.iter().zip(numbers) {
        if k >= slots.len() || slots[k].is_some() {
            return Err(Error::parse_hint(
                file,
                *line,
                format!("part `{k}` is repeated or out of order: a box with {} parts must name them 0..{}", slots.len(), slots.len().saturating_sub(1)),
                "every landmark must be present exactly once",
            ));
        }
        slots[k] = Some(*p);
    }
    Ok(Shape::new(
        slots
            .into_iter()
            .map(|p| p.expect("all slots filled: n distinct indices below n"))
            .collect(),
    ))
}

/// Formats faces as a dlib XML dataset. Faces of one image (same `image` path, consecutive or
/// not) are grouped under one `<image>`, in order of first appearance. Part names are the
/// 0-based index, zero-padded to at least two digits.
pub fn format_dlib_xml(faces: &[DlibFace]) -> String {
    let mut order: Vec<&Path> = Vec::new();
    for f in faces {
        if !order.contains(&f.image.as_path()) {
            order.push(&f.image);
        }
    }
    let mut s = String::from(
        "<?xml version='1.0' encoding='ISO-8859-1'?>\n<dataset>\n<name>facetoon</name>\n<images>\n",
    );
    for img in order {
        let mine: Vec<&DlibFace> = faces.iter().filter(|f| f.image == img).collect();
        let size = mine.iter().find_map(|f| f.image_size);
        let name = xml_escape(&img.to_string_lossy());
        match size {
            Some((w, h)) => s.push_str(&format!(
                "  <image file='{name}' width='{w}' height='{h}'>\n"
            )),
            None => s.push_str(&format!("  <image file='{name}'>\n")),
        }
        for f in mine {
            let r = f.rect;
            s.push_str(&format!(
                "    <box top='{}' left='{}' width='{}' height='{}'>\n",
                r.y0.round() as i64,
                r.x0.round() as i64,
                r.width().round() as i64,
                r.height().round() as i64
            ));
            let width = f.shape.len().saturating_sub(1).to_string().len().max(2);
            for (k, p) in f.shape.points.iter().enumerate() {
                s.push_str(&format!(
                    "      <part name='{k:0width$}' x='{}' y='{}'/>\n",
                    p.x.round() as i64,
                    p.y.round() as i64
                ));
            }
            s.push_str("    </box>\n");
        }
        s.push_str("  </image>\n");
    }
    s.push_str("</images>\n</dataset>\n");
    s
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('\'', "&apos;")
        .replace('"', "&quot;")
}
