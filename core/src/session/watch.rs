//! Watching the files of a session: folders (recursively) and single files, each save
//! collected into one batch of changed paths.
//!
//! - Paths are watched and compared in canonical form ([`super::canonical`]): file watching
//!   reports events in the form a path was watched in, so a relative `templates` and the
//!   absolute form of the same folder must not be told apart.
//! - Files are watched through their folder (editors save by writing a temporary file and
//!   renaming it over the old one, which ends a watch on the file itself); only events naming
//!   them count.
//! - A watched folder replaced wholesale (moved away and recreated, as `git checkout` does) is
//!   followed: its parent is watched too, and when the folder reappears it is watched again.
//! - Events on ignored paths (the outputs) and on temporary files (`.tmp*`) do not count.
//! - One save is several events: after the first, events are collected until none came for
//!   [`Watch::quiet`], or for at most [`Watch::max_wait`] (so a stream of events cannot postpone
//!   the re-render for ever).

use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use notify::Watcher as _;

use super::canonical;
use crate::error::{Error, Result};

/// Default quiet time that ends a batch of events.
pub const QUIET: Duration = Duration::from_millis(25);
/// Default longest time a batch collects events.
pub const MAX_WAIT: Duration = Duration::from_millis(100);

/// A running watch (see the module documentation).
pub struct Watch {
    watcher: notify::RecommendedWatcher,
    rx: Receiver<notify::Result<notify::Event>>,
    dirs: Vec<PathBuf>,
    files: Vec<PathBuf>,
    ignore: Vec<PathBuf>,
    /// A batch ends after this long without a relevant event.
    pub quiet: Duration,
    /// A batch ends at the latest this long after its first event.
    pub max_wait: Duration,
}

fn werr(e: notify::Error) -> Error {
    Error::invalid_no_hint(format!("cannot watch files: {e}"))
}

impl Watch {
    /// Watches `paths` (folders recursively, files through their folder), ignoring events on
    /// `ignore` (e.g. the outputs).
    pub fn new(paths: &[PathBuf], ignore: &[PathBuf]) -> Result<Watch> {
        let (tx, rx) = std::sync::mpsc::channel::<notify::Result<notify::Event>>();
        let mut watcher = notify::recommended_watcher(tx).map_err(werr)?;
        let (mut dirs, mut files) = (Vec::new(), Vec::new());
        for p in paths {
            let c = canonical(p);
            if c.is_dir() {
                watcher
                    .watch(&c, notify::RecursiveMode::Recursive)
                    .map_err(|e| watch_err(p, e))?;
                if let Some(parent) = c.parent() {
                    let _ = watcher.watch(parent, notify::RecursiveMode::NonRecursive);
                }
                dirs.push(c);
            } else {
                let parent = c.parent().unwrap_or(Path::new("/")).to_path_buf();
                watcher
                    .watch(&parent, notify::RecursiveMode::NonRecursive)
                    .map_err(|e| watch_err(&parent, e))?;
                files.push(c);
            }
        }
        Ok(Watch {
            watcher,
            rx,
            dirs,
            files,
            ignore: ignore.iter().map(|p| canonical(p)).collect(),
            quiet: QUIET,
            max_wait: MAX_WAIT,
        })
    }

    /// The watched folders and files, canonical.
    pub fn watched(&self) -> impl Iterator<Item = &PathBuf> {
        self.dirs.iter().chain(&self.files)
    }

    fn relevant(&self, p: &Path) -> bool {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        !name.starts_with(".tmp")
            && !self.ignore.iter().any(|i| i == p)
            && (self.files.iter().any(|f| f == p) || self.dirs.iter().any(|d| p.starts_with(d)))
    }

    /// The relevant paths of an event (none for reads and for errors).
    fn paths_of(&self, ev: notify::Result<notify::Event>) -> Vec<PathBuf> {
        match ev {
            Ok(ev) if !ev.kind.is_access() => {
                ev.paths.into_iter().filter(|p| self.relevant(p)).collect()
            }
            _ => Vec::new(),
        }
    }

    /// Blocks until files change, then returns the batch of changed paths (canonical, sorted,
    /// without repeats). `None` when the watch ended.
    pub fn next_batch(&mut self) -> Option<Vec<PathBuf>> {
        let mut batch = Vec::new();
        while batch.is_empty() {
            let ev = self.rx.recv().ok()?;
            batch = self.paths_of(ev);
        }
        let t0 = Instant::now();
        loop {
            let left = self.max_wait.saturating_sub(t0.elapsed());
            if left.is_zero() {
                break;
            }
            match self.rx.recv_timeout(self.quiet.min(left)) {
                Ok(ev) => batch.extend(self.paths_of(ev)),
                Err(RecvTimeoutError::Timeout) => break,
                Err(RecvTimeoutError::Disconnected) => break,
            }
        }
        batch.sort();
        batch.dedup();
        // Follow folders that were replaced: watch whatever is at their path now.
        for d in &self.dirs {
            if batch.iter().any(|p| p == d) {
                let _ = self.watcher.unwatch(d);
                if d.is_dir() {
                    let _ = self.watcher.watch(d, notify::RecursiveMode::Recursive);
                }
            }
        }
        Some(batch)
    }
}

fn watch_err(p: &Path, e: notify::Error) -> Error {
    Error::invalid_no_hint(format!("cannot watch files: {}: {e}", p.display()))
}
