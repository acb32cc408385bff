//! Reading a description file (a robot file, a URDF) of bounded size.

use std::path::Path;

use crate::error::RobotError;

/// The largest robot file [`Chain::from_file`](crate::chain::Chain::from_file) reads (bytes): 1 MiB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the file at `path`, refused beyond [`MAX_FILE_BYTES`] (read no further).
pub(crate) fn read_limited(path: &Path) -> Result<String, RobotError> {
    use std::io::Read as _;
    let io = |source| RobotError::Io { path: path.display().to_string(), source };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(RobotError::Io {
            path: path.display().to_string(),
            source: std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("larger than {MAX_FILE_BYTES} bytes, the most a robot file may have"),
            ),
        });
    }
    String::from_utf8(bytes).map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
}
