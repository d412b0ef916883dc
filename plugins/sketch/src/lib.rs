//! The `sketch` style plugin (in progress).
