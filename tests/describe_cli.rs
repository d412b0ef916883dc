//! End-to-end tests of `facetoon describe` and of the template chosen from a photo's
//! appearance (`render --explain`, `--hair`, `--facial-hair`).

use crate::common;

use std::path::PathBuf;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .output()
        .expect("run facetoon")
}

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

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn describe_prints_the_appearance_as_json() {
    let Some(dir) = imm("describe_prints_the_appearance_as_json") else {
        return;
    };
    let (a, b) = (dir.join("06-1m.jpg"), dir.join("30-1f.jpg"));
    let o = run(&["describe", a.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    // person 06 has short hair and a full beard
    assert_eq!(v["hair_length"], "short");
    assert_eq!(v["facial_hair"], "beard");
    assert_eq!(v["glasses"], false);
    assert_eq!(v["skin_rgb"].as_array().map(|a| a.len()), Some(3));
    assert!(v.get("features").is_none());
    // with the face-recognition network, the hair's texture and the curly probe's probability
    // (above 0.7 curly); person 06's short hair is straight
    if v["networks"].as_array().is_some_and(|n| {
        n.iter()
            .any(|s| s.as_str().is_some_and(|s| s.contains("faceres")))
    }) {
        let p = v["curly_probability"]
            .as_f64()
            .expect("a curly probability");
        assert!((0.0..=1.0).contains(&p), "{p}");
        assert_eq!(
            v["hair_texture"],
            if p > 0.7 { "curly" } else { "straight" }
        );
        assert_eq!(v["hair_texture"], "straight");
        // the skin tone (1 very fair ... 6 dark brown): person 06 is fair
        let t = v["skin_tone"].as_f64().expect("a skin tone");
        assert!((1.0..=3.0).contains(&t), "{t}");
        // a short-haired man's hairline, with the face parser too: person 06's is full
        if let Some(p) = v["receding_probability"].as_f64() {
            assert!((0.0..=1.0).contains(&p), "{p}");
            assert_eq!(v["hairline"], if p > 0.7 { "receding" } else { "full" });
            assert_eq!(v["hairline"], "full");
        }
    } else {
        eprintln!("describe_prints_the_appearance_as_json: no face-recognition network, texture not checked");
        assert!(v["hair_texture"].is_null());
        assert!(v["skin_tone"].is_null());
    }
    // two photos: an array, in order; person 30 has long hair
    let o = run(&[
        "describe",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--features",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let arr = v.as_array().expect("an array for two photos");
    assert_eq!(arr.len(), 2);
    assert_eq!(arr[1]["hair_length"], "long");
    // no hairline reading for a woman's long hair
    assert!(arr[1]["hairline"].is_null());
    assert!(arr[1]["features"]["lower_sides_hair"].as_f64().unwrap() > 0.6);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn the_template_follows_the_appearance_and_the_overrides() {
    let Some(dir) = imm("the_template_follows_the_appearance") else {
        return;
    };
    let out = tempfile::tempdir().unwrap();
    let png = out.path().join("c.png");
    let chosen = |extra: &[&str]| {
        let face = dir.join("06-1m.jpg");
        let mut args = vec![
            "render",
            "--face",
            face.to_str().unwrap(),
            "--explain",
            "--size",
            "64",
            "-o",
            png.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = run(&args);
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{e}");
        let line = e
            .lines()
            .find(|l| l.starts_with("chosen: "))
            .unwrap_or_else(|| panic!("no `chosen:` line in {e}"))
            .to_string();
        (line, e)
    };
    // a bearded short-haired man: a male head by geometry, the short hair part, a beard, and
    // --explain says why
    let (line, e) = chosen(&[]);
    assert!(
        !line.starts_with("chosen: ava ") && !line.starts_with("chosen: cleo "),
        "{line}"
    );
    assert!(e.contains("read from the photo: hair short"), "{e}");
    assert!(
        e.contains("hair: part short for short hair (read from the photo"),
        "{e}"
    );
    assert!(
        e.lines()
            .any(|l| l.contains("facial hair:") && l.contains("beard (read from the photo)")),
        "{e}"
    );
    assert!(e.contains("composed: "), "{e}");
    // overrides win over the photo
    let (_, e) = chosen(&["--hair", "long", "--facial-hair", "none"]);
    assert!(
        e.contains("hair: part long_straight for long hair (--hair"),
        "{e}"
    );
    assert!(e.contains("(--facial-hair)"), "{e}");
    let (_, e) = chosen(&["--hair", "spiky", "--glasses"]);
    assert!(e.contains("hair: part spiky (--hair)"), "{e}");
    assert!(
        e.contains("glasses: part ") && e.contains("(--glasses"),
        "{e}"
    );
    // bad names are clear errors
    let face = dir.join("06-1m.jpg");
    for (flag, name, want) in [
        (
            "--facial-hair",
            "sideburns",
            "unknown facial hair `sideburns`",
        ),
        ("--hair", "mohawk", "no hair part named `mohawk`"),
    ] {
        let o = run(&[
            "render",
            "--face",
            face.to_str().unwrap(),
            flag,
            name,
            "-o",
            png.to_str().unwrap(),
        ]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && e.contains(want), "{e}");
        assert!(!e.contains("panicked"));
    }
}

/// A photo of three people (dlib's example 2008_001322: two men and, between them, a woman).
fn three_people(test: &str) -> Option<PathBuf> {
    let dir = common::shared_or_skip("dlib_examples_faces", test)?;
    imm(test)?;
    Some(dir.join("2008_001322.jpg"))
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn a_face_of_several_is_chosen_by_number_or_by_a_pixel() {
    let Some(photo) = three_people("a_face_of_several_is_chosen_by_number_or_by_a_pixel") else {
        return;
    };
    let photo = photo.to_str().unwrap();
    let out = tempfile::tempdir().unwrap();
    // every face, numbered largest first, as `detect --all` writes them
    let all = out.path().join("all/");
    let o = run(&["detect", photo, "--all", "-o", all.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
    };
    let numbered: Vec<serde_json::Value> = (1..=3)
        .map(|k| read(&all.join(format!("2008_001322_{k}.json"))))
        .collect();
    assert!(!all.join("2008_001322_4.json").exists());
    assert_ne!(numbered[0], numbered[1]);
    assert_ne!(numbered[1], numbered[2]);
    // detect --face-number N writes face N of --all
    for k in 1..=3 {
        let one = out.path().join(format!("n{k}.json"));
        let n = k.to_string();
        let o = run(&[
            "detect",
            photo,
            "--face-number",
            &n,
            "-o",
            one.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(read(&one), numbered[k - 1], "face {k}");
    }
    // describe: the woman (face 3, between the men) has longer hair and no moustache
    let describe = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["describe", photo];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let largest = describe(&[]);
    assert_eq!(describe(&["--face-number", "1"]), largest);
    assert_eq!(largest["facial_hair"], "moustache");
    let woman = describe(&["--face-number", "3"]);
    assert_eq!(woman["facial_hair"], "none");
    assert_eq!(woman["hair_length"], "medium");
    // a pixel inside her box (from her landmarks: the nose tip, point 30) names her too
    let nose = find_point(&numbered[2], 30);
    let at = format!("{:.0},{:.0}", nose[0], nose[1]);
    assert_eq!(describe(&["--face-at", &at]), woman);
    // a number past the last face, and a pixel in no box: clear errors, nothing printed
    let o = run(&["describe", photo, "--face-number", "4"]);
    assert!(!o.status.success() && o.stdout.is_empty());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("there is no face 4: the photo has 3 faces"),
        "{e}"
    );
    assert!(e.contains("--all --show"), "{e}");
    let o = run(&["describe", photo, "--face-at", "5,5"]);
    assert!(!o.status.success() && o.stdout.is_empty());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("no face's box holds the pixel (5, 5)"), "{e}");
    let o = run(&["describe", photo, "--face-at", "five"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("is not a pixel"));
}

/// Point `i` of a landmark file as `detect` writes it.
fn find_point(v: &serde_json::Value, i: usize) -> [f64; 2] {
    let p = &v["points"][i];
    [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()]
}

/// A short-haired man whose hairline recedes (dlib's example 2009_004587, the tall man; his
/// set trained the probe, so this checks the wiring, not the accuracy) is drawn with the
/// receding hair part, and `--hair short` draws the plain short part.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn a_receding_hairline_draws_the_receding_part() {
    let test = "a_receding_hairline_draws_the_receding_part";
    let Some(dir) = common::shared_or_skip("dlib_examples_faces", test) else {
        return;
    };
    if imm(test).is_none() {
        return;
    }
    let photo = dir.join("2009_004587.jpg");
    let out = tempfile::tempdir().unwrap();
    let png = out.path().join("c.png");
    let explain = |extra: &[&str]| -> String {
        let mut args = vec![
            "render",
            "--face",
            photo.to_str().unwrap(),
            "--face-at",
            "186,88",
            "--style",
            "plugins/cartoon",
            "--explain",
            "--output",
            png.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = run(&args);
        let e = String::from_utf8_lossy(&o.stderr).to_string();
        assert!(o.status.success(), "{e}");
        e
    };
    let e = explain(&[]);
    if !(e.contains("faceres") && e.contains("face parsing")) {
        assert!(
            std::env::var_os("CI").is_none(),
            "{test}: the networks are installed under CI: {e}"
        );
        eprintln!("SKIPPED {test}: no face-recognition network or face parser");
        return;
    }
    assert!(e.contains("hairline: receding (the receding probe"), "{e}");
    assert!(
        e.contains("hair: part receding for receding short hair"),
        "{e}"
    );
    let e = explain(&["--hair", "short"]);
    assert!(e.contains("hair: part short for short hair (--hair"), "{e}");
    assert!(!e.contains("hairline: receding"), "{e}");
}

/// The drawn skin against an independent computation: its L* is 85 % the lightness an
/// artist paints the tone `describe` reads (the table L* 85, 78, 70, 60, 48, 35, linear
/// between) and 15 % the white-balanced photo's, and it keeps the photo's hue within the
/// skin hues.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn the_drawn_skin_follows_the_skin_tone_read() {
    let test = "the_drawn_skin_follows_the_skin_tone_read";
    let Some(dir) = imm(test) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    for photo in ["06-1m.jpg", "30-1f.jpg"] {
        let p = dir.join(photo);
        let out = tmp.path().join("x.png");
        let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args([
                "render",
                "--face",
                p.to_str().unwrap(),
                "--style",
                "cartoon",
            ])
            .args(["--size", "64", "--explain", "-o", out.to_str().unwrap()])
            .env("FACETOON_DEBUG_PALETTE", "1")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert!(o.status.success(), "{err}");
        let Some(line) = err.lines().find(|l| l.contains("(drawn skin, tone Some(")) else {
            assert!(
                std::env::var_os("CI").is_none(),
                "{test}: the networks are installed under CI: {err}"
            );
            eprintln!("SKIPPED {test}: no face-recognition network");
            return;
        };
        let nums = |s: &str| -> Vec<f64> {
            s.split(|c: char| !(c.is_ascii_digit() || c == '.'))
                .filter_map(|t| t.parse().ok())
                .collect()
        };
        // "photo palette (drawn skin, tone Some(2.1)): [r, g, b]"
        let v = nums(line);
        let (tone, drawn) = (v[0], [v[1] as u8, v[2] as u8, v[3] as u8]);
        let balanced = err
            .lines()
            .find(|l| l.contains("(white-balanced)"))
            .and_then(|l| l.split("skin: Some([").nth(1))
            .map(nums)
            .expect("the white-balanced skin");
        let balanced = [balanced[0] as u8, balanced[1] as u8, balanced[2] as u8];
        assert!(err.contains(&format!("tone {tone:.1} of 6")), "{err}");
        let table = [85.0, 78.0, 70.0, 60.0, 48.0, 35.0];
        let (k, f) = ((tone - 1.0).floor() as usize, (tone - 1.0).fract());
        let painted = if k >= 5 {
            35.0
        } else {
            table[k] * (1.0 - f) + table[k + 1] * f
        };
        let (a, b) = (
            facetoon_photo::palette::srgb_to_lab(balanced),
            facetoon_photo::palette::srgb_to_lab(drawn),
        );
        let want = 0.85 * painted + 0.15 * a[0];
        assert!(
            (b[0] - want).abs() < 1.0,
            "{photo}: tone {tone}, {a:?} -> {b:?}, want L* {want}"
        );
        // the photo's hue, within the skin hues 36-65 degrees
        let hue = a[2].atan2(a[1]).to_degrees().clamp(36.0, 65.0);
        assert!(
            (b[2].atan2(b[1]).to_degrees() - hue).abs() < 4.0,
            "{photo}: hue {a:?} -> {b:?}"
        );
    }
}
