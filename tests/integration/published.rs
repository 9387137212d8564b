//! Published numbers cannot drift from the code: `docs/regenerate.sh` writes every
//! sweep of `docs/data/`, these tests re-run one bin of each with its seed (the runs
//! are deterministic) and check the counts, and the tables of docs/reproduction.md
//! against the files they quote, Wilson intervals included.

use crate::binary::{ebt, root};

/// The `ebt` command lines of the regeneration script, with what they write.
fn script() -> Vec<(Vec<String>, Option<String>)> {
    let text = std::fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    text.lines()
        .filter_map(|l| l.strip_prefix("ebt "))
        .map(|l| {
            let l = l.trim_end_matches(" || true");
            let (cmd, out) = match l.split_once(" > ") {
                Some((c, o)) => (c, Some(o.trim().to_string())),
                None => (l, None),
            };
            (cmd.split_whitespace().map(String::from).collect(), out)
        })
        .collect()
}

fn data(name: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(root().join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}: run docs/regenerate.sh"));
    serde_json::from_str(&text).unwrap()
}

#[test]
fn the_docs_show_the_scripts_commands() {
    // The operating point's timeline runs are shown where it is discussed.
    let doc = ["docs/reproduction.md", "docs/operating-point.md"]
        .map(|d| std::fs::read_to_string(root().join(d)).unwrap())
        .join("\n");
    let lines = script();
    assert!(lines.len() >= 15, "{} commands", lines.len());
    for (cmd, out) in &lines {
        let mut line = format!("ebt {}", cmd.join(" "));
        if let Some(o) = out {
            line = format!("{line} > {o}");
        }
        assert!(
            doc.contains(&line),
            "neither docs/reproduction.md nor docs/operating-point.md shows\n{line}"
        );
    }
    // And every file of docs/data/ and docs/plots/ is written by the script.
    let mut written: Vec<String> = lines
        .iter()
        .flat_map(|(cmd, out)| {
            let plot = cmd
                .iter()
                .filter(|a| a.starts_with("docs/plots/") || a.starts_with("docs/data/"))
                .cloned();
            out.clone().into_iter().chain(plot).collect::<Vec<_>>()
        })
        .collect();
    // And what other commands of the script write (the operating point's digests).
    let text = std::fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    written.extend(
        (text.lines())
            .filter(|l| !l.starts_with("ebt ") && !l.starts_with('#'))
            .filter_map(|l| l.split_once(" > ").map(|(_, o)| o.trim().to_string())),
    );
    for dir in ["docs/data", "docs/plots"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let name = format!("{dir}/{}", e.unwrap().file_name().to_string_lossy());
            assert!(written.contains(&name), "nothing regenerates {name}");
        }
    }
}

/// The bin of a published sweep that is cheapest to re-run: the most successes
/// (a success ends early), the lowest index among equals.
fn cheapest(bins: &[serde_json::Value]) -> usize {
    let successes = |b: &serde_json::Value| b["successes"].as_u64().unwrap();
    (0..bins.len())
        .min_by_key(|&i| (std::cmp::Reverse(successes(&bins[i])), i))
        .unwrap()
}

#[test]
#[ignore = "long (every published sweep, about ten minutes): .ci/run runs it with --ignored"]
fn one_bin_of_every_published_sweep_replays() {
    let mut n = 0;
    for (cmd, out) in script() {
        let Some(out) = out.filter(|_| cmd[0] == "sweep") else {
            continue;
        };
        // The full Table II is re-run by tests/integration/piston.rs.
        if ["a", "b", "c"]
            .iter()
            .any(|x| out == format!("docs/data/table2_{x}.json"))
        {
            continue;
        }
        let file = data(&out);
        // A one-key sweep's bins, or a grid's cells (`--only-bin` takes a cell's index).
        let list = if file.get("cells").is_some() {
            "cells"
        } else {
            "bins"
        };
        let bins = file[list].as_array().unwrap();
        // Experiment D exists for its last bin, 2-5 mm, where its spiral's outer turns
        // are reached: that one is replayed, not the cheapest.
        let b = if out.starts_with("docs/data/table2_d") {
            bins.len() - 1
        } else {
            cheapest(bins)
        };
        let mut args: Vec<&str> = cmd.iter().map(String::as_str).collect();
        let bin = b.to_string();
        args.extend(["--only-bin", &bin]);
        let r = ebt(&args);
        assert_eq!(r.code, 0, "{}: {}", args.join(" "), r.stderr);
        let again: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(
            again[list][b],
            bins[b],
            "{list} {b} of {out} is not what `ebt {}` gives: run docs/regenerate.sh",
            cmd.join(" ")
        );
        n += 1;
    }
    assert!(n >= 7, "{n} sweeps replayed");
}

#[test]
#[ignore = "long (about a minute a study): .ci/run runs it with --ignored"]
fn the_first_trials_of_every_robustness_study_replay() {
    // A study's trial t draws from the seed and t alone: its first 20 are a run of 20's.
    const FIRST: usize = 20;
    let mut n = 0;
    for (cmd, out) in script() {
        let Some(out) = out.filter(|_| cmd[0] == "robustness") else {
            continue;
        };
        let file = data(&out);
        let runs = file["runs"].as_array().unwrap();
        let successes = runs.iter().filter(|r| r["outcome"] == "success").count() as u64;
        assert_eq!(file["successes"].as_u64(), Some(successes), "{out}");
        assert_eq!(file["trials"].as_u64(), Some(runs.len() as u64), "{out}");
        let mut args: Vec<String> = cmd.clone();
        let at = args.iter().position(|a| a == "--trials").unwrap() + 1;
        args[at] = FIRST.to_string();
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let r = ebt(&refs);
        assert_eq!(r.code, 0, "{}: {}", args.join(" "), r.stderr);
        let again: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(
            again["runs"].as_array().unwrap()[..],
            runs[..FIRST],
            "the first {FIRST} trials of {out} are not what `ebt {}` gives: run docs/regenerate.sh",
            args.join(" ")
        );
        n += 1;
    }
    assert!(n >= 4, "{n} robustness studies replayed");
}

/// The 95 % Wilson score interval of `k` successes in `n` trials (the one the plots
/// draw, `ebt_report::wilson`), in whole percent.
pub(crate) fn wilson(k: u64, n: u64) -> (u64, u64) {
    let (lo, hi) = ebt_report::wilson(k as usize, n as usize);
    ((lo * 100.0).round() as u64, (hi * 100.0).round() as u64)
}

/// A table cell `k/n (r %, lo-hi %)`.
fn cell(text: &str) -> Option<(u64, u64, u64, u64, u64)> {
    let (kn, rest) = text.trim().split_once(" (")?;
    let (k, n) = kn.split_once('/')?;
    let (r, ci) = rest.trim_end_matches(')').split_once(" %, ")?;
    let (lo, hi) = ci.trim_end_matches(" %").split_once('-')?;
    Some((
        k.trim_start_matches("**").parse().ok()?,
        n.parse().ok()?,
        r.parse().ok()?,
        lo.parse().ok()?,
        hi.parse().ok()?,
    ))
}

/// The tables of docs/reproduction.md that follow a `<!-- KIND: PATTERN -->` line:
/// each table's pattern and its body rows (the header and the rule skipped).
fn marked_tables(kind: &str) -> Vec<(String, Vec<String>)> {
    let doc = std::fs::read_to_string(root().join("docs/reproduction.md")).unwrap();
    let marker = format!("<!-- {kind}: ");
    let mut tables = Vec::new();
    let mut lines = doc.lines();
    while let Some(line) = lines.next() {
        let Some(pattern) = line
            .strip_prefix(marker.as_str())
            .and_then(|l| l.strip_suffix(" -->"))
        else {
            continue;
        };
        let rows = lines
            .by_ref()
            .skip_while(|l| !l.starts_with('|'))
            .take_while(|l| l.starts_with('|'))
            .skip(2)
            .map(String::from)
            .collect();
        tables.push((pattern.to_string(), rows));
    }
    tables
}

#[test]
fn the_tables_quote_their_data() {
    // `<!-- data: docs/data/table2_{}.json -->` precedes a table whose rows start
    // with the experiment's letter, one `k/n (r %, lo-hi %)` cell per bin.
    let tables = marked_tables("data");
    for (pattern, table) in &tables {
        let mut rows = 0;
        for row in table {
            let cells: Vec<&str> = row.split('|').map(str::trim).collect();
            let letter = cells[1].chars().next().unwrap_or(' ');
            if !"ABCD".contains(letter) || cells[1].len() > 1 && !cells[1].contains(' ') {
                continue;
            }
            let file = data(&pattern.replace("{}", &letter.to_ascii_lowercase().to_string()));
            let bins = file["bins"].as_array().unwrap();
            for (i, bin) in bins.iter().enumerate() {
                let (k, n, r, lo, hi) =
                    cell(cells[2 + i]).unwrap_or_else(|| panic!("`{}` in\n{row}", cells[2 + i]));
                let (want_k, want_n) = (
                    bin["successes"].as_u64().unwrap(),
                    bin["trials"].as_u64().unwrap(),
                );
                assert_eq!((k, n), (want_k, want_n), "{pattern} bin {i}: {row}");
                assert_eq!(r, (100 * k + n / 2) / n, "rate in {row}");
                assert_eq!((lo, hi), wilson(k, n), "Wilson interval in {row}");
            }
            rows += 1;
        }
        // A row for every experiment the data has (Table II's A, B and C, and D).
        let experiments = ["a", "b", "c", "d"]
            .iter()
            .filter(|x| root().join(pattern.replace("{}", x)).exists())
            .count();
        // A pattern that names no file would check nothing.
        assert!(
            experiments > 0,
            "`<!-- data: {pattern} -->` names no file of docs/data"
        );
        assert_eq!(
            rows, experiments,
            "{pattern}: a row per experiment with data"
        );
    }
    assert_eq!(
        tables.len(),
        5,
        "tables with data (Table II's three seeds, still, sum)"
    );
}

/// What a row of a counts table quotes in one bin, from its label: `rod strikes`
/// (strikes over trials), `B` (successes over trials) or `B among strikes` (the
/// strikes that succeeded over the strikes, `-` without any).
fn counts_cell(label: &str, bin: &serde_json::Value) -> String {
    let strike = &bin["contacts"]["rod_strike"];
    let strikes = strikes(bin);
    let n = bin["trials"].as_u64().unwrap();
    match label {
        "rod strikes" => format!("{strikes}/{n}"),
        l if l.ends_with(" among strikes") && strikes == 0 => "-".into(),
        l if l.ends_with(" among strikes") => {
            format!("{}/{strikes}", strike["successes"].as_u64().unwrap())
        }
        _ => format!("{}/{n}", bin["successes"].as_u64().unwrap()),
    }
}

/// A bin's rod strikes: the sweep writes every contact monitor of the world, so a
/// missing one is an error, not zero.
fn strikes(bin: &serde_json::Value) -> u64 {
    bin["contacts"]["rod_strike"]["trials"]
        .as_u64()
        .expect("a bin's contacts.rod_strike.trials")
}

#[test]
fn the_count_tables_quote_their_data() {
    // `<!-- counts: docs/data/offset_{}.json -->` precedes a table with a column per
    // bin and rows `rod strikes`, `A`, `B among strikes`, ...: plain counts.
    let tables = marked_tables("counts");
    for (pattern, rows) in &tables {
        let file = |x: &str| root().join(pattern.replace("{}", x));
        let experiments: Vec<&str> = ["a", "b", "c"]
            .into_iter()
            .filter(|x| file(x).exists())
            .collect();
        // B and C strike in the same trials (identical physics until C's retreat,
        // which a strike starts), so one `rod strikes` row serves both. A parts from
        // B once Shake acts, and its rod may strike later or not at all: the row
        // quotes B's strikes, A's are only its own `A among strikes`.
        let strikers: Vec<&str> = experiments.iter().copied().filter(|x| *x != "a").collect();
        let strikers = if strikers.is_empty() {
            experiments.clone()
        } else {
            strikers
        };
        let strikes_of = |x: &str| -> Vec<u64> {
            let data = data(&pattern.replace("{}", x));
            data["bins"]
                .as_array()
                .unwrap()
                .iter()
                .map(strikes)
                .collect()
        };
        for x in &strikers {
            assert_eq!(
                strikes_of(x),
                strikes_of(strikers[0]),
                "{pattern}: {x}'s strikes"
            );
        }
        for row in rows {
            let cells: Vec<&str> = row.split('|').map(str::trim).collect();
            let label = cells[1];
            let experiment = match label.strip_suffix(" among strikes").unwrap_or(label) {
                "rod strikes" => strikers[0].to_string(),
                x @ ("A" | "B" | "C") => x.to_ascii_lowercase(),
                l => panic!("{pattern}: a row `{l}`: say `rod strikes`, `B` or `B among strikes`"),
            };
            let letter = experiment.as_str();
            assert!(
                file(letter).exists(),
                "{pattern}: no data for the row `{label}`"
            );
            let data = data(&pattern.replace("{}", letter));
            let bins = data["bins"].as_array().unwrap();
            assert_eq!(
                cells.len(),
                bins.len() + 3,
                "{pattern}: a column per bin: {row}"
            );
            for (i, bin) in bins.iter().enumerate() {
                assert_eq!(
                    cells[2 + i],
                    counts_cell(label, bin),
                    "{pattern} bin {i}: {row}"
                );
            }
        }
        assert!(rows.len() >= 2, "{pattern}: {} rows", rows.len());
    }
    assert_eq!(tables.len(), 3, "count tables (offset, stiffness, swing)");
}

#[test]
fn the_sensitivity_tables_quote_their_maps() {
    // `<!-- grid: docs/data/map_NAME_{}.json -->` precedes a table with a row per
    // bin of the second key, a column per misalignment bin, and in each cell the
    // successes of A, B and C.
    let tables = marked_tables("grid");
    for (pattern, rows) in &tables {
        let maps: Vec<serde_json::Value> = ["a", "b", "c"]
            .iter()
            .map(|x| data(&pattern.replace("{}", x)))
            .collect();
        let keys = maps[0]["keys"].as_array().unwrap();
        let bins = |i: usize| {
            let mut edges: Vec<f64> = maps[0]["cells"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c["bins"][keys[i].as_str().unwrap()][0].as_f64().unwrap())
                .collect();
            edges.sort_by(f64::total_cmp);
            edges.dedup();
            edges.len()
        };
        let (columns, rows_want) = (bins(0), bins(1));
        assert_eq!(
            rows.len(),
            rows_want,
            "{pattern}: a row per bin of {}",
            keys[1]
        );
        for (j, row) in rows.iter().enumerate() {
            let cells: Vec<&str> = row.split('|').map(str::trim).collect();
            for i in 0..columns {
                // Cells are ordered with the first key (misalignment) slowest.
                let k = i * rows_want + j;
                let want: Vec<String> = maps
                    .iter()
                    .map(|m| m["cells"][k]["successes"].to_string())
                    .collect();
                assert_eq!(
                    cells[2 + i].split(", ").collect::<Vec<_>>(),
                    want,
                    "{pattern}: row {j}, column {i}: {row}"
                );
            }
        }
    }
    assert_eq!(tables.len(), 6, "sensitivity tables (one per study)");
}

#[test]
fn wilson_intervals_match_known_values() {
    // 0/20: 0-16 %; 20/20: 84-100 %; 10/20: 30-70 % (Wilson 1927, Agresti and Coull 1998).
    assert_eq!(wilson(0, 20), (0, 16));
    assert_eq!(wilson(20, 20), (84, 100));
    assert_eq!(wilson(10, 20), (30, 70));
}
