//! A face in a sparse 22-point scheme whose brows and nose carry no shared names (issue 10):
//! it is drawn, animated and converted to ibug68 through the shape model.

use std::path::Path;
use std::process::Command;

use facetoon_core::population::sample_face;

const PICK: [usize; 22] = [
    0, 8, 16, 17, 21, 22, 26, 27, 30, 33, 36, 38, 39, 40, 42, 44, 45, 46, 48, 51, 54, 57,
];

const SCHEME: &str = include_str!("fixtures/sparse22u.ron");

fn run(args: &[&str]) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .output()
        .expect("facetoon runs");
    assert!(
        o.status.success(),
        "facetoon {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

#[test]
fn a_sparse_face_is_drawn_animated_and_converted() {
    let dir = tempfile::tempdir().unwrap();
    let scheme = dir.path().join("sparse22u.ron");
    std::fs::write(&scheme, SCHEME).unwrap();
    let face = sample_face();
    let pts: Vec<[f64; 2]> = PICK
        .iter()
        .map(|&i| [face.points[i].x, face.points[i].y])
        .collect();
    let json = dir.path().join("face.json");
    std::fs::write(
        &json,
        serde_json::json!({"scheme": "sparse22", "points": pts}).to_string(),
    )
    .unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (scheme_s, json_s) = (s(&scheme), s(&json));
    let png = dir.path().join("sparse.png");
    run(&[
        "render",
        "--face",
        &json_s,
        "--scheme",
        &scheme_s,
        "--size",
        "128",
        "-o",
        &s(&png),
    ]);
    assert!(png.exists());
    let gif = dir.path().join("sparse.gif");
    run(&[
        "animate",
        "--face",
        &json_s,
        "--scheme",
        &scheme_s,
        "--source",
        "builtin:surprise",
        "--size",
        "96",
        "-o",
        &s(&gif),
    ]);
    assert!(gif.exists());
    let out = dir.path().join("dense.json");
    run(&[
        "convert",
        "--face",
        &json_s,
        "--scheme",
        &scheme_s,
        "--to",
        "ibug68",
        "-o",
        &s(&out),
    ]);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 68);
    // The named points come back where they were given (outer eye corners 36 and 45).
    for (k, i) in [(10usize, 36usize), (16, 45)] {
        let p = &points[i];
        assert!((p[0].as_f64().unwrap() - pts[k][0]).abs() < 1e-6);
        assert!((p[1].as_f64().unwrap() - pts[k][1]).abs() < 1e-6);
    }
}

/// `facetoon lint` recognises a scheme file (it used to read it as a style preset): clean for
/// the shipped schemes and the sparse one; misspelt keys, shared points and weak stable sets
/// are reported.
#[test]
fn lint_checks_schemes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lint = |files: &[&Path]| {
        let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .arg("lint")
            .args(files)
            .output()
            .expect("facetoon runs");
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (code, err) = lint(&[
        &root.join("core/schemes/ibug68.ron"),
        &root.join("core/schemes/imm58.ron"),
        &root.join("tests/fixtures/sparse22u.ron"),
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("3 schemes and 0 plugin manifests: 0 errors, 0 warnings"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: String| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let typo = write("typo.ron", SCHEME.replace("stable:", "stabel:"));
    let (code, err) = lint(&[&typo]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("typo.ron:15:")
            && err.contains("error[S001]")
            && err.contains("unknown key `stabel`")
            && err.contains("did you mean `stable`?"),
        "{err}"
    );
    let shared = write(
        "shared.ron",
        SCHEME.replace("points: [3, 4]", "points: [3, 4, 5]"),
    );
    let (code, err) = lint(&[&shared]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("shared.ron:8:")
            && err.contains("error[S003]")
            && err.contains("point 5 belongs to both `brow_r` and `brow_l`"),
        "{err}"
    );
    let name = write("name.ron", SCHEME.replace("\"chin\": 1", "\"chinn\": 1"));
    let (code, err) = lint(&[&name]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("name.ron:16:")
            && err.contains("error[S006]")
            && err.contains("point name `chinn` is not in the shared vocabulary")
            && err.contains("did you mean `chin`?"),
        "{err}"
    );
    let weak = write(
        "weak.ron",
        SCHEME
            .replace("(0, 2), (3, 6)", "(0, 3), (3, 6)")
            .replace("stable: [0, 2, 7, 10, 12, 14, 16]", "stable: [0, 2]"),
    );
    let (code, err) = lint(&[&weak]);
    assert_eq!(code, Some(0), "warnings only: {err}");
    assert!(
        err.contains("mirror pair (0, 3) joins `contour` and `brow_r`"),
        "{err}"
    );
    assert!(err.contains("2 stable points in 1 component(s)"), "{err}");
}
