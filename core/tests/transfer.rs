//! Expression transfer invariants on the bundled synthetic population and on real IMM faces.

use std::path::PathBuf;

use facetoon_core::database::ExpressionDb;
use facetoon_core::population::{self, builtin_sequence, default_population, sample_face};
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::transfer::{LocalForm, Mode, Params, Transfer};
use facetoon_core::{procrustes, Scheme, Shape};

fn setup() -> (Scheme, ExpressionDb, ShapeModel) {
    let db = ExpressionDb::from_population(default_population());
    let share = 0.995;
    let model = ShapeModel::train(&db.training_shapes(), share).unwrap();
    (Scheme::ibug68(), db, model)
}

#[test]
fn a_neutral_frame_changes_nothing_in_every_mode() {
    let (scheme, db, model) = setup();
    let face = sample_face();
    let source = population::performer_neutral();
    for mode in [Mode::Neutral, Mode::Direct, Mode::Pca, Mode::Full] {
        for form in [LocalForm::Absolute, LocalForm::Displacement] {
            let p = Params {
                mode,
                form,
                ..Params::default()
            };
            let t = Transfer::new(&scheme, &model, &db, &face, &source, &p).unwrap();
            let out = t.frame(&source).unwrap();
            assert!(
                out.mean_distance(&face) < 1e-9,
                "{mode:?}/{form:?}: moved by {}",
                out.mean_distance(&face)
            );
        }
    }
}

#[test]
fn rigid_head_motion_of_the_source_is_removed() {
    let (scheme, db, model) = setup();
    let face = sample_face();
    let source = population::performer_neutral();
    let moved = procrustes::Similarity {
        a: 1.05 * 0.1f64.cos(),
        b: 1.05 * 0.1f64.sin(),
        t: kurbo::Vec2::new(12.0, -7.0),
    }
    .apply_shape(&source);
    let t = Transfer::new(&scheme, &model, &db, &face, &source, &Params::default()).unwrap();
    assert!(t.frame(&moved).unwrap().mean_distance(&face) < 1e-6);
    let keep = Params {
        remove_rigid: false,
        mode: Mode::Direct,
        ..Params::default()
    };
    let t = Transfer::new(&scheme, &model, &db, &face, &source, &keep).unwrap();
    assert!(
        t.frame(&moved).unwrap().mean_distance(&face) > 5.0,
        "without removal the head motion is transferred"
    );
}

#[test]
fn direct_transfer_is_equation_1() {
    // C_TE = C_TN + sR (C_SE − C_SN), with sR from the source-neutral → target-neutral similarity.
    let (scheme, db, model) = setup();
    let face = sample_face();
    let seq = builtin_sequence("surprise").unwrap();
    let p = Params {
        mode: Mode::Direct,
        remove_rigid: false,
        ..Params::default()
    };
    let t = Transfer::new(&scheme, &model, &db, &face, &seq[0], &p).unwrap();
    let frame = &seq[seq.len() / 2];
    let out = t.frame(frame).unwrap();
    let s = procrustes::align(&seq[0].points, &face.points);
    for i in 0..68 {
        let expected = face.points[i] + s.apply_vec(frame.points[i] - seq[0].points[i]);
        assert!((out.points[i] - expected).hypot() < 1e-9);
    }
}

#[test]
fn a_person_in_the_database_gets_their_own_expression_back() {
    // Source = target = a database person: the local step should find their own pair.
    let (scheme, db, model) = setup();
    let person = &default_population().people[3];
    for (label, truth) in person.expressions.iter().take(6) {
        let p = Params {
            mode: Mode::Full,
            ..Params::default()
        };
        let t = Transfer::new(&scheme, &model, &db, &person.neutral, &person.neutral, &p).unwrap();
        let out = t.frame(truth).unwrap();
        let io = scheme.interocular(&person.neutral);
        let err = out.mean_distance(truth) / io;
        let motion = truth.mean_distance(&person.neutral) / io;

        assert!(
            err < 0.4 * motion && err < 0.01,
            "{label}: error {err:.4} vs motion {motion:.4}"
        );
    }
}

#[test]
fn transfer_moves_the_target_like_the_performer() {
    // The transferred apex of `happy` widens the mouth, of `surprise` opens it and raises the brows.
    let (scheme, db, model) = setup();
    let face = sample_face();
    let apex = |name: &str| {
        let seq = builtin_sequence(name).unwrap();
        let t = Transfer::new(&scheme, &model, &db, &face, &seq[0], &Params::default()).unwrap();
        let out = t.sequence(&seq).unwrap();
        out.into_iter()
            .max_by(|a, b| a.mean_distance(&face).total_cmp(&b.mean_distance(&face)))
            .unwrap()
    };
    let width = |s: &Shape| s.points[54].x - s.points[48].x;
    let gap = |s: &Shape| s.points[66].y - s.points[62].y;
    let brow = |s: &Shape| s.points[19].y + s.points[24].y;
    let happy = apex("happy");
    assert!(width(&happy) > width(&face) + 2.0, "smile widens the mouth");
    let surprise = apex("surprise");
    assert!(
        gap(&surprise) > gap(&face) + 8.0,
        "surprise opens the mouth"
    );
    assert!(
        brow(&surprise) < brow(&face) - 4.0,
        "surprise raises the brows (y down)"
    );
}

#[test]
fn bad_inputs_are_errors() {
    let (scheme, db, model) = setup();
    let face = sample_face();
    let short = Shape::new(face.points[..60].to_vec());
    assert!(Transfer::new(&scheme, &model, &db, &short, &face, &Params::default()).is_err());
    let t = Transfer::new(&scheme, &model, &db, &face, &face, &Params::default()).unwrap();
    assert!(t.frame(&short).is_err());
    let mut nan = face.clone();
    nan.points[3].x = f64::NAN;
    assert!(t.frame(&nan).is_err());
    let empty = ExpressionDb::new("ibug68");
    assert!(Transfer::new(&scheme, &model, &empty, &face, &face, &Params::default()).is_err());
}

fn imm_dir() -> Option<PathBuf> {
    let mut d = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    loop {
        let c = d.join("shared/data/imm_face_db");
        if c.is_dir() {
            return Some(c);
        }
        if !d.pop() {
            return None;
        }
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn on_imm_the_default_beats_neutral_on_the_mouth_and_direct_overall() {
    let Some(dir) = imm_dir() else {
        eprintln!("skipped: shared/data/imm_face_db not found");
        return;
    };
    use facetoon_core::eval::{evaluate, Method, Settings, Subject};
    let db = facetoon_core::database::build_imm(&dir, &Default::default()).unwrap();
    let subjects: Vec<Subject> = db
        .examples
        .iter()
        .filter(|e| e.label == "smile")
        .take(12)
        .map(|e| Subject {
            id: e.person.clone(),
            neutral: e.neutral.clone(),
            expression: e.expression.clone(),
        })
        .collect();
    let d = Params::default();
    let methods = vec![
        Method {
            name: "neutral".into(),
            params: Params {
                mode: Mode::Neutral,
                ..d.clone()
            },
        },
        Method {
            name: "direct".into(),
            params: Params {
                mode: Mode::Direct,
                ..d.clone()
            },
        },
        Method {
            name: "full".into(),
            params: d,
        },
    ];
    let scheme = Scheme::builtin("imm58").unwrap();
    let s = evaluate(
        &scheme,
        &db,
        &subjects,
        &subjects,
        &methods,
        &Settings {
            variance_share: 0.98,
            label: Some("smile".into()),
        },
    )
    .unwrap();
    let (neutral, direct, full) = (&s[0], &s[1], &s[2]);
    assert!(
        full.components["mouth"] < 0.95 * neutral.components["mouth"],
        "{s:?}"
    );
    assert!(full.overall < 0.85 * direct.overall, "{s:?}");
}

/// Issue 10: with the stage per component chosen at build time (leave-one-person-out on
/// persons other than the evaluated ones), full transfer is never worse than keeping the
/// neutral, on any component.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn on_imm_stage_choice_makes_full_no_worse_than_neutral_per_component() {
    let Some(dir) = imm_dir() else {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI: shared/data/imm_face_db is missing"
        );
        eprintln!("skipped: shared/data/imm_face_db not found");
        return;
    };
    use facetoon_core::eval::{choose_stages, evaluate, Method, Settings, Subject};
    let db = facetoon_core::database::build_imm(&dir, &Default::default()).unwrap();
    let scheme = Scheme::builtin("imm58").unwrap();
    let persons: Vec<String> = db.persons().into_iter().map(String::from).collect();
    let (held_out, rest) = persons.split_at(12);
    let mut choice_db = db.clone();
    choice_db.examples.retain(|e| rest.contains(&e.person));
    let choice = choose_stages(&scheme, &choice_db, 0.995).unwrap();
    let mut db = db;
    db.stages = choice.stages.clone();
    let subjects: Vec<Subject> = db
        .examples
        .iter()
        .filter(|e| e.label == "smile" && held_out.contains(&e.person))
        .map(|e| Subject {
            id: e.person.clone(),
            neutral: e.neutral.clone(),
            expression: e.expression.clone(),
        })
        .collect();
    let d = Params::default();
    let methods = vec![
        Method {
            name: "neutral".into(),
            params: Params {
                mode: Mode::Neutral,
                ..d.clone()
            },
        },
        Method {
            name: "full".into(),
            params: d,
        },
    ];
    let s = evaluate(
        &scheme,
        &db,
        &subjects,
        &subjects,
        &methods,
        &Settings {
            variance_share: 0.995,
            label: None,
        },
    )
    .unwrap();
    eprintln!(
        "stages {:?}\nneutral {:?}\nfull {:?}",
        choice.stages, s[0].components, s[1].components
    );
    for (c, n) in &s[0].components {
        let f = s[1].components[c];
        assert!(f <= n + 1e-9, "{c}: full {f} > neutral {n}");
    }
    assert!(
        s[1].components["mouth"] < 0.95 * s[0].components["mouth"],
        "{s:?}"
    );
}
