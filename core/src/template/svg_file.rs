//! The `template.svg` side. The raw text is scanned with roxmltree (line numbers, rejected
//! elements, ids, the anchors layer); the geometry is computed by usvg from a *sanitised* copy
//! that keeps only geometry (ids, transforms, shape attributes) and makes every element
//! visible, so hidden layers and artist styles never change what the loader sees.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use kurbo::{Affine, BezPath, Point, Rect, Shape as _};

use super::diag::Diagnostic;

const SVG_NS: &str = "http://www.w3.org/2000/svg";
const INKSCAPE_NS: &str = "http://www.inkscape.org/namespaces/inkscape";

/// Elements that draw something and become strokes (or anchors).
pub(crate) const DRAWABLE: &[&str] = &[
    "path", "circle", "ellipse", "rect", "line", "polyline", "polygon",
];

/// Geometry attributes copied to the sanitised SVG.
const GEOMETRY_ATTRS: &[&str] = &[
    "transform",
    "d",
    "cx",
    "cy",
    "r",
    "rx",
    "ry",
    "x",
    "y",
    "width",
    "height",
    "x1",
    "y1",
    "x2",
    "y2",
    "points",
];

/// One drawable element of the SVG.
#[derive(Clone, Debug)]
pub(crate) struct Drawable {
    /// Its `id`, if it has one.
    pub id: Option<String>,
    /// Tag name (`path`, `circle`, ...).
    pub tag: String,
    /// 1-based line of its start tag.
    pub line: usize,
    /// True when it lies inside the anchors layer.
    pub in_anchors: bool,
}

/// What the SVG scan found.
#[derive(Clone, Debug, Default)]
pub(crate) struct SvgScan {
    /// The `viewBox`.
    pub view_box: Option<Rect>,
    /// Drawable elements in document order.
    pub drawables: Vec<Drawable>,
    /// Line of the anchors group, when found.
    pub anchors_line: Option<usize>,
    /// Geometry per id, in SVG user units (all transforms applied).
    pub geometry: BTreeMap<String, BezPath>,
}

struct Walker<'a> {
    lines: crate::ron_text::LineIndex,
    file: &'a Path,
    layer: &'a str,
    out: String,
    scan: SvgScan,
    diags: Vec<Diagnostic>,
}

/// Scans the SVG text. `layer` is the anchors group's id or Inkscape label. Problems go to the
/// returned diagnostics; the scan holds whatever could be read.
pub(crate) fn scan(text: &str, file: &Path, layer: &str) -> (SvgScan, Vec<Diagnostic>) {
    use crate::limits::{MAX_SVG_DEPTH, MAX_SVG_DRAWABLES, MAX_XML_NODES};
    // No DTD (internal entities can expand a small file to gigabytes; Inkscape never writes
    // one), and a cap on the nodes of the parsed tree.
    let opts = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_XML_NODES,
        ..Default::default()
    };
    let doc = match roxmltree::Document::parse_with_options(text, opts) {
        Ok(d) => d,
        Err(e) => {
            let line = e.pos().row as usize;
            let (message, hint) = match e {
                roxmltree::Error::DtdDetected => (
                    "template.svg has a DTD (<!DOCTYPE ...>), which templates may not have".to_string(),
                    "delete the <!DOCTYPE ...> block (Inkscape never writes one), or re-save the file as Inkscape SVG",
                ),
                roxmltree::Error::NodesLimitReached => (
                    format!("template.svg has more than {MAX_XML_NODES} XML nodes"),
                    "simplify the drawing (Inkscape: Path ▸ Simplify; delete unused layers)",
                ),
                _ => (
                    format!("template.svg is not well-formed XML: {e}"),
                    "open and re-save it in Inkscape, or fix the markup at that line",
                ),
            };
            return (
                SvgScan::default(),
                vec![Diagnostic::error("T003", file, message)
                    .at_line(line)
                    .with_help(hint)],
            );
        }
    };
    let lines = crate::ron_text::LineIndex::new(text);
    // Depth and size first, without recursion: the walk below recurses once per level, so
    // the depth cap also bounds its stack. Node ids are in document order, so a parent's depth
    // is known before its children's.
    let mut depth = vec![0u32; doc.descendants().count() + 1];
    let mut drawables = 0usize;
    for n in doc.descendants() {
        let d = n.parent().map_or(0, |p| depth[p.id().get_usize()] + 1);
        depth[n.id().get_usize()] = d;
        if !n.is_element() {
            continue;
        }
        if d as usize > MAX_SVG_DEPTH {
            let line = lines.line(n.range().start);
            let d = Diagnostic::error(
                "T003",
                file,
                format!("template.svg nests elements more than {MAX_SVG_DEPTH} levels deep"),
            )
            .at_line(line)
            .with_help("ungroup the nested groups (Inkscape: Object ▸ Ungroup, repeatedly)");
            return (SvgScan::default(), vec![d]);
        }
        if DRAWABLE.contains(&n.tag_name().name()) {
            drawables += 1;
            if drawables > MAX_SVG_DRAWABLES {
                let line = lines.line(n.range().start);
                let d = Diagnostic::error(
                    "T003",
                    file,
                    format!("template.svg has more than {MAX_SVG_DRAWABLES} drawable elements"),
                )
                .at_line(line)
                .with_help("simplify the drawing (Inkscape: Path ▸ Combine, Path ▸ Simplify)");
                return (SvgScan::default(), vec![d]);
            }
        }
    }
    let mut w = Walker {
        lines,
        file,
        layer,
        out: String::new(),
        scan: SvgScan::default(),
        diags: vec![],
    };
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        w.err(
            root,
            "the root element is not <svg>",
            "save the file as SVG",
        );
        return (w.scan, w.diags);
    }
    w.scan.view_box = w.view_box(root);
    w.out.push_str(&format!("<svg xmlns=\"{SVG_NS}\" "));
    let (vw, vh) = w
        .scan
        .view_box
        .map_or((512.0, 640.0), |r| (r.width(), r.height()));
    w.out.push_str(&format!("width=\"{vw}\" height=\"{vh}\">"));
    for child in root.children().filter(|n| n.is_element()) {
        w.element(child, false);
    }
    w.out.push_str("</svg>");
    w.check_duplicate_ids();
    let out = std::mem::take(&mut w.out);
    w.geometry(&out);
    (w.scan, w.diags)
}

impl Walker<'_> {
    fn line(&self, node: roxmltree::Node) -> usize {
        self.lines.line(node.range().start)
    }

    fn err(&mut self, node: roxmltree::Node, message: impl Into<String>, hint: impl Into<String>) {
        let line = self.line(node);
        self.diags.push(
            Diagnostic::error("T003", self.file, message)
                .at_line(line)
                .with_help(hint),
        );
    }

    fn view_box(&mut self, root: roxmltree::Node) -> Option<Rect> {
        let hint = "set viewBox=\"0 0 512 640\" on <svg> (Inkscape: Document Properties ▸ Viewbox)";
        let Some(vb) = root.attribute("viewBox") else {
            self.err(root, "<svg> has no viewBox", hint);
            return None;
        };
        let nums: Vec<f64> = vb
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|s| !s.is_empty())
            .filter_map(|s| s.parse().ok())
            .collect();
        match nums[..] {
            [x, y, w, h] if w > 0.0 && h > 0.0 && nums.iter().all(|v| v.is_finite()) => {
                Some(Rect::new(x, y, x + w, y + h))
            }
            _ => {
                self.err(
                    root,
                    format!("viewBox `{vb}` is not four numbers with positive size"),
                    hint,
                );
                None
            }
        }
    }

    /// Handles one element; `in_anchors` when inside the anchors layer.
    fn element(&mut self, node: roxmltree::Node, in_anchors: bool) {
        let ns = node.tag_name().namespace();
        if ns.is_some_and(|n| n != SVG_NS) {
            return; // sodipodi:namedview, inkscape:*, rdf metadata...
        }
        let name = node.tag_name().name();
        match name {
            "g" => self.group(node, in_anchors),
            _ if DRAWABLE.contains(&name) => self.drawable(node, in_anchors),
            "defs" => self.defs(node),
            "metadata" | "title" | "desc" | "style" | "linearGradient" | "radialGradient" => {}
            _ => self.reject(node),
        }
    }

    fn reject(&mut self, node: roxmltree::Node) {
        let name = node.tag_name().name();
        let hint = match name {
            "text" | "tspan" | "textPath" | "flowRoot" => {
                "templates hold no text; delete it, or convert it to a path (Path ▸ Object to Path) if it is drawing"
            }
            "image" => "templates hold no bitmaps; trace it (Path ▸ Trace Bitmap) or delete it",
            "use" => "unlink the clone (Edit ▸ Clone ▸ Unlink Clone) so the drawing is a real path",
            "filter" | "mask" | "clipPath" => "styles draw the look; remove the filter/mask/clip",
            "svg" => "nested <svg> is not supported; ungroup or paste its paths into the document",
            _ => "allowed are <g>, <path>, <circle>, <ellipse>, <rect>, <line>, <polyline>, <polygon>",
        };
        self.err(node, format!("<{name}> is not allowed in a template"), hint);
    }

    fn defs(&mut self, node: roxmltree::Node) {
        for d in node.descendants().filter(|n| n.is_element()) {
            let name = d.tag_name().name();
            if d.tag_name().namespace().is_some_and(|n| n != SVG_NS) {
                continue;
            }
            if matches!(name, "filter" | "mask" | "image" | "text") {
                self.err(
                    d,
                    format!("<{name}> is not allowed in a template, not even in <defs>"),
                    "remove it (Inkscape: File ▸ Clean Up Document removes unused definitions)",
                );
            }
        }
    }

    /// Rejects `filter`, `mask` and `clip-path` given as attributes or style properties.
    fn check_effects(&mut self, node: roxmltree::Node) {
        let style = node.attribute("style").unwrap_or("");
        for prop in ["filter", "mask", "clip-path"] {
            let in_attr = node.attribute(prop).is_some_and(|v| v.trim() != "none");
            let in_style = style.split(';').any(|decl| {
                let mut kv = decl.splitn(2, ':');
                kv.next().map(str::trim) == Some(prop)
                    && kv.next().is_some_and(|v| v.trim() != "none")
            });
            if in_attr || in_style {
                let what = node
                    .attribute("id")
                    .map_or(String::new(), |i| format!(" `{i}`"));
                self.err(
                    node,
                    format!("<{}>{what} uses `{prop}`, which templates do not allow", node.tag_name().name()),
                    format!("remove the {prop} (Inkscape: Filters ▸ Remove Filters / Object ▸ Clip or Mask ▸ Release)"),
                );
            }
        }
    }

    fn is_anchor_layer(&self, node: roxmltree::Node) -> bool {
        node.attribute("id") == Some(self.layer)
            || node.attribute((INKSCAPE_NS, "label")) == Some(self.layer)
    }

    fn group(&mut self, node: roxmltree::Node, in_anchors: bool) {
        self.check_effects(node);
        let anchors = in_anchors || self.is_anchor_layer(node);
        if anchors && !in_anchors {
            if self.scan.anchors_line.is_some() {
                self.err(
                    node,
                    format!("a second anchors group `{}`", self.layer),
                    "keep one anchors layer",
                );
            }
            self.scan.anchors_line = Some(self.line(node));
        }
        self.out.push_str("<g");
        self.copy_attrs(node, &["id", "transform"]);
        self.out.push('>');
        for child in node.children().filter(|n| n.is_element()) {
            self.element(child, anchors);
        }
        self.out.push_str("</g>");
    }

    fn drawable(&mut self, node: roxmltree::Node, in_anchors: bool) {
        self.check_effects(node);
        let tag = node.tag_name().name().to_string();
        let id = node.attribute("id").map(str::to_string);
        let line = self.line(node);
        self.scan.drawables.push(Drawable {
            id,
            tag: tag.clone(),
            line,
            in_anchors,
        });
        let _ = write!(self.out, "<{tag}");
        if in_anchors && matches!(tag.as_str(), "circle" | "ellipse") {
            // Only the centre matters; a zero radius would make usvg drop the anchor.
            self.copy_attrs(node, &["id", "transform", "cx", "cy"]);
            self.out.push_str(" r=\"1\" rx=\"1\" ry=\"1\"");
        } else {
            self.copy_attrs(node, &["id"]);
            self.copy_attrs(node, GEOMETRY_ATTRS);
        }
        self.out.push_str(" fill=\"#000\" stroke=\"#000\"/>");
    }

    fn copy_attrs(&mut self, node: roxmltree::Node, names: &[&str]) {
        for &n in names {
            if let Some(v) = node.attribute(n) {
                let _ = write!(self.out, " {n}=\"{}\"", escape(v));
            }
        }
    }

    fn check_duplicate_ids(&mut self) {
        let mut seen: BTreeMap<&str, usize> = BTreeMap::new();
        let mut dups = Vec::new();
        for d in &self.scan.drawables {
            if let Some(id) = d.id.as_deref() {
                if let Some(first) = seen.insert(id, d.line) {
                    dups.push((id.to_string(), d.line, first));
                }
            }
        }
        for (id, line, first) in dups {
            self.diags.push(
                Diagnostic::error(
                    "T003",
                    self.file,
                    format!("id `{id}` is used twice (first on line {first})"),
                )
                .at_line(line)
                .with_help("every element needs its own id (Inkscape: Object ▸ Object Properties)"),
            );
        }
    }

    /// Runs usvg on the sanitised SVG and stores every path's geometry in user units.
    fn geometry(&mut self, sanitised: &str) {
        match usvg::Tree::from_str(sanitised, &usvg::Options::default()) {
            Ok(tree) => collect(tree.root(), &mut self.scan.geometry),
            Err(e) => self.diags.push(
                Diagnostic::error(
                    "T003",
                    self.file,
                    format!("the SVG geometry could not be read: {e}"),
                )
                .with_help("open and re-save the file in Inkscape"),
            ),
        }
    }
}

fn escape(v: &str) -> String {
    v.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

fn collect(group: &usvg::Group, out: &mut BTreeMap<String, BezPath>) {
    for node in group.children() {
        match node {
            usvg::Node::Group(g) => collect(g, out),
            usvg::Node::Path(p) if !p.id().is_empty() => {
                let path = to_bez(p.data(), p.abs_transform());
                out.entry(p.id().to_string()).or_insert(path);
            }
            _ => {}
        }
    }
}

/// Converts usvg path data to a kurbo path, mapped by `ts`.
/// With tiny-skia's `x' = sx·x + kx·y + tx`, `y' = ky·x + sy·y + ty`, the kurbo affine is
/// `[sx, ky, kx, sy, tx, ty]`.
pub(crate) fn to_bez(data: &usvg::tiny_skia_path::Path, ts: usvg::Transform) -> BezPath {
    use usvg::tiny_skia_path::PathSegment as S;
    let p = |q: usvg::tiny_skia_path::Point| Point::new(q.x as f64, q.y as f64);
    let mut b = BezPath::new();
    for seg in data.segments() {
        match seg {
            S::MoveTo(a) => b.move_to(p(a)),
            S::LineTo(a) => b.line_to(p(a)),
            S::QuadTo(a, c) => b.quad_to(p(a), p(c)),
            S::CubicTo(a, c, d) => b.curve_to(p(a), p(c), p(d)),
            S::Close => b.close_path(),
        }
    }
    let affine = Affine::new([ts.sx, ts.ky, ts.kx, ts.sy, ts.tx, ts.ty].map(f64::from));
    b.apply_affine(affine);
    b
}

/// Centre of a path's bounding box (the landmark of an anchor circle).
pub(crate) fn centre(path: &BezPath) -> Point {
    path.bounding_box().center()
}

/// True when the path ends with `Z` on every subpath (a closed region).
pub(crate) fn is_closed(path: &BezPath) -> bool {
    use kurbo::PathEl;
    let els = path.elements();
    let mut closed = !els.is_empty();
    for (i, el) in els.iter().enumerate() {
        if matches!(el, PathEl::MoveTo(_)) && i > 0 && !matches!(els[i - 1], PathEl::ClosePath) {
            closed = false;
        }
    }
    closed && matches!(els.last(), Some(PathEl::ClosePath))
}
