//! The embedding protocol (`docs/embedding.md`): the messages a host page
//! sends to bslip in an iframe, parsed into typed commands. Pure (no DOM,
//! no physics), for native and wasm32, so that `cargo test` checks the
//! parser; the page's side (listening, replying, the outbound messages) is
//! `web::embed`.

pub mod message;

pub use message::{parse, parse_text, Command, Inbound, Parsed, Rejected, VERSION};
