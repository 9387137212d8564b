//! `ebt fmt`: the shipped files and the docs' examples are in the canonical
//! layout; formatting is idempotent, keeps every comment in order, and keeps the
//! syntax tree (spans aside) of everything it formats; layout does not matter.

use std::io::Write;
use std::process::{Command, Stdio};

use proptest::prelude::*;

use crate::binary::{ebt, root};
use crate::docs::blocks;

#[path = "../../benches/gen.rs"]
#[allow(dead_code)]
mod generated;

/// The syntax tree of a text that parses, and whether it did.
fn tree(text: &str) -> Option<ebt_lang::ast::File> {
    let loaded = ebt_lang::load_str("t.skill", text.as_bytes());
    if loaded.diags.iter().any(ebt_lang::Diagnostic::is_error) {
        return None;
    }
    loaded.files.into_iter().next().map(|(_, f)| f)
}

/// The comments of a text, in order, without trailing blanks (outside strings).
fn comments(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let (mut in_string, mut escaped) = (false, false);
        for (i, c) in line.char_indices() {
            match c {
                _ if escaped => escaped = false,
                '\\' if in_string => escaped = true,
                '"' => in_string = !in_string,
                '#' if !in_string => {
                    out.push(line[i..].trim_end().to_string());
                    break;
                }
                _ => {}
            }
        }
    }
    out
}

/// Every skill text there is to format: shipped files, docs examples, the corpus
/// files that parse, a generated tree and a file with comments in odd places.
fn samples() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for dir in ["skills", "tests/integration/corpus"] {
        let mut paths: Vec<_> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "skill"))
            .collect();
        paths.sort();
        assert!(paths.len() >= 10, "{dir} holds {} skill files", paths.len());
        for p in paths {
            out.push((
                p.display().to_string(),
                std::fs::read_to_string(&p).unwrap(),
            ));
        }
    }
    for b in blocks().into_iter().filter(|b| b.info.starts_with("skill")) {
        out.push((format!("{}:{}", b.doc, b.line), b.body));
    }
    out.push(("generated".into(), generated::generate(20_000)));
    out.push(("odd comments".into(), ODD.into()));
    out
}

const ODD: &str = r#"# head

use "motions.skill"   # trailing use
skill a : T {   # after brace
    # leading params
    params { g: Gripper # inner trailing
       , f: 80 N, s: "a # not a comment" }
    pre { not not property(> g[ForceNorm], 10 N) relation(# odd
      seat, dx, g) }
    processor: RetryOnFail( Serial* , 3 )  # proc
    children {
        b,   # first child

        # second
        ConfigMotion(k.z: 0 N/m, # stiff
          x_off: [0, # inside a vector
          0, 0.2] m, c_F.z: -80 N) Wait(5 s)
        # dangling
    }
} # end a
skill b { children { MotionCtrl() } }
skill c { children { ConfigMotion(x_g: target, k.z: 0 N/m, kappa.z: 0 N*m/rad, c_F.z: -10 N, c_T.z: 0.5 N*m, v_max: 0.1 m/s) } }
# tail

# tail 2
"#;

#[test]
fn formatting_is_idempotent_and_keeps_the_tree_and_the_comments() {
    let mut formatted = 0;
    for (name, text) in samples() {
        let loaded = ebt_lang::load_str("t.skill", text.as_bytes());
        let parses = !loaded
            .diags
            .iter()
            .any(|d| d.code == ebt_lang::Code::Syntax);
        let Ok(once) = ebt_lang::format(&name, text.as_bytes()) else {
            assert!(!parses, "{name}: a file that parses is formatted");
            continue;
        };
        assert!(parses, "{name}: a file that does not parse is refused");
        let twice = ebt_lang::format(&name, once.as_bytes()).unwrap();
        assert_eq!(once, twice, "{name}: fmt(fmt(x)) = fmt(x)\n{once}");
        // A file with other errors (a bad escape) has no tree to compare, but is laid out.
        if let Some(before) = tree(&text) {
            assert_eq!(
                tree(&once).as_ref(),
                Some(&before),
                "{name}: same tree\n{once}"
            );
        }
        assert_eq!(
            comments(&once),
            comments(&text),
            "{name}: comments kept in order"
        );
        for line in once.lines().filter(|l| !l.contains('#')) {
            assert!(
                line.chars().count() <= ebt_lang::WIDTH || !line.contains(", "),
                "{name}: a list that could break passes {} columns: {line}",
                ebt_lang::WIDTH
            );
            assert_eq!(line, line.trim_end(), "{name}: no trailing blanks");
        }
        formatted += 1;
    }
    assert!(formatted >= 40, "only {formatted} samples parsed");
}

#[test]
fn comments_stay_beside_what_they_describe() {
    let out = ebt_lang::format("odd.skill", ODD.as_bytes()).unwrap();
    for expected in [
        "use \"motions.skill\"  # trailing use",
        "        g: Gripper  # inner trailing",
        "            k.z: 0 N/m,  # stiff",
        "    processor: RetryOnFail(Serial*, 3)  # proc",
        "        b  # first child",
        "}  # end a",
        "        not not property(> g[ForceNorm] 10 N)",
        "        s: \"a # not a comment\"",
    ] {
        assert!(
            out.lines().any(|l| l == expected),
            "missing `{expected}` in\n{out}"
        );
    }
    // The blank line before `# second` is kept; the vector's comment moves before its argument.
    assert!(out.contains("first child\n\n        # second\n"), "{out}");
    assert!(
        out.contains("            # inside a vector\n            x_off: [0, 0, 0.2] m,"),
        "{out}"
    );
    // A long list breaks one element per line; `MotionCtrl()` loses its empty parentheses.
    assert!(
        out.contains("    children {\n        ConfigMotion(\n            x_g: target,\n"),
        "{out}"
    );
    assert!(out.contains("children { MotionCtrl }"), "{out}");
}

#[test]
fn shipped_files_and_doc_examples_are_in_the_canonical_layout() {
    let mut args = vec!["fmt".to_string(), "--check".to_string()];
    let mut paths: Vec<_> = std::fs::read_dir(root().join("skills"))
        .unwrap()
        .map(|e| e.unwrap().path().display().to_string())
        .collect();
    paths.sort();
    args.extend(paths);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = ebt(&args);
    assert_eq!(run.code, 0, "run `ebt fmt skills/*.skill`:\n{}", run.stdout);
    let mut seen = 0;
    for b in blocks().into_iter().filter(|b| b.info == "skill") {
        let out = ebt_lang::format("doc.skill", b.body.as_bytes()).unwrap();
        assert_eq!(
            out, b.body,
            "{}:{}: the example is not in the canonical layout",
            b.doc, b.line
        );
        seen += 1;
    }
    assert!(seen >= 5, "only {seen} skill examples in docs/");
}

#[test]
fn check_lists_what_would_change_and_a_broken_file_is_refused() {
    let dir = crate::cli::tempdir();
    let messy = dir.join("messy.skill");
    std::fs::write(&messy, "skill a{children{MotionCtrl}}").unwrap();
    let tidy = dir.join("tidy.skill");
    std::fs::write(&tidy, "skill a {\n    children { MotionCtrl }\n}\n").unwrap();
    let (m, t) = (messy.display().to_string(), tidy.display().to_string());
    let run = ebt(&["fmt", "--check", &m, &t]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert_eq!(run.stdout.trim(), m, "only the file that differs is listed");
    assert_eq!(
        std::fs::read_to_string(&messy).unwrap(),
        "skill a{children{MotionCtrl}}"
    );
    let run = ebt(&["fmt", &m, &t]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(
        std::fs::read_to_string(&messy).unwrap(),
        std::fs::read_to_string(&tidy).unwrap()
    );
    let broken = dir.join("broken.skill");
    std::fs::write(&broken, "skill a {\n    children { MotionCtrl\n").unwrap();
    let run = ebt(&["fmt", &broken.display().to_string()]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("broken.skill:2:"), "{}", run.stderr);
    assert_eq!(
        std::fs::read_to_string(&broken).unwrap(),
        "skill a {\n    children { MotionCtrl\n"
    );
    // Standard input to standard output.
    let mut child = Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(["fmt", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"skill a{children{MotionCtrl}}")
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        String::from_utf8(out.stdout).unwrap(),
        std::fs::read_to_string(&tidy).unwrap()
    );
}

/// A canonical text with its comments removed, its line breaks and blanks
/// between tokens changed: whitespace that the grammar ignores.
fn relayout(text: &str, choices: &[u8]) -> String {
    let mut out = String::new();
    let mut k = 0;
    let mut pick = || {
        k += 1;
        choices[k % choices.len()]
    };
    let lines: Vec<&str> = text
        .lines()
        .map(|l| l.split(" #").next().unwrap_or(l))
        .collect();
    for (i, line) in lines.iter().enumerate() {
        let line = if line.trim_start().starts_with('#') {
            ""
        } else {
            line
        };
        let mut rebuilt = String::new();
        for (j, part) in line.split(", ").enumerate() {
            if j > 0 {
                rebuilt.push_str([",", ", ", " ,\t", ",\n  "][pick() as usize % 4]);
            }
            rebuilt.push_str(part);
        }
        out.push_str(&rebuilt.replace("{ ", ["{", "{ ", "{\n"][pick() as usize % 3]));
        let next_blank = lines.get(i + 1).is_none_or(|l| l.trim().is_empty());
        out.push_str(if line.trim().is_empty() || next_blank {
            "\n"
        } else {
            [" ", "\n", "\n\t  "][pick() as usize % 3]
        });
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn layout_does_not_change_the_result(choices in prop::collection::vec(any::<u8>(), 1..64), which in 0usize..13) {
        let mut paths: Vec<_> = std::fs::read_dir(root().join("skills")).unwrap().map(|e| e.unwrap().path()).collect();
        paths.sort();
        let text = std::fs::read_to_string(&paths[which % paths.len()]).unwrap();
        let bare = ebt_lang::format("t.skill", relayout(&text, &[0]).as_bytes()).unwrap();
        let mangled = relayout(&text, &choices);
        prop_assert_eq!(tree(&mangled), tree(&text), "the mangling keeps the tree:\n{}", mangled);
        let out = ebt_lang::format("t.skill", mangled.as_bytes()).unwrap();
        prop_assert_eq!(out, bare);
    }
}
