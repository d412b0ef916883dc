//! Behaviour of the synthetic population: determinism, action-unit directions and invariants,
//! no folded components, anthropometric plausibility, builtin sequences.

use facetoon_core::population::{
    anthropometry::{m, INNER_CORNER_OFFSET, OUTER_CORNER_OFFSET},
    apply_action_units, builtin_sequence, default_population, expression_aus, generate, mean_face,
    performer_neutral, sample_face, try_apply_action_units, ActionUnit, Gains, Identity,
    BUILTIN_SEQUENCES, DEFAULT_PEOPLE, DEFAULT_SEED, EXPRESSIONS, HALF_EXPRESSIONS, MEASURES,
    PX_PER_MM,
};
use facetoon_core::{Error, Scheme, Shape};
use kurbo::{Affine, Point, Vec2};

use ActionUnit::*;

fn apply(s: &Shape, aus: &[(ActionUnit, f64)]) -> Shape {
    apply_action_units(s, aus, &Gains::unit())
}

/// Least-squares similarity mapping `src` onto `dst` (closed form, no reflection).
fn fit_similarity(src: &Shape, dst: &Shape) -> Shape {
    let (cs, cd) = (src.centroid(), dst.centroid());
    let (mut a, mut b, mut n) = (0.0, 0.0, 0.0);
    for (p, q) in src.points.iter().zip(&dst.points) {
        let (u, v) = (*p - cs, *q - cd);
        a += u.x * v.x + u.y * v.y;
        b += u.x * v.y - u.y * v.x;
        n += u.hypot2();
    }
    let (a, b) = (a / n, b / n);
    Shape::new(
        src.points
            .iter()
            .map(|p| {
                let u = *p - cs;
                cd + Vec2::new(a * u.x - b * u.y, b * u.x + a * u.y)
            })
            .collect(),
    )
}

fn iod(s: &Shape) -> f64 {
    s.points[36].distance(s.points[45])
}

/// Some test faces: the mean, a few generated people, the performer and the sample face.
fn faces() -> Vec<Shape> {
    let mut v = vec![mean_face(), performer_neutral(), sample_face()];
    v.extend(generate(6, 99).people.into_iter().map(|p| p.neutral));
    v
}

#[test]
fn generation_is_deterministic_and_prefix_stable() {
    let a = generate(5, 7);
    assert_eq!(a, generate(5, 7));
    assert_ne!(a.people[0].neutral, generate(5, 8).people[0].neutral);
    let b = generate(8, 7);
    assert_eq!(a.people[..], b.people[..5]);
    let ids: std::collections::BTreeSet<_> = b.people.iter().map(|p| p.id.clone()).collect();
    assert_eq!(ids.len(), 8);
    let d = default_population();
    assert_eq!(d.people.len(), DEFAULT_PEOPLE);
    assert_eq!(d.people[..3], generate(3, DEFAULT_SEED).people[..]);
    // People really differ from each other.
    for w in d.people.windows(2) {
        assert!(w[0].neutral.mean_distance(&w[1].neutral) > 1.0);
    }
}

#[test]
fn every_person_has_every_expression_consistent_with_its_gains() {
    let pop = generate(3, 5);
    let want: Vec<String> = EXPRESSIONS
        .iter()
        .map(|s| s.to_string())
        .chain(HALF_EXPRESSIONS.iter().map(|s| format!("{s}_half")))
        .collect();
    for p in &pop.people {
        let names: Vec<String> = p.expressions.iter().map(|e| e.0.clone()).collect();
        assert_eq!(names, want);
        for (name, shape) in &p.expressions {
            assert_eq!(shape.len(), 68);
            let again = apply_action_units(&p.neutral, &expression_aus(name).unwrap(), &p.gains);
            assert_eq!(&again, shape);
            assert!(
                shape.mean_distance(&p.neutral) > 0.3,
                "{name} barely moves the face"
            );
        }
    }
    assert!(matches!(
        expression_aus("smirk"),
        Err(Error::Invalid { .. })
    ));
}

#[test]
fn zero_intensity_gives_exactly_the_neutral() {
    let gains = generate(1, 3).people[0].gains.clone();
    for f in faces() {
        let all: Vec<(ActionUnit, f64)> = ActionUnit::ALL.iter().map(|&a| (a, 0.0)).collect();
        assert_eq!(apply_action_units(&f, &all, &gains), f);
        assert_eq!(apply_action_units(&f, &[], &gains), f);
        for a in ActionUnit::ALL {
            assert_eq!(apply_action_units(&f, &[(a, 0.0)], &gains), f, "{a}");
            assert_ne!(
                apply_action_units(&f, &[(a, 1.0)], &gains),
                f,
                "{a} does nothing"
            );
        }
    }
}

#[test]
fn action_units_are_similarity_equivariant() {
    let f = mean_face();
    let t = Affine::translate((30.0, -12.0)) * Affine::rotate(0.3) * Affine::scale(0.6);
    let aus = expression_aus("fear").unwrap();
    let gains = generate(1, 4).people[0].gains.clone();
    let a = apply_action_units(&f.transformed(t), &aus, &gains);
    let b = apply_action_units(&f, &aus, &gains).transformed(t);
    assert!(a.mean_distance(&b) < 1e-9, "{}", a.mean_distance(&b));
}

#[test]
fn action_unit_directions_are_right() {
    for f in faces() {
        let e = 0.01 * iod(&f); // a clearly visible motion (y points DOWN)
        let p = |s: &Shape, i: usize| s.points[i];
        let au12 = apply(&f, &[(LipCornerPuller, 1.0)]);
        for i in [48, 54] {
            assert!(p(&au12, i).y < p(&f, i).y - e, "AU12 raises corner {i}");
        }
        assert!(
            p(&au12, 54).x - p(&au12, 48).x > p(&f, 54).x - p(&f, 48).x + e,
            "AU12 widens"
        );
        let au26 = apply(&f, &[(JawDrop, 1.0)]);
        assert!(p(&au26, 8).y > p(&f, 8).y + 5.0 * e, "AU26 lowers the chin");
        let gap = |s: &Shape| p(s, 66).y - p(s, 62).y;
        assert!(gap(&au26) > gap(&f) + 5.0 * e, "AU26 opens the inner lips");
        for au in [Blink, EyesClosed] {
            let c = apply(&f, &[(au, 1.0)]);
            for (u, l) in [(37, 41), (38, 40), (43, 47), (44, 46)] {
                assert!(
                    p(&c, u).distance(p(&c, l)) < 1e-9,
                    "{au}: lid {u} reaches {l}"
                );
                assert!(p(&c, u).y > p(&f, u).y + e, "{au}: upper lid {u} descends");
            }
        }
        let half = apply(&f, &[(Blink, 0.5)]);
        assert!(p(&half, 37).y > p(&f, 37).y + e && p(&half, 37).y < p(&half, 41).y - e);
        let brows = apply(&f, &[(InnerBrowRaiser, 1.0), (OuterBrowRaiser, 1.0)]);
        for i in 17..27 {
            assert!(
                p(&brows, i).y < p(&f, i).y - e,
                "AU1+2 raises brow point {i}"
            );
        }
        let au1 = apply(&f, &[(InnerBrowRaiser, 1.0)]);
        assert!(f.points[21].y - au1.points[21].y > 3.0 * (f.points[17].y - au1.points[17].y));
        let au4 = apply(&f, &[(BrowLowerer, 1.0)]);
        assert!(
            p(&au4, 21).y > p(&f, 21).y + e
                && p(&au4, 22).x - p(&au4, 21).x < p(&f, 22).x - p(&f, 21).x - e
        );
        let au5 = apply(&f, &[(UpperLidRaiser, 1.0)]);
        assert!(p(&au5, 37).y < p(&f, 37).y - e && p(&au5, 44).y < p(&f, 44).y - e);
        for au in [CheekRaiser, LidTightener] {
            let s = apply(&f, &[(au, 1.0)]);
            assert!(
                p(&s, 41).y < p(&f, 41).y - e && p(&s, 46).y < p(&f, 46).y - e,
                "{au} raises the lower lid"
            );
        }
        let au9 = apply(&f, &[(NoseWrinkler, 1.0)]);
        assert!(p(&au9, 31).y < p(&f, 31).y - e && p(&au9, 35).y < p(&f, 35).y - e);
        let au10 = apply(&f, &[(UpperLipRaiser, 1.0)]);
        assert!(p(&au10, 51).y < p(&f, 51).y - e);
        let au15 = apply(&f, &[(LipCornerDepressor, 1.0)]);
        assert!(p(&au15, 48).y > p(&f, 48).y + e && p(&au15, 54).y > p(&f, 54).y + e);
        let au17 = apply(&f, &[(ChinRaiser, 1.0)]);
        assert!(p(&au17, 8).y < p(&f, 8).y - e && p(&au17, 57).y < p(&f, 57).y - e);
        let width = |s: &Shape| p(s, 54).x - p(s, 48).x;
        assert!(width(&apply(&f, &[(LipStretcher, 1.0)])) > width(&f) + e);
        assert!(width(&apply(&f, &[(LipPucker, 1.0)])) < width(&f) - e);
        let au23 = apply(&f, &[(LipTightener, 1.0)]);
        assert!(
            width(&au23) < width(&f) - e
                && p(&au23, 57).y - p(&au23, 51).y < p(&f, 57).y - p(&f, 51).y - e
        );
        let au25 = apply(&f, &[(LipsPart, 1.0)]);
        assert!(gap(&au25) > gap(&f) + e && (p(&au25, 8).y - p(&f, 8).y).abs() < 1e-9);
    }
}

#[test]
fn asymmetry_gains_move_the_two_sides_differently() {
    let f = mean_face();
    let g = Gains {
        asymmetry: 0.2,
        ..Gains::unit()
    };
    let s = apply_action_units(&f, &[(LipCornerPuller, 1.0)], &g);
    let right = s.points[48].distance(f.points[48]); // subject's right: gain 1 − a
    let left = s.points[54].distance(f.points[54]);
    assert!((left / right - 1.2 / 0.8).abs() < 1e-9, "{left} {right}");
    let mut g2 = Gains::unit();
    g2.au[LipCornerPuller.index()] = 2.0;
    let s2 = apply_action_units(&f, &[(LipCornerPuller, 1.0)], &g2);
    let s1 = apply(&f, &[(LipCornerPuller, 1.0)]);
    assert!(
        (s2.points[54].distance(f.points[54]) - 2.0 * s1.points[54].distance(f.points[54])).abs()
            < 1e-9
    );
}

#[test]
fn bad_input_is_rejected_without_panicking() {
    let short = Shape::from_xy(&[[0.0, 0.0], [1.0, 1.0]]);
    assert!(matches!(
        try_apply_action_units(&short, &[(Blink, 1.0)], &Gains::unit()),
        Err(Error::Invalid { .. })
    ));
    assert_eq!(apply(&short, &[(Blink, 1.0)]), short);
    let mut nan = mean_face();
    nan.points[3].x = f64::NAN;
    assert!(try_apply_action_units(&nan, &[(Blink, 1.0)], &Gains::unit()).is_err());
    // Out-of-range intensities are clamped to [0, 1]; NaN counts as 0.
    let f = mean_face();
    assert_eq!(apply(&f, &[(JawDrop, 3.0)]), apply(&f, &[(JawDrop, 1.0)]));
    assert_eq!(apply(&f, &[(JawDrop, f64::NAN)]), f);
    assert_eq!(apply(&f, &[(JawDrop, -1.0)]), f);
}

/// Do segments `a–b` and `c–d` properly cross (interior intersection)?
fn crosses(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    d1 * d2 < -1e-12 && d3 * d4 < -1e-12
}

/// True when the polyline (closed or not) has no two non-adjacent edges crossing.
fn is_simple(pts: &[Point], closed: bool) -> bool {
    let n = pts.len();
    let edges: Vec<(Point, Point)> = (0..if closed { n } else { n - 1 })
        .map(|i| (pts[i], pts[(i + 1) % n]))
        .collect();
    for i in 0..edges.len() {
        for j in i + 2..edges.len() {
            if closed && i == 0 && j == edges.len() - 1 {
                continue;
            }
            if crosses(edges[i].0, edges[i].1, edges[j].0, edges[j].1) {
                return false;
            }
        }
    }
    true
}

/// Every component curve of the scheme is simple; lids and lips are ordered (y down, upright).
fn assert_no_folds(s: &Shape, what: &str) {
    let scheme = Scheme::ibug68();
    for def in &scheme.components {
        for c in &def.curves {
            let pts: Vec<Point> = c.points.iter().map(|&i| s.points[i]).collect();
            assert!(
                is_simple(&pts, c.closed),
                "{what}: {} curve folds",
                def.component
            );
        }
    }
    let y = |i: usize| s.points[i].y;
    let tol = 1e-9;
    for (u, l) in [(37, 41), (38, 40), (43, 47), (44, 46)] {
        assert!(
            y(u) <= y(l) + tol,
            "{what}: upper lid {u} below lower lid {l}"
        );
    }
    for (ou, iu, il, ol) in [(50, 61, 67, 58), (51, 62, 66, 57), (52, 63, 65, 56)] {
        assert!(
            y(ou) <= y(iu) + tol && y(iu) <= y(il) + tol && y(il) <= y(ol) + tol,
            "{what}: lips out of order at {iu}"
        );
    }
    // The jaw runs left to right; along the whole contour no corner is sharper than 60°.
    for i in 3..13 {
        assert!(
            s.points[i + 1].x > s.points[i].x,
            "{what}: jaw turns back at {i}"
        );
    }
    for i in 1..16 {
        let (a, b) = (s.points[i] - s.points[i - 1], s.points[i + 1] - s.points[i]);
        let turn = a.cross(b).atan2(a.dot(b)).abs().to_degrees();
        assert!(turn < 60.0, "{what}: contour kinks by {turn:.0}° at {i}");
    }
    for i in (17..21).chain(22..26) {
        assert!(
            s.points[i + 1].x > s.points[i].x,
            "{what}: brow turns back at {i}"
        );
    }
    assert!(
        y(33) < y(51) && y(57) < y(8),
        "{what}: nose, mouth and chin out of order"
    );
}

#[test]
fn no_component_folds_in_any_expression() {
    for p in &default_population().people {
        assert_no_folds(&p.neutral, &p.id);
        for (name, s) in &p.expressions {
            assert_no_folds(s, &format!("{} {name}", p.id));
        }
    }
    // Extreme expressiveness on extreme identities: still no folds.
    let strong = Gains {
        au: [1.45; ActionUnit::COUNT],
        asymmetry: 0.15,
    };
    for f in generate(30, 1234).people.iter().map(|p| &p.neutral) {
        for name in EXPRESSIONS {
            let aus = expression_aus(name).unwrap();
            assert_no_folds(&apply_action_units(f, &aus, &strong), name);
        }
        let all: Vec<(ActionUnit, f64)> = ActionUnit::ALL.iter().map(|&a| (a, 1.0)).collect();
        let s = apply_action_units(f, &all, &strong);
        let y = |i: usize| s.points[i].y;
        assert!(y(37) <= y(41) + 1e-9 && y(62) <= y(66) + 1e-9 && y(51) <= y(62) + 1e-9);
    }
}

/// Published measure `i` (mm) from the landmarks of a generated face (pixel frame), undoing
/// the documented iBUG corner conventions.
fn measure(s: &Shape, i: usize) -> f64 {
    let d = |a: usize, b: usize| s.points[a].distance(s.points[b]) / PX_PER_MM;
    match i {
        m::EX_EX => d(36, 45) + 2.0 * OUTER_CORNER_OFFSET,
        m::EN_EN => d(39, 42) - 2.0 * INNER_CORNER_OFFSET,
        m::CH_CH => d(48, 54),
        m::N_GN => d(27, 8),
        m::N_SN => d(27, 33),
        m::AL_AL => d(31, 35) / 0.88,
        _ => unreachable!(),
    }
}

#[test]
fn generated_anthropometry_stays_within_three_sd_of_published_norms() {
    let pop = generate(300, 2024);
    let ids = [m::EX_EX, m::EN_EN, m::CH_CH, m::N_GN, m::N_SN, m::AL_AL];
    for &i in &ids {
        let (mu, sd) = (MEASURES[i].mean, MEASURES[i].sd);
        let v: Vec<f64> = pop.people.iter().map(|p| measure(&p.neutral, i)).collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let spread = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        assert!(
            v.iter().all(|x| (x - mu).abs() <= 3.0 * sd),
            "{} outside ±3 SD",
            MEASURES[i].name
        );
        assert!(
            (mean - mu).abs() < 0.3 * sd,
            "{} mean {mean} vs {mu}",
            MEASURES[i].name
        );
        assert!(
            spread > 0.5 * sd && spread < 1.2 * sd,
            "{} spread {spread} vs SD {sd}",
            MEASURES[i].name
        );
    }
    // Ratios: published ratio of means ± 3 SD (delta method, independent measures).
    for (a, b) in [
        (m::EN_EN, m::EX_EX),
        (m::CH_CH, m::EX_EX),
        (m::AL_AL, m::CH_CH),
        (m::N_SN, m::N_GN),
        (m::N_GN, m::EX_EX),
    ] {
        let (ma, mb) = (MEASURES[a], MEASURES[b]);
        let r0 = ma.mean / mb.mean;
        let sd = r0 * ((ma.sd / ma.mean).powi(2) + (mb.sd / mb.mean).powi(2)).sqrt();
        for p in &pop.people {
            let r = measure(&p.neutral, a) / measure(&p.neutral, b);
            assert!(
                (r - r0).abs() <= 3.0 * sd,
                "{}/{} = {r} vs {r0} ± 3·{sd}",
                ma.name,
                mb.name
            );
        }
    }
    // The mean identity reproduces the published means exactly.
    let mean = mean_face();
    for &i in &ids {
        assert!(
            (measure(&mean, i) - MEASURES[i].mean).abs() < 1e-9,
            "{}",
            MEASURES[i].name
        );
    }
    assert_eq!(Identity::mean().measures, MEASURES.map(|x| x.mean));
}

#[test]
fn mean_face_is_symmetric_and_framed() {
    let f = mean_face();
    for (a, b) in Scheme::ibug68().mirror {
        assert!(
            (f.points[a].x + f.points[b].x - 512.0).abs() < 1e-9
                && (f.points[a].y - f.points[b].y).abs() < 1e-9
        );
    }
    let b = f.bounds().unwrap();
    assert!(
        b.x0 > 0.0 && b.x1 < 512.0 && b.y0 > 60.0 && b.y1 < 480.0,
        "{b:?}"
    );
    assert!((f.points[0].distance(f.points[16]) - 260.0).abs() < 20.0);
}

#[test]
fn performer_and_sample_face_are_distinct_synthetic_people() {
    let perf = performer_neutral();
    let sample = sample_face();
    assert_eq!(perf.len(), 68);
    assert!(perf.mean_distance(&sample) > 2.0);
    for p in &default_population().people {
        assert!(
            p.neutral.mean_distance(&perf) > 1.0,
            "performer equals {}",
            p.id
        );
        assert!(
            p.neutral.mean_distance(&sample) > 1.0,
            "sample equals {}",
            p.id
        );
    }
    let b = sample.bounds().unwrap();
    assert!((b.center().x - 256.0).abs() < 1e-9 && (b.center().y - 256.0).abs() < 1e-9);
    assert!((sample.points[0].distance(sample.points[16]) - 260.0).abs() < 1e-9);
    assert_no_folds(&sample, "sample");
    assert_no_folds(&perf, "performer");
}

#[test]
fn builtin_sequences_go_neutral_apex_neutral_with_rigid_motion() {
    let neutral = performer_neutral();
    let scale = iod(&neutral);
    for name in BUILTIN_SEQUENCES {
        let seq = builtin_sequence(name).unwrap();
        assert_eq!(seq, builtin_sequence(&format!("builtin:{name}")).unwrap());
        match *name {
            "blink" => assert!(seq.len() < 24),
            "talk" => assert!(seq.len() > 48),
            _ => assert!(
                (24..=48).contains(&seq.len()),
                "{name}: {} frames",
                seq.len()
            ),
        }
        assert_eq!(
            seq[0], neutral,
            "{name}: frame 0 is the performer's neutral"
        );
        let last = seq.last().unwrap();
        let aligned = fit_similarity(last, &neutral);
        assert!(
            aligned.mean_distance(&neutral) < 1e-6 * scale,
            "{name} ends at neutral"
        );
        // Expression magnitude (rigid motion removed).
        let mag: Vec<f64> = seq
            .iter()
            .map(|s| fit_similarity(s, &neutral).mean_distance(&neutral) / scale)
            .collect();
        let (imax, &peak) = mag
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap();
        let apex = fit_similarity(&seq[imax], &neutral);
        let biggest = apex
            .points
            .iter()
            .zip(&neutral.points)
            .map(|(p, q)| p.distance(*q))
            .fold(0.0, f64::max);
        assert!(
            peak > 0.004 && biggest > 0.03 * scale,
            "{name} barely moves: {peak} {biggest}"
        );
        if *name != "talk" {
            assert_eq!(imax, seq.len() / 2, "{name} peaks mid-way");
            for w in mag[..=imax].windows(2) {
                assert!(w[1] >= w[0] - 1e-12, "{name} rises smoothly to the apex");
            }
        }
        // Smooth: sin² easing moves at most π/(n−1) of the peak per frame (talk: visemes
        // cross-fade over ≈ 10 frames); allow 50 % slack for the non-linear error measure.
        let bound = if *name == "talk" {
            0.3
        } else {
            1.5 * std::f64::consts::PI / (seq.len() - 1) as f64
        };
        for w in seq.windows(2) {
            let step = fit_similarity(&w[1], &w[0]).mean_distance(&w[0]) / scale;
            assert!(
                step < bound * peak + 1e-3,
                "{name} jumps by {step} (peak {peak})"
            );
        }
        // There is rigid head motion to remove: the stable points move in the raw frames.
        let stable = Scheme::ibug68().stable;
        let raw = stable
            .iter()
            .map(|&i| seq[seq.len() / 2].points[i].distance(neutral.points[i]))
            .sum::<f64>()
            / stable.len() as f64;
        assert!(raw > 2.0, "{name}: rigid motion {raw} px");
        for s in &seq {
            let b = s.bounds().unwrap();
            assert!(
                b.x0 > 0.0 && b.y0 > 0.0 && b.x1 < 512.0 && b.y1 < 512.0,
                "{name} leaves the image"
            );
        }
    }
    let err = builtin_sequence("wink").unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, Error::Invalid { .. }));
    assert!(
        text.contains("wink") && BUILTIN_SEQUENCES.iter().all(|n| text.contains(n)),
        "{text}"
    );
}
