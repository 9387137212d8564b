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

/// `worlds/block.yaml` with `from` replaced by `to`, written as `name` in a fresh
/// directory: its path.
fn block_with(name: &str, from: &str, to: &str) -> String {
    let block = std::fs::read_to_string(crate::binary::root().join("worlds/block.yaml")).unwrap();
    let text = block.replace(from, to);
    assert_ne!(text, block, "`{from}` is in worlds/block.yaml");
    let world = tempdir().join(name);
    std::fs::write(&world, text).unwrap();
    world.to_str().unwrap().to_string()
}

/// `check --world`, `run` and `sweep` under the contact runtime and, where `free`
/// says so, `run` under the free one: each refuses `world` with exit 2 at `at`
/// (`file:line:column`), saying `what`.
fn refused_alike(world: &str, at: &str, what: &str, free: bool) {
    let check = ["check", "skills/insert.skill", "--world", world];
    let rapier = [
        "run",
        "skills/insert.skill",
        "--world",
        world,
        "--max-time",
        "0.05",
    ];
    let free_run = [&rapier[..], &["--runtime", "free"]].concat();
    let sweep = [
        &[
            "sweep",
            "skills/insert.skill",
            "--world",
            world,
            "--trials",
            "1",
        ][..],
        &[
            "--max-time",
            "0.05",
            "--vary",
            "misalignment=0..1mm",
            "--bins",
            "0,1mm",
        ],
    ]
    .concat();
    let mut commands = vec![&check[..], &rapier[..], &sweep[..]];
    if free {
        commands.push(&free_run[..]);
    }
    for args in commands {
        let r = ebt(args);
        let err = unwrapped(&r.stderr);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(
            err.contains(at) && err.contains(what),
            "{args:?}: {}",
            r.stderr
        );
    }
}

#[test]
fn check_world_refuses_a_world_without_an_end_effector_at_its_robot_block() {
    let world = block_with(
        "no_ee.yaml",
        "  ee: gripper            # the object the motion generator drives\n",
        "",
    );
    // The free runtime refuses it too, rather than start at the origin.
    refused_alike(&world, "no_ee.yaml:12:1", "robot.ee", true);
    // With no `robot:` block at all, the file's start is where the key is missing.
    let block = std::fs::read_to_string(&world).unwrap();
    let (head, tail) = block.split_once("robot:\n").unwrap();
    let rest = tail.split_once("\nvalues:").unwrap().1;
    let bare = tempdir().join("no_robot.yaml");
    std::fs::write(&bare, format!("{head}values:{rest}")).unwrap();
    refused_alike(
        bare.to_str().unwrap(),
        "no_robot.yaml:1:1",
        "robot.ee",
        true,
    );
}

#[test]
fn a_world_without_an_end_effector_still_serves_the_static_analysis() {
    // `enumerate --world` reads zones and grounds objects: it drives nothing.
    let world = block_with(
        "zones_only.yaml",
        "  ee: gripper            # the object the motion generator drives\n",
        "",
    );
    let r = ebt(&["enumerate", "skills/insert.skill", "--world", &world]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn check_world_refuses_a_start_inside_a_body_at_the_held_part() {
    // The gripper set into the block's wall: its peg starts inside the bore's block.
    let world = block_with(
        "inside.yaml",
        "position: [0.512, -0.008, 0.5]",
        "position: [0.55, 0, 0.08]",
    );
    refused_alike(
        &world,
        "inside.yaml:100:5",
        "`peg` starts inside `block`",
        false,
    );
    // The contact-free runtime has no bodies to start inside: `check --runtime free`
    // accepts what `run --runtime free` runs.
    let w = world.as_str();
    let check = ebt(&[
        "check",
        "skills/insert.skill",
        "--world",
        w,
        "--runtime",
        "free",
    ]);
    assert_eq!(check.code, 0, "{}", check.stderr);
    let run = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        w,
        "--runtime",
        "free",
    ]);
    assert_ne!(run.code, 2, "{}", run.stderr);
}

#[test]
fn check_world_refuses_bodies_that_do_not_fit_as_run_does() {
    let edge = block_with("edge.yaml", "edge_radius: 0.5 mm", "edge_radius: 40 mm");
    refused_alike(&edge, "edge.yaml:107:11", "edge radius", true);
    let bore = block_with("bore.yaml", "chamfer: 3 mm", "chamfer: 95 mm");
    refused_alike(&bore, "bore.yaml:47:11", "does not fit the block", true);
    let joint = block_with(
        "joint.yaml",
        "\nobjects:",
        "\njoints:\n  - { kind: revolute, parent: gripper, child: peg }\nobjects:",
    );
    refused_alike(
        &joint,
        "joint.yaml:34:31",
        "`gripper` has no body to join",
        true,
    );
}
