//! The implementations of the subcommands: argument resolution, then calls into facetoon-core.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use facetoon_core::database::{self, ExpressionDb};
use facetoon_core::error::{Error, Result};
use facetoon_core::eval;
use facetoon_core::io::{self, ReadOptions};
use facetoon_core::pipeline::{self, Rig, RigSettings};
use facetoon_core::population;
use facetoon_core::scene::Color;
use facetoon_core::scheme::FaceProblem;
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::style::preset::{self, StylePreset};
use facetoon_core::template::{self, Template};
use facetoon_core::transfer::{LocalForm, Mode, Params, Stage, Transfer};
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
    crate::photo::set_options(&args.photo);
    if let Some(p) = args.face.as_deref().filter(|p| crate::photo::is_photo(p)) {
        return Ok((crate::photo::face_from_photo(p)?, Scheme::ibug68()));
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
    let err = |p: FaceProblem| Error::parse_hint(what, 0, p.to_string(), p.hint());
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
) -> Result<(Vec<Shape>, Shape)> {
    let frames = if let Some(name) = spec.strip_prefix("builtin:") {
        population::builtin_sequence(name)?
    } else if crate::photo::is_photo_source(spec) {
        crate::photo::track_source(spec)?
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
        return Err(Error::invalid(
            format!("the sequence `{spec}` has no frames"),
            "",
        ));
    }
    let neutral = match neutral {
        Some(p) if crate::photo::is_photo(p) => crate::photo::landmarks_of_photo(p)?,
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

/// The database and shape model for a scheme: the given database, or the bundled synthetic one;
/// the given model, or one trained on the database's shapes.
fn db_and_model(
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
                "build one with `facetoon db build` and pass --db",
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
            "train the model on shapes of this scheme (`facetoon db build --model-out`)",
        ));
    }
    Ok((db, model))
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

/// Transfers `spec` onto `face` (all in `scheme`).
fn transfer_frames(
    face: &Shape,
    scheme: &Scheme,
    spec: &str,
    opts: &TransferOpts,
    ro: &ReadOptions,
    allow_mirrored: bool,
) -> Result<Vec<Shape>> {
    let (frames, neutral) = load_source(spec, opts.source_neutral.as_deref(), ro, allow_mirrored)?;
    let (db, model) = db_and_model(opts.db.as_deref(), opts.model.as_deref(), scheme)?;
    let t = Transfer::new(scheme, &model, &db, face, &neutral, &transfer_params(opts)?)?;
    let k = opts.intensity;
    if !(k.is_finite() && (0.0..=5.0).contains(&k)) {
        return Err(Error::invalid(
            format!("--intensity must be in [0, 5], got {k}"),
            "1 = as performed",
        ));
    }
    // Intensity scales each frame's motion from the target neutral: C ← C_TN + k (C − C_TN).
    Ok(t.sequence(&frames)?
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

/// Loads the templates and picks one (`auto` = most similar to the face).
fn choose_template(draw: &DrawArgs, face: &Shape) -> Result<Template> {
    let root = draw
        .templates
        .clone()
        .unwrap_or_else(template::default_root);
    let all = template::load_all(&root)?;
    let scheme = Scheme::ibug68();
    let ranking = pipeline::rank_templates(&all, face, &scheme);
    if draw.explain {
        eprintln!("template ranking (weighted Procrustes residual / eye-corner distance, lower is closer):");
        for (i, score) in &ranking {
            eprintln!("  {:<12} {:.4}", all[*i].name, score);
        }
    }
    // Part libraries (templates/parts): the head by geometry, hair, facial hair and glasses
    // from the appearance (photo or flags); without parts, whole templates as before.
    let lib = facetoon_core::compose::Library::load(&facetoon_core::compose::parts_root(&root))?;
    let want = if draw.template != "auto" && !lib.parts.is_empty() {
        crate::photo::appearance(draw)?
    } else {
        Default::default()
    };
    if draw.template != "auto" {
        let head = all
            .iter()
            .find(|t| t.name == draw.template)
            .cloned()
            .ok_or_else(|| {
                let names: Vec<&str> = all.iter().map(|t| t.name.as_str()).collect();
                Error::invalid(
                    format!("no template named `{}`", draw.template),
                    format!("templates are {}", names.join(", ")),
                )
            })?;
        return compose_parts(draw, head, &lib, &want);
    }
    let want = crate::photo::appearance(draw)?;
    let wants_parts = want.hair_length.is_some()
        || want.hair_style.is_some()
        || want.facial_hair.is_some()
        || want.glasses.is_some();
    let best = if !lib.parts.is_empty() && wants_parts {
        facetoon_core::select::choose_head(&all, &ranking, &want)
    } else {
        facetoon_core::select::choose(&all, &ranking, &want)
    }
    .ok_or_else(|| {
        Error::invalid(
            format!("no ibug68 template in {}", root.display()),
            "pass --templates DIR",
        )
    })?;
    if draw.explain {
        eprintln!(
            "chosen: {} (cost {:.4}: {})",
            all[best.index].name,
            best.cost,
            best.reasons.join("; ")
        );
    }
    compose_parts(draw, all[best.index].clone(), &lib, &want)
}

/// The head with the parts the appearance asks for (`--explain` prints each choice and why).
fn compose_parts(
    draw: &DrawArgs,
    head: Template,
    lib: &facetoon_core::compose::Library,
    want: &facetoon_core::select::Appearance,
) -> Result<Template> {
    if lib.parts.is_empty() {
        return Ok(head);
    }
    let (sel, why) = facetoon_core::select::choose_parts(&head, lib, want)
        .map_err(|e| Error::invalid(e, "see `facetoon list` or templates/parts/"))?;
    if draw.explain {
        for w in &why {
            eprintln!("  {w}");
        }
    }
    if sel.is_plain() {
        return Ok(head);
    }
    let t = facetoon_core::compose::compose(&head, lib, &sel)?;
    if draw.explain {
        eprintln!("composed: {}", t.name);
    }
    Ok(t)
}

/// Largest `--exaggerate`: beyond it caricatures fold over themselves (the face is warped
/// through itself), so larger values are refused rather than drawn as a tangle of lines.
const MAX_EXAGGERATE: f64 = 4.0;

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

/// `facetoon render`.
pub fn render(
    face: &FaceArgs,
    draw: &DrawArgs,
    topts: &TransferOpts,
    expression: Option<&str>,
    out: &Path,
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
    let chosen = resolve_style(&draw.style, &draw.style_options)?;
    let style = &chosen.style;
    let face = face_ibug68(face)?;
    let rig = rig_for(draw, &face, &chosen)?;
    let strokes = match expression {
        None => rig.neutral_strokes(),
        Some(name) => {
            let ro = ReadOptions::new(Scheme::ibug68());
            let frames = transfer_frames(
                &face,
                &Scheme::ibug68(),
                &format!("builtin:{name}"),
                topts,
                &ro,
                false,
            )?;
            rig.frame_strokes(&apex(&frames))?
        }
    };
    let scene = rig.render(style.as_ref(), &strokes, 0, draw.seed, &chosen.options)?;
    let bytes = if svg {
        scene.to_svg().into_bytes()
    } else {
        scene.to_png(1.0)?
    };
    if to_stdout {
        return print_out(&String::from_utf8_lossy(&bytes));
    }
    io::write_atomic(out, &bytes)?;
    eprintln!(
        "wrote {} ({} template, {} style)",
        out.display(),
        rig.template().name,
        style.name()
    );
    Ok(())
}

/// What `render --watch` watches: the templates folder, a style preset file, the face file.
pub fn watched_paths(face: &FaceArgs, draw: &DrawArgs) -> Vec<PathBuf> {
    let mut v = vec![draw
        .templates
        .clone()
        .unwrap_or_else(template::default_root)];
    if draw.style.ends_with(".ron") {
        v.push(PathBuf::from(&draw.style));
    }
    v.extend(crate::plugin::watched(&draw.style));
    if let Some(f) = &face.face {
        v.push(io::split_selector(f).0);
    }
    v
}

/// Runs `job` now and again after every change under `paths` (events are collected for
/// 150 ms after the first, so one save is one run). A failing run is reported and changes nothing on disk:
/// outputs are written atomically, so the last good result stays. Events on `output` itself
/// (and on temporary files) are ignored. Runs until interrupted.
pub fn watch(paths: &[PathBuf], output: &Path, mut job: impl FnMut() -> Result<()>) -> Result<()> {
    use notify::Watcher;
    let (tx, rx) = std::sync::mpsc::channel::<notify::Result<notify::Event>>();
    let werr = |e: notify::Error| Error::invalid(format!("cannot watch files: {e}"), "");
    let mut watcher = notify::recommended_watcher(tx).map_err(werr)?;
    // Editors save by replacing files, which ends a watch on the file itself: files are
    // watched through their folder, and only events naming them count.
    let (dirs, files): (Vec<&PathBuf>, Vec<&PathBuf>) = paths.iter().partition(|p| p.is_dir());
    let files: Vec<PathBuf> = files
        .iter()
        .map(|f| std::fs::canonicalize(f).unwrap_or_else(|_| f.to_path_buf()))
        .collect();
    for d in &dirs {
        watcher
            .watch(d, notify::RecursiveMode::Recursive)
            .map_err(werr)?;
        // A folder replaced wholesale (moved away and recreated, as `git checkout` does) is a
        // new folder the watch above does not see: its parent tells when it comes back.
        if let Some(parent) = std::fs::canonicalize(d)
            .ok()
            .and_then(|c| c.parent().map(Path::to_path_buf))
        {
            let _ = watcher.watch(&parent, notify::RecursiveMode::NonRecursive);
        }
    }
    for f in &files {
        let parent = f
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        watcher
            .watch(parent, notify::RecursiveMode::NonRecursive)
            .map_err(werr)?;
    }
    let dirs: Vec<PathBuf> = dirs
        .iter()
        .map(|d| std::fs::canonicalize(d).unwrap_or_else(|_| d.to_path_buf()))
        .collect();
    let output = std::fs::canonicalize(output).unwrap_or_else(|_| output.to_path_buf());
    let report = |r: Result<()>| match r {
        Ok(()) => {}
        Err(e) => {
            eprintln!("error: {e}\n  (kept the last good output; fix the file and save again)")
        }
    };
    report(job());
    eprintln!(
        "watching {} for changes (Ctrl-C to stop)",
        paths
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let relevant = |ev: &notify::Event| {
        !ev.kind.is_access()
            && ev.paths.iter().any(|p| {
                let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
                *p != output
                    && !name.starts_with(".tmp")
                    && (files.contains(p) || dirs.iter().any(|d| p.starts_with(d)))
            })
    };
    while let Ok(ev) = rx.recv() {
        if !ev.as_ref().is_ok_and(relevant) {
            continue;
        }
        // One save is several events: wait a moment, then take everything queued (a fixed
        // window, so a viewer polling the output cannot postpone the re-render forever).
        std::thread::sleep(std::time::Duration::from_millis(150));
        while rx.try_recv().is_ok() {}
        // Follow folders that were replaced: watch whatever is at their path now.
        for d in &dirs {
            let _ = watcher.unwatch(d);
            if d.is_dir() {
                let _ = watcher.watch(d, notify::RecursiveMode::Recursive);
            }
        }
        report(job());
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
            let frames = transfer_frames(&face, &Scheme::ibug68(), &spec, topts, &ro, false)?;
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
    let first = &frames[0];
    frames
        .iter()
        .max_by(|a, b| a.mean_distance(first).total_cmp(&b.mean_distance(first)))
        .cloned()
        .unwrap_or_default()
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
}

impl AnimOut {
    fn of(out: &Path) -> Result<AnimOut> {
        if out.to_string_lossy().ends_with('/') || out.is_dir() {
            return Ok(AnimOut::Dir);
        }
        match extension(out).as_str() {
            "png" | "apng" => Ok(AnimOut::Apng),
            "gif" => Ok(AnimOut::Gif),
            _ => Err(Error::invalid(
                format!("cannot write `{}`", out.display()),
                "use OUT.png (animated PNG), OUT.gif or a folder DIR/",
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
}

/// `facetoon animate`. Frames are rendered in parallel a chunk at a time and streamed into the
/// encoder (or the frame folder), so memory stays bounded whatever the sequence length. All
/// outputs (the animation and `--sheet`) are staged beside their targets and moved into place
/// together at the end: a failed run leaves the old outputs or nothing, never a part.
pub fn animate(a: &AnimateArgs) -> Result<()> {
    let (face, draw, topts, out) = (&a.face, &a.draw, &a.transfer, a.output.as_path());
    let (source, fps, sheet, boil) = (a.source.as_str(), a.fps, a.sheet.as_deref(), a.boil);
    if !(fps > 0.0 && fps.is_finite()) {
        return Err(Error::invalid(
            format!("--fps must be positive, got {fps}"),
            "",
        ));
    }
    let kind = AnimOut::of(out)?;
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
    let chosen = resolve_style(&draw.style, &draw.style_options)?;
    let style = &chosen.style;
    let face68 = face_ibug68(face)?;
    let ro = read_options(&Scheme::ibug68(), face.image_size.as_deref())?;
    let frames = transfer_frames(
        &face68,
        &Scheme::ibug68(),
        source,
        topts,
        &ro,
        face.allow_mirrored,
    )?;
    let rig = rig_for(draw, &face68, &chosen)?;
    let n = frames.len();
    let picked = if sheet.is_some() {
        output::pick_frames(n, 12)
    } else {
        Vec::new()
    };
    let mut sheet_frames = Vec::with_capacity(picked.len());
    let pb = progress(n, "rendering");
    let chunk = (4 * rayon::current_num_threads()).max(8);
    let mut sink: Option<Sink> = None;
    for start in (0..n).step_by(chunk) {
        let range = start..(start + chunk).min(n);
        let rendered: Vec<(tiny_skia::Pixmap, Option<String>)> = range
            .clone()
            .into_par_iter()
            .map(|i| {
                let strokes = rig.frame_strokes(&frames[i])?;
                let seed = if boil {
                    draw.seed.wrapping_add(i as u64)
                } else {
                    draw.seed
                };
                let scene = rig.render(style.as_ref(), &strokes, i, seed, &chosen.options)?;
                let svg = dir_out.then(|| scene.to_svg());
                Ok((scene.rasterize(1.0)?, svg))
            })
            .collect::<Result<_>>()?;
        let sink = match &mut sink {
            Some(s) => s,
            None => {
                let (w, h) = (rendered[0].0.width(), rendered[0].0.height());
                let file = || output::temp_file_for(&dest).map(std::io::BufWriter::new);
                sink.insert(match kind {
                    AnimOut::Apng => Sink::Apng(output::ApngWriter::new(file()?, w, h, n, fps, 0)?),
                    AnimOut::Gif => Sink::Gif(output::GifWriter::new(file()?, w, h, fps)?),
                    AnimOut::Dir => Sink::Dir(output::temp_dir_for(&dest)?),
                })
            }
        };
        match sink {
            Sink::Apng(enc) => {
                let pngs: Vec<Vec<u8>> = rendered
                    .par_iter()
                    .map(|(px, _)| output::encode_png(px))
                    .collect::<Result<_>>()?;
                for png in &pngs {
                    enc.push_png(png)?;
                }
            }
            Sink::Gif(enc) => {
                let quantised: Vec<_> = rendered
                    .par_iter()
                    .map(|(px, _)| enc.quantise(px))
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
                    .try_for_each(|((px, svg), i)| -> Result<()> {
                        let write = |name: String, bytes: &[u8]| {
                            std::fs::write(dir.join(&name), bytes)
                                .map_err(|e| Error::io(dest.join(&name), e))
                        };
                        write(format!("frame_{i:04}.png"), &output::encode_png(px)?)?;
                        if let Some(svg) = svg {
                            write(format!("frame_{i:04}.svg"), svg.as_bytes())?;
                        }
                        Ok(())
                    })?;
            }
        }
        for (k, (px, _)) in range.clone().zip(rendered) {
            if picked.binary_search(&k).is_ok() {
                sheet_frames.push(px);
            }
        }
        pb.inc(range.len() as u64);
    }
    pb.finish_and_clear();
    let finished = |w: std::io::BufWriter<tempfile::NamedTempFile>| {
        w.into_inner().map_err(|e| Error::io(&dest, e.into_error()))
    };
    let mut staged = output::Staged::new();
    match sink {
        Some(Sink::Apng(enc)) => staged.file(finished(enc.finish()?)?, &dest),
        Some(Sink::Gif(enc)) => staged.file(finished(enc.finish()?)?, &dest),
        Some(Sink::Dir(tmp)) => staged.dir(tmp, &dest),
        None => return Err(Error::invalid("the sequence has no frames", "")),
    }
    if let Some(sheet_dest) = &sheet_dest {
        let px = output::contact_sheet(&sheet_frames, 6, 8, Color::WHITE)?;
        staged.bytes(sheet_dest, &output::encode_png(&px)?)?;
    }
    staged.commit()?;
    eprintln!(
        "wrote {} ({} frames, {} template, {} style)",
        out.display(),
        n,
        rig.template().name,
        style.name()
    );
    Ok(())
}

/// `facetoon transfer`.
pub fn transfer(
    face: Option<&Path>,
    source: &str,
    opts: &TransferOpts,
    scheme: Option<&str>,
    image_size: Option<&str>,
    allow_mirrored: bool,
    out: &Path,
) -> Result<()> {
    let scheme = scheme_for(face, scheme)?;
    let ro = read_options(&scheme, image_size)?;
    let target = match face {
        Some(p) if crate::photo::is_photo(p) => crate::photo::face_from_photo(p)?,
        Some(p) => sane_face(
            io::read_face(p, &ro)?,
            &scheme,
            &p.display().to_string(),
            allow_mirrored,
        )?,
        None if scheme.name == "ibug68" => population::sample_face(),
        None => {
            return Err(Error::invalid(
                "--face is required for schemes other than ibug68",
                "",
            ))
        }
    };
    if !is_stdout(out) {
        output::resolve_output(out, false)?;
    }
    let frames = transfer_frames(&target, &scheme, source, opts, &ro, allow_mirrored)?;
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
        return Err(Error::parse(list, 0, "the pair list has no pairs"));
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
        serde_json::to_string_pretty(&scores).map_err(|e| Error::invalid(e.to_string(), ""))? + "\n"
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

/// `facetoon lint`: templates (folders with `template.ron`) and style presets (`*.ron`).
pub fn lint(paths: &[PathBuf]) -> Result<()> {
    let roots = if paths.is_empty() {
        vec![template::default_root(), preset::default_root()]
    } else {
        paths.to_vec()
    };
    let (mut templates, mut presets) = (Vec::new(), Vec::new());
    for r in &roots {
        if r.is_file() {
            presets.push(r.clone());
        } else if r.join("template.ron").exists() {
            templates.push(r.clone());
        } else {
            let rd = std::fs::read_dir(r).map_err(|e| Error::io(r, e))?;
            let mut sub: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
            sub.sort();
            templates.extend(
                sub.iter()
                    .filter(|p| p.join("template.ron").exists())
                    .cloned(),
            );
            // part libraries: <r>/parts/<kind>/<name>/ (or r itself is a parts folder)
            templates.extend(facetoon_core::compose::part_dirs(
                &facetoon_core::compose::parts_root(r),
            ));
            templates.extend(facetoon_core::compose::part_dirs(r));
            presets.extend(
                sub.into_iter()
                    .filter(|p| p.is_file() && extension(p) == "ron"),
            );
        }
    }
    // A `.ron` file is a scheme when its root struct says so (`Scheme(...)`), else a preset.
    let (schemes, presets): (Vec<PathBuf>, Vec<PathBuf>) = presets.into_iter().partition(|p| {
        facetoon_core::limits::read_text(p, facetoon_core::limits::FileKind::Scheme)
            .ok()
            .and_then(|t| facetoon_core::ron_text::root_struct_name(&t))
            .is_some_and(|n| n == "Scheme")
    });
    let mut diags: Vec<template::Diagnostic> =
        templates.iter().flat_map(|d| template::lint(d)).collect();
    diags.extend(presets.iter().flat_map(|p| lint_preset(p)));
    diags.extend(schemes.iter().flat_map(|p| lint_scheme(p)));
    diags.sort_by(|a, b| (&a.file, a.line).cmp(&(&b.file, b.line)));
    for d in &diags {
        eprintln!("{d}");
    }
    let errors = diags.iter().filter(|d| d.is_error()).count();
    eprintln!(
        "linted {} templates, {} style presets and {} schemes: {errors} errors, {} warnings",
        templates.len(),
        presets.len(),
        schemes.len(),
        diags.len() - errors
    );
    if errors > 0 {
        return Err(Error::invalid(
            format!("{errors} lint errors"),
            "fix the problems listed above",
        ));
    }
    Ok(())
}

/// Problems of one landmark scheme: syntax, unknown keys and names, and the validator's
/// invariants (an error, with its line when known); then warnings for what validates but
/// would work badly: mirror pairs between components that are not each other's mirror image,
/// and fewer than 3 stable points (head motion cannot be removed) or stable points in one
/// component only.
fn lint_scheme(path: &Path) -> Vec<template::Diagnostic> {
    let s = match Scheme::load(path) {
        Ok(s) => s,
        Err(Error::Parse {
            line,
            message,
            hint,
            ..
        }) => return vec![template::Diagnostic::error(path, line, message, hint)],
        Err(Error::Invalid { message, hint }) => {
            return vec![template::Diagnostic::error(path, 0, message, hint)]
        }
        Err(e) => return vec![template::Diagnostic::error(path, 0, e.to_string(), "")],
    };
    let mut out = Vec::new();
    let owner = |i: usize| {
        s.components
            .iter()
            .find(|d| d.indices().contains(&i))
            .map(|d| d.component)
    };
    let mirror_of = |c: Component| match c {
        Component::EyeL => Component::EyeR,
        Component::EyeR => Component::EyeL,
        Component::BrowL => Component::BrowR,
        Component::BrowR => Component::BrowL,
        other => other,
    };
    for &(i, j) in &s.mirror {
        if let (Some(a), Some(b)) = (owner(i), owner(j)) {
            if mirror_of(a) != b {
                out.push(template::Diagnostic::warning(
                    path,
                    0,
                    format!(
                        "mirror pair ({i}, {j}) joins `{a}` and `{b}`, which are not mirror images"
                    ),
                    format!("a point of `{a}` mirrors onto `{}`", mirror_of(a)),
                ));
            }
        }
    }
    let stable_parts: BTreeSet<Component> = s.stable.iter().filter_map(|&i| owner(i)).collect();
    if s.stable.len() < 3 || stable_parts.len() < 2 {
        out.push(template::Diagnostic::warning(
            path,
            0,
            format!(
                "{} stable points in {} component(s): head motion cannot be removed reliably",
                s.stable.len(),
                stable_parts.len()
            ),
            "list at least 3 points that expressions hardly move (eye corners, nose, jaw ends) in `stable`",
        ));
    }
    out
}

/// Problems of one style preset: syntax and fields, the plugin, and whether the plugin accepts
/// the options (it renders a test face with them).
fn lint_preset(path: &Path) -> Vec<template::Diagnostic> {
    let err = |line, message: String, hint: &str| {
        vec![template::Diagnostic::error(path, line, message, hint)]
    };
    let p = match StylePreset::load(path) {
        Ok(p) => p,
        Err(Error::Parse {
            line,
            message,
            hint,
            ..
        }) => return err(line, message, &hint),
        Err(e) => return err(0, e.to_string(), ""),
    };
    let style = match crate::plugin::registry().preset_plugin(&p) {
        Ok((s, _, _)) => s,
        Err(Error::Parse {
            line,
            message,
            hint,
            ..
        }) => return err(line, message, &hint),
        Err(e) => return err(p.plugin_line, e.to_string(), ""),
    };
    let declared = crate::plugin::lint_preset_options(&p);
    if !declared.is_empty() {
        return declared;
    }
    let strokes = facetoon_core::brush::fixtures::face(256.0);
    let palette = facetoon_core::style::Palette::default();
    let input = facetoon_core::style::StyleInput {
        strokes: &strokes,
        width: 256.0,
        height: 256.0,
        face_scale: facetoon_core::brush::fixtures::FACE_SCALE_512 / 2.0,
        palette: &palette,
        seed: 1,
        frame: 0,
        options: &p.options,
    };
    match style.render(&input) {
        Ok(_) => Vec::new(),
        Err(e) => err(
            p.options_line,
            format!("the {} plugin rejects these options: {e}", p.plugin),
            &format!(
                "see the parameters of the plugin `{}` (facetoon list)",
                p.plugin
            ),
        ),
    }
}

/// Writes to stdout; a closed pipe (`facetoon list | head`) is not an error.
fn print_out(text: &str) -> Result<()> {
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
    outln!(out, "style presets ({}):", preset::default_root().display());
    for p in preset::load_all(&preset::default_root())? {
        outln!(out, "  {:<12} {} ({})", p.name, p.description, p.plugin);
    }
    outln!(out, "templates ({}):", template::default_root().display());
    for t in template::load_all(&template::default_root())? {
        outln!(out, "  {:<10} {}", t.name, t.description);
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
