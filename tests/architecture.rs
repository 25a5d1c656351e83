//! docs/ARCHITECTURE.md is a map: every path it names must exist.
//!
//! A path is a backquoted token that contains a `/` or ends in a file
//! extension the repository uses (`.rs`, `.md`, `.toml`, `.py`, `.sh`,
//! `.json`, `.csv`, `.pyi`), read from the repository root; one level of
//! braces expands (`crates/cli/src/{check,localize}.rs` names two files).
//! Markdown links are read from docs/. A map that names a file that moved
//! fails here instead of misleading its reader.

use std::path::{Path, PathBuf};

const EXTENSIONS: [&str; 8] = [".rs", ".md", ".toml", ".py", ".sh", ".json", ".csv", ".pyi"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The backquoted tokens of `text` that name paths.
fn named_paths(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (k, piece) in text.split('`').enumerate() {
        // Odd pieces are inside backquotes.
        if k % 2 == 0 || piece.contains(char::is_whitespace) || piece.contains("::") {
            continue;
        }
        let looks_like_path = piece.contains('/') || EXTENSIONS.iter().any(|e| piece.ends_with(e));
        let plain = piece
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-./{},".contains(c));
        if looks_like_path && plain && !piece.starts_with('-') {
            out.extend(expand(piece));
        }
    }
    out
}

/// One level of `{a,b}` expanded.
fn expand(token: &str) -> Vec<String> {
    match (token.find('{'), token.find('}')) {
        (Some(open), Some(close)) if open < close => token[open + 1..close]
            .split(',')
            .map(|alt| format!("{}{alt}{}", &token[..open], &token[close + 1..]))
            .collect(),
        _ => vec![token.to_string()],
    }
}

/// The targets of the markdown links of `text` that point into the repository.
fn linked_paths(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .map(|target| target.split('#').next().unwrap_or("").to_string())
        .filter(|t| !t.is_empty() && !t.contains("://"))
        .collect()
}

#[test]
fn every_path_the_architecture_map_names_exists() {
    let root = root();
    let map = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).expect("the map");
    let named = named_paths(&map);
    assert!(
        named.len() > 20,
        "the map names paths ({} found)",
        named.len()
    );
    let missing: Vec<_> = named
        .iter()
        .filter(|p| !root.join(p.trim_end_matches('/')).exists())
        .collect();
    assert!(
        missing.is_empty(),
        "docs/ARCHITECTURE.md names paths that do not exist: {missing:?}"
    );
    let broken: Vec<_> = linked_paths(&map)
        .into_iter()
        .filter(|p| !root.join("docs").join(p).exists())
        .collect();
    assert!(
        broken.is_empty(),
        "docs/ARCHITECTURE.md links to missing files: {broken:?}"
    );
}

#[test]
fn the_path_reader_finds_paths_and_only_paths() {
    let text = "`crates/cli/src/{check,localize}.rs` and `Region` and `a::b` and `--json x` and `docs/x.md`";
    assert_eq!(
        named_paths(text),
        [
            "crates/cli/src/check.rs",
            "crates/cli/src/localize.rs",
            "docs/x.md"
        ]
    );
    assert_eq!(
        linked_paths("see [g](geometry.md#margins) and [w](https://x.org/a)"),
        ["geometry.md"]
    );
    assert!(Path::new(&root()).join("Cargo.toml").exists());
}
