//! The fuzz entry points: one function per parser, each taking arbitrary bytes exactly as a
//! user's file would arrive (decoded as facetoon decodes files: BOM, UTF-16 and non-UTF-8 are
//! errors) and running the same parse-and-check path as the command-line tool. A panic, an
//! abort, a hang or an unbounded allocation in any of them is a bug.
//!
//! Shared by the cargo-fuzz targets (`fuzz/fuzz_targets/*.rs`, coverage-guided with libFuzzer)
//! and by the short run in `cargo test` (`tests/hostile.rs`, which replays `fuzz/seeds` and
//! deterministic mutations of them through these same functions).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use facetoon_core::io::{asf, dlib, json, pts};
use facetoon_core::plugin::manifest::{self, Manifest};
use facetoon_core::style::preset::StylePreset;
use facetoon_core::{database::ExpressionDb, ron_text, template, Scheme};

/// The repository (this file is built from `fuzz/` and from the root package's tests).
pub fn repo_root() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    if dir.ends_with("fuzz") {
        dir.parent().unwrap_or(dir).to_path_buf()
    } else {
        dir.to_path_buf()
    }
}

/// A fuzz entry: takes any bytes, must never panic.
pub type Entry = fn(&[u8]);

/// Every target: its name (also the folder of its seeds in `fuzz/seeds/`) and entry.
pub const TARGETS: &[(&str, Entry)] = &[
    ("pts", landmarks_pts),
    ("asf", landmarks_asf),
    ("json", landmarks_json),
    ("dlib_xml", landmarks_dlib_xml),
    ("template_ron", template_ron),
    ("template_svg", template_svg),
    ("preset", style_preset),
    ("scheme", scheme),
    ("database", database),
    ("manifest", plugin_manifest),
    ("options", plugin_options),
];

fn text(data: &[u8], name: &str) -> Option<String> {
    ron_text::decode(data.to_vec(), Path::new(name)).ok()
}

/// A `.pts` face (and, when it parses, the face checks of the ibug68 scheme).
pub fn landmarks_pts(data: &[u8]) {
    let Some(t) = text(data, "f.pts") else { return };
    if let Ok(face) = pts::parse_pts(&t, Path::new("f.pts")) {
        let _ = Scheme::ibug68().check_shape(&face, "f.pts");
    }
}

/// An `.asf` face (IMM format).
pub fn landmarks_asf(data: &[u8]) {
    let Some(t) = text(data, "f.asf") else { return };
    if let Ok(f) = asf::parse_asf(&t, Path::new("f.asf")) {
        let _ = f.to_pixels((640, 480));
    }
}

/// A facetoon JSON face or sequence.
pub fn landmarks_json(data: &[u8]) {
    let Some(t) = text(data, "f.json") else {
        return;
    };
    let _ = json::parse_json(&t, Path::new("f.json"));
}

/// A dlib XML file (faces of a training set, or the frames of a sequence).
pub fn landmarks_dlib_xml(data: &[u8]) {
    let t = dlib::decode_text(data);
    let _ = dlib::parse_dlib_xml(&t, Path::new("f.xml"));
}

fn ava() -> &'static (PathBuf, String, String) {
    static AVA: OnceLock<(PathBuf, String, String)> = OnceLock::new();
    AVA.get_or_init(|| {
        let dir = repo_root().join("templates").join("ava");
        let read = |f: &str| std::fs::read_to_string(dir.join(f)).expect("templates/ava");
        let (ron, svg) = (read("template.ron"), read("template.svg"));
        (dir, ron, svg)
    })
}

/// A `template.ron` (checked against the bundled `ava` drawing).
pub fn template_ron(data: &[u8]) {
    let Some(t) = text(data, "template.ron") else {
        return;
    };
    let (dir, _, svg) = ava();
    let _ = template::lint_texts(dir, &t, svg);
}

/// A `template.svg` (checked against the bundled `ava` metadata).
pub fn template_svg(data: &[u8]) {
    let Some(t) = text(data, "template.svg") else {
        return;
    };
    let (dir, ron, _) = ava();
    let _ = template::lint_texts(dir, ron, &t);
}

/// A style preset (`styles/*.ron`).
pub fn style_preset(data: &[u8]) {
    let Some(t) = text(data, "comic.ron") else {
        return;
    };
    let _ = StylePreset::from_ron(&t, Path::new("styles/comic.ron"));
}

/// A landmark scheme.
pub fn scheme(data: &[u8]) {
    let Some(t) = text(data, "s.ron") else { return };
    if let Ok(s) = Scheme::from_ron(&t, Path::new("s.ron")) {
        let _ = s.validate();
    }
}

/// An expression database (`facetoon db build`).
pub fn database(data: &[u8]) {
    let Some(t) = text(data, "db.ron") else {
        return;
    };
    let _ = ExpressionDb::from_ron(&t, Path::new("db.ron"));
}

/// A plugin manifest (`plugins/*/plugin.ron`).
pub fn plugin_manifest(data: &[u8]) {
    let Some(t) = text(data, "plugin.ron") else {
        return;
    };
    if let Ok(m) = Manifest::from_ron(&t, Path::new("plugins/x/plugin.ron")) {
        let _ = m.library_path();
    }
}

fn sketch_manifest() -> &'static Manifest {
    static M: OnceLock<Manifest> = OnceLock::new();
    M.get_or_init(|| {
        Manifest::load(&repo_root().join("plugins").join("sketch")).expect("plugins/sketch")
    })
}

/// A plugin's options text (a preset's `options:` or `--style-options`): checked against the
/// declared parameters, and parsed by a plugin through the SDK's `kit::parse_options`.
pub fn plugin_options(data: &[u8]) {
    let Ok(t) = std::str::from_utf8(data) else {
        return;
    };
    let _ = manifest::check_options(&sketch_manifest().parameters, t);
    let _ = facetoon_sketch::Options::parse(t);
}
