//! On-CPU time (not wall time, which other processes inflate) of detection and landmarks on
//! a 640×480 photo: `cargo run --release -p facetoon-photo --example cputime -- PHOTO [ASM.ron]`.
use facetoon_photo::*;

fn on_cpu_ns() -> u64 {
    // first field of /proc/self/schedstat: nanoseconds this process ran on a CPU
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|v| v.parse().ok()))
        .unwrap_or(0)
}

fn main() {
    let path = std::env::args().nth(1).expect("a photo");
    let lm = Landmarker::load(None).expect("the landmark model");
    let g = GreyImage::from_rgb(&image_io::load_rgb(std::path::Path::new(&path)).unwrap());
    let n = 40;
    let face = lm.largest_face(&g).expect("a face");
    let t = on_cpu_ns();
    for _ in 0..n {
        std::hint::black_box(lm.detector.detect(&g, &lm.options));
    }
    let det = (on_cpu_ns() - t) as f64 / n as f64 / 1e6;
    let every = detect::DetectOptions {
        tilt_always: true,
        ..lm.options
    };
    let t = on_cpu_ns();
    for _ in 0..n {
        std::hint::black_box(lm.detector.detect(&g, &every));
    }
    let det_every = (on_cpu_ns() - t) as f64 / n as f64 / 1e6;
    let upright = detect::DetectOptions {
        tilt: 0.0,
        ..lm.options
    };
    let t = on_cpu_ns();
    for _ in 0..n {
        std::hint::black_box(lm.detector.detect(&g, &upright));
    }
    let det_upright = (on_cpu_ns() - t) as f64 / n as f64 / 1e6;
    let t = on_cpu_ns();
    for _ in 0..n {
        std::hint::black_box(lm.predictor.predict(&g, &face.rect));
    }
    let ert = (on_cpu_ns() - t) as f64 / n as f64 / 1e6;
    println!(
        "{}×{}: detection {det:.1} ms (default), {det_every:.1} ms (every angle, as detect --all), {det_upright:.1} ms (upright only); 68 landmarks {ert:.2} ms of CPU time (one thread)",
        g.width, g.height
    );
    if let Some(asm) = std::env::args().nth(2) {
        let asm = asm::Asm::load(std::path::Path::new(&asm)).unwrap();
        let raw = lm.detector.detect(&g, &lm.options)[0].raw;
        let t = on_cpu_ns();
        for _ in 0..n {
            std::hint::black_box(asm.fit(&g, raw));
        }
        let a = (on_cpu_ns() - t) as f64 / n as f64 / 1e6;
        println!("ASM search (5 starts, 3 levels): {a:.1} ms of CPU time");
    }
}
