//! Golden reference images: the sample face, `auto` template, 256 px wide, in each style, neutral
//! and with one expression at its apex. A render matches when at most 1 % of its pixels have a
//! channel differing by more than 8/255 from `tests/golden/<name>.png`.
//!
//! `FACETOON_BLESS=1 cargo test --release -p facetoon --test all golden::` rewrites the references (look
//! at them before committing). On a mismatch, `<name>.actual.png` and `<name>.diff.png` are
//! written to `target/tmp/golden-diff/` and the panic message says so.

use crate::common;

use std::path::{Path, PathBuf};

use facetoon_core::population;
use tiny_skia::Pixmap;

/// Width of the golden images.
const WIDTH: f64 = 256.0;
/// A channel differing by more than this counts as a differing pixel.
const CHANNEL_TOL: u8 = 8;
/// Largest share of differing pixels that still matches.
const MAX_SHARE: f64 = 0.01;

/// The cases: (style, expression or `None` for neutral).
const CASES: &[(&str, Option<&str>)] = &[
    ("sketch", None),
    ("sketch", Some("surprise")),
    ("cartoon", None),
    ("cartoon", Some("happy")),
    ("ink", None),
    ("ink", Some("anger")),
    // Loaded as a library through the C ABI (built by the test if needed).
    ("halftone", None),
    ("halftone", Some("happy")),
];

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
}

fn diff_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("golden-diff")
}

fn case_name(style: &str, expression: Option<&str>) -> String {
    format!("{style}_{}", expression.unwrap_or("neutral"))
}

/// Renders one case the way `facetoon render --size 256 --seed 1` does (frame 0, seed 1).
fn render_case(
    style_name: &str,
    expression: Option<&str>,
    transfer: &common::Transferer,
) -> Pixmap {
    let face = population::sample_face();
    let style = common::style(style_name);
    let template = common::auto_template(&face);
    let rig = common::rig(&template, &face, style.as_ref(), WIDTH);
    let strokes = match expression {
        None => rig.neutral_strokes(),
        Some(name) => {
            let frames = transfer.builtin(&face, name);
            rig.frame_strokes(&frames[common::apex_index(&frames)])
                .expect("frame strokes")
        }
    };
    let scene = rig
        .render(style.as_ref(), &strokes, 0, 1, "")
        .expect("render");
    scene.rasterize(1.0).expect("rasterize")
}

/// Demultiplied RGBA bytes (what the PNG files hold).
fn rgba(p: &Pixmap) -> Vec<u8> {
    facetoon_core::output::demultiplied_rgba(p)
}

/// Number of pixels with a channel differing by more than [`CHANNEL_TOL`], and a diff image:
/// the expected image faded, differing pixels in red.
fn compare(expected: &Pixmap, actual: &Pixmap) -> (usize, Pixmap) {
    let (e, a) = (rgba(expected), rgba(actual));
    let mut diff = Pixmap::new(expected.width(), expected.height()).expect("diff pixmap");
    let mut n = 0;
    for ((pe, pa), out) in e
        .chunks_exact(4)
        .zip(a.chunks_exact(4))
        .zip(diff.pixels_mut())
    {
        let bad = pe.iter().zip(pa).any(|(x, y)| x.abs_diff(*y) > CHANNEL_TOL);
        let c = if bad {
            n += 1;
            tiny_skia::ColorU8::from_rgba(255, 0, 0, 255)
        } else {
            let g = (pe[0] as u16 + pe[1] as u16 + pe[2] as u16) / 3;
            let g = (255 - (255 - g) / 4) as u8;
            tiny_skia::ColorU8::from_rgba(g, g, g, 255)
        };
        *out = c.premultiply();
    }
    (n, diff)
}

#[test]
fn golden_images() {
    let bless = std::env::var("FACETOON_BLESS").is_ok_and(|v| v == "1");
    let transfer = common::Transferer::new();
    let mut failures = Vec::new();
    for &(style, expression) in CASES {
        let name = case_name(style, expression);
        let actual = render_case(style, expression, &transfer);
        assert_eq!(actual.width(), WIDTH as u32, "{name}: width");
        let reference = golden_dir().join(format!("{name}.png"));
        if bless {
            std::fs::create_dir_all(golden_dir()).expect("create tests/golden");
            actual.save_png(&reference).expect("write reference");
            eprintln!("blessed {}", reference.display());
            continue;
        }
        let expected = Pixmap::load_png(&reference).unwrap_or_else(|e| {
            panic!(
                "{name}: cannot read {} ({e}); run with FACETOON_BLESS=1 to create it",
                reference.display()
            )
        });
        if (expected.width(), expected.height()) != (actual.width(), actual.height()) {
            failures.push(format!(
                "{name}: size {}x{} but the reference is {}x{}",
                actual.width(),
                actual.height(),
                expected.width(),
                expected.height()
            ));
            save_actual(&name, &actual, None);
            continue;
        }
        let (n, diff) = compare(&expected, &actual);
        let total = (actual.width() * actual.height()) as usize;
        eprintln!("{name}: {n} of {total} pixels differ by more than {CHANNEL_TOL}/255");
        if n as f64 > MAX_SHARE * total as f64 {
            let (a, d) = save_actual(&name, &actual, Some(&diff));
            failures.push(format!(
                "{name}: {n} of {total} pixels ({:.2} %) differ by more than {CHANNEL_TOL}/255; see {} and {}",
                100.0 * n as f64 / total as f64,
                a.display(),
                d.display()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "golden images differ (rerun with FACETOON_BLESS=1 if the change is intended):\n  {}",
        failures.join("\n  ")
    );
}

/// Writes `<name>.actual.png` (and `<name>.diff.png`) under [`diff_dir`].
fn save_actual(name: &str, actual: &Pixmap, diff: Option<&Pixmap>) -> (PathBuf, PathBuf) {
    let dir = diff_dir();
    std::fs::create_dir_all(&dir).expect("create golden-diff dir");
    let a = dir.join(format!("{name}.actual.png"));
    let d = dir.join(format!("{name}.diff.png"));
    actual.save_png(&a).expect("write actual");
    if let Some(diff) = diff {
        diff.save_png(&d).expect("write diff");
    }
    (a, d)
}

/// The comparison itself can fail: a visibly different render (another seed) exceeds the tolerance,
/// an identical one has no differing pixel.
#[test]
fn comparison_detects_changes() {
    let face = population::sample_face();
    let style = common::style("sketch");
    let rig = common::rig(&common::auto_template(&face), &face, style.as_ref(), WIDTH);
    let strokes = rig.neutral_strokes();
    let a = rig
        .render(style.as_ref(), &strokes, 0, 1, "")
        .expect("render")
        .rasterize(1.0)
        .expect("raster");
    assert_eq!(compare(&a, &a).0, 0);
    let mut moved = strokes.clone();
    for s in &mut moved {
        s.path.apply_affine(kurbo::Affine::translate((3.0, 0.0)));
    }
    let b = rig
        .render(style.as_ref(), &moved, 0, 1, "")
        .expect("render")
        .rasterize(1.0)
        .expect("raster");
    let (n, _) = compare(&a, &b);
    let total = (a.width() * a.height()) as f64;
    assert!(
        n as f64 > MAX_SHARE * total,
        "a 3 px shift changed only {n} pixels"
    );
}
