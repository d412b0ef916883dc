//! The `cartoon` style plugin (in progress).
