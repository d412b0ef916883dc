//! `render --watch` under real editing (issue 8 item 6, issue 12 item 10): a relative
//! `--templates` folder, editors' atomic saves (temporary file + rename), truncate-then-write,
//! a burst of 200 rapid saves with broken ones between (no crash, never a half-written output,
//! the final output is the last good state), a templates folder moved away and recreated; and a
//! measured report of the save-to-output latency (printed, not asserted: speed is measured, not
//! tested).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// Copies a bundled template into `root/name`.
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

/// The template's text with the skin colour replaced by `#rrggbb`.
fn with_skin(ron: &str, colour: &str) -> String {
    let skin = ron.find("skin:").expect("palette skin");
    let hash = skin + ron[skin..].find('#').unwrap();
    format!("{}{colour}{}", &ron[..hash], &ron[hash + 7..])
}

/// A watcher process, killed when dropped (also when an assertion fails).
struct Watcher {
    child: Child,
    log: PathBuf,
    _log_dir: tempfile::TempDir,
}

impl Drop for Watcher {
    fn drop(&mut self) {
        self.child.kill().ok();
        self.child.wait().ok();
    }
}

impl Watcher {
    /// Starts `facetoon ARGS` in `cwd`, logging to a file outside the watched folders.
    fn start(cwd: &Path, args: &[&str]) -> Option<Watcher> {
        let log_dir = tempfile::tempdir().unwrap();
        let log = log_dir.path().join("log");
        let file = std::fs::File::create(&log).unwrap();
        let child = Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .current_dir(cwd)
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(file)
            .spawn()
            .expect("facetoon starts");
        let w = Watcher {
            child,
            log,
            _log_dir: log_dir,
        };
        w.wait_for("the watch to start", &|| {
            w.logged().contains("watching") || w.logged().contains("cannot watch")
        });
        if w.logged().contains("cannot watch") {
            eprintln!("SKIPPED: no file watching here ({})", w.logged().trim());
            return None;
        }
        Some(w)
    }

    fn logged(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }

    fn wait_for(&self, what: &str, cond: &dyn Fn() -> bool) {
        let t0 = Instant::now();
        while !cond() {
            assert!(
                t0.elapsed() < Duration::from_secs(60),
                "timed out waiting for {what}; log:\n{}",
                self.logged()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    fn alive(&mut self) -> bool {
        self.child.try_wait().ok().flatten().is_none()
    }
}

/// Saves like an editor that writes a temporary file and renames it over the old one.
fn atomic_save(path: &Path, text: &str) {
    let tmp = path.with_file_name(format!(
        ".{}.swp",
        path.file_name().unwrap().to_string_lossy()
    ));
    std::fs::write(&tmp, text).unwrap();
    std::fs::rename(&tmp, path).unwrap();
}

/// Saves like an editor that truncates the file, then writes it (in two parts, with a pause).
fn truncate_then_write(path: &Path, text: &str) {
    use std::io::Write;
    let mut f = std::fs::File::create(path).unwrap();
    f.flush().unwrap();
    let half = text.len() / 2;
    let cut = (half..text.len())
        .find(|&i| text.is_char_boundary(i))
        .unwrap();
    f.write_all(&text.as_bytes()[..cut]).unwrap();
    f.flush().unwrap();
    std::thread::sleep(Duration::from_millis(5));
    f.write_all(&text.as_bytes()[cut..]).unwrap();
}

/// What `facetoon render ARGS` writes, run once (the reference for the watcher's output).
fn render_once(cwd: &Path, args: &[&str], out: &Path) -> Vec<u8> {
    let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .current_dir(cwd)
        .args(args)
        .args(["-o", s(out)])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read(out).unwrap()
}

fn decodes(png: &[u8]) -> bool {
    tiny_skia::Pixmap::decode_png(png).is_ok()
}

/// Regression (issue 8): with a relative `--templates` (as in the README), a template save did
/// not re-render at all (the watched folder was canonical, the event paths were not).
#[test]
fn relative_templates_folder_rerenders_on_template_saves() {
    let d = tempfile::tempdir().unwrap();
    let t = copy_template("ava", &d.path().join("templates"));
    let ron = std::fs::read_to_string(t.join("template.ron")).unwrap();
    let args = [
        "render",
        "--watch",
        "--verbose",
        "--size",
        "96",
        "--style",
        "cartoon",
        "--templates",
        "templates",
        "--template",
        "ava",
        "-o",
        "out.png",
    ];
    let Some(w) = Watcher::start(d.path(), &args) else {
        return;
    };
    let out = d.path().join("out.png");
    let read = || std::fs::read(&out).ok();
    let first = read().expect("first render");
    std::fs::write(t.join("template.ron"), with_skin(&ron, "#30c030")).unwrap();
    w.wait_for("the re-render after a template save", &|| {
        read().is_some_and(|b| b != first)
    });
    // --verbose reports each render's time and what was redone: a template edit refits.
    w.wait_for("the timing line", &|| {
        w.logged().contains("redid: template, fit")
    });
    assert!(w.logged().contains("rendered in"), "{}", w.logged());
}

/// Editors' atomic saves and truncate-then-write both re-render; a broken save keeps the last
/// good output; the output on disk always decodes.
#[test]
fn atomic_saves_and_truncate_then_write_rerender() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let file = t.join("template.ron");
    let ron = std::fs::read_to_string(&file).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let args = [
        "render",
        "--watch",
        "--size",
        "96",
        "--style",
        "cartoon",
        "--templates",
        s(&root),
        "--template",
        "ava",
        "-o",
        s(&out),
    ];
    let Some(mut w) = Watcher::start(d.path(), &args) else {
        return;
    };
    let read = || std::fs::read(&out).ok();
    let first = read().expect("first render");
    atomic_save(&file, &with_skin(&ron, "#30c030"));
    w.wait_for("the re-render after an atomic save", &|| {
        read().is_some_and(|b| b != first)
    });
    let second = read().unwrap();
    assert!(decodes(&second));
    // A broken atomic save: reported, the output stays.
    let errors = w.logged().matches("kept the last good output").count();
    atomic_save(&file, &ron.replace("skin:", "skni:"));
    w.wait_for("the error report", &|| {
        w.logged().matches("kept the last good output").count() > errors
    });
    assert!(w.logged().contains("skni"), "{}", w.logged());
    assert_eq!(read().unwrap(), second);
    truncate_then_write(&file, &with_skin(&ron, "#3030c0"));
    w.wait_for("the re-render after truncate-then-write", &|| {
        read().is_some_and(|b| b != second && b != first)
    });
    let third = read().unwrap();
    assert!(decodes(&third));
    // The last good state is what a single render of the same files gives.
    let reference = render_once(
        d.path(),
        &args
            .iter()
            .copied()
            .filter(|a| *a != "--watch")
            .take_while(|a| *a != "-o")
            .collect::<Vec<_>>(),
        &out_dir.path().join("ref.png"),
    );
    w.wait_for("the output to settle on the last save", &|| {
        read().is_some_and(|b| b == reference)
    });
    assert!(w.alive(), "the watcher died; log:\n{}", w.logged());
}

/// 200 rapid saves, every third one broken (unknown key or cut in half), in both save styles:
/// the watcher survives, every output read in between decodes, and the final output is the last
/// good state's picture.
#[test]
fn a_burst_of_200_saves_with_broken_ones_ends_at_the_last_good_state() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let file = t.join("template.ron");
    let ron = std::fs::read_to_string(&file).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let args = [
        "render",
        "--watch",
        "--size",
        "96",
        "--style",
        "cartoon",
        "--templates",
        s(&root),
        "--template",
        "ava",
        "-o",
        s(&out),
    ];
    let Some(mut w) = Watcher::start(d.path(), &args) else {
        return;
    };
    let read = || std::fs::read(&out).ok();
    let first = read().expect("first render");
    let stop = std::sync::atomic::AtomicBool::new(false);
    let mut reads = 0;
    std::thread::scope(|scope| {
        // A viewer reading the output all the time: it must never see a part of a file.
        let viewer = scope.spawn(|| {
            let mut n = 0;
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                if let Ok(b) = std::fs::read(&out) {
                    assert!(decodes(&b), "a half-written output ({} bytes)", b.len());
                    n += 1;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            n
        });
        for i in 0..200u32 {
            let good = with_skin(
                &ron,
                &format!("#{:02x}{:02x}80", 40 + i % 200, 200 - i % 150),
            );
            let text = match i % 3 {
                2 if i % 2 == 0 => ron.replace("skin:", "skni:"),
                2 => ron[..ron.len() / 2].to_string(),
                _ => good,
            };
            if i % 2 == 0 {
                atomic_save(&file, &text);
            } else {
                truncate_then_write(&file, &text);
            }
            std::thread::sleep(Duration::from_millis(3));
        }
        // The last save: good, and different from everything before.
        atomic_save(&file, &with_skin(&ron, "#10e0e0"));
        let reference = render_once(
            d.path(),
            &args
                .iter()
                .copied()
                .filter(|a| *a != "--watch")
                .take_while(|a| *a != "-o")
                .collect::<Vec<_>>(),
            &out_dir.path().join("ref.png"),
        );
        assert_ne!(reference, first);
        w.wait_for("the output of the last good save", &|| {
            read().is_some_and(|b| b == reference)
        });
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        reads = viewer.join().expect("viewer thread");
    });
    assert!(reads > 0);
    assert!(w.alive(), "the watcher died; log:\n{}", w.logged());
    assert!(!w.logged().contains("panicked"), "{}", w.logged());
    // Broken saves were reported along the way.
    assert!(w.logged().contains("kept the last good output"));
}

/// Issue 12 item 10: the templates folder moved away and recreated (as `git checkout` does)
/// keeps being followed, here with a relative `--templates`.
#[test]
fn a_relative_templates_folder_replaced_wholesale_is_followed() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let ron = std::fs::read_to_string(t.join("template.ron")).unwrap();
    let args = [
        "render",
        "--watch",
        "--size",
        "96",
        "--style",
        "cartoon",
        "--templates",
        "./templates",
        "--template",
        "ava",
        "-o",
        "out.png",
    ];
    let Some(mut w) = Watcher::start(d.path(), &args) else {
        return;
    };
    let out = d.path().join("out.png");
    let read = || std::fs::read(&out).ok();
    let first = read().expect("first render");
    std::fs::rename(&root, d.path().join("templates.old")).unwrap();
    std::thread::sleep(Duration::from_millis(300));
    let t = copy_template("ava", &root);
    std::fs::write(t.join("template.ron"), with_skin(&ron, "#30c030")).unwrap();
    w.wait_for("the re-render from the new folder", &|| {
        read().is_some_and(|b| b != first)
    });
    let second = read().unwrap();
    std::thread::sleep(Duration::from_millis(300));
    std::fs::write(t.join("template.ron"), with_skin(&ron, "#3030c0")).unwrap();
    w.wait_for("a re-render after a later save", &|| {
        read().is_some_and(|b| b != second && b != first)
    });
    assert!(w.alive());
}

/// A measured report (printed; run with `--nocapture`): the time from a save to the new output
/// on disk, for a template edit and a style-preset edit, one 512 px frame, debounce included.
#[test]
fn save_to_output_latency_report() {
    let d = tempfile::tempdir().unwrap();
    let root = d.path().join("templates");
    let t = copy_template("ava", &root);
    let file = t.join("template.ron");
    let ron = std::fs::read_to_string(&file).unwrap();
    let comic = Path::new(env!("CARGO_MANIFEST_DIR")).join("styles/comic.ron");
    let preset_text = std::fs::read_to_string(comic)
        .unwrap()
        .replace("name: \"comic\"", "name: \"mine\"");
    let preset = d.path().join("mine.ron");
    std::fs::write(&preset, &preset_text).unwrap();
    let out_dir = tempfile::tempdir().unwrap();
    let out = out_dir.path().join("out.png");
    let args = [
        "render",
        "--watch",
        "--size",
        "512",
        "--style",
        s(&preset),
        "--templates",
        s(&root),
        "--template",
        "ava",
        "-o",
        s(&out),
    ];
    let Some(w) = Watcher::start(d.path(), &args) else {
        return;
    };
    let modified = || std::fs::metadata(&out).and_then(|m| m.modified()).ok();
    let mut report = Vec::new();
    for (what, n) in [("template", 10u32), ("style preset", 10)] {
        let mut times = Vec::new();
        for i in 0..n {
            let before = modified();
            std::thread::sleep(Duration::from_millis(300));
            let t0 = Instant::now();
            if what == "template" {
                atomic_save(
                    &file,
                    &with_skin(&ron, &format!("#{:02x}8080", 60 + 10 * i)),
                );
            } else {
                let colour = format!("#{:02x}1010", 60 + 10 * i);
                atomic_save(&preset, &preset_text.replace("#141018", &colour));
            }
            w.wait_for("the new output", &|| modified() != before);
            times.push(t0.elapsed().as_secs_f64() * 1e3);
        }
        times.sort_by(f64::total_cmp);
        report.push(format!(
            "{what} edit → new output on disk: median {:.0} ms, max {:.0} ms ({n} saves, 512 px)",
            times[times.len() / 2],
            times[times.len() - 1]
        ));
    }
    for r in &report {
        eprintln!("{r}");
    }
}

/// `--serve` binds where asked: loopback quietly, any other address with a warning; it needs
/// `--watch`, and a bad address is a clear error.
#[test]
fn serve_warns_off_loopback_and_needs_watch() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out.png");
    let args = [
        "render",
        "--watch",
        "--serve",
        "0.0.0.0:0",
        "--size",
        "64",
        "-o",
        "out.png",
    ];
    if let Some(w) = Watcher::start(d.path(), &args) {
        w.wait_for("the preview address", &|| {
            w.logged().contains("preview on http://")
        });
        let log = w.logged();
        assert!(
            log.contains("warning") && log.contains("not loopback"),
            "{log}"
        );
    }
    for (args, want) in [
        (
            vec!["render", "--serve", "127.0.0.1:0"],
            "--serve needs --watch",
        ),
        (
            vec!["render", "--watch", "--serve", "nowhere:port"],
            "--serve `nowhere:port`",
        ),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
            .current_dir(d.path())
            .args(&args)
            .args(["--size", "64", "-o", s(&out)])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(want), "{err}");
    }
}
