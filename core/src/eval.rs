//! Evaluation of expression transfer on real annotated faces (`facetoon eval transfer`).
//!
//! For every target person with a known neutral and expression (e.g. IMM smile), and every
//! other source person, the target's expression is predicted from the source's
//! neutral → expression motion and compared with the target's real expression. The database and
//! the shape model never contain the target person (leave-one-subject-out).
//!
//! Error = mean point distance / outer-eye-corner distance of the target neutral, after removing
//! the rigid head motion between the target's two photos (similarity on the stable points).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::database::ExpressionDb;
use crate::error::Result;
use crate::geometry::Shape;
use crate::procrustes;
use crate::scheme::{Component, Scheme};
use crate::shape_model::ShapeModel;
use crate::transfer::{Mode, Params, Stage, Transfer};

/// One annotated person: a neutral and an expressional shape.
#[derive(Clone, Debug)]
pub struct Subject {
    /// Person id (matches [`crate::database::Example::person`]).
    pub id: String,
    /// Neutral shape.
    pub neutral: Shape,
    /// Expressional shape (the one to predict).
    pub expression: Shape,
}

/// A named method to evaluate.
#[derive(Clone, Debug)]
pub struct Method {
    /// Display name.
    pub name: String,
    /// Transfer parameters.
    pub params: Params,
}

/// Mean errors of one method.
#[derive(Clone, Debug, Serialize)]
pub struct MethodScore {
    /// Method name.
    pub method: String,
    /// Mean normalised error over all points.
    pub overall: f64,
    /// Standard error of `overall` over target persons.
    pub overall_se: f64,
    /// Mean normalised error per component.
    pub components: BTreeMap<String, f64>,
    /// Number of (target, source) predictions.
    pub predictions: usize,
}

/// Evaluation settings.
#[derive(Clone, Debug)]
pub struct Settings {
    /// Variance share kept by the shape model.
    pub variance_share: f64,
    /// Label of the database pairs to use (None = all).
    pub label: Option<String>,
}

/// Runs the leave-one-subject-out evaluation. `targets` and `sources` may be the same list;
/// a person is never their own source.
pub fn evaluate(
    scheme: &Scheme,
    db: &ExpressionDb,
    targets: &[Subject],
    sources: &[Subject],
    methods: &[Method],
    settings: &Settings,
) -> Result<Vec<MethodScore>> {
    let db = match &settings.label {
        Some(l) => db.with_label(l),
        None => db.clone(),
    };
    let mut per_method: Vec<Vec<(f64, BTreeMap<Component, f64>)>> = vec![Vec::new(); methods.len()];
    let mut predictions = 0;
    for t in targets {
        let db_t = db.without_person(&t.id);
        let model = ShapeModel::train(&db_t.training_shapes(), settings.variance_share)?;
        let truth = procrustes::align_on(&t.expression, &t.neutral, &scheme.stable)
            .apply_shape(&t.expression);
        let io = scheme.interocular(&t.neutral);
        for (m, method) in methods.iter().enumerate() {
            let mut acc = (0.0, BTreeMap::new(), 0usize);
            for s in sources.iter().filter(|s| s.id != t.id) {
                let tr = Transfer::new(
                    scheme,
                    &model,
                    &db_t,
                    &t.neutral,
                    &s.neutral,
                    &method.params,
                )?;
                let pred = tr.frame(&s.expression)?;
                acc.0 += pred.mean_distance(&truth) / io;
                for c in Component::ALL {
                    let idx = scheme.indices(c);
                    let e = pred.subset(&idx).mean_distance(&truth.subset(&idx)) / io;
                    *acc.1.entry(c).or_insert(0.0) += e;
                }
                acc.2 += 1;
            }
            if m == 0 {
                predictions += acc.2;
            }
            let n = acc.2.max(1) as f64;
            per_method[m].push((
                acc.0 / n,
                acc.1.into_iter().map(|(c, v)| (c, v / n)).collect(),
            ));
        }
    }
    Ok(methods
        .iter()
        .zip(per_method)
        .map(|(m, rows)| score(&m.name, &rows, predictions))
        .collect())
}

fn score(name: &str, rows: &[(f64, BTreeMap<Component, f64>)], predictions: usize) -> MethodScore {
    let n = rows.len().max(1) as f64;
    let mean = rows.iter().map(|r| r.0).sum::<f64>() / n;
    let var = rows.iter().map(|r| (r.0 - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    let mut components = BTreeMap::new();
    for c in Component::ALL {
        let v = rows
            .iter()
            .map(|r| r.1.get(&c).copied().unwrap_or(0.0))
            .sum::<f64>()
            / n;
        components.insert(c.name().to_string(), v);
    }
    MethodScore {
        method: name.to_string(),
        overall: mean,
        overall_se: (var / n).sqrt(),
        components,
        predictions,
    }
}

/// A Markdown table of scores (values ×100, i.e. percent of the eye-corner distance).
pub fn markdown_table(scores: &[MethodScore]) -> String {
    let comps: Vec<&str> = Component::ALL.iter().map(|c| c.name()).collect();
    let mut s = format!(
        "| method | overall | {} |\n|---|---|{}\n",
        comps.join(" | "),
        "---|".repeat(comps.len())
    );
    for m in scores {
        let cells: Vec<String> = comps
            .iter()
            .map(|c| format!("{:.2}", 100.0 * m.components[*c]))
            .collect();
        s.push_str(&format!(
            "| {} | {:.2} ± {:.2} | {} |\n",
            m.method,
            100.0 * m.overall,
            100.0 * m.overall_se,
            cells.join(" | ")
        ));
    }
    s
}

/// Most sources per target in [`choose_stages`] (the first ones by person id): bounds the cost
/// of `db build` to about `persons × 12` transfers per stage.
pub const CHOICE_SOURCES: usize = 12;

/// Leave-one-person-out errors per component (mean point error / IOD) of the three stages of
/// full mode, and the best stage of each component: what [`ExpressionDb::stages`] stores.
#[derive(Clone, Debug, Serialize)]
pub struct StageChoice {
    /// Error per component of keeping the neutral, of the transferred motion (eq. 1–2), and
    /// of the local step (eq. 1–4).
    pub errors: BTreeMap<Component, [f64; 3]>,
    /// The stage with the smallest error, per component.
    pub stages: BTreeMap<Component, Stage>,
    /// Number of (target, source) predictions per stage.
    pub predictions: usize,
}

/// Chooses full mode's stage per component on `db` itself: every person with a non-identity
/// pair is a target in turn, predicted from up to [`CHOICE_SOURCES`] other persons' pairs of
/// the same kind, with the database and the shape model never containing the target. A
/// component keeps the local step only where it beats both keeping the transferred motion and
/// keeping the neutral; so on this database full mode is never worse than doing nothing.
pub fn choose_stages(
    scheme: &Scheme,
    db: &ExpressionDb,
    variance_share: f64,
) -> Result<StageChoice> {
    let subjects: Vec<Subject> = db
        .examples
        .iter()
        .filter(|e| e.label != "neutral" && e.neutral != e.expression)
        .map(|e| Subject {
            id: e.person.clone(),
            neutral: e.neutral.clone(),
            expression: e.expression.clone(),
        })
        .collect();
    if db.persons().len() < 3 || subjects.len() < 3 {
        return Err(crate::error::Error::invalid(
            "choosing the transfer stages needs pairs of at least 3 persons",
            "add more persons to the database",
        ));
    }
    let all = |stage| Component::ALL.iter().map(|&c| (c, stage)).collect();
    let methods: Vec<Method> = [
        (Mode::Neutral, Stage::Local),
        (Mode::Pca, Stage::Local),
        (Mode::Full, Stage::Local),
    ]
    .iter()
    .map(|&(mode, stage)| Method {
        name: format!("{mode:?}"),
        params: Params {
            mode,
            stages: all(stage),
            ..Params::default()
        },
    })
    .collect();
    let mut errors: BTreeMap<Component, [f64; 3]> = BTreeMap::new();
    let mut predictions = 0;
    let mut n_targets = 0.0;
    let settings = Settings {
        variance_share,
        label: None,
    };
    for t in &subjects {
        let sources: Vec<Subject> = subjects
            .iter()
            .filter(|s| s.id != t.id)
            .take(CHOICE_SOURCES)
            .cloned()
            .collect();
        let scores = evaluate(
            scheme,
            db,
            std::slice::from_ref(t),
            &sources,
            &methods,
            &settings,
        )?;
        predictions += scores[0].predictions;
        n_targets += 1.0;
        for c in Component::ALL {
            let e = errors.entry(c).or_insert([0.0; 3]);
            for (m, s) in scores.iter().enumerate() {
                e[m] += s.components[c.name()];
            }
        }
    }
    for e in errors.values_mut() {
        for v in e.iter_mut() {
            *v /= n_targets;
        }
    }
    let stages = errors
        .iter()
        .map(|(&c, e)| {
            // Ties go to the simpler stage: neutral, then transferred.
            let stage = if e[0] <= e[1] && e[0] <= e[2] {
                Stage::Neutral
            } else if e[1] <= e[2] {
                Stage::Transferred
            } else {
                Stage::Local
            };
            (c, stage)
        })
        .collect();
    Ok(StageChoice {
        errors,
        stages,
        predictions,
    })
}
