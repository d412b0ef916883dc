//! TPS benchmarks: (a) factoring the system for 68 points; (b) one animation frame — `fit` for
//! the 7 ibug68 components plus warping 5,000 curve points in total across them.
//! Run: `cargo bench -p facetoon-core --bench tps`.

use std::f64::consts::PI;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_core::tps::Tps;
use kurbo::{BezPath, Point};

/// Points on an ellipse arc from angle `a0` to `a1` (inclusive), `n` points.
fn arc(c: (f64, f64), r: (f64, f64), a0: f64, a1: f64, n: usize) -> Vec<Point> {
    (0..n)
        .map(|k| {
            let t = a0 + (a1 - a0) * k as f64 / (n - 1) as f64;
            Point::new(c.0 + r.0 * t.cos(), c.1 + r.1 * t.sin())
        })
        .collect()
}

/// Points on a closed ellipse, `n` points.
fn ring(c: (f64, f64), r: (f64, f64), n: usize) -> Vec<Point> {
    let mut v = arc(c, r, PI, PI - 2.0 * PI, n + 1);
    v.pop();
    v
}

/// A plausible 68-point ibug face (pixels, 500 × 500 image), returned as the 7 components
/// (contour, brow_r, brow_l, nose, eye_r, eye_l, mouth) in ibug order.
fn face() -> Vec<Vec<Point>> {
    let contour = arc((250.0, 230.0), (160.0, 200.0), PI, 0.0, 17);
    let brow_r = arc((180.0, 200.0), (50.0, 25.0), PI * 1.1, PI * 1.6, 5);
    let brow_l = arc((320.0, 200.0), (50.0, 25.0), PI * 1.4, PI * 1.9, 5);
    let mut nose: Vec<Point> = (0..4)
        .map(|k| Point::new(250.0, 205.0 + 30.0 * k as f64))
        .collect();
    nose.extend(arc((250.0, 280.0), (25.0, 25.0), PI * 0.85, PI * 0.15, 5));
    let eye_r = ring((185.0, 230.0), (28.0, 10.0), 6);
    let eye_l = ring((315.0, 230.0), (28.0, 10.0), 6);
    let mut mouth = ring((250.0, 355.0), (55.0, 22.0), 12);
    mouth.extend(ring((250.0, 355.0), (40.0, 8.0), 8));
    vec![contour, brow_r, brow_l, nose, eye_r, eye_l, mouth]
}

/// A deterministic "expression": smooth displacements of a few pixels.
fn targets(src: &[Point], phase: f64) -> Vec<Point> {
    src.iter()
        .map(|p| {
            let dx = 3.0 * (0.05 * p.y + phase).sin();
            let dy = 4.0 * (0.04 * p.x - phase).cos();
            Point::new(p.x + dx, p.y + dy)
        })
        .collect()
}

/// Curve points near a component: samples along its polyline, `count` in total.
fn curve_points(src: &[Point], count: usize) -> Vec<Point> {
    (0..count)
        .map(|k| {
            let t = k as f64 / count as f64 * (src.len() - 1) as f64;
            let i = (t as usize).min(src.len() - 2);
            let p = src[i].lerp(src[i + 1], t - i as f64);
            Point::new(
                p.x + 2.0 * (k as f64).sin(),
                p.y + 2.0 * (k as f64 * 0.7).cos(),
            )
        })
        .collect()
}

/// A smooth open stroke through `pts` (Catmull-Rom tangents as cubic handles).
fn stroke(pts: &[Point]) -> BezPath {
    let mut p = BezPath::new();
    p.move_to(pts[0]);
    for i in 0..pts.len() - 1 {
        let prev = pts[i.saturating_sub(1)];
        let next = pts[(i + 2).min(pts.len() - 1)];
        let (a, b) = (pts[i], pts[i + 1]);
        p.curve_to(a + (b - prev) / 6.0, b - (next - a) / 6.0, b);
    }
    p
}

fn bench(c: &mut Criterion) {
    let comps = face();
    let all: Vec<Point> = comps.iter().flatten().copied().collect();
    assert_eq!(all.len(), 68);
    c.bench_function("tps/solve_68", |b| {
        b.iter(|| Tps::new(black_box(&all), 0.0).unwrap())
    });
    let comp_tps: Vec<Tps> = comps.iter().map(|s| Tps::new(s, 0.001).unwrap()).collect();
    // 5,000 curve points, shared out in proportion to the component sizes.
    let curves: Vec<Vec<Point>> = comps
        .iter()
        .map(|s| curve_points(s, 5000 * s.len() / 68))
        .collect();
    let tgts: Vec<Vec<Point>> = comps.iter().map(|s| targets(s, 0.3)).collect();
    let total: usize = curves.iter().map(Vec::len).sum();
    println!("per-frame benchmark warps {total} points");
    let mut out = Vec::with_capacity(6000);
    c.bench_function("tps/frame_7_components_5000_points", |b| {
        b.iter(|| {
            out.clear();
            for ((tps, t), pts) in comp_tps.iter().zip(&tgts).zip(&curves) {
                let warp = tps.fit(black_box(t)).unwrap();
                warp.warp_points_into(black_box(pts), &mut out);
            }
            black_box(&out);
        })
    });
    report_cpu_time("frame_7_components_5000_points", 2000, || {
        out.clear();
        for ((tps, t), pts) in comp_tps.iter().zip(&tgts).zip(&curves) {
            let warp = tps.fit(black_box(t)).unwrap();
            warp.warp_points_into(black_box(pts), &mut out);
        }
        black_box(&out);
    });
    c.bench_function("tps/fit_7_components", |b| {
        b.iter(|| {
            for (tps, t) in comp_tps.iter().zip(&tgts) {
                black_box(tps.fit(black_box(t)).unwrap());
            }
        })
    });
    // warp_path on one stroke per component (a smooth cubic through its points), tolerance
    // 0.1 % of the face size (400 px), as the pipeline calls it.
    let strokes: Vec<BezPath> = comps.iter().map(|s| stroke(s)).collect();
    let warps: Vec<_> = comp_tps
        .iter()
        .zip(&tgts)
        .map(|(t, g)| t.fit(g).unwrap())
        .collect();
    let (cin, cout): (usize, usize) = strokes
        .iter()
        .zip(&warps)
        .map(|(p, w)| (p.elements().len(), w.warp_path(p, 0.4).elements().len()))
        .fold((0, 0), |(a, b), (c, d)| (a + c, b + d));
    println!("warp_path: {cin} path elements became {cout}");
    c.bench_function("tps/warp_path_7_strokes", |b| {
        b.iter(|| {
            for (p, w) in strokes.iter().zip(&warps) {
                black_box(w.warp_path(black_box(p), 0.4));
            }
        })
    });
    let global = Tps::new(&all, 0.0)
        .unwrap()
        .fit(&targets(&all, 0.3))
        .unwrap();
    let pts: Vec<Point> = curves.iter().flatten().copied().collect();
    c.bench_function("tps/warp_5000_points_global_68", |b| {
        b.iter(|| black_box(global.warp_points(black_box(&pts))))
    });
}

/// On-CPU nanoseconds of this thread so far (Linux `/proc/thread-self/schedstat`), if known.
fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// Prints the mean on-CPU time per run of `f`: unlike wall-clock time it does not count time
/// the thread spends descheduled, so it approximates "one free core" on a loaded machine.
fn report_cpu_time(name: &str, runs: u32, mut f: impl FnMut()) {
    let (Some(t0), w0) = (cpu_ns(), std::time::Instant::now()) else {
        return;
    };
    for _ in 0..runs {
        f();
    }
    if let Some(t1) = cpu_ns() {
        let cpu = (t1 - t0) as f64 / runs as f64 / 1e3;
        let wall = w0.elapsed().as_secs_f64() / runs as f64 * 1e6;
        println!("tps/{name}: on-CPU {cpu:.1} µs per run (wall {wall:.1} µs)");
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
