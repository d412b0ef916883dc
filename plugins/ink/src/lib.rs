//! The `ink` style plugin (in progress).
