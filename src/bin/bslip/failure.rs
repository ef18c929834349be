//! Why a command did not succeed, and the exit code that becomes: 0
//! success (also an empty list), 1 nothing to show or the output not
//! written ([`Failure::Nothing`]), 2 bad arguments ([`Failure::Usage`]).

/// Why a command did not succeed.
pub enum Failure {
    /// Bad arguments: exit code 2.
    Usage(String),
    /// Nothing to show, or the output could not be computed or written: exit code 1.
    Nothing(String),
}

/// The exit code of success.
pub const SUCCESS: i32 = 0;
/// The exit code of [`Failure::Nothing`].
pub const NOTHING: i32 = 1;
/// The exit code of [`Failure::Usage`] (also of arguments clap refuses).
pub const USAGE: i32 = 2;

impl Failure {
    /// Its line on stderr (a usage error with the `error: ` prefix) and its exit code.
    pub fn report(&self) -> (String, i32) {
        match self {
            Failure::Usage(msg) => (format!("error: {msg}"), USAGE),
            Failure::Nothing(msg) => (msg.clone(), NOTHING),
        }
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Nothing(format!("error: cannot write the output: {e}"))
    }
}
