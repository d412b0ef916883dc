//! Diagnostics of templates: the crate-wide compiler-style [`crate::diagnostic`] types.

pub use crate::diagnostic::{Diagnostic, Severity};
