//! The shipped assets (templates, style presets, plugin manifests, schemes) embedded in the
//! program, and the search path that finds the user's own.
//!
//! The program does not depend on the folder it was built in: the bundled files are compiled
//! in and written once, on first use, to a versioned folder under the platform's cache folder
//! (`$XDG_CACHE_HOME/facetoon/bundle-VERSION-HASH` on Linux), atomically (a temporary folder
//! renamed into place), so every loader reads ordinary files.
//!
//! Search path for templates, presets and plugin folders, first match wins:
//! 1. `--templates DIR` (templates only; it then is the only folder searched);
//! 2. each folder of `$FACETOON_PATH` (separated like `PATH`), its `templates/`, `styles/`
//!    and `plugins/` subfolders;
//! 3. the platform's data folder (`$XDG_DATA_HOME/facetoon` or `~/.local/share/facetoon` on
//!    Linux, `~/Library/Application Support/facetoon` on macOS, `%APPDATA%\facetoon` on
//!    Windows), same subfolders;
//! 4. the current folder's `templates/`, `styles/` and `plugins/`;
//! 5. the bundled ones.
//!
//! `$FACETOON_TEMPLATES`, `$FACETOON_STYLES` and `$FACETOON_PLUGINS`, when set, replace the
//! whole search path of their kind with one folder (used by tests).

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use include_dir::{include_dir, Dir, DirEntry};

use crate::error::{Error, Result};

static TEMPLATES: Dir<'_> = include_dir!("$CARGO_MANIFEST_DIR/../templates");
static STYLES: Dir<'_> = include_dir!("$CARGO_MANIFEST_DIR/../styles");
static SCHEMES: Dir<'_> = include_dir!("$CARGO_MANIFEST_DIR/schemes");

/// The shipped plugin manifests (folder name, `plugin.ron`): only the manifests, not the
/// plugins' sources. A unit test checks that every `plugins/*/plugin.ron` is listed.
pub const PLUGIN_MANIFESTS: &[(&str, &str)] = &[
    ("cartoon", include_str!("../../plugins/cartoon/plugin.ron")),
    (
        "halftone",
        include_str!("../../plugins/halftone/plugin.ron"),
    ),
    ("ink", include_str!("../../plugins/ink/plugin.ron")),
    ("sketch", include_str!("../../plugins/sketch/plugin.ron")),
];

/// What the search path looks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Template folders (`NAME/template.ron`).
    Templates,
    /// Style presets (`NAME.ron`).
    Styles,
    /// Plugin folders (`NAME/plugin.ron`).
    Plugins,
}

impl Kind {
    /// The subfolder name (`templates`, `styles`, `plugins`).
    pub fn folder(self) -> &'static str {
        match self {
            Kind::Templates => "templates",
            Kind::Styles => "styles",
            Kind::Plugins => "plugins",
        }
    }

    fn env_override(self) -> &'static str {
        match self {
            Kind::Templates => "FACETOON_TEMPLATES",
            Kind::Styles => "FACETOON_STYLES",
            Kind::Plugins => "FACETOON_PLUGINS",
        }
    }
}

/// Where a folder of the search path comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A command-line option (`--templates`).
    Option,
    /// An environment variable naming the folder (`FACETOON_TEMPLATES`, ...).
    Env(&'static str),
    /// A folder of `$FACETOON_PATH`.
    FacetoonPath,
    /// The platform's data folder.
    DataDir,
    /// The current folder.
    CurrentDir,
    /// Compiled into the program.
    Bundled,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Option => write!(f, "the `templates` setting"),
            Origin::Env(v) => write!(f, "${v}"),
            Origin::FacetoonPath => write!(f, "$FACETOON_PATH"),
            Origin::DataDir => write!(f, "data folder"),
            Origin::CurrentDir => write!(f, "current folder"),
            Origin::Bundled => write!(f, "bundled"),
        }
    }
}

/// One folder of the search path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Root {
    /// The folder.
    pub dir: PathBuf,
    /// Where it comes from.
    pub origin: Origin,
}

/// The platform's data folder for facetoon (`~/.local/share/facetoon` on Linux), if known.
pub fn data_dir() -> Option<PathBuf> {
    dirs::data_dir().map(|d| d.join("facetoon"))
}

/// The search path of `kind`, existing folders only, first match first. `option` is a
/// `--templates`-like folder that, when given, is the only one.
pub fn roots(kind: Kind, option: Option<&Path>) -> Vec<Root> {
    if let Some(dir) = option {
        return vec![Root {
            dir: dir.to_path_buf(),
            origin: Origin::Option,
        }];
    }
    let var = kind.env_override();
    match std::env::var_os(var) {
        Some(p) if !p.is_empty() => {
            return vec![Root {
                dir: PathBuf::from(p),
                origin: Origin::Env(var),
            }]
        }
        _ => {}
    }
    let mut out = Vec::new();
    if let Some(path) = std::env::var_os("FACETOON_PATH") {
        for d in std::env::split_paths(&path).filter(|d| !d.as_os_str().is_empty()) {
            out.push(Root {
                dir: d.join(kind.folder()),
                origin: Origin::FacetoonPath,
            });
        }
    }
    if let Some(d) = data_dir() {
        out.push(Root {
            dir: d.join(kind.folder()),
            origin: Origin::DataDir,
        });
    }
    out.push(Root {
        dir: PathBuf::from(kind.folder()),
        origin: Origin::CurrentDir,
    });
    out.retain(|r| r.dir.is_dir());
    out.push(Root {
        dir: bundled(kind),
        origin: Origin::Bundled,
    });
    out
}

/// The first folder `NAME` with a `marker` file, or file `NAME` (when `marker` is empty),
/// along the search path of `kind`.
pub fn find(kind: Kind, name: &str, marker: &str) -> Option<(PathBuf, Origin)> {
    if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
        return None;
    }
    roots(kind, None).into_iter().find_map(|r| {
        let p = r.dir.join(name);
        let hit = if marker.is_empty() {
            p.is_file()
        } else {
            p.join(marker).is_file()
        };
        hit.then_some((p, r.origin))
    })
}

/// The preset `NAME` (`NAME.ron` along the styles search path).
pub fn find_preset(name: &str) -> Option<PathBuf> {
    let file = if name.ends_with(".ron") {
        name.to_string()
    } else {
        format!("{name}.ron")
    };
    find(Kind::Styles, &file, "").map(|(p, _)| p)
}

/// The plugin folder `NAME` along the plugins search path.
pub fn find_plugin(name: &str) -> Option<PathBuf> {
    find(Kind::Plugins, name, "plugin.ron").map(|(p, _)| p)
}

/// The bundled folder of `kind` (written out on first use; see the module docs).
pub fn bundled(kind: Kind) -> PathBuf {
    bundle_root().join(kind.folder())
}

/// The bundled schemes folder (`ibug68.ron`, `imm58.ron`).
pub fn bundled_schemes() -> PathBuf {
    bundle_root().join("schemes")
}

/// Every bundled file: (path relative to the bundle, contents).
pub fn bundled_files() -> Vec<(PathBuf, &'static [u8])> {
    fn walk(dir: &'static Dir<'static>, prefix: &Path, out: &mut Vec<(PathBuf, &'static [u8])>) {
        for e in dir.entries() {
            match e {
                DirEntry::Dir(d) => walk(d, prefix, out),
                DirEntry::File(f) => out.push((prefix.join(f.path()), f.contents())),
            }
        }
    }
    let mut out = Vec::new();
    walk(&TEMPLATES, Path::new("templates"), &mut out);
    walk(&STYLES, Path::new("styles"), &mut out);
    walk(&SCHEMES, Path::new("schemes"), &mut out);
    for (name, text) in PLUGIN_MANIFESTS {
        out.push((
            Path::new("plugins").join(name).join("plugin.ron"),
            text.as_bytes(),
        ));
    }
    out.sort();
    out
}

fn bundle_root() -> PathBuf {
    static ROOT: OnceLock<PathBuf> = OnceLock::new();
    ROOT.get_or_init(|| {
        let files = bundled_files();
        let mut h = crc32fast::Hasher::new();
        for (p, data) in &files {
            h.update(p.to_string_lossy().as_bytes());
            h.update(&(data.len() as u64).to_le_bytes());
            h.update(data);
        }
        let name = format!("bundle-{}-{:08x}", env!("CARGO_PKG_VERSION"), h.finalize());
        let mut bases: Vec<PathBuf> = dirs::cache_dir()
            .map(|d| d.join("facetoon"))
            .into_iter()
            .collect();
        bases.push(std::env::temp_dir().join("facetoon"));
        let mut last = None;
        for base in bases {
            match extract(&files, &base, &name) {
                Ok(p) => return p,
                Err(e) => last = Some(e),
            }
        }
        if let Some(e) = last {
            eprintln!("warning: the bundled templates and presets cannot be written out: {e}");
        }
        std::env::temp_dir().join("facetoon").join(name)
    })
    .clone()
}

/// Writes `files` to `base/name` unless it is already there: into a temporary folder beside
/// it first, renamed into place, so a half-written bundle is never seen.
fn extract(files: &[(PathBuf, &[u8])], base: &Path, name: &str) -> Result<PathBuf> {
    let dest = base.join(name);
    if dest.join(".complete").is_file() {
        return Ok(dest);
    }
    std::fs::create_dir_all(base).map_err(|e| Error::io(base, e))?;
    let tmp = tempfile::Builder::new()
        .prefix(".bundle-")
        .tempdir_in(base)
        .map_err(|e| Error::io(base, e))?;
    for (rel, data) in files {
        let p = tmp.path().join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        std::fs::write(&p, data).map_err(|e| Error::io(&p, e))?;
    }
    let done = tmp.path().join(".complete");
    std::fs::write(&done, b"").map_err(|e| Error::io(&done, e))?;
    let tmp = tmp.keep();
    match std::fs::rename(&tmp, &dest) {
        Ok(()) => Ok(dest),
        // Another process won the race: use its copy.
        Err(_) if dest.join(".complete").is_file() => {
            let _ = std::fs::remove_dir_all(&tmp);
            Ok(dest)
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&tmp);
            Err(Error::io(&dest, e))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_plugin_manifest_is_embedded() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../plugins");
        let mut on_disk: Vec<String> = std::fs::read_dir(&root)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.path().join("plugin.ron").is_file())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        on_disk.sort();
        let embedded: Vec<String> = PLUGIN_MANIFESTS
            .iter()
            .map(|(n, _)| n.to_string())
            .collect();
        assert_eq!(on_disk, embedded, "add the new plugin to PLUGIN_MANIFESTS");
    }

    #[test]
    fn the_bundle_holds_the_shipped_files_byte_for_byte() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let files = bundled_files();
        for rel in [
            "templates/ava/template.svg",
            "templates/dev/template.ron",
            "styles/comic.ron",
            "plugins/sketch/plugin.ron",
        ] {
            let (_, data) = files.iter().find(|(p, _)| p == Path::new(rel)).expect(rel);
            assert_eq!(
                *data,
                std::fs::read(src.join(rel)).unwrap().as_slice(),
                "{rel}"
            );
        }
        let schemes = files
            .iter()
            .filter(|(p, _)| p.starts_with("schemes"))
            .count();
        assert!(schemes >= 2);
        // Written out once, complete, and the same folder on the next call.
        let root = bundle_root();
        assert!(root.join(".complete").is_file());
        assert_eq!(
            std::fs::read(root.join("styles/comic.ron")).unwrap(),
            std::fs::read(src.join("styles/comic.ron")).unwrap()
        );
        assert_eq!(bundle_root(), root);
    }

    #[test]
    fn names_with_separators_are_not_searched() {
        assert_eq!(find(Kind::Styles, "../etc/passwd", ""), None);
        assert_eq!(find(Kind::Styles, "a/b.ron", ""), None);
        assert_eq!(find(Kind::Styles, "", ""), None);
    }
}
