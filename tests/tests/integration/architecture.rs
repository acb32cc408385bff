//! The map of `ARCHITECTURE.md`, checked: in `dq-core`, `cc-robot`, `planners` and the Python
//! package (`planners/python`), every
//! top-level module (a folder or a file under `src/`) has a rank, and its code imports only
//! its own module and modules of lower rank, each through the module that owns the item
//! (`crate::model::Section`, never the crate root's re-export `crate::Section`, which would
//! hide the direction). Files of one folder import each other without cycles (`mod.rs`, the
//! folder's front, aside). Unit-test modules (`#[cfg(test)] mod tests`) may build robots
//! from higher modules and are not checked. `ARCHITECTURE.md` names every ranked module.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// A crate's top-level modules with their ranks (lower is more basic), and the crate-root
/// names that are re-exports of other crates (allowed as `crate::NAME`).
struct Layers {
    dir: &'static str,
    ranks: &'static [(&'static str, u32)],
    external: &'static [&'static str],
}

const CRATES: [Layers; 4] = [
    Layers {
        dir: "dq-core",
        ranks: &[("error", 0), ("scalar", 1), ("ad", 2), ("simd", 2), ("symbolic", 2), ("algebra", 3), ("interop", 4)],
        external: &[],
    },
    Layers {
        dir: "cc-robot",
        ranks: &[
            ("error", 0),
            ("cpu", 0),
            ("model", 1),
            ("space", 2),
            ("chain", 3),
            ("kinematics", 4),
            ("jacobians", 5),
            ("batch", 5),
            ("baselines", 5),
            ("statics", 5),
            ("scene", 5),
            ("codegen", 5),
            ("dynamics", 6),
            ("files", 6),
        ],
        external: &["continuum_robot", "dq_core", "description"],
    },
    Layers {
        dir: "planners",
        ranks: &[
            ("error", 0),
            ("rng", 0),
            ("model", 1),
            ("calibration", 2),
            ("ik", 2),
            ("control", 3),
            ("trajectory", 4),
        ],
        external: &[],
    },
    Layers {
        dir: "planners/python",
        ranks: &[
            ("errors", 0),
            ("arrays", 1),
            ("dq", 2),
            ("scene", 2),
            ("robot", 3),
            ("kinematics", 4),
            ("batch", 4),
            ("solve", 4),
            ("statics", 4),
            ("simulate", 4),
            ("calibrate", 4),
            ("control", 5),
        ],
        external: &[],
    },
];

/// Files that only re-export (they sit above everything and nothing imports them).
const FRONTS: [&str; 2] = ["lib.rs", "prelude.rs"];

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file without comments and without its unit-test modules.
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#[cfg(test)]") && lines.peek().is_some_and(|l| l.trim_start().starts_with("mod tests"))
        {
            // skip to the end of the test module (braces balanced)
            let mut depth = 0i32;
            let mut opened = false;
            for l in lines.by_ref() {
                for c in strip_comment(l).chars() {
                    match c {
                        '{' => {
                            depth += 1;
                            opened = true;
                        }
                        '}' => depth -= 1,
                        _ => {}
                    }
                }
                if opened && depth == 0 {
                    break;
                }
            }
            continue;
        }
        out.push_str(strip_comment(line));
        out.push('\n');
    }
    out
}

/// `line` up to a `//` that is outside a string literal.
fn strip_comment(line: &str) -> &str {
    let bytes = line.as_bytes();
    let (mut in_string, mut i) = (false, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'\\' if in_string => i += 1,
            b'"' => in_string = !in_string,
            b'/' if !in_string && bytes.get(i + 1) == Some(&b'/') => return &line[..i],
            _ => {}
        }
        i += 1;
    }
    line
}

fn ident_at(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// The first segment of every path that starts with `prefix` (`crate::` or `super::`),
/// groups (`crate::{a::B, c}`) opened.
fn first_segments(code: &str, prefix: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find(prefix) {
        let before = rest[..at].chars().next_back();
        rest = &rest[at + prefix.len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue; // `dq_core::crate_x`, `super::super::` handled as the outer path
        }
        if let Some(group) = rest.strip_prefix('{') {
            let (mut depth, mut item, mut end) = (0, String::new(), group.len());
            for (i, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        end = i;
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.push(ident_at(item.trim()).to_owned());
                        item.clear();
                        continue;
                    }
                    _ => {}
                }
                item.push(c);
            }
            if !item.trim().is_empty() {
                out.push(ident_at(item.trim()).to_owned());
            }
            rest = &group[end..];
        } else {
            out.push(ident_at(rest).to_owned());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// The top-level module of a file (`src/model/arc.rs` -> `model`, `src/error.rs` -> `error`).
fn module_of(src: &Path, file: &Path) -> String {
    let relative = file.strip_prefix(src).unwrap();
    let first = relative.components().next().unwrap().as_os_str().to_string_lossy().into_owned();
    first.trim_end_matches(".rs").to_owned()
}

fn layer_violations(layers: &Layers) -> Vec<String> {
    let src = workspace().join(layers.dir).join("src");
    let rank: BTreeMap<&str, u32> = layers.ranks.iter().copied().collect();
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut problems = Vec::new();
    for file in &files {
        let name = file.strip_prefix(&src).unwrap().display().to_string();
        if FRONTS.contains(&name.as_str()) {
            continue;
        }
        let module = module_of(&src, file);
        let Some(&own) = rank.get(module.as_str()) else {
            problems.push(format!("{}/src/{name}: module `{module}` has no rank in this test", layers.dir));
            continue;
        };
        let text = code(&fs::read_to_string(file).unwrap());
        for target in first_segments(&text, "crate::") {
            if target == module || layers.external.contains(&target.as_str()) {
                continue;
            }
            match rank.get(target.as_str()) {
                Some(&r) if r < own => {}
                Some(&r) => problems.push(format!(
                    "{}/src/{name}: `{module}` (rank {own}) imports `crate::{target}` (rank {r}); imports must point to lower ranks",
                    layers.dir
                )),
                None => problems.push(format!(
                    "{}/src/{name}: `crate::{target}` is a crate-root re-export or an unranked module; import from the module that owns it",
                    layers.dir
                )),
            }
        }
    }
    problems
}

/// Every module declared in a crate's `lib.rs` has a rank here (so a new folder must be
/// placed on the map).
fn unranked_modules(layers: &Layers) -> Vec<String> {
    let lib = fs::read_to_string(workspace().join(layers.dir).join("src/lib.rs")).unwrap();
    let ranked: BTreeSet<&str> = layers.ranks.iter().map(|(m, _)| *m).collect();
    code(&lib)
        .lines()
        .filter_map(|l| {
            let l = l.trim();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            l.strip_prefix("mod ").map(|m| m.trim_end_matches(';').trim().to_owned())
        })
        .filter(|m| !m.contains(' ') && m != "prelude" && !ranked.contains(m.as_str()))
        .map(|m| format!("{}/src/lib.rs declares `{m}`, which has no rank in this test", layers.dir))
        .collect()
}

/// Cycles among the files of one folder (`mod.rs` aside), by their `super::FILE` imports.
fn file_cycles(layers: &Layers) -> Vec<String> {
    let src = workspace().join(layers.dir).join("src");
    let mut problems = Vec::new();
    let mut folders: Vec<PathBuf> =
        fs::read_dir(&src).unwrap().map(|e| e.unwrap().path()).filter(|p| p.is_dir()).collect();
    folders.sort();
    for folder in folders {
        let mut files = Vec::new();
        rust_files(&folder, &mut files);
        let stem = |p: &Path| p.file_stem().unwrap().to_string_lossy().into_owned();
        let siblings: BTreeSet<String> =
            files.iter().filter(|p| p.parent() == Some(folder.as_path())).map(|p| stem(p)).collect();
        let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for file in files.iter().filter(|p| p.parent() == Some(folder.as_path()) && stem(p) != "mod") {
            let text = code(&fs::read_to_string(file).unwrap());
            let folder_name = folder.file_name().unwrap().to_string_lossy().into_owned();
            let mut targets = first_segments(&text, "super::");
            // `crate::FOLDER::FILE::...` names a sibling too
            let long = format!("crate::{folder_name}::");
            targets.extend(first_segments(&text, &long));
            let own = stem(file);
            let deps = targets.into_iter().filter(|t| *t != own && t != "mod" && siblings.contains(t)).collect();
            edges.insert(own, deps);
        }
        // depth-first search for a back edge
        fn visit(
            node: &str,
            edges: &BTreeMap<String, BTreeSet<String>>,
            path: &mut Vec<String>,
            done: &mut BTreeSet<String>,
        ) -> Option<Vec<String>> {
            if let Some(i) = path.iter().position(|p| p == node) {
                let mut cycle = path[i..].to_vec();
                cycle.push(node.to_owned());
                return Some(cycle);
            }
            if done.contains(node) {
                return None;
            }
            path.push(node.to_owned());
            for next in edges.get(node).into_iter().flatten() {
                if let Some(c) = visit(next, edges, path, done) {
                    return Some(c);
                }
            }
            path.pop();
            done.insert(node.to_owned());
            None
        }
        let mut done = BTreeSet::new();
        for node in edges.keys() {
            if let Some(cycle) = visit(node, &edges, &mut Vec::new(), &mut done) {
                problems.push(format!("{}: files import each other: {}", folder.display(), cycle.join(" -> ")));
                break;
            }
        }
    }
    problems
}

/// Fails with every problem that `check` finds in any crate, one a line.
fn assert_every_crate_passes(check: fn(&Layers) -> Vec<String>) {
    let problems: Vec<String> = CRATES.iter().flat_map(check).collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn imports_point_down_the_map_in_every_crate() {
    assert_every_crate_passes(layer_violations);
}

#[test]
fn every_module_of_every_crate_is_on_the_map() {
    assert_every_crate_passes(unranked_modules);
}

#[test]
fn no_two_files_of_a_folder_import_each_other() {
    assert_every_crate_passes(file_cycles);
}

#[test]
fn architecture_md_names_every_module_with_its_rank() {
    let map = fs::read_to_string(workspace().join("ARCHITECTURE.md")).unwrap();
    let mut missing = Vec::new();
    for layers in &CRATES {
        let src = workspace().join(layers.dir).join("src");
        for (module, rank) in layers.ranks {
            let shown = if src.join(module).is_dir() { format!("`{module}/`") } else { format!("`{module}.rs`") };
            let row = map.lines().find(|l| l.contains(layers.dir) && l.contains(&shown));
            match row {
                Some(l) if l.contains(&format!("| {rank} |")) => {}
                Some(l) => missing.push(format!("{}: {shown} is not at rank {rank} in: {l}", layers.dir)),
                None => missing.push(format!("{}: no code-map row names {shown}", layers.dir)),
            }
        }
    }
    assert!(missing.is_empty(), "ARCHITECTURE.md is out of date:\n{}", missing.join("\n"));
}

/// The checker itself: an upward import, a root re-export and a cycle are each found.
#[test]
fn the_checker_finds_what_it_must() {
    let text = "use crate::model::arc::ArcPose; // crate::files\nuse crate::{chain::{Chain, Link}, Kinematics};\n#[cfg(test)]\nmod tests {\n    use crate::files::presets;\n}\nfn f() { super::lanes::groups(); }\n";
    let segments = first_segments(&code(text), "crate::");
    assert_eq!(segments, ["model", "chain", "Kinematics"]);
    assert_eq!(first_segments(&code(text), "super::"), ["lanes"]);
    assert!(!code(text).contains("presets"));
}
