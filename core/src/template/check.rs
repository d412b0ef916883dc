//! The checks: RON metadata against the SVG drawing and the landmark scheme.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use kurbo::{Point, Rect, Shape as _};

use super::diag::Diagnostic;
use super::ron_file::{self, RawAnchors, RawStroke, RawTemplate};
use super::svg_file::{self, SvgScan};
use super::{is_region, Template, FILLS, PARTS, ROLES, RON_FILE, SVG_FILE};
use crate::error::Error;
use crate::geometry::Shape;
use crate::limits::{self, FileKind};
use crate::scheme::{Component, Scheme};
use crate::style::{Part, Stroke};

/// Default stroke width when neither the stroke nor `defaults` give one.
const DEFAULT_WIDTH: f64 = 2.0;
/// Default taper when neither the stroke nor `defaults` give one.
const DEFAULT_TAPER: f64 = 0.5;

fn names<T>(table: &[(&str, T)]) -> String {
    table.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

fn lookup<T: Copy>(table: &[(&str, T)], name: &str) -> Option<T> {
    table.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
}

/// The state of one analysis: both files' texts and the diagnostics so far.
struct Ctx {
    ron: PathBuf,
    svg: PathBuf,
    ron_text: String,
    /// Where the parts of `ron_text` are: built on first use, by the checks that run once it
    /// parsed (only a diagnostic needs a line, and the index costs a second parse).
    lines: std::cell::OnceCell<std::rc::Rc<ron_file::Lines>>,
    diags: Vec<Diagnostic>,
}

impl Ctx {
    /// An error in template.ron at `line` (`None` or 0: none known, as the line finders
    /// return).
    fn ron_err(
        &mut self,
        code: &'static str,
        line: impl Into<Option<usize>>,
        message: String,
        hint: impl Into<String>,
    ) {
        self.diags.push(
            Diagnostic::error(code, &self.ron, message)
                .at_line(line)
                .with_help(hint),
        );
    }
    /// An error in template.svg at `line` (0: none known).
    fn svg_err(
        &mut self,
        code: &'static str,
        line: usize,
        message: String,
        hint: impl Into<String>,
    ) {
        self.diags.push(
            Diagnostic::error(code, &self.svg, message)
                .at_line(line)
                .with_help(hint),
        );
    }
    /// The line index of `ron_text`, built on first use.
    fn lines(&self) -> &ron_file::Lines {
        self.lines
            .get_or_init(|| ron_file::Lines::of(&self.ron_text))
    }
    fn has_errors(&self) -> bool {
        self.diags.iter().any(Diagnostic::is_error)
    }
}

/// Reads and checks the template in `dir`: the template (when there is no error) and every
/// diagnostic found.
pub(crate) fn analyze(dir: &Path) -> (Option<Template>, Vec<Diagnostic>) {
    let mut cx = Ctx {
        ron: dir.join(RON_FILE),
        svg: dir.join(SVG_FILE),
        ron_text: String::new(),
        lines: std::cell::OnceCell::new(),
        diags: vec![],
    };
    let read = |p: &Path, kind: FileKind, cx: &mut Ctx| match limits::read_text(p, kind) {
        Ok(t) => Some(t),
        Err(Error::Parse { message, hint, .. }) => {
            let hint = if message.starts_with("there is no") {
                Some("a template folder holds template.svg and template.ron".to_string())
            } else {
                hint
            };
            cx.diags
                .push(Diagnostic::error("T001", p, message).with_help_opt(hint));
            None
        }
        Err(e) => {
            cx.diags.push(
                Diagnostic::error("T001", p, format!("cannot read the file: {e}"))
                    .with_help("a template folder holds template.svg and template.ron"),
            );
            None
        }
    };
    let ron_text = read(&cx.ron.clone(), FileKind::TemplateRon, &mut cx);
    let svg_text = read(&cx.svg.clone(), FileKind::TemplateSvg, &mut cx);
    analyze_texts(dir, ron_text, svg_text, cx)
}

/// [`analyze`] on texts already read (`None`: the file could not be read, already reported).
pub(crate) fn analyze_parsed(
    dir: &Path,
    ron_text: Option<String>,
    svg_text: Option<String>,
) -> (Option<Template>, Vec<Diagnostic>) {
    let cx = Ctx {
        ron: dir.join(RON_FILE),
        svg: dir.join(SVG_FILE),
        ron_text: String::new(),
        lines: std::cell::OnceCell::new(),
        diags: vec![],
    };
    analyze_texts(dir, ron_text, svg_text, cx)
}

fn analyze_texts(
    dir: &Path,
    ron_text: Option<String>,
    svg_text: Option<String>,
    mut cx: Ctx,
) -> (Option<Template>, Vec<Diagnostic>) {
    cx.ron_text = ron_text.unwrap_or_default();
    let raw = if cx.diags.iter().any(|d| d.file == cx.ron) {
        None
    } else {
        ron_file::reset_duplicates();
        match crate::ron_text::parse::<RawTemplate>(
            &cx.ron_text,
            &cx.ron,
            "compare with templates/ava/template.ron and templates/README.md",
        ) {
            Ok(mut r) => {
                r.duplicates = ron_file::take_duplicates();
                Some(r)
            }
            Err(Error::Parse {
                line,
                message,
                hint,
                ..
            }) => {
                cx.ron_err(
                    "T002",
                    line,
                    format!("template.ron: {message}"),
                    hint.unwrap_or_default(),
                );
                None
            }
            Err(e) => {
                cx.ron_err(
                    "T002",
                    0,
                    format!("template.ron: {e}"),
                    "compare with templates/ava/template.ron and templates/README.md",
                );
                None
            }
        }
    };
    let layer = match raw.as_ref().map(|r| &r.anchors) {
        Some(RawAnchors::Layer(l)) => l.clone(),
        _ => "anchors".to_string(),
    };
    let scan = svg_text.map(|t| {
        let (scan, d) = svg_file::scan(&t, &cx.svg, &layer);
        cx.diags.extend(d);
        scan
    });
    let template = match (raw, scan) {
        (Some(raw), Some(scan)) => build(dir, &raw, &scan, &mut cx),
        _ => None,
    };
    let template = if cx.has_errors() { None } else { template };
    (template, cx.diags)
}

fn build(dir: &Path, raw: &RawTemplate, scan: &SvgScan, cx: &mut Ctx) -> Option<Template> {
    check_name(dir, raw, cx);
    let scheme = resolve_scheme(dir, raw, cx);
    let betas = check_betas(raw, cx);
    let anchors = scheme
        .as_ref()
        .and_then(|s| anchors(raw, scan, s, cx))
        .and_then(|a| sane_anchors(raw, scan, scheme.as_ref()?, a, cx));
    let strokes = strokes(raw, scan, cx);
    check_unlisted(raw, scan, cx);
    for id in &raw.duplicates {
        let line = cx.lines().second_stroke(id);
        cx.ron_err(
            "T015",
            line,
            format!("stroke `{id}` is listed twice"),
            "keep one entry per SVG id",
        );
    }
    if let (Some(scheme), Some(a)) = (&scheme, &anchors) {
        anchor_geometry(raw, scan, scheme, a, cx);
    }
    let kind = check_kind(raw, cx);
    if let Some(scheme) = &scheme {
        // A part draws a few components only: missing ones are expected.
        if kind == "template" {
            warn_components(scheme, &strokes, cx);
        }
        if let Some(a) = &anchors {
            warn_far(scheme, a, &strokes, cx);
        }
    }
    Some(Template {
        name: raw.name.clone(),
        description: raw.description.clone(),
        dir: dir.to_path_buf(),
        scheme: raw.scheme.clone(),
        tags: raw.tags.clone(),
        kind,
        view_box: scan.view_box?,
        anchors: anchors?,
        strokes,
        palette: raw.palette.resolve(),
        betas,
    })
}

/// The kind (`template` when absent); an unknown kind is an error.
fn check_kind(raw: &RawTemplate, cx: &mut Ctx) -> String {
    let kind = raw.kind.clone().unwrap_or_else(|| "template".to_string());
    if kind != "template" && !super::PART_KINDS.contains(&kind.as_str()) {
        let line = cx.lines().field("kind");
        cx.ron_err(
            "T026",
            line,
            format!("unknown kind `{kind}`"),
            format!(
                "kinds are template (a whole character) or a part: {}",
                super::PART_KINDS.join(", ")
            ),
        );
    }
    kind
}

fn check_name(dir: &Path, raw: &RawTemplate, cx: &mut Ctx) {
    let folder = dir
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    // `dir` may be `.` or end in `..`: compare with the canonical folder name then.
    let folder = match folder.as_str() {
        "" | "." | ".." => dir
            .canonicalize()
            .ok()
            .and_then(|d| d.file_name().map(|f| f.to_string_lossy().into_owned()))
            .unwrap_or(folder),
        _ => folder,
    };
    if raw.name != folder {
        let line = cx.lines().field("name");
        cx.ron_err(
            "T004",
            line,
            format!(
                "name `{}` differs from the folder name `{folder}`",
                raw.name
            ),
            format!("write name: \"{folder}\", or rename the folder"),
        );
    }
}

/// The template's scheme: a builtin name, or a scheme file inside the template's folder
/// (nothing else: a template is shared, and must not read other files of the machine).
fn resolve_scheme(dir: &Path, raw: &RawTemplate, cx: &mut Ctx) -> Option<Scheme> {
    let s = &raw.scheme;
    let line = cx.lines().field("scheme");
    let hint = format!(
        "write a builtin scheme ({}) or the name of a scheme .ron file in the template's folder",
        Scheme::BUILTIN.join(", ")
    );
    if Scheme::BUILTIN.contains(&s.as_str()) {
        return match Scheme::builtin(s) {
            Ok(scheme) => Some(scheme),
            Err(e) => {
                cx.ron_err(
                    "T005",
                    line,
                    format!("scheme `{s}` cannot be used: {e}"),
                    hint,
                );
                None
            }
        };
    }
    let rel = Path::new(s);
    let plain = !s.is_empty()
        && rel
            .components()
            .all(|c| matches!(c, std::path::Component::Normal(_)));
    let inside = plain
        && match (dir.join(rel).canonicalize(), dir.canonicalize()) {
            (Ok(file), Ok(folder)) => file.starts_with(&folder),
            _ => false, // no such file
        };
    if !inside {
        cx.ron_err(
            "T005",
            line,
            format!(
                "scheme `{s}` is neither a builtin scheme nor a file inside the template's folder"
            ),
            hint,
        );
        return None;
    }
    match Scheme::load(&dir.join(rel)) {
        Ok(scheme) => Some(scheme),
        Err(Error::Parse {
            file,
            line: l,
            message,
            hint: h,
        }) => {
            // The scheme file's own error, at its own file and line.
            cx.diags.push(
                Diagnostic::error("T005", file, message)
                    .at_line(l)
                    .with_help_opt(h),
            );
            None
        }
        Err(e) => {
            cx.ron_err(
                "T005",
                line,
                format!("scheme `{s}` cannot be used: {e}"),
                hint,
            );
            None
        }
    }
}

fn check_betas(raw: &RawTemplate, cx: &mut Ctx) -> BTreeMap<Component, f64> {
    let mut out = BTreeMap::new();
    for (name, &beta) in &raw.betas {
        let line = cx.lines().beta(&name.0);
        match Component::from_name(&name.0) {
            Some(c) if beta.is_finite() && beta >= 0.0 => {
                out.insert(c, beta);
            }
            Some(c) => cx.ron_err(
                "T006",
                line,
                format!("beta of `{c}` is {beta}"),
                "TPS smoothing β must be a finite number ≥ 0",
            ),
            None => cx.ron_err(
                "T006",
                line,
                format!("betas names unknown component `{}`", name.0),
                format!(
                    "components are {}",
                    Component::ALL.map(|c| c.name()).join(", ")
                ),
            ),
        }
    }
    out
}

/// The anchors as a shape of the scheme's size, or `None` after reporting what is wrong.
fn anchors(raw: &RawTemplate, scan: &SvgScan, scheme: &Scheme, cx: &mut Ctx) -> Option<Shape> {
    let n = scheme.size;
    let digits = (n.saturating_sub(1)).to_string().len().max(2);
    let name = |i: usize| format!("lm{i:0digits$}");
    match &raw.anchors {
        RawAnchors::Points(pts) => {
            let line = cx.lines().field("anchors");
            if pts.len() != n {
                cx.ron_err(
                    "T007",
                    line,
                    format!(
                        "anchors: Points has {} points, scheme `{}` needs {n}",
                        pts.len(),
                        scheme.name
                    ),
                    "give one (x, y) per landmark, in scheme order",
                );
                return None;
            }
            if let Some(i) = pts
                .iter()
                .position(|p| !(p.0.is_finite() && p.1.is_finite()))
            {
                cx.ron_err(
                    "T007",
                    line,
                    format!("anchor {i} is not finite"),
                    "write finite numbers of SVG units",
                );
                return None;
            }
            Some(Shape::new(
                pts.iter().map(|&(x, y)| Point::new(x, y)).collect(),
            ))
        }
        RawAnchors::Layer(layer) => {
            let Some(layer_line) = scan.anchors_line else {
                cx.svg_err("T007", 
                    0,
                    format!("there is no anchors group `{layer}`"),
                    format!("add a layer <g inkscape:groupmode=\"layer\" inkscape:label=\"{layer}\" id=\"{layer}\"> with circles {}..{}", name(0), name(n - 1)),
                );
                return None;
            };
            let mut pts: Vec<Option<Point>> = vec![None; n];
            let mut ok = true;
            for d in scan.drawables.iter().filter(|d| d.in_anchors) {
                let id = d.id.clone().unwrap_or_default();
                let index = id
                    .strip_prefix("lm")
                    .filter(|r| r.len() == digits)
                    .and_then(|r| r.parse::<usize>().ok())
                    .filter(|&i| i < n);
                let Some(i) = index else {
                    cx.svg_err("T007", d.line, format!("<{}> `{id}` in the anchors layer is not an anchor", d.tag), format!("anchors are circles with ids {}..{}; move other drawing out of the layer", name(0), name(n - 1)));
                    ok = false;
                    continue;
                };
                let Some(p) = scan.geometry.get(&id).map(svg_file::centre) else {
                    cx.svg_err(
                        "T007",
                        d.line,
                        format!("anchor `{id}` has no geometry"),
                        "make it a circle with cx, cy and r",
                    );
                    ok = false;
                    continue;
                };
                if !(p.x.is_finite() && p.y.is_finite()) {
                    cx.svg_err(
                        "T007",
                        d.line,
                        format!("anchor `{id}` is not at a finite position"),
                        "give its cx and cy as plain numbers",
                    );
                    ok = false;
                } else if pts[i].is_some() {
                    cx.svg_err(
                        "T007",
                        d.line,
                        format!("anchor `{id}` appears twice"),
                        "delete the duplicate circle",
                    );
                    ok = false;
                } else {
                    pts[i] = Some(p);
                }
            }
            let missing: Vec<String> = (0..n).filter(|&i| pts[i].is_none()).map(name).collect();
            if !missing.is_empty() {
                cx.svg_err("T007", 
                    layer_line,
                    format!("the anchors layer lacks {} of {n} anchors: {}", missing.len(), missing.join(", ")),
                    format!("add a small circle with id `{}` at that landmark (iBUG order, see templates/README.md)", missing[0]),
                );
                return None;
            }
            ok.then(|| Shape::new(pts.into_iter().flatten().collect()))
        }
    }
}

/// The anchors' geometry, checked like a face: a template drawn mirrored, upside down or with
/// anchors on top of each other would draw a collapsed character.
fn sane_anchors(
    raw: &RawTemplate,
    scan: &SvgScan,
    scheme: &Scheme,
    anchors: Shape,
    cx: &mut Ctx,
) -> Option<Shape> {
    let problem = match scheme.check_face(&anchors) {
        Ok(())
            if anchors
                .bounds()
                .is_some_and(|b| within_view(b, scan.view_box)) =>
        {
            return Some(anchors)
        }
        Ok(()) => {
            "the anchors lie far outside the drawing (check the layer's transform)".to_string()
        }
        Err(p) => format!("the anchors are not a usable face: {p}"),
    };
    let hint = "the anchors mark the character's landmarks in iBUG order: lm36-lm41 (the character's right eye) on the image's left, the mouth below the eyes; see templates/README.md";
    match &raw.anchors {
        RawAnchors::Points(_) => {
            let line = cx.lines().field("anchors");
            cx.ron_err("T008", line, problem, hint);
        }
        RawAnchors::Layer(_) => cx.svg_err("T008", scan.anchors_line.unwrap_or(0), problem, hint),
    }
    None
}

/// Checks every `strokes` entry and builds the strokes, sorted by (order, SVG order).
fn strokes(raw: &RawTemplate, scan: &SvgScan, cx: &mut Ctx) -> Vec<Stroke> {
    let dw = raw.defaults.width.unwrap_or(DEFAULT_WIDTH);
    let dt = raw.defaults.taper.unwrap_or(DEFAULT_TAPER);
    let dl = cx.lines().field("defaults");
    if !(dw.is_finite() && dw > 0.0) {
        cx.ron_err(
            "T011",
            dl,
            format!("default width {dw} is not > 0"),
            "widths are in SVG units, e.g. 2.0",
        );
    }
    if !(0.0..=1.0).contains(&dt) {
        cx.ron_err(
            "T011",
            dl,
            format!("default taper {dt} is outside [0, 1]"),
            "0 = constant width, 1 = pointed ends",
        );
    }
    // The first element with each id, and its document order (one map: linear overall).
    let mut by_id: BTreeMap<&str, (usize, &svg_file::Drawable)> = BTreeMap::new();
    for (i, d) in scan.drawables.iter().enumerate() {
        if let Some(id) = d.id.as_deref() {
            by_id.entry(id).or_insert((i, d));
        }
    }
    let mut out: Vec<(usize, Stroke)> = Vec::new();
    for (id, rs) in &raw.strokes {
        let found = by_id.get(id.as_str()).copied();
        if let Some(s) = stroke(id, rs, dw, dt, scan, found.map(|f| f.1), cx) {
            out.push((found.map_or(usize::MAX, |f| f.0), s));
        }
    }
    out.sort_by_key(|(doc, s)| (s.order, *doc));
    out.into_iter().map(|(_, s)| s).collect()
}

fn stroke(
    id: &str,
    rs: &RawStroke,
    dw: f64,
    dt: f64,
    scan: &SvgScan,
    in_svg: Option<&svg_file::Drawable>,
    cx: &mut Ctx,
) -> Option<Stroke> {
    let line = |cx: &Ctx, field: &str| cx.lines().stroke_field(id, field);
    let part = lookup(PARTS, &rs.part.0);
    if part.is_none() {
        let l = line(cx, "part");
        cx.ron_err(
            "T009",
            l,
            format!("stroke `{id}` names unknown part `{}`", rs.part.0),
            format!("parts are {}", names(PARTS)),
        );
    }
    let role = lookup(ROLES, &rs.role.0);
    if role.is_none() {
        let l = line(cx, "role");
        cx.ron_err(
            "T009",
            l,
            format!("stroke `{id}` names unknown role `{}`", rs.role.0),
            format!("roles are {}", names(ROLES)),
        );
    }
    let fill = match &rs.fill {
        Some(f) => {
            let class = lookup(FILLS, &f.0);
            if class.is_none() {
                let l = line(cx, "fill");
                cx.ron_err(
                    "T009",
                    l,
                    format!("stroke `{id}` names unknown fill class `{}`", f.0),
                    format!("fill classes are {}", names(FILLS)),
                );
            }
            class
        }
        None => None,
    };
    if role.is_some_and(is_region) && rs.fill.is_none() {
        let l = line(cx, "role");
        cx.ron_err(
            "T010",
            l,
            format!(
                "stroke `{id}` is a region (role `{}`) without a fill class",
                rs.role.0
            ),
            "add e.g. fill: Some(skin)",
        );
    }
    if rs.order.is_none() {
        let l = line(cx, "part");
        cx.ron_err(
            "T010",
            l,
            format!("stroke `{id}` has no order"),
            "add order: N (lower draws first; see templates/README.md)",
        );
    }
    let width = rs.width.unwrap_or(dw);
    if !(width.is_finite() && width > 0.0) {
        let l = line(cx, "width");
        cx.ron_err(
            "T011",
            l,
            format!("stroke `{id}` has width {width}, which is not > 0"),
            "widths are in SVG units, e.g. 2.0",
        );
    }
    let taper = rs.taper.unwrap_or(dt);
    if !(0.0..=1.0).contains(&taper) {
        let l = line(cx, "taper");
        cx.ron_err(
            "T011",
            l,
            format!("stroke `{id}` has taper {taper}, outside [0, 1]"),
            "0 = constant width, 1 = pointed ends",
        );
    }
    let path = match in_svg {
        None => {
            let l = cx.lines().stroke(id);
            cx.ron_err(
                "T012",
                l,
                format!("stroke `{id}` is not an element of template.svg"),
                "check the spelling against the SVG ids (Inkscape: Edit ▸ XML Editor)",
            );
            return None;
        }
        Some(d) if d.in_anchors => {
            let l = cx.lines().stroke(id);
            cx.ron_err(
                "T012",
                l,
                format!("stroke `{id}` is inside the anchors layer"),
                "anchors are never drawn; move the path out of the layer",
            );
            return None;
        }
        Some(d) => match scan.geometry.get(id) {
            Some(p) if !within_view(p.bounding_box(), scan.view_box) => {
                cx.svg_err("T013", 
                    d.line,
                    format!(
                        "<{}> `{id}` lies far outside the drawing (its transforms move or scale it off the page, e.g. scale(1e38))",
                        d.tag
                    ),
                    "check its transform and those of its groups (Inkscape: Object ▸ Transform); Object ▸ Ungroup and re-save bakes them in",
                );
                return None;
            }
            Some(p) if single_point(p) => {
                cx.svg_err(
                    "T012",
                    d.line,
                    format!(
                        "<{}> `{id}` is a single point (a one-point curve): it has nothing to draw",
                        d.tag
                    ),
                    "give the path at least two distinct points (a line or curve), or delete it and its template.ron entry",
                );
                return None;
            }
            Some(p) => p.clone(),
            None => {
                cx.svg_err(
                    "T012",
                    d.line,
                    format!("<{}> `{id}` has no drawable geometry", d.tag),
                    "give it a non-empty shape",
                );
                return None;
            }
        },
    };
    let closed = rs.closed.unwrap_or_else(|| svg_file::is_closed(&path));
    if role.is_some_and(is_region) && !closed {
        let l = line(cx, "role");
        cx.ron_err(
            "T010",
            l,
            format!(
                "stroke `{id}` is a region (role `{}`) but its path is open",
                rs.role.0
            ),
            "close the path in Inkscape (end it with Z), or add closed: true",
        );
    }
    Some(Stroke {
        id: id.to_string(),
        path,
        part: part?,
        role: role?,
        order: rs.order?,
        width,
        taper,
        closed,
        fill,
        passes: rs.passes.clone(),
        clip: None,
    })
}

fn check_unlisted(raw: &RawTemplate, scan: &SvgScan, cx: &mut Ctx) {
    for d in scan.drawables.iter().filter(|d| !d.in_anchors) {
        match &d.id {
            None => cx.svg_err("T014", d.line, format!("<{}> has no id", d.tag), "give every path an id (Inkscape: Object ▸ Object Properties) and list it in template.ron"),
            Some(id) if !raw.strokes.contains_key(id) => cx.svg_err("T014", 
                d.line,
                format!("<{}> `{id}` is not listed in template.ron strokes", d.tag),
                format!("add \"{id}\": (part: ..., role: ..., order: ...) to strokes, or delete the element"),
            ),
            Some(_) => {}
        }
    }
}

fn warn_components(scheme: &Scheme, strokes: &[Stroke], cx: &mut Ctx) {
    let covered: BTreeSet<Component> = strokes.iter().filter_map(|s| s.part.component()).collect();
    let line = cx.lines().field("strokes");
    for c in Component::ALL {
        if !covered.contains(&c) && !scheme.indices(c).is_empty() {
            cx.diags.push(
                Diagnostic::warning("T016", &cx.ron, format!("component `{c}` has no stroke"))
                    .at_line(line)
                    .with_help(format!("draw it and list it with part: {c}")),
            );
        }
    }
}

/// Warns about strokes whose bounding box, grown by 0.4 × the interocular distance, misses
/// the bounding box of their component's anchors.
fn warn_far(scheme: &Scheme, anchors: &Shape, strokes: &[Stroke], cx: &mut Ctx) {
    let margin = 0.4 * scheme.interocular(anchors);
    for s in strokes {
        let Some(c) = s.part.component() else {
            continue;
        };
        let pts = anchors.subset(&scheme.indices(c)).points;
        let Some(first) = pts.first() else { continue };
        let abox = pts
            .iter()
            .fold(Rect::from_points(*first, *first), |r, p| r.union_pt(*p));
        let sbox = s.path.bounding_box().inflate(margin, margin);
        if sbox.intersect(abox).area() <= 0.0 && !overlaps_degenerate(sbox, abox) {
            let line = cx.lines().stroke(&s.id);
            cx.diags.push(
                Diagnostic::warning(
                    "T017",
                    &cx.ron,
                    format!(
                        "stroke `{}` (part {}) lies far from the `{c}` anchors",
                        s.id,
                        part_name(s.part)
                    ),
                )
                .at_line(line)
                .with_help("check its part, or move the drawing onto its landmarks"),
            );
        }
    }
}

/// True when `b` is finite and inside the viewBox grown by four times its size on every
/// side (artists draw hair or a neck beyond the page, never kilometres beyond it).
fn within_view(b: Rect, view: Option<Rect>) -> bool {
    let finite = [b.x0, b.y0, b.x1, b.y1].iter().all(|v| v.is_finite());
    let Some(v) = view else {
        return finite;
    };
    let m = 4.0 * v.width().max(v.height());
    finite && v.inflate(m, m).contains_rect(b)
}

/// True when every point of `path` (ends and control points) is the same: a one-point curve,
/// which warps to nothing and gives strokes no direction.
fn single_point(path: &kurbo::BezPath) -> bool {
    use kurbo::PathEl;
    let mut first: Option<Point> = None;
    for el in path.elements() {
        let z = Point::ZERO;
        let (pts, n) = match *el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => ([p, z, z], 1),
            PathEl::QuadTo(a, b) => ([a, b, z], 2),
            PathEl::CurveTo(a, b, c) => ([a, b, c], 3),
            PathEl::ClosePath => ([z, z, z], 0),
        };
        for &p in &pts[..n] {
            match first {
                None => first = Some(p),
                Some(f) if f != p => return false,
                Some(_) => {}
            }
        }
    }
    true
}

/// Overlap test that also accepts zero-height/width anchor boxes (a straight row of points).
fn overlaps_degenerate(a: Rect, b: Rect) -> bool {
    a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1
}

fn part_name(p: Part) -> &'static str {
    PARTS.iter().find(|(_, q)| *q == p).map_or("?", |(n, _)| n)
}

/// Condition number (2-norm) of the fitting TPS system above which the anchors are reported
/// (T021): the explicit inverse the TPS uses keeps about `16 − log10(cond)` digits, and the
/// TPS refuses a solve whose residual exceeds 1e-7.
pub(crate) const MAX_CONDITION: f64 = 1e6;
/// Anchors closer than this (× the outer-eye-corner distance) coincide (T020).
const COINCIDE: f64 = 1e-4;
/// A segment between consecutive anchors whose direction is more than this far from the mean
/// face's (cosine below it) runs backwards (T022).
const BACKWARDS_COS: f64 = -0.5;

/// The condition number of the TPS system `[[K, P], [Pᵀ, 0]]` (β = 0, as the template fit
/// uses) for `points`, in the TPS's normalised frame; `None` when it cannot be computed.
pub(crate) fn tps_condition(points: &[Point]) -> Option<f64> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let c = crate::geometry::centroid(points);
    let rms = (points.iter().map(|p| (*p - c).hypot2()).sum::<f64>() / n as f64).sqrt();
    if !(rms > 0.0 && rms.is_finite()) {
        return None;
    }
    let norm: Vec<Point> = points.iter().map(|p| ((*p - c) / rms).to_point()).collect();
    let l = crate::tps::system_matrix(&norm, &vec![0.0; n]);
    let sv = l.svd(false, false).singular_values;
    let (max, min) = sv
        .iter()
        .fold((0.0f64, f64::INFINITY), |(a, b), &v| (a.max(v), b.min(v)));
    Some(if min > 0.0 { max / min } else { f64::INFINITY })
}

/// Rules on the anchors as a drawing of the scheme's face: anchors outside the viewBox
/// (T023), coincident anchors (T020), an ill-conditioned fitting TPS (T021), and anchors
/// numbered in the wrong order against the scheme's mean face (T022: a curve running
/// backwards, two neighbours swapped, left and right components swapped).
fn anchor_geometry(raw: &RawTemplate, scan: &SvgScan, scheme: &Scheme, a: &Shape, cx: &mut Ctx) {
    let n = a.len();
    let digits = (n.saturating_sub(1)).to_string().len().max(2);
    let name = |i: usize| format!("lm{i:0digits$}");
    // Where each anchor is written: its circle in the SVG, or the RON `anchors` list.
    let (file, lines): (PathBuf, Vec<usize>) = match &raw.anchors {
        RawAnchors::Layer(_) => {
            let mut l = vec![scan.anchors_line.unwrap_or(0); n];
            for d in scan.drawables.iter().filter(|d| d.in_anchors) {
                if let Some(i) =
                    d.id.as_deref()
                        .and_then(|id| id.strip_prefix("lm"))
                        .and_then(|r| r.parse::<usize>().ok())
                        .filter(|&i| i < n)
                {
                    l[i] = d.line;
                }
            }
            (cx.svg.clone(), l)
        }
        RawAnchors::Points(_) => (cx.ron.clone(), vec![cx.lines().field("anchors"); n]),
    };
    let push = |cx: &mut Ctx, code: &'static str, i: usize, message: String, help: &str| {
        cx.diags.push(
            Diagnostic::error(code, &file, message)
                .at_line(lines[i])
                .with_help(help),
        );
    };
    let io = scheme.interocular(a).max(1e-12);
    // T023: outside the viewBox.
    if let Some(vb) = scan.view_box {
        let tol = 1e-9 * vb.width().max(vb.height());
        for (i, p) in a.points.iter().enumerate() {
            if p.x < vb.x0 - tol || p.x > vb.x1 + tol || p.y < vb.y0 - tol || p.y > vb.y1 + tol {
                push(
                    cx,
                    "T023",
                    i,
                    format!(
                        "anchor `{}` at ({:.1}, {:.1}) lies outside the drawing (viewBox {} {} {} {})",
                        name(i),
                        p.x,
                        p.y,
                        vb.x0,
                        vb.y0,
                        vb.width(),
                        vb.height()
                    ),
                    "move it onto its landmark in the drawing (check the anchors layer's transform)",
                );
            }
        }
    }
    // T020: coincident anchors; T021: the fitting TPS's condition number.
    let mut closest: Option<(f64, usize, usize)> = None;
    let mut coincide = false;
    for i in 0..n {
        for j in i + 1..n {
            let d = a.points[i].distance(a.points[j]);
            if closest.is_none_or(|c| d < c.0) {
                closest = Some((d, i, j));
            }
            if d < COINCIDE * io {
                coincide = true;
                push(
                    cx,
                    "T020",
                    j,
                    format!(
                        "anchors `{}` and `{}` coincide ({d:.3} units apart)",
                        name(i),
                        name(j)
                    ),
                    "every landmark needs its own place: move one of them onto its landmark",
                );
            }
        }
    }
    if !coincide {
        if let (Some(cond), Some((d, i, j))) = (tps_condition(&a.points), closest) {
            if cond.is_nan() || cond > MAX_CONDITION {
                push(
                    cx,
                    "T021",
                    j,
                    format!(
                        "the anchors make an ill-conditioned TPS system (condition number {cond:.1e}, limit {MAX_CONDITION:.0e}); the closest are `{}` and `{}`, {d:.3} units apart ({:.2} % of the eye distance)",
                        name(i),
                        name(j),
                        100.0 * d / io
                    ),
                    "spread the anchors to their landmarks: anchors almost on top of each other, or rows of anchors on one line, make the warp unstable",
                );
            }
        }
    }
    // T022: order against the scheme's mean face, aligned onto the anchors by a similarity.
    let mean = scheme.mean_positions();
    let known: Vec<usize> = (0..n.min(mean.len()))
        .filter(|&i| mean[i].is_some())
        .collect();
    if known.len() < 3 {
        return;
    }
    let from: Vec<Point> = known.iter().filter_map(|&i| mean[i]).collect();
    let to: Vec<Point> = known.iter().map(|&i| a.points[i]).collect();
    let sim = crate::procrustes::align(&from, &to);
    let m: Vec<Option<Point>> = mean.iter().map(|p| p.map(|p| sim.apply(p))).collect();
    let cos = |i: usize, j: usize| -> Option<f64> {
        let (mi, mj) = (m[i]?, m[j]?);
        let (da, dm) = (a.points[j] - a.points[i], mj - mi);
        let l = da.hypot() * dm.hypot();
        (l > 1e-12 * io * io).then(|| da.dot(dm) / l)
    };
    // Mirror pairs pointing the wrong way: within a component, the curve is numbered from the
    // wrong side (a jaw or a lip running backwards); across components, left and right are
    // swapped (the brows' ids exchanged).
    let owner = |i: usize| {
        scheme
            .components
            .iter()
            .find(|d| d.indices().contains(&i))
            .map(|d| d.component)
    };
    let mut reversed_curve = BTreeSet::new();
    for def in &scheme.components {
        let c = def.component;
        let pairs: Vec<(usize, usize)> = scheme
            .mirror
            .iter()
            .copied()
            .filter(|&(i, j)| i != j && owner(i) == Some(c) && owner(j) == Some(c))
            .filter(|&(i, j)| cos(i, j).is_some())
            .collect();
        let back = pairs
            .iter()
            .filter(|&&(i, j)| cos(i, j).is_some_and(|v| v < BACKWARDS_COS))
            .count();
        if back > 0 && 2 * back >= pairs.len() {
            reversed_curve.insert(c);
            let (i, j) = pairs[0];
            push(
                cx,
                "T022",
                i,
                format!(
                    "the `{c}` anchors run backwards: `{}` is on the side where `{}` belongs (left and right are swapped)",
                    name(i),
                    name(j)
                ),
                "number the curve from the other end (iBUG order: the jaw starts on the image's left; left and right are the character's own, see templates/README.md)",
            );
        }
    }
    let mut swapped = BTreeSet::new();
    for &(i, j) in &scheme.mirror {
        let (Some(ci), Some(cj)) = (owner(i), owner(j)) else {
            continue;
        };
        if ci == cj || reversed_curve.contains(&ci) || reversed_curve.contains(&cj) {
            continue;
        }
        if cos(i, j).is_some_and(|c| c < BACKWARDS_COS) && swapped.insert((ci.min(cj), ci.max(cj)))
        {
            push(
                cx,
                "T022",
                i,
                format!(
                    "the `{ci}` and `{cj}` anchors are swapped: `{}` is on the side where `{}` belongs (left and right)",
                    name(i),
                    name(j)
                ),
                "left and right are the character's own: `_l` parts are on the image's right (see templates/README.md)",
            );
        }
    }
    for &(ci, cj) in &swapped {
        reversed_curve.insert(ci);
        reversed_curve.insert(cj);
    }
    for def in &scheme.components {
        if reversed_curve.contains(&def.component) {
            continue;
        }
        for curve in &def.curves {
            let p = &curve.points;
            let mut segs: Vec<(usize, usize)> = p.windows(2).map(|w| (w[0], w[1])).collect();
            if curve.closed && p.len() >= 3 {
                segs.push((p[p.len() - 1], p[0]));
            }
            let back: Vec<(usize, usize)> = segs
                .iter()
                .copied()
                .filter(|&(i, j)| cos(i, j).is_some_and(|c| c < BACKWARDS_COS))
                .collect();
            let judged = segs.iter().filter(|&&(i, j)| cos(i, j).is_some()).count();
            // A closed curve numbered the other way round keeps most segment directions of a
            // flat eye or mouth, but not the sign of its area.
            if curve.closed && p.iter().all(|&i| m[i].is_some()) && p.len() >= 3 {
                let area = |pts: &[Point]| {
                    (0..pts.len())
                        .map(|k| pts[k].to_vec2().cross(pts[(k + 1) % pts.len()].to_vec2()))
                        .sum::<f64>()
                        / 2.0
                };
                let am = area(&p.iter().filter_map(|&i| m[i]).collect::<Vec<_>>());
                let aa = area(&p.iter().map(|&i| a.points[i]).collect::<Vec<_>>());
                if am * aa < 0.0 && aa.abs() > 0.2 * am.abs() {
                    reversed_curve.insert(def.component);
                    push(
                        cx,
                        "T022",
                        p[0],
                        format!(
                            "the `{}` anchors `{}`…`{}` run the wrong way round",
                            def.component,
                            name(p[0]),
                            name(p[p.len() - 1])
                        ),
                        "number the closed curve the other way round (iBUG order: clockwise on the image from the corner on the image's left; see templates/README.md)",
                    );
                    continue;
                }
            }
            if back.is_empty() {
                continue;
            }
            if back.len() >= 2 && 2 * back.len() >= judged {
                reversed_curve.insert(def.component);
                push(
                    cx,
                    "T022",
                    p[0],
                    format!(
                        "the `{}` anchors `{}`…`{}` run backwards",
                        def.component,
                        name(p[0]),
                        name(p[p.len() - 1])
                    ),
                    "number the curve the other way round (iBUG order: the jaw from the image's left, the lids clockwise from the outer corner on the image's left side; see templates/README.md)",
                );
            } else {
                for (i, j) in back {
                    push(
                        cx,
                        "T022",
                        i,
                        format!(
                            "anchors `{}` and `{}` of `{}` are in the wrong order (swapped)",
                            name(i),
                            name(j),
                            def.component
                        ),
                        "swap their ids (Inkscape: Object ▸ Object Properties)",
                    );
                }
            }
        }
    }
}
