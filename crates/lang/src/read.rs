//! Reading an input file: regular files only, up to a size limit, so that a
//! device, a FIFO or a huge file is refused at once instead of read forever.

use std::fmt;
use std::io::Read;
use std::path::Path;

/// Files larger than this are refused unread: skill and world files are text written by people.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

/// Why an input file was not read.
#[derive(Debug)]
pub enum ReadError {
    /// The file could not be opened or read.
    Io(std::io::Error),
    /// The path is a directory.
    Directory,
    /// The path is a device, a FIFO or a socket: reading it may never end.
    NotRegular,
    /// The file is larger than the limit.
    TooLarge {
        /// Its size, or the bytes read before the limit stopped the read.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => e.fmt(f),
            ReadError::Directory => f.write_str("it is a directory"),
            ReadError::NotRegular => {
                f.write_str("it is not a regular file (a device, a FIFO or a socket)")
            }
            ReadError::TooLarge { bytes, limit } if limit % (1 << 20) == 0 => write!(
                f,
                "it has {bytes} bytes, more than the {} MiB an input file may have (`--max-file-size`)",
                limit >> 20
            ),
            ReadError::TooLarge { bytes, limit } => write!(
                f,
                "it has {bytes} bytes, more than the {limit} bytes an input file may have (`--max-file-size`)"
            ),
        }
    }
}

impl std::error::Error for ReadError {}

/// Reads a regular file of at most `limit` bytes.
pub fn read_file(path: &Path, limit: u64) -> Result<Vec<u8>, ReadError> {
    // Looked at before opening: opening a FIFO blocks until someone writes to it.
    let kind = |meta: &std::fs::Metadata| {
        if meta.is_dir() {
            Err(ReadError::Directory)
        } else if meta.is_file() {
            Ok(())
        } else {
            Err(ReadError::NotRegular)
        }
    };
    kind(&std::fs::metadata(path).map_err(ReadError::Io)?)?;
    let file = std::fs::File::open(path).map_err(ReadError::Io)?;
    // And the open handle's: the file checked is the file read.
    let meta = file.metadata().map_err(ReadError::Io)?;
    kind(&meta)?;
    if meta.len() > limit {
        return Err(ReadError::TooLarge {
            bytes: meta.len(),
            limit,
        });
    }
    // A file that grows while it is read still stops at the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge {
            bytes: bytes.len() as u64,
            limit,
        });
    }
    Ok(bytes)
}
