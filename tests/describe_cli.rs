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
