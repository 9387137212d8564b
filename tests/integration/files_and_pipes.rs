//! What a command reads and where it writes: only regular files of bounded size
//! are read (a device or a FIFO must not hang a CI job or an editor), a closed
//! pipe ends a command quietly, a full disk is one line and exit 2.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::binary::{root, unwrapped};
use crate::cli::tempdir;

/// Runs `ebt ARGS`, killing it after 10 s: a hang fails the test instead of stalling the suite.
fn ebt_bounded(args: &[&str]) -> (i32, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut err)
                .unwrap();
            return (status.code().expect("exits with a code"), err);
        }
        if start.elapsed() > Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("ebt {} hangs", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn refused(args: &[&str], why: &str) {
    let (code, err) = ebt_bounded(args);
    assert_eq!(code, 2, "ebt {}: {err}", args.join(" "));
    assert!(
        err.contains("ebt::unreadable") && err.contains(why),
        "ebt {}: {err}",
        args.join(" ")
    );
}

#[test]
fn devices_are_refused_wherever_a_file_is_read() {
    refused(&["check", "/dev/zero"], "not a regular file");
    refused(
        &["check", "skills/insert.skill", "--world", "/dev/zero"],
        "not a regular file",
    );
    refused(
        &["run", "skills/insert.skill", "--world", "/dev/urandom"],
        "not a regular file",
    );
    let dir = tempdir();
    let using = dir.join("uses_a_device.skill");
    std::fs::write(
        &using,
        "use \"/dev/zero\"\nskill a { children { MotionCtrl } }\n",
    )
    .unwrap();
    let (code, err) = ebt_bounded(&["check", using.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("used here") && err.contains("uses_a_device.skill:1:1"),
        "{err}"
    );
    let (code, err) = ebt_bounded(&[
        "curve",
        "/dev/zero",
        "-o",
        dir.join("c.svg").to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a regular file"), "{err}");
}

#[test]
fn fifos_and_directories_are_refused_without_blocking() {
    let dir = tempdir();
    let fifo = dir.join("pipe.skill");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
    refused(&["check", fifo.to_str().unwrap()], "not a regular file");
    refused(&["check", "skills"], "is a directory");
    refused(
        &["run", "skills/insert.skill", "--world", "worlds"],
        "is a directory",
    );
}

#[test]
fn a_closed_pipe_ends_every_printing_command_quietly() {
    for args in [
        vec!["enumerate", "skills/insert.skill"],
        vec!["tree", "skills/insert.skill"],
        vec!["check", "skills/insert.skill", "--format", "json"],
        vec![
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--runtime",
            "free",
        ],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_ebt"))
            .args(&args)
            .current_dir(root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before the first byte: every write meets a closed pipe.
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "ebt {}: {err}", args.join(" "));
        let code = out.status.code().expect("exits with a code");
        assert!(
            code == 0 || code == 1,
            "ebt {}: exit {code}: {err}",
            args.join(" ")
        );
    }
}

#[test]
fn a_full_disk_is_one_line_and_exit_2() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(["enumerate", "skills/insert.skill"])
        .current_dir(root())
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: cannot write the output"), "{err}");
}

#[test]
fn the_size_limit_is_a_flag() {
    let dir = tempdir();
    let f = dir.join("big.skill");
    let mut text = String::from("skill a { children { MotionCtrl } }\n");
    while text.len() < 4096 {
        text.push_str("# a comment that makes the file larger than the limit below\n");
    }
    std::fs::write(&f, &text).unwrap();
    let f = f.to_str().unwrap();
    let (code, err) = ebt_bounded(&["check", f]);
    assert_eq!(code, 0, "{err}");
    let (code, err) = ebt_bounded(&["check", f, "--max-file-size", "1KiB"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        unwrapped(&err).contains("more than the 1024") && err.contains("--max-file-size"),
        "{err}"
    );
    let (code, err) = ebt_bounded(&[
        "--max-file-size",
        "1",
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
    ]);
    assert_eq!(code, 2, "{err}");
    let (code, err) = ebt_bounded(&["check", f, "--max-file-size", "1PiB"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown size unit"), "{err}");
}
