//! Every bundled template × every style × every builtin expression renders: the scene is
//! non-empty, its SVG parses, its raster is not blank; frame 0 of a transferred sequence draws
//! exactly the neutral strokes; rendering is deterministic.

use crate::common;

use std::sync::OnceLock;

use facetoon_core::population::{self, BUILTIN_SEQUENCES};
use facetoon_core::style::{Stroke, Style};
use facetoon_core::Shape;

/// Matrix canvas width: small, so the whole file stays fast.
const SIZE: f64 = 192.0;

/// Every builtin sequence transferred onto the sample face, computed once.
fn transfers() -> &'static Vec<(&'static str, Vec<Shape>)> {
    static T: OnceLock<Vec<(&'static str, Vec<Shape>)>> = OnceLock::new();
    T.get_or_init(|| {
        let t = common::Transferer::new();
        let face = population::sample_face();
        BUILTIN_SEQUENCES
            .iter()
            .map(|&n| (n, t.builtin(&face, n)))
            .collect()
    })
}

/// Renders `strokes` with every check of the matrix; returns the raster.
fn render_checked(
    rig: &facetoon_core::pipeline::Rig,
    style: &dyn Style,
    strokes: &[Stroke],
    frame: usize,
    what: &str,
) -> tiny_skia::Pixmap {
    let scene = rig
        .render(style, strokes, frame, 7, "")
        .unwrap_or_else(|e| panic!("{what}: render failed: {e}"));
    assert!(!scene.items.is_empty(), "{what}: empty scene");
    assert_eq!(
        (scene.width, scene.height),
        rig.canvas(),
        "{what}: scene size is not the canvas"
    );
    let svg = scene.to_svg();
    let tree = common::parse_svg(&svg, what);
    assert!(
        tree.root().has_children(),
        "{what}: parsed SVG has no content"
    );
    let size = tree.size();
    assert!(
        (size.width() as f64 - scene.width).abs() < 0.5,
        "{what}: SVG width {} vs scene {}",
        size.width(),
        scene.width
    );
    let px = scene
        .rasterize(1.0)
        .unwrap_or_else(|e| panic!("{what}: rasterize failed: {e}"));
    assert_eq!(
        px.width() as f64,
        scene.width.ceil(),
        "{what}: raster width"
    );
    let (_, differ) = common::ink_stats(&px);
    let total = (px.width() * px.height()) as usize;
    // A drawn face covers far more than 0.5 % of the canvas in every style.
    assert!(
        differ * 200 > total,
        "{what}: raster is (nearly) blank: {differ} of {total} pixels drawn"
    );
    px
}

fn matrix(style_name: &str) {
    let style = common::style(style_name);
    let face = population::sample_face();
    let templates = common::templates();
    assert!(
        templates.len() >= 2,
        "expected several bundled templates, found {}",
        templates.len()
    );
    for template in &templates {
        let rig = common::rig(template, &face, style.as_ref(), SIZE);
        render_checked(
            &rig,
            style.as_ref(),
            &rig.neutral_strokes(),
            0,
            &format!("{}/{style_name}/neutral", template.name),
        );
        for (name, frames) in transfers() {
            let apex = common::apex_index(frames);
            assert!(apex > 0, "{name}: the transferred sequence never moves");
            for idx in [0, apex] {
                let what = format!("{}/{style_name}/{name}[{idx}]", template.name);
                let strokes = rig
                    .frame_strokes(&frames[idx])
                    .unwrap_or_else(|e| panic!("{what}: frame_strokes failed: {e}"));
                assert_eq!(
                    strokes.len(),
                    template.strokes.len(),
                    "{what}: stroke count changed"
                );
                render_checked(&rig, style.as_ref(), &strokes, idx, &what);
            }
        }
    }
}

#[test]
fn matrix_sketch() {
    matrix("sketch");
}

#[test]
fn matrix_cartoon() {
    matrix("cartoon");
}

#[test]
fn matrix_ink() {
    matrix("ink");
}

/// Largest distance from a vertex of one stroke to the other stroke's curve, both ways
/// (a discrete Hausdorff distance; the warp may re-subdivide paths, so elements need not match).
fn max_stroke_deviation(a: &[Stroke], b: &[Stroke]) -> f64 {
    assert_eq!(a.len(), b.len());
    let mut worst: f64 = 0.0;
    for (sa, sb) in a.iter().zip(b) {
        assert_eq!(sa.id, sb.id);
        worst = worst
            .max(one_way(&sa.path, &sb.path))
            .max(one_way(&sb.path, &sa.path));
    }
    worst
}

/// Largest distance from a segment end of `a` to the nearest point of `b`.
fn one_way(a: &kurbo::BezPath, b: &kurbo::BezPath) -> f64 {
    use kurbo::ParamCurveNearest;
    let segs: Vec<kurbo::PathSeg> = b.segments().collect();
    let mut worst: f64 = 0.0;
    for s in a.segments() {
        for p in [kurbo::ParamCurve::start(&s), kurbo::ParamCurve::end(&s)] {
            let d = segs
                .iter()
                .map(|t| t.nearest(p, 1e-9).distance_sq)
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(d.sqrt());
        }
    }
    worst
}

/// Transferring the source's neutral frame gives the target's neutral: frame 0 draws the
/// neutral strokes (up to the warp's re-subdivision, < 0.02 px) and nearly the same pixels
/// (≤ 1 % of pixels off by more than 1/255, none by more than 64/255), in every template and style.
#[test]
fn frame_zero_renders_as_neutral() {
    let face = population::sample_face();
    for (name, frames) in transfers() {
        let d = frames[0].mean_distance(&face);
        assert!(
            d < 1e-6,
            "{name}: frame 0 of the transfer is {d} px from the target neutral"
        );
    }
    let frames = &transfers()[0].1;
    for template in &common::templates() {
        for style in common::styles() {
            let what = format!("{}/{}", template.name, style.name());
            let rig = common::rig(template, &face, style.as_ref(), SIZE);
            let neutral = rig.neutral_strokes();
            let zero = rig.frame_strokes(&frames[0]).expect("frame strokes");
            let dev = max_stroke_deviation(&neutral, &zero);
            assert!(
                dev < 0.02,
                "{what}: frame 0 strokes deviate {dev} px from the neutral strokes"
            );
            let a = rig
                .render(style.as_ref(), &neutral, 0, 3, "")
                .expect("render")
                .rasterize(1.0)
                .expect("raster");
            let b = rig
                .render(style.as_ref(), &zero, 0, 3, "")
                .expect("render")
                .rasterize(1.0)
                .expect("raster");
            let (n, max) = pixel_diff(&a, &b, 1);
            eprintln!(
                "{what}: {n} pixels differ by more than 1/255 (max {max}), deviation {dev:.5} px"
            );
            // Known: the mouth warp re-subdivides paths, so random styles (sketch hatching) place
            // a few marks differently; anything beyond faint anti-aliasing noise is a regression.
            assert!(
                n * 100 <= (a.width() * a.height()) as usize,
                "{what}: frame 0 and neutral rasters differ in {n} pixels (max {max}/255)"
            );
            assert!(
                max <= 64,
                "{what}: frame 0 and neutral rasters differ by up to {max}/255"
            );
        }
    }
}

/// Pixels of `a` and `b` with some channel differing by more than `tol`, and the largest difference.
fn pixel_diff(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap, tol: u8) -> (usize, u8) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut n = 0;
    let mut max = 0;
    for (p, q) in a.data().chunks_exact(4).zip(b.data().chunks_exact(4)) {
        let d = p
            .iter()
            .zip(q)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        max = max.max(d);
        if d > tol {
            n += 1;
        }
    }
    (n, max)
}

/// Same seed ⇒ identical pixels and SVG; a different frame or seed is allowed to differ.
#[test]
fn rendering_is_deterministic() {
    let face = population::sample_face();
    let (_, frames) = &transfers()[0];
    let apex = common::apex_index(frames);
    for template in &common::templates() {
        for style in common::styles() {
            let what = format!("{}/{}", template.name, style.name());
            let rig = common::rig(template, &face, style.as_ref(), SIZE);
            let strokes = rig.frame_strokes(&frames[apex]).expect("frame strokes");
            let s1 = rig
                .render(style.as_ref(), &strokes, apex, 42, "")
                .expect("render");
            // A fresh rig and a fresh style instance: no hidden state may leak between renders.
            let style2 = common::style(style.name());
            let rig2 = common::rig(template, &face, style2.as_ref(), SIZE);
            let strokes2 = rig2.frame_strokes(&frames[apex]).expect("frame strokes");
            let s2 = rig2
                .render(style2.as_ref(), &strokes2, apex, 42, "")
                .expect("render");
            assert_eq!(
                s1.to_svg(),
                s2.to_svg(),
                "{what}: SVG differs between identical renders"
            );
            let (p1, p2) = (
                s1.rasterize(1.0).expect("raster"),
                s2.rasterize(1.0).expect("raster"),
            );
            assert!(
                p1.data() == p2.data(),
                "{what}: pixels differ between identical renders"
            );
        }
    }
}

/// Characters composed from the part libraries: every head wears every hair part once, with
/// the facial hair and glasses parts (and none) cycling along, so every part is drawn on every
/// head; each renders through the matrix's checks, neutral and at two expressions' apexes.
/// (The geometric checks of every combination are in tests/parts.rs.)
#[test]
fn matrix_parts_cartoon() {
    use facetoon_core::compose::{self, Library, Selection, Slot};
    let lib = Library::load(&compose::parts_root(
        &facetoon_core::template::default_root(),
    ))
    .expect("parts load");
    let style = common::style("cartoon");
    let face = population::sample_face();
    let slots = |kind: &str, none: Slot| {
        let mut v: Vec<Slot> = lib
            .names(kind)
            .iter()
            .map(|n| Slot::Part(n.to_string()))
            .collect();
        v.push(none);
        v
    };
    let (hair, facial, glasses) = (
        slots("hair", Slot::Keep),
        slots("facial_hair", Slot::Remove),
        slots("glasses", Slot::Remove),
    );
    let seqs: Vec<&(&str, Vec<Shape>)> = transfers()
        .iter()
        .filter(|(n, _)| ["surprise", "talk"].contains(n))
        .collect();
    let mut k = 0;
    for head in &common::templates() {
        for h in &hair {
            let mut sel = Selection::default();
            sel.set("hair", h.clone());
            sel.set("facial_hair", facial[k % facial.len()].clone());
            sel.set("glasses", glasses[k % glasses.len()].clone());
            k += 1;
            let t = compose::compose(head, &lib, &sel).expect("composes");
            let rig = common::rig(&t, &face, style.as_ref(), SIZE);
            render_checked(&rig, style.as_ref(), &rig.neutral_strokes(), 0, &t.name);
            for (name, frames) in &seqs {
                let apex = common::apex_index(frames);
                let what = format!("{}/{name}[{apex}]", t.name);
                let strokes = rig.frame_strokes(&frames[apex]).expect("frame strokes");
                assert_eq!(strokes.len(), t.strokes.len(), "{what}: stroke count");
                render_checked(&rig, style.as_ref(), &strokes, apex, &what);
            }
        }
    }
    assert!(k >= 4 * 10);
}
