//! The library's requests on the repository's own files: what comes back, and
//! refusals as typed errors.

use std::path::PathBuf;

use crate::{CheckRequest, EnumerateRequest, Error, RunRequest, Safety, TreeFormat, TreeRequest};

/// A file of the repository, from this crate's folder.
fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

const LIMIT: u64 = 1 << 28;

#[test]
fn check_reports_each_file_with_its_program() {
    let files = crate::check(&CheckRequest {
        files: vec![repo("skills/insert.skill"), repo("skills/nothing.skill")],
        world: Some(repo("worlds/piston.yaml")),
        max_file_bytes: LIMIT,
        ..CheckRequest::default()
    });
    assert_eq!(files.len(), 2);
    assert!(files[0].checked.is_valid());
    assert!(files[0].checked.program.root.is_some());
    assert_eq!(files[0].refused_world, None);
    assert!(!files[1].checked.is_valid(), "a missing file has an error");
}

#[test]
fn tree_draws_the_root() {
    let request = |format| TreeRequest {
        file: repo("skills/insert.skill"),
        skill: None,
        format,
        max_depth: 64,
        max_file_bytes: LIMIT,
    };
    let text = crate::tree(&request(TreeFormat::Ascii)).unwrap();
    assert!(text.contains("insert_piston"), "{text}");
    let dot = crate::tree(&request(TreeFormat::Dot)).unwrap();
    assert!(dot.starts_with("digraph"), "{dot}");
}

#[test]
fn an_invalid_file_is_diagnosed_with_its_summary() {
    let e = crate::tree(&TreeRequest {
        file: repo("skills/nothing.skill"),
        skill: None,
        format: TreeFormat::Ascii,
        max_depth: 64,
        max_file_bytes: LIMIT,
    })
    .unwrap_err();
    let Error::Diagnosed {
        diagnostics,
        summary: Some(summary),
    } = &e
    else {
        panic!("{e:?}")
    };
    assert!(!diagnostics.diags.is_empty());
    assert!(
        summary.ends_with("is not valid: 1 error, 0 warnings"),
        "{summary}"
    );
    assert_eq!(e.to_string(), *summary);
}

#[test]
fn a_plot_that_is_not_svg_is_refused_before_the_run() {
    let mut warned = false;
    let e = crate::run(
        &RunRequest {
            file: repo("skills/insert.skill"),
            world: repo("worlds/piston.yaml"),
            skill: None,
            sets: Vec::new(),
            warn_bare_numbers: true,
            seed: 0,
            runtime: ebt_sim::RuntimeKind::Free,
            robot: None,
            max_time: Some(0.1),
            trace: None,
            precision: None,
            plot: Some("run.png".into()),
            max_file_bytes: LIMIT,
        },
        &mut |_| warned = true,
    )
    .unwrap_err();
    assert!(
        matches!(&e, Error::Refused { reason } if reason.contains("a plot is written as `.svg`")),
        "{e:?}"
    );
    assert!(!warned, "refused before the file was even checked");
}

#[test]
fn enumerate_counts_and_judges_every_combination() {
    let e = crate::enumerate(&EnumerateRequest {
        file: repo("skills/insert.skill"),
        count: true,
        max_file_bytes: LIMIT,
        ..EnumerateRequest::default()
    })
    .unwrap();
    assert!(e.total > 0);
    assert!(e.listed.is_empty(), "counting lists nothing");
    assert!(matches!(e.safety, Safety::Summarised(_)));
    assert!(e.unsafe_known.is_some());
}
