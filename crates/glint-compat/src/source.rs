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
    /// Neither UTF-8 nor 8-bit text (a NUL or another control character where the UTF-8 is
    /// invalid): the offset of the first invalid byte.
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
                "not text (invalid UTF-8 at offset {at}, and control characters no 8-bit text has); is this a shader source file?"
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
    // Room for the whole file and the read that finds its end: two reads, not a dozen.
    let expected = meta.len().min(MAX_SOURCE_BYTES) as usize + 1;
    let mut bytes = Vec::with_capacity(expected);
    file.take(MAX_SOURCE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > MAX_SOURCE_BYTES {
        return Err(ReadError::TooLarge);
    }
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(ReadError::Utf16);
    }
    String::from_utf8(bytes).or_else(|e| {
        let at = e.utf8_error().valid_up_to();
        eight_bit_text(&e.into_bytes()).ok_or(ReadError::NotUtf8(at))
    })
}

/// Text that is not UTF-8, read as ISO 8859-1 (each byte the character of that number), as
/// editors that save Latin-1 or Windows-1252 wrote it: GLSL's character set is ASCII, and
/// characters outside it may stand in comments (where they are read past) and nowhere else
/// (where the lexer names them). `None` for bytes no such text holds: a NUL, or a control
/// character other than tab, line feed, vertical tab, form feed and carriage return.
fn eight_bit_text(bytes: &[u8]) -> Option<String> {
    let text_byte = |b: u8| b >= 0x20 || matches!(b, b'\t' | b'\n' | 0x0B | 0x0C | b'\r');
    bytes
        .iter()
        .all(|&b| text_byte(b) && b != 0x7F)
        .then(|| bytes.iter().map(|&b| char::from(b)).collect())
}

/// Writes `bytes` to `path` as [`replace_atomic`] does, unless a regular file there already
/// holds exactly `bytes`: then only its modification time moves on, as a rewrite would move
/// it (for make and other tools that compare times). Replacing a file costs far more than
/// compiling a small shader on some file systems (ext4 writes the new file's blocks out at a
/// rename over an old one, and frees, on a `discard` mount, the old one's), and a rebuild
/// mostly writes what is already there.
///
/// # Errors
/// The I/O error of the write or the rename (the temporary file is removed).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if holds(path, bytes) {
        let touched = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|f| f.set_modified(std::time::SystemTime::now()));
        if touched.is_ok() {
            return Ok(());
        }
    }
    replace_atomic(path, bytes)
}

/// Writes `bytes` to `path` through a temporary file in the same directory, renamed over it:
/// a reader, or a parallel build writing the same file, sees the old file or a new one whole,
/// never part of one.
///
/// # Errors
/// The I/O error of the write or the rename (the temporary file is removed).
pub fn replace_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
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

/// Whether `path` is a regular file (not a link) whose contents are `bytes`: what
/// [`write_atomic`] does not replace, and what glint-build does not write at all.
pub fn holds(path: &Path, bytes: &[u8]) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.is_file() && m.len() == bytes.len() as u64)
        && std::fs::read(path).is_ok_and(|old| old == bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unchanged_output_is_touched_not_replaced() {
        let d = temp("unchanged");
        let out = d.join("a.spv");
        write_atomic(&out, b"first").expect("write");
        let old = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
        std::fs::File::options()
            .write(true)
            .open(&out)
            .and_then(|f| f.set_modified(old))
            .expect("set time");
        #[cfg(unix)]
        let inode = |p: &Path| std::os::unix::fs::MetadataExt::ino(&std::fs::metadata(p).unwrap());
        #[cfg(unix)]
        let before = inode(&out);
        write_atomic(&out, b"first").expect("same bytes");
        let meta = std::fs::metadata(&out).expect("meta");
        assert!(meta.modified().expect("mtime") > old + std::time::Duration::from_secs(1800));
        #[cfg(unix)]
        assert_eq!(inode(&out), before, "the same bytes replaced the file");
        write_atomic(&out, b"other").expect("new bytes");
        assert_eq!(std::fs::read(&out).expect("read"), b"other");
        #[cfg(unix)]
        assert_ne!(inode(&out), before, "new bytes were written in place");
        // No temporary file is left behind.
        assert_eq!(std::fs::read_dir(&d).expect("dir").count(), 1);
        // A link to a file with the same bytes is replaced by a file, as before.
        #[cfg(unix)]
        {
            let link = d.join("link.spv");
            std::os::unix::fs::symlink(&out, &link).expect("symlink");
            write_atomic(&link, b"other").expect("through the link");
            assert!(std::fs::symlink_metadata(&link).expect("meta").is_file());
        }
    }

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
        std::fs::write(&bad, [b'a', 0xC3, 0]).expect("write");
        assert!(matches!(read_source(&bad), Err(ReadError::NotUtf8(1))));
        // ISO 8859-1 text: each byte its character.
        let latin1 = d.join("latin1.vert");
        std::fs::write(&latin1, b"// caf\xe9\nvoid main() {}\n").expect("write");
        assert_eq!(
            read_source(&latin1).expect("8-bit text"),
            "// caf\u{e9}\nvoid main() {}\n"
        );
    }
}
