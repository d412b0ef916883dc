//! `Scene::rasterize` (vello_cpu) against exact pixel values computed here and against the
//! reference painter `Scene::rasterize_reference` (tiny-skia).

use facetoon_sdk::scene::{Cap, Color, FillRule, Join, Paint, Scene};
use kurbo::{BezPath, Circle, Rect, Shape};

fn fill(color: Color) -> Paint {
    Paint::Fill {
        color,
        rule: FillRule::NonZero,
    }
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> BezPath {
    Rect::new(x0, y0, x1, y1).to_path(0.1)
}

/// Premultiplied RGBA of pixel `(x, y)`.
fn px(p: &tiny_skia::Pixmap, x: u32, y: u32) -> [u8; 4] {
    let c = p.pixel(x, y).expect("pixel inside");
    [c.red(), c.green(), c.blue(), c.alpha()]
}

fn close(a: [u8; 4], b: [f64; 4], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(&x, y)| (f64::from(x) - y).abs() <= tol)
}

/// Source-over of straight `(rgb, alpha)` at `coverage` onto an opaque `dst` (0–255 values).
fn over(dst: [f64; 3], rgb: [f64; 3], alpha: f64, coverage: f64) -> [f64; 4] {
    let a = alpha * coverage;
    [
        rgb[0] * a + dst[0] * (1.0 - a),
        rgb[1] * a + dst[1] * (1.0 - a),
        rgb[2] * a + dst[2] * (1.0 - a),
        255.0,
    ]
}

#[test]
fn a_translucent_rectangle_composites_source_over_with_exact_area_coverage() {
    let mut s = Scene::new(40.0, 30.0, Some(Color::rgb(200, 180, 160)));
    // Covers x ∈ [10, 20.5): pixel column 20 is half covered; rows 5..15 fully.
    s.push(
        rect(10.0, 5.0, 20.5, 15.0),
        fill(Color::rgb(20, 40, 240)),
        0.6,
        0,
    );
    let p = s.rasterize(1.0).unwrap();
    let bg = [200.0, 180.0, 160.0];
    let ink = [20.0, 40.0, 240.0];
    assert!(close(px(&p, 0, 0), [200.0, 180.0, 160.0, 255.0], 0.5));
    assert!(close(px(&p, 9, 10), [200.0, 180.0, 160.0, 255.0], 0.5));
    for (x, y) in [(10, 5), (15, 10), (19, 14)] {
        let want = over(bg, ink, 0.6, 1.0);
        assert!(
            close(px(&p, x, y), want, 1.5),
            "({x}, {y}): {:?} vs {want:?}",
            px(&p, x, y)
        );
    }
    let half = over(bg, ink, 0.6, 0.5);
    assert!(
        close(px(&p, 20, 10), half, 3.0),
        "{:?} vs {half:?}",
        px(&p, 20, 10)
    );
    assert!(close(px(&p, 21, 10), [200.0, 180.0, 160.0, 255.0], 0.5));
    // Scale 2 doubles every coordinate.
    let p2 = s.rasterize(2.0).unwrap();
    assert_eq!((p2.width(), p2.height()), (80, 60));
    assert!(close(px(&p2, 40, 20), over(bg, ink, 0.6, 1.0), 1.5));
    assert!(close(px(&p2, 41, 20), [200.0, 180.0, 160.0, 255.0], 0.5));
}

#[test]
fn a_polygon_covers_its_area() {
    // Total coverage of a regular 200-gon of radius 9 = its area, n/2 · r² · sin(2π/n)
    // (curves are flattened by the painter within 0.25 px, so the test uses a polygon).
    let n = 200;
    let mut poly = BezPath::new();
    for k in 0..n {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        let p = (16.3 + 9.0 * t.cos(), 15.8 + 9.0 * t.sin());
        if k == 0 {
            poly.move_to(p)
        } else {
            poly.line_to(p)
        }
    }
    poly.close_path();
    let mut s = Scene::new(32.0, 32.0, None);
    s.push(poly, fill(Color::BLACK), 1.0, 0);
    let p = s.rasterize(1.0).unwrap();
    let area: f64 = p
        .pixels()
        .iter()
        .map(|c| f64::from(c.alpha()) / 255.0)
        .sum();
    let want = n as f64 / 2.0 * 81.0 * (std::f64::consts::TAU / n as f64).sin();
    assert!((area - want).abs() < 0.5, "area {area} vs {want}");
}

#[test]
fn a_clip_limits_the_item_and_an_empty_clip_hides_it() {
    let mut s = Scene::new(30.0, 30.0, Some(Color::WHITE));
    s.push(rect(0.0, 0.0, 30.0, 30.0), fill(Color::BLACK), 1.0, 0);
    s.clip_from(0, &rect(10.0, 10.0, 20.0, 20.0));
    s.push(
        rect(0.0, 0.0, 30.0, 30.0),
        fill(Color::rgb(255, 0, 0)),
        1.0,
        1,
    );
    s.clip_from(1, &BezPath::new());
    let p = s.rasterize(1.0).unwrap();
    assert_eq!(px(&p, 5, 5), [255, 255, 255, 255]);
    assert_eq!(px(&p, 15, 15), [0, 0, 0, 255]);
    assert_eq!(px(&p, 25, 15), [255, 255, 255, 255]);
}

/// A scene with every kind of item: fills (both rules, translucent), strokes (caps, joins,
/// thin and wide), clipped items, zero-opacity and non-finite items.
fn mixed_scene() -> Scene {
    let mut s = Scene::new(120.0, 90.0, Some(Color::rgb(245, 240, 230)));
    s.push(
        Circle::new((40.0, 40.0), 30.0).to_path(0.1),
        fill(Color::rgb(200, 120, 90)),
        1.0,
        0,
    );
    let mut star = BezPath::new();
    for k in 0..5 {
        let t = std::f64::consts::TAU * (k as f64 * 2.0 / 5.0);
        let p = (80.0 + 25.0 * t.sin(), 45.0 - 25.0 * t.cos());
        if k == 0 {
            star.move_to(p)
        } else {
            star.line_to(p)
        }
    }
    star.close_path();
    s.push(
        star.clone(),
        Paint::Fill {
            color: Color::rgb(30, 60, 200),
            rule: FillRule::EvenOdd,
        },
        0.7,
        1,
    );
    for (i, (w, cap, join)) in [
        (0.6, Cap::Round, Join::Round),
        (1.0, Cap::Butt, Join::Miter),
        (2.5, Cap::Square, Join::Bevel),
        (6.0, Cap::Round, Join::Miter),
    ]
    .into_iter()
    .enumerate()
    {
        let y = 10.0 + 20.0 * i as f64;
        let mut p = BezPath::new();
        p.move_to((5.0, y));
        p.line_to((50.0, y + 8.0));
        p.curve_to((70.0, y - 10.0), (90.0, y + 20.0), (115.0, y + 2.0));
        s.push(
            p,
            Paint::Stroke {
                color: Color::rgb(20, 20, 25),
                width: w,
                cap,
                join,
            },
            0.5 + 0.1 * i as f64,
            2,
        );
    }
    let start = s.items.len();
    s.push(
        rect(0.0, 0.0, 120.0, 90.0),
        fill(Color::rgb(0, 150, 0)),
        0.4,
        3,
    );
    s.clip_from(start, &Circle::new((60.0, 45.0), 20.0).to_path(0.1));
    s.push(rect(0.0, 0.0, 50.0, 50.0), fill(Color::BLACK), 0.0, 4);
    let mut nan = BezPath::new();
    nan.move_to((1.0, 1.0));
    nan.line_to((f64::NAN, 3.0));
    nan.line_to((9.0, 9.0));
    s.push(nan, fill(Color::BLACK), 1.0, 4);
    s
}

/// (pixels differing by more than `tol` in some channel, mean absolute channel difference).
fn diff(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap, tol: i32) -> (usize, f64) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let mut n = 0;
    let mut sum = 0.0;
    for (p, q) in a.data().chunks(4).zip(b.data().chunks(4)) {
        let d = (0..4)
            .map(|k| (i32::from(p[k]) - i32::from(q[k])).abs())
            .max()
            .unwrap_or(0);
        n += usize::from(d > tol);
        sum += f64::from(d);
    }
    (n, sum / (a.width() * a.height()) as f64)
}

#[test]
fn the_raster_matches_the_reference_painter_up_to_edge_anti_aliasing() {
    let s = mixed_scene();
    for scale in [1.0, 2.5] {
        let a = s.rasterize(scale).unwrap();
        let b = s.rasterize_reference(scale).unwrap();
        let (n, mean) = diff(&a, &b, 40);
        let total = (a.width() * a.height()) as usize;
        assert!(
            n * 100 <= total,
            "scale {scale}: {n} of {total} pixels differ by > 40/255"
        );
        assert!(mean < 1.5, "scale {scale}: mean difference {mean}");
    }
    // The comparison can fail: a scene without its clip differs a lot.
    let mut unclipped = s.clone();
    for item in &mut unclipped.items {
        item.clip = None;
    }
    let (n, _) = diff(
        &unclipped.rasterize(1.0).unwrap(),
        &s.rasterize_reference(1.0).unwrap(),
        40,
    );
    assert!(
        n > 120 * 90 / 10,
        "removing the clip changed only {n} pixels"
    );
}

#[test]
fn geometry_far_off_the_canvas_is_painted_like_the_reference() {
    let mut s = Scene::new(50.0, 50.0, Some(Color::WHITE));
    // A huge triangle (1e6 px) whose edge crosses the canvas, and a line reaching 1e9 away.
    let mut t = BezPath::new();
    t.move_to((-1e6, -1e6));
    t.line_to((1e6 + 50.0, -1e6));
    t.line_to((-1e6, 1e6 + 50.0));
    t.close_path();
    s.push(t, fill(Color::rgb(90, 0, 0)), 0.8, 0);
    let mut l = BezPath::new();
    l.move_to((25.0, 25.0));
    l.line_to((3e8, 1e9));
    s.push(
        l,
        Paint::Stroke {
            color: Color::BLACK,
            width: 2.0,
            cap: Cap::Round,
            join: Join::Round,
        },
        1.0,
        1,
    );
    let a = s.rasterize(1.0).unwrap();
    let b = s.rasterize_reference(1.0).unwrap();
    assert_eq!(a.data(), b.data());
    assert_ne!(
        px(&a, 5, 5),
        [255, 255, 255, 255],
        "the triangle covers the corner"
    );
    assert_eq!(px(&a, 45, 5), [255, 255, 255, 255], "beyond the hypotenuse");
}
