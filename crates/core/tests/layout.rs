//! The core's folders are its pipeline (README "Layout"): no import cycles between the
//! top-level modules nor between the files of any folder at any depth, and the pipeline order
//! holds (mechanics independent of the geometry, nothing but `contact` and `analysis` above
//! the table, nothing using `analysis`). Read from the sources: every path written in the
//! code (`crate::`, `super::`, `self::`, a folder module's bare `child::`, brace groups
//! expanded, a folder's re-exports followed to the file that defines the item). A child
//! naming an item its folder's `mod.rs` itself defines is allowed (a type defined in
//! `mod.rs` with its methods in the children, as in `table/`): that is the folder's face, not
//! a cycle between files.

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

/// A dependency graph: node -> the nodes it uses.
type Graph = BTreeMap<String, BTreeSet<String>>;

/// The module tree read from the sources: each module's children and, for folder modules,
/// the items its `pub use child::...` re-exports name (item -> child).
struct Tree {
    children: BTreeMap<Vec<String>, BTreeSet<String>>,
    reexports: BTreeMap<Vec<String>, BTreeMap<String, String>>,
}

/// Every full path written in `text` that starts with an identifier followed by `::`, with
/// brace groups expanded (`super::{a::X, b}` gives `super::a::X` and `super::b`).
fn paths(text: &str) -> Vec<Vec<String>> {
    let b = text.as_bytes();
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = ident(b[i]) && (i == 0 || !(ident(b[i - 1]) || b[i - 1] == b':'));
        if starts {
            let (mut list, end) = parse_path(b, i);
            if list.iter().any(|p| p.len() >= 2) {
                out.append(&mut list);
            }
            i = end.max(i + 1);
        } else {
            i += 1;
        }
    }
    out
}

/// Parses `a::b::{c, d::e}` from byte `i`: the expanded paths and the end position.
fn parse_path(b: &[u8], mut i: usize) -> (Vec<Vec<String>>, usize) {
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let skip_ws = |mut i: usize| {
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        i
    };
    let mut prefix = Vec::new();
    loop {
        i = skip_ws(i);
        let s = i;
        while i < b.len() && ident(b[i]) {
            i += 1;
        }
        if s == i {
            break;
        }
        prefix.push(String::from_utf8_lossy(&b[s..i]).to_string());
        let j = skip_ws(i);
        if b[j..].starts_with(b"::") {
            i = skip_ws(j + 2);
            if i < b.len() && b[i] == b'{' {
                // a group: each comma-separated member is a path under the prefix
                let mut out = Vec::new();
                i += 1;
                loop {
                    i = skip_ws(i);
                    if i >= b.len() || b[i] == b'}' {
                        return (out, i + 1);
                    }
                    if b[i] == b',' {
                        i += 1;
                        continue;
                    }
                    let (members, end) = parse_path(b, i);
                    for m in members {
                        let mut full = prefix.clone();
                        if m != ["self"] {
                            full.extend(m);
                        }
                        out.push(full);
                    }
                    i = end.max(i + 1);
                }
            }
        } else {
            break;
        }
    }
    (vec![prefix], i)
}

/// The module a path written in module `m` (`is_folder`: the file is that module's
/// `mod.rs`/`lib.rs`) refers to, as far as the tree can follow it (re-exports followed one
/// level); `None` for paths outside the crate (std, nalgebra, a type's associated items).
fn resolve(tree: &Tree, m: &[String], is_folder: bool, path: &[String]) -> Option<Vec<String>> {
    let (mut at, rest): (Vec<String>, &[String]) = match path[0].as_str() {
        "crate" => (Vec::new(), &path[1..]),
        "self" => (m.to_vec(), &path[1..]),
        "super" => {
            let mut at = m.to_vec();
            let mut k = 0;
            while k < path.len() && path[k] == "super" {
                at.pop();
                k += 1;
            }
            (at, &path[k..])
        }
        first => {
            let own = tree.children.get(m).is_some_and(|c| c.contains(first));
            if is_folder && own {
                (m.to_vec(), path)
            } else {
                return None;
            }
        }
    };
    for name in rest {
        if tree.children.get(&at).is_some_and(|c| c.contains(name)) {
            at.push(name.clone());
        } else if let Some(child) = tree.reexports.get(&at).and_then(|r| r.get(name)) {
            at.push(child.clone());
            break;
        } else {
            break;
        }
    }
    Some(at)
}

/// The module tree of `src` and every Rust file's module path, whether it is a folder
/// module, and its code.
fn read_sources() -> (Tree, Vec<(Vec<String>, bool, String)>) {
    let mut files = Vec::new();
    rust_files(Path::new(SRC), &mut files);
    let mut tree = Tree {
        children: BTreeMap::new(),
        reexports: BTreeMap::new(),
    };
    let mut sources = Vec::new();
    for f in &files {
        let m = module_of(f);
        let is_folder = f
            .file_name()
            .is_some_and(|n| n == "mod.rs" || n == "lib.rs");
        if let Some((last, parent)) = m.split_last() {
            tree.children
                .entry(parent.to_vec())
                .or_default()
                .insert(last.clone());
        }
        sources.push((
            m,
            is_folder,
            code(&std::fs::read_to_string(f).expect("read")),
        ));
    }
    for (m, is_folder, text) in &sources {
        if !is_folder {
            continue;
        }
        let mut map = BTreeMap::new();
        for stmt in text.split(';') {
            let Some(rest) = stmt.trim().strip_prefix("pub use ") else {
                continue;
            };
            for p in paths(rest) {
                let Some(target) = resolve(&tree, m, true, &p) else {
                    continue;
                };
                if target.len() > m.len() && target.starts_with(m) {
                    map.insert(p.last().expect("a path").clone(), target[m.len()].clone());
                }
            }
        }
        tree.reexports.insert(m.clone(), map);
    }
    (tree, sources)
}

/// The folder graphs: for every folder module (`""` the crate root, `"mechanics/creep"`, ...)
/// its children as nodes, plus `(mod)` for the folder's own `mod.rs` code; an edge for every
/// path one child's code writes into another child (re-exports followed). A folder's
/// `pub use` lines are its facade and make no edge.
fn folder_graphs() -> BTreeMap<String, Graph> {
    let (tree, sources) = read_sources();
    graphs_of(&tree, &sources)
}

/// [`folder_graphs`] of a given tree and sources.
fn graphs_of(tree: &Tree, sources: &[(Vec<String>, bool, String)]) -> BTreeMap<String, Graph> {
    let mut graphs: BTreeMap<String, Graph> = BTreeMap::new();
    for (m, is_folder, text) in sources {
        let body: String = text
            .split(';')
            .filter(|s| !s.trim().starts_with("pub use "))
            .collect::<Vec<_>>()
            .join(";");
        for p in paths(&body) {
            let Some(target) = resolve(tree, m, *is_folder, &p) else {
                continue;
            };
            // every folder that holds both the file and the target
            for d in 0..=m.len() {
                let folder = &m[..d];
                if !target.starts_with(folder) {
                    break;
                }
                let from = if d == m.len() {
                    if !is_folder {
                        break;
                    }
                    "(mod)".to_string()
                } else {
                    m[d].clone()
                };
                let to = if target.len() > d {
                    target[d].clone()
                } else {
                    "(mod)".to_string()
                };
                if from != to {
                    graphs
                        .entry(folder.join("/"))
                        .or_default()
                        .entry(from)
                        .or_default()
                        .insert(to);
                }
            }
        }
    }
    graphs
}

/// A folder graph without the edges into the folder's own `mod.rs` items: a child that
/// implements methods on a type its parent defines (`table/`: `ContactTable` in `mod.rs`,
/// its lookup, jump and file code in the children) is the folder's face at work, not a
/// cycle between files.
fn between_files(g: &Graph) -> Graph {
    g.iter()
        .map(|(k, v)| {
            (
                k.clone(),
                v.iter().filter(|t| *t != "(mod)").cloned().collect(),
            )
        })
        .collect()
}

/// The top-level graph: module -> the top-level modules it uses.
fn top_graph() -> Graph {
    folder_graphs().remove("").unwrap_or_default()
}

#[test]
fn no_import_cycles_between_modules_or_files() {
    let graphs = folder_graphs();
    let top = graphs.get("").expect("the crate root");
    assert!(top.len() >= 8, "modules found: {:?}", top.keys());
    assert!(
        graphs.contains_key("mechanics/creep"),
        "{:?}",
        graphs.keys()
    );
    let cycles: Vec<(String, Vec<String>)> = graphs
        .iter()
        .filter_map(|(folder, g)| has_cycle(&between_files(g)).map(|c| (folder.clone(), c)))
        .collect();
    assert!(
        cycles.is_empty(),
        "import cycles (folder, cycle): {cycles:?}"
    );
}

#[test]
fn the_folders_keep_the_pipeline_order() {
    let top = top_graph();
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

#[test]
fn the_reader_finds_a_cycle_two_folders_deep() {
    // positive control of the source reader, on files two folders deep as in
    // mechanics/creep/: `fastsim` names `super::types::{...}` in a brace group and `types`
    // names `super::fastsim::...`: a cycle between sibling files. A child naming its parent's
    // own item (`super::CreepSolver`) is seen, as an edge into `(mod)`, and not counted.
    let v = |p: &str| -> Vec<String> {
        p.split('/')
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect()
    };
    let mut children: BTreeMap<Vec<String>, BTreeSet<String>> = BTreeMap::new();
    for (parent, child) in [
        ("", "mechanics"),
        ("mechanics", "creep"),
        ("mechanics/creep", "fastsim"),
        ("mechanics/creep", "types"),
    ] {
        children.entry(v(parent)).or_default().insert(child.into());
    }
    let tree = Tree {
        children,
        reexports: BTreeMap::new(),
    };
    let p = paths("use super::{CreepSolver, types::{CreepInput, self}};");
    assert_eq!(p.len(), 3, "{p:?}");
    let fastsim = v("mechanics/creep/fastsim");
    let targets: Vec<_> = p
        .iter()
        .map(|p| resolve(&tree, &fastsim, false, p))
        .collect();
    assert_eq!(
        targets,
        [
            Some(v("mechanics/creep")),
            Some(v("mechanics/creep/types")),
            Some(v("mechanics/creep/types"))
        ]
    );
    let creep_mod = (
        v("mechanics/creep"),
        true,
        "use fastsim::fastsim_into;\nfn f() { fastsim_into(); }".to_string(),
    );
    let types = (
        v("mechanics/creep/types"),
        false,
        "fn g() { super::fastsim::fastsim_into(); }".to_string(),
    );
    let fastsim_src = (
        fastsim.clone(),
        false,
        "use super::{CreepSolver, types::CreepInput};".to_string(),
    );
    let g = graphs_of(&tree, &[creep_mod.clone(), types, fastsim_src.clone()]);
    let creep = &g["mechanics/creep"];
    assert!(creep["fastsim"].contains("(mod)"), "{creep:#?}");
    assert!(has_cycle(&between_files(creep)).is_some(), "{creep:#?}");
    // with `types` a leaf the cycle is gone; the edge into the parent stays uncounted
    let leaf = (v("mechanics/creep/types"), false, String::new());
    let g = graphs_of(&tree, &[creep_mod, leaf, fastsim_src]);
    assert_eq!(
        has_cycle(&between_files(&g["mechanics/creep"])),
        None,
        "{g:#?}"
    );
}
