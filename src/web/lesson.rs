//! Guided scenes (`lesson=paper&scene=4`): when the URL names a lesson,
//! the page loads `bslip-lesson.js` (shipped beside it), which reads the
//! lesson file, shows its scenes and drives the page through its own
//! message API (`docs/embedding.md`), so a scene's parameters get the
//! URL's ranges, clamping and notices. The lesson code is fetched only by
//! pages that use it, and the wasm carries none of it.

use super::{dom, url};

/// Loads the lesson script if the URL has `lesson=`.
pub fn start() {
    if !url::pairs().iter().any(|(k, _)| k == "lesson") {
        return;
    }
    let doc = dom::document();
    if let (Ok(script), Some(body)) = (doc.create_element("script"), doc.body()) {
        // Relative to the page, so that any path of a web server works.
        let _ = script.set_attribute("src", "bslip-lesson.js");
        let _ = body.append_child(&script);
    }
}
