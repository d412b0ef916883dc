//! Style plugins: builtin styles (linked into the program), plugin folders with a
//! `plugin.ron` ([`manifest`]), libraries loaded at run time through the C ABI ([`host`]), and
//! style presets naming either. The command-line tool only hands over its builtins.
//!
//! Resolution of a style spec ([`Plugins::resolve`]):
//! - `DIR` holding a `plugin.ron`: that plugin (builtin or library, as the manifest says);
//! - `FILE.ron`: a style preset (`styles/*.ron`) whose `plugin` is a name or a folder (relative
//!   to the preset's own folder, or to the working directory);
//! - `NAME`: a builtin style; `plugins/NAME` also finds the builtin when the folder is absent.

pub mod host;
pub mod manifest;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use host::DynamicStyle;
pub use manifest::{Manifest, Param, ParamType, ParamValue};

use crate::error::{Error, Result};
use crate::scheme::Component;
use crate::style::preset::StylePreset;
use crate::style::Style;

/// Makes a builtin style.
pub type Builtin = fn() -> Box<dyn Style>;

/// A found plugin: the style, its folder's manifest (if any), its library file (if dynamic).
pub type Found = (Box<dyn Style>, Option<Manifest>, Option<PathBuf>);

/// The bundled plugin folders: env `FACETOON_PLUGINS`, else the manifests compiled into the
/// program ([`crate::assets`]).
pub fn default_root() -> PathBuf {
    std::env::var_os("FACETOON_PLUGINS")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::assets::bundled(crate::assets::Kind::Plugins))
}

/// A style ready to draw: the plugin, its options (RON text), β overrides, and the manifest
/// when it came from a plugin folder.
pub struct Chosen {
    /// The style.
    pub style: Box<dyn Style>,
    /// Its options (RON text; empty for the defaults).
    pub options: String,
    /// β overrides: the style's own, then the preset's.
    pub betas: BTreeMap<Component, f64>,
    /// The acting curve: the style's own gains, then the preset's.
    pub acting: BTreeMap<Component, f64>,
    /// The plugin folder's manifest, if any.
    pub manifest: Option<Manifest>,
    /// The library file of a dynamic plugin (watched by `render --watch`).
    pub library: Option<PathBuf>,
}

/// The styles a program knows: its builtins, and any plugin folder.
pub struct Plugins {
    builtins: Vec<Builtin>,
}

impl Plugins {
    /// A registry with these builtins.
    pub fn new(builtins: &[Builtin]) -> Plugins {
        Plugins {
            builtins: builtins.to_vec(),
        }
    }

    /// The builtin styles' names.
    pub fn builtin_names(&self) -> Vec<String> {
        self.builtins
            .iter()
            .map(|b| b().name().to_string())
            .collect()
    }

    /// The builtin style `name`.
    pub fn builtin(&self, name: &str) -> Option<Box<dyn Style>> {
        self.builtins.iter().map(|b| b()).find(|s| s.name() == name)
    }

    fn unknown(&self, spec: &str) -> Error {
        Error::invalid(
            format!("unknown style `{spec}`: not a plugin folder (with a plugin.ron), a builtin, or a preset (a .ron file or a preset name)"),
            format!(
                "builtin styles are {}; presets and plugin folders are searched in $FACETOON_PATH, {}, the current folder's styles/ and plugins/ and the bundled ones (`facetoon list` shows them)",
                self.builtin_names().join(", "),
                crate::assets::data_dir().map(|d| d.display().to_string()).unwrap_or_else(|| "the data folder".into())
            ),
        )
    }

    /// The plugin of a folder.
    pub fn from_manifest(&self, m: &Manifest) -> Result<(Box<dyn Style>, Option<PathBuf>)> {
        match &m.code {
            manifest::Code::Builtin(name) => match self.builtin(name) {
                Some(s) => Ok((s, None)),
                None => Err(Error::parse_hint(
                    m.path(),
                    manifest::located(&std::fs::read_to_string(m.path()).unwrap_or_default())
                        .builtin,
                    format!(
                        "plugin `{}` names the builtin `{name}`, which this facetoon does not have",
                        m.name
                    ),
                    format!("builtins are {}", self.builtin_names().join(", ")),
                )),
            },
            manifest::Code::Library(_) => {
                let lib = m.library_path()?;
                Ok((Box::new(DynamicStyle::load(m)?), lib))
            }
        }
    }

    /// A plugin by folder or builtin name; `base` is the folder relative names start from.
    pub fn plugin(&self, spec: &str, base: &Path) -> Result<Found> {
        let dir = base.join(spec);
        if Manifest::is_plugin_dir(&dir) {
            let m = Manifest::load(&dir)?;
            let (s, lib) = self.from_manifest(&m)?;
            return Ok((s, Some(m), lib));
        }
        let name = Path::new(spec.trim_end_matches(['/', '\\']))
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or(spec);
        let name = name.strip_prefix("facetoon-").unwrap_or(name);
        if dir.is_dir() && !self.builtin_names().iter().any(|n| n == name) {
            return Err(Error::invalid(
                format!("{} is a folder without a plugin.ron", dir.display()),
                "a plugin folder holds plugin.ron (see plugins/README.md); `facetoon plugin new NAME` makes one",
            ));
        }
        match self.builtin(name) {
            Some(s) => {
                let m = Manifest::load(&default_root().join(name)).ok();
                Ok((s, m, None))
            }
            None => Err(self.unknown(spec)),
        }
    }

    /// A style spec (see the module docs); `cli_options`, when not blank, replace a preset's.
    ///
    /// Options are checked once here against the parameters the plugin folder declares (name,
    /// type, range), before any frame is drawn; a preset's problems point at its lines.
    pub fn resolve(&self, spec: &str, cli_options: &str) -> Result<Chosen> {
        let searched = self.search(spec);
        let spec = searched.as_deref().and_then(Path::to_str).unwrap_or(spec);
        let cli = !cli_options.trim().is_empty();
        let (style, manifest, library, options, mut betas, mut acting) = if spec.ends_with(".ron") {
            let p = StylePreset::load(Path::new(spec))?;
            let (s, m, lib) = self.preset_plugin(&p)?;
            if let (Some(m), false) = (&m, cli) {
                check_declared(m, &p.options, Some(&p))?;
            }
            (s, m, lib, p.options, p.betas, p.acting)
        } else {
            let (s, m, lib) = self.plugin(spec, Path::new(""))?;
            (s, m, lib, String::new(), BTreeMap::new(), BTreeMap::new())
        };
        if let (Some(m), true) = (&manifest, cli) {
            check_declared(m, cli_options, None)?;
        }
        let mut all = style.beta_overrides();
        all.append(&mut betas);
        let mut gains = style.acting();
        gains.append(&mut acting);
        let options = if cli_options.trim().is_empty() {
            options
        } else {
            cli_options.to_string()
        };
        Ok(Chosen {
            style,
            options,
            betas: all,
            acting: gains,
            manifest,
            library,
        })
    }

    /// A style spec that is neither a file nor a folder here, looked up along the search path
    /// ([`crate::assets`]): `NAME` or `NAME.ron` a preset, `NAME` or `plugins/NAME` a plugin
    /// folder (builtin names are left to [`Plugins::plugin`]).
    pub fn search(&self, spec: &str) -> Option<PathBuf> {
        let path = Path::new(spec);
        if path.is_file() || Manifest::is_plugin_dir(path) {
            return None;
        }
        if spec.ends_with(".ron") {
            return crate::assets::find_preset(spec);
        }
        let name = spec
            .strip_prefix("plugins/")
            .unwrap_or(spec)
            .trim_end_matches(['/', '\\']);
        if self.builtin(name).is_some() {
            return None;
        }
        if name == spec {
            if let Some(p) = crate::assets::find_preset(name) {
                return Some(p);
            }
        }
        crate::assets::find_plugin(name)
    }

    /// The plugin a preset names: a folder relative to the preset, else to the working
    /// directory, else a builtin name. Errors point at the preset's `plugin` line.
    pub fn preset_plugin(&self, p: &StylePreset) -> Result<Found> {
        let here = p.path.parent().unwrap_or(Path::new(""));
        let base = if Manifest::is_plugin_dir(&here.join(&p.plugin)) {
            here
        } else {
            Path::new("")
        };
        self.plugin(&p.plugin, base).map_err(|e| match e {
            Error::Invalid { message, hint } => Error::parse_hint(
                &p.path,
                p.plugin_line,
                message.replacen("unknown style", "unknown plugin", 1),
                hint.unwrap_or_default(),
            ),
            other => other,
        })
    }
}

/// Checks `options` against the parameters `m` declares (nothing when it declares none).
fn check_declared(m: &Manifest, options: &str, preset: Option<&StylePreset>) -> Result<()> {
    if m.parameters.is_empty() {
        return Ok(());
    }
    let Some((offset, message, hint)) = manifest::check_options(&m.parameters, options)
        .into_iter()
        .next()
    else {
        return Ok(());
    };
    let message = format!("plugin `{}`: {message}", m.name);
    let hint = format!(
        "{hint} (the parameters are declared in {})",
        m.path().display()
    );
    Err(match preset {
        Some(p) if p.options_line > 0 => {
            Error::parse_hint(&p.path, p.options_line + offset, message, hint)
        }
        Some(p) => Error::parse_hint(&p.path, None, message, hint),
        None => Error::invalid(message, hint),
    })
}

/// Every plugin folder (a subfolder with a `plugin.ron`) under `root`, sorted by folder; a
/// broken manifest is returned as its error.
pub fn scan(root: &Path) -> Vec<Result<Manifest>> {
    let Ok(rd) = std::fs::read_dir(root) else {
        return Vec::new();
    };
    let mut dirs: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| Manifest::is_plugin_dir(p))
        .collect();
    dirs.sort();
    dirs.iter().map(|d| Manifest::load(d)).collect()
}
