//! Style plugins loaded at run time: the shipped styles give the same pixels linked statically
//! and loaded as libraries; broken plugins (built here, inside the test) are clean errors that
//! name the plugin and leave no output; presets on plugin folders are linted against declared
//! parameters; `facetoon plugin new` → `cargo build --release` → `facetoon render --style DIR`
//! works with the facetoon built before, which is not rebuilt.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use facetoon_core::plugin::{DynamicStyle, Manifest};
use facetoon_core::population;
use facetoon_core::style::Style;

fn workspace() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `target/release` (where the facetoon binary under test lives).
fn target_release() -> PathBuf {
    Path::new(env!("CARGO_BIN_EXE_facetoon"))
        .parent()
        .expect("binary folder")
        .to_path_buf()
}

fn lib_file(stem: &str) -> String {
    format!(
        "{}{stem}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

fn built_libraries() -> &'static PathBuf {
    common::plugin_libraries()
}

/// Writes `dir/plugin.ron` for a library plugin; `library` is the RON of the `library` field.
fn manifest(dir: &Path, name: &str, abi: u32, library: &str) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("plugin.ron"),
        format!(
            "Plugin(\n    name: \"{name}\",\n    version: \"0.0.1\",\n    abi: {abi},\n    library: {library},\n)\n"
        ),
    )
    .unwrap();
}

/// `library` RON naming `path` for this OS.
fn this_os(path: &Path) -> String {
    format!(
        "({}: {:?})",
        std::env::consts::OS,
        path.display().to_string()
    )
}

/// A plugin folder in `tmp` whose library is the workspace library `stem`.
fn folder_for(tmp: &Path, name: &str, stem: &str) -> PathBuf {
    let dir = tmp.join(name);
    manifest(
        &dir,
        name,
        1,
        &this_os(&built_libraries().join(lib_file(stem))),
    );
    dir
}

fn facetoon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args)
        .output()
        .expect("run facetoon")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `render` with `style` to a PNG in `tmp`: must fail with exit code 1, a message containing
/// each of `needles`, no panic, and no output file.
fn render_fails(tmp: &Path, style: &Path, options: &str, needles: &[&str]) {
    let out = tmp.join("out.png");
    let mut args = vec![
        "render",
        "--style",
        style.to_str().unwrap(),
        "--size",
        "128",
        "-o",
        out.to_str().unwrap(),
    ];
    if !options.is_empty() {
        args.extend(["--style-options", options]);
    }
    let o = facetoon(&args);
    let err = stderr(&o);
    eprintln!("{style:?} {options:?} -> {}", err.trim());
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        !err.contains("thread '") && !err.contains("stack backtrace"),
        "a panic reached the terminal: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "message lacks `{n}`: {err}");
    }
    assert!(!out.exists(), "an output file was left behind");
}

// ---------------------------------------------------------------------------------------------
// Static and dynamic: the same pixels.
// ---------------------------------------------------------------------------------------------

#[test]
fn shipped_styles_draw_identical_pixels_linked_statically_and_loaded_dynamically() {
    let tmp = tempfile::tempdir().unwrap();
    let face = population::sample_face();
    for (name, stem) in [
        ("sketch", "facetoon_sketch_dynamic"),
        ("cartoon", "facetoon_cartoon_dynamic"),
        ("ink", "facetoon_ink_dynamic"),
    ] {
        let dir = folder_for(tmp.path(), name, stem);
        let dynamic = DynamicStyle::load(&Manifest::load(&dir).unwrap()).unwrap();
        let fixed = common::style(name);
        assert_eq!(dynamic.name(), fixed.name());
        assert_eq!(dynamic.description(), fixed.description());
        assert_eq!(dynamic.beta_overrides(), fixed.beta_overrides());
        assert_eq!(
            dynamic.acting(),
            fixed.acting(),
            "{name}: the acting curve crosses the ABI"
        );
        for template in common::templates() {
            let rig = common::rig(&template, &face, fixed.as_ref(), 200.0);
            let strokes = rig.neutral_strokes();
            let a = rig.render(fixed.as_ref(), &strokes, 0, 5, "").unwrap();
            let b = rig.render(&dynamic, &strokes, 0, 5, "").unwrap();
            assert_eq!(a, b, "{name}/{}: scenes differ", template.name);
            let (pa, pb) = (a.rasterize(1.0).unwrap(), b.rasterize(1.0).unwrap());
            assert!(
                pa.data() == pb.data(),
                "{name}/{}: pixels differ",
                template.name
            );
        }
        // Options and their errors cross the boundary too.
        let rig = common::rig(&common::templates()[0], &face, fixed.as_ref(), 120.0);
        let strokes = rig.neutral_strokes();
        let e1 = rig.render(fixed.as_ref(), &strokes, 0, 5, "(tolerance: -1.0)");
        let e2 = rig.render(&dynamic, &strokes, 0, 5, "(tolerance: -1.0)");
        let (e1, e2) = (e1.unwrap_err().to_string(), e2.unwrap_err().to_string());
        assert!(e2.starts_with(&e1), "{e1} vs {e2}");
    }
}

#[test]
fn the_cli_draws_the_same_png_from_a_builtin_and_from_its_library() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = folder_for(tmp.path(), "cartoon", "facetoon_cartoon_dynamic");
    let (a, b) = (tmp.path().join("a.png"), tmp.path().join("b.png"));
    for (style, out) in [("plugins/cartoon", &a), (dir.to_str().unwrap(), &b)] {
        let o = facetoon(&[
            "render",
            "--style",
            style,
            "--size",
            "160",
            // An expression, so the style's acting curve (which crosses the ABI) matters.
            "--expression",
            "surprise",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn halftone_is_a_dynamic_plugin_outside_the_binary() {
    built_libraries();
    let tree = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .current_dir(workspace())
        .args([
            "tree",
            "--offline",
            "-p",
            "facetoon",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .output()
        .expect("cargo tree");
    let tree = String::from_utf8_lossy(&tree.stdout);
    assert!(tree.contains("facetoon-sketch"), "{tree}");
    assert!(!tree.contains("facetoon-halftone"), "{tree}");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("h.png");
    let o = facetoon(&[
        "render",
        "--style",
        "plugins/halftone",
        "--size",
        "200",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("halftone style"), "{}", stderr(&o));
    let list = facetoon(&["list"]);
    let text = String::from_utf8_lossy(&list.stdout);
    assert!(text.contains("halftone 0.1.0 (ABI 1, library)"), "{text}");
    assert!(text.contains("dot_spacing"), "{text}");
}

#[test]
fn a_rebuilt_library_is_loaded_anew_and_the_old_one_keeps_working() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("live");
    std::fs::create_dir_all(&dir).unwrap();
    let lib = dir.join(lib_file("live"));
    // Replace the file the way cargo does (a new file renamed over the old one).
    let install = |stem: &str, name: &str| {
        let part = dir.join("part");
        std::fs::copy(built_libraries().join(lib_file(stem)), &part).unwrap();
        std::fs::rename(&part, &lib).unwrap();
        manifest(&dir, name, 1, &this_os(&lib));
    };
    install("facetoon_cartoon_dynamic", "cartoon");
    let first = DynamicStyle::load(&Manifest::load(&dir).unwrap()).unwrap();
    assert_eq!(first.name(), "cartoon");
    // Unchanged: the same loaded copy.
    let again = DynamicStyle::load(&Manifest::load(&dir).unwrap()).unwrap();
    assert_eq!(again.name(), "cartoon");
    std::thread::sleep(std::time::Duration::from_millis(20));
    install("facetoon_ink_dynamic", "ink");
    let second = DynamicStyle::load(&Manifest::load(&dir).unwrap()).unwrap();
    assert_eq!(second.name(), "ink", "the rebuilt library was not loaded");
    // The first library is still loaded and draws as before.
    let strokes = facetoon_core::brush::fixtures::face(96.0);
    let palette = facetoon_core::style::Palette::default();
    let input = facetoon_core::style::StyleInput {
        strokes: &strokes,
        width: 96.0,
        height: 96.0,
        face_scale: 30.0,
        palette: &palette,
        seed: 2,
        frame: 0,
        options: "",
    };
    assert_eq!(
        first.render(&input).unwrap(),
        common::style("cartoon").render(&input).unwrap()
    );
    assert_eq!(
        second.render(&input).unwrap(),
        common::style("ink").render(&input).unwrap()
    );
}

#[test]
fn render_watch_picks_up_a_rebuilt_plugin_library() {
    use std::time::{Duration, Instant};
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("live");
    std::fs::create_dir_all(&dir).unwrap();
    let lib = dir.join(lib_file("live"));
    let install = |stem: &str| {
        let part = tmp.path().join("part");
        std::fs::copy(built_libraries().join(lib_file(stem)), &part).unwrap();
        std::fs::rename(&part, &lib).unwrap();
    };
    // Two builds of "the same plugin": the cartoon library, then the faulty one's good case
    // (one line on white) under the same name.
    install("facetoon_cartoon_dynamic");
    manifest(&dir, "cartoon", 1, &this_os(&lib));
    let out = tmp.path().join("out.png");
    let log_dir = tempfile::tempdir().unwrap();
    let log_path = log_dir.path().join("log");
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
            .args([
                "render",
                "--watch",
                "--size",
                "96",
                "--style",
                dir.to_str().unwrap(),
            ])
            .args(["-o", out.to_str().unwrap()])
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
    wait_for("the watch to start", &|| {
        logged().contains("watching") || logged().contains("cannot watch files")
    });
    if logged().contains("cannot watch files") {
        eprintln!(
            "SKIPPED: this machine offers no file watching ({})",
            logged().trim()
        );
        return;
    }
    let first = std::fs::read(&out).expect("first render");
    std::thread::sleep(Duration::from_millis(30));
    install("facetoon_faulty_plugin");
    manifest(&dir, "faulty", 1, &this_os(&lib));
    wait_for("the re-render with the rebuilt library", &|| {
        logged().contains("faulty style")
    });
    wait_for("the new picture", &|| {
        std::fs::read(&out).is_ok_and(|b| b != first)
    });
    let px = tiny_skia::Pixmap::load_png(&out).unwrap();
    let white = px
        .pixels()
        .iter()
        .filter(|c| c.red() == 255 && c.green() == 255)
        .count();
    assert!(
        white * 10 > px.pixels().len() * 9,
        "the faulty plugin's white page was not drawn"
    );
}

// ---------------------------------------------------------------------------------------------
// Broken plugins.
// ---------------------------------------------------------------------------------------------

/// Compiles a one-file `cdylib` with rustc (no dependencies) into `dir`, returns its path.
fn rustc_cdylib(dir: &Path, stem: &str, source: &str) -> PathBuf {
    let src = dir.join(format!("{stem}.rs"));
    std::fs::write(&src, source).unwrap();
    let out = dir.join(lib_file(stem));
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let o = Command::new(rustc)
        .args(["--edition", "2021", "--crate-type", "cdylib", "-o"])
        .arg(&out)
        .arg(&src)
        .output()
        .expect("run rustc");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

#[test]
fn a_missing_library_is_an_error_naming_the_plugin() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ghost");
    manifest(
        &dir,
        "ghost",
        1,
        &this_os(Path::new("target/release/libghost.so")),
    );
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `ghost`", "does not exist", "cargo build --release"],
    );
}

#[test]
fn a_file_that_is_not_a_library_is_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("text");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(lib_file("text")), "just some text\n").unwrap();
    manifest(&dir, "text", 1, &this_os(Path::new(&lib_file("text"))));
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `text`", "not a shared library"],
    );
    // An ELF header but garbage after it: the loader's own error, still named.
    let mut fake = b"\x7fELF".to_vec();
    fake.extend([0u8; 60]);
    std::fs::write(dir.join(lib_file("text")), fake).unwrap();
    render_fails(tmp.path(), &dir, "", &["plugin `text`", "cannot load"]);
}

#[test]
fn a_library_without_the_entry_symbol_is_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("noentry");
    std::fs::create_dir_all(&dir).unwrap();
    let lib = rustc_cdylib(
        &dir,
        "noentry",
        "#[no_mangle]\npub extern \"C\" fn something_else() -> u32 { 7 }\n",
    );
    manifest(&dir, "noentry", 1, &this_os(&lib));
    render_fails(
        tmp.path(),
        &dir,
        "",
        &[
            "plugin `noentry`",
            "no entry symbol `facetoon_plugin_entry`",
            "export_style!",
        ],
    );
}

#[test]
fn an_abi_mismatch_is_refused_before_anything_is_called() {
    let tmp = tempfile::tempdir().unwrap();
    // The manifest claims another ABI.
    let dir = folder_for(tmp.path(), "cartoon", "facetoon_cartoon_dynamic");
    let text = std::fs::read_to_string(dir.join("plugin.ron")).unwrap();
    std::fs::write(dir.join("plugin.ron"), text.replace("abi: 1", "abi: 7")).unwrap();
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `cartoon`", "ABI version 7", "loads ABI version 1"],
    );
    // The library speaks another version: only its first field is read. Its table would
    // crash the host if any function in it were called.
    let dir = tmp.path().join("future");
    std::fs::create_dir_all(&dir).unwrap();
    let lib = rustc_cdylib(
        &dir,
        "future",
        "#[repr(C)] pub struct T { v: u32, f: usize }\n\
         static TABLE: T = T { v: 2, f: 1 };\n\
         #[no_mangle] pub extern \"C\" fn facetoon_plugin_entry() -> *const T { &TABLE }\n",
    );
    manifest(&dir, "future", 1, &this_os(&lib));
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `future`", "speaks ABI version 2"],
    );
    // Right version, wrong layout (no magic, wrong size).
    let dir = tmp.path().join("odd");
    std::fs::create_dir_all(&dir).unwrap();
    let lib = rustc_cdylib(
        &dir,
        "odd",
        "#[repr(C)] pub struct T { v: u32, size: u32, magic: u64 }\n\
         static TABLE: T = T { v: 1, size: 16, magic: 5 };\n\
         #[no_mangle] pub extern \"C\" fn facetoon_plugin_entry() -> *const T { &TABLE }\n",
    );
    manifest(&dir, "odd", 1, &this_os(&lib));
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `odd`", "does not match ABI version 1"],
    );
}

#[test]
fn a_plugin_for_another_os_is_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let other = if std::env::consts::OS == "windows" {
        "linux"
    } else {
        "windows"
    };
    let dir = tmp.path().join("elsewhere");
    manifest(
        &dir,
        "elsewhere",
        1,
        &format!("({other}: \"elsewhere.bin\")"),
    );
    render_fails(
        tmp.path(),
        &dir,
        "",
        &[
            "plugin `elsewhere`",
            &format!("no library for {}", std::env::consts::OS),
            other,
        ],
    );
    // A library of another OS under this OS's name.
    let foreign: &[u8] = if std::env::consts::OS == "windows" {
        b"\x7fELF\x02\x01\x01"
    } else {
        b"MZ\x90\x00\x03"
    };
    std::fs::write(dir.join(lib_file("elsewhere")), foreign).unwrap();
    manifest(
        &dir,
        "elsewhere",
        1,
        &this_os(Path::new(&lib_file("elsewhere"))),
    );
    render_fails(
        tmp.path(),
        &dir,
        "",
        &["plugin `elsewhere`", "is a library for"],
    );
}

#[test]
fn panics_and_invalid_scenes_are_errors_naming_the_plugin() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = folder_for(tmp.path(), "faulty", "facetoon_faulty_plugin");
    // The well-behaved case works, so the failures below are the faults themselves.
    let out = tmp.path().join("good.png");
    let o = facetoon(&[
        "render",
        "--style",
        dir.to_str().unwrap(),
        "--size",
        "128",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (fault, needles) in [
        (
            "panic",
            &[
                "style `faulty`",
                "panicked",
                "the faulty plugin panics on purpose",
            ][..],
        ),
        ("error", &["style `faulty`", "refuses to draw"]),
        ("nan", &["style `faulty`", "invalid scene", "non-finite"]),
        ("far", &["style `faulty`", "invalid scene", "absurdly far"]),
        ("huge", &["style `faulty`", "invalid scene", "canvas"]),
        (
            "millions",
            &["style `faulty`", "invalid scene", "1000000 items"],
        ),
    ] {
        render_fails(tmp.path(), &dir, fault, needles);
    }
    // The same through the library API: a panic is an error, and the library stays usable.
    let m = Manifest::load(&dir).unwrap();
    let style = DynamicStyle::load(&m).unwrap();
    let strokes = facetoon_core::brush::fixtures::face(64.0);
    let palette = facetoon_core::style::Palette::default();
    let mut input = facetoon_core::style::StyleInput {
        strokes: &strokes,
        width: 64.0,
        height: 64.0,
        face_scale: 20.0,
        palette: &palette,
        seed: 1,
        frame: 0,
        options: "panic",
    };
    assert!(style.render(&input).is_err());
    input.options = "";
    assert_eq!(style.render(&input).unwrap().items.len(), 1);
}

// ---------------------------------------------------------------------------------------------
// Presets on plugin folders, and lint.
// ---------------------------------------------------------------------------------------------

#[test]
fn a_preset_names_a_plugin_folder_and_lint_checks_its_declared_parameters() {
    built_libraries();
    let tmp = tempfile::tempdir().unwrap();
    let halftone = workspace().join("plugins/halftone");
    let preset = tmp.path().join("pop.ron");
    std::fs::write(
        &preset,
        format!(
            "StylePreset(\n    name: \"pop\",\n    plugin: {:?},\n    options: (\n        dot_spacing: 0.08,\n        ink: \"#000000\",\n    ),\n)\n",
            halftone.display().to_string()
        ),
    )
    .unwrap();
    let out = tmp.path().join("pop.png");
    let o = facetoon(&[
        "render",
        "--style",
        preset.to_str().unwrap(),
        "--size",
        "160",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = facetoon(&["lint", preset.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::write(
        &preset,
        format!(
            "StylePreset(\n    name: \"pop\",\n    plugin: {:?},\n    options: (\n        dot_spacin: 0.08,\n        tint: 3.0,\n        ink: 12,\n    ),\n)\n",
            halftone.display().to_string()
        ),
    )
    .unwrap();
    let o = facetoon(&["lint", preset.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    let p = preset.display().to_string();
    assert!(
        err.contains(&format!("{p}:5")) && err.contains("unknown option `dot_spacin`"),
        "{err}"
    );
    assert!(err.contains("dot_spacing"), "did you mean: {err}");
    assert!(
        err.contains(&format!("{p}:6")) && err.contains("`tint` = 3 is outside 0..=1"),
        "{err}"
    );
    assert!(
        err.contains(&format!("{p}:7")) && err.contains("`ink` must be of type color"),
        "{err}"
    );
    // `render` checks the options against the declared parameters once, before drawing.
    let o = facetoon(&[
        "render",
        "--style",
        preset.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(&format!(
            "{p}:5: plugin `halftone`: unknown option `dot_spacin`"
        )),
        "{err}"
    );
    let bad = tmp.path().join("bad.png");
    let o = facetoon(&[
        "render",
        "--style",
        "plugins/cartoon",
        "--style-options",
        "(line_scale: 50.0)",
        "-o",
        bad.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("plugin `cartoon`: `line_scale` = 50 is outside 0.05..=10"),
        "{err}"
    );
    assert!(!bad.exists());
    // A relative folder is found from the preset's own folder.
    let rel = tmp.path().join("rel.ron");
    std::fs::create_dir_all(tmp.path().join("mine")).unwrap();
    folder_for(&tmp.path().join("mine"), "ink", "facetoon_ink_dynamic");
    std::fs::write(
        &rel,
        "StylePreset(name: \"rel\", plugin: \"mine/ink\", options: (nib_angle: 10.0))\n",
    )
    .unwrap();
    let o = facetoon(&[
        "render",
        "--style",
        rel.to_str().unwrap(),
        "--size",
        "120",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn the_shipped_manifests_declare_every_option_of_their_plugin_with_accepted_defaults() {
    for name in ["sketch", "cartoon", "ink", "halftone"] {
        let dir = workspace().join("plugins").join(name);
        let m = Manifest::load(&dir).unwrap();
        let src = std::fs::read_to_string(dir.join("src/lib.rs")).unwrap();
        let body = src
            .split("pub struct Options {")
            .nth(1)
            .and_then(|s| s.split("\n}").next())
            .unwrap();
        let fields: Vec<&str> = body
            .lines()
            .filter_map(|l| l.trim().strip_prefix("pub "))
            .filter_map(|l| l.split(':').next())
            .collect();
        let declared: Vec<&str> = m.parameters.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            fields, declared,
            "{name}: Options fields vs plugin.ron parameters"
        );
        if name == "halftone" {
            continue;
        }
        // Each declared default is accepted by the plugin itself.
        let style = common::style(name);
        let strokes = facetoon_core::brush::fixtures::face(128.0);
        let palette = facetoon_core::style::Palette::default();
        for p in &m.parameters {
            let v = match (&p.kind, &p.default) {
                (facetoon_core::plugin::ParamType::Color, d)
                    if src.contains(&format!("pub {}: Option<", p.name)) =>
                {
                    format!("Some({d})")
                }
                (_, d) => d.to_string(),
            };
            let options = format!("({}: {v})", p.name);
            let input = facetoon_core::style::StyleInput {
                strokes: &strokes,
                width: 128.0,
                height: 128.0,
                face_scale: 40.0,
                palette: &palette,
                seed: 1,
                frame: 0,
                options: &options,
            };
            style
                .render(&input)
                .unwrap_or_else(|e| panic!("{name} {options}: {e}"));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// `plugin new` → cargo build → render, with the facetoon built before.
// ---------------------------------------------------------------------------------------------

#[test]
fn a_new_plugin_builds_on_its_own_and_loads_into_the_built_facetoon() {
    let exe = Path::new(env!("CARGO_BIN_EXE_facetoon"));
    let before = (
        std::fs::metadata(exe).unwrap().modified().unwrap(),
        std::fs::read(exe).unwrap(),
    );
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("halo");
    let o = facetoon(&["plugin", "new", "halo", "--path", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "Cargo.toml",
        "plugin.ron",
        "src/lib.rs",
        "tests/conformance.rs",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    // Not over an existing plugin.
    let again = facetoon(&["plugin", "new", "halo", "--path", dir.to_str().unwrap()]);
    assert_eq!(again.status.code(), Some(1));
    assert!(stderr(&again).contains("already exists"));
    // Reuse the workspace's compiled dependencies: same versions (its lock file) and the
    // workspace's target folder (the crate's `target` is a link to it; the build itself is
    // the plain `cargo build --release` a user runs). Cargo keys every artifact by package,
    // version, features and profile, so nothing of the workspace's is overwritten.
    std::fs::copy(workspace().join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    let shared = target_release().parent().unwrap().to_path_buf();
    #[cfg(unix)]
    std::os::unix::fs::symlink(&shared, dir.join("target")).unwrap();
    #[cfg(not(unix))]
    let _ = &shared;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let started = std::time::Instant::now();
    let b = Command::new(cargo)
        .current_dir(&dir)
        .args(["build", "--release"])
        .env_remove("CARGO_TARGET_DIR")
        .output()
        .expect("cargo build");
    assert!(b.status.success(), "{}", String::from_utf8_lossy(&b.stderr));
    eprintln!(
        "cargo build --release of the new plugin took {:.1?}",
        started.elapsed()
    );
    let png = tmp.path().join("halo.png");
    let o = facetoon(&[
        "render",
        "--style",
        dir.to_str().unwrap(),
        "--size",
        "256",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("halo style"), "{}", stderr(&o));
    // Visibly not sketch: a dark ground, coloured lines.
    let sketch = tmp.path().join("sketch.png");
    let o = facetoon(&[
        "render",
        "--style",
        "plugins/sketch",
        "--size",
        "256",
        "-o",
        sketch.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let read = |p: &Path| tiny_skia::Pixmap::load_png(p).expect("a PNG");
    let (halo_px, sketch_px) = (read(&png), read(&sketch));
    let mean = |p: &tiny_skia::Pixmap| {
        p.pixels().iter().map(|c| u64::from(c.green())).sum::<u64>() / p.pixels().len() as u64
    };
    assert!(
        mean(&halo_px) + 80 < mean(&sketch_px),
        "{} vs {}",
        mean(&halo_px),
        mean(&sketch_px)
    );
    let after = (
        std::fs::metadata(exe).unwrap().modified().unwrap(),
        std::fs::read(exe).unwrap(),
    );
    assert!(
        before.0 == after.0 && before.1 == after.1,
        "the facetoon binary was rebuilt"
    );
}
