//! Reading shader files and writing outputs: the one place glint opens a file, for the inputs
//! of the CLI and the build helper and for every `#include`d file, under one set of limits,
//! and for every file glint writes, whole or not at all.

use std::fmt;
use std::io::Read as _;
use std::path::Path;

/// A shader file, main or included, is at most this long.
pub const MAX_SOURCE_BYTES: u64 = 4 << 20;

/// All the files one program includes, together, are at most this long.
pub const MAX_INCLUDED_BYTES: u64 = 16 << 20;

/// One program includes at most this many distinct files.
pub const MAX_INCLUDED_FILES: usize = 256;

/// Why a shader file could not be read.
#[derive(Debug)]
pub enum ReadError {
    /// The operating system's error (no such file, permission, a symlink loop, ...).
    Io(std::io::Error),
    /// A directory, FIFO, socket or device: glint reads regular files only (a FIFO would block
    /// and a device like `/dev/zero` never ends).
    NotRegular(&'static str),
    /// Longer than [`MAX_SOURCE_BYTES`].
    TooLarge,
    /// UTF-16 text (a byte-order mark).
    Utf16,
    /// Not UTF-8: the offset of the first invalid byte.
    NotUtf8(usize),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::NotRegular(kind) => {
                write!(f, "is {kind}, not a regular file; glint reads shader source files only")
            }
            ReadError::TooLarge => write!(
                f,
                "file is over {MAX_SOURCE_BYTES} bytes; glint reads shader files of at most {MAX_SOURCE_BYTES} bytes"
            ),
            ReadError::Utf16 => {
                f.write_str("UTF-16 text; save the shader as UTF-8 (GLSL sources are ASCII)")
            }
            ReadError::NotUtf8(at) => write!(
                f,
                "not UTF-8 text (invalid byte at offset {at}); is this a shader source file?"
            ),
        }
    }
}

impl std::error::Error for ReadError {}

fn kind_of(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
    }
    if t.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// Reads the shader file at `path` (symlinks followed): refuses anything but a regular file
/// before opening it, and reads at most [`MAX_SOURCE_BYTES`] plus one byte whatever the file's
/// metadata says.
///
/// # Errors
/// [`ReadError`]: what is wrong with the file.
pub fn read_source(path: &Path) -> Result<String, ReadError> {
    let meta = std::fs::metadata(path).map_err(ReadError::Io)?;
    if !meta.is_file() {
        return Err(ReadError::NotRegular(kind_of(meta.file_type())));
    }
    let file = std::fs::File::open(path).map_err(ReadError::Io)?;
    let mut bytes = Vec::new();
    file.take(MAX_SOURCE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > MAX_SOURCE_BYTES {
        return Err(ReadError::TooLarge);
    }
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(ReadError::Utf16);
    }
    String::from_utf8(bytes).map_err(|e| ReadError::NotUtf8(e.utf8_error().valid_up_to()))
}

/// Writes `bytes` to `path` through a temporary file in the same directory, renamed over it:
/// a reader, or a parallel build writing the same file, sees the old file or a new one whole,
/// never part of one.
///
/// # Errors
/// The I/O error of the write or the rename (the temporary file is removed).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(
        ".{name}.{}.{}.tmp",
        std::process::id(),
        NEXT.fetch_add(1, Ordering::Relaxed)
    ));
    let done = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if done.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    done
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("glint-source-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp");
        d
    }

    #[test]
    fn refuses_what_is_not_a_regular_file() {
        let d = temp("kinds");
        assert!(matches!(
            read_source(&d),
            Err(ReadError::NotRegular("a directory"))
        ));
        #[cfg(unix)]
        {
            // /dev/zero through a symlink never ends; it must not be read at all.
            let link = d.join("zero.vert");
            std::os::unix::fs::symlink("/dev/zero", &link).expect("symlink");
            assert!(matches!(
                read_source(&link),
                Err(ReadError::NotRegular("a device"))
            ));
            let fifo = d.join("fifo.vert");
            let made = std::process::Command::new("mkfifo").arg(&fifo).status();
            if made.is_ok_and(|s| s.success()) {
                assert!(matches!(
                    read_source(&fifo),
                    Err(ReadError::NotRegular("a FIFO"))
                ));
            }
        }
    }

    #[test]
    fn reads_at_most_the_limit() {
        let d = temp("sizes");
        let at = d.join("at.vert");
        std::fs::write(&at, vec![b' '; MAX_SOURCE_BYTES as usize]).expect("write");
        assert!(read_source(&at).is_ok());
        let over = d.join("over.vert");
        std::fs::write(&over, vec![b' '; MAX_SOURCE_BYTES as usize + 1]).expect("write");
        assert!(matches!(read_source(&over), Err(ReadError::TooLarge)));
        let utf16 = d.join("u16.vert");
        std::fs::write(&utf16, [0xFF, 0xFE, b'#', 0]).expect("write");
        assert!(matches!(read_source(&utf16), Err(ReadError::Utf16)));
        let bad = d.join("bad.vert");
        std::fs::write(&bad, [b'a', 0xC3]).expect("write");
        assert!(matches!(read_source(&bad), Err(ReadError::NotUtf8(1))));
    }
}
