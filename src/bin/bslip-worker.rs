//! Entry point of the Web Worker that runs searches and scans off the main thread.

#[cfg(target_arch = "wasm32")]
fn main() {
    bslip::web::worker::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("bslip-worker runs inside the browser app (see README.md)");
}
