//! The `ink` style as a dynamically loaded plugin: the same code facetoon links statically,
//! exported through the SDK's C ABI (a separate crate, so that the statically linked copy
//! does not export the entry symbol too).

facetoon_sdk::export_style!(facetoon_ink::style());
