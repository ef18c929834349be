//! The embedding protocol (`docs/embedding.md`): the messages a host page
//! sends to bslip in an iframe, parsed into typed commands. Pure (no DOM,
//! no physics), for native and wasm32, so that `cargo test` checks the
//! parser; the page's side (listening, replying, the outbound messages) is
//! `web::embed`. [`url`]: repeated URL keys and the `origin=` comparison.
//! [`value`]: the JSON value and reader the messages are read with.

pub mod message;
pub mod url;
pub mod value;

pub use message::{parse, parse_text, Command, Inbound, Parsed, Rejected, VERSION};
pub use value::{Map, Value};
