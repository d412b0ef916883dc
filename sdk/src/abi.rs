//! The versioned C ABI between facetoon (the host) and a style plugin built as a `cdylib`.
//!
//! This module is the one place in the SDK where `unsafe` code is allowed; every `unsafe`
//! block says why it is sound. A plugin author never touches it: [`export_style!`] writes the
//! plugin side, and facetoon-core's `plugin` module is the host side.
//!
//! ## The contract (ABI version [`ABI_VERSION`])
//!
//! 1. The library exports one symbol, [`ENTRY_SYMBOL`] (`facetoon_plugin_entry`), an
//!    `extern "C" fn() -> *const PluginV1` returning a pointer to a `'static` [`PluginV1`].
//! 2. **Handshake before anything else is called:** the host reads the first field,
//!    `abi_version: u32`, alone and refuses any other value than its own; then it checks
//!    `magic` ([`MAGIC`]) and `size` (`size_of::<PluginV1>()` as the plugin was compiled), so a
//!    layout change is caught even when someone forgot to bump the version.
//! 3. **Data crosses as compact serialised buffers** (little-endian, see [`wire`]), never as Rust
//!    structs: the host encodes the frame's [`StyleInput`], the plugin decodes it, renders, and
//!    encodes the [`Scene`]; the host decodes and validates it (finite coordinates, sane sizes,
//!    bounded counts). The whole boundary costs a few per cent of a frame (measured in
//!    `core/benches/plugin_boundary.rs`; numbers and the comparison with `#[repr(C)]` views in
//!    `plugins/README.md`).
//! 4. **Memory is freed by the side that allocated it:** every [`Buffer`] the plugin returns is
//!    released by calling the plugin's own `free` function; the host's input buffer is only
//!    borrowed by the plugin for the duration of the call.
//! 5. **No unwinding across the boundary:** every plugin function runs under
//!    [`std::panic::catch_unwind`]; a panic becomes [`Status::Panic`] with its message.
//! 6. The host never unloads a library while anything from it is alive (in practice it never
//!    unloads plugin libraries at all, and reloads a rebuilt one under a fresh file name).

#![allow(unsafe_code)]

pub mod wire;

use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::style::{Style, StyleInput};

/// The ABI version this SDK speaks. Bumped on any change of [`PluginV1`] or of [`wire`].
pub const ABI_VERSION: u32 = 1;

/// First field after the version: `b"FACETOON"` as a little-endian `u64`.
pub const MAGIC: u64 = u64::from_le_bytes(*b"FACETOON");

/// The name of the one exported entry symbol (NUL-terminated for the loader).
pub const ENTRY_SYMBOL: &[u8] = b"facetoon_plugin_entry\0";

/// The signature of the entry symbol.
pub type EntryFn = unsafe extern "C" fn() -> *const PluginV1;

/// What a plugin function returns.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Success: the output buffer holds the result.
    Ok = 0,
    /// The style returned an error: the output buffer holds its UTF-8 message.
    Error = 1,
    /// The plugin panicked: the output buffer holds the panic message (UTF-8).
    Panic = 2,
}

/// A byte buffer allocated by the plugin and released by the plugin's `free`.
#[repr(C)]
#[derive(Debug)]
pub struct Buffer {
    /// Start of the bytes (null for an empty buffer).
    pub ptr: *mut u8,
    /// Number of bytes.
    pub len: usize,
    /// Allocated capacity (needed to free it).
    pub cap: usize,
}

impl Buffer {
    /// An empty buffer (nothing to free).
    pub const EMPTY: Buffer = Buffer {
        ptr: std::ptr::null_mut(),
        len: 0,
        cap: 0,
    };

    /// Hands a vector's allocation over to the other side.
    pub fn from_vec(v: Vec<u8>) -> Buffer {
        let mut v = std::mem::ManuallyDrop::new(v);
        Buffer {
            ptr: v.as_mut_ptr(),
            len: v.len(),
            cap: v.capacity(),
        }
    }

    /// The bytes, borrowed.
    ///
    /// # Safety
    /// `ptr` must point at `len` initialised bytes that stay alive while the slice is used
    /// (true for a buffer returned by a plugin until it is passed to its `free`).
    pub unsafe fn as_slice(&self) -> &[u8] {
        if self.ptr.is_null() || self.len == 0 {
            &[]
        } else {
            // SAFETY: the caller guarantees `ptr..ptr+len` is a live allocation.
            unsafe { std::slice::from_raw_parts(self.ptr, self.len) }
        }
    }
}

/// The plugin's function table (ABI version 1). Field order is part of the ABI.
#[repr(C)]
pub struct PluginV1 {
    /// Must be [`ABI_VERSION`]; read alone, before any other field.
    pub abi_version: u32,
    /// `size_of::<PluginV1>()` in the plugin (a layout check).
    pub size: u32,
    /// Must be [`MAGIC`].
    pub magic: u64,
    /// Writes the style's info ([`wire::encode_info`]: name, description, β overrides).
    pub info: unsafe extern "C" fn(out: *mut Buffer) -> Status,
    /// Renders one frame: `input` is a [`wire::encode_input`] buffer; on [`Status::Ok`] `out`
    /// is a [`wire::encode_scene`] buffer, otherwise a UTF-8 message.
    pub render: unsafe extern "C" fn(input: *const u8, len: usize, out: *mut Buffer) -> Status,
    /// Frees a buffer this plugin returned.
    pub free: unsafe extern "C" fn(buf: Buffer),
}

/// Exports a style from a `cdylib` crate: `facetoon_sdk::export_style!(MyStyle)` where the
/// expression builds the style (it is evaluated once, on first use).
///
/// Use it only in a crate that facetoon loads dynamically (`crate-type = ["cdylib"]`); two
/// statically linked crates exporting the same symbol would clash.
#[macro_export]
macro_rules! export_style {
    ($style:expr) => {
        #[doc(hidden)]
        fn __facetoon_style() -> &'static dyn $crate::Style {
            static STYLE: ::std::sync::OnceLock<::std::boxed::Box<dyn $crate::Style>> =
                ::std::sync::OnceLock::new();
            STYLE
                .get_or_init(|| ::std::boxed::Box::new($style))
                .as_ref()
        }

        #[doc(hidden)]
        unsafe extern "C" fn __facetoon_info(out: *mut $crate::abi::Buffer) -> $crate::abi::Status {
            // SAFETY: the host passes a valid, writable `Buffer`.
            unsafe { $crate::abi::plugin_info(__facetoon_style, out) }
        }

        #[doc(hidden)]
        unsafe extern "C" fn __facetoon_render(
            input: *const u8,
            len: usize,
            out: *mut $crate::abi::Buffer,
        ) -> $crate::abi::Status {
            // SAFETY: the host passes `len` readable bytes and a valid, writable `Buffer`.
            unsafe { $crate::abi::plugin_render(__facetoon_style, input, len, out) }
        }

        #[doc(hidden)]
        static __FACETOON_PLUGIN: $crate::abi::PluginV1 = $crate::abi::PluginV1 {
            abi_version: $crate::abi::ABI_VERSION,
            size: ::std::mem::size_of::<$crate::abi::PluginV1>() as u32,
            magic: $crate::abi::MAGIC,
            info: __facetoon_info,
            render: __facetoon_render,
            free: $crate::abi::plugin_free,
        };

        /// The plugin's entry point (see `facetoon_sdk::abi`).
        #[no_mangle]
        pub extern "C" fn facetoon_plugin_entry() -> *const $crate::abi::PluginV1 {
            &__FACETOON_PLUGIN
        }
    };
}

/// The text of a panic payload.
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}

thread_local! {
    /// Where the last panic on this thread happened (set by the plugin's panic hook).
    static PANIC_AT: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Inside a plugin library (which has its own copy of `std`, so this does not touch the
/// host): replaces the default panic hook, which prints to the user's terminal, with one that
/// records where the panic happened; the message goes back to the host as an error.
fn quiet_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let at = info
                .location()
                .map(|l| format!("{}:{}", l.file(), l.line()));
            PANIC_AT.with(|p| *p.borrow_mut() = at);
        }))
    });
}

/// Runs `f` with panics caught, writing its bytes (or the error / panic text) to `out`.
///
/// # Safety
/// `out` must be valid for writes.
unsafe fn respond(out: *mut Buffer, f: impl FnOnce() -> Result<Vec<u8>>) -> Status {
    let (status, bytes) = match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(b)) => (Status::Ok, b),
        Ok(Err(Error::Style { message, .. })) => (Status::Error, message.into_bytes()),
        Ok(Err(e)) => (Status::Error, e.to_string().into_bytes()),
        Err(p) => {
            let at = PANIC_AT.with(|a| a.borrow_mut().take());
            let mut m = panic_message(p.as_ref());
            if let Some(at) = at {
                m.push_str(&format!(" (at {at})"));
            }
            (Status::Panic, m.into_bytes())
        }
    };
    if out.is_null() {
        return status;
    }
    // SAFETY: `out` is non-null and valid for writes (caller's contract).
    unsafe { out.write(Buffer::from_vec(bytes)) };
    status
}

/// Plugin side of `info` (called by [`export_style!`]'s code).
///
/// # Safety
/// `out` must be valid for writes.
#[doc(hidden)]
pub unsafe fn plugin_info(style: fn() -> &'static dyn Style, out: *mut Buffer) -> Status {
    quiet_panics();
    // SAFETY: forwarded contract.
    unsafe { respond(out, || Ok(wire::encode_info(style()))) }
}

/// Plugin side of `render` (called by [`export_style!`]'s code).
///
/// # Safety
/// `input` must point at `len` readable bytes; `out` must be valid for writes.
#[doc(hidden)]
pub unsafe fn plugin_render(
    style: fn() -> &'static dyn Style,
    input: *const u8,
    len: usize,
    out: *mut Buffer,
) -> Status {
    let bytes: &[u8] = if input.is_null() || len == 0 {
        &[]
    } else {
        // SAFETY: the host guarantees `len` readable bytes at `input` for this call.
        unsafe { std::slice::from_raw_parts(input, len) }
    };
    // SAFETY: forwarded contract.
    unsafe {
        respond(out, || {
            let style = style();
            let frame = wire::decode_input(bytes).map_err(|m| Error::Style {
                style: style.name().to_string(),
                message: format!("cannot read the frame facetoon sent: {m}"),
            })?;
            let scene = style.render(&frame.as_input())?;
            Ok(wire::encode_scene(&scene))
        })
    }
}

/// Plugin side of `free`: releases a buffer made by [`Buffer::from_vec`] in this library.
///
/// # Safety
/// `buf` must come from this library's [`Buffer::from_vec`] and be freed once.
#[doc(hidden)]
pub unsafe extern "C" fn plugin_free(buf: Buffer) {
    if !buf.ptr.is_null() {
        // SAFETY: `buf` was made from a `Vec<u8>` by `Buffer::from_vec` in this library.
        drop(unsafe { Vec::from_raw_parts(buf.ptr, buf.len, buf.cap) });
    }
}

/// Renders through the serialised boundary without a library: encode the input, decode it,
/// render, encode the scene, decode it. What a dynamically loaded style does, minus the
/// function-pointer call; used by tests and the boundary benchmark.
pub fn render_through_wire(style: &dyn Style, input: &StyleInput<'_>) -> Result<Scene> {
    let bytes = wire::encode_input(input);
    let frame = wire::decode_input(&bytes).map_err(Error::invalid_no_hint)?;
    let scene = style.render(&frame.as_input())?;
    let out = wire::encode_scene(&scene);
    wire::decode_scene(&out, &wire::Limits::default()).map_err(Error::invalid_no_hint)
}
