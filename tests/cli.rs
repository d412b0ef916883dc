//! End-to-end tests of the `facetoon` binary: outputs exist and are well formed, bad inputs fail
//! with a clear message (never a panic) and leave no output behind.

use crate::common;

use std::path::Path;
use std::process::{Command, Output};

const PNG_SIG: &[u8] = b"\x89PNG\r\n\x1a\n";

fn facetoon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .output()
        .expect("run facetoon")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs and asserts success.
fn ok(args: &[&str]) -> Output {
    let o = facetoon(args);
    assert!(
        o.status.success(),
        "facetoon {args:?} failed: {}",
        stderr(&o)
    );
    assert!(
        !stderr(&o).contains("panicked"),
        "facetoon {args:?} panicked: {}",
        stderr(&o)
    );
    o
}

/// Runs, asserts a clean failure whose message contains every `needles` (case-insensitive).
fn fails(args: &[&str], needles: &[&str]) -> String {
    let o = facetoon(args);
    let err = stderr(&o);
    assert!(
        !o.status.success(),
        "facetoon {args:?} should fail; stderr: {err}"
    );
    assert!(
        !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
        "facetoon {args:?} panicked: {err}"
    );
    assert!(
        o.status.code().is_some(),
        "facetoon {args:?} was killed by a signal: {err}"
    );
    let low = err.to_lowercase();
    eprintln!("facetoon {args:?} -> {}", err.trim());
    for n in needles {
        assert!(
            low.contains(&n.to_lowercase()),
            "facetoon {args:?}: message lacks `{n}`: {err}"
        );
    }
    err
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 temp path")
}

fn png_chunks(bytes: &[u8]) -> Vec<String> {
    assert!(bytes.starts_with(PNG_SIG), "not a PNG");
    let mut out = Vec::new();
    let mut i = 8;
    while i + 8 <= bytes.len() {
        let len = u32::from_be_bytes(bytes[i..i + 4].try_into().expect("4 bytes")) as usize;
        out.push(String::from_utf8_lossy(&bytes[i + 4..i + 8]).into_owned());
        i += 12 + len;
    }
    out
}

#[test]
fn render_svg_and_png() {
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = dir.path().join("x.svg");
    let png = dir.path().join("x.png");
    ok(&["render", "--size", "160", "-o", s(&svg)]);
    let text = std::fs::read_to_string(&svg).expect("svg written");
    let tree = common::parse_svg(&text, "render -o x.svg");
    assert!(
        (tree.size().width() - 160.0).abs() < 0.5,
        "svg width {}",
        tree.size().width()
    );
    ok(&[
        "render",
        "--size",
        "160",
        "--style",
        "cartoon",
        "--expression",
        "happy",
        "-o",
        s(&png),
    ]);
    let bytes = std::fs::read(&png).expect("png written");
    assert!(bytes.starts_with(PNG_SIG), "x.png lacks the PNG signature");
    let px = tiny_skia::Pixmap::decode_png(&bytes).expect("png decodes");
    assert_eq!(px.width(), 160);
    let (_, drawn) = common::ink_stats(&px);
    assert!(
        drawn * 100 > (px.width() * px.height()) as usize,
        "rendered PNG is nearly blank"
    );
}

#[test]
fn animate_gif_apng_and_frames() {
    let dir = tempfile::tempdir().expect("tempdir");
    let gif = dir.path().join("x.gif");
    ok(&[
        "animate",
        "--source",
        "builtin:blink",
        "--size",
        "96",
        "-o",
        s(&gif),
    ]);
    let g = std::fs::read(&gif).expect("gif written");
    assert!(
        g.starts_with(b"GIF89a") || g.starts_with(b"GIF87a"),
        "x.gif lacks the GIF signature"
    );
    // builtin:blink has 11 frames: 11 image descriptors follow graphic control extensions.
    let frames = g.windows(3).filter(|w| w == b"\x21\xF9\x04").count();
    assert!(
        frames >= 11,
        "expected >= 11 GIF frames, found {frames} graphic control blocks"
    );

    let apng = dir.path().join("x.png");
    ok(&[
        "animate",
        "--source",
        "builtin:blink",
        "--size",
        "96",
        "-o",
        s(&apng),
    ]);
    let chunks = png_chunks(&std::fs::read(&apng).expect("apng written"));
    assert!(
        chunks.iter().any(|c| c == "acTL"),
        "x.png is not animated (no acTL): {chunks:?}"
    );
    assert_eq!(
        chunks.iter().filter(|c| *c == "fcTL").count(),
        11,
        "one fcTL per frame"
    );
    assert_eq!(chunks.last().map(String::as_str), Some("IEND"));

    let out = dir.path().join("frames");
    let sheet = dir.path().join("sheet.png");
    let out_arg = format!("{}/", s(&out));
    ok(&[
        "animate",
        "--source",
        "builtin:blink",
        "--size",
        "96",
        "-o",
        &out_arg,
        "--sheet",
        s(&sheet),
    ]);
    for i in 0..11 {
        let png = out.join(format!("frame_{i:04}.png"));
        let svg = out.join(format!("frame_{i:04}.svg"));
        assert!(
            std::fs::read(&png).expect("frame png").starts_with(PNG_SIG),
            "{} is not a PNG",
            png.display()
        );
        common::parse_svg(
            &std::fs::read_to_string(&svg).expect("frame svg"),
            &svg.display().to_string(),
        );
    }
    assert!(
        !out.join("frame_0011.png").exists(),
        "more frames than the sequence has"
    );
    let sheet_px = tiny_skia::Pixmap::load_png(&sheet).expect("sheet decodes");
    assert!(
        sheet_px.width() > 96,
        "contact sheet is not wider than one frame"
    );
}

#[test]
fn transfer_writes_json() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out.json");
    ok(&["transfer", "--source", "builtin:happy", "-o", s(&out)]);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("json written"))
            .expect("valid JSON");
    assert_eq!(v["scheme"], "ibug68");
    let frames = v["frames"].as_array().expect("frames array");
    assert_eq!(
        frames.len(),
        facetoon_core::population::builtin_sequence("happy")
            .expect("happy")
            .len()
    );
    for f in frames {
        let pts = f.as_array().expect("frame is an array");
        assert_eq!(pts.len(), 68);
        for p in pts {
            let xy = p.as_array().expect("point is an array");
            assert_eq!(xy.len(), 2);
            assert!(
                xy.iter().all(|c| c.as_f64().is_some_and(f64::is_finite)),
                "non-finite point {p}"
            );
        }
    }
    // Frame 0 is the target's neutral: the bundled sample face.
    let face = facetoon_core::population::sample_face();
    for (p, q) in frames[0]
        .as_array()
        .expect("frame 0")
        .iter()
        .zip(&face.points)
    {
        let (x, y) = (p[0].as_f64().expect("x"), p[1].as_f64().expect("y"));
        assert!(
            (x - q.x).abs() < 1e-3 && (y - q.y).abs() < 1e-3,
            "frame 0 is not the sample face"
        );
    }
}

#[test]
fn lint_and_list_bundled() {
    let o = ok(&["lint"]);
    assert!(
        stderr(&o).contains("0 errors"),
        "lint summary: {}",
        stderr(&o)
    );
    let o = ok(&["list"]);
    let out = String::from_utf8_lossy(&o.stdout);
    for name in ["sketch", "cartoon", "ink", "builtin:blink"] {
        assert!(out.contains(name), "list lacks {name}: {out}");
    }
}

#[test]
fn bad_inputs_fail_cleanly_without_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("x.png");
    let o = s(&out);
    let missing = dir.path().join("nope.pts");
    fails(&["render", "--face", s(&missing), "-o", o], &["nope.pts"]);
    fails(
        &["render", "--style", "watercolor", "-o", o],
        &["unknown style", "watercolor", "sketch"],
    );
    fails(&["render", "--template", "zed", "-o", o], &["zed", "ava"]);
    fails(
        &["render", "--expression", "giggle", "-o", o],
        &["giggle", "happy"],
    );
    fails(
        &["animate", "--source", "builtin:giggle", "-o", o],
        &["giggle"],
    );
    let ten = dir.path().join("ten.pts");
    let mut text = String::from("version: 1\nn_points: 10\n{\n");
    for i in 0..10 {
        text.push_str(&format!("{} {}\n", 100 + 10 * i, 200 + 3 * i));
    }
    text.push_str("}\n");
    std::fs::write(&ten, text).expect("write pts");
    // the library names settings ("the `scheme` setting"); the command line shows its flags
    let e = fails(&["render", "--face", s(&ten), "-o", o], &["ten.pts", "10"]);
    assert!(
        e.contains("set --scheme to the scheme") && !e.contains("setting"),
        "{e}"
    );
    let asf = dir.path().join("x.asf");
    let e = fails(&["convert", "-o", s(&asf)], &["x.asf", "image size"]);
    assert!(
        e.contains("give --image-size (WxH)") && !e.contains("setting"),
        "{e}"
    );
    assert!(
        !out.exists(),
        "a failed render left {} behind",
        out.display()
    );
    let bmp = dir.path().join("x.bmp");
    fails(&["render", "-o", s(&bmp)], &["x.bmp", ".svg"]);
    assert!(
        !bmp.exists(),
        "a failed render left {} behind",
        bmp.display()
    );
    let avi = dir.path().join("x.avi");
    fails(
        &[
            "animate",
            "--source",
            "builtin:blink",
            "--size",
            "64",
            "-o",
            s(&avi),
        ],
        &["x.avi"],
    );
    assert!(
        !avi.exists(),
        "a failed animate left {} behind",
        avi.display()
    );
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .expect("read tempdir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name())
        .collect();
    assert_eq!(
        leftovers.len(),
        1,
        "failed commands left files behind: {leftovers:?}"
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn imm_face_renders() {
    let Some(imm) = common::shared_or_skip("imm_face_db/01-1m.asf", "imm_face_renders") else {
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("imm.png");
    ok(&[
        "render",
        "--face",
        s(&imm),
        "--size",
        "128",
        "--expression",
        "surprise",
        "-o",
        s(&out),
    ]);
    let px = tiny_skia::Pixmap::load_png(&out).expect("png decodes");
    let (_, drawn) = common::ink_stats(&px);
    assert!(
        drawn * 100 > (px.width() * px.height()) as usize,
        "IMM render is nearly blank"
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn imm_db_build_and_info() {
    let Some(imm) = common::shared_or_skip("imm_face_db", "imm_db_build_and_info") else {
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let db = dir.path().join("imm.ron");
    ok(&["db", "build", "--imm", s(&imm), "-o", s(&db)]);
    assert!(db.exists());
    let o = ok(&["db", "info", s(&db)]);
    let info = String::from_utf8_lossy(&o.stdout).to_lowercase();
    assert!(info.contains("imm58"), "db info lacks the scheme: {info}");
    let parsed = facetoon_core::database::ExpressionDb::load(&db).expect("db loads");
    assert_eq!(parsed.scheme, "imm58");
    assert!(
        parsed.persons().len() >= 10,
        "only {} persons",
        parsed.persons().len()
    );
    assert!(parsed.labels().contains("smile"));
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn pairs_db_model_transfer_and_convert_on_imm() {
    let Some(imm) =
        common::shared_or_skip("imm_face_db", "pairs_db_model_transfer_and_convert_on_imm")
    else {
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    // A pair list in the documented format, paths relative to the list.
    let list = dir.path().join("pairs.txt");
    let mut text = String::from("# person label neutral expression\n");
    for n in 1..=6 {
        let f = |t: u8| imm.join(format!("{n:02}-{t}m.asf"));
        if f(1).exists() && f(2).exists() {
            text.push_str(&format!("p{n} smile {} {}\n", s(&f(1)), s(&f(2))));
        }
    }
    std::fs::write(&list, &text).unwrap();
    let db = dir.path().join("mine.ron");
    let model = dir.path().join("model.ron");
    ok(&[
        "db",
        "build",
        "--pairs",
        s(&list),
        "--scheme",
        "imm58",
        "-o",
        s(&db),
        "--model-out",
        s(&model),
    ]);
    let parsed = facetoon_core::database::ExpressionDb::load(&db).expect("db loads");
    assert!(parsed.examples.len() >= 4 && parsed.labels().contains("smile"));
    // Transfer a real smile onto another real face with that database and model.
    let seq = dir.path().join("seq.txt");
    std::fs::write(
        &seq,
        format!(
            "{}\n{}\n",
            s(&imm.join("07-1m.asf")),
            s(&imm.join("07-2m.asf"))
        ),
    )
    .unwrap();
    let out = dir.path().join("t.json");
    let target = imm.join("09-1m.asf");
    ok(&[
        "transfer",
        "--face",
        s(&target),
        "--source",
        s(&seq),
        "--db",
        s(&db),
        "--model",
        s(&model),
        "-o",
        s(&out),
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(json["scheme"], "imm58");
    assert_eq!(json["frames"].as_array().unwrap().len(), 2);
    // Convert the face to ibug68 and back to JSON files.
    let conv = dir.path().join("face68.json");
    ok(&[
        "convert",
        "--face",
        s(&target),
        "--to",
        "ibug68",
        "-o",
        s(&conv),
    ]);
    let f: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&conv).unwrap()).unwrap();
    assert_eq!(f["points"].as_array().unwrap().len(), 68);
    // A bad pair list names the file and line.
    std::fs::write(&list, "p1 smile only-three-columns\n").unwrap();
    fails(
        &[
            "db",
            "build",
            "--pairs",
            s(&list),
            "--scheme",
            "imm58",
            "-o",
            s(&db),
        ],
        &["pairs.txt:1", "4 columns"],
    );
}

#[test]
fn intensity_scales_the_transferred_motion() {
    let dir = tempfile::tempdir().expect("tempdir");
    let frames = |k: &str| {
        let out = dir.path().join(format!("t{k}.json"));
        ok(&[
            "transfer",
            "--source",
            "builtin:surprise",
            "--intensity",
            k,
            "-o",
            s(&out),
        ]);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        v["frames"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| {
                f.as_array()
                    .unwrap()
                    .iter()
                    .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    let (zero, one, two) = (frames("0"), frames("1"), frames("2"));
    let mid = one.len() / 2;
    for i in 0..68 {
        // k = 0 holds the neutral; k = 2 doubles the motion of k = 1.
        assert!(
            (zero[mid][i].0 - one[0][i].0).abs() < 1e-6
                && (zero[mid][i].1 - one[0][i].1).abs() < 1e-6
        );
        let d1 = (one[mid][i].0 - one[0][i].0, one[mid][i].1 - one[0][i].1);
        let d2 = (two[mid][i].0 - one[0][i].0, two[mid][i].1 - one[0][i].1);
        assert!((d2.0 - 2.0 * d1.0).abs() < 1e-6 && (d2.1 - 2.0 * d1.1).abs() < 1e-6);
    }
    fails(
        &[
            "transfer",
            "--source",
            "builtin:happy",
            "--intensity",
            "9",
            "-o",
            s(&dir.path().join("x.json")),
        ],
        &["intensity"],
    );
}

#[test]
fn style_presets_render_and_lint_with_lines() {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("styles");
    for preset in ["soft-pencil", "comic", "sumi"] {
        let out = dir.path().join(format!("{preset}.png"));
        ok(&[
            "render",
            "--style",
            s(&root.join(format!("{preset}.ron"))),
            "--size",
            "128",
            "-o",
            s(&out),
        ]);
        assert!(out.exists());
    }
    // A preset whose options the plugin rejects: lint names the file and the `options:` line.
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, "StylePreset(\n    name: \"bad\",\n    plugin: \"sketch\",\n    options: (no_such_knob: 1),\n)\n").unwrap();
    fails(
        &["lint", s(&bad)],
        &[
            "bad.ron:4",
            "unknown option `no_such_knob`",
            "outline_passes",
        ],
    );
    std::fs::write(
        &bad,
        "StylePreset(\n    name: \"bad\",\n    plugin: \"watercolour\",\n)\n",
    )
    .unwrap();
    fails(
        &["lint", s(&bad)],
        &["bad.ron:3", "unknown plugin", "sketch, cartoon, ink"],
    );
    fails(
        &[
            "render",
            "--style",
            s(&bad),
            "-o",
            s(&dir.path().join("x.png")),
        ],
        &["bad.ron:3", "watercolour"],
    );
    assert!(!dir.path().join("x.png").exists());
}

/// Regression (issue 12): non-ASCII characters in comments (an artist writing β) panicked
/// the preset reader in `render` and `lint`; a misspelt key was silently ignored.
#[test]
fn presets_with_non_ascii_comments_and_misspelt_keys() {
    let dir = tempfile::tempdir().expect("tempdir");
    let comic = Path::new(env!("CARGO_MANIFEST_DIR")).join("styles/comic.ron");
    let text = std::fs::read_to_string(comic)
        .unwrap()
        .replace("name: \"comic\"", "name: \"mine\"");
    let preset = dir.path().join("mine.ron");
    std::fs::write(
        &preset,
        text.replace("    plugin:", "    /* größeres β für die Brauen */ plugin:"),
    )
    .unwrap();
    let out = dir.path().join("ok.png");
    ok(&[
        "render",
        "--style",
        s(&preset),
        "--size",
        "96",
        "-o",
        s(&out),
    ]);
    assert!(out.exists());
    ok(&["lint", s(&preset)]);
    std::fs::write(
        &preset,
        text.replace("    options:", "    /* β */ optoins:"),
    )
    .unwrap();
    let bad_out = dir.path().join("bad.png");
    for args in [
        vec!["lint", s(&preset)],
        vec!["render", "--style", s(&preset), "-o", s(&bad_out)],
    ] {
        fails(
            &args,
            &[
                "mine.ron:7",
                "unknown key `optoins`",
                "did you mean `options`?",
            ],
        );
    }
    assert!(!bad_out.exists());
}

#[test]
fn watch_rerenders_on_save_and_keeps_the_last_good_output() {
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().expect("tempdir");
    let preset = dir.path().join("mine.ron");
    let comic = Path::new(env!("CARGO_MANIFEST_DIR")).join("styles/comic.ron");
    let text = std::fs::read_to_string(comic)
        .unwrap()
        .replace("name: \"comic\"", "name: \"mine\"");
    std::fs::write(&preset, &text).unwrap();
    let out = dir.path().join("out.png");
    // The log lives outside the watched folder (like a terminal would).
    let log_dir = tempfile::tempdir().expect("tempdir");
    let log_path = log_dir.path().join("log");
    let log = std::fs::File::create(&log_path).unwrap();
    /// Kills the watcher even when an assertion fails (it would outlive the test otherwise).
    struct Kill(std::process::Child);
    impl Drop for Kill {
        fn drop(&mut self) {
            self.0.kill().ok();
            self.0.wait().ok();
        }
    }
    let _child = Kill(
        std::process::Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args([
                "render",
                "--watch",
                "--size",
                "96",
                "--style",
                s(&preset),
                "-o",
                s(&out),
            ])
            .stdin(std::process::Stdio::null())
            .stdout(std::process::Stdio::null())
            .stderr(log)
            .spawn()
            .expect("facetoon starts"),
    );
    let logged = || std::fs::read_to_string(&log_path).unwrap_or_default();
    let wait_for = |what: &str, cond: &dyn Fn() -> bool| {
        let t0 = Instant::now();
        while !cond() {
            assert!(
                t0.elapsed() < Duration::from_secs(20),
                "timed out waiting for {what}; log:\n{}",
                logged()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    };
    let read = || std::fs::read(&out).ok();
    wait_for("the watch to start", &|| {
        logged().contains("watching") || logged().contains("cannot watch files")
    });
    if logged().contains("cannot watch files") {
        eprintln!(
            "SKIPPED watch test: this machine offers no file watching ({})",
            logged().trim()
        );
        return;
    }
    let first = read().expect("first render");
    // A broken preset: reported, the output stays as it was.
    std::fs::write(&preset, text.replace("line_scale: 1.8", "line_scale: -1.0")).unwrap();
    wait_for("the error report", &|| {
        logged().contains("kept the last good output")
    });
    assert_eq!(read().unwrap(), first);
    // Regression (issue 12): a misspelt key after a non-ASCII comment crashed the watcher.
    std::fs::write(
        &preset,
        text.replace("    options:", "    /* β größer */ optoins:"),
    )
    .unwrap();
    wait_for("the unknown-key report", &|| logged().contains("optoins"));
    assert_eq!(read().unwrap(), first);
    // Fixed, with another look: re-rendered.
    std::fs::write(&preset, text.replace("#141018", "#c01010")).unwrap();
    wait_for("the re-render", &|| read().is_some_and(|b| b != first));
}

/// `facetoon sheet`: one row per style, one column per expression (neutral, happy, sad,
/// surprise, anger, disgust, fear, blink) at the template's aspect ratio, 4 px apart; every
/// expression cell differs from the neutral one; bad styles and outputs fail cleanly.
#[test]
fn sheet_lays_out_styles_by_expressions() {
    let dir = tempfile::tempdir().expect("tempdir");
    let png = dir.path().join("sheet.png");
    ok(&[
        "sheet",
        "--template",
        "ben",
        "--styles",
        "cartoon,ink",
        "--size",
        "64",
        "-o",
        s(&png),
    ]);
    let px = tiny_skia::Pixmap::decode_png(&std::fs::read(&png).expect("sheet written"))
        .expect("sheet decodes");
    // ben is 512 × 640: cells of 64 × 80.
    let (w, h, pad) = (64u32, 80u32, 4u32);
    assert_eq!(
        (px.width(), px.height()),
        (8 * w + 9 * pad, 2 * h + 3 * pad)
    );
    let cell = |c: u32, r: u32| -> Vec<u8> {
        let (x0, y0) = (pad + c * (w + pad), pad + r * (h + pad));
        (y0..y0 + h)
            .flat_map(|y| {
                let i = ((y * px.width() + x0) * 4) as usize;
                px.data()[i..i + (w * 4) as usize].to_vec()
            })
            .collect()
    };
    for r in 0..2 {
        let neutral = cell(0, r);
        for c in 1..8 {
            assert_ne!(cell(c, r), neutral, "row {r}: column {c} looks neutral");
        }
    }
    fails(
        &[
            "sheet",
            "--template",
            "ben",
            "--styles",
            "crayon",
            "-o",
            s(&png),
        ],
        &["crayon", "styles are"],
    );
    fails(
        &[
            "sheet",
            "--template",
            "ben",
            "-o",
            s(&dir.path().join("x.svg")),
        ],
        &["x.svg", ".png"],
    );
    fails(
        &["sheet", "--template", "zed", "-o", s(&png)],
        &["zed", "templates are"],
    );
}
