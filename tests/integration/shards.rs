//! Sweeps over several processes (docs/scale-out.md): shards run the trials k with
//! k mod N = I with their seeds of the whole sweep, `ebt merge` puts them back
//! together byte for byte, and a sweep's memory does not grow with its trials.

use crate::binary::{ebt, root};
use crate::cli::tempdir;

const SWEEP: [&str; 17] = [
    "sweep",
    "skills/insert.skill",
    "--world",
    "worlds/block.yaml",
    "--runtime",
    "free",
    "--vary",
    "block.error.position.x=0..8mm",
    "--bins",
    "0,1mm,3mm,8mm",
    "--trials",
    "7",
    "--max-time",
    "4",
    "--seed",
    "11",
    "--format",
];

fn sweep(extra: &[&str]) -> String {
    let mut args: Vec<&str> = SWEEP.to_vec();
    args.push("json");
    args.extend_from_slice(extra);
    let r = ebt(&args);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    r.stdout
}

#[test]
fn merged_shards_are_the_whole_sweep_byte_for_byte() {
    let whole = sweep(&["--jobs", "2"]);
    assert!(
        whole.contains("\"failures\":[{"),
        "the sweep exercises failures: {whole}"
    );
    let dir = tempdir();
    for n in [1u64, 2, 3, 7] {
        let mut parts = Vec::new();
        for i in 0..n {
            let jobs = if i % 2 == 0 { "1" } else { "2" };
            let p = dir.join(format!("part{i}of{n}.json"));
            std::fs::write(&p, sweep(&["--shard", &format!("{i}/{n}"), "--jobs", jobs])).unwrap();
            parts.push(p.to_str().unwrap().to_string());
        }
        parts.reverse();
        let mut args = vec!["merge"];
        args.extend(parts.iter().map(String::as_str));
        let r = ebt(&args);
        assert_eq!(r.code, 0, "{n} shards: {}", r.stderr);
        assert_eq!(r.stdout, whole, "{n} shards merged");
        let out = dir.join(format!("merged{n}.json"));
        args.extend(["-o", out.to_str().unwrap()]);
        assert_eq!(ebt(&args).code, 0);
        assert_eq!(std::fs::read_to_string(&out).unwrap(), whole);
    }
}

#[test]
fn a_missing_repeated_or_foreign_shard_is_named() {
    let dir = tempdir();
    let part = |i: u64, extra: &[&str]| {
        let p = dir.join(format!("p{i}-{}.json", extra.len()));
        let mut e = vec!["--shard".to_string(), format!("{i}/3")];
        e.extend(extra.iter().map(ToString::to_string));
        let e: Vec<&str> = e.iter().map(String::as_str).collect();
        std::fs::write(&p, sweep(&e)).unwrap();
        p.to_str().unwrap().to_string()
    };
    let (p0, p1, p2) = (part(0, &[]), part(1, &[]), part(2, &[]));
    let r = ebt(&["merge", &p0, &p2]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("shard 1 of 3 is missing"), "{}", r.stderr);
    let r = ebt(&["merge", &p1]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("shards 0 and 2 of 3 are missing"),
        "{}",
        r.stderr
    );
    let r = ebt(&["merge", &p0, &p1, &p1, &p2]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("shard 1 is given twice"), "{}", r.stderr);
    let foreign = part(1, &["--set", "robot.mass=3"]);
    let r = ebt(&["merge", &p0, &foreign, &p2]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains(&foreign) && r.stderr.contains("another sweep"),
        "{}",
        r.stderr
    );
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "misalignment=0..1mm",
        "--bins",
        "0,1mm",
        "--shard",
        "3/3",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("must be below the count"), "{}", r.stderr);
}

#[test]
fn shard_auto_reads_the_schedulers_index() {
    let run = |env: &[(&str, &str)], extra: &[&str]| {
        let mut args: Vec<&str> = SWEEP.to_vec();
        args.push("json");
        args.extend(["--shard", "auto"]);
        args.extend_from_slice(extra);
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_ebt"));
        c.args(&args).current_dir(root());
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    };
    let direct = sweep(&["--shard", "1/2"]);
    let slurm = run(
        &[
            ("SLURM_ARRAY_TASK_ID", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "2"),
        ],
        &[],
    );
    assert_eq!(String::from_utf8_lossy(&slurm.stdout), direct);
    let k8s = run(&[("JOB_COMPLETION_INDEX", "1")], &["--shards", "2"]);
    assert_eq!(String::from_utf8_lossy(&k8s.stdout), direct);
    let none = run(&[], &[]);
    assert_eq!(none.status.code(), Some(2));
}

#[test]
fn shard_auto_follows_a_slurm_array_with_a_step_and_a_first_id() {
    let run = |env: &[(&str, &str)]| {
        let mut args: Vec<&str> = SWEEP.to_vec();
        args.extend(["json", "--shard", "auto"]);
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_ebt"));
        c.args(&args).current_dir(root());
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    };
    // `sbatch --array=1-9:2`: tasks 1, 3, 5, 7, 9 are shards 0 to 4 of 5.
    for (id, index) in [("1", 0), ("5", 2), ("9", 4)] {
        let out = run(&[
            ("SLURM_ARRAY_TASK_ID", id),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "9"),
            ("SLURM_ARRAY_TASK_STEP", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "5"),
        ]);
        let direct = sweep(&["--shard", &format!("{index}/5")]);
        assert_eq!(
            String::from_utf8_lossy(&out.stdout),
            direct,
            "task {id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // A task off the step, or an array that is not one range: refused, not guessed.
    for env in [
        [
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_COUNT", "5"),
        ],
        [
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ],
    ] {
        let mut env = env.to_vec();
        env.extend([
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "9"),
            ("SLURM_ARRAY_TASK_STEP", "2"),
        ]);
        let out = run(&env);
        assert_eq!(out.status.code(), Some(2), "{env:?}");
        // With --format json the refusal is a JSON document on stdout.
        let said = [out.stdout, out.stderr].concat();
        let said = String::from_utf8_lossy(&said);
        assert!(said.contains("is not on the array 1-9:2"), "{said}");
    }
}

/// Peak memory (kB) of a billion-trial sweep with `extra` flags, 4 s after its start.
fn peak_kb_of_a_billion_trials(extra: &[&str]) -> u64 {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args([
            "sweep",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--runtime",
            "free",
            "--vary",
            "misalignment=0..1mm",
            "--bins",
            "0,1mm",
            "--trials",
            "1000000000",
            "--max-time",
            "0.05",
            "--jobs",
            "2",
        ])
        .args(extra)
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_secs(4));
    let status = std::fs::read_to_string(format!("/proc/{}/status", child.id())).unwrap();
    child.kill().unwrap();
    child.wait().unwrap();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .expect("VmHWM in /proc/PID/status")
}

#[test]
fn a_billion_trials_start_at_once_in_flat_memory() {
    let peak_kb = peak_kb_of_a_billion_trials(&[]);
    assert!(peak_kb < 100 * 1024, "peak memory {peak_kb} kB after 4 s");
    // A shard records each trial's outcome and writes its checkpoint every second:
    // neither may grow with the trials it has not run.
    let dir = tempdir();
    let ck = dir.join("part.json");
    let shard = ["--shard", "0/2", "-o", ck.to_str().unwrap()];
    let peak_kb = peak_kb_of_a_billion_trials(&shard);
    assert!(
        peak_kb < 100 * 1024,
        "a shard's peak memory {peak_kb} kB after 4 s"
    );
    let size = std::fs::metadata(&ck)
        .expect("a checkpoint after 4 s")
        .len();
    assert!(size < 1 << 20, "a checkpoint of {size} bytes after 4 s");
}

#[test]
fn a_killed_shard_resumes_from_its_checkpoint() {
    let dir = tempdir();
    let ck = dir.join("shard.json");
    let args = [
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--vary",
        "block.error.position.x=0..8mm",
        "--bins",
        "0,1mm,8mm",
        "--trials",
        "750",
        "--max-time",
        "4",
        "--seed",
        "4",
        "--jobs",
        "1",
    ];
    let whole = {
        let mut a = args.to_vec();
        a.extend(["--format", "json"]);
        let r = ebt(&a);
        assert_eq!(r.code, 0, "{}", r.stderr);
        r.stdout
    };
    let mut first = args.to_vec();
    first.extend(["--shard", "0/1", "-o", ck.to_str().unwrap()]);
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(&first)
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Killed once a checkpoint is on disk, long before the 1,500 trials are done (a
    // checkpoint is taken each second; the whole sweep takes several).
    let start = std::time::Instant::now();
    while !ck.exists() && start.elapsed() < std::time::Duration::from_secs(20) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let part: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&ck).expect("a checkpoint")).unwrap();
    let done = &part["shard"]["done"];
    let counted: u64 = part["bins"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["trials"].as_u64().unwrap())
        .sum();
    assert!(counted > 0 && counted < 1500, "killed mid-run: {done}");
    let r = ebt(&["merge", ck.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("interrupted shard"), "{}", r.stderr);
    let mut again = args.to_vec();
    again.extend(["--shard", "0/1", "--resume", ck.to_str().unwrap()]);
    let r = ebt(&again);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let r = ebt(&["merge", ck.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout, whole, "resumed and merged, the whole sweep");
}
