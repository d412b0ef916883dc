//! Parameter sweep behind the README's evaluation: leave-one-subject-out smile prediction on the
//! IMM face database for a grid of K and λ, both eq.-4 forms.
//!
//! `cargo run --release -p facetoon-core --example tune_transfer -- [smile|all]` with optional
//! environment variables `KS=4,8,16`, `LS=1,10,100` (grids), `IDENT=1` (identity pairs) and
//! `SHARE=0.995` (shape-model variance share). Needs `../shared/data/imm_face_db`.
use facetoon_core::{database, eval, transfer::*, Scheme};
use std::collections::BTreeSet;
use std::path::Path;

fn main() {
    let dir = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../shared/data/imm_face_db"
    ));
    let scheme = Scheme::builtin("imm58").unwrap();
    let mut db = database::build_imm(dir, &BTreeSet::new()).unwrap();
    let subjects: Vec<eval::Subject> = db
        .examples
        .iter()
        .filter(|e| e.label == "smile")
        .map(|e| eval::Subject {
            id: e.person.clone(),
            neutral: e.neutral.clone(),
            expression: e.expression.clone(),
        })
        .collect();
    let args: Vec<String> = std::env::args().collect();
    let label = args.get(1).filter(|s| *s != "all").cloned();
    if let Some(l) = &label {
        db = db.with_label(l);
    }

    let ks: Vec<usize> = std::env::var("KS")
        .unwrap_or("4,8,16".into())
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let ls: Vec<f64> = std::env::var("LS")
        .unwrap_or("1,10,100".into())
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let label: Option<String> = None;
    let mut methods = vec![];
    for (name, mode) in [
        ("neutral", Mode::Neutral),
        ("direct", Mode::Direct),
        ("pca", Mode::Pca),
    ] {
        methods.push(eval::Method {
            name: name.into(),
            params: Params {
                mode,
                ..Params::default()
            },
        });
    }
    for &k in &ks {
        for &lambda in &ls {
            for form in [LocalForm::Absolute, LocalForm::Displacement] {
                let p = Params {
                    identity_pairs: std::env::var("IDENT").is_ok(),
                    form,
                    default_local: LocalParams {
                        k,
                        lambda,
                        blend: 1.0,
                    },
                    ..Params::default()
                };
                methods.push(eval::Method {
                    name: format!("full k={k} l={lambda} {form:?}"),
                    params: p,
                });
            }
        }
    }
    let s = eval::evaluate(
        &scheme,
        &db,
        &subjects,
        &subjects,
        &methods,
        &eval::Settings {
            variance_share: std::env::var("SHARE")
                .map(|s| s.parse().unwrap())
                .unwrap_or(0.98),
            label,
        },
    )
    .unwrap();
    println!("{}", eval::markdown_table(&s));
}
