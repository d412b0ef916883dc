//! Photos as faces: the command line's glue to `facetoon-photo` (detection, the 68 landmarks,
//! the palette sampled from the photo, performer frames tracked and smoothed).

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use clap::Args;
use facetoon_core::error::{Error, Result};
use facetoon_core::io;
use facetoon_core::scene::Color;
use facetoon_core::style::Palette;
use facetoon_core::{Scheme, Shape};
use facetoon_photo as fp;
use fp::image;

/// Options for faces read from photos.
#[derive(Args, Debug, Clone, Default)]
pub struct PhotoOpts {
    /// dlib's shape_predictor_68_face_landmarks.dat (default: $FACETOON_LANDMARK_MODEL, then
    /// /usr/share/dlib/, then the face_recognition_models Python package).
    #[arg(long, value_name = "FILE")]
    pub landmark_model: Option<PathBuf>,
    /// Colours of a photo face: `photo` (sampled from the photo: skin, hair, brows, iris, lips)
    /// or `template` (the artist's). Default: photo for photo faces.
    #[arg(long, value_name = "photo|template")]
    pub palette: Option<String>,
    /// Smooth landmarks tracked over performer frames (--source DIR of images or a video) with
    /// a One-Euro filter.
    #[arg(long)]
    pub smooth: bool,
    /// Which face of a photo with several to use: N counts from 1, largest first, as
    /// `facetoon detect --all --show` numbers them (default: the largest). Not for the
    /// performer's frames, which follow their largest face.
    #[arg(long, value_name = "N", conflicts_with = "face_at")]
    pub face_number: Option<usize>,
    /// Which face of a photo with several to use: the one whose box holds the pixel X,Y.
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
    pub face_at: Option<[f64; 2]>,
}

/// `X,Y` as a pixel.
fn parse_pixel(s: &str) -> std::result::Result<[f64; 2], String> {
    let bad = || format!("`{s}` is not a pixel: give X,Y, e.g. 420,310");
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    let x: f64 = x.trim().parse().map_err(|_| bad())?;
    let y: f64 = y.trim().parse().map_err(|_| bad())?;
    if x.is_finite() && y.is_finite() {
        Ok([x, y])
    } else {
        Err(bad())
    }
}

/// `facetoon detect`.
#[derive(Args, Debug)]
pub struct DetectArgs {
    /// Photos (JPEG or PNG).
    #[arg(required = true)]
    pub photos: Vec<PathBuf>,
    /// Output: OUT.json or OUT.pts (one photo), or DIR/ (one STEM.json per photo; with
    /// --format pts, .pts files).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Every face, not only the largest: files STEM_1, STEM_2, ... (largest first).
    #[arg(long)]
    pub all: bool,
    /// File format inside an output folder: json or pts.
    #[arg(long, default_value = "json")]
    pub format: String,
    /// Also draw the boxes and points on the photo: OUT.png (one photo) or DIR/.
    #[arg(long, value_name = "OUT.png|DIR/")]
    pub show: Option<PathBuf>,
    /// Landmark method: `ert` (dlib's 68-point model) or `asm` (a classic Active Shape Model
    /// trained with `facetoon asm train`, IMM's 58 points; needs --asm).
    #[arg(long, default_value = "ert")]
    pub method: String,
    /// The ASM (.ron from `facetoon asm train`) for --method asm.
    #[arg(long, value_name = "FILE")]
    pub asm: Option<PathBuf>,
    #[command(flatten)]
    pub photo: PhotoOpts,
}

static PALETTE: Mutex<Option<fp::palette::PhotoColors>> = Mutex::new(None);
static DESCRIPTION: Mutex<Option<fp::describe::Description>> = Mutex::new(None);

/// What reads appearance from photos: with the person-mask and sex networks when their models
/// are installed (`scripts/fetch-models`), loaded once.
fn reader() -> &'static fp::describe::Reader {
    static READER: std::sync::OnceLock<fp::describe::Reader> = std::sync::OnceLock::new();
    READER.get_or_init(fp::describe::Reader::new)
}
/// Landmark models loaded so far, by the `--landmark-model` asked for (a cache: loading
/// takes a third of a second; the options themselves are passed to each call).
#[allow(clippy::type_complexity)]
static LANDMARKERS: Mutex<Vec<(Option<PathBuf>, &'static fp::Landmarker)>> = Mutex::new(Vec::new());

/// Forgets the photo face of the previous run (its palette and description): `facetoon
/// batch` runs many commands in one process.
pub fn reset_run_state() {
    *PALETTE.lock().unwrap_or_else(|e| e.into_inner()) = None;
    *DESCRIPTION.lock().unwrap_or_else(|e| e.into_inner()) = None;
}

impl PhotoOpts {
    /// The photo crate's options for these command-line options.
    pub fn options(&self) -> Result<fp::PhotoOptions> {
        let palette = match self.palette.as_deref() {
            None => fp::PaletteChoice::Photo,
            Some(p) => p.parse().map_err(|_| {
                Error::invalid(
                    format!("unknown --palette `{p}`"),
                    "use --palette photo or --palette template",
                )
            })?,
        };
        Ok(fp::PhotoOptions {
            landmark_model: self.landmark_model.clone(),
            detect: fp::detect::DetectOptions::default(),
            palette,
            smooth: self.smooth,
            face: match (self.face_number, self.face_at) {
                (Some(n), _) => fp::FaceChoice::Number(n),
                (None, Some(p)) => fp::FaceChoice::At(p),
                (None, None) => fp::FaceChoice::Largest,
            },
        })
    }
}

/// True for the image files read as photos: .jpg, .jpeg, .png.
pub fn is_photo(p: &Path) -> bool {
    let ext = p
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    matches!(ext.as_str(), "jpg" | "jpeg" | "png")
}

fn is_video(p: &Path) -> bool {
    let ext = p
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    matches!(
        ext.as_str(),
        "mp4" | "mov" | "avi" | "mkv" | "webm" | "m4v" | "mpg" | "mpeg"
    )
}

fn err(e: fp::Error) -> Error {
    let hint = match &e {
        fp::Error::NoFace(_) => {
            "use a well-lit photo with the whole face visible and turned to the camera"
        }
        fp::Error::ModelMissing(_) | fp::Error::Model(_) => "",
        fp::Error::Image(_) => "use a JPEG or PNG photo",
        fp::Error::NotThatFace(_) => {
            "`facetoon detect PHOTO --all --show faces.png` draws every face with its number"
        }
        fp::Error::Io(..) => "",
    };
    Error::invalid(e.to_string(), hint)
}

/// The landmark model and detector of `o`, loaded once per model.
fn landmarker(o: &fp::PhotoOptions) -> Result<&'static fp::Landmarker> {
    let mut cache = LANDMARKERS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, lm)) = cache.iter().find(|(m, _)| *m == o.landmark_model) {
        return Ok(lm);
    }
    let lm: &'static fp::Landmarker = Box::leak(Box::new(
        fp::Landmarker::with_options(o).map_err(|e| Error::invalid_no_hint(e.to_string()))?,
    ));
    cache.push((o.landmark_model.clone(), lm));
    Ok(lm)
}

/// A photo read upright, with its grey version.
fn read_photo(path: &Path) -> Result<(image::RgbImage, fp::GreyImage)> {
    let rgb = fp::image_io::load_rgb(path).map_err(err)?;
    let grey = fp::GreyImage::from_rgb(&rgb);
    Ok((rgb, grey))
}

/// The face of a photo that `--face-number` / `--face-at` name (the largest by default).
fn chosen_face(
    lm: &fp::Landmarker,
    grey: &fp::GreyImage,
    o: &fp::PhotoOptions,
    path: &Path,
) -> Result<fp::Face> {
    lm.chosen_face_with(grey, &o.detect, o.face)
        .map_err(|e| match e.in_file(path) {
            e @ fp::Error::NotThatFace(_) => Error::invalid(
                e.to_string(),
                format!(
                    "`facetoon detect {} --all --show faces.png` draws every face with its number",
                    path.display()
                ),
            ),
            e => err(e),
        })
}

/// The 68 landmarks (ibug68, pixels) of the chosen face in a photo (the largest by default).
pub fn landmarks_of_photo(path: &Path, o: &PhotoOpts) -> Result<Shape> {
    let o = o.options()?;
    let lm = landmarker(&o)?;
    let (_, grey) = read_photo(path)?;
    let face = chosen_face(lm, &grey, &o, path)?;
    Ok(Shape::from_xy(&face.points))
}

/// The 68 landmarks (ibug68, pixels) of the chosen face in a photo (the largest by
/// default); with `--palette photo` (the default) its colours are kept for the drawing.
pub fn face_from_photo(path: &Path, o: &PhotoOpts) -> Result<Shape> {
    let o = o.options()?;
    let lm = landmarker(&o)?;
    let (rgb, grey) = read_photo(path)?;
    let face = chosen_face(lm, &grey, &o, path)?;
    let described = reader().describe(&rgb, &face.points);
    // the face parser's hair pixels, where it ran: the hair's own colour (the palette's band
    // above the forehead also catches skin and background)
    let parsed_hair = described
        .features
        .parse
        .as_ref()
        .and_then(|p| p.hair.as_ref())
        .filter(|_| !described.greyscale)
        .map(|h| fp::palette::lab_to_srgb([h.l[2], h.ab[0], h.ab[1]]));
    *DESCRIPTION.lock().unwrap_or_else(|e| e.into_inner()) = Some(described);
    match o.palette {
        fp::PaletteChoice::Photo => {
            let mut colours = fp::palette::sample(&rgb, &face.points);
            if parsed_hair.is_some() {
                colours.hair = parsed_hair;
            }
            *PALETTE.lock().unwrap_or_else(|e| e.into_inner()) = Some(colours)
        }
        fp::PaletteChoice::Template => {}
    }
    Ok(Shape::from_xy(&face.points))
}

/// Puts the colours sampled from a photo face (if any) into a template's palette. Shadows
/// are the sampled colour darkened as the template darkens its own.
pub fn apply_palette(p: &mut Palette) {
    let Some(c) = PALETTE.lock().unwrap_or_else(|e| e.into_inner()).clone() else {
        return;
    };
    let sampled = c.clone();
    let c = c.white_balanced([p.sclera.r, p.sclera.g, p.sclera.b]);
    if std::env::var_os("FACETOON_DEBUG_PALETTE").is_some() {
        eprintln!("photo palette (sampled): {sampled:?}");
        eprintln!("photo palette (white-balanced): {c:?}");
    }
    let col = |v: [u8; 3]| Color::rgb(v[0], v[1], v[2]);
    let shade = |base: Color, old: Color, old_shadow: Color, new: [u8; 3]| {
        // keep the template's shadow/base ratio per channel
        let f = |o: u8, s: u8, n: u8| {
            let r = if o == 0 { 0.8 } else { s as f64 / o as f64 };
            (n as f64 * r).round().clamp(0.0, 255.0) as u8
        };
        let _ = base;
        Color::rgb(
            f(old.r, old_shadow.r, new[0]),
            f(old.g, old_shadow.g, new[1]),
            f(old.b, old_shadow.b, new[2]),
        )
    };
    let tone = DESCRIPTION
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .as_ref()
        .and_then(|d| d.skin_tone);
    if let Some(s) = c.skin {
        let s = match tone {
            Some(t) => fp::palette::skin_as_drawn(s, t),
            None => s,
        };
        if std::env::var_os("FACETOON_DEBUG_PALETTE").is_some() {
            eprintln!("photo palette (drawn skin, tone {tone:?}): {s:?}");
        }
        p.skin_shadow = shade(p.skin, p.skin, p.skin_shadow, s);
        p.skin = col(s);
    }
    if let Some(h) = c.hair {
        let described = DESCRIPTION
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone();
        let h = match &described {
            Some(d) if !d.greyscale => hair_as_drawn(h, &d.hair_colour),
            _ => h,
        };
        p.hair_shadow = shade(p.hair, p.hair, p.hair_shadow, h);
        p.hair = col(h);
    }
    if let Some(b) = c.brow {
        p.brow = col(b);
    }
    if let Some(i) = c.iris {
        p.iris = col(i);
    }
    if let Some(l) = c.lips {
        p.lips = col(l);
    }
    if let Some(k) = c.cloth {
        p.cloth = col(k);
    }
}

/// An artist's hair colour for each class `describe` reads (sRGB): what a caricaturist
/// paints for black, brown, blond, red and grey hair.
const HAIR_SWATCHES: [(&str, [u8; 3]); 5] = [
    ("black", [38, 32, 30]),
    ("brown", [104, 68, 44]),
    ("blond", [206, 166, 96]),
    ("red", [176, 86, 44]),
    ("grey", [168, 164, 160]),
];

/// The hair colour drawn for a photo's (white-balanced) hair sample and the class read:
/// photos in dim light put all hair at nearly the same dark lightness, where a viewer still
/// sees "blond" or "red" from the hue against the skin, so the drawing takes its lightness
/// mostly from the class's swatch (70 %) and its hue and chroma half from the photo. An
/// unknown class keeps the sample.
pub fn hair_as_drawn(sample: [u8; 3], class: &str) -> [u8; 3] {
    let Some((_, swatch)) = HAIR_SWATCHES.iter().find(|(n, _)| *n == class) else {
        return sample;
    };
    let (a, b) = (
        fp::palette::srgb_to_lab(sample),
        fp::palette::srgb_to_lab(*swatch),
    );
    fp::palette::lab_to_srgb([
        0.3 * a[0] + 0.7 * b[0],
        0.5 * a[1] + 0.5 * b[1],
        0.5 * a[2] + 0.5 * b[2],
    ])
}

/// True when `--source` names performer photos: a video file, or a folder holding images
/// and no landmark files (a folder of `.pts`/`.asf`/`.json`/`.xml` frames stays a landmark
/// sequence even when the photos lie beside them).
pub fn is_photo_source(spec: &str) -> bool {
    let p = Path::new(spec);
    if is_video(p) {
        return true;
    }
    let Ok(rd) = std::fs::read_dir(p) else {
        return false;
    };
    let files: Vec<PathBuf> = rd.flatten().map(|e| e.path()).collect();
    let landmarks = files.iter().any(|f| {
        f.extension().and_then(|e| e.to_str()).is_some_and(|e| {
            matches!(
                e.to_ascii_lowercase().as_str(),
                "pts" | "asf" | "json" | "xml"
            )
        })
    });
    !landmarks && files.iter().any(|f| is_photo(f))
}

/// Landmarks of every frame of a performer: a folder of images (natural order) or a video
/// (through ffmpeg). A frame where no face is found reuses the previous frame's box; with
/// `--smooth`, a One-Euro filter smooths the tracks.
pub fn track_source(spec: &str, o: &PhotoOpts) -> Result<Vec<Shape>> {
    let o = o.options()?;
    let p = Path::new(spec);
    let _tmp;
    let dir = if is_video(p) {
        let t = extract_frames(p)?;
        let d = t.path().to_path_buf();
        _tmp = t;
        d
    } else {
        p.to_path_buf()
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| Error::io(&dir, e))?
        .flatten()
        .map(|e| e.path())
        .filter(|f| is_photo(f))
        .collect();
    files.sort_by_cached_key(|f| natural_key(f));
    if files.is_empty() {
        return Err(Error::invalid_no_hint(format!(
            "{}: no .jpg/.png frames",
            dir.display()
        )));
    }
    let lm = landmarker(&o)?;
    let smooth = o.smooth;
    let mut filter = fp::smooth::PointsFilter::new(1.0, 4.0);
    let mut prev: Option<fp::FaceBox> = None;
    let mut out = Vec::with_capacity(files.len());
    let mut reused = 0;
    for f in &files {
        let (_, grey) = read_photo(f)?;
        let face = match lm.faces_with(&grey, &o.detect).into_iter().next() {
            Some(face) => face,
            None => match prev {
                Some(r) => {
                    reused += 1;
                    lm.face_in(&grey, r)
                }
                None => {
                    return Err(Error::invalid(
                        format!("{}: no face found in the first frame", f.display()),
                        "start the performance with the face visible and turned to the camera",
                    ))
                }
            },
        };
        prev = Some(face.rect);
        let pts = if smooth {
            filter.filter(&face.points, 1.0 / 24.0, face.rect.width() as f64)
        } else {
            face.points.clone()
        };
        out.push(Shape::from_xy(&pts));
    }
    eprintln!(
        "tracked {} frames from {}{}{}",
        out.len(),
        dir.display(),
        if reused > 0 {
            format!(" ({reused} without a detection reused the previous box)")
        } else {
            String::new()
        },
        if smooth { ", smoothed" } else { "" }
    );
    Ok(out)
}

/// Splits a file name into text and numbers so `frame10` sorts after `frame9`.
fn natural_key(p: &Path) -> Vec<(String, u64)> {
    let name = p
        .file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    let mut out = Vec::new();
    let mut text = String::new();
    let mut num = String::new();
    for ch in name.chars() {
        if ch.is_ascii_digit() {
            num.push(ch);
        } else {
            if !num.is_empty() {
                out.push((std::mem::take(&mut text), num.parse().unwrap_or(u64::MAX)));
                num.clear();
            }
            text.push(ch);
        }
    }
    out.push((text, num.parse().unwrap_or(0)));
    out
}

fn extract_frames(video: &Path) -> Result<tempfile::TempDir> {
    let how = format!(
        "extract the frames yourself: `ffmpeg -i {} frames/%05d.png`, then pass --source frames/",
        video.display()
    );
    if !video.is_file() {
        return Err(Error::invalid_no_hint(format!(
            "{}: no such video file",
            video.display()
        )));
    }
    let tmp = tempfile::tempdir().map_err(|e| Error::io(std::env::temp_dir(), e))?;
    let status = std::process::Command::new("ffmpeg")
        .args(["-loglevel", "error", "-nostdin", "-i"])
        .arg(video)
        .arg(tmp.path().join("%05d.png"))
        .status();
    match status {
        Err(_) => Err(Error::invalid(
            format!(
                "{}: ffmpeg is not on PATH, so the video cannot be read",
                video.display()
            ),
            how,
        )),
        Ok(s) if !s.success() => Err(Error::invalid(
            format!("{}: ffmpeg could not read the video ({s})", video.display()),
            how,
        )),
        Ok(_) => Ok(tmp),
    }
}

/// `facetoon asm`.
#[derive(clap::Subcommand, Debug)]
pub enum AsmCommand {
    /// Train a classic Active Shape Model on IMM photos (NN-Tg.jpg with their .asf).
    Train {
        /// IMM folder.
        #[arg(long)]
        imm: PathBuf,
        /// Subjects to leave out, e.g. 25-32 or 3,7-9.
        #[arg(long, default_value = "")]
        exclude_subjects: String,
        /// Output .ron file.
        #[arg(short, long)]
        output: PathBuf,
    },
}

fn subject_list(spec: &str) -> Result<Vec<u32>> {
    let mut out = Vec::new();
    for part in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let bad = || Error::invalid(format!("bad subject list `{spec}`"), "e.g. 25-32 or 3,7-9");
        match part.split_once('-') {
            Some((a, b)) => {
                let (a, b): (u32, u32) =
                    (a.parse().map_err(|_| bad())?, b.parse().map_err(|_| bad())?);
                out.extend(a..=b);
            }
            None => out.push(part.parse().map_err(|_| bad())?),
        }
    }
    Ok(out)
}

/// `facetoon asm train`.
pub fn asm(cmd: &AsmCommand) -> Result<()> {
    let AsmCommand::Train {
        imm,
        exclude_subjects,
        output,
    } = cmd;
    let model = fp::asm::Asm::train_imm(imm, &subject_list(exclude_subjects)?).map_err(err)?;
    model.save(output).map_err(err)?;
    eprintln!(
        "wrote {} ({} points, {} modes)",
        output.display(),
        model.n,
        model.modes.len()
    );
    Ok(())
}

/// `facetoon detect`: landmarks of the photos' faces, all computed before anything is written.
pub fn detect(a: &DetectArgs) -> Result<()> {
    let o = a.photo.options()?;
    let asm = match (a.method.as_str(), &a.asm) {
        ("ert", _) => None,
        ("asm", Some(p)) => Some(fp::asm::Asm::load(p).map_err(err)?),
        ("asm", None) => {
            return Err(Error::invalid(
                "--method asm needs --asm FILE",
                "train one with `facetoon asm train --imm DIR -o asm.ron`",
            ))
        }
        (m, _) => {
            return Err(Error::invalid(
                format!("unknown --method `{m}`"),
                "use --method ert or --method asm",
            ))
        }
    };
    let scheme = if asm.is_some() {
        Scheme::builtin("imm58")?
    } else {
        Scheme::ibug68()
    };
    let ext = match a.format.as_str() {
        "json" | "pts" => a.format.clone(),
        f => {
            return Err(Error::invalid(
                format!("unknown --format `{f}`"),
                "use --format json or --format pts",
            ))
        }
    };
    let out_is_dir = a.output.is_dir() || a.output.to_string_lossy().ends_with('/');
    if !out_is_dir && a.photos.len() > 1 {
        return Err(Error::invalid(
            format!("{} photos but one output file", a.photos.len()),
            "give an output folder: -o DIR/",
        ));
    }
    if !out_is_dir {
        let e = a
            .output
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        if e != "json" && e != "pts" {
            return Err(Error::invalid(
                format!("cannot write landmarks to `{}`", a.output.display()),
                "use OUT.json, OUT.pts or DIR/",
            ));
        }
    }
    let show_is_dir = a
        .show
        .as_ref()
        .is_some_and(|s| s.is_dir() || s.to_string_lossy().ends_with('/'));
    if let Some(s) = &a.show {
        if !show_is_dir && a.photos.len() > 1 {
            return Err(Error::invalid(
                "--show names one file but several photos are given",
                "give a folder: --show DIR/",
            ));
        }
        if !show_is_dir && !s.to_string_lossy().to_ascii_lowercase().ends_with(".png") {
            return Err(Error::invalid(
                format!("--show {}: the picture is written as PNG", s.display()),
                "use --show OUT.png or --show DIR/",
            ));
        }
    }
    // the model first (a missing one is the likeliest problem), then every photo before
    // anything is written, so a failure writes nothing
    let lm = if asm.is_none() {
        Some(landmarker(&o)?)
    } else {
        None
    };
    let mut results = Vec::new();
    for p in &a.photos {
        let (rgb, grey) = read_photo(p)?;
        if let Some(asm) = &asm {
            let det = fp::detect::FaceDetector::new();
            let mut faces: Vec<fp::Face> = det
                // the ASM is placed in upright boxes
                .detect(
                    &grey,
                    &fp::detect::DetectOptions {
                        tilt: 0.0,
                        ..o.detect
                    },
                )
                .into_iter()
                .map(|d| fp::Face {
                    rect: d.rect,
                    score: d.score,
                    points: asm.fit(&grey, d.raw),
                })
                .collect();
            faces.sort_by_key(|f| std::cmp::Reverse(f.rect.area()));
            if faces.is_empty() {
                return Err(err(fp::Error::NoFace(format!(
                    "{}: no face found in the {}×{} image",
                    p.display(),
                    grey.width,
                    grey.height
                ))));
            }
            if !a.all {
                faces = vec![o.face.choose(faces).map_err(|e| err(e.in_file(p)))?];
            }
            results.push((p.clone(), rgb, faces));
            continue;
        }
        let lm = lm.expect("loaded above for the ERT");
        // every face: tilted heads beside upright ones too
        let opts = fp::detect::DetectOptions {
            tilt_always: a.all,
            ..o.detect
        };
        let mut faces = lm.faces_with(&grey, &opts);
        if faces.is_empty() {
            return Err(err(lm
                .largest_face_with(&grey, &opts)
                .unwrap_err()
                .in_file(p)));
        }
        if !a.all {
            if o.face == fp::FaceChoice::Largest {
                faces.truncate(1);
            } else {
                faces = vec![chosen_face(lm, &grey, &o, p)?];
            }
        }
        results.push((p.clone(), rgb, faces));
    }
    let mut written = 0;
    for (p, rgb, faces) in &results {
        let stem = p
            .file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        for (k, f) in faces.iter().enumerate() {
            let target = if out_is_dir {
                let name = if a.all {
                    format!("{stem}_{}.{ext}", k + 1)
                } else {
                    format!("{stem}.{ext}")
                };
                a.output.join(name)
            } else if a.all {
                let s = a.output.file_stem().unwrap_or_default().to_string_lossy();
                let e = a.output.extension().unwrap_or_default().to_string_lossy();
                a.output.with_file_name(format!("{s}_{}.{e}", k + 1))
            } else {
                a.output.clone()
            };
            if let Some(d) = target.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
            }
            io::write_face(&target, &Shape::from_xy(&f.points), &scheme)?;
            written += 1;
        }
        if let Some(s) = &a.show {
            let target = if show_is_dir {
                s.join(format!("{stem}.png"))
            } else {
                s.clone()
            };
            if let Some(d) = target.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
            }
            let pic = fp::draw::draw_faces(rgb, faces);
            let mut bytes = Vec::new();
            pic.write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Png,
            )
            .map_err(|e| {
                Error::invalid_no_hint(format!("cannot encode {}: {e}", target.display()))
            })?;
            io::write_atomic(&target, &bytes)?;
        }
        let f = &faces[0];
        eprintln!(
            "{}: {} face{} ({}: box {}×{} at ({}, {}), score {:.1})",
            p.display(),
            faces.len(),
            if faces.len() == 1 { "" } else { "s" },
            if a.all || o.face == fp::FaceChoice::Largest {
                "largest"
            } else {
                "chosen"
            },
            f.rect.width(),
            f.rect.height(),
            f.rect.left,
            f.rect.top,
            f.score
        );
    }
    eprintln!(
        "wrote {written} landmark file{} to {}",
        if written == 1 { "" } else { "s" },
        a.output.display()
    );
    Ok(())
}

/// `facetoon describe`.
#[derive(Args, Debug)]
pub struct DescribeArgs {
    /// Photos (JPEG or PNG).
    #[arg(required = true)]
    pub photos: Vec<PathBuf>,
    /// Also print the measurements behind each class.
    #[arg(long)]
    pub features: bool,
    #[command(flatten)]
    pub photo: PhotoOpts,
}

/// `facetoon describe`: the appearance of the chosen face (the largest by default) of each
/// photo as JSON (an object
/// for one photo, an array for several), all read before anything is printed.
pub fn describe(a: &DescribeArgs) -> Result<()> {
    let o = a.photo.options()?;
    let lm = landmarker(&o)?;
    let mut out = Vec::new();
    for p in &a.photos {
        let (rgb, grey) = read_photo(p)?;
        let face = chosen_face(lm, &grey, &o, p)?;
        let d = reader().describe(&rgb, &face.points);
        let mut v = serde_json::to_value(&d)
            .map_err(|e| Error::invalid_no_hint(format!("{}: {e}", p.display())))?;
        if let Some(m) = v.as_object_mut() {
            if !a.features {
                m.remove("features");
            }
            m.insert("photo".into(), p.display().to_string().into());
        }
        out.push(v);
    }
    let v = if out.len() == 1 {
        out.remove(0)
    } else {
        serde_json::Value::Array(out)
    };
    println!(
        "{}",
        serde_json::to_string_pretty(&v).map_err(|e| Error::invalid_no_hint(e.to_string()))?
    );
    Ok(())
}

/// The appearance wanted of the character: the command line's `--hair`, `--facial-hair` and
/// `--glasses`, else what `describe` read from the photo face (if the face is a photo).
pub fn appearance(draw: &crate::DrawArgs) -> Result<facetoon_core::select::Appearance> {
    use facetoon_core::select::{check_name, Appearance};
    let d = DESCRIPTION
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .clone();
    let mut want = Appearance::default();
    if let Some(h) = &draw.hair {
        if check_name("hair", h).is_ok() {
            want.hair_length = Some((h.clone(), "--hair".into()));
        } else {
            // a hair part by name (checked against the part library when composing)
            want.hair_style = Some((h.clone(), "--hair".into()));
        }
    } else if let Some(d) = &d {
        want.hair_length = Some((d.hair_length.clone(), "read from the photo".into()));
    }
    if let Some(f) = &draw.facial_hair {
        check_name("facial hair", f).map_err(|e| Error::invalid(e, "e.g. --facial-hair beard"))?;
        want.facial_hair = Some((f.clone(), "--facial-hair".into()));
    } else if let Some(d) = &d {
        want.facial_hair = Some((d.facial_hair.clone(), "read from the photo".into()));
    }
    if draw.glasses {
        want.glasses = Some((true, "--glasses".into()));
    } else if draw.no_glasses {
        want.glasses = Some((false, "--no-glasses".into()));
    } else if let Some(d) = &d {
        want.glasses = Some((d.glasses, "read from the photo".into()));
    }
    if let Some(d) = &d {
        want.face_shape = Some((d.face_shape.clone(), "the landmarks".into()));
        if let (Some(t), Some(p)) = (&d.hair_texture, d.curly_probability) {
            want.hair_texture = Some((
                t.clone(),
                format!("the curly probe (curly: {:.0} %)", 100.0 * p),
            ));
        }
        // the hairline read with the photo's hair length only (`--hair short` draws the plain
        // short part)
        if let (Some(h), Some(p), None) = (&d.hairline, d.receding_probability, &draw.hair) {
            want.hairline = Some((
                h.clone(),
                format!("the receding probe (receding: {:.0} %)", 100.0 * p),
            ));
        }
        if let (Some(sex), Some(p)) = (&d.sex, d.female_probability) {
            want.sex = Some((
                sex.clone(),
                format!("the sex network (woman: {:.0} %)", 100.0 * p),
            ));
        }
    }
    if draw.explain {
        if let Some(d) = &d {
            eprintln!(
                "read from the photo: hair {}{} {} {:?}, facial hair {}, glasses {}, skin {:?}{}, face shape {}{}",
                d.hair_length,
                if d.hair_texture.as_deref() == Some("curly") { " curly" } else { "" },
                d.hair_colour,
                d.hair_rgb,
                d.facial_hair,
                d.glasses,
                d.skin_rgb,
                d.skin_tone.map_or(String::new(), |t| format!(
                    " tone {t:.1} of 6 (the skin-tone probe: the drawn lightness takes {:.0} % from it)",
                    100.0 * fp::palette::SKIN_READING_SHARE
                )),
                d.face_shape,
                if d.greyscale { " (grey photo: hair colour from lightness)" } else { "" }
            );
            if let Some(sex) = &d.sex {
                eprintln!(
                    "  sex {sex} (woman: {:.0} %)",
                    100.0 * d.female_probability.unwrap_or(0.0)
                );
            }
            if d.networks.is_empty() {
                eprintln!("  networks: none, colour analysis alone");
            } else {
                eprintln!("  networks: {}", d.networks.join(", "));
            }
            for n in &d.notes {
                eprintln!("  note: {n}");
            }
        }
    }
    Ok(want)
}

#[cfg(test)]
mod hair_colour_tests {
    use super::*;

    /// One dim, dark hair sample (as IMM's light gives every head): the class read decides
    /// what a viewer sees: blond lighter than brown lighter than black, red the reddest, and
    /// the photo's hue still shifts the result.
    #[test]
    fn the_class_read_decides_the_drawn_lightness_and_the_photo_tints_it() {
        let dark = [52, 34, 26];
        let lab = |c: &str| fp::palette::srgb_to_lab(hair_as_drawn(dark, c));
        let (black, brown, blond, red) = (lab("black"), lab("brown"), lab("blond"), lab("red"));
        assert!(
            black[0] < brown[0] && brown[0] < blond[0],
            "{black:?} {brown:?} {blond:?}"
        );
        assert!(red[1] > brown[1] && red[1] > blond[1], "{red:?}");
        // 70 % of the swatch's lightness, 30 % of the sample's (independent computation)
        let want = 0.3 * fp::palette::srgb_to_lab(dark)[0]
            + 0.7 * fp::palette::srgb_to_lab([206, 166, 96])[0];
        assert!((blond[0] - want).abs() < 1.0, "{} vs {want}", blond[0]);
        // a bluish-grey sample pulls the same class's hue away from a warm one's
        let cool = fp::palette::srgb_to_lab(hair_as_drawn([40, 44, 60], "brown"));
        assert!(cool[2] < brown[2], "{cool:?} vs {brown:?}");
        // unknown classes keep the sample
        assert_eq!(hair_as_drawn(dark, "green"), dark);
    }
}
