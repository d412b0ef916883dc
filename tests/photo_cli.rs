//! End-to-end tests of photos in the `facetoon` binary: `detect`, `--face photo.jpg` in
//! render/animate/transfer/convert, performer frames, and bad photos (clear errors, no output).

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use facetoon_photo::image;

fn run(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_facetoon"));
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run facetoon")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> Output {
    let o = run(args, &[]);
    assert!(
        o.status.success(),
        "facetoon {args:?} failed: {}",
        stderr(&o)
    );
    o
}

fn fails(args: &[&str], env: &[(&str, &str)]) -> String {
    let o = run(args, env);
    let e = stderr(&o);
    assert!(!o.status.success(), "facetoon {args:?} should fail");
    assert!(!e.contains("panicked"), "panic: {e}");
    e
}

/// The IMM photos used here, or `None` (skip) without shared data or the model.
fn imm(test: &str) -> Option<PathBuf> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    if facetoon_photo::model::find(None).is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "{test}: no landmark model under CI"
        );
        eprintln!("SKIPPED {test}: no landmark model");
        return None;
    }
    Some(dir)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn read_json_points(p: &Path) -> Vec<[f64; 2]> {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
    assert_eq!(v["scheme"], "ibug68");
    v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn detect_writes_landmarks_and_a_picture() {
    let Some(dir) = imm("detect_writes_landmarks_and_a_picture") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let photo = dir.join("01-1m.jpg");
    let json = tmp.path().join("me.json");
    let show = tmp.path().join("me.png");
    ok(&["detect", s(&photo), "-o", s(&json), "--show", s(&show)]);
    let pts = read_json_points(&json);
    assert_eq!(pts.len(), 68);
    // the landmarks lie on the face the IMM annotation marks (its 58 points' bounds)
    let asf = std::fs::read_to_string(dir.join("01-1m.asf")).unwrap();
    let ann: Vec<[f64; 2]> = asf
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            (v.len() >= 7).then(|| {
                [
                    v[2].parse::<f64>().unwrap() * 640.0,
                    v[3].parse::<f64>().unwrap() * 480.0,
                ]
            })
        })
        .collect();
    // outer eye corners: IMM 21 ↔ iBUG 36, IMM 13 ↔ iBUG 45
    let d = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let iod = d(ann[21], ann[13]);
    assert!(d(pts[36], ann[21]) < 0.1 * iod && d(pts[45], ann[13]) < 0.1 * iod);
    // core reads the file back as a face
    let pts_file = tmp.path().join("back.pts");
    ok(&["convert", "--face", s(&json), "-o", s(&pts_file)]);
    // the picture is the photo with yellow box pixels
    let pic = image::open(&show).unwrap().to_rgb8();
    assert_eq!(pic.dimensions(), (640, 480));
    let yellow = pic.pixels().filter(|p| p.0 == [255, 220, 0]).count();
    assert!(yellow > 500, "{yellow} box pixels");
    // .pts output and a folder for several photos, every face with --all
    let pts_out = tmp.path().join("me.pts");
    ok(&["detect", s(&photo), "-o", s(&pts_out)]);
    assert!(std::fs::read_to_string(&pts_out)
        .unwrap()
        .contains("n_points: 68"));
    let out_dir = tmp.path().join("all/");
    ok(&[
        "detect",
        s(&photo),
        s(&dir.join("02-2m.jpg")),
        "-o",
        s(&out_dir),
        "--all",
    ]);
    assert!(out_dir.join("01-1m_1.json").exists() && out_dir.join("02-2m_1.json").exists());
    // several photos into one file: refused, nothing written
    let one = tmp.path().join("one.json");
    let e = fails(
        &[
            "detect",
            s(&photo),
            s(&dir.join("02-2m.jpg")),
            "-o",
            s(&one),
        ],
        &[],
    );
    assert!(e.contains("DIR/"), "{e}");
    assert!(!one.exists());
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn render_from_a_photo_end_to_end() {
    let Some(dir) = imm("render_from_a_photo_end_to_end") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let photo = dir.join("01-1m.jpg");
    let me = tmp.path().join("me.png");
    let tpl = tmp.path().join("tpl.png");
    ok(&[
        "render",
        "--face",
        s(&photo),
        "--style",
        "plugins/cartoon",
        "-o",
        s(&me),
    ]);
    ok(&[
        "render",
        "--face",
        s(&photo),
        "--style",
        "plugins/cartoon",
        "--palette",
        "template",
        "-o",
        s(&tpl),
    ]);
    let a = image::open(&me).unwrap().to_rgba8();
    let b = image::open(&tpl).unwrap().to_rgba8();
    assert_eq!(a.dimensions(), b.dimensions());
    // same drawing, other colours: many pixels differ, and the photo's skin (a fair,
    // pinkish face under indoor light) is redder than it is blue
    let differ = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert!(
        differ > (a.width() * a.height()) as usize / 10,
        "{differ} pixels differ"
    );
    let (w, h) = a.dimensions();
    let c = a.get_pixel(w / 2, h * 55 / 100); // the cheek/nose area at the face's centre
    assert!(c[0] > c[2], "skin {c:?}");
    // other commands read the photo too
    let tr = tmp.path().join("t.json");
    ok(&[
        "transfer",
        "--face",
        s(&photo),
        "--source",
        "builtin:happy",
        "-o",
        s(&tr),
    ]);
    let conv = tmp.path().join("c.pts");
    ok(&[
        "convert",
        "--face",
        s(&photo),
        "--to",
        "imm58",
        "-o",
        s(&conv),
    ]);
    let e = fails(
        &[
            "render",
            "--face",
            s(&photo),
            "--palette",
            "sepia",
            "-o",
            s(&tpl),
        ],
        &[],
    );
    assert!(e.contains("--palette"), "{e}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn animate_from_performer_frames() {
    let Some(dir) = imm("animate_from_performer_frames") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let frames = tmp.path().join("frames");
    std::fs::create_dir(&frames).unwrap();
    // a performer: neutral, smile, a frame with no face (reuses the box), smile again
    std::fs::copy(dir.join("05-1m.jpg"), frames.join("f1.jpg")).unwrap();
    std::fs::copy(dir.join("05-2m.jpg"), frames.join("f2.jpg")).unwrap();
    image::RgbImage::from_pixel(640, 480, image::Rgb([40, 40, 40]))
        .save(frames.join("f3.png"))
        .unwrap();
    std::fs::copy(dir.join("05-2m.jpg"), frames.join("f10.jpg")).unwrap();
    let gif = tmp.path().join("me.gif");
    let o = ok(&[
        "animate",
        "--face",
        s(&dir.join("01-1m.jpg")),
        "--source",
        s(&frames),
        "--smooth",
        "--style",
        "plugins/cartoon",
        "-o",
        s(&gif),
    ]);
    let e = stderr(&o);
    assert!(
        e.contains("tracked 4 frames") && e.contains("reused"),
        "{e}"
    );
    assert!(std::fs::metadata(&gif).unwrap().len() > 1000);
    // the landmarks of the source frames as a sequence, smoothed or not
    let tr = tmp.path().join("t.json");
    ok(&[
        "transfer",
        "--source",
        s(&frames),
        "--mode",
        "direct",
        "-o",
        s(&tr),
    ]);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&tr).unwrap()).unwrap();
    assert_eq!(v["frames"].as_array().unwrap().len(), 4);
}

#[test]
fn a_video_without_ffmpeg_says_how_to_extract_frames() {
    let tmp = tempfile::tempdir().unwrap();
    let clip = tmp.path().join("clip.mp4");
    std::fs::write(&clip, b"not really a video").unwrap();
    let empty = tmp.path().join("bin");
    std::fs::create_dir(&empty).unwrap();
    let gif = tmp.path().join("x.gif");
    let e = fails(
        &["animate", "--source", s(&clip), "-o", s(&gif)],
        &[("PATH", s(&empty))],
    );
    assert!(
        e.contains("ffmpeg") && e.contains("--source frames/"),
        "{e}"
    );
    assert!(!gif.exists());
}

#[test]
fn bad_photos_fail_clearly_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out.json");
    let show = tmp.path().join("show.png");
    // no face (needs the model to get that far)
    if facetoon_photo::model::find(None).is_ok() {
        let blank = tmp.path().join("wall.png");
        image::RgbImage::from_fn(400, 300, |x, y| {
            image::Rgb([(x % 200) as u8 + 30, (y % 150) as u8 + 50, 90])
        })
        .save(&blank)
        .unwrap();
        let e = fails(
            &["detect", s(&blank), "-o", s(&out), "--show", s(&show)],
            &[],
        );
        assert!(e.contains("no face found") && e.contains("wall.png"), "{e}");
        let me = tmp.path().join("me.png");
        let e = fails(&["render", "--face", s(&blank), "-o", s(&me)], &[]);
        assert!(e.contains("no face found"), "{e}");
        assert!(!me.exists());
    }
    // not an image
    let fake = tmp.path().join("fake.jpg");
    std::fs::write(&fake, b"GIF? no, just text").unwrap();
    let e = fails(&["detect", s(&fake), "-o", s(&out)], &[]);
    assert!(
        e.contains("fake.jpg") && e.contains("not a JPEG or PNG"),
        "{e}"
    );
    assert!(!out.exists() && !show.exists());
    // no model anywhere: says how to install it
    let e = fails(
        &[
            "detect",
            s(&fake),
            "-o",
            s(&out),
            "--landmark-model",
            "/nonexistent/sp.dat",
        ],
        &[],
    );
    assert!(
        e.contains("apt-get install libdlib-data")
            && e.contains("pip install face-recognition-models"),
        "{e}"
    );
    let e = fails(
        &[
            "render",
            "--face",
            s(&fake),
            "-o",
            s(&tmp.path().join("r.png")),
        ],
        &[("FACETOON_LANDMARK_MODEL", "/nonexistent/sp.dat")],
    );
    assert!(e.contains("FACETOON_LANDMARK_MODEL"), "{e}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn asm_trains_and_detects() {
    let Some(dir) = imm("asm_trains_and_detects") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let model = tmp.path().join("asm.ron");
    // a small model (subjects 01–04) keeps the test quick
    ok(&[
        "asm",
        "train",
        "--imm",
        s(&dir),
        "--exclude-subjects",
        "5-32",
        "-o",
        s(&model),
    ]);
    let out = tmp.path().join("f.json");
    ok(&[
        "detect",
        "--method",
        "asm",
        "--asm",
        s(&model),
        s(&dir.join("07-1m.jpg")),
        "-o",
        s(&out),
    ]);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["scheme"], "imm58");
    assert_eq!(v["points"].as_array().unwrap().len(), 58);
    let e = fails(
        &[
            "detect",
            "--method",
            "asm",
            s(&dir.join("07-1m.jpg")),
            "-o",
            s(&out),
        ],
        &[],
    );
    assert!(e.contains("--asm"), "{e}");
    let e = fails(
        &[
            "asm",
            "train",
            "--imm",
            s(&dir),
            "--exclude-subjects",
            "x",
            "-o",
            s(&model),
        ],
        &[],
    );
    assert!(e.contains("subject list"), "{e}");
}
