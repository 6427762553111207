//! The core's folders are its pipeline (README "Layout"): no import cycles between the
//! top-level modules nor between the files of one folder, and the pipeline order holds
//! (mechanics independent of the geometry, nothing but `contact` and `analysis` above the
//! table, nothing using `analysis`). Read from the sources: a `use` that breaks the layout
//! fails here, not in a review.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src");

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src") {
        let p = e.expect("entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Module path of a file relative to src, e.g. `["mechanics", "creep", "fastsim"]`.
fn module_of(path: &Path) -> Vec<String> {
    let rel = path.strip_prefix(SRC).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|l| l == "mod" || l == "lib") {
        parts.pop();
    }
    parts
}

/// The code of a file without comments (line comments and doc comments).
fn code(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Identifiers following `prefix` in `text`, e.g. the `a` of `crate::a::...`.
fn after<'a>(text: &'a str, prefix: &str) -> Vec<&'a str> {
    text.match_indices(prefix)
        .map(|(i, _)| {
            let rest = &text[i + prefix.len()..];
            let end = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            &rest[..end]
        })
        .filter(|s| !s.is_empty())
        .collect()
}

/// Root re-exports of lib.rs: item name -> the top-level module it comes from.
fn root_reexports() -> BTreeMap<String, String> {
    let lib = code(&std::fs::read_to_string(format!("{SRC}/lib.rs")).expect("lib.rs"));
    let mut map = BTreeMap::new();
    for stmt in lib.split(';') {
        let s = stmt.trim();
        let Some(rest) = s.strip_prefix("pub use ") else {
            continue;
        };
        let module = rest.split("::").next().unwrap_or("").trim().to_string();
        let items = rest.rsplit("::").next().unwrap_or("");
        for item in items.split([',', '{', '}']) {
            let item = item.trim();
            if !item.is_empty() {
                map.insert(item.to_string(), module.clone());
            }
        }
    }
    map
}

fn has_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let start = stack.iter().position(|s| s == m).unwrap_or(0);
                    let mut cycle = stack[start..].to_vec();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(m, g, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in graph.keys() {
        if state.get(n.as_str()).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(n, graph, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

/// (top-level graph, per-folder graphs of its files).
type Graphs = (
    BTreeMap<String, BTreeSet<String>>,
    BTreeMap<String, BTreeMap<String, BTreeSet<String>>>,
);

fn graphs() -> Graphs {
    let mut files = Vec::new();
    rust_files(Path::new(SRC), &mut files);
    let roots = root_reexports();
    let mut top: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut inner: BTreeMap<String, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for f in &files {
        let m = module_of(f);
        if m.is_empty() {
            continue; // lib.rs
        }
        let text = code(&std::fs::read_to_string(f).expect("read"));
        let me = m[0].clone();
        let deps = top.entry(me.clone()).or_default();
        for target in after(&text, "crate::") {
            let module = if target.starts_with(char::is_uppercase) {
                match roots.get(target) {
                    Some(module) => module.clone(),
                    None => continue,
                }
            } else {
                target.to_string()
            };
            if module != me {
                deps.insert(module);
            }
        }
        // files of one folder: `super::x` from a direct child, `crate::folder::x`
        if m.len() >= 2 {
            let folder = m[0].clone();
            let file = m[1].clone();
            let g = inner.entry(folder.clone()).or_default();
            let deps = g.entry(file.clone()).or_default();
            let mut targets: Vec<&str> = after(&text, &format!("crate::{folder}::"));
            if m.len() == 2 {
                targets.extend(after(&text, "super::"));
            }
            for t in targets {
                if t != file && !t.starts_with(char::is_uppercase) && t != "super" {
                    deps.insert(t.to_string());
                }
            }
        }
    }
    (top, inner)
}

#[test]
fn no_import_cycles_between_modules_or_files() {
    let (top, inner) = graphs();
    assert!(top.len() >= 8, "modules found: {:?}", top.keys());
    assert_eq!(has_cycle(&top), None, "top-level cycle; graph {top:#?}");
    for (folder, g) in &inner {
        // only the folder's own files are nodes (a `super::` from a file may name a re-export)
        let files: BTreeSet<&String> = g.keys().collect();
        let g: BTreeMap<String, BTreeSet<String>> = g
            .iter()
            .map(|(k, v)| {
                let v = v.iter().filter(|t| files.contains(t)).cloned().collect();
                (k.clone(), v)
            })
            .collect();
        assert_eq!(has_cycle(&g), None, "cycle in {folder}/: {g:#?}");
    }
}

#[test]
fn the_folders_keep_the_pipeline_order() {
    let (top, _) = graphs();
    let uses = |a: &str, b: &str| top.get(a).is_some_and(|d| d.contains(b));
    for geometric in ["geometry", "search", "table", "contact", "analysis"] {
        assert!(!uses("mechanics", geometric), "mechanics uses {geometric}");
        assert!(!uses("profile", geometric), "profile uses {geometric}");
    }
    for above in ["contact", "analysis"] {
        for below in ["profile", "geometry", "search", "table", "mechanics"] {
            assert!(!uses(below, above), "{below} uses {above}");
        }
    }
    assert!(!uses("contact", "analysis"), "contact uses analysis");
    // the element joins the pipeline
    for needed in ["geometry", "search", "table", "mechanics"] {
        assert!(
            uses("contact", needed),
            "contact does not use {needed}: {top:#?}"
        );
    }
}

#[test]
fn the_cycle_check_finds_a_cycle() {
    // positive control: a -> b -> c -> a
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (a, b) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")] {
        g.entry(a.into()).or_default().insert(b.into());
    }
    let c = has_cycle(&g).expect("a cycle");
    assert_eq!(c.first(), c.last());
    g.get_mut("c").unwrap().remove("a");
    assert_eq!(has_cycle(&g), None);
}
