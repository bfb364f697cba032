//! Standard output for the commands' results. A reader that closes the pipe
//! early (`dhgen emit robots/ur5.yaml | head -1`) ends the program quietly
//! with success, as `cat` and `grep` do, instead of the panic `print!` gives.

use std::io::Write as _;

/// Writes `text` to standard output.
pub fn write(text: &str) {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => {
            eprintln!("error: cannot write to standard output: {e}");
            std::process::exit(1);
        }
    }
}

/// `write` with a line break.
pub fn line(text: &str) {
    write(&format!("{text}\n"));
}
