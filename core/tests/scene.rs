//! Scene output: our SVG, parsed by usvg and rendered by resvg, must match our own raster;
//! SVG geometry must round-trip; drawing order must be respected.

use facetoon_core::scene::{num, Cap, Color, FillRule, Join, Paint, Scene};
use kurbo::{BezPath, Circle, Point, Rect, Shape};

fn fill(color: Color) -> Paint {
    Paint::Fill {
        color,
        rule: FillRule::NonZero,
    }
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> BezPath {
    Rect::new(x0, y0, x1, y1).to_path(0.1)
}

/// Renders `scene.to_svg()` with resvg at `scale`.
fn resvg_raster(scene: &Scene, scale: f64) -> tiny_skia::Pixmap {
    let svg = scene.to_svg();
    let tree = usvg::Tree::from_str(&svg, &usvg::Options::default()).expect("our SVG must parse");
    let ours = scene.rasterize(scale).unwrap();
    let mut pm = tiny_skia::Pixmap::new(ours.width(), ours.height()).unwrap();
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale as f32, scale as f32),
        &mut pm.as_mut(),
    );
    pm
}

/// Largest per-channel difference and the fraction of pixels differing by more than 8.
fn compare(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap) -> (u8, f64) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut max = 0u8;
    let mut bad = 0usize;
    for (pa, pb) in a.data().chunks(4).zip(b.data().chunks(4)) {
        let d = pa
            .iter()
            .zip(pb)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap();
        max = max.max(d);
        if d > 8 {
            bad += 1;
        }
    }
    (max, bad as f64 / (a.width() * a.height()) as f64)
}

/// Our SVG drawn by resvg against the same scene drawn by tiny-skia's painter
/// (`Scene::rasterize_reference`, the rasteriser resvg uses too), so that what is compared is
/// the SVG's geometry and paint, not two anti-aliasing methods. The frame raster itself
/// (`Scene::rasterize`, vello_cpu) is checked against the reference in `sdk/tests/raster.rs`.
fn assert_matches_resvg(scene: &Scene, scale: f64) {
    let ours = scene.rasterize_reference(scale).unwrap();
    let theirs = resvg_raster(scene, scale);
    let (max, bad) = compare(&ours, &theirs);
    // Anti-aliasing may differ on edge pixels; interiors must agree.
    assert!(
        bad < 0.01,
        "{:.3}% pixels differ by > 8 (max {max})",
        bad * 100.0
    );
    // The frame raster (exact-area coverage) against resvg: edge pixels differ more, but on
    // average the two must draw the same picture.
    let frame = scene.rasterize(scale).unwrap();
    let mean = mean_diff(&frame, &theirs);
    println!("frame raster vs resvg: mean difference {mean:.3}/255");
    assert!(mean < MEAN_LIMIT, "mean difference {mean:.3}/255");
}

/// Mean absolute per-channel difference (0–255) between two pixmaps of one size.
fn mean_diff(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap) -> f64 {
    let total: u64 = a
        .data()
        .iter()
        .zip(b.data())
        .map(|(x, y)| u64::from(x.abs_diff(*y)))
        .sum();
    total as f64 / a.data().len() as f64
}

/// Measured: at most 0.36/255 on these scenes; shifting the red rectangle of `fills` by 1 px
/// would give about 1.1 (80 pixels changed by 445 over four channels, in 100 × 80).
const MEAN_LIMIT: f64 = 1.0;

fn curves() -> BezPath {
    let mut p = BezPath::new();
    p.move_to((10.0, 50.0));
    p.curve_to((30.0, 0.0), (70.0, 100.0), (90.0, 50.0));
    p.quad_to((50.0, 95.0), (10.0, 50.0));
    p.close_path();
    p
}

fn scenes() -> Vec<(&'static str, Scene)> {
    let mut fills = Scene::new(100.0, 80.0, Some(Color::rgb(250, 245, 230)));
    fills.push(
        rect(10.0, 10.0, 60.0, 50.0),
        fill(Color::rgb(200, 40, 40)),
        1.0,
        0,
    );
    fills.push(
        Circle::new((60.0, 45.0), 25.0).to_path(0.05),
        fill(Color::rgb(40, 90, 200)),
        1.0,
        1,
    );

    let mut strokes = Scene::new(100.0, 100.0, Some(Color::WHITE));
    let mut zig = BezPath::new();
    zig.move_to((10.0, 90.0));
    zig.line_to((40.0, 10.0));
    zig.line_to((60.0, 90.0));
    zig.line_to((90.0, 10.0));
    for (i, (cap, join)) in [
        (Cap::Round, Join::Round),
        (Cap::Butt, Join::Miter),
        (Cap::Square, Join::Bevel),
    ]
    .into_iter()
    .enumerate()
    {
        let mut p = zig.clone();
        p.apply_affine(kurbo::Affine::translate((0.0, i as f64 * 3.0)));
        strokes.push(
            p,
            Paint::Stroke {
                color: Color::rgb(20, 20, 20),
                width: 4.0 + i as f64,
                cap,
                join,
            },
            1.0,
            i as i32,
        );
    }

    let mut opacity = Scene::new(80.0, 80.0, Some(Color::WHITE));
    opacity.push(
        rect(5.0, 5.0, 55.0, 55.0),
        fill(Color::rgb(255, 0, 0)),
        0.5,
        0,
    );
    opacity.push(
        rect(25.0, 25.0, 75.0, 75.0),
        fill(Color {
            r: 0,
            g: 0,
            b: 255,
            a: 128,
        }),
        0.7,
        1,
    );
    opacity.push(
        rect(15.0, 40.0, 65.0, 45.0),
        Paint::Stroke {
            color: Color::BLACK,
            width: 3.0,
            cap: Cap::Round,
            join: Join::Round,
        },
        0.4,
        2,
    );

    let mut evenodd = Scene::new(100.0, 100.0, None);
    let mut ring = Circle::new((50.0, 50.0), 40.0).to_path(0.05);
    ring.extend(Circle::new((50.0, 50.0), 20.0).to_path(0.05));
    evenodd.push(
        ring.clone(),
        Paint::Fill {
            color: Color::rgb(0, 120, 0),
            rule: FillRule::EvenOdd,
        },
        1.0,
        0,
    );

    let mut curve = Scene::new(100.0, 100.0, Some(Color::rgb(30, 30, 40)));
    curve.push(curves(), fill(Color::rgb(240, 200, 60)), 1.0, 0);
    curve.push(
        curves(),
        Paint::Stroke {
            color: Color::WHITE,
            width: 1.5,
            cap: Cap::Round,
            join: Join::Round,
        },
        0.8,
        1,
    );

    vec![
        ("fills", fills),
        ("strokes", strokes),
        ("opacity", opacity),
        ("evenodd", evenodd),
        ("curves", curve),
    ]
}

#[test]
fn svg_rendered_by_resvg_matches_our_raster() {
    for (name, scene) in scenes() {
        for scale in [1.0, 2.5] {
            eprintln!("scene {name} at scale {scale}");
            assert_matches_resvg(&scene, scale);
        }
    }
}

#[test]
fn raster_colours_are_what_was_painted() {
    let (_, opacity) = scenes().into_iter().find(|(n, _)| *n == "opacity").unwrap();
    let pm = opacity.rasterize(1.0).unwrap();
    let px = |x: u32, y: u32| pm.pixel(x, y).unwrap();
    // Red at 50 % over white: (255, 128, 128).
    let p = px(10, 10);
    assert_eq!((p.red(), p.alpha()), (255, 255));
    assert!((p.green() as i32 - 128).abs() <= 2, "{p:?}");
    // Blue with alpha 128/255 × 0.7 ≈ 0.351 over white: r = g ≈ 255 (1 − 0.351) ≈ 165.
    let p = px(70, 70);
    assert!(
        (p.red() as i32 - 165).abs() <= 2 && p.blue() == 255,
        "{p:?}"
    );
    // Even-odd: the hole is transparent, the ring green.
    let (_, eo) = scenes().into_iter().find(|(n, _)| *n == "evenodd").unwrap();
    let pm = eo.rasterize(1.0).unwrap();
    assert_eq!(pm.pixel(50, 50).unwrap().alpha(), 0);
    assert_eq!(pm.pixel(50, 18).unwrap().green(), 120);
}

#[test]
fn svg_geometry_round_trips() {
    for (name, scene) in scenes() {
        let svg = scene.to_svg();
        let doc = roxmltree::Document::parse(&svg).expect("well-formed XML");
        let paths: Vec<BezPath> = doc
            .descendants()
            .filter(|n| n.has_tag_name("path"))
            .map(|n| BezPath::from_svg(n.attribute("d").unwrap()).unwrap())
            .collect();
        let ordered: Vec<&BezPath> = scene
            .draw_order()
            .into_iter()
            .map(|i| &scene.items[i].path)
            .collect();
        assert_eq!(paths.len(), ordered.len(), "{name}");
        for (got, want) in paths.iter().zip(ordered) {
            assert_eq!(got.elements().len(), want.elements().len(), "{name}");
            for (a, b) in got.elements().iter().zip(want.elements()) {
                let (pa, pb) = (el_points(a), el_points(b));
                assert_eq!(pa.len(), pb.len(), "{name}: {a:?} vs {b:?}");
                for (p, q) in pa.iter().zip(&pb) {
                    assert!(p.distance(*q) <= 0.00075, "{name}: {p:?} vs {q:?}");
                }
            }
        }
    }
}

fn el_points(el: &kurbo::PathEl) -> Vec<Point> {
    use kurbo::PathEl::*;
    match *el {
        MoveTo(p) | LineTo(p) => vec![p],
        QuadTo(a, p) => vec![a, p],
        CurveTo(a, b, p) => vec![a, b, p],
        ClosePath => vec![],
    }
}

#[test]
fn svg_has_viewbox_background_and_compact_numbers() {
    let mut s = Scene::new(64.5, 32.0, Some(Color::rgb(1, 2, 3)));
    let mut p = BezPath::new();
    p.move_to((1.23456, -0.0001));
    p.line_to((10.0, 20.5));
    s.push(
        p,
        Paint::Stroke {
            color: Color {
                r: 9,
                g: 9,
                b: 9,
                a: 51,
            },
            width: 2.0,
            cap: Cap::Butt,
            join: Join::Miter,
        },
        1.0,
        0,
    );
    let svg = s.to_svg();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("viewBox"), Some("0 0 64.5 32"));
    assert_eq!(root.attribute("version"), Some("1.1"));
    let rect = root.children().find(|n| n.has_tag_name("rect")).unwrap();
    assert_eq!(rect.attribute("fill"), Some("#010203"));
    let path = root.children().find(|n| n.has_tag_name("path")).unwrap();
    assert_eq!(path.attribute("d"), Some("M1.235 0L10 20.5"));
    assert_eq!(path.attribute("stroke-opacity"), Some("0.2"));
    assert_eq!(path.attribute("fill"), Some("none"));
    assert_eq!(
        (num(0.1 + 0.2), num(-0.0004), num(3.0), num(-2.5)),
        ("0.3".into(), "0".into(), "3".into(), "-2.5".into())
    );
}

#[test]
fn ordering_is_by_order_then_list_position() {
    let mut s = Scene::new(40.0, 20.0, Some(Color::WHITE));
    let red = Color::rgb(255, 0, 0);
    let blue = Color::rgb(0, 0, 255);
    let green = Color::rgb(0, 255, 0);
    // Left half: listed red-then-blue but red has higher order ⇒ red on top.
    s.push(rect(0.0, 0.0, 20.0, 20.0), fill(red), 1.0, 5);
    s.push(rect(0.0, 0.0, 20.0, 20.0), fill(blue), 1.0, 1);
    // Right half: equal orders ⇒ list order ⇒ the later green is on top.
    s.push(rect(20.0, 0.0, 40.0, 20.0), fill(blue), 1.0, 3);
    s.push(rect(20.0, 0.0, 40.0, 20.0), fill(green), 1.0, 3);
    assert_eq!(s.draw_order(), vec![1, 2, 3, 0]);
    for pm in [s.rasterize(1.0).unwrap(), resvg_raster(&s, 1.0)] {
        let l = pm.pixel(10, 10).unwrap();
        let r = pm.pixel(30, 10).unwrap();
        assert_eq!((l.red(), l.blue()), (255, 0));
        assert_eq!((r.green(), r.blue()), (255, 0));
    }
}

#[test]
fn empty_scene_is_valid() {
    let s = Scene::new(10.0, 10.0, None);
    let svg = s.to_svg();
    let tree = usvg::Tree::from_str(&svg, &usvg::Options::default()).unwrap();
    assert_eq!(tree.size().width(), 10.0);
    let pm = s.rasterize(3.0).unwrap();
    assert_eq!((pm.width(), pm.height()), (30, 30));
    assert!(pm.data().iter().all(|&b| b == 0));
    let png = s.to_png(1.0).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn degenerate_items_and_bad_scales() {
    let mut s = Scene::new(10.0, 10.0, Some(Color::WHITE));
    s.push(BezPath::new(), fill(Color::BLACK), 1.0, 0);
    let mut nan = BezPath::new();
    nan.move_to((f64::NAN, 0.0));
    nan.line_to((5.0, 5.0));
    s.push(nan, fill(Color::BLACK), 1.0, 0);
    s.push(
        rect(0.0, 0.0, 5.0, 5.0),
        Paint::Stroke {
            color: Color::BLACK,
            width: -1.0,
            cap: Cap::Butt,
            join: Join::Miter,
        },
        1.0,
        0,
    );
    let svg = s.to_svg();
    assert!(!svg.contains("<path"), "{svg}");
    assert!(s
        .rasterize(1.0)
        .unwrap()
        .pixels()
        .iter()
        .all(|p| p.red() == 255));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e9] {
        assert!(s.rasterize(bad).is_err(), "scale {bad}");
    }
    assert!(Scene::new(0.0, 10.0, None).rasterize(1.0).is_err());
}

#[test]
fn png_decodes_to_the_raster() {
    let (_, scene) = scenes().remove(0);
    let png = scene.to_png(1.0).unwrap();
    let decoded = tiny_skia::Pixmap::decode_png(&png).unwrap();
    assert_eq!(decoded.data(), scene.rasterize(1.0).unwrap().data());
}
