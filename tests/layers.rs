//! The architecture's invariants (ARCHITECTURE.md), checked on the source:
//! the model's three layers import only downwards, no two of its files
//! import each other, and it does no I/O, reads no clock and has no web
//! dependency; src/i18n (the page's words) is pure too.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

mod common;
use common::files::rust_files;

const LAYERS: [&str; 3] = ["plant", "maps", "studies"];

/// A model file's module name: `plant::hybrid`, `studies::scan` (a folder's
/// files count as the folder's module), `maps::fixed_points`.
fn module_of(path: &Path, root: &Path) -> String {
    let rel = path.strip_prefix(root).unwrap();
    let parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    match parts.as_slice() {
        [layer, file] if file == "mod" => layer.clone(),
        [layer, file] => format!("{layer}::{file}"),
        [layer, folder, ..] => format!("{layer}::{folder}"),
        [file] => file.clone(),
        [] => String::new(),
    }
}

/// The model modules a file's code (not its comments) refers to.
fn references(text: &str, own: &str) -> BTreeSet<String> {
    let own_layer = own.split("::").next().unwrap_or("");
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        for (i, _) in code.match_indices("crate::model::") {
            let rest = &code[i + "crate::model::".len()..];
            let mut it = rest.split("::");
            let (Some(layer), Some(module)) = (it.next(), it.next()) else {
                continue;
            };
            let module: String = module
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if LAYERS.contains(&layer) && !module.is_empty() {
                out.insert(format!("{layer}::{module}"));
            }
        }
        // `super::x::` inside a layer's own files names a sibling.
        if own.contains("::") {
            for (i, _) in code.match_indices("super::") {
                let rest = &code[i + "super::".len()..];
                let module: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if !module.is_empty() && rest[module.len()..].starts_with("::") {
                    out.insert(format!("{own_layer}::{module}"));
                }
            }
        }
    }
    out.remove(own);
    out
}

fn model_graph() -> BTreeMap<String, BTreeSet<String>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/model");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let module = module_of(&f, &root);
        if !module.contains("::") {
            continue; // mod.rs files
        }
        let text = fs::read_to_string(&f).unwrap();
        // Tests may reach anywhere; only the code above them counts.
        let code = text.split("#[cfg(test)]").next().unwrap();
        let refs = references(code, &module);
        graph.entry(module).or_default().extend(refs);
    }
    graph
}

fn layer_rank(module: &str) -> usize {
    let layer = module.split("::").next().unwrap();
    LAYERS.iter().position(|l| *l == layer).unwrap()
}

#[test]
fn the_model_imports_only_downwards() {
    let graph = model_graph();
    assert!(graph.len() >= 20, "{:?}", graph.keys());
    let mut upward = Vec::new();
    for (from, tos) in &graph {
        for to in tos {
            if layer_rank(to) > layer_rank(from) {
                upward.push(format!("{from} -> {to}"));
            }
        }
    }
    assert!(upward.is_empty(), "imports from a lower layer: {upward:?}");
}

#[test]
fn no_two_model_files_import_each_other() {
    let graph = model_graph();
    let mut circles = Vec::new();
    for (a, tos) in &graph {
        for b in tos {
            if a < b && graph.get(b).is_some_and(|t| t.contains(a)) {
                circles.push(format!("{a} <-> {b}"));
            }
        }
    }
    assert!(circles.is_empty(), "{circles:?}");
    // And no longer cycle: a topological order exists.
    let mut left = graph.clone();
    while !left.is_empty() {
        let leaf = left
            .iter()
            .find(|(_, tos)| tos.iter().all(|t| !left.contains_key(t)))
            .map(|(k, _)| k.clone());
        match leaf {
            Some(k) => {
                left.remove(&k);
            }
            None => panic!("an import cycle among {:?}", left.keys()),
        }
    }
}

#[test]
fn the_model_does_no_io_reads_no_clock_and_knows_no_web() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/model");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let banned = [
        "std::fs",
        "std::io",
        "std::net",
        "std::time",
        "std::thread",
        "std::env",
        "println!",
        "eprintln!",
        "print!(",
        "web_sys",
        "js_sys",
        "wasm_bindgen",
        "rayon",
        "clap",
    ];
    let mut found = Vec::new();
    for f in files {
        let text = fs::read_to_string(&f).unwrap();
        let code = text.split("#[cfg(test)]").next().unwrap();
        for line in code.lines() {
            let code = line.split("//").next().unwrap_or("");
            for b in banned {
                if code.contains(b) {
                    found.push(format!("{}: {b}", f.display()));
                }
            }
        }
    }
    assert!(found.is_empty(), "{found:?}");
}

#[test]
fn the_words_of_the_page_do_no_io_and_know_no_web() {
    // src/i18n is pure like src/embed: the page implements its traits with
    // Intl; the catalogues come in as text (English by include_str!).
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/i18n");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    assert!(files.len() >= 6, "{files:?}");
    let banned = [
        "std::fs",
        "std::io",
        "std::net",
        "std::time",
        "std::thread",
        "std::env",
        "println!",
        "eprintln!",
        "web_sys",
        "js_sys",
        "wasm_bindgen",
        "bslip::",
    ];
    let mut found = Vec::new();
    for f in files {
        let text = fs::read_to_string(&f).unwrap();
        let code = text.split("#[cfg(test)]").next().unwrap();
        for line in code.lines() {
            let code = line.split("//").next().unwrap_or("");
            for b in banned {
                if code.contains(b) {
                    found.push(format!("{}: {b}", f.display()));
                }
            }
        }
    }
    assert!(found.is_empty(), "{found:?}");
    // And it depends on nothing (no web-sys, no model).
    let manifest = fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(
        !manifest.contains("dependencies]"),
        "src/i18n/Cargo.toml has dependencies"
    );
}

#[test]
fn the_checker_sees_a_circle_and_an_upward_import() {
    // The parser itself: a file that names a higher layer, and a sibling.
    let refs = references(
        "use crate::model::studies::scan::Cell;\nuse super::step::walking_step; // super::x:: in a comment\n",
        "maps::monitor",
    );
    let want: BTreeSet<String> = ["studies::scan", "maps::step"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(refs, want);
    assert!(layer_rank("studies::scan") > layer_rank("maps::monitor"));
}
