//! Every example in `docs/` is run: ```skill blocks must check (```skill,invalid
//! blocks must be refused), and ```console blocks must print what they show.

use crate::binary::{ebt, root};
use crate::cli::tempdir;

pub(crate) struct Block {
    pub(crate) info: String,
    pub(crate) body: String,
    pub(crate) doc: String,
    pub(crate) line: usize,
}

pub(crate) fn blocks() -> Vec<Block> {
    let mut out = Vec::new();
    let mut docs: Vec<_> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    docs.sort();
    for path in docs
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
    {
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = path.file_name().unwrap().to_string_lossy().into_owned();
        let mut open: Option<Block> = None;
        for (i, line) in text.lines().enumerate() {
            if let Some(info) = line.strip_prefix("```") {
                match open.take() {
                    Some(b) => out.push(b),
                    None => {
                        open = Some(Block {
                            info: info.trim().to_string(),
                            body: String::new(),
                            doc: doc.clone(),
                            line: i + 1,
                        });
                    }
                }
            } else if let Some(b) = &mut open {
                b.body.push_str(line);
                b.body.push('\n');
            }
        }
        assert!(open.is_none(), "{doc}: a code block is not closed");
    }
    out
}

#[test]
fn skill_examples_check() {
    let dir = tempdir();
    let mut n = 0;
    for b in blocks().iter().filter(|b| b.info.starts_with("skill")) {
        n += 1;
        let f = dir.join(format!("{}-{}.skill", b.doc, b.line));
        std::fs::write(&f, &b.body).unwrap();
        let run = ebt(&["check", f.to_str().unwrap()]);
        let want = if b.info == "skill,invalid" { 2 } else { 0 };
        assert_eq!(
            run.code, want,
            "{}:{}:\n{}{}",
            b.doc, b.line, b.body, run.stderr
        );
        if want == 0 {
            assert!(
                run.stderr.is_empty(),
                "{}:{} warns:\n{}",
                b.doc,
                b.line,
                run.stderr
            );
        }
    }
    assert!(n >= 10, "docs hold {n} skill examples");
}

#[test]
fn console_examples_print_what_they_show() {
    let mut n = 0;
    for b in blocks().iter().filter(|b| b.info == "console") {
        n += 1;
        let mut lines = b.body.lines();
        let cmd = lines
            .next()
            .unwrap()
            .strip_prefix("$ ebt ")
            .unwrap_or_else(|| panic!("{}:{}: starts with `$ ebt`", b.doc, b.line));
        let (cmd, want) = match cmd.split_once("# exit ") {
            Some((c, code)) => (c, code.trim().parse::<i32>().unwrap()),
            None => (cmd, 0),
        };
        let args: Vec<&str> = cmd.split_whitespace().collect();
        let run = ebt(&args);
        assert_eq!(
            run.code, want,
            "{}:{}: {cmd}\n{}",
            b.doc, b.line, run.stderr
        );
        let all = format!("{}{}", run.stdout, run.stderr);
        for expected in lines.map(str::trim).filter(|l| !l.is_empty()) {
            assert!(
                all.contains(expected),
                "{}:{}: `{cmd}` does not print\n{expected}\nbut:\n{all}",
                b.doc,
                b.line
            );
        }
    }
    assert!(n >= 5, "docs hold {n} console examples");
}

#[test]
fn world_reference_examples_apply() {
    let text = std::fs::read_to_string(root().join("docs/world.md")).unwrap();
    let sets: Vec<&str> = text
        .split_whitespace()
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0] == "--set")
        .map(|w| w[1])
        .collect();
    assert!(sets.len() >= 8, "{sets:?}");
    for set in sets {
        let r = ebt(&[
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--max-time",
            "0.1",
            "--set",
            set,
        ]);
        assert_ne!(r.code, 2, "--set {set}: {}", r.stderr);
    }
    let events: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("- { at:"))
        .collect();
    assert_eq!(events.len(), 2);
    let dir = tempdir();
    let world = dir.join("scripted.yaml");
    let block = std::fs::read_to_string(root().join("worlds/block.yaml")).unwrap();
    let script: String = events
        .iter()
        .map(|e| format!("  {}\n", e.split(" # ").next().unwrap()))
        .collect();
    std::fs::write(&world, format!("{block}\nscript:\n{script}")).unwrap();
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        world.to_str().unwrap(),
    ]);
    assert_ne!(r.code, 2, "{}", r.stderr);
}

/// Splits a command line into words, keeping "double-quoted" words whole.
fn words(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    for ch in line.chars() {
        match ch {
            '"' => quoted = !quoted,
            c if c.is_whitespace() && !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// docs/reproduction.md's commands (```sh blocks) are run: each `run --plot` and
/// each `curve` (from the checked-in sweep data) must redraw its checked-in SVG
/// byte for byte; sweeps run with one trial per bin (the full ones take minutes)
/// into a scratch directory, and must still feed `ebt curve`.
#[test]
fn reproduction_commands_regenerate_the_plots() {
    let dir = tempdir();
    let (mut plots, mut curves) = (0, 0);
    for b in blocks()
        .iter()
        .filter(|b| b.doc == "reproduction.md" && b.info == "sh")
    {
        for line in b.body.lines().filter(|l| l.starts_with("ebt ")) {
            let mut args = words(&line["ebt ".len()..]);
            let mut redirect = None;
            if let Some(i) = args.iter().position(|a| a == ">") {
                let name = std::path::Path::new(&args[i + 1]).file_name().unwrap();
                redirect = Some(dir.join(name));
                args.truncate(i);
            }
            let mut compare = None;
            for k in 0..args.len() {
                if let Some(name) = args[k].strip_prefix("docs/plots/") {
                    compare = Some(root().join(&args[k]));
                    args[k] = dir.join(name).display().to_string();
                }
                if k > 0 && args[k - 1] == "--trials" {
                    // A robustness study's indices need 20 trials (two a bin).
                    args[k] = if args[0] == "robustness" { "20" } else { "1" }.into();
                }
            }
            // Sweeps run one short trial per bin: they must run and feed the curves and
            // maps drawn from them; published.rs replays their published counts.
            if ["sweep", "robustness"].contains(&args[0].as_str())
                && !args.iter().any(|a| a == "--max-time")
            {
                args.extend(["--max-time".to_string(), "1".to_string()]);
            }
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            let run = ebt(&refs);
            assert!(
                run.code == 0 || (args[0] == "run" && run.code == 1),
                "reproduction.md:{}: {line}\n{}",
                b.line,
                run.stderr
            );
            if let Some(path) = redirect {
                std::fs::write(path, &run.stdout).unwrap();
            }
            if let Some(checked_in) = &compare {
                let drawn = std::fs::read(dir.join(checked_in.file_name().unwrap())).unwrap();
                assert!(
                    drawn == std::fs::read(checked_in).unwrap(),
                    "{} is not what `{line}` draws: regenerate it",
                    checked_in.display()
                );
            }
            match (args[0].as_str(), compare) {
                ("run", Some(_)) => plots += 1,
                ("curve" | "map" | "indices", Some(_)) => {
                    curves += 1;
                    // The one-trial sweeps just written feed the same command.
                    let mut again = args.clone();
                    for a in again.iter_mut().filter(|a| a.ends_with(".json")) {
                        let name = std::path::Path::new(a.as_str()).file_name().unwrap();
                        *a = dir.join(name).display().to_string();
                    }
                    let refs: Vec<&str> = again.iter().map(String::as_str).collect();
                    let run = ebt(&refs);
                    assert_eq!(run.code, 0, "{line} on one-trial sweeps: {}", run.stderr);
                }
                _ => {}
            }
        }
    }
    assert!(plots >= 3 && curves >= 2, "{plots} plots, {curves} curves");
}

/// The README's main job: the `cargo run` line a newcomer runs, through the binary.
#[test]
fn readme_main_job_succeeds() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let line = text
        .lines()
        .map(str::trim)
        .find_map(|l| l.strip_prefix("cargo run --release --locked -- "))
        .expect("the README shows the main job");
    let args: Vec<&str> = line.split_whitespace().collect();
    let run = ebt(&args);
    assert_eq!(run.code, 0, "{line}\n{}{}", run.stdout, run.stderr);
    assert!(run.stdout.starts_with("success:"), "{}", run.stdout);
}
