//! `animate -o anim.svg`, played by headless Chromium, never by facetoon's own reader.
//!
//! The builtin `happy` sequence is written as an animated SVG and as a frame folder
//! (facetoon's own raster of every frame). Chromium loads the SVG inline in a tiny HTML page
//! that pauses the SMIL timeline and seeks it (`svg.pauseAnimations(); svg.setCurrentTime(t)`)
//! to the middle of frame `k` (`t = (k + 0.5)/fps`), takes a screenshot, and the screenshot is
//! compared with facetoon's PNG of frame `k`: mean absolute RGB difference ≤ `MAD_MAX` = 4,
//! ink IoU ≥ `IOU_MIN` = 0.85 (as in `tests/lottie.rs`), and closer to frame `k` than to the
//! most different frame (so a picture that does not move fails).
//!
//! Chromium missing: a skip, or a failure when `CI` is set.

use std::path::{Path, PathBuf};
use std::process::Command;

const MAD_MAX: f64 = 4.0;
const IOU_MIN: f64 = 0.85;
const INK: f64 = 48.0;
/// Headless Chromium does not make windows narrower than this; the screenshot is cropped.
const MIN_WINDOW: usize = 500;

#[allow(dead_code)] // w and h document the buffer's shape
struct Rgb {
    w: usize,
    h: usize,
    px: Vec<[f64; 3]>,
}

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

fn chromium() -> Option<&'static str> {
    let found = ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|c| {
            Command::new(c)
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        });
    if found.is_none() {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI is set but Chromium is missing: apt-get install -y chromium"
        );
        eprintln!("SKIPPED: Chromium is not installed (apt-get install -y chromium)");
    }
    found
}

/// The top-left `w × h` of a PNG, composited over white.
fn load_png(p: &Path, w: usize, h: usize) -> Rgb {
    let pm = tiny_skia::Pixmap::load_png(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert!(pm.width() as usize >= w && pm.height() as usize >= h);
    let pw = pm.width() as usize;
    let px = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let c = pm.pixels()[y * pw + x];
            let a = 255.0 - f64::from(c.alpha());
            [
                f64::from(c.red()) + a,
                f64::from(c.green()) + a,
                f64::from(c.blue()) + a,
            ]
        })
        .collect();
    Rgb { w, h, px }
}

fn png_size(p: &Path) -> (usize, usize) {
    let pm = tiny_skia::Pixmap::load_png(p).unwrap();
    (pm.width() as usize, pm.height() as usize)
}

fn mad(a: &Rgb, b: &Rgb) -> f64 {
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

fn ink_iou(a: &Rgb, b: &Rgb) -> f64 {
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

/// A screenshot of the SVG paused at `t` seconds.
fn screenshot(chrome: &str, svg: &str, t: f64, w: usize, h: usize, dir: &Path, tag: &str) -> Rgb {
    let html = dir.join(format!("{tag}.html"));
    let page = format!(
        "<!DOCTYPE html><html><head><style>html,body{{margin:0;padding:0;overflow:hidden;background:#fff}}svg{{display:block}}</style></head><body>{svg}<script>var s=document.querySelector('svg');s.pauseAnimations();s.setCurrentTime({t});</script></body></html>"
    );
    std::fs::write(&html, page).unwrap();
    let shot = dir.join(format!("{tag}.png"));
    let profile = dir.join("chromium-profile");
    let out = Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!(
            "--window-size={},{}",
            w.max(MIN_WINDOW),
            h.max(MIN_WINDOW)
        ))
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", html.display()))
        .output()
        .expect("run chromium");
    assert!(
        shot.is_file(),
        "Chromium made no screenshot: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    load_png(&shot, w, h)
}

fn check_style(chrome: &str, style: &str, dir: &Path) {
    let svg_path = dir.join("anim.svg");
    let frames = dir.join("frames/");
    let common = [
        "--style",
        style,
        "--source",
        "builtin:happy",
        "--size",
        "256",
    ];
    facetoon(
        &[
            &["animate"],
            &common[..],
            &["-o", svg_path.to_str().unwrap()],
        ]
        .concat(),
    );
    facetoon(&[&["animate"], &common[..], &["-o", frames.to_str().unwrap()]].concat());
    let mut pngs: Vec<PathBuf> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    pngs.sort();
    let n = pngs.len();
    assert!(n >= 8);
    let (w, h) = png_size(&pngs[0]);
    let ours: Vec<Rgb> = pngs.iter().map(|p| load_png(p, w, h)).collect();
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    // Self-contained: no script, no external reference.
    assert!(!svg.contains("<script") && !svg.contains("href"));
    for k in [n / 2, n - 1] {
        let t = (k as f64 + 0.5) / 24.0;
        let shot = screenshot(chrome, &svg, t, w, h, dir, &format!("t{k}"));
        let (d, iou) = (mad(&shot, &ours[k]), ink_iou(&shot, &ours[k]));
        let (far, d_far) = (0..n)
            .map(|j| (j, mad(&shot, &ours[j])))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        eprintln!("{style} t = {t:.3} s (frame {k}): MAD {d:.2}, ink IoU {iou:.3}; frame {far}: MAD {d_far:.2}");
        assert!(d <= MAD_MAX, "{style} frame {k}: MAD {d:.2} > {MAD_MAX}");
        assert!(iou >= IOU_MIN, "{style} frame {k}: ink IoU {iou:.3}");
        if far != k {
            assert!(
                d < d_far,
                "{style} frame {k}: not closer to itself than to frame {far}"
            );
        }
    }
}

#[test]
fn animated_svg_plays_in_chromium_and_shows_the_expected_frames() {
    let Some(chrome) = chromium() else { return };
    let dir = tempfile::tempdir().unwrap();
    for style in ["plugins/sketch", "plugins/cartoon"] {
        let sub = dir.path().join(style.rsplit('/').next().unwrap());
        std::fs::create_dir_all(&sub).unwrap();
        check_style(chrome, style, &sub);
    }
}
