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
