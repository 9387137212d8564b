//! The operating point's Fig. 8 timeline (docs/operating-point.md): the three runs
//! that `docs/regenerate.sh` traces into `docs/data/timeline_*.csv` replay byte for
//! byte, each event lands within the paper's tolerance, the table quotes the traces,
//! and the parameter files are the ones the timeline was computed with.

use crate::binary::{ebt, root};

/// Fig. 8's timesteps, one per eBT tick (20 Hz, docs/operating-point.md Sec. 3):
/// the text's, and the caption's where it gives another.
struct PaperEvent {
    experiment: char,
    event: &'static str,
    text: Option<(u64, u64)>,
    caption: Option<u64>,
}

const fn at(
    experiment: char,
    event: &'static str,
    text: Option<(u64, u64)>,
    caption: Option<u64>,
) -> PaperEvent {
    PaperEvent {
        experiment,
        event,
        text,
        caption,
    }
}

/// "The first stage (0-120 timesteps) reflects the horizontal alignment phase", ...
const PAPER: [PaperEvent; 12] = [
    at('A', "alignment ends", Some((120, 120)), None),
    at('A', "inserted", Some((200, 200)), None),
    at('B', "alignment ends", Some((120, 120)), None),
    at('B', "head contact", Some((200, 200)), None),
    at('B', "Shake starts", Some((220, 220)), Some(200)),
    at('B', "inserted", None, None),
    at('C', "alignment ends", Some((100, 100)), None),
    at('C', "rod strike", Some((150, 170)), None),
    at('C', "CheckCollision starts", None, Some(160)),
    at('C', "second push starts", Some((250, 250)), None),
    at('C', "Shake starts", Some((370, 370)), Some(350)),
    at('C', "inserted", None, None),
];

/// The largest disagreement of the paper's own text and caption (B's Shake at 220
/// against ~200, C's at 370 against ~350).
const TOLERANCE: u64 = 20;

/// One tick of a CSV trace.
struct Tick {
    z: f64,
    force_norm: f64,
    active: String,
}

fn trace(text: &str) -> Vec<Tick> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (z, f, a) = (col("z"), col("force_norm"), col("active"));
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            Tick {
                z: c[z].parse().unwrap(),
                force_norm: c[f].parse().unwrap(),
                active: c[a].to_string(),
            }
        })
        .collect()
}

/// The tick of each event of a run, `None` where it never happened.
fn events(ticks: &[Tick]) -> Vec<(&'static str, Option<usize>)> {
    let first =
        |from: usize, p: &dyn Fn(&Tick) -> bool| (from..ticks.len()).find(|&i| p(&ticks[i]));
    let has = |t: &Tick, skill: &str| {
        t.active
            .split(';')
            .any(|p| p.contains(&format!("/{skill}/")))
    };
    let push = first(0, &|t| has(t, "push"));
    let contact = first(0, &|t| t.force_norm > 10.0);
    let retreat = first(0, &|t| has(t, "check_collision"));
    let second = retreat.and_then(|r| first(r, &|t| has(t, "push") && !has(t, "check_collision")));
    vec![
        ("alignment ends", push),
        ("head contact", contact.filter(|_| retreat.is_none())),
        ("rod strike", contact.filter(|_| retreat.is_some())),
        ("CheckCollision starts", retreat),
        ("second push starts", second),
        ("Shake starts", first(0, &|t| has(t, "shake"))),
        ("inserted", first(0, &|t| has(t, "done"))),
    ]
}

/// The `ebt run` lines of docs/regenerate.sh that write `docs/data/timeline_X.csv`.
fn timeline_runs() -> Vec<(char, Vec<String>)> {
    let script = std::fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    let runs: Vec<(char, Vec<String>)> = script
        .lines()
        .filter_map(|l| l.strip_prefix("ebt run "))
        .filter(|l| l.contains("docs/data/timeline_"))
        .map(|l| {
            let args: Vec<String> = l
                .trim_end_matches(" || true")
                .split_whitespace()
                .map(String::from)
                .collect();
            let out = args
                .iter()
                .find(|a| a.starts_with("docs/data/timeline_"))
                .unwrap();
            let letter = out
                .trim_start_matches("docs/data/timeline_")
                .chars()
                .next()
                .unwrap();
            (letter.to_ascii_uppercase(), args)
        })
        .collect();
    assert_eq!(
        runs.len(),
        3,
        "one timeline run per experiment in docs/regenerate.sh"
    );
    runs
}

fn published(letter: char) -> Vec<Tick> {
    let name = format!("docs/data/timeline_{}.csv", letter.to_ascii_lowercase());
    let text = std::fs::read_to_string(root().join(&name))
        .unwrap_or_else(|e| panic!("{name}: {e}: run docs/regenerate.sh"));
    trace(&text)
}

#[test]
fn the_timeline_runs_replay() {
    let dir = crate::cli::tempdir();
    for (letter, args) in timeline_runs() {
        let out = dir.join(format!("{letter}.csv"));
        let mut args = args.clone();
        let at = args
            .iter()
            .position(|a| a.starts_with("docs/data/timeline_"))
            .unwrap();
        let published = root().join(&args[at]);
        args[at] = out.to_string_lossy().into_owned();
        let mut full = vec!["run".to_string()];
        full.extend(args);
        let r = ebt(&full.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(r.code <= 1, "{}", r.stderr);
        let again = std::fs::read_to_string(&out).unwrap();
        let want = std::fs::read_to_string(&published).unwrap();
        assert!(
            again == want,
            "{} is not what its line in docs/regenerate.sh gives: run docs/regenerate.sh",
            published.display()
        );
    }
}

#[test]
fn every_event_is_within_the_tolerance_of_the_paper() {
    for (letter, _) in timeline_runs() {
        let ev = events(&published(letter));
        let tick = |name: &str| ev.iter().find(|(n, _)| *n == name).unwrap().1;
        for p in PAPER.iter().filter(|p| p.experiment == letter) {
            let Some(got) = tick(p.event) else {
                // Only an insertion after Shake may be missing: it depends on the search's reach.
                assert_eq!(
                    p.event, "inserted",
                    "{letter}: `{}` never happened",
                    p.event
                );
                continue;
            };
            let got = got as u64;
            let near = |(lo, hi): (u64, u64)| got + TOLERANCE >= lo && got <= hi + TOLERANCE;
            let ok = match (p.text, p.caption) {
                (None, None) => true,
                (text, caption) => text.is_some_and(near) || caption.is_some_and(|c| near((c, c))),
            };
            assert!(
                ok,
                "{letter}: `{}` at tick {got}, the paper's {:?} (caption {:?}) +-{TOLERANCE}",
                p.event, p.text, p.caption
            );
        }
        // The order of the paper's story.
        let order: Vec<u64> = [
            "alignment ends",
            "head contact",
            "rod strike",
            "CheckCollision starts",
            "second push starts",
            "Shake starts",
            "inserted",
        ]
        .iter()
        .filter_map(|n| tick(n).map(|t| t as u64))
        .collect();
        assert!(
            order.is_sorted(),
            "{letter}: events out of order: {order:?}"
        );
    }
}

#[test]
fn the_stall_is_about_2_mm_above_the_target() {
    // "the z-position stabilizes at around 2 mm": B's tool point when Shake starts,
    // above the target (the hole of worlds/piston.yaml, block z 0.30 + 0.118 m).
    let ticks = published('B');
    let shake = events(&ticks)
        .iter()
        .find(|(n, _)| *n == "Shake starts")
        .unwrap()
        .1
        .unwrap();
    let above = (ticks[shake].z - 0.418) * 1e3;
    assert!(
        (1.5..=2.5).contains(&above),
        "B stalls {above:.2} mm above the target"
    );
}

#[test]
fn the_table_quotes_the_traces() {
    // `<!-- timeline -->` precedes a table: experiment | event | paper | ebt run | ...
    let doc = std::fs::read_to_string(root().join("docs/operating-point.md")).unwrap();
    let rows: Vec<&str> = doc
        .lines()
        .skip_while(|l| *l != "<!-- timeline -->")
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .collect();
    assert!(
        !rows.is_empty(),
        "docs/operating-point.md has no `<!-- timeline -->` table"
    );
    let mut checked = 0;
    for (letter, _) in timeline_runs() {
        for (name, tick) in events(&published(letter)) {
            let row = rows.iter().find(|r| {
                let c: Vec<&str> = r.split('|').map(str::trim).collect();
                c[1] == letter.to_string() && c[2] == name
            });
            let Some(row) = row else {
                assert!(
                    tick.is_none(),
                    "{letter}: `{name}` at tick {tick:?} is not in the table"
                );
                continue;
            };
            let c: Vec<&str> = row.split('|').map(str::trim).collect();
            let want = tick.map_or("never".to_string(), |t| t.to_string());
            assert_eq!(
                c[4], want,
                "{letter} `{name}`: the table says {}, the trace {want}",
                c[4]
            );
            checked += 1;
        }
    }
    assert_eq!(
        checked,
        rows.len(),
        "every row of the table is an event of a trace"
    );
}

#[test]
fn the_parameters_are_the_ones_the_timeline_was_computed_with() {
    // docs/regenerate.sh writes the files' digests beside the traces: changing a
    // parameter of the operating point without regenerating fails here.
    let out = std::process::Command::new("sha256sum")
        .args(["--check", "--strict", "docs/data/operating_point.sha256"])
        .current_dir(root())
        .output()
        .expect("sha256sum (coreutils) runs");
    assert!(
        out.status.success(),
        "the operating point changed since docs/data was regenerated: run docs/regenerate.sh\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let listed = std::fs::read_to_string(root().join("docs/data/operating_point.sha256")).unwrap();
    for f in [
        "worlds/piston.yaml",
        "skills/insertion.skill",
        "skills/insert_a.skill",
        "skills/insert_b.skill",
        "skills/insert_c.skill",
    ] {
        assert!(
            listed.contains(f),
            "operating_point.sha256 does not cover {f}"
        );
    }
}
