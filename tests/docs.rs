//! Every repository path the docs name exists: README.md, ARCHITECTURE.md
//! and docs/*.md, in `code` spans and in Markdown links. A path is a token
//! that starts with one of the repository's top-level folders or files
//! (`src/…`, `tests/…`, `docs/…`, `www/…`, …); `src/model/*.rs`-style
//! patterns must match at least one file. Links are resolved from the
//! document's folder.

use std::fs;
use std::path::{Path, PathBuf};

mod common;
use common::files::rust_files;

const ROOTS: [&str; 9] = [
    "src/", "tests/", "docs/", "www/", "scripts/", "benches/", ".ci/", "tools/", "target/",
];
const FILES: [&str; 6] = [
    "index.html",
    "Cargo.toml",
    "Trunk.toml",
    "README.md",
    "ARCHITECTURE.md",
    "webdriver.json",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn docs() -> Vec<PathBuf> {
    let mut out = vec![root().join("README.md"), root().join("ARCHITECTURE.md")];
    for e in fs::read_dir(root().join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            out.push(p);
        }
    }
    out
}

/// The text of `code` spans and of link targets in `md`.
fn tokens(md: &str) -> Vec<(usize, String, bool)> {
    let mut out = Vec::new();
    let mut in_fence = false;
    for (n, line) in md.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            continue;
        }
        if in_fence {
            continue;
        }
        let mut rest = line;
        while let Some(i) = rest.find('`') {
            let after = &rest[i + 1..];
            let Some(j) = after.find('`') else { break };
            out.push((n + 1, after[..j].to_string(), false));
            rest = &after[j + 1..];
        }
        let mut rest = line;
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            let Some(j) = after.find(')') else { break };
            out.push((n + 1, after[..j].to_string(), true));
            rest = &after[j + 1..];
        }
    }
    out
}

/// The repository path in `token`, if it names one.
fn path_of(token: &str) -> Option<String> {
    let t = token.trim();
    // The first word: `src/x.rs` of "`src/x.rs` (the model)"; no URLs.
    let t = t.split_whitespace().next()?;
    if t.contains("://") || t.starts_with('#') {
        return None;
    }
    let t = t.split(['#', '?']).next()?;
    let t = t.trim_end_matches([',', '.', ';', ':', ')']);
    let t = t.strip_prefix("./").unwrap_or(t);
    // `path:line` and `path:line:col`.
    let t = match t.split_once(':') {
        Some((p, rest)) if rest.chars().all(|c| c.is_ascii_digit() || c == ':') => p,
        _ => t,
    };
    (ROOTS.iter().any(|r| t.starts_with(r)) || FILES.contains(&t)).then(|| t.to_string())
}

/// Whether `pattern` (with `*`, a `<placeholder>` or a `{placeholder}` in
/// its last part)
/// matches a file.
fn matches(base: &Path, pattern: &str) -> bool {
    let mut pattern = pattern.to_string();
    for (open, close) in [('<', '>'), ('{', '}')] {
        if let (Some(a), Some(b)) = (pattern.find(open), pattern.find(close)) {
            if a < b {
                pattern = format!("{}*{}", &pattern[..a], &pattern[b + 1..]);
            }
        }
    }
    let pattern = pattern.as_str();
    if !pattern.contains('*') {
        return base.join(pattern).exists();
    }
    let (dir, file) = pattern.rsplit_once('/').unwrap_or(("", pattern));
    let (pre, post) = file.split_once('*').unwrap();
    let Ok(entries) = fs::read_dir(base.join(dir)) else {
        return false;
    };
    entries.flatten().any(|e| {
        let n = e.file_name().to_string_lossy().to_string();
        n.starts_with(pre) && n.ends_with(post)
    })
}

#[test]
fn every_path_named_in_the_docs_exists() {
    let mut missing = Vec::new();
    let mut checked = 0;
    for doc in docs() {
        let text = fs::read_to_string(&doc).unwrap();
        let folder = doc.parent().unwrap().to_path_buf();
        for (line, token, link) in tokens(&text) {
            // Generated outputs (the build's dist/, artifacts/) are not the repository's.
            let Some(path) = path_of(&token).or_else(|| {
                link.then(|| token.trim().to_string())
                    .filter(|t| !t.contains("://") && !t.starts_with('#') && !t.is_empty())
                    .filter(|t| !t.starts_with("mailto:"))
            }) else {
                continue;
            };
            if path.starts_with("target/") {
                continue;
            }
            checked += 1;
            let base = if link && !ROOTS.iter().any(|r| path.starts_with(r)) {
                folder.clone()
            } else {
                root()
            };
            let path = path.split('#').next().unwrap().to_string();
            if !matches(&base, &path) && !matches(&root(), &path) {
                let name = doc.strip_prefix(root()).unwrap().display().to_string();
                missing.push(format!("{name}:{line}: {path}"));
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} paths found: is the scan broken?"
    );
    assert!(
        missing.is_empty(),
        "paths named in the docs that do not exist:\n{}",
        missing.join("\n")
    );
}

/// The documents a newcomer reads first stay short (issue 20): their
/// longest allowed length in lines.
const LINE_LIMITS: [(&str, usize); 2] = [("README.md", 200), ("ARCHITECTURE.md", 250)];

/// The documents of `LINE_LIMITS` that are longer than allowed, in words.
fn too_long(limits: &[(&str, usize)]) -> Vec<String> {
    limits
        .iter()
        .filter_map(|&(name, limit)| {
            let text = fs::read_to_string(root().join(name)).unwrap();
            let lines = text.lines().count();
            (lines > limit)
                .then(|| format!("{name} has {lines} lines: at most {limit} are allowed"))
        })
        .collect()
}

#[test]
fn the_readme_and_the_architecture_stay_short() {
    let long = too_long(&LINE_LIMITS);
    assert!(long.is_empty(), "{}", long.join("\n"));
    // The check itself: a limit below a document's length is reported.
    assert_eq!(too_long(&[("README.md", 1)]).len(), 1);
}

/// The most lines of a source file under `src/` (issue 20: small files,
/// one concept each).
const SRC_LINE_LIMIT: usize = 600;

/// Files allowed over [`SRC_LINE_LIMIT`] for now; a listed file that is no
/// longer over it fails the test (strike it).
const LONG_FILES_FOR_NOW: [&str; 0] = [];

/// Butcher tableaus (`src/model/plant/integrator/*_tableau.rs`) are tables
/// of coefficients, set aside by issue 20's bar.
const TABLEAU: &str = "_tableau.rs";

/// The `.rs` files under `src/` longer than `limit` lines, by their paths
/// from the repository's root, with their lengths (tableaus left out).
fn long_sources(limit: usize) -> Vec<(String, usize)> {
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    let mut out: Vec<(String, usize)> = files
        .iter()
        .filter_map(|f| {
            let rel = f
                .strip_prefix(root())
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            let lines = fs::read_to_string(f).unwrap().lines().count();
            (lines > limit && !rel.ends_with(TABLEAU)).then_some((rel, lines))
        })
        .collect();
    out.sort();
    out
}

#[test]
fn no_source_file_is_over_600_lines() {
    let long = long_sources(SRC_LINE_LIMIT);
    let over: Vec<String> = long
        .iter()
        .filter(|(f, _)| !LONG_FILES_FOR_NOW.contains(&f.as_str()))
        .map(|(f, n)| format!("{f} has {n} lines: at most {SRC_LINE_LIMIT} are allowed"))
        .collect();
    assert!(over.is_empty(), "{}", over.join("\n"));
    let short: Vec<&&str> = LONG_FILES_FOR_NOW
        .iter()
        .filter(|f| !long.iter().any(|(l, _)| l == **f))
        .collect();
    assert!(
        short.is_empty(),
        "no longer over {SRC_LINE_LIMIT} lines (strike them from LONG_FILES_FOR_NOW): {short:?}"
    );
    // The check itself: it reads the tree (a low limit finds many files).
    assert!(long_sources(100).len() > 50);
}

#[test]
fn the_scan_finds_paths_and_ignores_the_rest() {
    let md = "See `src/model/plant/hybrid.rs:42` and [the guide](docs/guide.md#offline).\n\
              ```\nsrc/in/a/fence.rs\n```\n`cargo test` and `https://example.org/src/x` \
              and `www/lessons/*.json`, `README.md`.";
    let found: Vec<String> = tokens(md)
        .iter()
        .filter_map(|(_, t, _)| path_of(t))
        .collect();
    assert_eq!(
        found,
        [
            "src/model/plant/hybrid.rs",
            "docs/guide.md",
            "www/lessons/*.json",
            "README.md"
        ]
    );
    assert!(matches(&root(), "www/lessons/*.json"));
    assert!(!matches(&root(), "www/lessons/*.nothing"));
}
