//! Tests of `facetoon_core::tps` against independent computations and invariants.

use facetoon_core::tps::{min_jacobian_det, Tps, Warp};
use facetoon_core::Error;
use kurbo::{BezPath, ParamCurve, ParamCurveNearest, Point, Rect, Shape};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use proptest::prelude::*;

/// A well-spread, face-sized point set (pixels).
fn sources() -> Vec<Point> {
    [
        (100.0, 120.0),
        (300.0, 110.0),
        (200.0, 200.0),
        (120.0, 320.0),
        (290.0, 330.0),
        (205.0, 390.0),
        (160.0, 180.0),
        (250.0, 260.0),
    ]
    .iter()
    .map(|&(x, y)| Point::new(x, y))
    .collect()
}

/// A smooth non-affine displacement of a few to ~20 pixels.
fn bend(p: &[Point], amp: f64) -> Vec<Point> {
    p.iter()
        .map(|q| {
            Point::new(
                q.x + amp * (q.y / 40.0).sin() + 0.1 * q.y,
                q.y + amp * (q.x / 55.0).cos() - 0.05 * q.x,
            )
        })
        .collect()
}

fn affine(p: Point) -> Point {
    Point::new(12.0 + 1.1 * p.x - 0.3 * p.y, -7.0 + 0.2 * p.x + 0.9 * p.y)
}

/// Kernel `r² ln r²`, computed independently of the crate.
fn u(d2: f64) -> f64 {
    if d2 == 0.0 {
        0.0
    } else {
        d2 * d2.ln()
    }
}

/// Independent reference: builds and solves the full system in the normalised frame with a
/// fresh LU, and evaluates the warp in pixels.
struct Reference {
    c: Point,
    s: f64,
    q: Vec<Point>,
    w: Vec<[f64; 2]>,
    a: [[f64; 3]; 2],
}

impl Reference {
    fn new(src: &[Point], betas: &[f64], tgt: &[Point]) -> Reference {
        let n = src.len();
        let c = Point::new(
            src.iter().map(|p| p.x).sum::<f64>() / n as f64,
            src.iter().map(|p| p.y).sum::<f64>() / n as f64,
        );
        let s = (src.iter().map(|p| (*p - c).hypot2()).sum::<f64>() / n as f64).sqrt();
        let q: Vec<Point> = src.iter().map(|p| ((*p - c) / s).to_point()).collect();
        let mut l = DMatrix::zeros(n + 3, n + 3);
        for i in 0..n {
            for j in 0..n {
                l[(i, j)] = u((q[i] - q[j]).hypot2()) + if i == j { betas[i] } else { 0.0 };
            }
            for (k, v) in [1.0, q[i].x, q[i].y].into_iter().enumerate() {
                l[(i, n + k)] = v;
                l[(n + k, i)] = v;
            }
        }
        let lu = l.lu();
        let solve = |f: &dyn Fn(Point) -> f64| {
            let mut rhs = DVector::zeros(n + 3);
            for i in 0..n {
                rhs[i] = f(tgt[i]);
            }
            lu.solve(&rhs).unwrap()
        };
        let x = solve(&|t| (t.x - c.x) / s);
        let y = solve(&|t| (t.y - c.y) / s);
        Reference {
            c,
            s,
            q,
            w: (0..n).map(|i| [x[i], y[i]]).collect(),
            a: [[x[n], x[n + 1], x[n + 2]], [y[n], y[n + 1], y[n + 2]]],
        }
    }

    fn apply(&self, p: Point) -> Point {
        let q = (p - self.c) / self.s;
        let mut f = [0.0; 2];
        for (k, fk) in f.iter_mut().enumerate() {
            *fk = self.a[k][0] + self.a[k][1] * q.x + self.a[k][2] * q.y;
            for (qi, wi) in self.q.iter().zip(&self.w) {
                *fk += wi[k] * u((q.to_point() - *qi).hypot2());
            }
        }
        Point::new(self.c.x + self.s * f[0], self.c.y + self.s * f[1])
    }
}

fn grid(r: Rect, n: usize) -> Vec<Point> {
    let mut v = Vec::new();
    for i in 0..n {
        for k in 0..n {
            let fx = k as f64 / (n - 1) as f64;
            let fy = i as f64 / (n - 1) as f64;
            v.push(Point::new(r.x0 + fx * r.width(), r.y0 + fy * r.height()));
        }
    }
    v
}

fn region() -> Rect {
    Rect::new(50.0, 50.0, 350.0, 450.0)
}

#[test]
fn beta_zero_reproduces_anchors() {
    let src = sources();
    let tgt = bend(&src, 15.0);
    let warp = Tps::new(&src, 0.0).unwrap().fit(&tgt).unwrap();
    let size = 400.0;
    for (s, t) in src.iter().zip(&tgt) {
        assert!(
            (warp.apply(*s) - *t).hypot() <= 1e-9 * size,
            "{s:?} -> {:?} != {t:?}",
            warp.apply(*s)
        );
    }
    for (p, t) in warp.warp_points(&src).iter().zip(&tgt) {
        assert!((*p - *t).hypot() <= 1e-9 * size);
    }
    assert!(warp.bending_energy() > 1e-3, "a non-affine warp bends");
}

#[test]
fn affine_targets_are_reproduced_everywhere_for_any_beta() {
    let src = sources();
    let tgt: Vec<Point> = src.iter().map(|&p| affine(p)).collect();
    for beta in [0.0, 0.01, 1.0, 100.0] {
        let warp = Tps::new(&src, beta).unwrap().fit(&tgt).unwrap();
        for p in grid(Rect::new(-200.0, -100.0, 600.0, 700.0), 15) {
            assert!(
                (warp.apply(p) - affine(p)).hypot() < 1e-8,
                "β={beta} at {p:?}"
            );
        }
        assert!(
            warp.bending_energy() < 1e-16,
            "β={beta}: {}",
            warp.bending_energy()
        );
        let a = warp.affine_part();
        assert!(
            (a[0][0] - 12.0).abs() < 1e-8 && (a[1][2] - 0.9).abs() < 1e-12,
            "{a:?}"
        );
    }
}

/// Ordinary least-squares affine fit via the 3×3 normal equations (independent of the crate).
fn least_squares_affine(src: &[Point], tgt: &[Point]) -> impl Fn(Point) -> Point {
    let mut m = Matrix3::zeros();
    let (mut bx, mut by) = (Vector3::zeros(), Vector3::zeros());
    for (s, t) in src.iter().zip(tgt) {
        let r = Vector3::new(1.0, s.x, s.y);
        m += r * r.transpose();
        bx += r * t.x;
        by += r * t.y;
    }
    let inv = m.try_inverse().unwrap();
    let (cx, cy) = (inv * bx, inv * by);
    move |p: Point| {
        let r = Vector3::new(1.0, p.x, p.y);
        Point::new(cx.dot(&r), cy.dot(&r))
    }
}

#[test]
fn large_beta_tends_to_least_squares_affine() {
    let src = sources();
    let tgt = bend(&src, 20.0);
    let ls = least_squares_affine(&src, &tgt);
    let mut last = f64::INFINITY;
    for beta in [1e2, 1e4, 1e6, 1e8] {
        let warp = Tps::new(&src, beta).unwrap().fit(&tgt).unwrap();
        let err = grid(region(), 9)
            .iter()
            .map(|&p| (warp.apply(p) - ls(p)).hypot())
            .fold(0.0, f64::max);
        assert!(err < last, "error must shrink as β grows: {err} ≥ {last}");
        last = err;
    }
    assert!(last < 1e-5, "β = 1e8 is affine LS up to {last} px");
    // And β = 0 is far from it (the test can fail).
    let w0 = Tps::new(&src, 0.0).unwrap().fit(&tgt).unwrap();
    assert!((w0.apply(src[0]) - ls(src[0])).hypot() > 0.5);
}

#[test]
fn smoothing_residual_equals_beta_times_weight() {
    let src = sources();
    let tgt = bend(&src, 10.0);
    let betas: Vec<f64> = (0..src.len()).map(|i| 0.05 * i as f64).collect();
    let tps = Tps::with_betas(&src, &betas).unwrap();
    let warp = tps.fit(&tgt).unwrap();
    let (_, s) = tps.frame();
    for ((p, t), (b, w)) in src.iter().zip(&tgt).zip(betas.iter().zip(warp.weights())) {
        let r = (*t - warp.apply(*p)) / s;
        assert!((r.x - b * w[0]).abs() < 1e-10 && (r.y - b * w[1]).abs() < 1e-10);
    }
    // β_0 = 0: point 0 is interpolated, others are not.
    assert!((warp.apply(src[0]) - tgt[0]).hypot() < 1e-9);
    assert!((warp.apply(src[7]) - tgt[7]).hypot() > 1e-3);
    let smooth = Tps::new(&src, 0.5)
        .unwrap()
        .fit(&tgt)
        .unwrap()
        .bending_energy();
    let exact = Tps::new(&src, 0.0)
        .unwrap()
        .fit(&tgt)
        .unwrap()
        .bending_energy();
    assert!(
        smooth < exact,
        "smoothing lowers the bending energy: {smooth} vs {exact}"
    );
}

#[test]
fn one_factorisation_equals_fresh_solves() {
    let src = sources();
    let betas = vec![0.02; src.len()];
    let tps = Tps::with_betas(&src, &betas).unwrap();
    for k in 0..20 {
        let tgt = bend(&src, 2.0 + k as f64);
        let warp = tps.fit(&tgt).unwrap();
        let fresh = Tps::with_betas(&src, &betas).unwrap().fit(&tgt).unwrap();
        let reference = Reference::new(&src, &betas, &tgt);
        for p in grid(region(), 7) {
            let (a, b, c) = (warp.apply(p), fresh.apply(p), reference.apply(p));
            assert!((a - b).hypot() < 1e-12 * 400.0);
            assert!((a - c).hypot() < 1e-9 * 400.0, "{a:?} vs reference {c:?}");
        }
    }
}

#[test]
fn warp_points_matches_apply() {
    let src = sources();
    let warp = Tps::new(&src, 0.0).unwrap().fit(&bend(&src, 12.0)).unwrap();
    let pts = grid(region(), 11); // 121 points: full lanes and a remainder
    let batch = warp.warp_points(&pts);
    assert_eq!(batch.len(), pts.len());
    for (p, q) in pts.iter().zip(&batch) {
        assert!((warp.apply(*p) - *q).hypot() < 1e-10);
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    let src = sources();
    let warp = Tps::new(&src, 0.01)
        .unwrap()
        .fit(&bend(&src, 18.0))
        .unwrap();
    let h = 1e-4;
    let mut pts = grid(region(), 6);
    pts.extend(&src); // at the nodes, too
    for p in pts {
        let j = warp.jacobian(p);
        let dx = (warp.apply(p + (h, 0.0)) - warp.apply(p - (h, 0.0))) / (2.0 * h);
        let dy = (warp.apply(p + (0.0, h)) - warp.apply(p - (0.0, h))) / (2.0 * h);
        let fd = [[dx.x, dy.x], [dx.y, dy.y]];
        for r in 0..2 {
            for c in 0..2 {
                assert!(
                    (j[r][c] - fd[r][c]).abs() < 1e-5,
                    "at {p:?}: {j:?} vs {fd:?}"
                );
            }
        }
    }
}

#[test]
fn bending_energy_matches_numerical_integral() {
    // Unit-scale sources (the energy is frame independent); integrate the Hessian by finite
    // differences of the analytic Jacobian over a large box.
    let src: Vec<Point> = [(0.0, 0.0), (1.0, 0.1), (0.2, 1.0), (1.1, 1.2), (0.5, 0.6)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    let tgt: Vec<Point> = src
        .iter()
        .enumerate()
        .map(|(i, p)| *p + (0.05 * i as f64, -0.03 * (i * i) as f64))
        .collect();
    let warp = Tps::new(&src, 0.0).unwrap().fit(&tgt).unwrap();
    let numeric = integrate_bending(&warp, 12.0, 0.02);
    let analytic = warp.bending_energy();
    assert!(
        (numeric - analytic).abs() < 0.03 * analytic,
        "∬ = {numeric}, 16π wᵀKw = {analytic}"
    );
}

fn integrate_bending(warp: &Warp, half: f64, step: f64) -> f64 {
    let (h, n) = (1e-5, (2.0 * half / step) as usize);
    let mut sum = 0.0;
    for i in 0..n {
        for k in 0..n {
            let p = Point::new(
                0.5 - half + (k as f64 + 0.5) * step,
                0.5 - half + (i as f64 + 0.5) * step,
            );
            let (jx0, jx1) = (warp.jacobian(p - (h, 0.0)), warp.jacobian(p + (h, 0.0)));
            let (jy0, jy1) = (warp.jacobian(p - (0.0, h)), warp.jacobian(p + (0.0, h)));
            for r in 0..2 {
                let fxx = (jx1[r][0] - jx0[r][0]) / (2.0 * h);
                let fxy = (jy1[r][0] - jy0[r][0]) / (2.0 * h);
                let fyy = (jy1[r][1] - jy0[r][1]) / (2.0 * h);
                sum += fxx * fxx + 2.0 * fxy * fxy + fyy * fyy;
            }
        }
    }
    sum * step * step
}

#[test]
fn fold_inducing_targets_give_non_positive_determinant() {
    let src = sources();
    let mild = Tps::new(&src, 0.0).unwrap().fit(&bend(&src, 3.0)).unwrap();
    assert!(min_jacobian_det(&mild, region(), 40) > 0.0);
    // Push the centre point far past its neighbours: the plane folds.
    let mut tgt = src.clone();
    tgt[2] = Point::new(200.0, 420.0);
    let fold = Tps::new(&src, 0.0).unwrap().fit(&tgt).unwrap();
    assert!(min_jacobian_det(&fold, region(), 40) <= 0.0);
}

/// Hausdorff-style check: every densely sampled point of the exact warp of `path` is within
/// `tol` of `warped`, and every sample of `warped` is within `tol` of the exact warp.
fn assert_within(warp: &Warp, path: &BezPath, warped: &BezPath, tol: f64) {
    let exact: Vec<Point> = path
        .segments()
        .flat_map(|seg| (0..=400).map(move |i| seg.eval(i as f64 / 400.0)))
        .map(|p| warp.apply(p))
        .collect();
    let out: Vec<_> = warped.segments().collect();
    for e in &exact {
        let d = out
            .iter()
            .map(|s| s.nearest(*e, 1e-9).distance_sq)
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        assert!(
            d <= tol,
            "exact warp point {e:?} is {d} > {tol} from the warped path"
        );
    }
    for s in &out {
        for i in 0..=50 {
            let p = s.eval(i as f64 / 50.0);
            let d = exact
                .windows(2)
                .map(|e| kurbo::Line::new(e[0], e[1]).nearest(p, 1e-12).distance_sq)
                .fold(f64::INFINITY, f64::min)
                .sqrt();
            // The exact curve is a polyline of 400 chords per segment; allow its chord error.
            assert!(
                d <= tol * 1.05,
                "warped path point {p:?} is {d} > {tol} from the exact warp"
            );
        }
    }
}

#[test]
fn warp_path_stays_within_tolerance() {
    let src = sources();
    let warp = Tps::new(&src, 0.0).unwrap().fit(&bend(&src, 25.0)).unwrap();
    let tol = 0.4; // 0.1 % of a 400 px face
    let mut line = BezPath::new();
    line.move_to((60.0, 60.0));
    line.line_to((340.0, 440.0));
    let mut quad = BezPath::new();
    quad.move_to((80.0, 400.0));
    quad.quad_to((200.0, 0.0), (330.0, 380.0));
    let mut cubic = BezPath::new();
    cubic.move_to((70.0, 200.0));
    cubic.curve_to((150.0, -50.0), (250.0, 500.0), (340.0, 150.0));
    let closed = kurbo::Ellipse::new((200.0, 250.0), (120.0, 160.0), 0.3).to_path(0.1);
    let mut polygon = BezPath::new();
    polygon.move_to((100.0, 100.0));
    polygon.line_to((300.0, 120.0));
    polygon.line_to((250.0, 400.0));
    polygon.close_path();
    // The test is not vacuous: without subdivision the warped cubic is off by more than `tol`.
    let coarse = warp.warp_path(&cubic, f64::INFINITY);
    assert_eq!(coarse.elements().len(), 2);
    let worst = (0..=100)
        .map(|i| {
            let t = i as f64 / 100.0;
            let e = warp.apply(cubic.segments().next().unwrap().eval(t));
            coarse
                .segments()
                .next()
                .unwrap()
                .nearest(e, 1e-9)
                .distance_sq
                .sqrt()
        })
        .fold(0.0, f64::max);
    assert!(worst > tol, "one Hermite cubic is already within {worst}");
    for path in [line, quad, cubic, closed, polygon] {
        let warped = warp.warp_path(&path, tol);
        assert_within(&warp, &path, &warped, tol);
        let (a, b) = (path.elements().len(), warped.elements().len());
        assert!(b >= a && b < 40 * a, "{a} elements became {b}");
        assert_eq!(
            path.elements()
                .iter()
                .filter(|e| matches!(e, kurbo::PathEl::ClosePath))
                .count(),
            warped
                .elements()
                .iter()
                .filter(|e| matches!(e, kurbo::PathEl::ClosePath))
                .count()
        );
    }
}

#[test]
fn warp_path_needs_no_subdivision_for_affine_warps() {
    let src = sources();
    let warp = Tps::new(&src, 0.0)
        .unwrap()
        .fit(&src.iter().map(|&p| affine(p)).collect::<Vec<_>>())
        .unwrap();
    let path = kurbo::Circle::new((200.0, 250.0), 100.0).to_path(0.1);
    let warped = warp.warp_path(&path, 0.01);
    assert_eq!(warped.elements().len(), path.elements().len());
    assert_within(&warp, &path, &warped, 0.01);
}

fn is_invalid(r: Result<Tps, Error>) -> bool {
    matches!(r, Err(Error::Invalid { .. }))
}

#[test]
fn bad_inputs_are_errors() {
    let src = sources();
    assert!(is_invalid(Tps::new(&src[..2], 0.0)));
    assert!(is_invalid(Tps::new(&[], 0.0)));
    let line: Vec<Point> = (0..5)
        .map(|i| Point::new(i as f64, 2.0 * i as f64 + 1.0))
        .collect();
    assert!(is_invalid(Tps::new(&line, 0.0)));
    assert!(
        is_invalid(Tps::new(&line, 1.0)),
        "collinear is singular whatever β"
    );
    let mut dup = src.clone();
    dup[3] = dup[1];
    assert!(is_invalid(Tps::new(&dup, 0.0)));
    assert!(
        Tps::new(&dup, 0.1).is_ok(),
        "smoothed duplicates are a well-posed average"
    );
    let mut nan = src.clone();
    nan[4].y = f64::NAN;
    assert!(is_invalid(Tps::new(&nan, 0.0)));
    assert!(is_invalid(Tps::new(&src, -1.0)));
    assert!(is_invalid(Tps::new(&src, f64::NAN)));
    assert!(is_invalid(Tps::with_betas(&src, &[0.0; 3])));
    let same = vec![Point::new(1.0, 1.0); 4];
    assert!(is_invalid(Tps::new(&same, 0.0)));
    let tps = Tps::new(&src, 0.0).unwrap();
    assert!(matches!(tps.fit(&src[1..]), Err(Error::Invalid { .. })));
    assert!(matches!(tps.fit(&nan), Err(Error::Invalid { .. })));
    let msg = Tps::new(&src[..2], 0.0).unwrap_err().to_string();
    assert!(msg.contains("at least 3") && msg.contains("hint"), "{msg}");
}

/// Random well-spread points: a jittered 3×3 grid (each point inside its own cell).
fn spread_points() -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((0.1f64..0.9, 0.1f64..0.9), 9).prop_map(|j| {
        j.iter()
            .enumerate()
            .map(|(i, (a, b))| {
                Point::new(100.0 * ((i % 3) as f64 + a), 100.0 * ((i / 3) as f64 + b))
            })
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn prop_interpolates_and_matches_reference(
        src in spread_points(),
        disp in prop::collection::vec((-30.0f64..30.0, -30.0f64..30.0), 9),
        beta in prop_oneof![Just(0.0), 0.0f64..2.0],
    ) {
        let tgt: Vec<Point> = src.iter().zip(&disp).map(|(p, d)| *p + *d).collect();
        let warp = Tps::new(&src, beta).unwrap().fit(&tgt).unwrap();
        let reference = Reference::new(&src, &[beta; 9], &tgt);
        for p in grid(Rect::new(0.0, 0.0, 300.0, 300.0), 5).into_iter().chain(src.iter().copied()) {
            prop_assert!((warp.apply(p) - reference.apply(p)).hypot() < 1e-7);
        }
        if beta == 0.0 {
            for (s, t) in src.iter().zip(&tgt) {
                prop_assert!((warp.apply(*s) - *t).hypot() < 1e-9 * 300.0);
            }
        }
        prop_assert!(warp.bending_energy() >= 0.0);
    }

    #[test]
    fn prop_affine_maps_are_exact(src in spread_points(), m in prop::array::uniform6(-2.0f64..2.0), beta in 0.0f64..5.0) {
        let f = |p: Point| Point::new(m[0] * 50.0 + (1.0 + m[1]) * p.x + m[2] * p.y, m[3] * 50.0 + m[4] * p.x + (1.0 + m[5]) * p.y);
        let tgt: Vec<Point> = src.iter().map(|&p| f(p)).collect();
        let warp = Tps::new(&src, beta).unwrap().fit(&tgt).unwrap();
        for p in grid(Rect::new(-100.0, -100.0, 400.0, 400.0), 5) {
            prop_assert!((warp.apply(p) - f(p)).hypot() < 1e-8 * 500.0);
        }
        prop_assert!(warp.bending_energy() < 1e-14);
    }
}
