//! The implementations of the subcommands: argument resolution, then calls into facetoon-core.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use facetoon_core::database::{self, ExpressionDb};
use facetoon_core::error::{Error, Result};
use facetoon_core::eval;
use facetoon_core::io::{self, ReadOptions};
use facetoon_core::pipeline::{Rig, RigSettings};
use facetoon_core::population;
use facetoon_core::scene::Color;
use facetoon_core::scheme::FaceProblem;
use facetoon_core::session::{self, Inputs, Motion, Session, Settings, Sources, TransferSettings};
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::style::preset;
use facetoon_core::template::{self, Template};
use facetoon_core::transfer::{LocalForm, Mode, Params, Stage};
use facetoon_core::{convert, output, Component, Scheme, Shape};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::{AnimateArgs, DrawArgs, FaceArgs, LocalOpts, SheetArgs, TransferOpts};

/// Share of variance kept by shape models trained on the fly.
const VARIANCE_SHARE: f64 = 0.995;

use crate::plugin::resolve_style;
use facetoon_core::plugin::Chosen;

fn scheme_for(path: Option<&Path>, scheme: Option<&str>) -> Result<Scheme> {
    match scheme {
        Some(s) => Scheme::resolve(s),
        None if path
            .and_then(|p| p.extension())
            .is_some_and(|e| e.eq_ignore_ascii_case("asf")) =>
        {
            Scheme::builtin("imm58")
        }
        None => Ok(Scheme::ibug68()),
    }
}

fn read_options(scheme: &Scheme, image_size: Option<&str>) -> Result<ReadOptions> {
    let mut o = ReadOptions::new(scheme.clone());
    o.image_size = image_size.map(io::parse_image_size).transpose()?;
    Ok(o)
}

/// The face in its own scheme (the bundled sample face when none is given), checked for
/// broken geometry (see [`sane_face`]).
fn load_face(args: &FaceArgs) -> Result<(Shape, Scheme)> {
    if let Some(p) = args.face.as_deref().filter(|p| crate::photo::is_photo(p)) {
        return Ok((
            crate::photo::face_from_photo(p, &args.photo)?,
            Scheme::ibug68(),
        ));
    }
    let scheme = scheme_for(args.face.as_deref(), args.scheme.as_deref())?;
    match &args.face {
        None => Ok((population::sample_face(), Scheme::ibug68())),
        Some(p) => {
            let face = io::read_face(p, &read_options(&scheme, args.image_size.as_deref())?)?;
            let face = sane_face(face, &scheme, &p.display().to_string(), args.allow_mirrored)?;
            Ok((face, scheme))
        }
    }
}

/// A face (or frame) read from `what` (a file, `file#k` or `folder: frame`), checked for
/// broken geometry: mirrored, upside down, degenerate or non-finite is an error naming it.
/// With `allow_mirrored`, a mirrored face is relabelled as its mirror image instead.
fn sane_face(shape: Shape, scheme: &Scheme, what: &str, allow_mirrored: bool) -> Result<Shape> {
    let err = |p: FaceProblem| Error::parse_hint(what, None, p.to_string(), p.hint());
    match scheme.check_face(&shape) {
        Ok(()) => Ok(shape),
        Err(FaceProblem::Mirrored) if allow_mirrored => {
            let fixed = scheme.relabel_mirrored(&shape)?;
            scheme.check_face(&fixed).map_err(err)?;
            Ok(fixed)
        }
        Err(p) => Err(err(p)),
    }
}

/// The face converted to ibug68, the scheme of the templates and the bundled database.
fn face_ibug68(args: &FaceArgs) -> Result<Shape> {
    let (face, scheme) = load_face(args)?;
    if scheme.name == "ibug68" {
        Ok(face)
    } else {
        to_scheme(&face, &scheme, &Scheme::ibug68())
    }
}

/// Converts a face between schemes; into ibug68, points the source cannot give (a sparse
/// scheme) are completed through the bundled 68-point shape model.
fn to_scheme(face: &Shape, from: &Scheme, to: &Scheme) -> Result<Shape> {
    if to.name != "ibug68" {
        return convert::convert(face, from, to);
    }
    let db = ExpressionDb::from_population(population::default_population());
    let model = ShapeModel::train(&db.training_shapes(), VARIANCE_SHARE)?;
    convert::convert_completing(face, from, to, &model)
}

/// Source frames (ibug68 or `scheme`) and the source neutral.
fn load_source(
    spec: &str,
    neutral: Option<&Path>,
    opts: &ReadOptions,
    allow_mirrored: bool,
    photo: &crate::photo::PhotoOpts,
) -> Result<(Vec<Shape>, Shape)> {
    let frames = if let Some(name) = spec.strip_prefix("builtin:") {
        population::builtin_sequence(name)?
    } else if crate::photo::is_photo_source(spec) {
        crate::photo::track_source(spec, photo)?
    } else {
        let seq = io::read_sequence(Path::new(spec), opts)?;
        // Each frame is checked like a face: a frame with every point at one place, or a
        // mirrored frame, would otherwise become a plausible-looking expression.
        let dir = Path::new(spec).is_dir();
        seq.frames
            .into_iter()
            .zip(&seq.names)
            .map(|(f, name)| {
                let what = if dir {
                    format!("{}: frame `{name}`", spec.trim_end_matches('/'))
                } else {
                    format!("{spec}: frame `{name}`")
                };
                sane_face(f, &opts.scheme, &what, allow_mirrored)
            })
            .collect::<Result<Vec<_>>>()?
    };
    if frames.is_empty() {
        return Err(Error::invalid_no_hint(format!(
            "the sequence `{spec}` has no frames"
        )));
    }
    let neutral = match neutral {
        Some(p) if crate::photo::is_photo(p) => crate::photo::landmarks_of_photo(p, photo)?,
        Some(p) => sane_face(
            io::read_face(p, opts)?,
            &opts.scheme,
            &p.display().to_string(),
            allow_mirrored,
        )?,
        None => frames[0].clone(),
    };
    Ok((frames, neutral))
}

/// The database and shape model for a scheme (see [`session::db_and_model`]).
fn db_and_model(
    db: Option<&Path>,
    model: Option<&Path>,
    scheme: &Scheme,
) -> Result<(ExpressionDb, ShapeModel)> {
    session::db_and_model(db, model, scheme)
}

fn transfer_params(opts: &TransferOpts) -> Result<Params> {
    with_local(
        Params {
            mode: Mode::parse(&opts.mode)?,
            remove_rigid: !opts.keep_head_motion,
            ..Params::default()
        },
        &opts.local,
    )
}

/// `--k` and `--lambda` on the local step's defaults, checked.
fn with_local(mut p: Params, local: &LocalOpts) -> Result<Params> {
    if let Some(k) = local.k {
        if !(1..=64).contains(&k) {
            return Err(Error::invalid(
                format!("--k must be between 1 and 64, got {k}"),
                "the number of similar faces the local step mixes; 16 is the default",
            ));
        }
        p.default_local.k = k;
    }
    if let Some(l) = local.lambda {
        if !(l.is_finite() && l >= 0.0) {
            return Err(Error::invalid(
                format!("--lambda must be a number ≥ 0, got {l}"),
                "how much the mixed faces must resemble the target's neutral; 100 is the default",
            ));
        }
        p.default_local.lambda = l;
    }
    Ok(p)
}

/// `--intensity`, checked.
fn check_intensity(k: f64) -> Result<()> {
    if !(k.is_finite() && (0.0..=session::MAX_INTENSITY).contains(&k)) {
        return Err(Error::invalid(
            format!(
                "--intensity must be in [0, {}], got {k}",
                session::MAX_INTENSITY
            ),
            "1 = as performed",
        ));
    }
    Ok(())
}

/// The transfer settings of the command line.
fn transfer_settings(opts: &TransferOpts) -> Result<TransferSettings> {
    check_intensity(opts.intensity)?;
    Ok(TransferSettings {
        db: opts.db.clone(),
        model: opts.model.clone(),
        params: transfer_params(opts)?,
        intensity: opts.intensity,
    })
}

/// Transfers `spec` onto `face` (all in `scheme`).
fn transfer_frames(
    face: &Shape,
    scheme: &Scheme,
    spec: &str,
    opts: &TransferOpts,
    ro: &ReadOptions,
    allow_mirrored: bool,
    photo: &crate::photo::PhotoOpts,
) -> Result<Vec<Shape>> {
    let (frames, neutral) = load_source(
        spec,
        opts.source_neutral.as_deref(),
        ro,
        allow_mirrored,
        photo,
    )?;
    let (db, model) = db_and_model(opts.db.as_deref(), opts.model.as_deref(), scheme)?;
    let ts = transfer_settings(opts)?;
    session::transfer_sequence(scheme, &db, &model, face, &frames, &neutral, &ts)
}

/// Loads the templates and picks one (`auto` = most similar to the face).
fn choose_template(draw: &DrawArgs, face: &Shape) -> Result<Template> {
    // The search path: --templates, $FACETOON_PATH, the data folder, ./templates, bundled.
    let all: Vec<Template> = template::load_search_path(draw.templates.as_deref())?
        .into_iter()
        .map(|(t, _)| t)
        .collect();
    let root = templates_root(draw);
    let want = crate::photo::appearance(draw)?;
    let lib = session::parts_library(draw.templates.as_deref())?;
    let (t, why) = session::choose_template(&all, &root, &draw.template, face, &want, &lib)?;
    if draw.explain {
        eprintln!("{}", why.join("\n"));
    }
    Ok(t)
}

/// `--templates`, or (in messages) the search path.
fn templates_root(draw: &DrawArgs) -> PathBuf {
    draw.templates
        .clone()
        .unwrap_or_else(|| PathBuf::from("the template search path"))
}

/// Largest `--exaggerate` (see [`session::MAX_EXAGGERATE`]).
const MAX_EXAGGERATE: f64 = session::MAX_EXAGGERATE;

/// Checks the drawing options before any work is done.
fn check_draw(draw: &DrawArgs) -> Result<()> {
    let max = facetoon_core::limits::MAX_CANVAS;
    if !(16..=max).contains(&draw.size) {
        return Err(Error::invalid(
            format!("--size {} is outside 16 to {max} pixels", draw.size),
            "pass e.g. --size 512",
        ));
    }
    let e = draw.exaggerate;
    if !(e.is_finite() && e > 0.0 && e <= MAX_EXAGGERATE) {
        return Err(Error::invalid(
            format!("--exaggerate {e} is outside (0, {MAX_EXAGGERATE}]"),
            "1 = the face as it is, 1.5 = a strong caricature, 3 = extreme; larger values turn the face inside out",
        ));
    }
    Ok(())
}

fn rig_for(draw: &DrawArgs, face: &Shape, chosen: &Chosen) -> Result<Rig> {
    check_draw(draw)?;
    let mut template = choose_template(draw, face)?;
    crate::photo::apply_palette(&mut template.palette);
    let settings = RigSettings {
        width: draw.size as f64,
        exaggeration: draw.exaggerate,
        frontalise: draw.frontalise,
        betas: chosen.betas.clone(),
        acting: chosen.acting.clone(),
        ..RigSettings::default()
    };
    Rig::new(&template, &Scheme::ibug68(), face, &settings)
}

/// `--watch`, `--serve` and `--verbose` of `render` and `animate`.
#[derive(Clone, Debug, Default)]
pub struct Live {
    /// Keep running and re-render on every save.
    pub watch: bool,
    /// Serve a live preview page on this address.
    pub serve: Option<String>,
    /// Print each render's time.
    pub verbose: bool,
}

/// What the session reads the command line's way: photos, landmark files and sequences, the
/// styles linked into this program.
struct CliInputs {
    face: FaceArgs,
    draw: DrawArgs,
    topts: TransferOpts,
    ro: ReadOptions,
    /// The sequence spec, when the session animates one.
    source: Option<String>,
}

impl Inputs for CliInputs {
    fn face(&mut self) -> Result<Shape> {
        face_ibug68(&self.face)
    }

    fn style(&mut self) -> Result<Chosen> {
        resolve_style(&self.draw.style, &self.draw.style_options)
    }

    fn sequence(&mut self, spec: &str) -> Result<(Vec<Shape>, Shape)> {
        let allow = self.face.allow_mirrored && !spec.starts_with("builtin:");
        load_source(
            spec,
            self.topts.source_neutral.as_deref(),
            &self.ro,
            allow,
            &self.face.photo,
        )
    }

    fn appearance(&mut self) -> Result<facetoon_core::select::Appearance> {
        crate::photo::appearance(&self.draw)
    }

    fn palette(&mut self, p: &mut facetoon_core::style::Palette) {
        crate::photo::apply_palette(p);
    }

    fn sources(&self) -> Sources {
        let mut style = Vec::new();
        if self.draw.style.ends_with(".ron") {
            style.push(PathBuf::from(&self.draw.style));
        }
        style.extend(crate::plugin::watched(&self.draw.style));
        let mut sequence = Vec::new();
        if let Some(spec) = self.source.as_deref() {
            if !spec.starts_with("builtin:") && Path::new(spec).exists() {
                sequence.push(PathBuf::from(spec));
            }
        }
        sequence.extend(self.topts.source_neutral.clone());
        Sources {
            face: self
                .face
                .face
                .iter()
                .map(|f| io::split_selector(f).0)
                .collect(),
            style,
            sequence,
        }
    }
}

/// The session behind `render` and `animate`.
fn session_for(
    face: &FaceArgs,
    draw: &DrawArgs,
    topts: &TransferOpts,
    motion: Motion,
    ro: ReadOptions,
    boil: bool,
) -> Result<Session> {
    check_draw(draw)?;
    let source = match &motion {
        Motion::Neutral => None,
        Motion::Apex(s) | Motion::Sequence(s) => Some(s.clone()),
    };
    let settings = Settings {
        templates: draw.templates.clone(),
        template: draw.template.clone(),
        width: draw.size,
        exaggeration: draw.exaggerate,
        frontalise: draw.frontalise,
        seed: draw.seed,
        boil,
        motion,
        transfer: transfer_settings(topts)?,
    };
    let inputs = CliInputs {
        face: face.clone(),
        draw: draw.clone(),
        topts: topts.clone(),
        ro,
        source,
    };
    let s = Session::new(settings, Box::new(inputs))?;
    if draw.explain {
        eprintln!("{}", s.explanation().join("\n"));
    }
    Ok(s)
}

/// What `--watch` watches: the templates folder and the session's files (face, style preset
/// or plugin, sequence).
pub fn watched_paths(face: &FaceArgs, draw: &DrawArgs) -> Vec<PathBuf> {
    let inputs = CliInputs {
        face: face.clone(),
        draw: draw.clone(),
        topts: TransferOpts {
            db: None,
            model: None,
            mode: String::new(),
            source_neutral: None,
            keep_head_motion: false,
            intensity: 1.0,
            local: LocalOpts {
                k: None,
                lambda: None,
            },
        },
        ro: ReadOptions::new(Scheme::ibug68()),
        source: None,
    };
    let src = inputs.sources();
    let mut v: Vec<PathBuf> = facetoon_core::assets::roots(
        facetoon_core::assets::Kind::Templates,
        draw.templates.as_deref(),
    )
    .into_iter()
    .map(|r| r.dir)
    .collect();
    v.extend(src.style);
    v.extend(src.face);
    v
}

/// `facetoon render`.
pub fn render(
    face: &FaceArgs,
    draw: &DrawArgs,
    topts: &TransferOpts,
    expression: Option<&str>,
    out: &Path,
    live: &Live,
) -> Result<()> {
    let to_stdout = is_stdout(out);
    let svg = match extension(out).as_str() {
        _ if to_stdout => true,
        "svg" => true,
        "png" => false,
        _ => {
            return Err(Error::invalid(
                format!("cannot write `{}`", out.display()),
                "use an .svg or .png output, or -o - for SVG on standard output",
            ))
        }
    };
    if !to_stdout {
        output::resolve_output(out, false)?;
    }
    let motion = match expression {
        None => Motion::Neutral,
        Some(name) => Motion::Apex(format!("builtin:{name}")),
    };
    let build = || {
        session_for(
            face,
            draw,
            topts,
            motion.clone(),
            ReadOptions::new(Scheme::ibug68()),
            false,
        )
    };
    // Writes the output; returns the picture for the preview (PNG and SVG) when asked.
    let write = |session: &Session, preview: bool| -> Result<Option<(Vec<u8>, String)>> {
        let scene = session.still()?;
        let text = (svg || preview).then(|| scene.to_svg());
        let png = if !svg || preview {
            Some(scene.to_png(1.0)?)
        } else {
            None
        };
        let bytes = if svg {
            text.clone().unwrap_or_default().into_bytes()
        } else {
            png.clone().unwrap_or_default()
        };
        if to_stdout {
            print_out(&String::from_utf8_lossy(&bytes))?;
        } else {
            io::write_atomic(out, &bytes)?;
            eprintln!(
                "wrote {} ({} template, {} style)",
                out.display(),
                session.template().name,
                session.style().style.name()
            );
        }
        Ok(png.zip(text).filter(|_| preview))
    };
    if !live.watch {
        check_live(live)?;
        let t0 = std::time::Instant::now();
        write(&build()?, false)?;
        if live.verbose {
            eprintln!("rendered in {:.1} ms", ms(t0));
        }
        return Ok(());
    }
    watch_session(
        &watched_paths(face, draw),
        &[out.to_path_buf()],
        live,
        build,
        write,
    )
}

/// `--serve` and `--verbose` without `--watch`.
fn check_live(live: &Live) -> Result<()> {
    if live.serve.is_some() && !live.watch {
        return Err(Error::invalid(
            "--serve needs --watch",
            "the preview follows the files: add --watch",
        ));
    }
    Ok(())
}

fn ms(t0: std::time::Instant) -> f64 {
    t0.elapsed().as_secs_f64() * 1e3
}

/// Watch mode: builds the session, writes the outputs, then after every change under `paths`
/// updates the session (only what the change needs) and writes again. A failing run is
/// reported (on the terminal and on the preview page) and changes nothing on disk: outputs are
/// written atomically, so the last good result stays. Events on `outputs` (and on temporary
/// files) are ignored. Runs until interrupted.
fn watch_session(
    paths: &[PathBuf],
    outputs: &[PathBuf],
    live: &Live,
    build: impl Fn() -> Result<Session>,
    write: impl Fn(&Session, bool) -> Result<Option<(Vec<u8>, String)>>,
) -> Result<()> {
    let preview = match &live.serve {
        Some(a) => Some(crate::serve::Preview::start(crate::serve::parse_addr(a)?)?),
        None => None,
    };
    // The watch starts before the first render, so that no save is missed.
    let mut watch = session::watch::Watch::new(paths, outputs)?;
    let mut session: Option<Session> = None;
    let run = |session: &mut Option<Session>, changed: &[PathBuf]| -> Result<()> {
        let t0 = std::time::Instant::now();
        let redone = match session {
            Some(s) => {
                let u = s.update(changed)?;
                if u.redone.is_empty() {
                    return Ok(());
                }
                let stages = [
                    (u.redone.face, "face"),
                    (u.redone.style, "style"),
                    (u.redone.template, "template"),
                    (u.redone.transfer, "transfer"),
                    (u.refit, "fit"),
                ];
                stages
                    .iter()
                    .filter(|s| s.0)
                    .map(|s| s.1)
                    .collect::<Vec<_>>()
                    .join(", ")
            }
            None => {
                *session = Some(build()?);
                "everything".to_string()
            }
        };
        let s = session.as_ref().expect("built above");
        let shown = write(s, preview.is_some())?;
        if let (Some(p), Some((png, svg))) = (&preview, shown) {
            p.frame(png, svg);
        }
        if live.verbose {
            eprintln!("rendered in {:.1} ms (redid: {redone})", ms(t0));
        }
        Ok(())
    };
    let report = |r: Result<()>| {
        if let Err(e) = r {
            let e = crate::cli_text(&e.to_string());
            eprintln!("error: {e}\n  (kept the last good output; fix the file and save again)");
            if let Some(p) = &preview {
                p.error(e);
            }
        }
    };
    report(run(&mut session, &[]));
    if let Some(p) = &preview {
        eprintln!("preview on http://{}/", p.addr());
    }
    eprintln!(
        "watching {} for changes (Ctrl-C to stop)",
        paths
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    while let Some(batch) = watch.next_batch() {
        report(run(&mut session, &batch));
    }
    Ok(())
}

/// Columns of `facetoon sheet`: the neutral, then every builtin expression's apex.
pub const SHEET_COLUMNS: [&str; 8] = [
    "neutral", "happy", "sad", "surprise", "anger", "disgust", "fear", "blink",
];

/// `facetoon sheet`: one row per style, one column per [`SHEET_COLUMNS`] entry.
pub fn sheet(a: &SheetArgs) -> Result<()> {
    let (face, topts, template, templates) = (&a.face, &a.transfer, &a.template, &a.templates);
    let (styles, size, columns, out) = (&a.styles, a.size, a.columns, a.output.as_path());
    if extension(out) != "png" {
        return Err(Error::invalid(
            format!("cannot write `{}`", out.display()),
            "a contact sheet is a .png",
        ));
    }
    let face = face_ibug68(face)?;
    let ro = ReadOptions::new(Scheme::ibug68());
    let apexes: Vec<Option<Shape>> = SHEET_COLUMNS
        .par_iter()
        .map(|&name| {
            if name == "neutral" {
                return Ok(None);
            }
            let spec = format!("builtin:{name}");
            let frames = transfer_frames(
                &face,
                &Scheme::ibug68(),
                &spec,
                topts,
                &ro,
                false,
                &Default::default(),
            )?;
            Ok(Some(apex(&frames)))
        })
        .collect::<Result<_>>()?;
    let mut cells = Vec::new();
    let specs: Vec<&str> = styles
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    for spec in &specs {
        let chosen = resolve_style(spec, "")?;
        let draw = DrawArgs {
            style: spec.to_string(),
            template: template.to_string(),
            templates: templates.clone(),
            size,
            exaggerate: 1.0,
            frontalise: None,
            seed: 1,
            style_options: String::new(),
            explain: false,
            hair: None,
            facial_hair: None,
            glasses: false,
            no_glasses: false,
        };
        let rig = rig_for(&draw, &face, &chosen)?;
        let row: Vec<tiny_skia::Pixmap> = apexes
            .par_iter()
            .map(|a| {
                let strokes = match a {
                    None => rig.neutral_strokes(),
                    Some(s) => rig.frame_strokes(s)?,
                };
                let scene = rig.render(chosen.style.as_ref(), &strokes, 0, 1, &chosen.options)?;
                Ok(scene.rasterize(1.0)?)
            })
            .collect::<Result<_>>()?;
        cells.extend(row);
    }
    let px = output::contact_sheet(
        &cells,
        columns.unwrap_or(SHEET_COLUMNS.len()),
        4,
        Color::WHITE,
    )?;
    io::write_atomic(out, &output::encode_png(&px)?)?;
    eprintln!(
        "wrote {} ({} styles × {} columns: {})",
        out.display(),
        specs.len(),
        SHEET_COLUMNS.len(),
        SHEET_COLUMNS.join(", ")
    );
    Ok(())
}

/// The frame that moves furthest from the first.
fn apex(frames: &[Shape]) -> Shape {
    session::apex(frames)
}

/// `-o -`: standard output.
fn is_stdout(p: &Path) -> bool {
    p.as_os_str() == "-"
}

fn extension(p: &Path) -> String {
    p.extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase()
}

fn progress(n: usize, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(n as u64);
    if let Ok(s) = ProgressStyle::with_template("{msg:>10} [{bar:30}] {pos}/{len} frames ({eta})") {
        pb.set_style(s.progress_chars("=> "));
    }
    pb.set_message(what.to_string());
    pb
}

/// Where an animation goes, decided before any work is done.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum AnimOut {
    Apng,
    Gif,
    Dir,
    /// Vector animations: Lottie (`.json`) and animated SVG (`.svg`), made from all scenes.
    Lottie,
    Svg,
}

impl AnimOut {
    fn of(out: &Path) -> Result<AnimOut> {
        if out.to_string_lossy().ends_with('/') || out.is_dir() {
            return Ok(AnimOut::Dir);
        }
        match extension(out).as_str() {
            "png" | "apng" => Ok(AnimOut::Apng),
            "gif" => Ok(AnimOut::Gif),
            "json" => Ok(AnimOut::Lottie),
            "svg" => Ok(AnimOut::Svg),
            _ => Err(Error::invalid(
                format!("cannot write `{}`", out.display()),
                "use OUT.png (animated PNG), OUT.gif, OUT.lottie.json (Lottie), OUT.svg (animated SVG) or a folder DIR/",
            )),
        }
    }
}

/// Where the frames of an animation go while it is rendered: an encoder writing into a
/// temporary file beside the output, or a temporary folder beside the frame folder.
enum Sink {
    Apng(output::ApngWriter<std::io::BufWriter<tempfile::NamedTempFile>>),
    Gif(output::GifWriter<std::io::BufWriter<tempfile::NamedTempFile>>),
    Dir(tempfile::TempDir),
    Vector(Vec<facetoon_core::scene::Scene>),
}

/// `facetoon animate`. Frames are rendered in parallel a chunk at a time and streamed into the
/// encoder (or the frame folder), so memory stays bounded whatever the sequence length. All
/// outputs (the animation and `--sheet`) are staged beside their targets and moved into place
/// together at the end: a failed run leaves the old outputs or nothing, never a part.
/// Highest frame rate of a GIF (2 cs per frame).
const GIF_MAX_FPS: f64 = 50.0;

pub fn animate(a: &AnimateArgs) -> Result<()> {
    let (face, draw, topts, out) = (&a.face, &a.draw, &a.transfer, a.output.as_path());
    let (source, fps, sheet) = (a.source.as_str(), a.fps, a.sheet.as_deref());
    if !(fps > 0.0 && fps.is_finite()) {
        return Err(Error::invalid_no_hint(format!(
            "--fps must be positive, got {fps}"
        )));
    }
    let kind = AnimOut::of(out)?;
    // GIF delays are whole centiseconds and players slow delays under 2 cs down to 10 cs.
    let fps = if kind == AnimOut::Gif && fps > GIF_MAX_FPS {
        eprintln!("warning: --fps {fps} is above the {GIF_MAX_FPS} fps GIF players honour: writing {GIF_MAX_FPS} fps (use .png for an animated PNG at {fps} fps)");
        GIF_MAX_FPS
    } else {
        fps
    };
    // Outputs are checked before any work is done.
    let dir_out = kind == AnimOut::Dir;
    let dest = output::resolve_output(out, dir_out)?;
    if dir_out {
        output::check_frame_dir(&dest)?;
    }
    let sheet_dest = sheet
        .map(|s| output::resolve_output(s, false))
        .transpose()?;
    if sheet_dest.as_deref() == Some(dest.as_path()) {
        return Err(Error::invalid(
            "--sheet names the same file as the animation",
            "give the contact sheet its own file name",
        ));
    }
    check_draw(draw)?;
    let live = a.live.live();
    check_live(&live)?;
    let build = || {
        let ro = read_options(&Scheme::ibug68(), face.image_size.as_deref())?;
        let motion = Motion::Sequence(source.to_string());
        session_for(face, draw, topts, motion, ro, a.boil)
    };
    let write = |session: &Session, preview: bool| {
        write_animation(session, kind, &dest, sheet_dest.as_deref(), fps)?;
        eprintln!(
            "wrote {} ({} frames, {} template, {} style)",
            out.display(),
            session.frame_count(),
            session.template().name,
            session.style().style.name()
        );
        if !preview {
            return Ok(None);
        }
        // The preview shows the animation when it is an animated PNG, else its apex frame.
        let apex = session.scene(session.apex_index())?;
        let png = match kind {
            AnimOut::Apng => std::fs::read(&dest).map_err(|e| Error::io(&dest, e))?,
            _ => apex.to_png(1.0)?,
        };
        Ok(Some((png, apex.to_svg())))
    };
    if !live.watch {
        let t0 = std::time::Instant::now();
        write(&build()?, false)?;
        if live.verbose {
            eprintln!("rendered in {:.1} ms", ms(t0));
        }
        return Ok(());
    }
    let mut paths = watched_paths(face, draw);
    if !source.starts_with("builtin:") && Path::new(source).exists() {
        paths.push(PathBuf::from(source));
    }
    paths.extend(topts.source_neutral.clone());
    let mut outputs = vec![dest.clone()];
    outputs.extend(sheet_dest.clone());
    watch_session(&paths, &outputs, &live, build, write)
}

/// Renders every frame of the session and writes the animation (and the contact sheet),
/// streaming: frames are rendered in parallel a chunk at a time.
fn write_animation(
    session: &Session,
    kind: AnimOut,
    dest: &Path,
    sheet_dest: Option<&Path>,
    fps: f64,
) -> Result<()> {
    let dir_out = kind == AnimOut::Dir;
    let n = session.frame_count();
    let picked = if sheet_dest.is_some() {
        output::sheet_frames(n, 6, 12)
    } else {
        Vec::new()
    };
    let mut sheet_frames = Vec::with_capacity(picked.len());
    let pb = progress(n, "rendering");
    let chunk = (4 * rayon::current_num_threads()).max(8);
    let mut sink: Option<Sink> = None;
    for start in (0..n).step_by(chunk) {
        let range = start..(start + chunk).min(n);
        let vector = matches!(kind, AnimOut::Lottie | AnimOut::Svg);
        let mut rendered: Vec<(
            tiny_skia::Pixmap,
            Option<String>,
            Option<facetoon_core::scene::Scene>,
        )> = range
            .clone()
            .into_par_iter()
            .map(|i| {
                let scene = session.scene(i)?;
                let svg = dir_out.then(|| scene.to_svg());
                let px = scene.rasterize(1.0)?;
                Ok((px, svg, vector.then_some(scene)))
            })
            .collect::<Result<_>>()?;
        let sink = match &mut sink {
            Some(s) => s,
            None => {
                let (w, h) = (rendered[0].0.width(), rendered[0].0.height());
                let file = || output::temp_file_for(dest).map(std::io::BufWriter::new);
                sink.insert(match kind {
                    AnimOut::Apng => {
                        Sink::Apng(output::ApngWriter::new(file()?, w, h, n, fps, 0)?.named(dest))
                    }
                    AnimOut::Gif => {
                        Sink::Gif(output::GifWriter::new(file()?, w, h, fps)?.named(dest))
                    }
                    AnimOut::Dir => Sink::Dir(output::temp_dir_for(dest)?),
                    AnimOut::Lottie | AnimOut::Svg => Sink::Vector(Vec::with_capacity(n)),
                })
            }
        };
        match sink {
            Sink::Vector(scenes) => {
                scenes.extend(rendered.iter_mut().filter_map(|r| r.2.take()));
            }
            Sink::Apng(enc) => {
                let pngs: Vec<Vec<u8>> = rendered
                    .par_iter()
                    .map(|(px, _, _)| output::encode_png(px))
                    .collect::<Result<_>>()?;
                for png in &pngs {
                    enc.push_png(png)?;
                }
            }
            Sink::Gif(enc) => {
                let quantised: Vec<_> = rendered
                    .par_iter()
                    .map(|(px, _, _)| enc.quantise(px))
                    .collect::<Result<_>>()?;
                for f in quantised {
                    enc.push_frame(f)?;
                }
            }
            Sink::Dir(tmp) => {
                let dir = tmp.path();
                rendered
                    .par_iter()
                    .zip(range.clone().into_par_iter())
                    .try_for_each(|((px, svg, _), i)| -> Result<()> {
                        let write = |name: String, bytes: &[u8]| {
                            std::fs::write(dir.join(&name), bytes)
                                .map_err(|e| output::write_error(&dest.join(&name), e))
                        };
                        write(format!("frame_{i:04}.png"), &output::encode_png(px)?)?;
                        if let Some(svg) = svg {
                            write(format!("frame_{i:04}.svg"), svg.as_bytes())?;
                        }
                        Ok(())
                    })?;
            }
        }
        for (k, (px, _, _)) in range.clone().zip(rendered) {
            if picked.binary_search(&k).is_ok() {
                let mut px = px;
                output::number_frame(&mut px, k);
                sheet_frames.push(px);
            }
        }
        pb.inc(range.len() as u64);
    }
    pb.finish_and_clear();
    let finished = |w: std::io::BufWriter<tempfile::NamedTempFile>| {
        w.into_inner()
            .map_err(|e| output::write_error(dest, e.into_error()))
    };
    let mut staged = output::Staged::new();
    match sink {
        Some(Sink::Apng(enc)) => staged.file(finished(enc.finish()?)?, dest),
        Some(Sink::Gif(enc)) => staged.file(finished(enc.finish()?)?, dest),
        Some(Sink::Dir(tmp)) => staged.dir(tmp, dest),
        Some(Sink::Vector(scenes)) => {
            let text = if kind == AnimOut::Lottie {
                facetoon_core::lottie::to_lottie(&scenes, fps)?
            } else {
                facetoon_core::animated_svg::to_animated_svg(&scenes, fps)?
            };
            staged.bytes(dest, text.as_bytes())?;
        }
        None => return Err(Error::invalid_no_hint("the sequence has no frames")),
    }
    if let Some(sheet_dest) = sheet_dest {
        let px = output::contact_sheet(&sheet_frames, 6, 8, Color::WHITE)?;
        staged.bytes(sheet_dest, &output::encode_png(&px)?)?;
    }
    staged.commit()?;
    Ok(())
}

/// `facetoon transfer`.
#[allow(clippy::too_many_arguments)]
pub fn transfer(
    face: Option<&Path>,
    source: &str,
    opts: &TransferOpts,
    scheme: Option<&str>,
    image_size: Option<&str>,
    allow_mirrored: bool,
    out: &Path,
    photo: &crate::photo::PhotoOpts,
) -> Result<()> {
    let scheme = scheme_for(face, scheme)?;
    let ro = read_options(&scheme, image_size)?;
    let target = match face {
        Some(p) if crate::photo::is_photo(p) => crate::photo::face_from_photo(p, photo)?,
        Some(p) => sane_face(
            io::read_face(p, &ro)?,
            &scheme,
            &p.display().to_string(),
            allow_mirrored,
        )?,
        None if scheme.name == "ibug68" => population::sample_face(),
        None => {
            return Err(Error::invalid_no_hint(
                "--face is required for schemes other than ibug68",
            ))
        }
    };
    if !is_stdout(out) {
        output::resolve_output(out, false)?;
    }
    let frames = transfer_frames(&target, &scheme, source, opts, &ro, allow_mirrored, photo)?;
    if is_stdout(out) {
        return print_out(&io::json::format_sequence_json(&frames, &scheme.name, None));
    }
    io::write_sequence_json(out, &frames, &scheme, None)?;
    eprintln!(
        "wrote {} ({} frames, mode {})",
        out.display(),
        frames.len(),
        opts.mode
    );
    Ok(())
}

/// `facetoon convert`.
pub fn convert_face(face: &FaceArgs, to: &str, out: &Path) -> Result<()> {
    let (shape, from) = load_face(face)?;
    let to = Scheme::resolve(to)?;
    let converted = to_scheme(&shape, &from, &to)?;
    if is_stdout(out) {
        return print_out(&io::json::format_face_json(&converted, &to.name, None));
    }
    io::write_face(out, &converted, &to)?;
    eprintln!("wrote {} ({} → {})", out.display(), from.name, to.name);
    Ok(())
}

/// `facetoon db build`.
pub fn db_build(
    imm: Option<&Path>,
    pairs: Option<&Path>,
    exclude: &str,
    scheme: Option<&str>,
    out: &Path,
    model_out: Option<(&Path, f64)>,
) -> Result<()> {
    let exclude = database::parse_subject_list(exclude)?;
    let (mut db, scheme) = match (imm, pairs) {
        (Some(dir), _) => (
            database::build_imm(dir, &exclude)?,
            Scheme::builtin("imm58")?,
        ),
        (None, Some(list)) => {
            let scheme = Scheme::resolve(scheme.unwrap_or("ibug68"))?;
            (build_pairs(list, &scheme, &exclude)?, scheme)
        }
        (None, None) => {
            return Err(Error::invalid(
                "nothing to build from",
                "pass --imm DIR or --pairs LIST",
            ))
        }
    };
    // Per component, keep the local step only where it beats doing less (validated on the
    // database itself, leaving each person out).
    if db.persons().len() >= 3 {
        let choice = eval::choose_stages(&scheme, &db, VARIANCE_SHARE)?;
        eprintln!(
            "transfer stage per component (leave-one-person-out error / IOD, {} predictions each):",
            choice.predictions
        );
        for (c, e) in &choice.errors {
            eprintln!(
                "  {:<8} neutral {:.4}  transferred {:.4}  local {:.4}  -> {:?}",
                c.name(),
                e[0],
                e[1],
                e[2],
                choice.stages[c]
            );
        }
        db.stages = choice.stages;
    }
    db.save(out)?;
    eprintln!("wrote {}\n{}", out.display(), db.info());
    if let Some((path, share)) = model_out {
        let model = ShapeModel::train(&db.training_shapes(), share)?;
        model.save(path)?;
        eprintln!(
            "wrote {} ({} modes, {:.1} % of variance)",
            path.display(),
            model.n_modes(),
            100.0 * share
        );
    }
    Ok(())
}

/// Reads a pair list: `person label neutral_file expression_file` per line (`#` comments),
/// paths relative to the list.
fn build_pairs(list: &Path, scheme: &Scheme, exclude: &BTreeSet<String>) -> Result<ExpressionDb> {
    let text = facetoon_core::limits::read_text(list, facetoon_core::limits::FileKind::List)?;
    let base = list.parent().unwrap_or(Path::new("."));
    let opts = ReadOptions::new(scheme.clone());
    let mut db = ExpressionDb::new(&scheme.name);
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cols: Vec<&str> = line.split_whitespace().collect();
        if cols.len() != 4 {
            return Err(Error::parse_hint(
                list,
                n + 1,
                format!("expected 4 columns, found {}", cols.len()),
                "write: person label neutral_file expression_file",
            ));
        }
        if exclude.contains(cols[0]) {
            continue;
        }
        let read = |f: &str| {
            let p = base.join(f);
            sane_face(
                io::read_face(&p, &opts)?,
                scheme,
                &p.display().to_string(),
                false,
            )
        };
        db.examples.push(database::Example {
            person: cols[0].into(),
            label: cols[1].into(),
            neutral: read(cols[2])?,
            expression: read(cols[3])?,
        });
    }
    if db.examples.is_empty() {
        return Err(Error::parse(list, None, "the pair list has no pairs"));
    }
    Ok(db)
}

/// `facetoon db info`.
pub fn db_info(path: &Path) -> Result<()> {
    print_out(&format!("{}\n", ExpressionDb::load(path)?.info()))
}

/// IMM subjects with a neutral (type 1) and a smile (type 2).
fn imm_subjects(dir: &Path) -> Result<Vec<eval::Subject>> {
    let db = database::build_imm(dir, &BTreeSet::new())?;
    Ok(db
        .examples
        .into_iter()
        .filter(|e| e.label == "smile")
        .map(|e| eval::Subject {
            id: e.person,
            neutral: e.neutral,
            expression: e.expression,
        })
        .collect())
}

/// The methods reported by `facetoon eval transfer`.
pub fn eval_methods() -> Vec<eval::Method> {
    let m = |name: &str, params: Params| eval::Method {
        name: name.into(),
        params,
    };
    let d = Params::default();
    vec![
        m(
            "neutral",
            Params {
                mode: Mode::Neutral,
                ..d.clone()
            },
        ),
        m(
            "direct",
            Params {
                mode: Mode::Direct,
                ..d.clone()
            },
        ),
        m(
            "pca",
            Params {
                mode: Mode::Pca,
                ..d.clone()
            },
        ),
        m(
            "full (absolute eq. 4)",
            Params {
                form: LocalForm::Absolute,
                ..d.clone()
            },
        ),
        m(
            "full, local step on every component",
            Params {
                stages: Component::ALL.iter().map(|&c| (c, Stage::Local)).collect(),
                ..d.clone()
            },
        ),
        m(
            "full-displacement (default: the database's stage per component)",
            d.clone(),
        ),
        m(
            "full, paper as written",
            Params {
                anchor_neutral: false,
                identity_pairs: false,
                form: LocalForm::Absolute,
                ..d
            },
        ),
    ]
}

/// `facetoon eval transfer`.
pub fn eval_transfer(
    db: &Path,
    targets: &Path,
    sources: Option<&Path>,
    json: bool,
    local: &LocalOpts,
) -> Result<()> {
    let db = ExpressionDb::load(db)?;
    let scheme = Scheme::builtin(&db.scheme)?;
    let t = imm_subjects(targets)?;
    let s = match sources {
        Some(p) => imm_subjects(p)?,
        None => t.clone(),
    };
    let methods = eval_methods()
        .into_iter()
        .map(|m| {
            Ok(eval::Method {
                params: with_local(m.params, local)?,
                ..m
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let mut scores = Vec::new();
    for label in [None, Some("smile".to_string())] {
        let settings = eval::Settings {
            variance_share: VARIANCE_SHARE,
            label: label.clone(),
        };
        let mut sc = eval::evaluate(&scheme, &db, &t, &s, &methods, &settings)?;
        if let Some(l) = &label {
            sc.retain(|m| m.method.starts_with("full"));
            sc.iter_mut()
                .for_each(|m| m.method = format!("{} [{l} pairs only]", m.method));
        }
        scores.extend(sc);
    }
    let text = if json {
        serde_json::to_string_pretty(&scores).map_err(|e| Error::invalid_no_hint(e.to_string()))?
            + "\n"
    } else {
        format!(
            "{} targets x {} sources, leave-one-subject-out; error = mean point distance / outer-eye-corner distance, in %\n\n{}",
            t.len(),
            s.len(),
            eval::markdown_table(&scores)
        )
    };
    print_out(&text)
}

/// Writes to stdout; a closed pipe (`facetoon list | head`) is not an error.
pub fn print_out(text: &str) -> Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io("<stdout>", e)),
        _ => Ok(()),
    }
}

/// `writeln!` into a String (infallible).
macro_rules! outln {
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

/// `facetoon list`.
pub fn list() -> Result<()> {
    let mut out = String::new();
    crate::plugin::list(&mut out);
    use facetoon_core::assets::{self, Kind};
    outln!(out, "style presets (`--style NAME`):");
    let mut seen = Vec::new();
    for root in assets::roots(Kind::Styles, None) {
        for p in preset::load_all(&root.dir)? {
            let name = p.path.file_stem().map(|s| s.to_string_lossy().into_owned());
            let name = name.unwrap_or_default();
            if seen.contains(&name) {
                continue;
            }
            outln!(
                out,
                "  {:<12} {} ({}) [{}: {}]",
                name,
                p.description,
                p.plugin,
                crate::cli_text(&root.origin.to_string()),
                p.path.display()
            );
            seen.push(name);
        }
    }
    outln!(out, "templates (`--template NAME`):");
    for (t, origin) in template::load_search_path(None)? {
        outln!(
            out,
            "  {:<10} {} [{}: {}]",
            t.name,
            t.description,
            crate::cli_text(&origin.to_string()),
            t.dir.display()
        );
    }
    outln!(
        out,
        "builtin sequences: {}",
        population::BUILTIN_SEQUENCES
            .iter()
            .map(|s| format!("builtin:{s}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    print_out(&out)
}
