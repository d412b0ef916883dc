//! Template loader tests: the reference template `ava`, every diagnostic with its line, and
//! the geometry (transforms applied, user units).

use std::path::{Path, PathBuf};

use facetoon_core::style::{FillClass, Part, Role};
use facetoon_core::template::{self, is_region, Diagnostic, Severity, Template};
use facetoon_core::{Error, Scheme};
use kurbo::{PathEl, Point};

fn ava_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../templates/ava"))
}

#[test]
fn ava_loads_with_sensible_geometry() {
    let t = Template::load(&ava_dir()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.name, "ava");
    assert_eq!(t.scheme, "ibug68");
    assert_eq!((t.view_box.width(), t.view_box.height()), (512.0, 640.0));
    assert_eq!(t.anchors.len(), 68);
    // Strokes are sorted by order.
    assert!(t.strokes.windows(2).all(|w| w[0].order <= w[1].order));
    // Regions are closed and have a fill class; widths and tapers are in range.
    for s in &t.strokes {
        assert!(s.width > 0.0 && (0.0..=1.0).contains(&s.taper), "{}", s.id);
        if is_region(s.role) {
            assert!(s.closed && s.fill.is_some(), "{}", s.id);
        }
    }
    // Proportions: outer eye corners ~130 apart, face ~260 wide, left/right mirror-symmetric.
    let scheme = Scheme::ibug68();
    let io = scheme.interocular(&t.anchors);
    assert!((120.0..150.0).contains(&io), "interocular {io}");
    let face = t.anchors.points[0].distance(t.anchors.points[16]);
    assert!((240.0..280.0).contains(&face), "face width {face}");
    for &(i, j) in &scheme.mirror {
        let (p, q) = (t.anchors.points[i], t.anchors.points[j]);
        assert!(
            (p.x + q.x - 512.0).abs() < 1e-6 && (p.y - q.y).abs() < 1e-6,
            "mirror {i} {j}"
        );
    }
    // Every component has strokes; the upper lid of eye_l passes through 42..45.
    for part in [
        Part::EyeL,
        Part::EyeR,
        Part::BrowL,
        Part::BrowR,
        Part::Nose,
        Part::Mouth,
        Part::Contour,
    ] {
        assert!(t.strokes_of(part).count() > 0, "{part:?}");
    }
    let lid = t.stroke("eye_l_upper").expect("eye_l_upper");
    for i in 42..=45 {
        let a = t.anchors.points[i];
        let near = lid
            .path
            .elements()
            .iter()
            .any(|el| end(el).is_some_and(|p| p.distance(a) < 1e-3));
        assert!(near, "upper lid misses lm{i}");
    }
    // The sclera of eye_r lies around its landmarks 36..41 (image left).
    let sclera = t.stroke("sclera_r").unwrap();
    assert_eq!(
        (sclera.part, sclera.role, sclera.fill),
        (Part::EyeR, Role::Fill, Some(FillClass::Sclera))
    );
    let b = kurbo::Shape::bounding_box(&sclera.path);
    assert!(b.x1 < 256.0 && b.contains(t.anchors.points[38]));
}

fn end(el: &PathEl) -> Option<Point> {
    match *el {
        PathEl::MoveTo(p) | PathEl::LineTo(p) | PathEl::QuadTo(_, p) | PathEl::CurveTo(_, _, p) => {
            Some(p)
        }
        PathEl::ClosePath => None,
    }
}

#[test]
fn ava_lints_clean() {
    let diags = template::lint(&ava_dir());
    assert!(
        diags.is_empty(),
        "{}",
        diags
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn load_all_finds_ava_sorted() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../templates"));
    let all = template::load_all(&root).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = all.iter().map(|t| t.name.as_str()).collect();
    assert!(names.contains(&"ava"), "{names:?}");
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(names, sorted);
}

// ------------------------------------------------------------------ small synthetic templates

/// A minimal valid template as lines, so tests know each element's line.
struct Mini {
    svg: Vec<String>,
    ron: Vec<String>,
}

impl Mini {
    fn new() -> Mini {
        let mut svg = vec![
            r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 512 640">"#.to_string(),
            r#"  <path id="face" d="M 100,100 L 400,100 L 400,500 L 100,500 Z"/>"#.to_string(),
            r#"  <path id="nose_line" d="M 250,300 L 260,360"/>"#.to_string(),
            r#"  <g inkscape:groupmode="layer" inkscape:label="anchors" id="anchors">"#.to_string(),
        ];
        // The anchors are the sample face's landmarks, rounded to whole units (a face the
        // right way up: mirrored, collinear or upside-down anchors are errors).
        for i in 0..68 {
            let (x, y) = anchor(i);
            svg.push(format!(
                r#"    <circle id="lm{i:02}" cx="{x}" cy="{y}" r="1.5"/>"#
            ));
        }
        svg.push("  </g>".into());
        svg.push("</svg>".into());
        let ron = [
            "Template(",
            "    name: \"mini\",",
            "    scheme: \"ibug68\",",
            "    anchors: Layer(\"anchors\"),",
            "    strokes: {",
            "        \"face\": (part: contour, role: fill, order: 25, fill: Some(skin)),",
            "        \"nose_line\": (part: nose, role: outline, order: 40, width: 1.5),",
            "    },",
            ")",
        ];
        Mini {
            svg,
            ron: ron.iter().map(|s| s.to_string()).collect(),
        }
    }

    /// Writes the template to `<tmp>/mini` and returns that folder.
    fn write(&self, tmp: &Path) -> PathBuf {
        let dir = tmp.join("mini");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("template.svg"), self.svg.join("\n")).unwrap();
        std::fs::write(dir.join("template.ron"), self.ron.join("\n")).unwrap();
        dir
    }

    /// Inserts a RON stroke entry before the closing `},` of strokes; returns its 1-based line.
    fn add_stroke(&mut self, entry: &str) -> usize {
        let at = self.ron.iter().position(|l| l.trim() == "},").unwrap();
        self.ron.insert(at, format!("        {entry}"));
        at + 1
    }

    /// Inserts an SVG line after the `<svg>` tag; returns its 1-based line.
    fn add_svg(&mut self, line: &str) -> usize {
        self.svg.insert(1, format!("  {line}"));
        2
    }
}

/// Anchor `i` of the mini template: the sample face's landmark, rounded.
fn anchor(i: usize) -> (f64, f64) {
    let p = facetoon_core::population::sample_face().points[i];
    (p.x.round(), p.y.round())
}

fn errors(dir: &Path) -> Vec<Diagnostic> {
    template::lint(dir)
        .into_iter()
        .filter(Diagnostic::is_error)
        .collect()
}

/// Asserts `lint` reports an error in `file` at `line` whose message contains `needle`, and that
/// `Template::load` fails.
fn expect_error(m: &Mini, file: &str, line: usize, needle: &str) -> Diagnostic {
    let tmp = tempfile::tempdir().unwrap();
    let dir = m.write(tmp.path());
    let errs = errors(&dir);
    let hit = errs
        .iter()
        .find(|d| d.file.ends_with(file) && d.line == Some(line) && d.message.contains(needle))
        .unwrap_or_else(|| panic!("no `{needle}` at {file}:{line}; got:\n{}", show(&errs)))
        .clone();
    assert!(Template::load(&dir).is_err());
    hit
}

fn show(d: &[Diagnostic]) -> String {
    d.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn mini_template_is_valid() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = Mini::new().write(tmp.path());
    let t = Template::load(&dir).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.strokes.len(), 2);
    let (x, y) = anchor(13);
    assert_eq!(t.anchors.points[13], Point::new(x, y));
    assert_eq!(t.strokes[0].id, "face");
    assert!(t.strokes[0].closed && !t.strokes[1].closed);
    assert_eq!(t.strokes[1].width, 1.5);
    assert_eq!(t.strokes[1].taper, 0.5, "default taper");
    // Only warnings (components without strokes), no errors.
    let diags = template::lint(&dir);
    assert!(
        diags.iter().all(|d| d.severity == Severity::Warning),
        "{}",
        show(&diags)
    );
    assert!(diags
        .iter()
        .any(|d| d.message.contains("component `eye_l` has no stroke")));
}

#[test]
fn text_element_is_rejected_with_its_line() {
    let mut m = Mini::new();
    let line = m.add_svg(r#"<text id="label" x="10" y="20">hello</text>"#);
    let d = expect_error(&m, "template.svg", line, "<text> is not allowed");
    assert!(d.help.as_deref().unwrap_or("").contains("Object to Path"));
}

#[test]
fn filter_and_image_are_rejected() {
    let mut m = Mini::new();
    let l1 = m.add_svg(r#"<image id="photo" href="face.png" width="10" height="10"/>"#);
    expect_error(&m, "template.svg", l1, "<image> is not allowed");
    let mut m = Mini::new();
    m.svg[1] = r#"  <path id="face" style="fill:red;filter:url(#blur)" d="M 100,100 L 400,100 L 400,500 Z"/>"#.into();
    expect_error(&m, "template.svg", 2, "uses `filter`");
}

#[test]
fn missing_anchor_is_reported_at_the_anchors_layer() {
    let mut m = Mini::new();
    let layer_line = m
        .svg
        .iter()
        .position(|l| l.contains("id=\"anchors\""))
        .unwrap()
        + 1;
    m.svg.retain(|l| !l.contains("id=\"lm07\""));
    let d = expect_error(
        &m,
        "template.svg",
        layer_line,
        "lacks 1 of 68 anchors: lm07",
    );
    assert!(d.help.as_deref().unwrap_or("").contains("lm07"));
}

#[test]
fn duplicate_anchor_is_reported() {
    let mut m = Mini::new();
    let at = m
        .svg
        .iter()
        .position(|l| l.contains("id=\"lm05\""))
        .unwrap();
    m.svg[at] =
        r#"    <circle id="lm05" cx="1" cy="1" r="1.5"/><circle id="lm5x" cx="1" cy="1" r="1"/>"#
            .into();
    expect_error(
        &m,
        "template.svg",
        at + 1,
        "`lm5x` in the anchors layer is not an anchor",
    );
}

#[test]
fn unknown_id_is_reported_at_its_ron_line() {
    let mut m = Mini::new();
    let line = m.add_stroke(r#""ghost": (part: nose, role: outline, order: 41),"#);
    expect_error(
        &m,
        "template.ron",
        line,
        "stroke `ghost` is not an element of template.svg",
    );
}

#[test]
fn unlisted_path_is_reported_at_its_svg_line() {
    let mut m = Mini::new();
    let line = m.add_svg(r#"<path id="stray" d="M 0,0 L 10,10"/>"#);
    expect_error(
        &m,
        "template.svg",
        line,
        "`stray` is not listed in template.ron strokes",
    );
    let mut m = Mini::new();
    let line = m.add_svg(r#"<path d="M 0,0 L 10,10"/>"#);
    expect_error(&m, "template.svg", line, "<path> has no id");
}

#[test]
fn bad_part_name_has_line_and_hint() {
    let mut m = Mini::new();
    m.svg.insert(
        1,
        r#"  <path id="eye_l_upper" d="M 300,250 L 340,250"/>"#.into(),
    );
    // Entry spread over two lines: the error points at the `part` line.
    let line = m.add_stroke(r#""eye_l_upper": (role: outline, order: 66,"#);
    m.ron.insert(line, "            part: eyel),".into());
    let d = expect_error(
        &m,
        "template.ron",
        line + 1,
        "stroke `eye_l_upper` names unknown part `eyel`",
    );
    let hint = d.help.clone().unwrap_or_default();
    assert!(hint.starts_with("parts are eye_l, eye_r, "), "{hint}");
    assert_eq!(d.code, "T009");
    let shown = d.to_string();
    assert!(shown.ends_with(&format!(
        "template.ron:{}: error[T009]: stroke `eye_l_upper` names unknown part `eyel`\n  help: {hint}",
        line + 1,
    )));
}

#[test]
fn ron_syntax_error_carries_the_ron_line() {
    let mut m = Mini::new();
    m.ron[5] = "        \"face\": (part: contour role: fill, order: 25, fill: Some(skin)),".into();
    let tmp = tempfile::tempdir().unwrap();
    let dir = m.write(tmp.path());
    match Template::load(&dir) {
        Err(Error::Parse { file, line, .. }) => {
            assert!(file.ends_with("template.ron"));
            assert_eq!(line, Some(6));
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn fill_role_without_class_is_an_error() {
    let mut m = Mini::new();
    m.ron[5] = "        \"face\": (part: contour, role: fill, order: 25),".into();
    expect_error(&m, "template.ron", 6, "without a fill class");
}

#[test]
fn unknown_fill_class_width_taper_order_and_open_region() {
    let mut m = Mini::new();
    m.ron[5] = "        \"face\": (part: contour, role: fill, order: 25, fill: Some(skn)),".into();
    expect_error(&m, "template.ron", 6, "unknown fill class `skn`");
    let mut m = Mini::new();
    m.ron[6] = "        \"nose_line\": (part: nose, role: outline, order: 40, width: 0.0),".into();
    expect_error(&m, "template.ron", 7, "width 0");
    let mut m = Mini::new();
    m.ron[6] = "        \"nose_line\": (part: nose, role: outline, order: 40, taper: 1.5),".into();
    expect_error(&m, "template.ron", 7, "taper 1.5");
    let mut m = Mini::new();
    m.ron[6] = "        \"nose_line\": (part: nose, role: outline),".into();
    expect_error(&m, "template.ron", 7, "has no order");
    let mut m = Mini::new();
    m.ron[6] =
        "        \"nose_line\": (part: nose, role: shading, order: 40, fill: Some(skin_shadow)),"
            .into();
    expect_error(&m, "template.ron", 7, "its path is open");
}

#[test]
fn name_and_scheme_are_checked() {
    let mut m = Mini::new();
    m.ron[1] = "    name: \"other\",".into();
    expect_error(&m, "template.ron", 2, "differs from the folder name `mini`");
    let mut m = Mini::new();
    m.ron[2] = "    scheme: \"ibug99\",".into();
    expect_error(
        &m,
        "template.ron",
        3,
        "scheme `ibug99` is neither a builtin",
    );
}

#[test]
fn far_stroke_is_a_warning_only() {
    let mut m = Mini::new();
    m.svg.insert(
        1,
        r#"  <path id="brow_far" d="M 5,630 L 20,630 L 20,635 Z"/>"#.into(),
    );
    m.add_stroke(r#""brow_far": (part: brow_l, role: fill, order: 70, fill: Some(brow)),"#);
    let tmp = tempfile::tempdir().unwrap();
    let dir = m.write(tmp.path());
    assert!(Template::load(&dir).is_ok());
    let w: Vec<_> = template::lint(&dir)
        .into_iter()
        .filter(|d| d.message.contains("`brow_far`"))
        .collect();
    assert_eq!(w.len(), 1, "{}", show(&w));
    assert_eq!(w[0].severity, Severity::Warning);
}

#[test]
fn transforms_land_in_user_units() {
    let mut m = Mini::new();
    // A document with a mm page size (viewBox still 512 x 640) and nested transforms; a hidden
    // anchors layer with a translated anchor.
    m.svg[0] = r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="135.5mm" height="169.3mm" viewBox="0 0 512 640">"#.into();
    m.svg.insert(1, r#"  <g id="layer1" transform="translate(10,20)"><path id="moved" transform="scale(2)" d="M 1,1 L 5,1 Q 6,2 7,1"/></g>"#.into());
    m.add_stroke(r#""moved": (part: other, role: detail, order: 90),"#);
    let at = m
        .svg
        .iter()
        .position(|l| l.contains("id=\"anchors\""))
        .unwrap();
    m.svg[at] = r#"  <g inkscape:groupmode="layer" inkscape:label="anchors" id="anchors" style="display:none" transform="translate(3,4)">"#.into();
    let tmp = tempfile::tempdir().unwrap();
    let dir = m.write(tmp.path());
    let t = Template::load(&dir).unwrap_or_else(|e| panic!("{e}"));
    let s = t.stroke("moved").unwrap();
    let els = s.path.elements();
    let close = |a: Point, b: Point| a.distance(b) < 1e-4;
    assert!(
        matches!(els[0], PathEl::MoveTo(p) if close(p, Point::new(12.0, 22.0))),
        "{els:?}"
    );
    assert!(
        matches!(els[1], PathEl::LineTo(p) if close(p, Point::new(20.0, 22.0))),
        "{els:?}"
    );
    assert!(
        matches!(els.last(), Some(PathEl::QuadTo(c, p)) if close(*c, Point::new(22.0, 24.0)) && close(*p, Point::new(24.0, 22.0))),
        "{els:?}"
    );
    assert!(
        t.anchors.points[0].distance(Point::new(anchor(0).0 + 3.0, anchor(0).1 + 4.0)) < 1e-4,
        "{:?}",
        t.anchors.points[0]
    );
}

#[test]
fn anchors_may_be_given_as_points() {
    let mut m = Mini::new();
    m.svg
        .retain(|l| !l.contains("<circle") && !l.contains("id=\"anchors\"") && l.trim() != "</g>");
    let pts: Vec<String> = (0..68)
        .map(|i| format!("({:.1}, {:.1})", anchor(i).0, anchor(i).1))
        .collect();
    m.ron[3] = format!("    anchors: Points([{}]),", pts.join(", "));
    let tmp = tempfile::tempdir().unwrap();
    let dir = m.write(tmp.path());
    let t = Template::load(&dir).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.anchors.points[67], Point::new(anchor(67).0, anchor(67).1));
    m.ron[3] = "    anchors: Points([(1.0, 2.0)]),".into();
    expect_error(&m, "template.ron", 4, "Points has 1 points");
}

#[test]
fn default_root_honours_the_environment() {
    // The variable is set only in a child process: this binary runs every integration test
    // of the crate on shared threads, and others read the bundled templates meanwhile.
    const CHILD: &str = "FACETOON_TEST_DEFAULT_ROOT_CHILD";
    if std::env::var_os(CHILD).is_some() {
        assert_eq!(template::default_root(), PathBuf::from("/some/where"));
        return;
    }
    let status = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "template::default_root_honours_the_environment"])
        .env(CHILD, "1")
        .env("FACETOON_TEMPLATES", "/some/where")
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(
        status.success(),
        "the child with $FACETOON_TEMPLATES set failed"
    );
    if std::env::var_os("FACETOON_TEMPLATES").is_none() {
        assert!(template::default_root().join("ava/template.ron").is_file());
    }
}
