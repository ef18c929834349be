//! Usage: the words and the parsing of the arguments, shared by every
//! command — the allowed values ([`allowed`]), the value parsers
//! ([`parse`]), the flags several commands take ([`flags`]), the requests
//! that turn flags into the model's grids and settings ([`requests`]), the
//! error lines of the model's typed errors ([`lines`]) and of clap's
//! ([`refusal`]).

pub mod allowed;
pub mod flags;
pub mod lines;
pub mod parse;
pub mod refusal;
pub mod requests;
