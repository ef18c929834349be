//! The house's shape, checked on the source: the files of each crate under
//! `src/` (the library, the CLI `src/bin/bslip`, the page `src/web`) and
//! the imports between them.
//!
//! A file is a module (`src/model/maps/step.rs` is `model::maps::step`, a
//! folder's `mod.rs` the folder). A file imports a module when its code
//! (not its comments, strings or `#[cfg(test)]` items) names it: in a `use`
//! tree (`crate::`, `self::`, `super::`, a child module's name, or a module
//! imported before) or in a path in the code (`crate::usage::parse::echo(…)`). The
//! module named is the longest prefix of the path that is a file of the
//! crate; `mod x;` declarations are not imports.
//!
//! - A **circle**: files that import each other, directly or round a loop
//!   (a strongly connected part of the import graph with more than one file).
//! - An **arrow back up**: a file that imports from a module above it, its
//!   folder's `mod.rs` or a folder's further up (the crate's root included).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::PathBuf;

mod common;
use common::files::rust_files;

/// A module's path in its crate: `["model", "maps", "step"]`; `[]` is the root.
type Module = Vec<String>;

/// The import graph of one crate: each file's module and the modules it imports.
struct Crate {
    name: &'static str,
    files: BTreeMap<Module, PathBuf>,
    imports: BTreeMap<Module, BTreeSet<Module>>,
}

/// The repository read: this one, or the tree `HOUSE_ROOT` names (to
/// measure another version: `HOUSE_ROOT=/tmp/old cargo test --test house
/// -- --nocapture` prints its counts).
fn repo() -> PathBuf {
    std::env::var_os("HOUSE_ROOT")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")))
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// `src` without comments, string and char literals (each string becomes
/// `""`), and without the items marked `#[cfg(test)]`.
fn code_of(src: &str) -> String {
    let b: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        let prev_ident = i > 0 && is_ident(b[i - 1]);
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
            continue;
        }
        if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            continue;
        }
        // Raw strings: r"…", r#"…"#, br"…".
        if c == 'r' && !prev_ident || (c == 'b' && next == Some('r') && !prev_ident) {
            let start = if c == 'b' { i + 2 } else { i + 1 };
            let mut j = start;
            while b.get(j) == Some(&'#') {
                j += 1;
            }
            if b.get(j) == Some(&'"') {
                let hashes = j - start;
                j += 1;
                while j < b.len() {
                    if b[j] == '"' && (0..hashes).all(|h| b.get(j + 1 + h) == Some(&'#')) {
                        j += 1 + hashes;
                        break;
                    }
                    j += 1;
                }
                out.push_str("\"\"");
                i = j;
                continue;
            }
        }
        if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                i += if b[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
            continue;
        }
        if c == '\'' {
            if next == Some('\\') {
                i += 2;
                while i < b.len() && b[i] != '\'' {
                    i += 1;
                }
                i += 1;
                continue;
            }
            if b.get(i + 2) == Some(&'\'') {
                i += 3;
                continue;
            }
        }
        out.push(c);
        i += 1;
    }
    without_test_items(&out)
}

/// The end (exclusive) of the bracketed group opening at `open`.
fn group_end(b: &[char], open: usize) -> usize {
    let (o, c) = match b[open] {
        '[' => ('[', ']'),
        '(' => ('(', ')'),
        _ => ('{', '}'),
    };
    let mut depth = 0;
    for (j, ch) in b.iter().enumerate().skip(open) {
        if *ch == o {
            depth += 1;
        } else if *ch == c {
            depth -= 1;
            if depth == 0 {
                return j + 1;
            }
        }
    }
    b.len()
}

/// `code` without every item that `#[cfg(test)]` marks (a `mod tests { … }`,
/// a test-only `use …;` or function).
fn without_test_items(code: &str) -> String {
    const MARK: &str = "#[cfg(test)]";
    let mut text = code.to_string();
    while let Some(at) = text.find(MARK) {
        let b: Vec<char> = text.chars().collect();
        let start = text[..at].chars().count();
        let mut j = start + MARK.chars().count();
        loop {
            while j < b.len() && b[j].is_whitespace() {
                j += 1;
            }
            if b.get(j) == Some(&'#') && b.get(j + 1) == Some(&'[') {
                j = group_end(&b, j + 1);
            } else {
                break;
            }
        }
        while j < b.len() && b[j] != ';' && b[j] != '{' {
            j += 1;
        }
        let end = match b.get(j) {
            Some('{') => group_end(&b, j),
            Some(_) => j + 1,
            None => b.len(),
        };
        let kept: String = b[..start].iter().chain(&b[end.min(b.len())..]).collect();
        text = kept;
    }
    text
}

/// The paths of a `use` tree (`a::{b, c::{d as e, self}, f::*}`), each with
/// the name it binds (`None` for a glob).
fn use_paths(prefix: &[String], tree: &str, out: &mut Vec<(Vec<String>, Option<String>)>) {
    let tree: String = tree.split_whitespace().collect::<Vec<_>>().join(" ");
    let mut items = Vec::new();
    let (mut depth, mut last) = (0, 0);
    for (j, ch) in tree.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&tree[last..j]);
                last = j + 1;
            }
            _ => {}
        }
    }
    items.push(&tree[last..]);
    for item in items {
        let item = item.trim();
        if item.is_empty() {
            continue;
        }
        if let Some(open) = item.find('{') {
            let head = item[..open].trim_end_matches(':').trim();
            let inner = &item[open + 1..item.rfind('}').unwrap_or(item.len())];
            let mut p = prefix.to_vec();
            p.extend(
                head.split("::")
                    .filter(|s| !s.is_empty())
                    .map(|s| s.trim().to_string()),
            );
            use_paths(&p, inner, out);
            continue;
        }
        let (path, alias) = match item.split_once(" as ") {
            Some((p, a)) => (p.trim(), Some(a.trim().to_string())),
            None => (item, None),
        };
        let mut p = prefix.to_vec();
        let mut glob = false;
        for seg in path.split("::").map(str::trim) {
            match seg {
                "*" => glob = true,
                "self" if !p.is_empty() => {}
                s => p.push(s.to_string()),
            }
        }
        let bound = if glob {
            None
        } else {
            alias.or_else(|| p.last().cloned())
        };
        out.push((p, bound));
    }
}

/// The inline modules of `code` (`mod budget { … }`): name and character range.
fn inline_modules(b: &[char]) -> Vec<(String, usize, usize)> {
    let text: String = b.iter().collect();
    let mut out = Vec::new();
    for (at, _) in text.match_indices("mod ") {
        let start = text[..at].chars().count();
        if start > 0 && is_ident(b[start - 1]) {
            continue;
        }
        let mut j = start + 4;
        let name: String = b[j..].iter().take_while(|c| is_ident(**c)).collect();
        j += name.chars().count();
        while j < b.len() && b[j].is_whitespace() {
            j += 1;
        }
        if !name.is_empty() && b.get(j) == Some(&'{') {
            out.push((name, j, group_end(b, j)));
        }
    }
    out
}

impl Crate {
    /// The crate of the files under `dir`, rooted at `root` (`lib.rs`,
    /// `main.rs`), leaving out the folders and files in `skip`.
    fn read(name: &'static str, dir: &str, root: &str, skip: &[&str]) -> Crate {
        let dir = repo().join(dir);
        let mut paths = Vec::new();
        rust_files(&dir, &mut paths);
        let mut files = BTreeMap::new();
        for path in paths {
            let rel = path.strip_prefix(&dir).unwrap();
            let rel_s = rel.to_string_lossy().replace('\\', "/");
            if skip
                .iter()
                .any(|s| rel_s == *s || rel_s.starts_with(&format!("{s}/")))
            {
                continue;
            }
            // A `tests.rs` is a `#[cfg(test)] mod tests;`: test code, left
            // out as inline test modules are.
            if rel.file_name().is_some_and(|f| f == "tests.rs") {
                continue;
            }
            let mut module: Module = rel
                .iter()
                .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
                .collect();
            if rel_s == root || module.last().is_some_and(|l| l == "mod") {
                module.pop();
            }
            if rel_s == root {
                module.clear();
            }
            files.insert(module, path);
        }
        let mut krate = Crate {
            name,
            files,
            imports: BTreeMap::new(),
        };
        let modules: Vec<Module> = krate.files.keys().cloned().collect();
        for m in modules {
            let text = fs::read_to_string(&krate.files[&m]).unwrap();
            let imports = krate.imports_of(&m, &code_of(&text));
            krate.imports.insert(m, imports);
        }
        krate
    }

    fn is_file(&self, m: &[String]) -> bool {
        self.files.contains_key(m)
    }

    /// The file a path names from `own` (with `aliases`: modules imported
    /// by name), if it names one of this crate.
    fn resolve(
        &self,
        own: &[String],
        segs: &[String],
        aliases: &BTreeMap<String, Module>,
    ) -> Option<(Module, bool)> {
        let first = segs.first()?.as_str();
        let (base, rest): (Module, &[String]) = match first {
            "crate" => (Vec::new(), &segs[1..]),
            "self" => (own.to_vec(), &segs[1..]),
            "super" => {
                let mut base = own.to_vec();
                let mut i = 0;
                while segs.get(i).is_some_and(|s| s == "super") {
                    base.pop()?;
                    i += 1;
                }
                (base, &segs[i..])
            }
            _ => match aliases.get(first) {
                Some(m) => (m.clone(), &segs[1..]),
                None => {
                    let mut child = own.to_vec();
                    child.push(first.to_string());
                    if !self.is_file(&child) {
                        return None;
                    }
                    (own.to_vec(), segs)
                }
            },
        };
        let mut full = base;
        full.extend(rest.iter().cloned());
        (0..=full.len())
            .rev()
            .find(|&n| self.is_file(&full[..n]))
            .map(|n| (full[..n].to_vec(), n == full.len()))
    }

    /// The modules that the code `code` of the file `file` imports.
    fn imports_of(&self, file: &Module, code: &str) -> BTreeSet<Module> {
        let b: Vec<char> = code.chars().collect();
        let inline = inline_modules(&b);
        // The module a position is in: the file's, or an inline module's inside it.
        let module_at = |pos: usize| {
            let mut m = file.clone();
            for (name, open, close) in &inline {
                if *open < pos && pos < *close {
                    m.push(name.clone());
                }
            }
            m
        };
        let mut out = BTreeSet::new();
        let mut aliases: BTreeMap<String, Module> = BTreeMap::new();
        let mut covered = vec![false; b.len()];
        // `use` trees first: they name the modules that later paths start from.
        let mut i = 0;
        while i + 4 <= b.len() {
            let word = b[i..i + 3].iter().collect::<String>() == "use";
            if word && (i == 0 || !is_ident(b[i - 1])) && b[i + 3].is_whitespace() {
                let end = (i..b.len()).find(|&j| b[j] == ';').unwrap_or(b.len());
                let tree: String = b[i + 3..end].iter().collect();
                let own = module_at(i);
                let mut paths = Vec::new();
                use_paths(&[], &tree, &mut paths);
                for (path, bound) in paths {
                    if let Some((m, exact)) = self.resolve(&own, &path, &aliases) {
                        if exact {
                            if let Some(name) = bound {
                                aliases.insert(name, m.clone());
                            }
                        }
                        out.insert(m);
                    }
                }
                covered[i..end].iter_mut().for_each(|c| *c = true);
                i = end;
            }
            i += 1;
        }
        // Paths in the code: `a::b::c`.
        let mut i = 0;
        while i < b.len() {
            let starts = is_ident(b[i])
                && !b[i].is_ascii_digit()
                && (i == 0 || (!is_ident(b[i - 1]) && b[i - 1] != ':'));
            if !starts || covered[i] {
                i += 1;
                continue;
            }
            let mut segs = Vec::new();
            let mut j = i;
            loop {
                let seg: String = b[j..].iter().take_while(|c| is_ident(**c)).collect();
                j += seg.chars().count();
                segs.push(seg);
                let more = b.get(j) == Some(&':')
                    && b.get(j + 1) == Some(&':')
                    && b.get(j + 2).is_some_and(|c| is_ident(*c));
                if !more {
                    break;
                }
                j += 2;
            }
            // (One word alone is no module: `self.x`, `pub(super)`.)
            if segs.len() >= 2 {
                if let Some((m, _)) = self.resolve(&module_at(i), &segs, &aliases) {
                    out.insert(m);
                }
            }
            i = j.max(i + 1);
        }
        out.remove(file);
        out
    }

    /// Every circle: the files of each strongly connected part of the
    /// import graph with more than one file (Tarjan's algorithm).
    fn circles(&self) -> Vec<Vec<Module>> {
        struct Walk<'a> {
            graph: &'a BTreeMap<Module, BTreeSet<Module>>,
            index: BTreeMap<Module, usize>,
            low: BTreeMap<Module, usize>,
            stack: Vec<Module>,
            on_stack: BTreeSet<Module>,
            out: Vec<Vec<Module>>,
        }
        fn visit(w: &mut Walk, v: &Module) {
            let n = w.index.len();
            w.index.insert(v.clone(), n);
            w.low.insert(v.clone(), n);
            w.stack.push(v.clone());
            w.on_stack.insert(v.clone());
            let next: Vec<Module> = w.graph.get(v).into_iter().flatten().cloned().collect();
            for u in next {
                if !w.index.contains_key(&u) {
                    visit(w, &u);
                    let l = w.low[&u].min(w.low[v]);
                    w.low.insert(v.clone(), l);
                } else if w.on_stack.contains(&u) {
                    let l = w.index[&u].min(w.low[v]);
                    w.low.insert(v.clone(), l);
                }
            }
            if w.low[v] == w.index[v] {
                let mut part = Vec::new();
                while let Some(u) = w.stack.pop() {
                    w.on_stack.remove(&u);
                    let done = &u == v;
                    part.push(u);
                    if done {
                        break;
                    }
                }
                if part.len() > 1 {
                    part.sort();
                    w.out.push(part);
                }
            }
        }
        let mut w = Walk {
            graph: &self.imports,
            index: BTreeMap::new(),
            low: BTreeMap::new(),
            stack: Vec::new(),
            on_stack: BTreeSet::new(),
            out: Vec::new(),
        };
        for v in self.imports.keys() {
            if !w.index.contains_key(v) {
                visit(&mut w, v);
            }
        }
        w.out.sort();
        w.out
    }

    /// The circles once the arrows back up are set aside.
    fn circles_beside_arrows_up(&self) -> Vec<Vec<Module>> {
        let up: BTreeSet<(Module, Module)> = self.arrows_back_up().into_iter().collect();
        let imports = self
            .imports
            .iter()
            .map(|(f, tos)| {
                let kept = tos
                    .iter()
                    .filter(|t| !up.contains(&(f.clone(), (*t).clone())))
                    .cloned()
                    .collect();
                (f.clone(), kept)
            })
            .collect();
        Crate {
            name: self.name,
            files: self.files.clone(),
            imports,
        }
        .circles()
    }

    /// Every arrow back up: a file and the module above it that it imports.
    fn arrows_back_up(&self) -> Vec<(Module, Module)> {
        let mut out = Vec::new();
        for (from, tos) in &self.imports {
            for to in tos {
                if to.len() < from.len() && from.starts_with(to) {
                    out.push((from.clone(), to.clone()));
                }
            }
        }
        out
    }

    fn show(&self, m: &[String]) -> String {
        let rel = self.files[m]
            .strip_prefix(repo())
            .unwrap()
            .display()
            .to_string();
        rel
    }
}

fn library() -> Crate {
    Crate::read("bslip (library)", "src", "lib.rs", &["bin", "web", "i18n"])
}

fn cli() -> Crate {
    Crate::read("bslip (CLI)", "src/bin/bslip", "main.rs", &[])
}

fn page() -> Crate {
    Crate::read("bslip-web (page)", "src/web", "mod.rs", &["main.rs"])
}

/// One line per circle and per arrow back up, for the failure messages.
fn describe(k: &Crate) -> String {
    let mut lines = vec![format!(
        "{}: {} files, {} imports between them, {} circles, {} arrows back up",
        k.name,
        k.files.len(),
        k.imports.values().map(BTreeSet::len).sum::<usize>(),
        k.circles().len(),
        k.arrows_back_up().len()
    )];
    for c in k.circles() {
        let files: Vec<String> = c.iter().map(|m| k.show(m)).collect();
        lines.push(format!(
            "{}: circle of {}: {}",
            k.name,
            files.len(),
            files.join(", ")
        ));
    }
    for c in k.circles_beside_arrows_up() {
        let files: Vec<String> = c.iter().map(|m| k.show(m)).collect();
        lines.push(format!(
            "{}: circle beside the arrows up, of {}: {}",
            k.name,
            files.len(),
            files.join(", ")
        ));
    }
    for (from, to) in k.arrows_back_up() {
        lines.push(format!(
            "{}: back up {} -> {}",
            k.name,
            k.show(&from),
            k.show(&to)
        ));
    }
    lines.join("\n")
}

#[test]
fn the_cli_has_no_circle_and_no_command_imports_another() {
    let k = cli();
    println!("{}", describe(&k));
    assert!(k.files.len() >= 10, "{:?}", k.files.keys());
    assert!(k.circles().is_empty(), "{}", describe(&k));
    let commands: Vec<&Module> = k
        .files
        .keys()
        .filter(|m| m.len() == 2 && m[0] == "commands")
        .collect();
    assert!(commands.len() >= 8, "{commands:?}");
    let mut wrong = Vec::new();
    for (from, tos) in &k.imports {
        // Only the parser and dispatch (`main.rs`, `cli.rs`) know the commands.
        let knows_all = from.is_empty() || from == &["cli".to_string()];
        for to in tos {
            if to.first().is_some_and(|s| s == "commands") && !knows_all {
                wrong.push(format!("{} -> {}", k.show(from), k.show(to)));
            }
        }
    }
    assert!(wrong.is_empty(), "imports of a command: {wrong:?}");
    let up = k.arrows_back_up();
    assert!(up.len() <= 3, "{}", describe(&k));
}

/// The circles found in `k`, one line each (its files, `<->` between).
fn circle_lines(k: &Crate) -> Vec<String> {
    k.circles()
        .iter()
        .map(|c| {
            let files: Vec<String> = c.iter().map(|m| k.show(m)).collect();
            files.join(" <-> ")
        })
        .collect()
}

/// The parser found the crate's files and imports (a broken parser finds
/// no circle because it finds no import).
fn check_read(k: &Crate) {
    assert!(k.files.len() >= 10, "{}: {:?}", k.name, k.files.keys());
    assert!(
        k.imports.values().map(BTreeSet::len).sum::<usize>() >= k.files.len(),
        "{}: too few imports found: is the parser broken?",
        k.name
    );
}

#[test]
fn no_file_of_the_library_or_the_cli_is_in_a_circle() {
    // The library: src/model, src/plot, src/schedule, src/embed, src/words.rs.
    let mut found = Vec::new();
    for k in [library(), cli()] {
        println!("{}", describe(&k));
        check_read(&k);
        found.extend(
            circle_lines(&k)
                .into_iter()
                .map(|c| format!("{}: {c}", k.name)),
        );
    }
    assert!(found.is_empty(), "circles:\n{}", found.join("\n"));
}

#[test]
fn no_file_of_the_page_is_in_a_circle() {
    // The page: its panels behind `panels/panel.rs` (which imports no
    // panel), `page.rs` the one assembler of panels, `start.rs` the one
    // file that wires handlers holding the page to it.
    let k = page();
    println!("{}", describe(&k));
    check_read(&k);
    let found = circle_lines(&k);
    assert!(
        found.is_empty(),
        "circles in the page:\n{}",
        found.join("\n")
    );
}

/// The most arrows back up inside folders, in the library, the CLI and the
/// page together (issue 20's bar). The three left are the domain map
/// panel's (`src/web/panels/domains/`), whose files another change owns.
const MAX_ARROWS_BACK_UP: usize = 3;

#[test]
fn at_most_three_arrows_run_back_up_in_the_whole_house() {
    let mut lines = Vec::new();
    for k in [library(), cli(), page()] {
        check_read(&k);
        for (from, to) in k.arrows_back_up() {
            lines.push(format!("{}: {} -> {}", k.name, k.show(&from), k.show(&to)));
        }
    }
    println!("{} arrows back up:\n{}", lines.len(), lines.join("\n"));
    assert!(
        lines.len() <= MAX_ARROWS_BACK_UP,
        "{} arrows back up (at most {MAX_ARROWS_BACK_UP}):\n{}",
        lines.len(),
        lines.join("\n")
    );
}

#[test]
fn the_parser_sees_use_trees_and_paths_but_not_comments_strings_or_tests() {
    let text = r##"
use crate::a::{b::{self, X}, c as see};
use super::d::*;
// use crate::e::Y;  a comment
/* crate::e::Z in a block comment */
const S: &str = "crate::e::W";
const R: &str = r#"crate::e::V "quoted""#;
fn f<'a>(x: &'a str) -> char { let _ = b::g(); see::h(); crate::f::go(); 'c' }
pub mod inner { use super::super::super::g::Q; }
#[cfg(test)]
mod tests { use crate::e::T; }
fn after() { crate::h::k(); }
"##;
    let mut files = BTreeMap::new();
    for m in ["", "a", "a/b", "a/c", "d", "e", "f", "g", "h", "x", "x/y"] {
        let module: Module = m
            .split('/')
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect();
        files.insert(module, PathBuf::from(m));
    }
    let k = Crate {
        name: "test",
        files,
        imports: BTreeMap::new(),
    };
    let own: Module = vec!["x".into(), "y".into()];
    let got: BTreeSet<String> = k
        .imports_of(&own, &code_of(text))
        .into_iter()
        .map(|m| m.join("::"))
        .collect();
    let want: BTreeSet<String> = ["a::b", "a::c", "x", "f", "g", "h"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(got, want);
    // A circle and an arrow back up in a made-up crate.
    let mut k = k;
    let m = |s: &str| -> Module {
        s.split('/')
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect()
    };
    k.imports.insert(m("a"), [m("a/b")].into());
    k.imports.insert(m("a/b"), [m("a/c")].into());
    k.imports.insert(m("a/c"), [m("a")].into());
    k.imports.insert(m("d"), [m("e")].into());
    assert_eq!(k.circles(), vec![vec![m("a"), m("a/b"), m("a/c")]]);
    assert_eq!(k.arrows_back_up(), vec![(m("a/c"), m("a"))]);
}
