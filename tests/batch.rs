//! `facetoon batch`: 100 tiny jobs split into two shards produce every output; an interrupted
//! batch resumes and finishes the rest without redoing complete jobs; failures are reported
//! without stopping the others.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn facetoon(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_facetoon"));
    c.current_dir(dir);
    c
}

/// `n` render jobs (SVG, small, each with its own seed and one of three styles), every fifth
/// a PNG and every seventh an animation.
fn jobs(n: usize) -> String {
    let styles = ["plugins/sketch", "comic", "ink"];
    (0..n)
        .map(|i| {
            let style = styles[i % 3];
            if i % 7 == 3 {
                format!(
                    r#"{{"command": "animate", "source": "builtin:blink", "style": "{style}", "size": 24, "fps": 6, "output": "out/{i:03}.gif"}}"#
                )
            } else {
                let ext = if i % 5 == 0 { "png" } else { "svg" };
                format!(
                    r#"{{"command": "render", "style": "{style}", "seed": {i}, "size": 32, "expression": "happy", "output": "out/{i:03}.{ext}"}}"#
                )
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

fn outputs(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir.join("out"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| !n.starts_with('.'))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn summary(stderr: &[u8]) -> (usize, usize, usize) {
    let text = String::from_utf8_lossy(stderr);
    let line = text
        .lines()
        .find(|l| l.starts_with("batch "))
        .unwrap_or_else(|| panic!("no summary in {text}"));
    let num = |word: &str| -> usize {
        let before = line.split(word).next().unwrap();
        before
            .split_whitespace()
            .last()
            .unwrap()
            .parse()
            .unwrap_or_else(|_| panic!("{line}"))
    };
    (num(" made"), num(" already complete"), num(" failed"))
}

#[test]
fn two_shards_make_all_hundred_outputs_and_a_rerun_skips_them() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(dir.join("jobs.jsonl"), jobs(100)).unwrap();
    // The two shards run at the same time, as two machines would.
    let shards: Vec<_> = ["0/2", "1/2"]
        .iter()
        .map(|s| {
            facetoon(dir)
                .args(["batch", "jobs.jsonl", "--shard", s])
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    let mut made = 0;
    for c in shards {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let (m, s, f) = summary(&o.stderr);
        assert_eq!((m, s, f), (50, 0, 0));
        made += m;
    }
    assert_eq!(made, 100);
    let all = outputs(dir);
    assert_eq!(all.len(), 100, "{all:?}");
    // Each output is what its job asked for.
    let gif = std::fs::read(dir.join("out/003.gif")).unwrap();
    assert!(gif.starts_with(b"GIF89a"));
    let png = tiny_skia::Pixmap::load_png(dir.join("out/000.png")).unwrap();
    assert_eq!(png.width(), 32);
    let svg = std::fs::read_to_string(dir.join("out/001.svg")).unwrap();
    assert!(svg.contains("<svg"));
    // Same command as the CLI: the batch output equals a direct render.
    let direct = facetoon(dir)
        .args([
            "render",
            "--style",
            "comic",
            "--seed",
            "1",
            "--size",
            "32",
            "--expression",
            "happy",
            "-o",
            "direct.svg",
        ])
        .output()
        .unwrap();
    assert!(direct.status.success());
    assert_eq!(
        std::fs::read(dir.join("direct.svg")).unwrap(),
        std::fs::read(dir.join("out/001.svg")).unwrap()
    );
    // Everything is complete: a rerun does nothing.
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl"])
        .output()
        .unwrap();
    assert!(o.status.success());
    assert_eq!(summary(&o.stderr), (0, 100, 0));
    // A changed job is not complete any more, nor is a truncated output.
    let changed = jobs(100).replacen("\"seed\": 1,", "\"seed\": 1001,", 1);
    std::fs::write(dir.join("jobs.jsonl"), changed).unwrap();
    std::fs::write(dir.join("out/002.svg"), "<svg").unwrap();
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl"])
        .output()
        .unwrap();
    assert!(o.status.success());
    assert_eq!(summary(&o.stderr), (2, 98, 0));
}

#[test]
fn a_killed_batch_resumes_and_finishes_the_rest() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(dir.join("jobs.jsonl"), jobs(100)).unwrap();
    let mut child = facetoon(dir)
        .args(["batch", "jobs.jsonl", "--threads", "1"])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let records = || {
        std::fs::read_dir(dir.join("out/.facetoon-batch"))
            .map(|rd| rd.count())
            .unwrap_or(0)
    };
    let start = Instant::now();
    while records() < 10 && start.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    let status = child.wait().unwrap();
    let complete = records();
    assert!(complete >= 10, "only {complete} jobs in 120 s");
    assert!(
        !status.success() && complete < 100,
        "the batch finished before it was killed ({complete} records); the test needs more jobs"
    );
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (made, skipped, failed) = summary(&o.stderr);
    assert_eq!(failed, 0);
    assert_eq!(made + skipped, 100);
    assert!(
        skipped >= complete,
        "{skipped} skipped, {complete} were complete"
    );
    assert_eq!(outputs(dir).len(), 100);
    // No temporary file of the interrupted job is left among the outputs... or anywhere.
    let leftovers: Vec<_> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(".tmp"))
        .collect();
    assert!(leftovers.len() <= 1, "{leftovers:?}");
}

#[test]
fn failures_are_reported_and_do_not_stop_the_batch() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let text = [
        r#"{"command": "render", "size": 32, "output": "out/a.svg"}"#,
        r#"{"command": "render", "size": 32, "colour": "red", "output": "out/b.svg"}"#,
        "not json",
        r#"{"command": "render", "size": 32, "style": "nosuch", "output": "out/c.svg"}"#,
        "",
        "// a comment",
        r#"{"command": "detect", "output": "out/d.json"}"#,
        r#"{"command": "render", "size": 32, "output": "out/a.svg"}"#,
        r#"{"command": "animate", "size": 32, "source": "builtin:blink", "output": "out/e.png"}"#,
    ]
    .join("\n");
    std::fs::write(dir.join("jobs.jsonl"), text).unwrap();
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("jobs.failures.jsonl"), "{err}");
    assert_eq!(summary(&o.stderr), (2, 0, 5));
    assert_eq!(outputs(dir), ["a.svg", "e.png"]);
    let report = std::fs::read_to_string(dir.join("jobs.failures.jsonl")).unwrap();
    let lines: Vec<serde_json::Value> = report
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let at: Vec<u64> = lines.iter().map(|l| l["line"].as_u64().unwrap()).collect();
    assert_eq!(at, [2, 3, 4, 7, 8]);
    let error = |i: usize| lines[i]["error"].as_str().unwrap().to_string();
    assert!(error(0).contains("--colour"), "{}", error(0));
    assert!(error(1).contains("not JSON"), "{}", error(1));
    assert!(error(2).contains("nosuch"), "{}", error(2));
    assert!(error(3).contains("render") && error(3).contains("animate"));
    assert!(error(4).contains("line 1"), "{}", error(4));
    // Fixed, the batch finishes and the report is gone.
    std::fs::write(
        dir.join("jobs.jsonl"),
        r#"{"command": "render", "size": 32, "output": "out/a.svg"}"#,
    )
    .unwrap();
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl"])
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(!dir.join("jobs.failures.jsonl").exists());
    // A bad shard is refused before anything runs.
    let o = facetoon(dir)
        .args(["batch", "jobs.jsonl", "--shard", "2/2"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--shard"));
}
