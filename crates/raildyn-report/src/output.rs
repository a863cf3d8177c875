//! Numbers as CSV writes them, terminal tables, and files written atomically.

use crate::UsageError;
use std::io::Write;
use std::path::Path;

/// A number as CSV writes it: the shortest decimal that reads back to the same `f64` (`0.4498`,
/// `1e-300`), zero as `0` whatever its sign, and nothing for a missing (non-finite) value.
#[derive(Debug, Clone, Copy)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        if x == 0.0 {
            f.write_str("0")
        } else {
            match serde_json::Number::from_f64(x) {
                Some(n) => write!(f, "{n}"),
                None => Ok(()),
            }
        }
    }
}

/// Writes `text` to `path` atomically (a temporary file in the same folder, then a rename), or
/// to stdout when `path` is `None`.
pub fn emit(text: &str, path: Option<&Path>) -> anyhow::Result<()> {
    emit_bytes(text.as_bytes(), path)
}

/// [`emit`] of bytes (a binary format's).
pub fn emit_bytes(bytes: &[u8], path: Option<&Path>) -> anyhow::Result<()> {
    let Some(path) = path else {
        let mut out = std::io::stdout().lock();
        // A closed pipe (`| head`) is not an error worth reporting.
        if let Err(e) = out.write_all(bytes).and_then(|_| out.flush()) {
            if e.kind() != std::io::ErrorKind::BrokenPipe {
                return Err(e.into());
            }
        }
        return Ok(());
    };
    write_atomically(path, |w| {
        w.write_all(bytes).map_err(|e| write_failure(path, &e))
    })
}

/// A write that failed (a full disk, a permission, an I/O error): a failure of the run, exit
/// status 1, not a usage error.
pub fn write_failure(path: &Path, e: &dyn std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("{}: cannot write: {e}", path.display())
}

/// Where `--out PATH` writes: the end of its chain of symlinks (a link is written through, not
/// replaced), which must be a regular file or not exist yet; a directory, device, FIFO or socket
/// is refused.
fn destination(path: &Path) -> anyhow::Result<std::path::PathBuf> {
    let mut target = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&target) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(target),
            Err(e) => {
                return Err(write_failure(path, &e));
            }
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&target).map_err(|e| {
                    UsageError(format!("{}: cannot follow the link: {e}", path.display()))
                })?;
                target = match target.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            Ok(m) if m.is_file() => return Ok(target),
            Ok(m) => {
                let what = if m.is_dir() {
                    "a directory"
                } else {
                    "a device, FIFO or socket"
                };
                return Err(UsageError(format!(
                    "{}: is {what}; --out writes a regular file",
                    path.display()
                ))
                .into());
            }
        }
    }
    Err(UsageError(format!(
        "{}: too many levels of symbolic links",
        path.display()
    ))
    .into())
}

/// Writes through `f` into a temporary file next to the destination (`path`, or the file a
/// symlink at `path` leads to), then renames it over the destination, keeping an existing
/// file's permissions.
pub fn write_atomically(
    path: &Path,
    f: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let target = destination(path)?;
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = target
        .file_name()
        .ok_or_else(|| UsageError(format!("{}: not a file name", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    // Removed on a failure, or by a signal, whatever happens to this write.
    let _pending = crate::cleanup::Pending::new(&tmp);
    let result = (|| -> anyhow::Result<()> {
        let file = std::fs::File::create(&tmp).map_err(|e| write_failure(path, &e))?;
        let mut w = std::io::BufWriter::new(file);
        f(&mut w)?;
        let cannot = |e: std::io::Error| write_failure(path, &e);
        w.flush().map_err(cannot)?;
        w.get_ref().sync_all().map_err(cannot)?;
        drop(w);
        if let Ok(m) = std::fs::metadata(&target) {
            let _ = std::fs::set_permissions(&tmp, m.permissions());
        }
        std::fs::rename(&tmp, &target).map_err(|e| write_failure(path, &e))?;
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// A fixed-width text table.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column headings.
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row. A cell that rounds to a negative zero ("-0.0000") is shown unsigned.
    pub fn row(&mut self, mut cells: Vec<String>) {
        for c in &mut cells {
            if c.len() > 1 && c.starts_with('-') && c[1..].chars().all(|ch| ch == '0' || ch == '.')
            {
                c.remove(0);
            }
        }
        self.rows.push(cells);
    }

    /// Right-aligned columns separated by two spaces.
    pub fn render(&self) -> String {
        let n = self.header.len();
        let mut width = vec![0usize; n];
        for r in std::iter::once(&self.header).chain(&self.rows) {
            for (w, c) in width.iter_mut().zip(r) {
                *w = (*w).max(c.chars().count());
            }
        }
        let mut s = String::new();
        for r in std::iter::once(&self.header).chain(&self.rows) {
            let line: Vec<String> = r
                .iter()
                .zip(&width)
                .map(|(c, w)| format!("{c:>w$}", w = *w))
                .collect();
            s.push_str(line.join("  ").trim_end());
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::{Num, Table};

    #[test]
    fn negative_zero_cells_lose_their_sign() {
        let mut t = Table::new(&["a", "b", "c"]);
        t.row(vec!["-0.0000".into(), "-0.0001".into(), "-".into()]);
        let r = t.render();
        assert!(!r.contains("-0.0000") && r.contains("-0.0001"), "{r}");
    }

    #[test]
    fn csv_numbers_are_the_shortest_that_read_back() {
        assert_eq!(Num(0.4498).to_string(), "0.4498");
        assert_eq!(Num(-0.0).to_string(), "0");
        assert_eq!(Num(1e-300).to_string(), "1e-300");
        assert_eq!(Num(f64::NAN).to_string(), "");
        for x in [0.1 + 0.2, 1.0 / 3.0, -2.5e-7, 123456789.0, 6.02e23] {
            assert_eq!(Num(x).to_string().parse::<f64>().unwrap(), x);
        }
    }
}
