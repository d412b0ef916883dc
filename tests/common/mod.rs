//! Helpers shared by the integration tests (each test file includes this with `mod common;`).
#![allow(dead_code)]

use std::path::PathBuf;

use facetoon_core::database::ExpressionDb;
use facetoon_core::pipeline::{Rig, RigSettings};
use facetoon_core::population;
use facetoon_core::shape_model::ShapeModel;
use facetoon_core::style::Style;
use facetoon_core::template::{self, Template};
use facetoon_core::transfer::{Params, Transfer};
use facetoon_core::{Scheme, Shape};

/// The three statically linked styles.
pub fn styles() -> Vec<Box<dyn Style>> {
    vec![
        facetoon_sketch::style(),
        facetoon_cartoon::style(),
        facetoon_ink::style(),
    ]
}

/// Builds the workspace's plugin libraries once per test binary (a no-op when up to date) and
/// returns the folder holding them (`target/release`).
pub fn plugin_libraries() -> &'static PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT.get_or_init(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = std::process::Command::new(cargo)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            // With the facetoon package in the selection, the plugins' dependencies get the
            // same features as in `cargo run`/`cargo test --workspace`: the libraries are not
            // rebuilt (and overwritten) with other features each time. `--lib`: the libraries
            // only, not the facetoon binary, which this selection (without the tests'
            // dev-dependencies and their features) would relink under the running tests.
            .args(["build", "--release", "--lib", "-p", "facetoon"])
            .args([
                "-p",
                "facetoon-sketch-dynamic",
                "-p",
                "facetoon-cartoon-dynamic",
            ])
            .args(["-p", "facetoon-ink-dynamic", "-p", "facetoon-halftone"])
            .args(["-p", "facetoon-faulty-plugin"])
            .status()
            .expect("run cargo build");
        assert!(status.success(), "building the plugin libraries failed");
        std::path::Path::new(env!("CARGO_BIN_EXE_facetoon"))
            .parent()
            .expect("binary folder")
            .to_path_buf()
    })
}

/// A style by name: a builtin, or `halftone`, loaded from `plugins/halftone` (built first).
pub fn style(name: &str) -> Box<dyn Style> {
    if name == "halftone" {
        plugin_libraries();
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("plugins/halftone");
        let m = facetoon_core::plugin::Manifest::load(&dir).expect("plugins/halftone/plugin.ron");
        return Box::new(facetoon_core::plugin::DynamicStyle::load(&m).expect("load halftone"));
    }
    styles()
        .into_iter()
        .find(|s| s.name() == name)
        .unwrap_or_else(|| panic!("no style {name}"))
}

/// Every bundled template.
pub fn templates() -> Vec<Template> {
    template::load_all(&template::default_root()).expect("bundled templates load")
}

/// The bundled template most similar to `face` (what `--template auto` picks).
pub fn auto_template(face: &Shape) -> Template {
    let all = templates();
    let ranking = facetoon_core::pipeline::rank_templates(&all, face, &Scheme::ibug68());
    all[ranking.first().expect("at least one template").0].clone()
}

/// A rig of `template` on `face` at `width` pixels, with the style's β overrides (as the CLI does).
pub fn rig(template: &Template, face: &Shape, style: &dyn Style, width: f64) -> Rig {
    let settings = RigSettings {
        width,
        betas: style.beta_overrides(),
        acting: style.acting(),
        ..RigSettings::default()
    };
    Rig::new(template, &Scheme::ibug68(), face, &settings).expect("rig builds")
}

/// The transfer of builtin sequences onto `face` with the bundled synthetic database.
pub struct Transferer {
    db: ExpressionDb,
    model: ShapeModel,
}

impl Transferer {
    /// Builds the bundled database and its shape model.
    pub fn new() -> Transferer {
        let db = ExpressionDb::from_population(population::default_population());
        let model = ShapeModel::train(&db.training_shapes(), 0.995).expect("shape model trains");
        Transferer { db, model }
    }

    /// The builtin sequence `name` transferred onto `face` (source neutral = its frame 0).
    pub fn builtin(&self, face: &Shape, name: &str) -> Vec<Shape> {
        let frames = population::builtin_sequence(name).expect("builtin sequence");
        let t = Transfer::new(
            &Scheme::ibug68(),
            &self.model,
            &self.db,
            face,
            &frames[0],
            &Params::default(),
        )
        .expect("transfer prepares");
        t.sequence(&frames).expect("transfer runs")
    }
}

/// Index of the frame that moves furthest from frame 0 (the CLI's "apex").
pub fn apex_index(frames: &[Shape]) -> usize {
    (0..frames.len())
        .max_by(|&a, &b| {
            frames[a]
                .mean_distance(&frames[0])
                .total_cmp(&frames[b].mean_distance(&frames[0]))
        })
        .unwrap_or(0)
}

/// `shared/data` found by walking up from the root package's folder, if present.
pub fn shared_data() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FACETOON_SHARED_DATA").filter(|p| !p.is_empty()) {
        return Some(PathBuf::from(p)).filter(|p| p.is_dir());
    }
    let mut dir = Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")));
    while let Some(d) = dir {
        let cand = d.join("shared").join("data");
        if cand.is_dir() {
            return Some(cand);
        }
        dir = d.parent().map(PathBuf::from);
    }
    None
}

/// `shared/data/<sub>`, or `None` after printing why the caller skips.
pub fn shared_or_skip(sub: &str, test: &str) -> Option<PathBuf> {
    match shared_data().map(|d| d.join(sub)).filter(|p| p.exists()) {
        Some(p) => Some(p),
        None => {
            eprintln!(
                "SKIPPED {test}: shared/data/{sub} not found above {}",
                env!("CARGO_MANIFEST_DIR")
            );
            None
        }
    }
}

/// Pixels whose alpha is non-zero, and pixels that differ from the first pixel.
pub fn ink_stats(px: &tiny_skia::Pixmap) -> (usize, usize) {
    let data = px.data();
    let first = &data[0..4];
    let mut opaque = 0;
    let mut differ = 0;
    for p in data.chunks_exact(4) {
        if p[3] != 0 {
            opaque += 1;
        }
        if p != first {
            differ += 1;
        }
    }
    (opaque, differ)
}

/// Parses an SVG document with usvg, panicking with `what` on failure.
pub fn parse_svg(svg: &str, what: &str) -> usvg::Tree {
    usvg::Tree::from_str(svg, &usvg::Options::default())
        .unwrap_or_else(|e| panic!("{what}: SVG does not parse: {e}"))
}
