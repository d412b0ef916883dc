//! The render session: what each kind of edit redoes (style: restyle only, template: refit,
//! face: re-transfer and refit), paths compared in canonical form (relative and absolute are the
//! same folder), and a failed update keeping the last good state and retrying later.
use std::path::{Path, PathBuf};

use facetoon_core::plugin::{Chosen, Plugins};
use facetoon_core::population::{builtin_sequence, sample_face};
use facetoon_core::session::{canonical, Inputs, Motion, Redo, Session, Settings, Sources};
use facetoon_core::{Result, Shape};

struct Files {
    preset: PathBuf,
    face: PathBuf,
}

impl Inputs for Files {
    fn face(&mut self) -> Result<Shape> {
        // The face file holds a horizontal scale factor for the sample face.
        let k: f64 = std::fs::read_to_string(&self.face)
            .map_err(|e| facetoon_core::Error::io(&self.face, e))?
            .trim()
            .parse()
            .map_err(|_| facetoon_core::Error::parse(&self.face, 1, "not a number"))?;
        let f = sample_face();
        let c = f.centroid();
        Ok(Shape::new(
            f.points
                .iter()
                .map(|p| kurbo::Point::new(c.x + k * (p.x - c.x), p.y))
                .collect(),
        ))
    }
    fn style(&mut self) -> Result<Chosen> {
        Plugins::new(&[facetoon_sketch::style, facetoon_cartoon::style])
            .resolve(self.preset.to_str().unwrap(), "")
    }
    fn sequence(&mut self, spec: &str) -> Result<(Vec<Shape>, Shape)> {
        let f = builtin_sequence(spec.trim_start_matches("builtin:"))?;
        let n = f[0].clone();
        Ok((f, n))
    }
    fn sources(&self) -> Sources {
        Sources {
            face: vec![self.face.clone()],
            style: vec![self.preset.clone()],
            sequence: Vec::new(),
        }
    }
}

fn copy_template(name: &str, root: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../templates")
        .join(name);
    let dst = root.join(name);
    std::fs::create_dir_all(&dst).unwrap();
    for f in ["template.ron", "template.svg"] {
        std::fs::copy(src.join(f), dst.join(f)).unwrap();
    }
    dst
}

struct Setup {
    dir: tempfile::TempDir,
    template: PathBuf,
    ron: String,
    preset: PathBuf,
    preset_text: String,
    face: PathBuf,
}

fn setup() -> Setup {
    let dir = tempfile::tempdir().unwrap();
    let template = copy_template("ava", &dir.path().join("templates")).join("template.ron");
    let ron = std::fs::read_to_string(&template).unwrap();
    let preset = dir.path().join("mine.ron");
    let comic = Path::new(env!("CARGO_MANIFEST_DIR")).join("../styles/comic.ron");
    let preset_text = std::fs::read_to_string(comic)
        .unwrap()
        .replace("name: \"comic\"", "name: \"mine\"");
    std::fs::write(&preset, &preset_text).unwrap();
    let face = dir.path().join("face.txt");
    std::fs::write(&face, "1.0").unwrap();
    Setup {
        template,
        ron,
        preset,
        preset_text,
        face,
        dir,
    }
}

fn session(s: &Setup, motion: Motion) -> Session {
    let settings = Settings {
        templates: Some(s.dir.path().join("templates")),
        template: "ava".into(),
        width: 128,
        motion,
        ..Settings::default()
    };
    let inputs = Files {
        preset: s.preset.clone(),
        face: s.face.clone(),
    };
    Session::new(settings, Box::new(inputs)).expect("session")
}

fn svg(s: &Session) -> String {
    s.still().unwrap().to_svg()
}

#[test]
fn each_edit_redoes_what_it_needs() {
    let s = setup();
    let mut ses = session(&s, Motion::Apex("builtin:happy".into()));
    let (svg0, face0, frames0) = (svg(&ses), ses.face().clone(), ses.frames().to_vec());
    assert!(!frames0.is_empty());

    // A style edit (a colour): restyled, not refitted; the picture changes.
    std::fs::write(&s.preset, s.preset_text.replace("#141018", "#c01010")).unwrap();
    let u = ses.update(std::slice::from_ref(&s.preset)).unwrap();
    assert_eq!(
        u.redone,
        Redo {
            style: true,
            ..Redo::default()
        }
    );
    assert!(!u.refit);
    let svg1 = svg(&ses);
    assert_ne!(svg1, svg0);
    assert!(svg1.contains("#c01010") && !svg0.contains("#c01010"));
    assert_eq!(
        ses.frames(),
        &frames0[..],
        "a style edit does not re-transfer"
    );

    // A template edit: refitted; the new skin colour is drawn.
    let skin = s.ron.find("skin:").unwrap();
    let hash = skin + s.ron[skin..].find('#').unwrap();
    let green = format!("{}#30c030{}", &s.ron[..hash], &s.ron[hash + 7..]);
    std::fs::write(&s.template, &green).unwrap();
    let u = ses.update(std::slice::from_ref(&s.template)).unwrap();
    assert!(u.redone.template && !u.redone.style && !u.redone.face && u.refit);
    let svg2 = svg(&ses);
    assert!(svg2.contains("#30c030"), "the template's new skin colour");
    assert_eq!(ses.frames(), &frames0[..]);

    // A face edit: transferred and fitted again.
    std::fs::write(&s.face, "1.1").unwrap();
    let u = ses.update(std::slice::from_ref(&s.face)).unwrap();
    assert!(u.redone.face && u.refit);
    assert_ne!(ses.face(), &face0);
    assert_ne!(ses.frames(), &frames0[..], "a face edit re-transfers");
    assert_ne!(svg(&ses), svg2);

    // Unrelated files change nothing.
    let u = ses.update(&[s.dir.path().join("notes.txt")]).unwrap();
    assert!(u.redone.is_empty() && !u.refit);
}

#[test]
fn paths_are_compared_in_canonical_form() {
    let s = setup();
    let ses = session(&s, Motion::Neutral);
    // The same template file, named through `..` and `.` components.
    let roundabout = s.dir.path().join("templates/ava/../ava/./template.ron");
    assert!(ses.classify(&[roundabout]).template);
    // A relative path from the working directory (the form file watching reports).
    let cwd = std::env::current_dir().unwrap();
    let rel = pathdiff(&canonical(&s.template), &canonical(&cwd));
    assert!(rel.is_relative());
    assert!(ses.classify(&[rel]).template);
    // The folder itself (moved away and recreated).
    assert!(ses.classify(&[s.dir.path().join("templates")]).template);
    // A file that no longer exists still classifies.
    assert!(
        ses.classify(&[s.dir.path().join("templates/ava/gone.svg")])
            .template
    );
    assert!(ses.classify(std::slice::from_ref(&s.preset)).style);
    assert!(ses.classify(&[s.dir.path().join("other.ron")]).is_empty());
}

/// `to` relative to `from` (both canonical), with `..` steps.
fn pathdiff(to: &Path, from: &Path) -> PathBuf {
    let (t, f): (Vec<_>, Vec<_>) = (to.components().collect(), from.components().collect());
    let common = t.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let mut out = PathBuf::new();
    for _ in common..f.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    out
}

#[test]
fn a_failed_update_keeps_the_last_good_state_and_retries() {
    let s = setup();
    let mut ses = session(&s, Motion::Neutral);
    let good = svg(&ses);
    // A broken template: an error naming the file; the picture stays.
    std::fs::write(&s.template, s.ron.replace("skin:", "skni:")).unwrap();
    let e = ses
        .update(std::slice::from_ref(&s.template))
        .unwrap_err()
        .to_string();
    assert!(e.contains("template.ron") && e.contains("skni"), "{e}");
    assert_eq!(svg(&ses), good);
    assert!(ses.pending().template);
    // A style edit meanwhile: still failing (the template is retried), nothing changes.
    std::fs::write(&s.preset, s.preset_text.replace("#141018", "#c01010")).unwrap();
    assert!(ses.update(std::slice::from_ref(&s.preset)).is_err());
    assert_eq!(svg(&ses), good);
    // The template fixed: both edits arrive.
    std::fs::write(&s.template, &s.ron).unwrap();
    let u = ses.update(std::slice::from_ref(&s.template)).unwrap();
    assert!(u.redone.template && u.redone.style);
    assert!(ses.pending().is_empty());
    assert!(svg(&ses).contains("#c01010"));
}

#[test]
fn settings_are_checked_without_naming_options() {
    let s = setup();
    let inputs = || {
        Box::new(Files {
            preset: s.preset.clone(),
            face: s.face.clone(),
        })
    };
    for (settings, want) in [
        (
            Settings {
                width: 4,
                ..Settings::default()
            },
            "output size",
        ),
        (
            Settings {
                exaggeration: 9.0,
                ..Settings::default()
            },
            "caricature factor",
        ),
    ] {
        let e = Session::new(settings, inputs()).unwrap_err().to_string();
        assert!(e.contains(want) && !e.contains("--"), "{e}");
    }
    let e = Session::new(
        Settings {
            templates: Some(s.dir.path().join("templates")),
            template: "zed".into(),
            ..Settings::default()
        },
        inputs(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("zed") && e.contains("templates are ava"), "{e}");
}
