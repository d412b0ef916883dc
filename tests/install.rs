//! The installed tool: the binary copied away from its checkout works from an empty folder
//! (the shipped templates, presets and plugin manifests are compiled in), finds the user's own
//! along the search path, and says where each item came from. Also: the `shared_data` flag
//! agrees with the data (and under CI the data must be there), completions and the man page.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A temporary "machine": the binary copied into `bin/`, an empty `home/`, an empty `work/`.
struct Installed {
    _tmp: tempfile::TempDir,
    bin: PathBuf,
    home: PathBuf,
    work: PathBuf,
}

fn install() -> Installed {
    let tmp = tempfile::tempdir().unwrap();
    let (bin_dir, home, work) = (
        tmp.path().join("bin"),
        tmp.path().join("home"),
        tmp.path().join("work"),
    );
    for d in [&bin_dir, &home, &work] {
        std::fs::create_dir_all(d).unwrap();
    }
    let bin = bin_dir.join("facetoon");
    // Linked to one copy made once per test process: a copy being written while another
    // test thread forks cannot be executed (ETXTBSY), so no test copies while others run.
    std::fs::hard_link(copied_binary(), &bin)
        .or_else(|_| std::fs::copy(copied_binary(), &bin).map(|_| ()))
        .unwrap();
    Installed {
        _tmp: tmp,
        bin,
        home,
        work,
    }
}

/// The binary copied away from the build folder, once.
fn copied_binary() -> &'static Path {
    static COPY: std::sync::OnceLock<(tempfile::TempDir, PathBuf)> = std::sync::OnceLock::new();
    let (_, p) = COPY.get_or_init(|| {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("facetoon");
        std::fs::copy(env!("CARGO_BIN_EXE_facetoon"), &p).unwrap();
        (d, p)
    });
    p
}

impl Installed {
    fn run(&self, args: &[&str], env: &[(&str, &Path)]) -> Output {
        let mut c = Command::new(&self.bin);
        c.args(args).current_dir(&self.work).env("HOME", &self.home);
        for v in [
            "XDG_DATA_HOME",
            "XDG_CACHE_HOME",
            "FACETOON_PATH",
            "FACETOON_TEMPLATES",
            "FACETOON_STYLES",
            "FACETOON_PLUGINS",
        ] {
            c.env_remove(v);
        }
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    }

    fn ok(&self, args: &[&str], env: &[(&str, &Path)]) -> String {
        let o = self.run(args, env);
        assert!(
            o.status.success(),
            "facetoon {args:?} failed:\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stdout).into_owned()
    }
}

fn png_size(path: &Path) -> (u32, u32) {
    let px = tiny_skia::Pixmap::load_png(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    (px.width(), px.height())
}

#[test]
fn the_copied_binary_renders_a_preset_from_an_empty_folder() {
    let i = install();
    i.ok(
        &["render", "--style", "comic", "--size", "96", "-o", "x.png"],
        &[],
    );
    assert_eq!(png_size(&i.work.join("x.png")).0, 96);
    // The bundle was written once under the cache folder, complete, with the shipped files.
    let cache = i.home.join(".cache/facetoon");
    let bundles: Vec<PathBuf> = std::fs::read_dir(&cache)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(bundles.len(), 1, "{bundles:?}");
    let b = &bundles[0];
    assert!(b.join(".complete").is_file());
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    for rel in [
        "styles/comic.ron",
        "templates/cleo/template.svg",
        "plugins/ink/plugin.ron",
    ] {
        assert_eq!(
            std::fs::read(b.join(rel)).unwrap(),
            std::fs::read(repo.join(rel)).unwrap(),
            "{rel}"
        );
    }
    // Nothing but the output in the working folder.
    let here: Vec<_> = std::fs::read_dir(&i.work).unwrap().collect();
    assert_eq!(here.len(), 1);
}

#[test]
fn builtin_plugin_folders_and_names_work_without_their_folder() {
    let i = install();
    for style in ["plugins/sketch", "ink", "sumi", "soft-pencil.ron"] {
        i.ok(
            &["render", "--style", style, "--size", "64", "-o", "y.svg"],
            &[],
        );
        let svg = std::fs::read_to_string(i.work.join("y.svg")).unwrap();
        assert!(
            svg.starts_with("<svg") || svg.starts_with("<?xml"),
            "{style}"
        );
    }
    let o = i.run(&["render", "--style", "nosuch", "-o", "z.png"], &[]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("nosuch") && e.contains("preset"), "{e}");
    assert!(!i.work.join("z.png").exists());
}

/// A user template (a copy of `dev` renamed) in the data folder, a user preset on
/// FACETOON_PATH: found by name, and `list` says where each came from.
#[test]
fn the_search_path_finds_user_templates_and_presets_and_list_names_their_origin() {
    let i = install();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mine = i.home.join(".local/share/facetoon/templates/mine");
    std::fs::create_dir_all(&mine).unwrap();
    let ron = std::fs::read_to_string(repo.join("templates/dev/template.ron")).unwrap();
    assert!(ron.contains("name: \"dev\""));
    std::fs::write(
        mine.join("template.ron"),
        ron.replacen("name: \"dev\"", "name: \"mine\"", 1),
    )
    .unwrap();
    std::fs::copy(
        repo.join("templates/dev/template.svg"),
        mine.join("template.svg"),
    )
    .unwrap();
    let path = i.home.join("extra");
    std::fs::create_dir_all(path.join("styles")).unwrap();
    let preset = std::fs::read_to_string(repo.join("styles/sumi.ron"))
        .unwrap()
        .replacen("name: \"sumi\"", "name: \"wet-ink\"", 1);
    std::fs::write(path.join("styles/wet-ink.ron"), preset).unwrap();
    let env = [("FACETOON_PATH", path.as_path())];

    let out = i.ok(
        &[
            "render",
            "--template",
            "mine",
            "--style",
            "wet-ink",
            "--size",
            "64",
            "-o",
            "m.svg",
        ],
        &env,
    );
    let _ = out;
    assert!(i.work.join("m.svg").is_file());
    let o = i.run(
        &[
            "render",
            "--template",
            "mine",
            "--size",
            "64",
            "-o",
            "m.svg",
        ],
        &[],
    );
    assert!(
        o.status.success(),
        "the data folder is searched without FACETOON_PATH"
    );

    let list = i.ok(&["list"], &env);
    let line = |name: &str| {
        list.lines()
            .find(|l| l.trim_start().starts_with(name))
            .unwrap_or_else(|| panic!("no {name} in\n{list}"))
            .to_string()
    };
    assert!(line("mine ").contains("[data folder: "), "{list}");
    assert!(line("wet-ink ").contains("[$FACETOON_PATH: "), "{list}");
    assert!(line("ava ").contains("[bundled: "), "{list}");
    assert!(line("comic ").contains("[bundled: "), "{list}");
    assert!(line("sketch ").contains("sketch"), "{list}");
}

/// `list --options` prints every parameter the plugin declares, with its type, default and range.
#[test]
fn list_options_prints_the_declared_parameters() {
    let i = install();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let manifest = std::fs::read_to_string(repo.join("plugins/sketch/plugin.ron")).unwrap();
    let names: Vec<&str> = manifest
        .lines()
        .filter_map(|l| l.trim().strip_prefix("(name: \""))
        .filter_map(|l| l.split('"').next())
        .collect();
    assert!(names.len() > 10);
    for style in ["sketch", "plugins/sketch", "soft-pencil"] {
        let out = i.ok(&["list", "--options", style], &[]);
        for n in &names {
            assert!(
                out.lines()
                    .any(|l| l.trim_start().starts_with(&format!("{n} "))),
                "{style}: {n} missing:\n{out}"
            );
        }
        let passes = out
            .lines()
            .find(|l| l.trim_start().starts_with("outline_passes "))
            .unwrap();
        assert!(
            passes.contains("int") && passes.contains("= 3 in 1..=8"),
            "{passes}"
        );
    }
    let preset = i.ok(&["list", "--options", "soft-pencil"], &[]);
    assert!(preset.contains("the preset sets: ("), "{preset}");
}

#[test]
fn completions_and_the_man_page() {
    let i = install();
    let bash = i.ok(&["completions", "bash"], &[]);
    assert!(bash.contains("_facetoon") && bash.contains("batch") && bash.contains("--style"));
    let man = i.ok(&["man"], &[]);
    assert!(
        man.contains(".TH facetoon") && man.contains("render"),
        "{man}"
    );
}

/// `plugin new` outside a checkout depends on the sdk by version, and `$FACETOON_SDK` by path.
#[test]
fn plugin_new_finds_the_sdk_at_run_time() {
    let i = install();
    i.ok(&["plugin", "new", "halo"], &[]);
    let toml = std::fs::read_to_string(i.work.join("halo/Cargo.toml")).unwrap();
    // The test binary's checkout is still there, so the sdk is found by path.
    let sdk = std::fs::canonicalize(Path::new(env!("CARGO_MANIFEST_DIR")).join("sdk")).unwrap();
    assert!(
        toml.contains(&format!(
            "facetoon-sdk = {{ path = \"{}\" }}",
            sdk.display()
        )),
        "{toml}"
    );
    let other = i.home.join("sdk-copy");
    std::fs::create_dir_all(&other).unwrap();
    i.ok(
        &["plugin", "new", "halo2"],
        &[("FACETOON_SDK", other.as_path())],
    );
    let toml = std::fs::read_to_string(i.work.join("halo2/Cargo.toml")).unwrap();
    assert!(toml.contains("sdk-copy"), "{toml}");
}

/// A missing output folder is created; a missing input names the file.
#[test]
fn everyday_mistakes_get_clear_errors() {
    let i = install();
    i.ok(&["render", "--size", "64", "-o", "new/deeper/a.svg"], &[]);
    assert!(i.work.join("new/deeper/a.svg").is_file());
    let o = i.run(&["render", "--face", "nope.pts", "-o", "b.svg"], &[]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("nope.pts") && !e.contains(".tmp-facetoon"),
        "{e}"
    );
    let o = i.run(
        &["animate", "--size", "32", "--fps", "120", "-o", "a.gif"],
        &[],
    );
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    assert!(e.contains("warning") && e.contains("50 fps"), "{e}");
}

/// The data-dependent tests carry `#[cfg_attr(not(shared_data), ignore)]`: the flag must agree
/// with the data actually there, and under CI the data must be there (never a silent skip).
#[test]
fn the_shared_data_flag_agrees_with_the_data() {
    let data = match std::env::var_os("FACETOON_SHARED_DATA") {
        Some(p) if !p.is_empty() => PathBuf::from(p),
        _ => Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/data"),
    };
    let present = std::fs::read_dir(&data).is_ok_and(|mut d| d.next().is_some());
    assert_eq!(
        cfg!(shared_data),
        present,
        "{} is {} but the tests were built {} it: touch build.rs (or core/build.rs, photo/build.rs) and rebuild",
        data.display(),
        if present { "there" } else { "missing" },
        if cfg!(shared_data) { "with" } else { "without" }
    );
    if std::env::var_os("CI").is_some() {
        assert!(
            present,
            "CI: {} is missing, so the data-dependent tests were ignored",
            data.display()
        );
    }
}

/// An animation's contact sheet fills whole rows (no empty white cell) and numbers its frames.
#[test]
fn animation_contact_sheets_fill_every_cell_and_number_the_frames() {
    let i = install();
    for (source, size) in [("builtin:happy", 48u32), ("builtin:blink", 40)] {
        i.ok(
            &[
                "animate",
                "--source",
                source,
                "--size",
                &size.to_string(),
                "-o",
                "a.gif",
                "--sheet",
                "s.png",
            ],
            &[],
        );
        let px = tiny_skia::Pixmap::load_png(i.work.join("s.png")).unwrap();
        let (pad, w) = (8u32, size);
        let cols = (px.width() - pad) / (w + pad);
        assert_eq!(px.width(), cols * (w + pad) + pad);
        let h = {
            // Frames are as tall as the rows: rows · (h + pad) + pad = height.
            let gif = std::fs::read(i.work.join("a.gif")).unwrap();
            u32::from(u16::from_le_bytes([gif[8], gif[9]]))
        };
        let rows = (px.height() - pad) / (h + pad);
        assert_eq!(px.height(), rows * (h + pad) + pad, "{source}");
        let at = |x: u32, y: u32| {
            let p = px.pixel(x, y).unwrap().demultiply();
            (p.red(), p.green(), p.blue())
        };
        for r in 0..rows {
            for c in 0..cols {
                let (x0, y0) = (pad + c * (w + pad), pad + r * (h + pad));
                let mut white = true;
                let mut black_corner = false;
                for y in y0..y0 + h {
                    for x in x0..x0 + w {
                        let p = at(x, y);
                        white &= p == (255, 255, 255);
                        if x < x0 + 8 && y < y0 + 7 && p == (0, 0, 0) {
                            black_corner = true;
                        }
                    }
                }
                assert!(!white, "{source}: cell ({c}, {r}) is empty");
                assert!(
                    black_corner,
                    "{source}: cell ({c}, {r}) has no frame number"
                );
            }
        }
    }
}
