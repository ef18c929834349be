//! Entry point of the page (Trunk's main wasm module).

#[cfg(target_arch = "wasm32")]
fn main() {
    bslip::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!("bslip-web is the browser app: run `trunk serve` (see README.md)");
}
