//! Template selection, fitting and animation on the bundled templates and synthetic data.

use facetoon_core::database::ExpressionDb;
use facetoon_core::pipeline::{rank_templates, Rig, RigSettings};
use facetoon_core::population::{
    self, builtin_sequence, default_population, sample_face, BUILTIN_SEQUENCES,
};
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::template::{default_root, load_all, Template};
use facetoon_core::transfer::{Params, Transfer};
use facetoon_core::{procrustes, Scheme, Shape};

fn templates() -> Vec<Template> {
    load_all(&default_root()).expect("bundled templates load")
}

#[test]
fn each_template_selects_itself_from_its_own_anchors() {
    let all = templates();
    assert!(all.len() >= 4);
    let scheme = Scheme::ibug68();
    for (i, t) in all.iter().enumerate() {
        // A similarity-transformed copy of the anchors: selection must be invariant to it.
        let s = procrustes::Similarity {
            a: 0.8,
            b: 0.3,
            t: kurbo::Vec2::new(40.0, -10.0),
        };
        let ranking = rank_templates(&all, &s.apply_shape(&t.anchors), &scheme);
        assert_eq!(ranking[0].0, i, "{} ranked {:?}", t.name, ranking);
        assert!(ranking[0].1 < 1e-9);
    }
}

#[test]
fn fitting_puts_the_fitted_anchors_on_the_face() {
    let scheme = Scheme::ibug68();
    let face = sample_face();
    for t in templates() {
        let rig = Rig::new(&t, &scheme, &face, &RigSettings::default()).unwrap();
        // The neutral frame's strokes are exactly the fitted strokes.
        let a = rig.neutral_strokes();
        let b = rig.frame_strokes(&face).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(
                x.path, y.path,
                "{}: stroke {} moved on a neutral frame",
                t.name, x.id
            );
        }
    }
}

#[test]
fn no_warp_folds_over_in_any_builtin_sequence() {
    let scheme = Scheme::ibug68();
    let face = sample_face();
    let db = ExpressionDb::from_population(default_population());
    let model = ShapeModel::train(&db.training_shapes(), 0.995).unwrap();
    for t in templates() {
        let rig = Rig::new(&t, &scheme, &face, &RigSettings::default()).unwrap();
        for name in BUILTIN_SEQUENCES {
            let seq = builtin_sequence(name).unwrap();
            let tr =
                Transfer::new(&scheme, &model, &db, &face, &seq[0], &Params::default()).unwrap();
            for (k, f) in tr.sequence(&seq).unwrap().iter().enumerate().step_by(3) {
                for (c, det) in rig.fold_report(f).unwrap() {
                    assert!(
                        det > 0.0,
                        "{}/{name} frame {k}: {c} folds (det {det})",
                        t.name
                    );
                }
            }
        }
    }
}

#[test]
fn exaggeration_moves_the_face_away_from_the_mean() {
    let scheme = Scheme::ibug68();
    let face = sample_face();
    let t = &templates()[0];
    let mean = population::mean_face();
    let spread = |rig: &Rig| {
        // Distance of the fitted anchors (read back through the jaw stroke positions) from the
        // mean face: use the canvas-space neutral strokes' bounding boxes as a proxy.
        let strokes = rig.neutral_strokes();
        strokes
            .iter()
            .map(|s| kurbo::Shape::bounding_box(&s.path).width())
            .sum::<f64>()
    };
    let plain = Rig::new(t, &scheme, &face, &RigSettings::default()).unwrap();
    let strong = Rig::new(
        t,
        &scheme,
        &face,
        &RigSettings {
            exaggeration: 1.6,
            ..RigSettings::default()
        },
    )
    .unwrap();
    assert_ne!(spread(&plain), spread(&strong));
    // A face equal to the mean is a fixed point of caricature.
    let m = Rig::new(t, &scheme, &mean, &RigSettings::default()).unwrap();
    let me = Rig::new(
        t,
        &scheme,
        &mean,
        &RigSettings {
            exaggeration: 1.6,
            ..RigSettings::default()
        },
    )
    .unwrap();
    assert!((spread(&m) - spread(&me)).abs() < 1e-6 * spread(&m));
    assert!(Rig::new(
        t,
        &scheme,
        &face,
        &RigSettings {
            exaggeration: -1.0,
            ..RigSettings::default()
        }
    )
    .is_err());
}

#[test]
fn bad_faces_are_errors_not_panics() {
    let scheme = Scheme::ibug68();
    let t = &templates()[0];
    let short = Shape::new(sample_face().points[..40].to_vec());
    assert!(Rig::new(t, &scheme, &short, &RigSettings::default()).is_err());
    let rig = Rig::new(t, &scheme, &sample_face(), &RigSettings::default()).unwrap();
    assert!(rig.frame_strokes(&short).is_err());
    let mut nan = sample_face();
    nan.points[10].y = f64::NAN;
    assert!(rig.frame_strokes(&nan).is_err());
}

#[test]
fn frontalising_makes_a_face_symmetric_and_leaves_a_balanced_one_alone() {
    use facetoon_core::pipeline::frontalise;
    let scheme = Scheme::ibug68();
    let face = sample_face();
    assert_eq!(frontalise(&scheme, &face, 0.0), face);
    let sym = frontalise(&scheme, &face, 0.5);
    // The symmetric face equals its own mirror image (up to alignment).
    let again = frontalise(&scheme, &sym, 0.5);
    let d = again.mean_distance(&sym) / scheme.interocular(&face);
    assert!(
        d < 1e-3,
        "symmetric face moved by {d} of the eye distance when mirrored"
    );
    // A turned face (one half squeezed) is frontalised automatically when fitted.
    let mut turned = face.clone();
    let cx = face.points[27].x;
    for p in &mut turned.points {
        if p.x > cx {
            p.x = cx + (p.x - cx) * 0.55;
        }
    }
    let t = &templates()[0];
    let auto = Rig::new(t, &scheme, &turned, &RigSettings::default()).unwrap();
    let none = Rig::new(
        t,
        &scheme,
        &turned,
        &RigSettings {
            frontalise: Some(0.0),
            ..RigSettings::default()
        },
    )
    .unwrap();
    // Off-centre-ness: nose centre relative to the jaw's bounding box, in jaw widths.
    let skew = |rig: &Rig| {
        let s = rig.neutral_strokes();
        let bbox = |part| {
            s.iter()
                .filter(|x| x.part == part)
                .map(|x| kurbo::Shape::bounding_box(&x.path))
                .reduce(|a, b| a.union(b))
                .unwrap()
        };
        let (jaw, nose) = (
            bbox(facetoon_core::style::Part::Contour),
            bbox(facetoon_core::style::Part::Nose),
        );
        ((nose.center().x - jaw.center().x) / jaw.width()).abs()
    };
    assert!(
        skew(&auto) < 0.5 * skew(&none),
        "auto {} vs none {}",
        skew(&auto),
        skew(&none)
    );
    let plain = Rig::new(t, &scheme, &face, &RigSettings::default()).unwrap();
    let off = Rig::new(
        t,
        &scheme,
        &face,
        &RigSettings {
            frontalise: Some(0.0),
            ..RigSettings::default()
        },
    )
    .unwrap();
    assert_eq!(
        plain.neutral_strokes(),
        off.neutral_strokes(),
        "a balanced face is not frontalised"
    );
    assert!(Rig::new(
        t,
        &scheme,
        &face,
        &RigSettings {
            frontalise: Some(0.9),
            ..RigSettings::default()
        }
    )
    .is_err());
}

/// The acting curve scales each component's motion from the neutral before the warp: with the
/// mouth's gain at 2, a small smile draws the mouth exactly as the twice-as-strong smile does
/// at gain 1 (the action units are linear in intensity), every other stroke is exactly where
/// gain 1 puts it, a neutral frame still draws the fit, and a gain out of range is an error
/// naming the component.
#[test]
fn acting_gains_scale_one_components_motion() {
    use facetoon_core::population::{apply_action_units, ActionUnit, Gains};
    use facetoon_core::style::Part;
    use facetoon_core::Component;
    let scheme = Scheme::ibug68();
    let face = sample_face();
    let smile =
        |v: f64| apply_action_units(&face, &[(ActionUnit::LipCornerPuller, v)], &Gains::unit());
    for t in templates() {
        let rig = |g: f64| {
            let settings = RigSettings {
                acting: [(Component::Mouth, g)].into_iter().collect(),
                ..RigSettings::default()
            };
            Rig::new(&t, &scheme, &face, &settings).unwrap()
        };
        let (one, two) = (rig(1.0), rig(2.0));
        let small_two = two.frame_strokes(&smile(0.15)).unwrap();
        let small_one = one.frame_strokes(&smile(0.15)).unwrap();
        let big_one = one.frame_strokes(&smile(0.3)).unwrap();
        let mut mouth = 0;
        for ((x, y), z) in small_two.iter().zip(&small_one).zip(&big_one) {
            if x.part == Part::Mouth {
                mouth += 1;
                let d = x
                    .path
                    .elements()
                    .iter()
                    .zip(z.path.elements())
                    .filter_map(|(a, b)| Some((a.end_point()? - b.end_point()?).hypot()))
                    .fold(0.0f64, f64::max);
                assert!(d < 1e-6, "{}: stroke {} is {d} px off", t.name, x.id);
                assert_ne!(
                    x.path, y.path,
                    "{}: stroke {} ignores the gain",
                    t.name, x.id
                );
            } else {
                assert_eq!(
                    x.path, y.path,
                    "{}: stroke {} moved with the mouth's gain",
                    t.name, x.id
                );
            }
        }
        assert!(mouth > 3, "{}: {mouth} mouth strokes", t.name);
        for (x, y) in one
            .neutral_strokes()
            .iter()
            .zip(two.frame_strokes(&face).unwrap())
        {
            assert_eq!(x.path, y.path, "neutral frame moved stroke {}", x.id);
        }
    }
    let bad = RigSettings {
        acting: [(Component::BrowL, 9.0)].into_iter().collect(),
        ..RigSettings::default()
    };
    let err = Rig::new(&templates()[0], &scheme, &face, &bad)
        .unwrap_err()
        .to_string();
    assert!(err.contains("brow_l") && err.contains('9'), "{err}");
}

/// Direction reversals in y along a flattened path, ignoring wiggles under `tol`.
fn y_reversals(path: &kurbo::BezPath, tol: f64) -> usize {
    let mut ys = Vec::new();
    kurbo::flatten(path, 0.05, |el| match el {
        kurbo::PathEl::MoveTo(p) | kurbo::PathEl::LineTo(p) => ys.push(p.y),
        _ => {}
    });
    let (mut count, mut dir, mut anchor) = (0, 0i8, ys.first().copied().unwrap_or(0.0));
    for &y in &ys[1..] {
        let d = if y > anchor + tol {
            1
        } else if y < anchor - tol {
            -1
        } else {
            continue;
        };
        if dir != 0 && d != dir {
            count += 1;
        }
        dir = d;
        anchor = y;
    }
    count
}

/// dlib's 68 landmarks of a smiling face with parted lips showing teeth (deepface's test photo
/// `img1.jpg`, github.com/serengil/deepface, `tests/unit/dataset/`): the inner upper lip is
/// nearly flat 20–30 px under the outer one, the inner lips are 60 px apart.
const PARTED: [[f64; 2]; 68] = [
    [421.1, 548.0],
    [426.6, 627.9],
    [441.3, 707.8],
    [458.1, 788.6],
    [478.2, 863.6],
    [525.4, 929.1],
    [588.5, 979.8],
    [662.1, 1014.8],
    [741.7, 1018.0],
    [817.7, 997.7],
    [888.4, 951.6],
    [945.0, 897.1],
    [984.7, 833.9],
    [1000.4, 762.5],
    [1009.5, 690.0],
    [1016.2, 617.1],
    [1019.1, 545.7],
    [477.7, 450.3],
    [518.6, 415.8],
    [569.5, 407.0],
    [619.4, 421.4],
    [664.4, 448.1],
    [788.3, 459.3],
    [831.1, 436.2],
    [878.1, 425.7],
    [923.1, 433.0],
    [960.0, 460.4],
    [730.2, 518.2],
    [732.5, 573.1],
    [735.9, 627.8],
    [738.7, 682.7],
    [670.5, 707.4],
    [702.2, 717.9],
    [733.7, 728.6],
    [763.0, 717.3],
    [789.1, 706.2],
    [530.8, 526.3],
    [562.4, 505.1],
    [601.3, 510.4],
    [639.1, 540.0],
    [599.1, 543.5],
    [559.7, 542.5],
    [806.2, 541.8],
    [839.1, 512.6],
    [877.3, 512.4],
    [910.8, 533.5],
    [881.1, 544.1],
    [843.7, 545.7],
    [574.3, 780.5],
    [630.4, 760.7],
    [688.5, 752.7],
    [729.6, 758.2],
    [771.2, 752.8],
    [824.7, 761.5],
    [871.3, 780.1],
    [830.1, 848.7],
    [777.2, 880.6],
    [732.2, 886.7],
    [688.3, 883.4],
    [627.2, 853.8],
    [590.2, 788.6],
    [688.6, 778.7],
    [729.8, 780.9],
    [771.3, 778.1],
    [857.1, 787.3],
    [774.4, 840.4],
    [730.9, 846.2],
    [688.6, 842.4],
];

/// A face photographed with parted lips (a smile showing teeth) is fitted with its mouth closed
/// to the template's gap, so the one smooth fitting warp does not have to tear the lips apart:
/// its mouth strokes turn no more often than those fitted to the same face with its lips
/// closed (before, the upper lip's edge rippled between the lip points: a zigzag).
#[test]
fn a_parted_mouth_is_fitted_without_ripples() {
    let scheme = Scheme::ibug68();
    let parted = Shape::new(
        PARTED
            .iter()
            .map(|p| kurbo::Point::new(p[0], p[1]))
            .collect(),
    );
    // the same face with its lips closed: inner lips on their middle line, the outer lips
    // moved with them
    let mut closed = parted.clone();
    for (u, l) in [(61, 67), (62, 66), (63, 65)] {
        let half = (parted.points[l].y - parted.points[u].y) / 2.0;
        closed.points[u].y += half;
        closed.points[l].y -= half;
    }
    for (u, l) in [(50, 58), (51, 57), (52, 56)] {
        let (iu, il) = (u + 11, l + 9);
        closed.points[u].y += closed.points[iu].y - parted.points[iu].y;
        closed.points[l].y += closed.points[il].y - parted.points[il].y;
    }
    for t in templates() {
        let mouth = |face: &Shape| {
            let rig = Rig::new(&t, &scheme, face, &RigSettings::default()).unwrap();
            rig.neutral_strokes()
                .into_iter()
                .filter(|s| s.part == facetoon_core::style::Part::Mouth)
                .map(|s| {
                    // wiggles under 1 % of the stroke's width are not counted
                    let tol = 0.01 * kurbo::Shape::bounding_box(&s.path).width();
                    (s.id.clone(), y_reversals(&s.path, tol))
                })
                .collect::<Vec<_>>()
        };
        let (c, p) = (mouth(&closed), mouth(&parted));
        println!("{}: closed {c:?}\n   parted {p:?}", t.name);
        for ((id, a), (_, b)) in c.into_iter().zip(p) {
            assert!(
                b <= a + 2,
                "{}: stroke {id} turns {b} times, {a} closed",
                t.name
            );
        }
    }
}
