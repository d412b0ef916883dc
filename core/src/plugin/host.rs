//! The host side of the plugin C ABI ([`facetoon_sdk::abi`]): loading a plugin library,
//! the handshake, calling it, and turning everything that can go wrong into an error that
//! names the plugin.
//!
//! Lifetime rule: a loaded library is **never unloaded** (it is kept in a process-wide list).
//! Styles, scenes and errors never borrow from plugin memory anyway (every buffer is copied,
//! decoded and freed by the plugin during the call), so nothing can outlive its code.
//!
//! Reloading: a library is loaded from a copy with a fresh file name (removed again at once on
//! Unix), because the OS loader returns the already-loaded image for a path it has seen, and
//! a mapped library overwritten in place would crash the program. Loading the same unchanged
//! file again reuses the loaded copy; a file changed on disk (modification time or size, e.g.
//! rebuilt during `render --watch`) is loaded anew, while styles from the old copy keep working.
//!
//! This is the one module of facetoon-core with `unsafe` code for plugins; each block says why
//! it is sound.

#![allow(unsafe_code)]

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::SystemTime;

use facetoon_sdk::abi::{self, wire, Buffer, PluginV1, Status};

use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::scheme::Component;
use crate::style::{Style, StyleInput};

use super::manifest::Manifest;

/// One loaded library and its checked function table.
struct Loaded {
    /// Kept so the code stays mapped; never dropped (see the module docs).
    _lib: libloading::Library,
    table: *const PluginV1,
    info: wire::Info,
}

// SAFETY: `table` points at an immutable `'static` table inside a library that is never
// unloaded; the plugin functions are required by the ABI to be callable from any thread (the
// SDK's implementation only reads a `OnceLock`ed, `Sync` style).
unsafe impl Send for Loaded {}
// SAFETY: as above.
unsafe impl Sync for Loaded {}

/// Loaded libraries by path, with the file's modification time and size when loaded.
type Cache = HashMap<PathBuf, (Option<SystemTime>, u64, Arc<Loaded>)>;

/// The cache, every library ever loaded (kept, never unloaded), and a counter for copy names.
type Registry = (Cache, Vec<Arc<Loaded>>, u64);

fn cache() -> &'static Mutex<Registry> {
    static C: std::sync::OnceLock<Mutex<Registry>> = std::sync::OnceLock::new();
    C.get_or_init(|| Mutex::new((HashMap::new(), Vec::new(), 0)))
}

/// A style implemented by a dynamically loaded plugin.
pub struct DynamicStyle {
    loaded: Arc<Loaded>,
    /// `plugin `name` (folder)`, for messages.
    label: String,
    limits: wire::Limits,
}

impl std::fmt::Debug for DynamicStyle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "DynamicStyle({})", self.label)
    }
}

fn plugin_error(manifest: &Manifest, message: String, hint: impl Into<String>) -> Error {
    Error::invalid(
        format!(
            "plugin `{}` ({}): {message}",
            manifest.name,
            manifest.dir.display()
        ),
        hint,
    )
}

/// What kind of file `path` is, by its first bytes: `Ok(())` for a library of this OS,
/// otherwise what it is instead.
fn sniff(path: &Path) -> std::result::Result<(), String> {
    use std::io::Read;
    let mut head = [0u8; 4];
    let n = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .map_err(|e| format!("cannot read it: {e}"))?;
    let head = &head[..n];
    let kind = if head.starts_with(b"\x7fELF") {
        "linux"
    } else if head.starts_with(b"MZ") {
        "windows"
    } else if matches!(
        head,
        [0xcf, 0xfa, 0xed, 0xfe] | [0xce, 0xfa, 0xed, 0xfe] | [0xca, 0xfe, 0xba, 0xbe]
    ) {
        "macos"
    } else {
        return Err("it is not a shared library (no ELF, Mach-O or PE header)".to_string());
    };
    let os = std::env::consts::OS;
    let this = match os {
        "macos" | "ios" => "macos",
        "windows" => "windows",
        _ => "linux",
    };
    if kind == this {
        Ok(())
    } else {
        Err(format!("it is a library for {kind}, and this is {os}"))
    }
}

/// Copies `path` to a fresh file name so the loader maps the new contents.
fn fresh_copy(path: &Path, counter: u64) -> std::io::Result<PathBuf> {
    let dir = std::env::temp_dir().join("facetoon-plugins");
    std::fs::create_dir_all(&dir)?;
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("plugin");
    let ext = path.extension().and_then(|s| s.to_str()).unwrap_or("so");
    let to = dir.join(format!("{stem}-{}-{counter}.{ext}", std::process::id()));
    std::fs::copy(path, &to)?;
    Ok(to)
}

impl DynamicStyle {
    /// Loads the library of `manifest` (which must have `library`), with the handshake.
    /// A library already loaded from the same path is reused unless the file changed since.
    pub fn load(manifest: &Manifest) -> Result<DynamicStyle> {
        let label = format!("plugin `{}` ({})", manifest.name, manifest.dir.display());
        if manifest.abi != abi::ABI_VERSION {
            return Err(plugin_error(
                manifest,
                format!(
                    "its manifest says ABI version {}, but this facetoon loads ABI version {}",
                    manifest.abi,
                    abi::ABI_VERSION
                ),
                "rebuild the plugin against the facetoon-sdk of this facetoon and set `abi` in plugin.ron",
            ));
        }
        let path = manifest
            .library_path()?
            .ok_or_else(|| plugin_error(manifest, "it is builtin".into(), ""))?;
        let meta = std::fs::metadata(&path).map_err(|_| {
            plugin_error(
                manifest,
                format!("its library {} does not exist", path.display()),
                format!(
                    "build it (`cargo build --release` in {}) or fix `library` in plugin.ron",
                    manifest.dir.display()
                ),
            )
        })?;
        sniff(&path).map_err(|m| {
            plugin_error(
                manifest,
                format!("cannot load {}: {m}", path.display()),
                "point `library` in plugin.ron at the library `cargo build --release` made for this OS",
            )
        })?;
        let stamp = (meta.modified().ok(), meta.len());
        let key = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());
        let mut guard = cache().lock().unwrap_or_else(|p| p.into_inner());
        let (map, keep, counter) = &mut *guard;
        if let Some((m, l, loaded)) = map.get(&key) {
            if (*m, *l) == stamp {
                return DynamicStyle::checked(loaded.clone(), manifest, label);
            }
        }
        // A changed (or first-seen) file is loaded from a copy with a fresh name: the loader
        // hands back the image already mapped for a path it has seen, and a library that is
        // overwritten in place while mapped would crash the program.
        *counter += 1;
        let copy = fresh_copy(&path, *counter).map_err(|e| {
            plugin_error(
                manifest,
                format!("cannot copy {} to load it: {e}", path.display()),
                "",
            )
        })?;
        let loaded = open(&copy, &path, manifest);
        if cfg!(unix) {
            // The mapping stays valid after the copy is removed.
            let _ = std::fs::remove_file(&copy);
        }
        let loaded = Arc::new(loaded?);
        keep.push(loaded.clone());
        map.insert(key, (stamp.0, stamp.1, loaded.clone()));
        DynamicStyle::checked(loaded, manifest, label)
    }

    fn checked(loaded: Arc<Loaded>, manifest: &Manifest, label: String) -> Result<DynamicStyle> {
        if loaded.info.name != manifest.name {
            return Err(plugin_error(
                manifest,
                format!(
                    "its library says it is the style `{}`, but plugin.ron names `{}`",
                    loaded.info.name, manifest.name
                ),
                "make `name` in plugin.ron equal the style's name()",
            ));
        }
        Ok(DynamicStyle {
            loaded,
            label,
            limits: wire::Limits::default(),
        })
    }

    /// Replaces the limits a returned scene must respect (tests use small ones).
    pub fn with_limits(mut self, limits: wire::Limits) -> DynamicStyle {
        self.limits = limits;
        self
    }

    fn table(&self) -> &PluginV1 {
        // SAFETY: checked non-null, versioned and sized in `open`; `'static` in a library that
        // is never unloaded.
        unsafe { &*self.loaded.table }
    }

    fn fail(&self, message: String) -> facetoon_sdk::Error {
        facetoon_sdk::Error::Style {
            style: self.loaded.info.name.clone(),
            message: format!("{message} ({})", self.label),
        }
    }
}

/// Calls a plugin function that fills a buffer, copies the bytes and frees the buffer with the
/// plugin's own `free`.
///
/// # Safety
/// `table` must be a checked table of a loaded library; `call` must call one of its functions.
unsafe fn call_with_buffer(
    table: &PluginV1,
    call: impl FnOnce(*mut Buffer) -> Status,
) -> (u32, Vec<u8>) {
    let mut out = Buffer::EMPTY;
    let status = call(&mut out) as u32;
    // SAFETY: the plugin filled `out` with a buffer it owns until we free it below.
    let bytes = unsafe { out.as_slice() }.to_vec();
    // SAFETY: `out` came from this plugin and is freed once, by the plugin.
    unsafe { (table.free)(out) };
    (status, bytes)
}

/// Opens a library (from `copy`, a fresh copy of `path`) and performs the handshake.
fn open(copy: &Path, path: &Path, manifest: &Manifest) -> Result<Loaded> {
    let hint_export =
        "a plugin's lib.rs ends with `facetoon_sdk::export_style!(MyStyle);` and its \
                       Cargo.toml has `crate-type = [\"cdylib\"]`";
    // SAFETY: loading a library runs its initialisers. That is the point of a plugin: the user
    // chose to run this code by naming its folder; the file was checked to be a library of this OS.
    let lib = unsafe { libloading::Library::new(copy) }.map_err(|e| {
        plugin_error(
            manifest,
            format!("cannot load {}: {e}", path.display()),
            hint_export,
        )
    })?;
    // SAFETY: the symbol's type is fixed by the ABI (`EntryFn`); if a library exports the
    // name with another type, that library breaks the ABI contract it claims by the name.
    let entry: abi::EntryFn = unsafe {
        match lib.get::<abi::EntryFn>(abi::ENTRY_SYMBOL) {
            Ok(f) => *f,
            Err(_) => {
                return Err(plugin_error(
                    manifest,
                    format!(
                    "{} has no entry symbol `facetoon_plugin_entry`: it is not a facetoon plugin",
                    path.display()
                ),
                    hint_export,
                ))
            }
        }
    };
    // SAFETY: calling the entry function as the ABI defines it (no arguments, no unwinding).
    let table = unsafe { entry() };
    if table.is_null() {
        return Err(plugin_error(
            manifest,
            "its entry returned nothing".into(),
            hint_export,
        ));
    }
    // Handshake: the version alone first, before any other field is trusted.
    // SAFETY: every ABI version starts with a `u32` version at offset 0 of a `'static` table.
    let version = unsafe { table.cast::<u32>().read() };
    if version != abi::ABI_VERSION {
        return Err(plugin_error(
            manifest,
            format!(
                "its library speaks ABI version {version}, but this facetoon loads ABI version {}",
                abi::ABI_VERSION
            ),
            "rebuild the plugin against the facetoon-sdk of this facetoon",
        ));
    }
    // SAFETY: a version-1 table starts with `abi_version: u32, size: u32, magic: u64`.
    let (size, magic) = unsafe {
        (
            table.cast::<u32>().add(1).read(),
            table.cast::<u8>().add(8).cast::<u64>().read_unaligned(),
        )
    };
    if magic != abi::MAGIC || size as usize != std::mem::size_of::<PluginV1>() {
        return Err(plugin_error(
            manifest,
            format!(
                "its function table does not match ABI version {} (size {size}, expected {})",
                abi::ABI_VERSION,
                std::mem::size_of::<PluginV1>()
            ),
            "rebuild the plugin against the facetoon-sdk of this facetoon",
        ));
    }
    // SAFETY: version, magic and size match this ABI: the table is a `PluginV1`.
    let t = unsafe { &*table };
    // SAFETY: `info` is a function of this checked table.
    let (status, bytes) = unsafe { call_with_buffer(t, |out| (t.info)(out)) };
    if status != Status::Ok as u32 {
        return Err(plugin_error(
            manifest,
            format!(
                "it failed to describe itself: {}",
                String::from_utf8_lossy(&bytes)
            ),
            "",
        ));
    }
    let info = wire::decode_info(&bytes)
        .map_err(|m| plugin_error(manifest, format!("its info is invalid: {m}"), ""))?;
    Ok(Loaded {
        _lib: lib,
        table,
        info,
    })
}

impl Style for DynamicStyle {
    fn name(&self) -> &str {
        &self.loaded.info.name
    }

    fn description(&self) -> &str {
        &self.loaded.info.description
    }

    fn render(&self, input: &StyleInput<'_>) -> facetoon_sdk::Result<Scene> {
        let bytes = wire::encode_input(input);
        let t = self.table();
        // SAFETY: `render` of a checked table; `bytes` lives across the call.
        let (status, out) =
            unsafe { call_with_buffer(t, |o| (t.render)(bytes.as_ptr(), bytes.len(), o)) };
        let text = || String::from_utf8_lossy(&out).into_owned();
        match status {
            s if s == Status::Ok as u32 => wire::decode_scene(&out, &self.limits)
                .map_err(|m| self.fail(format!("it returned an invalid scene: {m}"))),
            s if s == Status::Error as u32 => Err(self.fail(text())),
            s if s == Status::Panic as u32 => Err(self.fail(format!("it panicked: {}", text()))),
            s => Err(self.fail(format!("it returned an unknown status {s}"))),
        }
    }

    fn beta_overrides(&self) -> BTreeMap<Component, f64> {
        self.loaded.info.betas.clone()
    }

    fn acting(&self) -> BTreeMap<Component, f64> {
        self.loaded.info.acting.clone()
    }
}
