//! Expression transfer, per frame, in two steps (Yang et al.):
//!
//! 1. **Global** (eq. 1): the source's motion, with its rigid head motion removed, is rotated and
//!    scaled into the target's frame by the similarity `T` that maps the source neutral onto the
//!    target neutral, and added to the target neutral: `C_TE = C_TN + T_lin (C_SE − C_SN)`. The
//!    result is projected into the PCA shape model and reconstructed (eq. 2), giving `C'`.
//! 2. **Local personalised adjustment** (eq. 3–4): per component, the K example pairs whose
//!    neutral component is nearest (Procrustes distance) to the target's are brought into the
//!    target's frame (components of fewer than [`MIN_OWN_ALIGNMENT`] points by the whole
//!    face's similarity, since their own would erase their shape); weights on the simplex minimise `‖C' − Σα S_E‖² + λ‖C_TN − Σα S_N‖²`
//!    ([`crate::qp`]); the component becomes `Σα S_E` ([`LocalForm::Absolute`]) or
//!    `C_TN + Σα (S_E − S_N)` ([`LocalForm::Displacement`]).
//!
//! **Neutral anchoring** (on by default, our addition, justified by the evaluation in the README):
//! the model and the examples cannot reproduce a target's own neutral exactly, so the stages after
//! eq. 1 are applied as a *motion*: `out(C_TE) − out(C_TN) + C_TN`. Invariant: a neutral source
//! frame returns the target neutral unchanged, in every mode.
//!
//! Everything that depends only on the target and the database (neighbours, their alignment, the
//! QP matrices, `out(C_TN)`) is computed once in [`Transfer::new`]; a frame costs one alignment,
//! one projection and seven small QPs.

use std::collections::BTreeMap;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::database::ExpressionDb;
use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::procrustes::{self, Similarity};
use crate::qp;
use crate::scheme::{Component, Scheme};
use crate::shape_model::ShapeModel;

/// Components with at least this many points are aligned to the target on their own in the
/// local step; smaller ones (1- and 2-point brows or eyes of sparse schemes), which a
/// similarity would map exactly onto any other, are aligned with the whole face.
pub const MIN_OWN_ALIGNMENT: usize = 3;

/// Which stage's result [`Transfer::frame`] returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The target neutral, unchanged (the baseline).
    Neutral,
    /// Eq. 1 only: motion vectors added to the target neutral.
    Direct,
    /// Eq. 1 + 2: direct transfer projected into the shape model.
    Pca,
    /// Eq. 1–4: the full method with the local personalised adjustment.
    #[default]
    Full,
}

impl Mode {
    /// Parses `neutral|direct|pca|full`.
    pub fn parse(s: &str) -> Result<Mode> {
        Ok(match s {
            "neutral" => Mode::Neutral,
            "direct" => Mode::Direct,
            "pca" => Mode::Pca,
            "full" => Mode::Full,
            _ => {
                return Err(Error::invalid(
                    format!("unknown mode `{s}`"),
                    "modes are neutral, direct, pca, full",
                ))
            }
        })
    }
}

/// How the local adjustment rebuilds a component from the weights (eq. 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LocalForm {
    /// `Σ α S_E` (the paper's eq. 4).
    Absolute,
    /// `C_TN + Σ α (S_E − S_N)`: keeps the target's own neutral shape exactly.
    Displacement,
}

/// What full mode does with one component (chosen per component by leave-one-person-out
/// validation when a database is built, see [`crate::eval::choose_stages`], so that the full
/// transfer is never worse than doing nothing on that database).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The local personalised adjustment (eq. 3–4).
    #[default]
    Local,
    /// The globally transferred motion `C'` (eq. 1–2), without the local step.
    Transferred,
    /// No motion: the target's neutral component.
    Neutral,
}

/// Per-component parameters of the local adjustment.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocalParams {
    /// Number of nearest example pairs (1..=64).
    pub k: usize,
    /// Weight λ ≥ 0 of the neutral-similarity term of eq. 3.
    pub lambda: f64,
    /// Blend of the local result with `C'` (1 = local only, 0 = skip the local step).
    pub blend: f64,
}

/// Transfer settings. Defaults are the values chosen by the IMM evaluation (see README).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Which stage to return.
    pub mode: Mode,
    /// Eq. 4 form.
    pub form: LocalForm,
    /// Remove the source's rigid head motion (similarity on the scheme's stable points).
    pub remove_rigid: bool,
    /// Apply the stages after eq. 1 as a motion (see module docs).
    pub anchor_neutral: bool,
    /// Add one identity pair `(S_N, S_N)` per database person, so the local step can express
    /// "this component does not move" (see [`ExpressionDb::with_identity_pairs`]).
    pub identity_pairs: bool,
    /// Local parameters per component; missing components use `default_local`.
    pub local: BTreeMap<Component, LocalParams>,
    /// Local parameters for components not in `local`.
    pub default_local: LocalParams,
    /// Full mode's stage per component; components not listed take the database's choice
    /// ([`ExpressionDb::stages`]), else [`Stage::Local`].
    #[serde(default)]
    pub stages: BTreeMap<Component, Stage>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            mode: Mode::Full,
            form: LocalForm::Displacement,
            remove_rigid: true,
            anchor_neutral: true,
            identity_pairs: true,
            local: BTreeMap::new(),
            default_local: LocalParams {
                k: 16,
                lambda: 100.0,
                blend: 1.0,
            },
            stages: BTreeMap::new(),
        }
    }
}

impl Params {
    /// The local parameters of a component.
    pub fn local_for(&self, c: Component) -> LocalParams {
        self.local.get(&c).copied().unwrap_or(self.default_local)
    }
}

/// The precomputed local problem of one component for one target.
#[derive(Clone, Debug)]
struct LocalComponent {
    indices: Vec<usize>,
    stage: Stage,
    params: LocalParams,
    /// Columns: neighbours' expressional components `S_E − C_TN`, in the target's frame.
    s_e: DMatrix<f64>,
    /// Columns: neighbours' neutral components `S_N − C_TN`, in the target's frame.
    s_n: DMatrix<f64>,
    /// `Q = 2(S_Eᵀ S_E + λ S_Nᵀ S_N)` (centred columns).
    q_mat: DMatrix<f64>,
    /// Target neutral component `C_TN` as a vector.
    c_tn: DVector<f64>,
    /// Example indices of the neighbours, nearest first.
    neighbours: Vec<usize>,
}

/// A transfer from one source (performer) onto one target face.
#[derive(Clone, Debug)]
pub struct Transfer {
    scheme: Scheme,
    model: ShapeModel,
    params: Params,
    target: Shape,
    source_neutral: Shape,
    /// Linear part of the similarity source neutral → target neutral.
    to_target: Similarity,
    locals: Vec<LocalComponent>,
    /// `out(C_TN)` of the post-eq.-1 stages, for neutral anchoring.
    neutral_out: Option<Shape>,
}

impl Transfer {
    /// Prepares a transfer. `db` supplies the local examples (it must not contain the target
    /// person for honest use); `model` is the PCA shape model.
    pub fn new(
        scheme: &Scheme,
        model: &ShapeModel,
        db: &ExpressionDb,
        target_neutral: &Shape,
        source_neutral: &Shape,
        params: &Params,
    ) -> Result<Transfer> {
        scheme.check_shape(target_neutral, "the target face")?;
        scheme.check_shape(source_neutral, "the source neutral frame")?;
        if model.mean.len() != scheme.size {
            return Err(Error::invalid(
                "the shape model is for another scheme",
                "train it on this scheme's shapes",
            ));
        }
        let mut t = Transfer {
            scheme: scheme.clone(),
            model: model.clone(),
            params: params.clone(),
            target: target_neutral.clone(),
            source_neutral: source_neutral.clone(),
            to_target: linear_part(procrustes::align(
                &source_neutral.points,
                &target_neutral.points,
            )),
            locals: Vec::new(),
            neutral_out: None,
        };
        if params.mode == Mode::Full {
            if db.examples.is_empty() {
                return Err(Error::invalid(
                    "the expression database is empty",
                    "build one with `facetoon db build`",
                ));
            }
            db.validate(scheme)?;
            let db = if params.identity_pairs {
                db.with_identity_pairs()
            } else {
                db.clone()
            };
            let stages = db.stages.clone();
            t.locals = Component::ALL
                .iter()
                .map(|&c| {
                    let stage = params
                        .stages
                        .get(&c)
                        .or(stages.get(&c))
                        .copied()
                        .unwrap_or_default();
                    t.prepare_local(c, &db, stage)
                })
                .collect::<Result<_>>()?;
        }
        if params.anchor_neutral {
            t.neutral_out = Some(t.post_global(target_neutral)?);
        }
        Ok(t)
    }

    /// The parameters in use.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The target neutral `C_TN`.
    pub fn target(&self) -> &Shape {
        &self.target
    }

    fn prepare_local(
        &self,
        c: Component,
        db: &ExpressionDb,
        stage: Stage,
    ) -> Result<LocalComponent> {
        let params = self.params.local_for(c);
        if params.k == 0 || params.k > 64 || params.lambda.is_nan() || params.lambda < 0.0 {
            return Err(Error::invalid_no_hint(format!(
                "local parameters of `{c}`: K must be 1..=64 and λ ≥ 0"
            )));
        }
        let indices = self.scheme.indices(c);
        let c_tn = self.target.subset(&indices);
        let mut ranked: Vec<(f64, usize, Shape, Shape)> = db
            .examples
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let rigid = procrustes::align_on(&e.expression, &e.neutral, &self.scheme.stable);
                let (s_n, s_e) = (
                    e.neutral.subset(&indices),
                    rigid.apply_shape(&e.expression).subset(&indices),
                );
                // A component of fewer than 3 points (a 2-point brow) would be aligned exactly
                // by its own similarity, which erases its shape: align it with the whole face.
                let to_t = if indices.len() >= MIN_OWN_ALIGNMENT {
                    procrustes::align(&s_n.points, &c_tn.points)
                } else {
                    procrustes::align(&e.neutral.points, &self.target.points)
                };
                let s_n = to_t.apply_shape(&s_n);
                (s_n.mean_distance(&c_tn), i, s_n, to_t.apply_shape(&s_e))
            })
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        ranked.truncate(params.k);
        // Everything is expressed relative to C_TN: since Σα = 1, subtracting the same vector from
        // every column and from the data leaves eq. 3 unchanged, and keeps the QP well scaled.
        let d = indices.len() * 2;
        let c_tn = c_tn.to_vector();
        let s_n = DMatrix::from_fn(d, ranked.len(), |r, j| ranked[j].2.to_vector()[r] - c_tn[r]);
        let s_e = DMatrix::from_fn(d, ranked.len(), |r, j| ranked[j].3.to_vector()[r] - c_tn[r]);
        let zero = DVector::zeros(d);
        let (q_mat, _) = qp::least_squares_terms(&s_e, &zero, &s_n, &zero, params.lambda);
        Ok(LocalComponent {
            indices,
            stage,
            params,
            s_e,
            s_n,
            q_mat,
            c_tn,
            neighbours: ranked.iter().map(|r| r.1).collect(),
        })
    }

    /// The global step, eq. 1: `C_TE = C_TN + T_lin (C_SE − C_SN)` (source rigid motion removed).
    pub fn global(&self, source_frame: &Shape) -> Result<Shape> {
        self.scheme.check_shape(source_frame, "a source frame")?;
        let frame = if self.params.remove_rigid {
            procrustes::align_on(source_frame, &self.source_neutral, &self.scheme.stable)
                .apply_shape(source_frame)
        } else {
            source_frame.clone()
        };
        let motion = frame.displacements_from(&self.source_neutral);
        let motion: Vec<_> = motion
            .iter()
            .map(|&v| self.to_target.apply_vec(v))
            .collect();
        Ok(self.target.add_displacements(&motion))
    }

    /// The stages after eq. 1 (projection, and the local step in full mode), without anchoring.
    fn post_global(&self, c_te: &Shape) -> Result<Shape> {
        let (c_prime, _) = self.model.project(c_te);
        if self.params.mode != Mode::Full {
            return Ok(c_prime);
        }
        let mut out = c_prime.clone();
        for l in &self.locals {
            let part = match l.stage {
                Stage::Local => self.local_component(l, &c_prime.subset(&l.indices))?,
                Stage::Transferred => continue,
                Stage::Neutral => self.target.subset(&l.indices),
            };
            out.set_subset(&l.indices, &part);
        }
        Ok(out)
    }

    /// Eq. 3–4 for one component given its `C'`.
    fn local_component(&self, l: &LocalComponent, c_prime: &Shape) -> Result<Shape> {
        let c = c_prime.to_vector() - &l.c_tn;
        // With C_TN at the origin, eq. 3's linear term is −2 S_Eᵀ C' (the λ term has none).
        let q = l.s_e.transpose() * &c * -2.0;
        let alpha = qp::solve_simplex(&l.q_mat, &q)?;
        let rebuilt = match self.params.form {
            LocalForm::Absolute => &l.s_e * &alpha,
            LocalForm::Displacement => (&l.s_e - &l.s_n) * &alpha,
        };
        let b = l.params.blend;
        Ok(Shape::from_vector(&(&l.c_tn + rebuilt * b + c * (1.0 - b))))
    }

    /// Transfers one source frame, returning the stage chosen by [`Params::mode`].
    pub fn frame(&self, source_frame: &Shape) -> Result<Shape> {
        match self.params.mode {
            Mode::Neutral => {
                self.scheme.check_shape(source_frame, "a source frame")?;
                Ok(self.target.clone())
            }
            Mode::Direct => self.global(source_frame),
            Mode::Pca | Mode::Full => {
                let out = self.post_global(&self.global(source_frame)?)?;
                Ok(match &self.neutral_out {
                    Some(n0) => self.target.add_displacements(&out.displacements_from(n0)),
                    None => out,
                })
            }
        }
    }

    /// Transfers every frame of a sequence.
    pub fn sequence(&self, frames: &[Shape]) -> Result<Vec<Shape>> {
        frames.iter().map(|f| self.frame(f)).collect()
    }

    /// The neighbours (example indices, nearest first) chosen for a component (full mode).
    pub fn neighbours(&self, c: Component) -> Option<&[usize]> {
        let idx = Component::ALL.iter().position(|&x| x == c)?;
        self.locals.get(idx).map(|l| l.neighbours.as_slice())
    }
}

fn linear_part(s: Similarity) -> Similarity {
    Similarity {
        t: kurbo::Vec2::ZERO,
        ..s
    }
}
