//! Hostile and broken inputs (issue 12): every case is built here (large inputs generated, none
//! committed) and must end in a clean error that names the file and what is wrong — never a
//! panic, a crash, a hang, a silent wrong result or a half-written output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use facetoon_core::{io, population, Scheme, Shape};
use kurbo::Affine;

const PNG_SIG: &[u8] = b"\x89PNG\r\n\x1a\n";
/// A hang is a failure: no case here needs more than a few seconds.
const TIMEOUT: Duration = Duration::from_secs(120);

/// Runs facetoon with a deadline (a hang fails the test instead of blocking it).
fn run(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run facetoon");
    // Drain the pipes on threads so a large output cannot block the child.
    let mut out = child.stdout.take().expect("stdout");
    let mut err = child.stderr.take().expect("stderr");
    let t_out = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut out, &mut v).ok();
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut err, &mut v).ok();
        v
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if start.elapsed() > TIMEOUT {
            child.kill().ok();
            panic!("facetoon {args:?} hung (killed after {TIMEOUT:?})");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: t_out.join().expect("stdout thread"),
        stderr: t_err.join().expect("stderr thread"),
    }
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(
        o.status.success(),
        "facetoon {args:?} failed: {}",
        stderr(&o)
    );
    o
}

/// Asserts a clean failure whose message contains every needle (case-insensitive).
fn fails(args: &[&str], needles: &[&str]) -> String {
    let o = run(args);
    let err = stderr(&o);
    assert!(
        !o.status.success(),
        "facetoon {args:?} should fail; stderr: {err}"
    );
    assert!(
        o.status.code().is_some(),
        "facetoon {args:?} was killed: {err}"
    );
    assert!(
        !err.contains("panicked"),
        "facetoon {args:?} panicked: {err}"
    );
    let low = err.to_lowercase();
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

fn mkfifo(p: &Path) {
    let st = Command::new("mkfifo").arg(p).status().expect("mkfifo");
    assert!(st.success(), "mkfifo {}", p.display());
}

fn write_face(p: &Path, f: &Shape) {
    io::write_face(p, f, &Scheme::ibug68()).expect("write face");
}

fn sample() -> Shape {
    population::sample_face()
}

fn about_centre(f: &Shape, a: Affine) -> Shape {
    let c = f.centroid().to_vec2();
    f.transformed(Affine::translate(c) * a * Affine::translate(-c))
}

/// A copy of the bundled template `name` in `root/name`.
fn copy_template(name: &str, root: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("templates")
        .join(name);
    let dst = root.join(name);
    std::fs::create_dir_all(&dst).unwrap();
    for f in ["template.ron", "template.svg"] {
        std::fs::copy(src.join(f), dst.join(f)).unwrap();
    }
    dst
}

fn set_scheme(dir: &Path, scheme: &str) {
    let p = dir.join("template.ron");
    let t = std::fs::read_to_string(&p).unwrap();
    let t = t.replacen("scheme: \"ibug68\"", &format!("scheme: \"{scheme}\""), 1);
    assert!(t.contains(scheme));
    std::fs::write(p, t).unwrap();
}

// ---------------------------------------------------------------- files that are not files

#[test]
fn fifos_never_block_as_face_list_entry_or_template_scheme() {
    let d = tempfile::tempdir().unwrap();
    let fifo = d.path().join("face.pts");
    mkfifo(&fifo);
    fails(
        &[
            "render",
            "--face",
            s(&fifo),
            "-o",
            s(&d.path().join("o.png")),
        ],
        &["face.pts", "FIFO"],
    );
    let list = d.path().join("seq.txt");
    std::fs::write(&list, "face.pts\n").unwrap();
    fails(
        &[
            "transfer",
            "--source",
            s(&list),
            "-o",
            s(&d.path().join("o.json")),
        ],
        &["face.pts", "FIFO"],
    );
    // A FIFO in a sequence folder is an error too, not skipped.
    let seq = d.path().join("seq");
    std::fs::create_dir(&seq).unwrap();
    write_face(&seq.join("f1.pts"), &sample());
    mkfifo(&seq.join("f2.pts"));
    fails(
        &[
            "transfer",
            "--source",
            s(&seq),
            "-o",
            s(&d.path().join("o.json")),
        ],
        &["f2.pts", "FIFO"],
    );
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    mkfifo(&t.join("s.ron"));
    set_scheme(&t, "s.ron");
    fails(&["lint", s(&t)], &["s.ron", "FIFO"]);
}

#[test]
fn devices_folders_and_huge_files_are_refused() {
    let d = tempfile::tempdir().unwrap();
    let zero = d.path().join("zero.pts");
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    let out = d.path().join("o.png");
    fails(
        &["render", "--face", s(&zero), "-o", s(&out)],
        &["zero.pts", "device"],
    );
    let folder = d.path().join("dir.pts");
    std::fs::create_dir(&folder).unwrap();
    fails(
        &["render", "--face", s(&folder), "-o", s(&out)],
        &["dir.pts", "folder"],
    );
    // A sparse 200 MB file: refused by its size before it is read.
    let big = d.path().join("big.pts");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(200 << 20)
        .unwrap();
    fails(
        &["render", "--face", s(&big), "-o", s(&out)],
        &["big.pts", "too large", "128 MiB"],
    );
    let big_scheme = d.path().join("big.ron");
    std::fs::File::create(&big_scheme)
        .unwrap()
        .set_len(2 << 20)
        .unwrap();
    fails(
        &[
            "convert",
            "--face",
            s(&zero),
            "--scheme",
            s(&big_scheme),
            "-o",
            s(&out),
        ],
        &["big.ron", "too large"],
    );
    assert!(!out.exists());
}

#[test]
fn a_dangling_file_in_a_sequence_folder_is_an_error() {
    let d = tempfile::tempdir().unwrap();
    let seq = d.path().join("seq");
    std::fs::create_dir(&seq).unwrap();
    write_face(&seq.join("f1.pts"), &sample());
    std::os::unix::fs::symlink(seq.join("gone.pts"), seq.join("f2.pts")).unwrap();
    fails(
        &[
            "transfer",
            "--source",
            s(&seq),
            "-o",
            s(&d.path().join("o.json")),
        ],
        &["f2.pts", "link to a file that does not exist"],
    );
}

// ---------------------------------------------------------------- XML

/// "Billion laughs": a small file whose entities expand to gigabytes.
fn laughs() -> String {
    let mut dtd = String::from("<!DOCTYPE dataset [\n<!ENTITY a \"ha\">\n");
    for i in 1..10 {
        let prev = if i == 1 {
            "a".to_string()
        } else {
            format!("e{}", i - 1)
        };
        dtd.push_str(&format!(
            "<!ENTITY e{i} \"{}\">\n",
            format!("&{prev};").repeat(10)
        ));
    }
    dtd.push_str("]>\n");
    dtd
}

#[test]
fn xml_with_internal_entities_is_refused_in_faces_and_templates() {
    let d = tempfile::tempdir().unwrap();
    let xml = d.path().join("face.xml");
    std::fs::write(
        &xml,
        format!(
            "{}<dataset><images><image file='&e9;'/></images></dataset>",
            laughs()
        ),
    )
    .unwrap();
    fails(
        &[
            "render",
            "--face",
            s(&xml),
            "-o",
            s(&d.path().join("o.png")),
        ],
        &["face.xml", "DTD"],
    );
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = t.join("template.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    let at = text.find("<svg").unwrap();
    let text = format!(
        "{}{}{}",
        &text[..at],
        laughs().replace("dataset", "svg"),
        &text[at..]
    )
    .replacen("<title>", "<title>&e9;", 1);
    std::fs::write(&svg, text).unwrap();
    fails(&["lint", s(&t)], &["template.svg", "DTD"]);
}

#[test]
fn deeply_nested_svg_is_an_error_not_a_stack_overflow() {
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = t.join("template.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    let close = text.rfind("</svg>").unwrap();
    let deep = format!("{}{}", "<g>".repeat(50_000), "</g>".repeat(50_000));
    std::fs::write(&svg, format!("{}{deep}{}", &text[..close], &text[close..])).unwrap();
    fails(&["lint", s(&t)], &["template.svg", "more than 256 levels"]);
}

#[test]
fn many_elements_are_reported_in_linear_time() {
    // 30,000 unlisted paths: each gets an error with its line; the line index is built once
    // (this took minutes when every line was counted from the start of the file).
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = t.join("template.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    let close = text.rfind("</svg>").unwrap();
    let paths: String = (0..30_000)
        .map(|i| format!("<path id=\"extra{i}\" d=\"M 100 100 L 120 120\"/>\n"))
        .collect();
    std::fs::write(&svg, format!("{}{paths}{}", &text[..close], &text[close..])).unwrap();
    let err = fails(&["lint", s(&t)], &["extra29999", "not listed"]);
    // The last one is reported at its own line.
    let first_line = text[..close].matches('\n').count() + 1;
    assert!(
        err.contains(&format!("template.svg:{}:", first_line + 29_999)),
        "line of extra29999 missing"
    );
}

#[test]
fn many_listed_strokes_lint_clean() {
    // 30,000 paths, each listed in template.ron: no per-stroke rescans of the RON text
    // (duplicate ids come from the parser, not from searching the text for every id).
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = std::fs::read_to_string(t.join("template.svg")).unwrap();
    let close = svg.rfind("</svg>").unwrap();
    let paths: String = (0..30_000)
        .map(|i| format!("<path id=\"x{i}\" d=\"M 200 300 L 220 320\"/>\n"))
        .collect();
    std::fs::write(
        t.join("template.svg"),
        format!("{}{paths}{}", &svg[..close], &svg[close..]),
    )
    .unwrap();
    let ron = std::fs::read_to_string(t.join("template.ron")).unwrap();
    let at = ron.find("strokes: {").unwrap() + "strokes: {".len();
    let entries: String = (0..30_000)
        .map(|i| format!("\n    \"x{i}\": (part: other, role: detail, order: 90),"))
        .collect();
    let listed = format!("{}{entries}{}", &ron[..at], &ron[at..]);
    std::fs::write(t.join("template.ron"), &listed).unwrap();
    ok(&["lint", s(&t)]);
    // The same id twice is an error at the second entry's line.
    let twice = listed.replacen("\"x1\": (", "\"x0\": (", 1);
    std::fs::write(t.join("template.ron"), &twice).unwrap();
    let line = twice[..twice.find("\"x0\": (").unwrap()]
        .matches('\n')
        .count()
        + 2;
    fails(
        &["lint", s(&t)],
        &[&format!("template.ron:{line}:"), "`x0` is listed twice"],
    );
}

// ---------------------------------------------------------------- schemes and templates

fn scheme_text(size: &str, extra: &str) -> String {
    let ibug = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("core/schemes/ibug68.ron"),
    )
    .unwrap();
    ibug.replacen("size: 68,", &format!("size: {size},{extra}"), 1)
}

#[test]
fn hostile_schemes_are_errors_with_lines() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("o.json");
    let p = d.path().join("huge.ron");
    std::fs::write(&p, scheme_text("1000000000000", "")).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["huge.ron", "size", "10000"],
    );
    let p = d.path().join("typo.ron");
    std::fs::write(&p, scheme_text("68", "\n    stabel: [1],")).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["typo.ron", "stabel", "did you mean `stable`"],
    );
    let p = d.path().join("gap.ron");
    std::fs::write(&p, scheme_text("69", "")).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["gap.ron", "point 68 is on no curve"],
    );
    // Point 0 (jaw) also in the left eye.
    let twice = scheme_text("68", "").replacen("points: [42,", "points: [0, 42,", 1);
    assert!(twice.contains("[0, 42,"), "ibug68.ron layout changed");
    let p = d.path().join("twice.ron");
    std::fs::write(&p, twice).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["twice.ron", "point 0 belongs to both"],
    );
    let empty = scheme_text("68", "").replacen("points: [42, 43, 44, 45, 46, 47]", "points: []", 1);
    let p = d.path().join("empty.ron");
    std::fs::write(&p, empty).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["empty.ron", "0 points"],
    );
    // UTF-16 is named; a UTF-8 byte-order mark is fine.
    let p = d.path().join("utf16.ron");
    let utf16: Vec<u8> = scheme_text("68", "")
        .encode_utf16()
        .flat_map(|u| u.to_le_bytes())
        .collect();
    std::fs::write(&p, [&[0xff, 0xfe][..], &utf16].concat()).unwrap();
    fails(
        &["convert", "--to", s(&p), "-o", s(&out)],
        &["utf16.ron", "UTF-16"],
    );
    let p = d.path().join("bom.ron");
    std::fs::write(
        &p,
        [&[0xef, 0xbb, 0xbf][..], scheme_text("68", "").as_bytes()].concat(),
    )
    .unwrap();
    ok(&["convert", "--to", s(&p), "-o", s(&out)]);
    assert!(!out.exists() || std::fs::metadata(&out).unwrap().len() > 0);
}

#[test]
fn a_template_scheme_is_builtin_or_inside_the_template() {
    let d = tempfile::tempdir().unwrap();
    let secret = d.path().join("secret.ron");
    std::fs::write(&secret, "top-secret-token").unwrap();
    for spec in [
        s(&secret).to_string(),
        "../secret.ron".to_string(),
        "/etc/passwd".into(),
    ] {
        let t = copy_template("ava", &d.path().join("templates"));
        set_scheme(&t, &spec);
        let err = fails(
            &["lint", s(&t)],
            &["template.ron", "neither a builtin scheme nor a file inside"],
        );
        assert!(
            !err.contains("top-secret") && !err.contains("root:"),
            "{err}"
        );
    }
    // A scheme file inside the folder works, and its own errors name it.
    let t = copy_template("ava", &d.path().join("templates"));
    std::fs::write(t.join("mine.ron"), scheme_text("68", "")).unwrap();
    set_scheme(&t, "mine.ron");
    let o = run(&["lint", s(&t)]);
    assert!(
        !stderr(&o).contains("mine.ron` is neither"),
        "{}",
        stderr(&o)
    );
    std::fs::write(t.join("mine.ron"), scheme_text("68", "\n    stabel: [1],")).unwrap();
    fails(&["lint", s(&t)], &["mine.ron:", "stabel"]);
}

#[test]
fn a_stroke_scaled_off_the_page_is_a_lint_error() {
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = t.join("template.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    let text = text.replacen(
        "<path id=\"hair_back\"",
        "<path transform=\"scale(1e38)\" id=\"hair_back\"",
        1,
    );
    assert!(text.contains("scale(1e38)"));
    std::fs::write(&svg, text).unwrap();
    fails(
        &["lint", s(&t)],
        &["template.svg:", "hair_back", "far outside the drawing"],
    );
}

#[test]
fn mirrored_template_anchors_are_an_error() {
    // Swap the x of every anchor about the page centre: the character's eyes change sides.
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let svg = t.join("template.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    let at = text
        .find("inkscape:label=\"anchors\"")
        .expect("anchors layer");
    let (head, tail) = text.split_at(at);
    let mirrored = tail.replacen(">", " transform=\"matrix(-1 0 0 1 512 0)\">", 1);
    std::fs::write(&svg, format!("{head}{mirrored}")).unwrap();
    fails(&["lint", s(&t)], &["template.svg:", "anchors", "mirrored"]);
}

// ---------------------------------------------------------------- geometry

#[test]
fn broken_faces_are_errors_naming_the_file() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("o.png");
    let f = sample();
    let mirror = about_centre(&f, Affine::new([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]));
    let p = d.path().join("mirrored.pts");
    write_face(&p, &mirror);
    fails(
        &["render", "--face", s(&p), "-o", s(&out)],
        &["mirrored.pts", "mirrored", "--allow-mirrored"],
    );
    assert!(!out.exists());
    ok(&[
        "render",
        "--face",
        s(&p),
        "--allow-mirrored",
        "--size",
        "128",
        "-o",
        s(&out),
    ]);
    assert!(std::fs::read(&out).unwrap().starts_with(PNG_SIG));
    let p = d.path().join("upside.pts");
    write_face(&p, &about_centre(&f, Affine::rotate(std::f64::consts::PI)));
    fails(
        &["render", "--face", s(&p), "-o", s(&d.path().join("u.png"))],
        &["upside.pts", "upside down"],
    );
    let p = d.path().join("line.pts");
    let line = Shape::new(
        (0..68)
            .map(|i| kurbo::Point::new(100.0 + i as f64, 100.0 + 2.0 * i as f64))
            .collect(),
    );
    write_face(&p, &line);
    fails(
        &["render", "--face", s(&p), "-o", s(&d.path().join("l.png"))],
        &["line.pts", "one line"],
    );
    let p = d.path().join("far.pts");
    let text = io::pts::format_pts(&f);
    let text = {
        // Replace the first point's x with 1e308.
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let i = lines.iter().position(|l| l == "{").unwrap() + 1;
        let y = lines[i].split_whitespace().last().unwrap().to_string();
        lines[i] = format!("1e308 {y}");
        lines.join("\n") + "\n"
    };
    std::fs::write(&p, text).unwrap();
    let err = fails(
        &["render", "--face", s(&p), "-o", s(&d.path().join("f.png"))],
        &["far.pts:", "far outside any image"],
    );
    assert!(!err.to_lowercase().contains("tps"), "{err}");
}

#[test]
fn broken_frames_are_errors_naming_the_frame() {
    let d = tempfile::tempdir().unwrap();
    let seq = d.path().join("seq");
    std::fs::create_dir(&seq).unwrap();
    let f = sample();
    write_face(&seq.join("f1.pts"), &f);
    write_face(
        &seq.join("f2.pts"),
        &Shape::new(vec![kurbo::Point::new(200.0, 200.0); 68]),
    );
    let out = d.path().join("o.json");
    fails(
        &["transfer", "--source", s(&seq), "-o", s(&out)],
        &["frame `f2`", "pixels across"],
    );
    // A collinear source neutral.
    let neutral = d.path().join("n.pts");
    write_face(
        &neutral,
        &Shape::new(
            (0..68)
                .map(|i| kurbo::Point::new(i as f64, 0.5 * i as f64))
                .collect(),
        ),
    );
    std::fs::remove_file(seq.join("f2.pts")).unwrap();
    fails(
        &[
            "transfer",
            "--source",
            s(&seq),
            "--source-neutral",
            s(&neutral),
            "-o",
            s(&out),
        ],
        &["n.pts", "one line"],
    );
    assert!(!out.exists());
}

#[test]
fn absurd_options_are_refused_in_words() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("o.png");
    let err = fails(
        &["render", "--exaggerate", "100", "-o", s(&out)],
        &["--exaggerate", "caricature"],
    );
    assert!(!err.to_lowercase().contains("tps"), "{err}");
    fails(
        &["render", "--size", "100000", "-o", s(&out)],
        &["--size", "8192"],
    );
    assert!(!out.exists());
}

// ---------------------------------------------------------------- outputs

#[test]
fn frame_folders_are_replaced_whole_and_foreign_folders_refused() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("frames");
    let a = |src: &str| {
        ok(&[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            src,
            "-o",
            &format!("{}/", s(&dir)),
        ]);
    };
    a("builtin:happy");
    let long = std::fs::read_dir(&dir).unwrap().count();
    a("builtin:blink");
    let short = std::fs::read_dir(&dir).unwrap().count();
    assert!(short < long, "{short} vs {long}");
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let n = names.iter().filter(|n| n.ends_with(".png")).count();
    assert_eq!(short, 2 * n, "only this run's PNG+SVG pairs: {names:?}");
    // No temporaries stay beside it.
    let beside: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(beside.len(), 1, "{beside:?}");
    // A folder holding other files is refused and left alone.
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    fails(
        &[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            "builtin:blink",
            "-o",
            &format!("{}/", s(&dir)),
        ],
        &["frames", "notes.txt", "not a frame"],
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "mine"
    );
}

#[test]
fn a_failing_sheet_leaves_no_animation() {
    let d = tempfile::tempdir().unwrap();
    let gif = d.path().join("a.gif");
    std::fs::write(&gif, b"old").unwrap();
    // The sheet's folder cannot be made (a missing output folder is created, but here a
    // plain file stands where the folder would be).
    std::fs::write(d.path().join("blocker"), b"a file").unwrap();
    let sheet = d.path().join("blocker/sheet.png");
    fails(
        &[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            "builtin:blink",
            "-o",
            s(&gif),
            "--sheet",
            s(&sheet),
        ],
        &["sheet.png"],
    );
    assert_eq!(
        std::fs::read(&gif).unwrap(),
        b"old",
        "the old animation stays"
    );
    let fresh = d.path().join("b.png");
    fails(
        &[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            "builtin:blink",
            "-o",
            s(&fresh),
            "--sheet",
            s(&sheet),
        ],
        &["sheet.png"],
    );
    assert!(!fresh.exists(), "no animation without its sheet");
}

#[test]
fn symlinks_are_followed_and_special_files_refused() {
    let d = tempfile::tempdir().unwrap();
    let real = d.path().join("real.png");
    std::fs::write(&real, b"old").unwrap();
    let link = d.path().join("link.png");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    ok(&["render", "--style", "ink", "--size", "64", "-o", s(&link)]);
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink(),
        "the link stays"
    );
    assert!(
        std::fs::read(&real).unwrap().starts_with(PNG_SIG),
        "its target is replaced"
    );
    let fifo = d.path().join("pipe.png");
    mkfifo(&fifo);
    fails(
        &["render", "--style", "ink", "--size", "64", "-o", s(&fifo)],
        &["pipe.png", "special file"],
    );
    fails(
        &[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            "builtin:blink",
            "-o",
            s(&fifo),
        ],
        &["pipe.png", "special file"],
    );
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo(),
        "never replaced"
    );
}

#[test]
fn dash_writes_svg_and_json_to_stdout() {
    let o = ok(&["render", "--style", "ink", "--size", "64", "-o", "-"]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
        "{}",
        &text[..80.min(text.len())]
    );
    usvg::Tree::from_str(&text, &usvg::Options::default()).expect("stdout is SVG");
    let o = ok(&["transfer", "--source", "builtin:blink", "-o", "-"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("stdout is JSON");
    assert_eq!(v["scheme"], "ibug68");
    assert!(v["frames"].as_array().unwrap().len() > 1);
    assert!(!Path::new("-").exists());
}

// ---------------------------------------------------------------- watch

#[test]
fn watch_follows_a_templates_folder_replaced_wholesale() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let ron = std::fs::read_to_string(t.join("template.ron")).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let log_path = out_dir.path().join("log");
    let log = std::fs::File::create(&log_path).unwrap();
    struct Kill(std::process::Child);
    impl Drop for Kill {
        fn drop(&mut self) {
            self.0.kill().ok();
            self.0.wait().ok();
        }
    }
    let _child = Kill(
        Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args(["render", "--watch", "--size", "96", "--style", "cartoon"])
            .args(["--templates", s(&root), "--template", "ava", "-o", s(&out)])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .unwrap(),
    );
    let logged = || std::fs::read_to_string(&log_path).unwrap_or_default();
    let wait_for = |what: &str, cond: &dyn Fn() -> bool| {
        let t0 = Instant::now();
        while !cond() {
            assert!(
                t0.elapsed() < Duration::from_secs(30),
                "timed out waiting for {what}; log:\n{}",
                logged()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    };
    wait_for("the watch to start", &|| {
        logged().contains("watching") || logged().contains("cannot watch")
    });
    if logged().contains("cannot watch") {
        eprintln!("SKIPPED: no file watching here ({})", logged().trim());
        return;
    }
    let read = || std::fs::read(&out).ok();
    let first = read().expect("first render");
    // Replace the whole folder, as `git checkout` does: move it away, create a new one.
    std::fs::rename(&root, d.path().join("templates.old")).unwrap();
    std::thread::sleep(Duration::from_millis(400));
    let t = copy_template("ava", &root);
    let skin = ron.find("skin:").expect("palette skin");
    let hash = skin + ron[skin..].find('#').unwrap();
    let recoloured = format!("{}#30c030{}", &ron[..hash], &ron[hash + 7..]);
    std::fs::write(t.join("template.ron"), &recoloured).unwrap();
    wait_for("the re-render from the new folder", &|| {
        read().is_some_and(|b| b != first)
    });
    let second = read().unwrap();
    // And it keeps following the new folder.
    let again = format!("{}#3030c0{}", &ron[..hash], &ron[hash + 7..]);
    std::fs::write(t.join("template.ron"), again).unwrap();
    wait_for("a re-render after a later save", &|| {
        read().is_some_and(|b| b != second && b != first)
    });
}

// ---------------------------------------------------------------- one-point curves

#[test]
fn one_point_curves_in_a_template_are_errors_with_their_line() {
    for d_attr in [
        "M 200 300 L 200 300",
        "M 200 300 C 200 300 200 300 200 300 Z",
        "M 200 300",
    ] {
        let d = tempfile::tempdir().unwrap();
        let t = copy_template("ava", &d.path().join("templates"));
        let svg = t.join("template.svg");
        let text = std::fs::read_to_string(&svg).unwrap();
        let at = text.rfind("</svg>").unwrap();
        let line = 1 + text[..at].matches('\n').count();
        let text = format!(
            "{}<path id=\"speck\" d=\"{d_attr}\" style=\"fill:none;stroke:#000\"/>\n{}",
            &text[..at],
            &text[at..]
        );
        std::fs::write(&svg, text).unwrap();
        let ron = t.join("template.ron");
        let r = std::fs::read_to_string(&ron).unwrap();
        let r = r.replacen(
            "strokes: {",
            "strokes: {\n        \"speck\": (part: nose, role: outline, order: 50),",
            1,
        );
        std::fs::write(&ron, r).unwrap();
        let err = fails(
            &["lint", s(&t)],
            &[&format!("template.svg:{line}"), "speck"],
        );
        let low = err.to_lowercase();
        assert!(
            low.contains("single point") || low.contains("no drawable geometry"),
            "{d_attr}: {err}"
        );
    }
}

// ---------------------------------------------------------------- killed and failing runs

/// A list file of `n` frames in `dir` (the sample face with a slowly opening mouth), for long
/// animations.
fn long_sequence(dir: &Path, n: usize) -> PathBuf {
    let f = sample();
    let mut names = Vec::new();
    for k in 0..8 {
        let mut g = f.clone();
        // The mouth (points 48..68) opens a little, frame by frame.
        for p in &mut g.points[57..60] {
            p.y += k as f64 * 0.6;
        }
        let name = format!("m{k}.pts");
        write_face(&dir.join(&name), &g);
        names.push(name);
    }
    let list = dir.join("long.txt");
    let lines: Vec<&str> = (0..n)
        .map(|i| names[(i / 4) % names.len()].as_str())
        .collect();
    std::fs::write(&list, lines.join("\n") + "\n").unwrap();
    list
}

fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".tmp-facetoon-"))
        .collect()
}

#[test]
fn a_killed_animate_leaves_temporaries_that_the_next_run_cleans() {
    let d = tempfile::tempdir().unwrap();
    let list = long_sequence(d.path(), 20_000);
    let outs = d.path().join("outs");
    std::fs::create_dir(&outs).unwrap();
    for out in ["a.gif", "a.png", "frames/"] {
        let target = format!("{}/{out}", s(&outs));
        let mut child = Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .args(["animate", "--style", "ink", "--size", "64", "--source"])
            .args([s(&list), "-o", &target])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        // Kill it (SIGKILL: no chance to clean up) once it is writing.
        let t0 = Instant::now();
        while temporaries(&outs).is_empty() {
            assert!(
                child.try_wait().unwrap().is_none(),
                "{out}: animate ended before it was killed"
            );
            assert!(t0.elapsed() < TIMEOUT, "{out}: no temporary appeared");
            std::thread::sleep(Duration::from_millis(5));
        }
        std::thread::sleep(Duration::from_millis(100));
        child.kill().unwrap();
        child.wait().unwrap();
        let stale = temporaries(&outs);
        assert!(!stale.is_empty(), "{out}: the kill left nothing to clean");
        assert!(
            stale
                .iter()
                .all(|n| n.contains(&format!("-{}-", child.id()))),
            "{out}: temporaries name their process: {stale:?}"
        );
        // The next run (a short one) cleans the stale temporaries of the killed run.
        ok(&[
            "animate",
            "--style",
            "ink",
            "--size",
            "64",
            "--source",
            "builtin:blink",
            "-o",
            &target,
        ]);
        assert_eq!(temporaries(&outs), Vec::<String>::new(), "{out}");
        assert!(outs.join(out.trim_end_matches('/')).exists(), "{out}");
    }
}

/// Runs facetoon with the file-size limit `RLIMIT_FSIZE = limit` bytes and `SIGXFSZ` ignored,
/// so a write past the limit fails with `EFBIG` as on a full disk (without filling one).
fn run_with_file_limit(args: &[&str], limit: u64) -> Output {
    use std::os::unix::process::CommandExt;
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_facetoon"));
    cmd.args(args).stdin(Stdio::null());
    // SAFETY: only async-signal-safe calls (setrlimit, signal) between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            let lim = libc::rlimit {
                rlim_cur: limit as libc::rlim_t,
                rlim_max: limit as libc::rlim_t,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            Ok(())
        });
    }
    let o = cmd.output().expect("run facetoon");
    assert!(
        o.status.code().is_some(),
        "{args:?} was killed: {}",
        stderr(&o)
    );
    o
}

/// Every file under `dir`, with its contents.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(snapshot(&p));
        } else {
            out.push((p.clone(), std::fs::read(&p).unwrap()));
        }
    }
    out.sort();
    out
}

#[test]
fn a_full_disk_midway_leaves_the_old_output_or_nothing() {
    let d = tempfile::tempdir().unwrap();
    let list = long_sequence(d.path(), 300);
    let outs = d.path().join("outs");
    std::fs::create_dir(&outs).unwrap();
    let limit = 60_000; // bytes per file: a few frames fit, the animation does not
    for (out, old) in [
        ("a.gif", true),
        ("a.png", true),
        ("new.gif", false),
        ("new.png", false),
    ] {
        let p = outs.join(out);
        if old {
            std::fs::write(&p, b"old output").unwrap();
        }
        let o = run_with_file_limit(
            &[
                "animate",
                "--style",
                "ink",
                "--size",
                "128",
                "--source",
                s(&list),
                "-o",
                s(&p),
            ],
            limit,
        );
        let err = stderr(&o);
        assert!(!o.status.success(), "{out}: should fail: {err}");
        assert!(!err.contains("panicked"), "{out}: {err}");
        let low = err.to_lowercase();
        assert!(low.contains(out), "{out}: names the file: {err}");
        assert!(
            low.contains("disk is full") || low.contains("file-size limit"),
            "{out}: says why in words: {err}"
        );
        if old {
            assert_eq!(
                std::fs::read(&p).unwrap(),
                b"old output",
                "{out}: old output kept"
            );
        } else {
            assert!(!p.exists(), "{out}: nothing half-written");
        }
        assert_eq!(temporaries(&outs), Vec::<String>::new(), "{out}");
    }
    // A frame folder: an old folder stays as it was, whole; a new one is not created.
    let frames = outs.join("frames");
    ok(&[
        "animate",
        "--style",
        "ink",
        "--size",
        "64",
        "--source",
        "builtin:blink",
        "-o",
        &format!("{}/", s(&frames)),
    ]);
    let before = snapshot(&frames);
    assert!(!before.is_empty());
    for target in [frames.clone(), outs.join("fresh")] {
        let o = run_with_file_limit(
            &[
                "animate",
                "--style",
                "ink",
                "--size",
                "256",
                "--source",
                s(&list),
                "-o",
                &format!("{}/", s(&target)),
            ],
            4_000, // smaller than one frame
        );
        let err = stderr(&o);
        assert!(!o.status.success(), "should fail: {err}");
        assert!(
            err.to_lowercase().contains("disk is full") || err.contains("file-size limit"),
            "{err}"
        );
        assert_eq!(temporaries(&outs), Vec::<String>::new());
    }
    assert_eq!(
        snapshot(&frames),
        before,
        "the old frame folder is untouched"
    );
    assert!(!outs.join("fresh").exists(), "no half-written folder");
}

// ---------------------------------------------------------------- memory

/// Peak resident memory (bytes) of a facetoon run, from `wait4`'s resource usage of that child.
#[allow(clippy::zombie_processes)] // reaped by wait4 below, which also gives its rusage
fn peak_rss(args: &[&str]) -> u64 {
    let child = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: a zeroed rusage is a valid value; wait4 fills it for our own child.
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut ru) };
    assert_eq!(r, pid, "wait4");
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "facetoon {args:?} failed ({status})"
    );
    ru.ru_maxrss as u64 * 1024 // kilobytes on Linux
}

#[test]
fn long_animations_are_streamed_in_bounded_memory() {
    let d = tempfile::tempdir().unwrap();
    let short = long_sequence(d.path(), 60);
    let long = d.path().join("long8.txt");
    let text = std::fs::read_to_string(&short).unwrap();
    std::fs::write(&long, text.repeat(8)).unwrap(); // 480 frames
    for out in ["a.gif", "a.png", "frames/"] {
        let o = format!("{}/{out}", s(d.path()));
        let rss = |list: &Path| {
            peak_rss(&[
                "animate",
                "--style",
                "ink",
                "--size",
                "256",
                "--source",
                s(list),
                "-o",
                &o,
            ])
        };
        let (a, b) = (rss(&short), rss(&long));
        eprintln!(
            "{out}: peak RSS {} MB for 150 frames, {} MB for 1,200",
            a >> 20,
            b >> 20
        );
        assert!(b < 300 << 20, "{out}: {} MB", b >> 20);
        // Eight times the frames, (nearly) the same memory: frames are not kept.
        assert!(
            b < a + (40 << 20),
            "{out}: {} MB vs {} MB",
            b >> 20,
            a >> 20
        );
    }
}

// ---------------------------------------------------------------- fuzz entry points (short run)

#[path = "../fuzz/entries.rs"]
mod fuzz_entries;

/// A small deterministic generator for the mutations below.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// One mutation of `seed`, in the spirit of libFuzzer's: bytes flipped, inserted (often RON,
/// XML or number tokens), deleted, duplicated, or the input truncated.
fn mutate(seed: &[u8], rng: &mut XorShift) -> Vec<u8> {
    const TOKENS: &[&[u8]] = &[
        b"(",
        b")",
        b"[",
        b"]",
        b"{",
        b"}",
        b"\"",
        b":",
        b",",
        b"<",
        b">",
        b"&",
        b"/>",
        b"<g>",
        b"1e308",
        b"-1",
        b"NaN",
        b"inf",
        b"0",
        b"18446744073709551616",
        b"\n",
        b"\xef\xbb\xbf",
        b"\xff",
        b"//",
        b"/*",
        b"Some(",
        b"None",
        b"true",
        b"\xce\xb2",
        b"<!DOCTYPE x [",
    ];
    let mut v = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(v.len() + 1);
        match rng.below(6) {
            0 if !v.is_empty() => {
                let i = at.min(v.len() - 1);
                v[i] ^= 1 << rng.below(8);
            }
            1 => {
                let t = TOKENS[rng.below(TOKENS.len())];
                v.splice(at..at, t.iter().copied());
            }
            2 if !v.is_empty() => {
                let end = (at + 1 + rng.below(16)).min(v.len());
                v.drain(at.min(end)..end);
            }
            3 if !v.is_empty() => {
                let start = rng.below(v.len());
                let end = (start + 1 + rng.below(64)).min(v.len());
                let piece = v[start..end].to_vec();
                v.splice(at..at, piece);
            }
            4 => v.truncate(at),
            _ => v.insert(at, rng.next() as u8),
        }
    }
    v
}

/// Generated seeds for the landmark formats (the seeds folder holds the RON/SVG ones).
fn generated_seeds(target: &str) -> Vec<Vec<u8>> {
    let f = sample();
    let scheme = Scheme::ibug68();
    match target {
        "pts" => vec![io::pts::format_pts(&f).into_bytes()],
        "asf" => vec![io::asf::format_asf(&f, &scheme, (640, 480), "face.jpg").into_bytes()],
        "json" => vec![
            io::json::format_face_json(&f, "ibug68", Some((640, 480))).into_bytes(),
            io::json::format_sequence_json(&[f.clone(), f.clone()], "ibug68", Some(24.0))
                .into_bytes(),
        ],
        "dlib_xml" => {
            let face = io::DlibFace {
                image: PathBuf::from("img/face.jpg"),
                image_size: Some((640, 480)),
                rect: kurbo::Rect::new(100.0, 80.0, 400.0, 420.0),
                shape: f.clone(),
            };
            vec![io::dlib::format_dlib_xml(&[face.clone(), face]).into_bytes()]
        }
        _ => vec![],
    }
}

/// Every seed of `target`: `fuzz/seeds/<target>/*` and the generated ones.
fn seeds(target: &str) -> Vec<Vec<u8>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/seeds")
        .join(target);
    let mut out = generated_seeds(target);
    if let Ok(entries) = std::fs::read_dir(&dir) {
        let mut files: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).collect();
        files.sort();
        out.extend(files.iter().map(|p| std::fs::read(p).unwrap()));
    }
    out
}

#[test]
fn every_fuzz_entry_point_survives_its_seeds_and_mutations() {
    for &(target, entry) in fuzz_entries::TARGETS {
        let seeds = seeds(target);
        assert!(!seeds.is_empty(), "fuzz target `{target}` has no seeds");
        // The template targets parse an SVG each time: fewer runs keep this short.
        let runs = if target.starts_with("template") {
            60
        } else {
            1500
        };
        let mut rng = XorShift(0x9e37_79b9_7f4a_7c15 ^ target.len() as u64);
        let t0 = Instant::now();
        for s in &seeds {
            entry(s);
        }
        for _ in 0..runs {
            let s = &seeds[rng.below(seeds.len())];
            entry(&mutate(s, &mut rng));
        }
        eprintln!(
            "fuzz `{target}`: {} seeds + {runs} mutations in {:?}",
            seeds.len(),
            t0.elapsed()
        );
    }
}
