//! The command line: clap arguments → a subcommand → an exit code (see `docs/cli.md`).
//!
//! Diagnostics go to stderr, results to stdout. Exit codes: 0 success, 1 the
//! task ran and did not succeed, 2 invalid input or usage.

use std::ffi::OsString;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

use ebt_lang::check::{self, Checked};
use ebt_lang::diag::{self, Style};
use ebt_report;

pub const EXIT_OK: i32 = 0;
pub const EXIT_FAILED: i32 = 1;
pub const EXIT_INVALID: i32 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "ebt",
    version,
    about = "Extended Behavior Trees driving an impedance motion generator"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and validate skill files; report every error in one run.
    Check {
        /// Skill files to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// The root skill, when a file has several candidates.
        #[arg(long, value_name = "NAME")]
        skill: Option<String>,
        /// Also ground every object parameter in this world file.
        #[arg(long, value_name = "WORLD")]
        world: Option<PathBuf>,
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Execute the root skill against a world, and report the outcome.
    Run(RunArgs),
    /// Every motion combination the tree can produce, with merged configuration, overlaps and safety.
    Enumerate(EnumArgs),
    /// Monte-Carlo: run the tree many times with a world value drawn per trial; success rates per bin.
    Sweep(SweepArgs),
    /// Draw the tree of a skill file (the paper's Fig. 6 as text or Graphviz).
    Tree {
        file: PathBuf,
        /// The root skill to draw from.
        #[arg(long, value_name = "NAME")]
        skill: Option<String>,
        #[arg(long, value_enum, default_value_t = TreeFormat::Ascii)]
        format: TreeFormat,
        /// Levels below this depth are summarised (text format only).
        #[arg(long, value_name = "N", default_value_t = 64)]
        max_depth: usize,
    },
    /// Draw the success rates of sweeps (`ebt sweep --format json` outputs) as curves in an SVG.
    Curve {
        /// Sweep results, one curve each.
        #[arg(required = true)]
        sweeps: Vec<PathBuf>,
        /// The SVG to write.
        #[arg(long, short, value_name = "OUT.svg")]
        out: PathBuf,
        /// The figure's title.
        #[arg(long, default_value = "success rate")]
        title: String,
    },
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    file: PathBuf,
    /// The world file (YAML): the scene, the robot, and what the script does.
    #[arg(long, value_name = "WORLD")]
    world: PathBuf,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Override a world value: `--set robot.mass=2`, `--set hole.error.position.x=1.5mm`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Seed of the world's random values (the free runtime has none).
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// `free`: the MG in free space with scripted disturbances.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Simulated seconds before the run times out (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS")]
    max_time: Option<f64>,
    /// Write one row per tick to OUT.csv, or OUT.jsonl for JSON lines.
    #[arg(long, value_name = "OUT")]
    trace: Option<PathBuf>,
    /// Draw the run as an SVG in the manner of the paper's Fig. 8: the x, y, z error to
    /// the goal's target and the force norm over time, the active primitives as bars.
    #[arg(long, value_name = "OUT.svg")]
    plot: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = Format::Human)]
    format: Format,
}

#[derive(clap::Args, Debug)]
struct EnumArgs {
    file: PathBuf,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Take the defaults and the zones' geometry from this world (prunes disjoint zones).
    #[arg(long, value_name = "WORLD")]
    world: Option<PathBuf>,
    /// Count the combinations and judge them all, without listing them.
    #[arg(long)]
    count: bool,
    /// List at most N combinations (they are produced one by one).
    #[arg(long, value_name = "N")]
    limit: Option<u64>,
    /// Say why each pruned combination was pruned.
    #[arg(long)]
    explain: bool,
    /// `unsafe`: exit 1 when a reachable combination is unsafe.
    #[arg(long, value_enum, value_name = "WHAT")]
    deny: Option<Deny>,
    #[arg(long, value_enum, default_value_t = Format::Human)]
    format: Format,
}

#[derive(clap::Args, Debug)]
struct SweepArgs {
    file: PathBuf,
    #[arg(long, value_name = "WORLD")]
    world: PathBuf,
    /// The world value to vary and its range: `block.error.position.x=0..5mm`.
    #[arg(long, value_name = "KEY=FROM..TO")]
    vary: String,
    /// Bin edges within the range, comma-separated: `0,1mm,2mm,5mm`.
    #[arg(long, value_name = "EDGES")]
    bins: String,
    /// Trials per bin.
    #[arg(long, value_name = "N", default_value_t = 20)]
    trials: usize,
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// Threads; the result does not depend on it (default: the machine's cores).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Fixed overrides for every trial.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    #[arg(long, value_name = "SECONDS")]
    max_time: Option<f64>,
    #[arg(long, value_enum, default_value_t = Format::Human)]
    format: Format,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Human,
    Json,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Deny {
    Unsafe,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum RuntimeKind {
    /// Contact physics (rapier3d-f64): the MG drives a body that holds the workpiece.
    Rapier,
    /// The motion generator in free space; disturbances and sensed values from the world's script.
    Free,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum TreeFormat {
    Ascii,
    Dot,
}

/// Runs the command line and returns the process exit code.
pub fn main(args: impl IntoIterator<Item = impl Into<OsString> + Clone>) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return e.exit_code();
        }
    };
    match cli.command {
        Command::Check {
            files,
            skill,
            world,
            format,
        } => cmd_check(&files, skill, world.as_deref(), format),
        Command::Run(a) => on_big_stack(move || cmd_run(&a)),
        Command::Enumerate(a) => on_big_stack(move || cmd_enumerate(&a)),
        Command::Sweep(a) => cmd_sweep(&a),
        Command::Tree {
            file,
            skill,
            format,
            max_depth,
        } => cmd_tree(&file, skill, format, max_depth),
        Command::Curve { sweeps, out, title } => cmd_curve(&sweeps, &out, &title),
    }
}

fn cmd_curve(sweeps: &[PathBuf], out: &std::path::Path, title: &str) -> i32 {
    let mut curves = Vec::new();
    for path in sweeps {
        let bad = |why: String| {
            eprintln!("error: `{}` is not a sweep result: {why}", path.display());
            EXIT_INVALID
        };
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => return bad(e.to_string()),
        };
        let doc: serde_json::Value = match serde_json::from_str(&text) {
            Ok(d) => d,
            Err(e) => return bad(format!("{e} (write it with `ebt sweep --format json`)")),
        };
        let num = |v: &serde_json::Value, k: &str| v[k].as_f64().filter(|x| x.is_finite());
        let mut bins = Vec::new();
        for b in doc["bins"].as_array().into_iter().flatten() {
            let (Some(from), Some(to), Some(trials), Some(ok)) = (
                num(b, "from"),
                num(b, "to"),
                num(b, "trials"),
                num(b, "successes"),
            ) else {
                return bad("a bin lacks `from`, `to`, `trials` or `successes`".into());
            };
            let trials = trials.max(1.0);
            let contacts = b["contacts"]
                .as_object()
                .into_iter()
                .flatten()
                .map(|(k, v)| (k.clone(), num(v, "trials").unwrap_or(0.0) / trials))
                .collect();
            bins.push(ebt_report::plot::CurveBin {
                from,
                to,
                rate: ok / trials,
                contacts,
            });
        }
        if bins.is_empty() {
            return bad("it has no bins".into());
        }
        let label = doc["file"].as_str().map_or_else(
            || path.display().to_string(),
            |f| {
                std::path::Path::new(f)
                    .file_stem()
                    .map_or(f.to_string(), |s| s.to_string_lossy().into_owned())
            },
        );
        curves.push(ebt_report::plot::Curve {
            label,
            key: doc["key"].as_str().unwrap_or("value").to_string(),
            bins,
        });
    }
    match ebt_report::plot::curves(out, title, &curves) {
        Ok(()) => EXIT_OK,
        Err(e) => {
            eprintln!("error: cannot write `{}`: {e}", out.display());
            EXIT_INVALID
        }
    }
}

/// Runs a command on a thread with a 512 MiB stack (reserved, not committed): deep
/// trees are ticked and analysed recursively, and must not overflow the main stack.
fn on_big_stack(f: impl FnOnce() -> i32 + Send + 'static) -> i32 {
    match std::thread::Builder::new().stack_size(512 << 20).spawn(f) {
        Ok(h) => h.join().unwrap_or(EXIT_INVALID),
        Err(e) => {
            eprintln!("error: cannot start: {e}");
            EXIT_INVALID
        }
    }
}

/// Colour only on a terminal, and never when NO_COLOR is set (to anything non-empty).
fn stderr_style() -> Style {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    Style {
        color: !no_color && std::io::stderr().is_terminal(),
        ..Style::default()
    }
}

fn print_diagnostics(checked: &Checked) {
    let style = stderr_style();
    let mut err = std::io::stderr().lock();
    for d in &checked.diags {
        let _ = write!(err, "{}", diag::render_human(&checked.sources, d, style));
    }
}

fn plural(n: usize, word: &str) -> String {
    format!("{n} {word}{}", if n == 1 { "" } else { "s" })
}

fn cmd_check(
    files: &[PathBuf],
    skill: Option<String>,
    world: Option<&std::path::Path>,
    format: Format,
) -> i32 {
    let opts = check::Options { skill };
    let mut all_valid = true;
    let mut reports = Vec::new();
    let mut diagnostics = Vec::new();
    for file in files {
        let mut checked = check::check_path(file, &opts);
        if let (Some(w), true) = (world, checked.is_valid()) {
            match ebt_world::file::load(w, &[], 0, &mut checked.sources) {
                Ok(world) => checked
                    .diags
                    .extend(ebt_exec::ground_check(&checked.program, &world)),
                Err(d) => checked.diags.extend(d),
            }
        }
        let valid = checked.is_valid();
        all_valid &= valid;
        let name = file.display().to_string();
        let root = checked
            .program
            .root
            .map(|r| checked.program.skill(r).name.clone());
        match format {
            Format::Human => {
                print_diagnostics(&checked);
                if valid {
                    let what = match &root {
                        Some(r) => format!("root `{r}`"),
                        None if checked.program.library => "library".to_string(),
                        None => "no root".to_string(),
                    };
                    let warn = match checked.warnings() {
                        0 => String::new(),
                        n => format!(", {}", plural(n, "warning")),
                    };
                    println!(
                        "{name}: ok ({}, {what}{warn})",
                        plural(checked.program.skills.len(), "skill")
                    );
                } else {
                    eprintln!(
                        "error: {name} is not valid: {}, {}",
                        plural(checked.errors(), "error"),
                        plural(checked.warnings(), "warning")
                    );
                }
            }
            Format::Json => {
                diagnostics.extend(
                    checked
                        .diags
                        .iter()
                        .map(|d| diag::to_json(&checked.sources, d)),
                );
                reports.push(serde_json::json!({
                    "file": name,
                    "valid": valid,
                    "skills": checked.program.skills.len(),
                    "root": root,
                    "library": checked.program.library,
                    "errors": checked.errors(),
                    "warnings": checked.warnings(),
                }));
            }
        }
    }
    if format == Format::Json {
        let errors = diagnostics
            .iter()
            .filter(|d| d["severity"] == "error")
            .count();
        let doc = serde_json::json!({
            "valid": all_valid,
            "errors": errors,
            "warnings": diagnostics.len() - errors,
            "files": reports,
            "diagnostics": diagnostics,
        });
        println!(
            "{}",
            serde_json::to_string_pretty(&doc).expect("JSON values always serialise")
        );
    }
    if all_valid { EXIT_OK } else { EXIT_INVALID }
}

/// Checks a skill file and finds its root; on failure prints why and gives the exit code.
fn checked_root(
    file: &std::path::Path,
    skill: &Option<String>,
) -> Result<(Checked, ebt_lang::check::SkillId), i32> {
    let checked = check::check_path(
        file,
        &check::Options {
            skill: skill.clone(),
        },
    );
    if !checked.is_valid() {
        print_diagnostics(&checked);
        eprintln!(
            "error: {} is not valid: {}",
            file.display(),
            plural(checked.errors(), "error")
        );
        return Err(EXIT_INVALID);
    }
    match checked.program.root {
        Some(root) => Ok((checked, root)),
        None => {
            eprintln!(
                "error: {} is a library and has no root; pick a skill with `--skill NAME`",
                file.display()
            );
            Err(EXIT_INVALID)
        }
    }
}

/// Loads a world file into the checked file's sources, so that its diagnostics render too.
fn load_world(
    path: &std::path::Path,
    sets: &[String],
    seed: u64,
    checked: &mut Checked,
) -> Result<ebt_world::World, i32> {
    ebt_world::file::load(path, sets, seed, &mut checked.sources).map_err(|d| {
        checked.diags = d;
        print_diagnostics(checked);
        eprintln!("error: the world {} is not valid", path.display());
        EXIT_INVALID
    })
}

/// Expands and grounds the tree under `root` in `world`.
fn build_exec(
    checked: &mut Checked,
    root: ebt_lang::check::SkillId,
    world: &ebt_world::World,
) -> Result<ebt_exec::Executor, i32> {
    ebt_exec::build(&checked.program, root, world).map_err(|d| {
        checked.diags = d;
        print_diagnostics(checked);
        eprintln!("error: the tree does not ground in the world");
        EXIT_INVALID
    })
}

fn cmd_run(a: &RunArgs) -> i32 {
    let (mut checked, root) = match checked_root(&a.file, &a.skill) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let world = match load_world(&a.world, &a.sets, a.seed, &mut checked) {
        Ok(w) => w,
        Err(code) => return code,
    };
    let mut exec = match build_exec(&mut checked, root, &world) {
        Ok(e) => e,
        Err(code) => return code,
    };
    let max_time = match a.max_time {
        Some(t) if t.is_finite() && t >= 0.0 => t,
        Some(t) => {
            eprintln!("error: --max-time must be a non-negative number of seconds, not {t}");
            return EXIT_INVALID;
        }
        None => world.robot.max_time,
    };
    let mut runtime: Box<dyn ebt_sim::runtime::Runtime> = match a.runtime {
        RuntimeKind::Free => Box::new(ebt_sim::runtime::free::Free::new(&world)),
        RuntimeKind::Rapier => match ebt_sim::runtime::rapier::Rapier::new(&world) {
            Ok(r) => Box::new(r),
            Err(why) => {
                eprintln!("error: the world cannot be simulated: {why}");
                return EXIT_INVALID;
            }
        },
    };
    let mut trace = match &a.trace {
        None => None,
        Some(path) => {
            let file = match std::fs::File::create(path) {
                Ok(f) => std::io::BufWriter::new(f),
                Err(e) => {
                    eprintln!("error: cannot write the trace `{}`: {e}", path.display());
                    return EXIT_INVALID;
                }
            };
            match ebt_report::trace::Trace::new(file, ebt_report::trace::Format::from_path(path)) {
                Ok(t) => Some(t),
                Err(e) => {
                    eprintln!("error: cannot write the trace `{}`: {e}", path.display());
                    return EXIT_INVALID;
                }
            }
        }
    };
    let mut write_error = None;
    // The plot measures the error from the goal's target as the robot believes it.
    let reference = world.goal.as_ref().map_or(nalgebra::Vector3::zeros(), |g| {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        poses[g.target].translation.vector
    });
    let mut recording = a.plot.as_ref().map(|_| ebt_report::plot::Recording::default());
    let report = ebt_sim::run::run(&mut exec, &world, runtime.as_mut(), max_time, &mut |row| {
        if let Some(t) = &mut trace
            && let Err(e) = t.row(row)
        {
            write_error.get_or_insert(e);
        }
        if let Some(r) = &mut recording {
            r.push(row, &reference);
        }
    });
    if let (Some(path), Some(r)) = (&a.plot, &recording) {
        let title = format!(
            "{} on {}: {} after {:.2} s",
            a.file.display(),
            a.world.display(),
            report.outcome.name(),
            report.sim_time
        );
        let of = if world.goal.is_some() {
            "target"
        } else {
            "origin"
        };
        if let Err(e) = r.svg(path, &title, of) {
            eprintln!("error: cannot write the plot `{}`: {e}", path.display());
            return EXIT_INVALID;
        }
    }
    if let Some(t) = trace
        && let Err(e) = t.finish()
    {
        write_error.get_or_insert(e);
    }
    if let Some(e) = write_error {
        eprintln!("error: writing the trace failed: {e}");
        return EXIT_INVALID;
    }
    let p = report.final_position;
    match a.format {
        Format::Human => {
            println!(
                "{}: {} after {:.3} s ({} ticks); final position [{:.4}, {:.4}, {:.4}] m; max force {:.2} N",
                report.outcome.name(),
                report.reason,
                report.sim_time,
                report.ticks,
                p.x,
                p.y,
                p.z,
                report.max_force
            );
            if let Some(v) = report.goal {
                let met = if v.met { "met" } else { "not met" };
                println!("goal {met}: {v} (true poses)");
            }
            for (name, when) in &report.contacts {
                match when {
                    Some(t) => println!("contact {name}: first at {t:.3} s"),
                    None => println!("contact {name}: never"),
                }
            }
        }
        Format::Json => println!(
            "{}",
            serde_json::json!({
                "outcome": report.outcome.name(),
                "reason": report.reason,
                "sim_time": report.sim_time,
                "ticks": report.ticks,
                "final_position": [p.x, p.y, p.z],
                "max_force": report.max_force,
                "goal": report.goal.map(|v| serde_json::json!({"depth": v.depth, "radial": v.radial, "met": v.met})),
                "contacts": report.contacts.iter().map(|(n, t)| (n.clone(), serde_json::json!(t))).collect::<serde_json::Map<_, _>>(),
                "runtime": match a.runtime { RuntimeKind::Free => "free", RuntimeKind::Rapier => "rapier" },
                "seed": a.seed,
            })
        ),
    }
    match report.outcome {
        ebt_sim::run::Outcome::Success => EXIT_OK,
        _ => EXIT_FAILED,
    }
}

/// Abstract states the safety summary may use before it gives up.
const SUMMARY_BUDGET: usize = 2_000_000;

fn cmd_enumerate(a: &EnumArgs) -> i32 {
    use ebt_enumerate;
    let (mut checked, root) = match checked_root(&a.file, &a.skill) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let world = match &a.world {
        Some(w) => match load_world(w, &[], 0, &mut checked) {
            Ok(w) => Some(w),
            Err(code) => return code,
        },
        None => None,
    };
    let stand_in = ebt_enumerate::stand_in_world(&checked.program);
    let w = world.as_ref().unwrap_or(&stand_in);
    let mut ex = match build_exec(&mut checked, root, w) {
        Ok(e) => e,
        Err(code) => return code,
    };
    let an = ebt_enumerate::analyse(&ex, world.as_ref());
    let total = an.zdd.count(an.all);
    let deltas = ebt_enumerate::safety::deltas(&ex);
    let listing_all = !a.count && a.limit.is_none_or(|l| u128::from(l) >= total);
    let summary = (a.count || a.deny.is_some() || listing_all)
        .then(|| ebt_enumerate::safety::summarise(&an.zdd, an.all, &deltas, &w.robot, SUMMARY_BUDGET))
        .flatten();
    let summary_text = match &summary {
        Some(s) if s.unsafe_sets == 0 => "all safe".to_string(),
        Some(s) => format!(
            "{} unsafe ({})",
            s.unsafe_sets,
            s.by_kind
                .iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None if a.count || a.deny.is_some() || listing_all => {
            format!("safety not summarised: more than {SUMMARY_BUDGET} distinct configurations")
        }
        None => "safety summary: run with --count".to_string(),
    };
    let explain: Vec<serde_json::Value> = an
        .pruned
        .iter()
        .map(|p| {
            let names = |v: &[u32]| {
                v.iter()
                    .map(|&n| ex.nodes[n as usize].path.clone())
                    .collect::<Vec<_>>()
            };
            serde_json::json!({"with": names(&p.a), "and": names(&p.b), "why": p.why})
        })
        .collect();
    let mut listed = Vec::new();
    let mut unsafe_listed = 0u128;
    if !a.count {
        let limit = a.limit.map_or(u128::MAX, u128::from);
        let mut sets: Vec<Vec<u32>> = Vec::new();
        an.zdd.each(an.all, &mut |s| {
            sets.push(s.to_vec());
            (sets.len() as u128) < limit
        });
        for s in &sets {
            let c = ebt_enumerate::describe(&mut ex, w, &deltas, s);
            unsafe_listed += u128::from(!c.violations.is_empty());
            listed.push(c);
        }
    }
    let unsafe_known = summary
        .as_ref()
        .map(|s| s.unsafe_sets)
        .or(listing_all.then_some(unsafe_listed));
    match a.format {
        Format::Human => {
            // Past 2^128 the exact count saturates: say how large instead.
            let shown = if total == u128::MAX {
                format!("about 2^{:.1}", an.zdd.count_log2(an.all))
            } else {
                total.to_string()
            };
            println!(
                "{shown} combination{}: {summary_text}",
                if total == 1 { "" } else { "s" }
            );
            for (i, c) in listed.iter().enumerate() {
                println!(
                    "[{}] {}",
                    i + 1,
                    if c.active.is_empty() {
                        "(nothing in force)".to_string()
                    } else {
                        c.active.join(" + ")
                    }
                );
                let cf = &c.config;
                println!(
                    "    k {} N/m, c_F {} N, oscillations {}, v_max {} m/s, a_max {} m/s^2, b {:.1} N s/m, F_max {:.1} N{}",
                    cf["k"],
                    cf["c_F"],
                    cf["force_oscillations"].as_array().map_or(0, |o| o.len()),
                    cf["v_max"],
                    cf["a_max"],
                    cf["b"].as_f64().unwrap_or(0.0),
                    cf["F_max"].as_f64().unwrap_or(0.0),
                    if cf["stop"] == true { ", stop" } else { "" }
                );
                for o in &c.overlaps {
                    println!(
                        "    overlap {}: {} ({})",
                        o["parameter"].as_str().unwrap_or(""),
                        o["set_by"]
                            .as_array()
                            .map(|v| v
                                .iter()
                                .filter_map(|x| x.as_str())
                                .collect::<Vec<_>>()
                                .join(", "))
                            .unwrap_or_default(),
                        o["rule"].as_str().unwrap_or("")
                    );
                }
                if c.violations.is_empty() {
                    println!("    safe");
                } else {
                    for v in &c.violations {
                        println!("    UNSAFE: {}", v.describe());
                    }
                }
            }
            if (listed.len() as u128) < total && !a.count {
                println!("... {} more (raise --limit)", total - listed.len() as u128);
            }
            if a.explain {
                for e in &explain {
                    println!(
                        "pruned: {} together with {}: {}",
                        e["with"],
                        e["and"],
                        e["why"].as_str().unwrap_or("")
                    );
                }
                if explain.is_empty() {
                    println!("pruned: nothing (no two members' conditions contradict each other)");
                }
            }
        }
        Format::Json => {
            let combos: Vec<serde_json::Value> = listed
                .iter()
                .map(|c| {
                    serde_json::json!({
                        "active": c.active, "config": c.config, "overlaps": c.overlaps,
                        "safety": {"ok": c.violations.is_empty(), "violations": c.violations.iter().map(|v| v.json()).collect::<Vec<_>>()},
                    })
                })
                .collect();
            let mut doc = serde_json::json!({
                "count": u64::try_from(total).map(serde_json::Value::from).unwrap_or_else(|_| total.to_string().into()),
                "count_log2": an.zdd.count_log2(an.all),
                "combinations": combos,
                "safety": match &summary {
                    Some(s) => serde_json::json!({"unsafe": u64::try_from(s.unsafe_sets).unwrap_or(u64::MAX), "by_kind": s.by_kind.iter().map(|(k, n)| (k.to_string(), serde_json::Value::from(u64::try_from(*n).unwrap_or(u64::MAX)))).collect::<serde_json::Map<_, _>>()}),
                    None => serde_json::Value::Null,
                },
            });
            if a.explain {
                doc["pruned"] = explain.into();
            }
            println!("{doc}");
        }
    }
    if a.deny.is_some() {
        return match unsafe_known {
            Some(0) => EXIT_OK,
            Some(_) => EXIT_FAILED,
            None => {
                eprintln!("error: cannot decide --deny unsafe: {summary_text}");
                EXIT_INVALID
            }
        };
    }
    EXIT_OK
}

fn cmd_sweep(a: &SweepArgs) -> i32 {
    let bad = |why: String| {
        eprintln!("error: {why}");
        EXIT_INVALID
    };
    let num = |t: &str| ebt_world::file::parse_quantity(t).map(|(v, _)| v);
    let Some((key, range)) = a.vary.split_once('=') else {
        return bad(format!("--vary takes KEY=FROM..TO, not `{}`", a.vary));
    };
    let Some((from, to)) = range.split_once("..") else {
        return bad(format!("--vary takes KEY=FROM..TO, not `{}`", a.vary));
    };
    let (from, to) = match (num(from), num(to)) {
        (Ok(f), Ok(t)) if f < t => (f, t),
        _ => {
            return bad(format!(
                "--vary: `{range}` is not a range FROM..TO with FROM < TO"
            ));
        }
    };
    let edges: Result<Vec<f64>, String> = a.bins.split(',').map(num).collect();
    let edges = match edges {
        Ok(e) if e.len() >= 2 && e.windows(2).all(|w| w[0] < w[1]) => e,
        _ => {
            return bad(format!(
                "--bins takes at least two increasing edges, not `{}`",
                a.bins
            ));
        }
    };
    if edges[0] < from - 1e-12 || edges[edges.len() - 1] > to + 1e-12 {
        return bad(format!(
            "--bins {} lie outside the range {from}..{to}",
            a.bins
        ));
    }
    if a.trials == 0 {
        return bad("--trials must be at least 1".into());
    }
    let (mut checked, root) = match checked_root(&a.file, &a.skill) {
        Ok(x) => x,
        Err(code) => return code,
    };
    // Load once to report a broken world with positions; trials re-parse the same text.
    if let Err(code) = load_world(&a.world, &a.sets, a.seed, &mut checked) {
        return code;
    }
    let text = std::fs::read_to_string(&a.world).unwrap_or_default();
    let file = ebt_lang::diag::FileId(checked.sources.len() as u32 - 1);
    let plan = ebt_sim::sweep::Plan {
        program: &checked.program,
        root,
        world_text: &text,
        world_file: file,
        sets: &a.sets,
        key,
        edges: &edges,
        trials: a.trials,
        seed: a.seed,
        runtime: match a.runtime {
            RuntimeKind::Rapier => ebt_sim::sweep::RuntimeKind::Rapier,
            RuntimeKind::Free => ebt_sim::sweep::RuntimeKind::Free,
        },
        max_time: a.max_time,
    };
    if let Err(d) = ebt_sim::sweep::template(&plan) {
        checked.diags = d;
        print_diagnostics(&checked);
        return EXIT_INVALID;
    }
    let jobs = a
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let total = (edges.len() - 1) * a.trials;
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let started = std::time::Instant::now();
    let bins = match ebt_sim::sweep::run(&plan, jobs, &|| bar.inc(1)) {
        Ok(b) => b,
        Err(why) => return bad(format!("a trial could not run: {why}")),
    };
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    match a.format {
        Format::Human => {
            println!(
                "{key}: {} trials per bin, seed {}, {jobs} jobs, {wall:.1} s",
                a.trials, a.seed
            );
            let names: Vec<&str> = bins
                .first()
                .map(|b| b.contacts.iter().map(|c| c.0.as_str()).collect())
                .unwrap_or_default();
            let mut head = format!(
                "{:>12} {:>12} {:>7} {:>10} {:>6} {:>9}",
                "from", "to", "trials", "successes", "rate", "timeouts"
            );
            for n in &names {
                head.push_str(&format!(" {n:>w$}", w = n.len().max(12)));
            }
            println!("{head}");
            for b in &bins {
                let mut line = format!(
                    "{:>12} {:>12} {:>7} {:>10} {:>5.0}% {:>9}",
                    format!("{}", b.from),
                    format!("{}", b.to),
                    b.trials,
                    b.successes,
                    100.0 * b.successes as f64 / b.trials as f64,
                    b.timeouts
                );
                for (n, c) in names.iter().zip(&b.contacts) {
                    line.push_str(&format!(" {:>w$}", c.1, w = n.len().max(12)));
                }
                println!("{line}");
            }
            if !names.is_empty() {
                println!(
                    "(contact columns: trials in which the pair touched; `--format json` adds how many of those succeeded)"
                );
            }
        }
        Format::Json => {
            let bins: Vec<serde_json::Value> = bins
                .iter()
                .map(|b| {
                    let contacts: serde_json::Map<String, serde_json::Value> = b
                        .contacts
                        .iter()
                        .map(|(n, touched, ok)| {
                            (n.clone(), serde_json::json!({"trials": touched, "successes": ok}))
                        })
                        .collect();
                    let failures: Vec<serde_json::Value> = b
                        .failures
                        .iter()
                        .map(|f| serde_json::json!({"value": f.value, "seed": f.seed, "outcome": f.outcome.name(), "reason": f.reason}))
                        .collect();
                    serde_json::json!({"from": b.from, "to": b.to, "trials": b.trials, "successes": b.successes, "timeouts": b.timeouts, "contacts": contacts, "failures": failures})
                })
                .collect();
            println!(
                "{}",
                serde_json::json!({"key": key, "file": a.file.display().to_string(), "world": a.world.display().to_string(), "bins": bins, "seed": a.seed, "trials": a.trials})
            );
        }
    }
    EXIT_OK
}

fn cmd_tree(
    file: &std::path::Path,
    skill: Option<String>,
    format: TreeFormat,
    max_depth: usize,
) -> i32 {
    let (checked, root) = match checked_root(file, &skill) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let text = match format {
        TreeFormat::Ascii => {
            ebt_report::tree::ascii(&checked.program, &checked.sources, root, max_depth)
        }
        TreeFormat::Dot => ebt_report::tree::dot(&checked.program, &checked.sources, root),
    };
    print!("{text}");
    EXIT_OK
}
