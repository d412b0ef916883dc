//! One render session: the face, the templates and the chosen template, the rig, the style and
//! the performer's sequence, kept between renders so that an edit re-does only what it needs.
//!
//! A front end (the command line's `render`, `animate`, their watch mode and the preview server)
//! describes what to draw with [`Settings`] and hands over the few things only it knows how to
//! read through [`Inputs`] (photos, the styles linked into the program). [`Session::update`]
//! takes the files that changed and recomputes along the dependencies:
//!
//! | changed            | redone                                                    |
//! |--------------------|-----------------------------------------------------------|
//! | a style or preset  | the style; the rig only when its β or acting gains change |
//! | a template         | template choice and fitting (the rig)                     |
//! | the sequence       | the transfer                                              |
//! | the face           | the transfer, template choice and fitting                 |
//!
//! An update that fails changes nothing: the last good state stays and the failed stages stay
//! pending, so the next update retries them. Messages name files and say what is wrong; they do
//! not name command-line options (the front end adds those).

pub mod watch;

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::database::ExpressionDb;
use crate::error::{Error, Result};
use crate::pipeline::{self, Rig, RigSettings};
use crate::plugin::Chosen;
use crate::population;
use crate::scene::Scene;
use crate::select::Appearance;
use crate::shape_model::ShapeModel;
use crate::style::{Palette, Stroke};
use crate::template::{self, Template};
use crate::transfer::{Params, Transfer};
use crate::{Scheme, Shape};

/// Share of variance kept by shape models trained on the fly.
pub const VARIANCE_SHARE: f64 = 0.995;

/// Largest caricature factor: beyond it caricatures fold over themselves (the face is warped
/// through itself), so larger values are refused rather than drawn as a tangle of lines.
pub const MAX_EXAGGERATE: f64 = 4.0;

/// Largest expression intensity (1 = as performed).
pub const MAX_INTENSITY: f64 = 5.0;

/// What the session animates.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// The neutral face only.
    Neutral,
    /// The apex (the frame furthest from the first) of a sequence, e.g. `builtin:happy`.
    Apex(String),
    /// Every frame of a sequence.
    Sequence(String),
}

/// How the performer's expressions are transferred.
#[derive(Clone, Debug)]
pub struct TransferSettings {
    /// Expression database file (default: the bundled synthetic one, ibug68 only).
    pub db: Option<PathBuf>,
    /// PCA shape model file (default: trained on the database's shapes).
    pub model: Option<PathBuf>,
    /// The transfer's parameters.
    pub params: Params,
    /// Scale of each frame's motion from the target neutral (1 = as performed).
    pub intensity: f64,
}

impl Default for TransferSettings {
    fn default() -> Self {
        TransferSettings {
            db: None,
            model: None,
            params: Params::default(),
            intensity: 1.0,
        }
    }
}

/// What to draw and how.
#[derive(Clone, Debug)]
pub struct Settings {
    /// The templates folder given by the user, searched first; then the search path
    /// ([`crate::assets::roots`]).
    pub templates: Option<PathBuf>,
    /// `auto` (the template most like the face, see [`crate::select`]) or a template name.
    pub template: String,
    /// Output width in pixels.
    pub width: u32,
    /// Caricature factor (1 = none).
    pub exaggeration: f64,
    /// Frontalisation weight (`None` = automatic).
    pub frontalise: Option<f64>,
    /// Seed of the style's randomness.
    pub seed: u64,
    /// Re-seed the style every frame ("line boil").
    pub boil: bool,
    /// What moves.
    pub motion: Motion,
    /// The transfer.
    pub transfer: TransferSettings,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            templates: None,
            template: "auto".into(),
            width: 512,
            exaggeration: 1.0,
            frontalise: None,
            seed: 1,
            boil: false,
            motion: Motion::Neutral,
            transfer: TransferSettings::default(),
        }
    }
}

impl Settings {
    /// Checks the values before any work is done (the front end may check its own way first).
    pub fn check(&self) -> Result<()> {
        let max = crate::limits::MAX_CANVAS;
        if !(16..=max).contains(&self.width) {
            return Err(Error::invalid(
                format!(
                    "the output size {} is outside 16 to {max} pixels",
                    self.width
                ),
                "e.g. 512",
            ));
        }
        let e = self.exaggeration;
        if !(e.is_finite() && e > 0.0 && e <= MAX_EXAGGERATE) {
            return Err(Error::invalid(
                format!("the caricature factor {e} is outside (0, {MAX_EXAGGERATE}]"),
                "1 = the face as it is, 1.5 = a strong caricature, 3 = extreme; larger values turn the face inside out",
            ));
        }
        let k = self.transfer.intensity;
        if !(k.is_finite() && (0.0..=MAX_INTENSITY).contains(&k)) {
            return Err(Error::invalid(
                format!("the expression intensity must be in [0, {MAX_INTENSITY}], got {k}"),
                "1 = as performed",
            ));
        }
        Ok(())
    }
}

/// Files the front end reads for the session, by what an edit of them changes.
#[derive(Clone, Debug, Default)]
pub struct Sources {
    /// The face file(s).
    pub face: Vec<PathBuf>,
    /// The style: a preset, a plugin's manifest and library.
    pub style: Vec<PathBuf>,
    /// The performer's sequence (a file or folder).
    pub sequence: Vec<PathBuf>,
}

/// What only the front end knows how to read.
pub trait Inputs: Send + Sync {
    /// The neutral face, in ibug68 (the templates' scheme), pixel coordinates.
    fn face(&mut self) -> Result<Shape>;
    /// The style, with its options, β overrides and acting gains.
    fn style(&mut self) -> Result<Chosen>;
    /// A sequence's frames and its neutral frame, in ibug68.
    fn sequence(&mut self, spec: &str) -> Result<(Vec<Shape>, Shape)>;
    /// What the character should look like (called after [`Inputs::face`]); default: nothing
    /// wanted, the geometry alone chooses.
    fn appearance(&mut self) -> Result<Appearance> {
        Ok(Appearance::default())
    }
    /// Adjusts the chosen template's palette (e.g. to colours read from a photo).
    fn palette(&mut self, _palette: &mut Palette) {}
    /// The files behind the face, the style and the sequence (for [`Session::update`]).
    fn sources(&self) -> Sources {
        Sources::default()
    }
}

/// Stages an update redoes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Redo {
    /// Reload the face (then transfer and fit again).
    pub face: bool,
    /// Reload the style.
    pub style: bool,
    /// Reload the templates, choose and fit.
    pub template: bool,
    /// Transfer the sequence again.
    pub transfer: bool,
}

impl Redo {
    /// Everything.
    pub const ALL: Redo = Redo {
        face: true,
        style: true,
        template: true,
        transfer: true,
    };

    /// Nothing to do.
    pub fn is_empty(&self) -> bool {
        *self == Redo::default()
    }

    fn or(self, o: Redo) -> Redo {
        Redo {
            face: self.face || o.face,
            style: self.style || o.style,
            template: self.template || o.template,
            transfer: self.transfer || o.transfer,
        }
    }
}

/// What an update did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Updated {
    /// The stages redone.
    pub redone: Redo,
    /// Whether the rig was rebuilt.
    pub refit: bool,
}

/// The state of a good session.
struct State {
    face: Shape,
    style: Chosen,
    rig: Rig,
    /// Transferred frames (ibug68); empty for [`Motion::Neutral`].
    frames: Vec<Shape>,
    explanation: Vec<String>,
}

/// One render session (see the module documentation).
pub struct Session {
    settings: Settings,
    inputs: Box<dyn Inputs>,
    state: State,
    /// Database and shape model, loaded once.
    models: Option<(ExpressionDb, ShapeModel)>,
    pending: Redo,
}

impl std::fmt::Debug for Session {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Session")
            .field("settings", &self.settings)
            .field("template", &self.state.rig.template().name)
            .field("style", &self.state.style.style.name())
            .field("frames", &self.state.frames.len())
            .field("pending", &self.pending)
            .finish()
    }
}

impl Session {
    /// Reads everything and builds the first state.
    pub fn new(settings: Settings, mut inputs: Box<dyn Inputs>) -> Result<Session> {
        settings.check()?;
        let style = inputs.style()?;
        let face = inputs.face()?;
        let mut models = None;
        let frames = transferred(&settings, inputs.as_mut(), &mut models, &face)?;
        let (rig, explanation) = fit(&settings, inputs.as_mut(), &face, &style)?;
        Ok(Session {
            settings,
            inputs,
            state: State {
                face,
                style,
                rig,
                frames,
                explanation,
            },
            models,
            pending: Redo::default(),
        })
    }

    /// The settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The face (ibug68).
    pub fn face(&self) -> &Shape {
        &self.state.face
    }

    /// The style.
    pub fn style(&self) -> &Chosen {
        &self.state.style
    }

    /// The rig (the chosen template fitted to the face).
    pub fn rig(&self) -> &Rig {
        &self.state.rig
    }

    /// The chosen template.
    pub fn template(&self) -> &Template {
        self.state.rig.template()
    }

    /// The transferred frames (empty for [`Motion::Neutral`]).
    pub fn frames(&self) -> &[Shape] {
        &self.state.frames
    }

    /// Number of frames drawn: 1 for a still, else the sequence's length.
    pub fn frame_count(&self) -> usize {
        match self.settings.motion {
            Motion::Sequence(_) => self.state.frames.len(),
            _ => 1,
        }
    }

    /// How the template was chosen: the ranking with distances and the reasons of the choice.
    pub fn explanation(&self) -> &[String] {
        &self.state.explanation
    }

    /// Stages left to redo by a failed update.
    pub fn pending(&self) -> Redo {
        self.pending
    }

    /// What an edit of `changed` makes the session redo (paths in any form: they are compared
    /// canonically, see [`canonical`]).
    pub fn classify(&self, changed: &[PathBuf]) -> Redo {
        let src = self.inputs.sources();
        let canon = |v: &[PathBuf]| v.iter().map(|p| canonical(p)).collect::<Vec<_>>();
        let (face, style, seq) = (canon(&src.face), canon(&src.style), canon(&src.sequence));
        let templates: Vec<PathBuf> = crate::assets::roots(
            crate::assets::Kind::Templates,
            self.settings.templates.as_deref(),
        )
        .iter()
        .map(|r| canonical(&r.dir))
        .collect();
        let hit = |set: &[PathBuf], p: &Path| set.iter().any(|s| p == s || p.starts_with(s));
        let mut r = Redo::default();
        for p in changed {
            let p = canonical(p);
            r.face |= hit(&face, &p);
            r.style |= hit(&style, &p);
            r.transfer |= hit(&seq, &p);
            r.template |= templates
                .iter()
                .any(|t| p.starts_with(t) || t.starts_with(&p));
        }
        r
    }

    /// Re-reads what `changed` files affect and recomputes only what depends on them. On an
    /// error the session keeps its last good state (and retries the failed stages next time).
    pub fn update(&mut self, changed: &[PathBuf]) -> Result<Updated> {
        let redo = self.classify(changed);
        self.redo(redo)
    }

    /// Redoes the given stages (plus any left pending by a failed update).
    pub fn redo(&mut self, redo: Redo) -> Result<Updated> {
        let redo = self.pending.or(redo);
        self.pending = redo;
        if redo.is_empty() {
            return Ok(Updated::default());
        }
        let inputs = self.inputs.as_mut();
        let face = if redo.face {
            Some(inputs.face()?)
        } else {
            None
        };
        let style = if redo.style {
            Some(inputs.style()?)
        } else {
            None
        };
        let face_now = face.as_ref().unwrap_or(&self.state.face);
        let style_now = style.as_ref().unwrap_or(&self.state.style);
        let frames = if redo.face || redo.transfer {
            Some(transferred(
                &self.settings,
                inputs,
                &mut self.models,
                face_now,
            )?)
        } else {
            None
        };
        let rig_changes = style.as_ref().is_some_and(|s| {
            s.betas != self.state.style.betas || s.acting != self.state.style.acting
        });
        let refit = redo.face || redo.template || rig_changes;
        let fitted = if refit {
            Some(fit(&self.settings, inputs, face_now, style_now)?)
        } else {
            None
        };
        // Everything succeeded: commit.
        if let Some(f) = face {
            self.state.face = f;
        }
        if let Some(s) = style {
            self.state.style = s;
        }
        if let Some(f) = frames {
            self.state.frames = f;
        }
        if let Some((rig, explanation)) = fitted {
            self.state.rig = rig;
            self.state.explanation = explanation;
        }
        self.pending = Redo::default();
        Ok(Updated {
            redone: redo,
            refit,
        })
    }

    /// The strokes of frame `i` (the still for [`Motion::Neutral`] and [`Motion::Apex`]).
    pub fn strokes(&self, i: usize) -> Result<Vec<Stroke>> {
        let rig = &self.state.rig;
        match &self.settings.motion {
            Motion::Neutral => Ok(rig.neutral_strokes()),
            Motion::Apex(_) => rig.frame_strokes(&apex(&self.state.frames)),
            Motion::Sequence(_) => {
                let f = self.state.frames.get(i).ok_or_else(|| {
                    Error::invalid_no_hint(format!(
                        "frame {i} asked of a sequence of {}",
                        self.state.frames.len()
                    ))
                })?;
                rig.frame_strokes(f)
            }
        }
    }

    /// Draws frame `i` in the style.
    pub fn scene(&self, i: usize) -> Result<Scene> {
        let strokes = self.strokes(i)?;
        let seed = if self.settings.boil {
            self.settings.seed.wrapping_add(i as u64)
        } else {
            self.settings.seed
        };
        let s = &self.state.style;
        self.state
            .rig
            .render(s.style.as_ref(), &strokes, i, seed, &s.options)
    }

    /// The frame of the sequence that moves furthest from the first (0 for a still).
    pub fn apex_index(&self) -> usize {
        match self.settings.motion {
            Motion::Sequence(_) => apex_index(&self.state.frames),
            _ => 0,
        }
    }

    /// Draws the still (frame 0, or the apex).
    pub fn still(&self) -> Result<Scene> {
        self.scene(0)
    }

    /// Draws the frames in `range` in parallel.
    pub fn scenes(&self, range: std::ops::Range<usize>) -> Result<Vec<Scene>> {
        range.into_par_iter().map(|i| self.scene(i)).collect()
    }
}

/// The transferred frames of the settings' motion (none for a neutral still).
fn transferred(
    settings: &Settings,
    inputs: &mut dyn Inputs,
    models: &mut Option<(ExpressionDb, ShapeModel)>,
    face: &Shape,
) -> Result<Vec<Shape>> {
    let spec = match &settings.motion {
        Motion::Neutral => return Ok(Vec::new()),
        Motion::Apex(s) | Motion::Sequence(s) => s,
    };
    let (frames, neutral) = inputs.sequence(spec)?;
    if frames.is_empty() {
        return Err(Error::invalid_no_hint(format!(
            "the sequence `{spec}` has no frames"
        )));
    }
    let scheme = Scheme::ibug68();
    if models.is_none() {
        *models = Some(db_and_model(
            settings.transfer.db.as_deref(),
            settings.transfer.model.as_deref(),
            &scheme,
        )?);
    }
    let (db, model) = models.as_ref().expect("loaded above");
    transfer_sequence(
        &scheme,
        db,
        model,
        face,
        &frames,
        &neutral,
        &settings.transfer,
    )
}

/// Fits the chosen template to the face; returns the rig and the explanation of the choice.
fn fit(
    settings: &Settings,
    inputs: &mut dyn Inputs,
    face: &Shape,
    style: &Chosen,
) -> Result<(Rig, Vec<String>)> {
    let all: Vec<Template> = template::load_search_path(settings.templates.as_deref())?
        .into_iter()
        .map(|(t, _)| t)
        .collect();
    let root = settings
        .templates
        .clone()
        .unwrap_or_else(|| PathBuf::from("the template search path"));
    let want = inputs.appearance()?;
    let lib = parts_library(settings.templates.as_deref())?;
    let (mut template, explanation) =
        choose_template(&all, &root, &settings.template, face, &want, &lib)?;
    inputs.palette(&mut template.palette);
    let rs = RigSettings {
        width: settings.width as f64,
        exaggeration: settings.exaggeration,
        frontalise: settings.frontalise,
        betas: style.betas.clone(),
        acting: style.acting.clone(),
        ..RigSettings::default()
    };
    Ok((
        Rig::new(&template, &Scheme::ibug68(), face, &rs)?,
        explanation,
    ))
}

/// Picks a template among `all` (loaded from `root`): `name`, or with `auto` the most similar
/// to the face (weighted Procrustes residual) after the appearance's penalties. Returns it with
/// the explanation lines (the ranking with distances, then the choice and its reasons).
pub fn choose_template(
    all: &[Template],
    root: &Path,
    name: &str,
    face: &Shape,
    want: &Appearance,
    lib: &crate::compose::Library,
) -> Result<(Template, Vec<String>)> {
    let ranking = pipeline::rank_templates(all, face, &Scheme::ibug68());
    let mut why = vec![
        "template ranking (weighted Procrustes residual / eye-corner distance, lower is closer):"
            .to_string(),
    ];
    for (i, score) in &ranking {
        why.push(format!("  {:<12} {:.4}", all[*i].name, score));
    }
    let head = if name != "auto" {
        all.iter()
            .find(|t| t.name == name)
            .cloned()
            .ok_or_else(|| {
                let names: Vec<&str> = all.iter().map(|t| t.name.as_str()).collect();
                Error::invalid(
                    format!("no template named `{name}` in {}", root.display()),
                    format!("templates are {}", names.join(", ")),
                )
            })?
    } else {
        // With part libraries and an appearance that asks for parts, the head is chosen by
        // geometry and face shape only: hair and facial hair come from the parts.
        let wants_parts = !lib.parts.is_empty()
            && (want.hair_length.is_some()
                || want.hair_style.is_some()
                || want.facial_hair.is_some()
                || want.glasses.is_some());
        let best = if wants_parts {
            crate::select::choose_head(all, &ranking, want)
        } else {
            crate::select::choose(all, &ranking, want)
        }
        .ok_or_else(|| {
            Error::invalid(
                format!("no ibug68 template in {}", root.display()),
                "a templates folder holds one folder per template, each with a template.ron",
            )
        })?;
        why.push(format!(
            "chosen: {} (cost {:.4}: {})",
            all[best.index].name,
            best.cost,
            best.reasons.join("; ")
        ));
        all[best.index].clone()
    };
    if lib.parts.is_empty() {
        return Ok((head, why));
    }
    let (sel, reasons) = crate::select::choose_parts(&head, lib, want)
        .map_err(|e| Error::invalid(e, "the part libraries are in templates/parts/"))?;
    why.extend(reasons.iter().map(|w| format!("  {w}")));
    if sel.is_plain() {
        return Ok((head, why));
    }
    let t = crate::compose::compose(&head, lib, &sel)?;
    why.push(format!("composed: {}", t.name));
    Ok((t, why))
}

/// The part libraries (`parts/` of the first templates folder along the search path that has
/// one; `option` is the user's templates folder); empty when there are none.
pub fn parts_library(option: Option<&Path>) -> Result<crate::compose::Library> {
    for root in crate::assets::roots(crate::assets::Kind::Templates, option) {
        let dir = crate::compose::parts_root(&root.dir);
        if dir.is_dir() {
            return crate::compose::Library::load(&dir);
        }
    }
    Ok(crate::compose::Library::default())
}

/// The database and shape model for a scheme: the given database, or the bundled synthetic one;
/// the given model, or one trained on the database's shapes.
pub fn db_and_model(
    db: Option<&Path>,
    model: Option<&Path>,
    scheme: &Scheme,
) -> Result<(ExpressionDb, ShapeModel)> {
    let db = match db {
        Some(p) => ExpressionDb::load(p)?,
        None if scheme.name == "ibug68" => {
            ExpressionDb::from_population(population::default_population())
        }
        None => {
            return Err(Error::invalid(
                format!("there is no bundled database for scheme `{}`", scheme.name),
                "build one for this scheme with `facetoon db build` and use it",
            ))
        }
    };
    db.validate(scheme)?;
    let model = match model {
        Some(p) => ShapeModel::load(p)?,
        None => ShapeModel::train(&db.training_shapes(), VARIANCE_SHARE)?,
    };
    if model.mean.len() != scheme.size {
        return Err(Error::invalid(
            format!(
                "the shape model has {} points, scheme `{}` has {}",
                model.mean.len(),
                scheme.name,
                scheme.size
            ),
            "train the model on shapes of this scheme (`facetoon db build` with the `model_out` setting)",
        ));
    }
    Ok((db, model))
}

/// Transfers `frames` (with their `neutral`) onto `face`, all in `scheme`, and scales each
/// frame's motion from the face by the intensity: `C ← C_TN + k (C − C_TN)`.
pub fn transfer_sequence(
    scheme: &Scheme,
    db: &ExpressionDb,
    model: &ShapeModel,
    face: &Shape,
    frames: &[Shape],
    neutral: &Shape,
    ts: &TransferSettings,
) -> Result<Vec<Shape>> {
    let k = ts.intensity;
    if !(k.is_finite() && (0.0..=MAX_INTENSITY).contains(&k)) {
        return Err(Error::invalid(
            format!("the expression intensity must be in [0, {MAX_INTENSITY}], got {k}"),
            "1 = as performed",
        ));
    }
    let t = Transfer::new(scheme, model, db, face, neutral, &ts.params)?;
    Ok(t.sequence(frames)?
        .into_iter()
        .map(|f| {
            face.add_displacements(
                &f.displacements_from(face)
                    .iter()
                    .map(|&d| d * k)
                    .collect::<Vec<_>>(),
            )
        })
        .collect())
}

/// The frame that moves furthest from the first.
pub fn apex(frames: &[Shape]) -> Shape {
    frames.get(apex_index(frames)).cloned().unwrap_or_default()
}

/// The index of the frame that moves furthest from the first (0 when there are none).
pub fn apex_index(frames: &[Shape]) -> usize {
    let Some(first) = frames.first() else {
        return 0;
    };
    frames
        .iter()
        .enumerate()
        .max_by(|a, b| {
            a.1.mean_distance(first)
                .total_cmp(&b.1.mean_distance(first))
        })
        .map(|(i, _)| i)
        .unwrap_or(0)
}

/// A path in one canonical form, also for paths that do not exist (any more): the deepest
/// existing ancestor is canonicalised and the rest appended. Relative paths start at the
/// working directory. File watching reports paths in the form they were watched in; comparing
/// canonical forms makes `templates/`, `./templates` and `/abs/templates` the same folder.
pub fn canonical(p: &Path) -> PathBuf {
    if let Ok(c) = std::fs::canonicalize(p) {
        return c;
    }
    let abs = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir()
            .map(|d| d.join(p))
            .unwrap_or_else(|_| p.to_path_buf())
    };
    let mut rest = Vec::new();
    let mut cur = abs.as_path();
    loop {
        if let Ok(c) = std::fs::canonicalize(cur) {
            let mut out = c;
            for r in rest.iter().rev() {
                out.push(r);
            }
            return out;
        }
        match (cur.parent(), cur.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                cur = parent;
            }
            _ => return abs,
        }
    }
}
