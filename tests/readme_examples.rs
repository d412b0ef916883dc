//! Every example users read runs: the README's ```` ```sh runnable ```` blocks (each line a
//! shell command, `facetoon` being the built binary; a line ending in `# skip: REASON` is
//! skipped with its reason), and the `Examples:` of every subcommand's `--help`, plus the
//! `e.g. '...'` of `--style-options`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A scratch folder with `facetoon` on PATH and the checkout's templates/, styles/ and
/// plugins/ linked in (as in a checkout, where the help examples name `styles/comic.ron`).
struct Sandbox {
    _tmp: tempfile::TempDir,
    dir: PathBuf,
    path: std::ffi::OsString,
    home: PathBuf,
}

fn sandbox() -> Sandbox {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("work");
    let bin = tmp.path().join("bin");
    let home = tmp.path().join("home");
    for d in [&dir, &bin, &home] {
        std::fs::create_dir_all(d).unwrap();
    }
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_facetoon"), bin.join("facetoon")).unwrap();
        for d in ["templates", "styles", "plugins"] {
            std::os::unix::fs::symlink(repo.join(d), dir.join(d)).unwrap();
        }
    }
    let mut paths = vec![bin];
    paths.extend(std::env::split_paths(
        &std::env::var_os("PATH").unwrap_or_default(),
    ));
    Sandbox {
        _tmp: tmp,
        dir,
        path: std::env::join_paths(paths).unwrap(),
        home,
    }
}

impl Sandbox {
    fn sh(&self, line: &str) -> Result<(), String> {
        let o = Command::new("sh")
            .arg("-c")
            .arg(line)
            .current_dir(&self.dir)
            .env("PATH", &self.path)
            .env("HOME", &self.home)
            .env_remove("XDG_CACHE_HOME")
            .env_remove("XDG_DATA_HOME")
            .output()
            .map_err(|e| e.to_string())?;
        if o.status.success() {
            Ok(())
        } else {
            Err(format!(
                "`{line}` failed ({}):\n{}",
                o.status,
                String::from_utf8_lossy(&o.stderr)
            ))
        }
    }
}

/// The lines of the README's runnable blocks: (line number, command).
fn readme_lines() -> Vec<(usize, String)> {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let mut out = Vec::new();
    let mut inside = false;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if let Some(info) = t.strip_prefix("```") {
            inside = !inside && info.split_whitespace().any(|w| w == "runnable");
            continue;
        }
        if inside && !t.is_empty() && !t.starts_with('#') {
            out.push((i + 1, t.to_string()));
        }
    }
    out
}

#[test]
fn the_readme_runnable_examples_run() {
    let lines = readme_lines();
    assert!(lines.len() >= 10, "{lines:?}");
    let s = sandbox();
    let mut failures = Vec::new();
    let mut skipped = Vec::new();
    for (n, line) in &lines {
        if let Some((_, reason)) = line.split_once("# skip:") {
            skipped.push(format!("README.md:{n}: {}", reason.trim()));
            continue;
        }
        if let Err(e) = s.sh(line) {
            failures.push(format!("README.md:{n}: {e}"));
        }
    }
    for k in &skipped {
        eprintln!("skipped {k}");
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // What the examples claim to make is there.
    for f in [
        "comic.png",
        "ben.svg",
        "blink.gif",
        "out/a.png",
        "out/b.svg",
        "facetoon.1",
    ] {
        assert!(s.dir.join(f).is_file(), "{f}");
    }
}

fn help(s: &Sandbox, args: &str) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .args(args.split_whitespace())
        .arg("--help")
        .current_dir(&s.dir)
        .env("HOME", &s.home)
        .output()
        .unwrap();
    assert!(o.status.success(), "{args} --help");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The subcommand names listed under `Commands:` of a help text.
fn subcommands(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

#[test]
fn every_help_example_runs() {
    let s = sandbox();
    let mut queue = vec![String::new()];
    let mut examples = Vec::new();
    while let Some(cmd) = queue.pop() {
        let text = help(&s, &cmd);
        for sub in subcommands(&text) {
            queue.push(format!("{cmd} {sub}").trim().to_string());
        }
        let mut inside = false;
        for line in text.lines() {
            if line.starts_with("Example") {
                inside = true;
                continue;
            }
            if inside && line.trim_start().starts_with("facetoon ") {
                examples.push((cmd.clone(), line.trim().to_string()));
            } else if !line.starts_with(' ') {
                inside = false;
            }
        }
        // `e.g. '...'` values of --style-options work as written.
        if let Some(i) = text.find("--style-options") {
            let after = &text[i..];
            if let Some(j) = after.find("e.g. '") {
                let value = after[j + 6..].split('\'').next().unwrap();
                examples.push((
                    cmd.clone(),
                    format!("facetoon render --size 64 --style-options '{value}' -o opts.png"),
                ));
            }
        }
    }
    assert!(
        examples.iter().any(|(c, _)| c == "list") && examples.iter().any(|(c, _)| c == "batch"),
        "{examples:?}"
    );
    // The batch example needs its jobs file.
    std::fs::write(
        s.dir.join("jobs.jsonl"),
        "{\"command\": \"render\", \"size\": 32, \"output\": \"out/x.svg\"}\n",
    )
    .unwrap();
    let mut failures = Vec::new();
    for (cmd, line) in &examples {
        let line = line.replace("/etc/bash_completion.d/facetoon", "facetoon.bash");
        // `man ./facetoon.1` needs a pager; the page itself is checked by tests/install.rs.
        let line = line.split(" && man ").next().unwrap().to_string();
        if let Err(e) = s.sh(&line) {
            failures.push(format!("`facetoon {cmd} --help`: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
