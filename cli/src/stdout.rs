//! Standard output of the commands that print data (`eval`, `list`,
//! `generate`, `simulate`): a reader that closes the pipe early
//! (`symdyn eval … | head -3`) ends the output, not the program (`print!`
//! panics on a closed pipe); any other write error is an error.

use std::io::{ErrorKind, Write};
use std::path::Path;

use crate::error::CliError;

/// Writes `text` to standard output.
pub fn print(text: &str) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => {
            Err(CliError::io(Path::new("standard output"), e))
        }
        _ => Ok(()),
    }
}
