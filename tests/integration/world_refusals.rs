//! World diagnostics that blamed the wrong thing or said it backwards (issue 29,
//! item 4's world-side smalls).

use crate::binary::{ebt, unwrapped};
use crate::cli::tempdir;

fn run_block(sets: &[&str]) -> crate::binary::Run {
    let mut args = vec![
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        "0.05",
    ];
    for s in sets {
        args.extend(["--set", s]);
    }
    ebt(&args)
}

#[test]
fn a_short_vector_says_how_many_elements_it_has() {
    let dir = tempdir();
    let world = dir.join("short.yaml");
    let block = std::fs::read_to_string(crate::binary::root().join("worlds/block.yaml")).unwrap();
    std::fs::write(
        &world,
        block.replace("size: [0.2, 0.2, 0.1]", "size: [0.2, 0.2]"),
    )
    .unwrap();
    let r = ebt(&[
        "check",
        "skills/insert.skill",
        "--world",
        world.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("block.size has 2 elements, not 3"),
        "{}",
        r.stderr
    );
}

#[test]
fn a_bad_set_value_is_the_arguments_fault_not_the_files() {
    for (set, why) in [
        ("block.size.x=5N", "is a length"),
        (
            "misalignment=5N",
            "`misalignment` is a length (the world writes it in mm)",
        ),
        ("block.body.radius=-1mm", "radius"),
        ("robot.mass=2m", "is a mass"),
    ] {
        let r = run_block(&[set]);
        assert_eq!(r.code, 2, "{set}: {}", r.stderr);
        let err = unwrapped(&r.stderr);
        assert!(
            err.contains(&format!("cannot apply `--set {set}`")) && err.contains(why),
            "{set}: {err}"
        );
        assert!(
            !err.contains("block.yaml:"),
            "{set}: a frame in the file: {err}"
        );
        assert!(!err.contains("(the value comes from"), "{set}: {err}");
        assert!(
            err.contains("the `--set` values do not apply to the world")
                && !err.contains("is not valid"),
            "{set}: {err}"
        );
    }
    // The first of several `--set`s that breaks the world is the one named.
    let r = run_block(&["robot.mass=3", "block.size.x=5N"]);
    let err = unwrapped(&r.stderr);
    assert!(err.contains("`--set block.size.x=5N`"), "{err}");
    assert!(!err.contains("robot.mass=3"), "{err}");
}
