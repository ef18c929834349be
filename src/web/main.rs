//! Entry point of the page (Trunk's main wasm module). The page's Web Worker
//! loads the same module; there `main` starts the worker's message loop.

#[cfg(target_arch = "wasm32")]
fn main() {
    if web_sys::window().is_some() {
        bslip_web::start::start();
    } else {
        bslip_web::workers::worker::start();
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("bslip-web is the browser app: run `trunk serve` (see README.md)");
}
