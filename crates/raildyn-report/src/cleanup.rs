//! Temporary files and folders of writes in progress: each is removed when its guard drops (a
//! failed write, a finished one whose file was renamed away), and all of them when the process
//! is stopped by a signal it can catch (SIGINT, SIGTERM, SIGHUP), so that an interrupted sweep
//! leaves no hidden `.NAME.PID.tmp` of tens of MB behind. The binary installs the handler
//! ([`remove_pending_on_signals`]); the Python package, which lets Python handle its signals,
//! does not, and keeps the guards.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The paths of the writes in progress.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// A temporary file or folder, removed (if it still exists) when the guard drops or the process
/// is stopped by a signal.
#[derive(Debug)]
pub struct Pending {
    path: PathBuf,
}

impl Pending {
    /// Registers `path` (not yet created, or just created).
    pub fn new(path: &Path) -> Self {
        if let Ok(mut p) = PENDING.lock() {
            p.push(path.to_path_buf());
        }
        Self {
            path: path.to_path_buf(),
        }
    }

    /// The registered path.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for Pending {
    fn drop(&mut self) {
        if let Ok(mut p) = PENDING.lock() {
            if let Some(i) = p.iter().rposition(|q| *q == self.path) {
                p.swap_remove(i);
            }
        }
        remove(&self.path);
    }
}

/// Removes a file or a folder with its contents; what is not there is not an error.
fn remove(path: &Path) {
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => {
            let _ = std::fs::remove_dir_all(path);
        }
        Ok(_) => {
            let _ = std::fs::remove_file(path);
        }
        Err(_) => {}
    }
}

/// On SIGINT, SIGTERM or SIGHUP: removes every pending path, then ends the process as that
/// signal's default action does (its exit status says which signal). Installed once, by the
/// binary.
#[cfg(unix)]
pub fn remove_pending_on_signals() -> std::io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
    std::thread::Builder::new()
        .name("raildyn-signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                // A poisoned lock still holds the paths.
                let pending = match PENDING.lock() {
                    Ok(p) => p.clone(),
                    Err(e) => e.into_inner().clone(),
                };
                for p in &pending {
                    remove(p);
                }
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        })?;
    Ok(())
}

/// Without Unix signals there is nothing to install.
#[cfg(not(unix))]
pub fn remove_pending_on_signals() -> std::io::Result<()> {
    Ok(())
}
