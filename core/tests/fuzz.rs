//! Mutation fuzzing, one target per parser a user's file goes through: the landmark formats
//! (`.pts`, `.asf`, dlib `.xml`, `.json`), the text decoder, schemes, style presets, expression
//! databases and templates (`template.ron` and `template.svg`). Each case takes a valid file,
//! applies 1–8 random mutations (deletions, duplications, byte changes, truncation, and
//! insertions from a dictionary of hostile tokens: DTDs and entities, deep brackets, `1e308`,
//! NaN, BOMs, non-ASCII, NULs...) and parses the result: a panic fails the test (proptest then
//! shrinks the input). Parsers return errors; they never panic.
//!
//! `cargo test` runs a few hundred cases per target (seconds). The long runs documented in
//! the README set `FACETOON_FUZZ_CASES`, one target at a time, e.g.
//! `FACETOON_FUZZ_CASES=1000000 cargo test --release -p facetoon-core --test all fuzz::fuzz_pts`;
//! each target prints how many inputs it ran.

use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use facetoon_core::database::ExpressionDb;
use facetoon_core::io::{asf, dlib, json, pts, DlibFace};
use facetoon_core::style::preset::StylePreset;
use facetoon_core::{population, ron_text, template, Scheme, Shape};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("FACETOON_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000)
}

const TOKENS: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    "<",
    ">",
    "/>",
    "\"",
    "'",
    ",",
    ":",
    ";",
    "#",
    "//",
    "/*",
    "*/",
    "\n",
    "\r\n",
    "\t",
    " ",
    "\0",
    "\u{feff}",
    "β",
    "é",
    "😀",
    "\u{202e}",
    "1e308",
    "-1e308",
    "1e-320",
    "NaN",
    "inf",
    "-inf",
    "-0",
    "0",
    "1",
    "-1",
    "99999999999999999999",
    "18446744073709551616",
    "0x10",
    "true",
    "false",
    "Some(",
    "None",
    "r#\"",
    "\\",
    "\\u0000",
    "<!DOCTYPE x [<!ENTITY e \"xxxxxxxxxx\">]>",
    "&e;",
    "&amp;",
    "&#0;",
    "&#x110000;",
    "<![CDATA[",
    "]]>",
    "<?xml version='1.0'?>",
    "<!--",
    "-->",
    "<g>",
    "</g>",
    "<g transform=\"scale(1e38)\">",
    "transform=\"matrix(0 0 0 0 0 0)\"",
    "<use href=\"#a\"/>",
    "<text>x</text>",
    "id=\"lm00\"",
    "<circle id=\"lm99\" cx=\"1\" cy=\"1\" r=\"1\"/>",
    "size: 1000000000000",
    "size: 0",
    "points: []",
    "closed: true",
    "version: 1",
    "n_points: 100000",
    "n_points: -1",
    "stabel: [1],",
    "optoins: (),",
    "\"frames\": [[]]",
    "\"points\": [[1e999, 0]]",
    "part: ",
    "role: fill",
    "fill: Some(skin)",
    "order: -2147483649",
];

#[derive(Clone, Debug)]
enum Op {
    Delete(usize, usize),
    Insert(usize, usize),
    Duplicate(usize, usize, usize),
    Byte(usize, u8),
    Truncate(usize),
    Repeat(usize, usize, u16),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (any::<usize>(), 0usize..64).prop_map(|(a, n)| Op::Delete(a, n)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(a, t)| Op::Insert(a, t)),
        (any::<usize>(), 0usize..128, any::<usize>()).prop_map(|(a, n, b)| Op::Duplicate(a, n, b)),
        (any::<usize>(), any::<u8>()).prop_map(|(a, b)| Op::Byte(a, b)),
        any::<usize>().prop_map(Op::Truncate),
        (any::<usize>(), 0..TOKENS.len(), 1u16..2000).prop_map(|(a, t, k)| Op::Repeat(a, t, k)),
    ]
}

fn ops() -> impl Strategy<Value = Vec<Op>> {
    proptest::collection::vec(op(), 1..8)
}

/// `seed` with the mutations applied (byte-level: the result need not be UTF-8).
fn mutate(seed: &[u8], ops: &[Op]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for op in ops {
        let at = |p: usize, len: usize| if len == 0 { 0 } else { p % (len + 1) };
        match *op {
            Op::Delete(p, n) => {
                let a = at(p, b.len());
                let e = (a + n).min(b.len());
                b.drain(a..e);
            }
            Op::Insert(p, t) => {
                let a = at(p, b.len());
                b.splice(a..a, TOKENS[t].bytes());
            }
            Op::Duplicate(p, n, q) => {
                let a = at(p, b.len());
                let e = (a + n).min(b.len());
                let part = b[a..e].to_vec();
                let c = at(q, b.len());
                b.splice(c..c, part);
            }
            Op::Byte(p, v) => {
                if !b.is_empty() {
                    let a = p % b.len();
                    b[a] = v;
                }
            }
            Op::Truncate(p) => {
                let a = at(p, b.len());
                b.truncate(a);
            }
            Op::Repeat(p, t, k) => {
                let a = at(p, b.len());
                let rep = TOKENS[t].repeat(k as usize);
                b.splice(a..a, rep.bytes());
            }
        }
    }
    b
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs a fuzz target: `parse` on `cases()` mutations of `seed`; prints the count.
fn fuzz(name: &str, seed: &[u8], parse: impl Fn(&[u8])) {
    let runs = AtomicU64::new(0);
    // The seed itself first: it must parse (a target that rejects its seed tests nothing).
    parse(seed);
    let cfg = ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    let t0 = std::time::Instant::now();
    proptest!(cfg, |(ops in ops())| {
        parse(&mutate(seed, &ops));
        runs.fetch_add(1, Ordering::Relaxed);
    });
    eprintln!(
        "fuzz {name}: {} inputs, 0 panics, {:.1} s",
        runs.load(Ordering::Relaxed),
        t0.elapsed().as_secs_f64()
    );
}

fn f() -> &'static Path {
    Path::new("fuzz")
}

fn face() -> Shape {
    population::sample_face()
}

#[test]
fn fuzz_pts() {
    let seed = pts::format_pts(&face());
    assert!(pts::parse_pts(&seed, f()).is_ok());
    fuzz("pts", seed.as_bytes(), |b| {
        let _ = pts::parse_pts(&text(b), f());
    });
}

#[test]
fn fuzz_asf() {
    let seed = asf::format_asf(&face(), &Scheme::ibug68(), (512, 640), "a.jpg");
    assert!(asf::parse_asf(&seed, f()).is_ok());
    fuzz("asf", seed.as_bytes(), |b| {
        let _ = asf::parse_asf(&text(b), f());
    });
}

#[test]
fn fuzz_dlib_xml() {
    let faces = vec![
        DlibFace {
            image: "a.jpg".into(),
            image_size: Some((512, 640)),
            rect: kurbo::Rect::new(10.0, 10.0, 400.0, 500.0),
            shape: face(),
        };
        2
    ];
    let seed = dlib::format_dlib_xml(&faces);
    assert_eq!(dlib::parse_dlib_xml(&seed, f()).unwrap().len(), 2);
    fuzz("dlib_xml", seed.as_bytes(), |b| {
        let _ = dlib::parse_dlib_xml(&dlib::decode_text(b), f());
    });
}

#[test]
fn fuzz_json() {
    let seed = json::format_sequence_json(&[face(), face()], "ibug68", Some(24.0));
    assert!(json::parse_json(&seed, f()).is_ok());
    fuzz("json", seed.as_bytes(), |b| {
        let _ = json::parse_json(&text(b), f());
    });
}

#[test]
fn fuzz_text_decoding() {
    let seed = "/* β */ (name: \"x\")\n".as_bytes();
    fuzz("decode", seed, |b| {
        let _ = ron_text::decode(b.to_vec(), f());
    });
}

#[test]
fn fuzz_scheme() {
    let seed = include_str!("../schemes/ibug68.ron");
    assert!(Scheme::from_ron(seed, f()).is_ok());
    fuzz("scheme", seed.as_bytes(), |b| {
        if let Ok(s) = Scheme::from_ron(&text(b), f()) {
            // A scheme that validates must be usable without panics.
            let shape = Shape::new(vec![kurbo::Point::new(1.0, 2.0); s.size]);
            let _ = s.check_face(&shape);
            let _ = s.interocular(&shape);
        }
    });
}

#[test]
fn fuzz_preset() {
    let seed = include_str!("../../styles/comic.ron");
    let p = Path::new("comic.ron");
    assert!(StylePreset::from_ron(seed, p).is_ok());
    fuzz("preset", seed.as_bytes(), |b| {
        let _ = StylePreset::from_ron(&text(b), p);
    });
}

#[test]
fn fuzz_database() {
    let mut db = ExpressionDb::from_population(population::default_population());
    db.examples.truncate(2);
    let seed =
        ron::ser::to_string_pretty(&db, ron::ser::PrettyConfig::default().depth_limit(3)).unwrap();
    assert!(ExpressionDb::from_ron(&seed, f()).is_ok());
    fuzz("database", seed.as_bytes(), |b| {
        let _ = ExpressionDb::from_ron(&text(b), f());
    });
}

/// A small valid template: an anchors layer with the sample face's 68 landmarks and one
/// path per component, and its `template.ron`.
fn small_template() -> (String, String) {
    let sf = face();
    let scheme = Scheme::ibug68();
    let mut svg = String::from(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 512 640\">\n<g id=\"anchors\">\n",
    );
    for (i, p) in sf.points.iter().enumerate() {
        svg.push_str(&format!(
            "<circle id=\"lm{i:02}\" cx=\"{:.2}\" cy=\"{:.2}\" r=\"1\"/>\n",
            p.x, p.y
        ));
    }
    svg.push_str("</g>\n");
    let mut strokes = String::new();
    for c in facetoon_core::Component::ALL {
        let pts: Vec<String> = scheme
            .indices(c)
            .iter()
            .map(|&i| format!("{:.2},{:.2}", sf.points[i].x, sf.points[i].y))
            .collect();
        svg.push_str(&format!(
            "<polyline id=\"{c}\" points=\"{}\"/>\n",
            pts.join(" ")
        ));
        strokes.push_str(&format!(
            "    \"{c}\": (part: {c}, role: outline, order: 1),\n"
        ));
    }
    svg.push_str("</svg>\n");
    let ron = format!(
        "Template(\n  name: \"fuzz\",\n  scheme: \"ibug68\",\n  anchors: Layer(\"anchors\"),\n  palette: (skin: \"#f0d0c0\"),\n  strokes: {{\n{strokes}  }},\n)\n"
    );
    (ron, svg)
}

#[test]
fn the_small_template_is_clean() {
    let (ron, svg) = small_template();
    let errors: Vec<_> = template::lint_texts(f(), &ron, &svg)
        .into_iter()
        .filter(|d| d.is_error())
        .collect();
    assert!(errors.is_empty(), "{errors:#?}");
}

#[test]
fn fuzz_template_ron() {
    let (ron, svg) = small_template();
    fuzz("template_ron", ron.as_bytes(), |b| {
        let _ = template::lint_texts(f(), &text(b), &svg);
    });
}

#[test]
fn fuzz_template_svg() {
    let (ron, svg) = small_template();
    fuzz("template_svg", svg.as_bytes(), |b| {
        let _ = template::lint_texts(f(), &ron, &text(b));
    });
}
