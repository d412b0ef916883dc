//! `animate -o anim.lottie.json`, played by an independent Lottie player: Samsung's rlottie
//! (PyPI `rlottie-python`), never facetoon's own reader.
//!
//! For each style, the builtin `happy` sequence is written as Lottie and as a frame folder
//! (facetoon's own raster of every frame). rlottie renders frames 0, 1/3, 2/3 and the last,
//! and each is compared with facetoon's PNG of the same frame:
//! - **mean absolute difference** of the RGB channels (0–255) below `MAD_MAX` = 4;
//! - **ink IoU** (pixels whose luminance is more than 48 below the paper/background) at least
//!   `IOU_MIN` = 0.85 (anti-aliasing of the two rasterisers differs along every edge: a
//!   1-pixel disagreement along thin lines is what keeps the IoU under 1);
//! - and the match is specific: rlottie's frame is closer to facetoon's frame `k` than to the
//!   most different other frame (so a file that shows the same picture throughout fails).
//!
//! The player missing: the test reports a skip, or fails when `CI` is set (`.ci/run` installs
//! it with pip).

use std::path::{Path, PathBuf};
use std::process::Command;

const MAD_MAX: f64 = 4.0;
const IOU_MIN: f64 = 0.85;
const INK: f64 = 48.0;

fn facetoon(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_facetoon"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("run facetoon");
    assert!(
        out.status.success(),
        "facetoon {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// True when rlottie is importable; otherwise a skip (or a failure on CI).
fn player_available() -> bool {
    let ok = Command::new("python3")
        .args(["-c", "import rlottie_python"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set but the Lottie player is missing: pip install rlottie-python"
        );
        eprintln!("SKIPPED: rlottie-python is not installed (pip install rlottie-python)");
    }
    ok
}

/// RGB of each pixel, straight alpha composited over white (0–255).
pub struct Rgb {
    pub w: usize,
    pub h: usize,
    pub px: Vec<[f64; 3]>,
}

fn load_png(p: &Path) -> Rgb {
    let pm = tiny_skia::Pixmap::load_png(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let px = pm
        .pixels()
        .iter()
        .map(|c| {
            // Premultiplied over white.
            let a = 255.0 - f64::from(c.alpha());
            [
                f64::from(c.red()) + a,
                f64::from(c.green()) + a,
                f64::from(c.blue()) + a,
            ]
        })
        .collect();
    Rgb {
        w: pm.width() as usize,
        h: pm.height() as usize,
        px,
    }
}

/// Renders `frames` of a Lottie file with rlottie at `w × h`: premultiplied BGRA (ARGB32 in
/// memory), composited over white.
fn rlottie_frames(file: &Path, frames: &[usize], w: usize, h: usize, dir: &Path) -> Vec<Rgb> {
    let script = r#"
import sys
from rlottie_python import LottieAnimation
anim = LottieAnimation.from_file(sys.argv[1])
w, h = int(sys.argv[2]), int(sys.argv[3])
for k in sys.argv[5:]:
    buf = anim.lottie_animation_render(frame_num=int(k), width=w, height=h, bytes_per_line=4 * w, buffer_size=4 * w * h)
    open(sys.argv[4] + "/rl_" + k + ".raw", "wb").write(bytes(buf))
"#;
    let mut cmd = Command::new("python3");
    cmd.args(["-c", script])
        .arg(file)
        .arg(w.to_string())
        .arg(h.to_string())
        .arg(dir);
    for k in frames {
        cmd.arg(k.to_string());
    }
    let out = cmd.output().expect("run python3");
    assert!(
        out.status.success(),
        "rlottie failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    frames
        .iter()
        .map(|k| {
            let raw = std::fs::read(dir.join(format!("rl_{k}.raw"))).expect("rlottie frame");
            assert_eq!(raw.len(), 4 * w * h);
            let px = raw
                .chunks_exact(4)
                .map(|c| {
                    let a = 255.0 - f64::from(c[3]);
                    [
                        f64::from(c[2]) + a,
                        f64::from(c[1]) + a,
                        f64::from(c[0]) + a,
                    ]
                })
                .collect();
            Rgb { w, h, px }
        })
        .collect()
}

/// Mean absolute difference of the RGB channels.
pub fn mad(a: &Rgb, b: &Rgb) -> f64 {
    assert_eq!((a.w, a.h), (b.w, b.h));
    let s: f64 =
        a.px.iter()
            .zip(&b.px)
            .map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).abs()).sum::<f64>())
            .sum();
    s / (3 * a.px.len()) as f64
}

fn luma(p: &[f64; 3]) -> f64 {
    0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]
}

/// IoU of the ink (pixels darker than the paper — the picture's most common luminance — by
/// more than `INK`).
pub fn ink_iou(a: &Rgb, b: &Rgb) -> f64 {
    let paper = |x: &Rgb| {
        let mut hist = [0usize; 256];
        for p in &x.px {
            hist[luma(p).round().clamp(0.0, 255.0) as usize] += 1;
        }
        (0..256).max_by_key(|&i| hist[i]).unwrap_or(255) as f64
    };
    let (pa, pb) = (paper(a), paper(b));
    let (mut inter, mut union) = (0usize, 0usize);
    for (p, q) in a.px.iter().zip(&b.px) {
        let (ia, ib) = (luma(p) < pa - INK, luma(q) < pb - INK);
        inter += usize::from(ia && ib);
        union += usize::from(ia || ib);
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

fn check_style(style: &str, dir: &Path) {
    let name = style.rsplit('/').next().unwrap_or(style);
    let lottie = dir.join(format!("{name}.lottie.json"));
    let frames = dir.join(format!("{name}-frames/"));
    let (l, f) = (lottie.to_str().unwrap(), frames.to_str().unwrap());
    let common = [
        "--style",
        style,
        "--source",
        "builtin:happy",
        "--size",
        "256",
    ];
    facetoon(&[&["animate"], &common[..], &["-o", l]].concat());
    facetoon(&[&["animate"], &common[..], &["-o", f]].concat());
    let mut pngs: Vec<PathBuf> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    pngs.sort();
    let n = pngs.len();
    assert!(n >= 8, "{n} frames");
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&lottie).unwrap()).unwrap();
    assert_eq!(doc["fr"], 24, "{style}: frame rate");
    assert_eq!(doc["ip"], 0);
    assert_eq!(
        doc["op"].as_u64(),
        Some(n as u64),
        "{style}: out point = frame count"
    );
    let ours: Vec<Rgb> = pngs.iter().map(|p| load_png(p)).collect();
    let (w, h) = (ours[0].w, ours[0].h);
    assert_eq!(doc["w"].as_u64(), Some(w as u64));
    assert_eq!(doc["h"].as_u64(), Some(h as u64));
    let picks = [0, n / 3, 2 * n / 3, n - 1];
    let theirs = rlottie_frames(&lottie, &picks, w, h, dir);
    for (&k, rl) in picks.iter().zip(&theirs) {
        let (d, iou) = (mad(rl, &ours[k]), ink_iou(rl, &ours[k]));
        let (far, d_far) = (0..n)
            .map(|j| (j, mad(rl, &ours[j])))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        eprintln!("{style} frame {k}: MAD {d:.2}, ink IoU {iou:.3}; frame {far}: MAD {d_far:.2}");
        assert!(d <= MAD_MAX, "{style} frame {k}: MAD {d:.2} > {MAD_MAX}");
        assert!(
            iou >= IOU_MIN,
            "{style} frame {k}: ink IoU {iou:.3} < {IOU_MIN}"
        );
        if far != k {
            assert!(
                d < d_far,
                "{style} frame {k}: no closer to its own frame ({d:.2}) than to frame {far} ({d_far:.2})"
            );
        }
    }
}

#[test]
fn lottie_plays_in_rlottie_and_matches_facetoons_frames() {
    if !player_available() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for style in ["plugins/cartoon", "plugins/ink", "plugins/sketch"] {
        let name = style.rsplit('/').next().unwrap();
        let sub = dir.path().join(name);
        std::fs::create_dir_all(&sub).unwrap();
        check_style(style, &sub);
    }
}

/// Issue 13 item 4: 2 s of cartoon at the default settings under 500 kB (about 300 kB).
#[test]
fn a_two_second_cartoon_is_under_500_kb() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("two.lottie.json");
    let svg = dir.path().join("two.svg");
    // 48 frames at 24 fps, default size.
    let common = [
        "--style",
        "plugins/cartoon",
        "--source",
        "builtin:happy",
        "--fps",
        "24",
    ];
    facetoon(&[&["animate"], &common[..], &["-o", out.to_str().unwrap()]].concat());
    facetoon(&[&["animate"], &common[..], &["-o", svg.to_str().unwrap()]].concat());
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let frames = doc["op"].as_f64().unwrap();
    let secs = frames / 24.0;
    let bytes = std::fs::metadata(&out).unwrap().len() as f64;
    let per_two = bytes / secs * 2.0;
    eprintln!(
        "cartoon: {frames} frames, Lottie {bytes} B ({:.0} B/s), SVG {} B",
        bytes / secs,
        std::fs::metadata(&svg).unwrap().len()
    );
    assert!(per_two < 500_000.0, "{per_two} bytes for 2 s");
}
