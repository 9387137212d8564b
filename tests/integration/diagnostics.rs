//! Diagnostics that point at the real mistake: a syntax error inside a skill is
//! reported where it is and nowhere else, and a unit typo is offered the units
//! of the dimension its slot expects.

use crate::binary::{ebt, unwrapped};
use crate::cli::tempdir;

/// skills/insert.skill with the retreat's offset broken: a parameter's name
/// where a vector wants a number.
fn broken_insert() -> String {
    let text = std::fs::read_to_string(crate::binary::root().join("skills/insert.skill")).unwrap();
    let broken = text.replace("x_off: [0, 0, 0.2] m", "x_off: [0, 0, lift]");
    assert_ne!(broken, text, "skills/insert.skill has the retreat's offset");
    broken
}

#[test]
fn a_syntax_error_in_a_skill_is_reported_at_its_place_and_only_there() {
    let text = broken_insert();
    let checked = ebt_lang::check_bytes("insert.skill", text.as_bytes(), &Default::default());
    let errors: Vec<_> = checked.diags.iter().filter(|d| d.is_error()).collect();
    let codes: Vec<_> = errors.iter().map(|d| d.code).collect();
    assert_eq!(codes, [ebt_lang::Code::Syntax], "{errors:#?}");
    let dir = tempdir();
    let file = dir.join("insert.skill");
    std::fs::write(&file, &text).unwrap();
    let run = ebt(&["check", file.to_str().unwrap()]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    let line = text
        .lines()
        .position(|l| l.contains("[0, 0, lift]"))
        .unwrap()
        + 1;
    let col = text.lines().nth(line - 1).unwrap().find("lift]").unwrap() + 1;
    let stderr = unwrapped(&run.stderr);
    assert!(
        stderr.contains(&format!("insert.skill:{line}:{col}")),
        "{}",
        run.stderr
    );
    assert!(!stderr.contains("no skill or primitive"), "{}", run.stderr);
}

#[test]
fn a_use_of_a_skill_that_failed_to_parse_is_no_second_error() {
    // The broken skill is used before and after its declaration, and from a file that uses it.
    let dir = tempdir();
    let lib = "library\n\nskill back_off {\n    params { lift: 0.1 m }\n    \
               children { ConfigMotion(x_off: [0, 0, lift]), Wait(1 s) }\n}\n";
    std::fs::write(dir.join("lib.skill"), lib).unwrap();
    let main = "use \"lib.skill\"\n\nskill retreat {\n    processor: Serial\n    \
                children { back_off, MotionCtrl }\n}\n";
    std::fs::write(dir.join("main.skill"), main).unwrap();
    let run = ebt(&["check", dir.join("main.skill").to_str().unwrap()]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(
        unwrapped(&run.stderr).contains("lib.skill:5:43"),
        "{}",
        run.stderr
    );
    assert_eq!(run.stderr.matches("× ").count(), 1, "{}", run.stderr);
    // A name that no declaration has, broken or not, is still unknown.
    let typo = main.replace("back_off,", "back_of,");
    std::fs::write(dir.join("typo.skill"), typo).unwrap();
    let run = ebt(&["check", dir.join("typo.skill").to_str().unwrap()]);
    assert!(
        run.stderr
            .contains("no skill or primitive is called `back_of`"),
        "{}",
        run.stderr
    );
}

/// The unknown-unit errors of a skill with `children` and `pre`, as their `Debug`
/// text (which holds the help).
fn unit_help(children: &str, pre: &str) -> String {
    let text = format!(
        "skill a {{\n    params {{ gripper: Gripper }}\n    pre {{ {pre} }}\n    \
         processor: Parallel\n    children {{ {children}, MotionCtrl }}\n}}\n"
    );
    let checked = ebt_lang::check_bytes("u.skill", text.as_bytes(), &Default::default());
    let typos: Vec<_> = checked
        .diags
        .iter()
        .filter(|d| d.code == ebt_lang::Code::UnknownUnit)
        .collect();
    assert_eq!(typos.len(), 1, "{text}\n{:#?}", checked.diags);
    format!("{typos:?}")
}

/// The units a help offers: the one of "did you mean `x`?", or those listed after "one of".
fn offered(help: &str) -> Vec<String> {
    if let Some((_, rest)) = help.split_once("did you mean `") {
        return vec![rest.split('`').next().unwrap().to_string()];
    }
    let (_, list) = help.split_once("one of ").expect("a list of units");
    let list = list.split('"').next().unwrap();
    list.split(", ").map(str::to_string).collect()
}

const LENGTHS: [&str; 6] = ["m", "km", "cm", "mm", "um", "µm"];
const FORCES: [&str; 3] = ["N", "kN", "mN"];
const TIMES: [&str; 3] = ["s", "ms", "min"];

/// Whether every unit the help offers is one of `units` (and it offers one).
fn offers_only(help: &str, units: &[&str]) -> bool {
    let got = offered(help);
    !got.is_empty() && got.iter().all(|u| units.contains(&u.as_str()))
}

#[test]
fn a_unit_typo_is_offered_the_units_of_the_dimension_its_slot_expects() {
    let grounded = "isGrounded(gripper)";
    // `x_off` is a length: not `mN`, a force.
    let help = unit_help("ConfigMotion(x_off.z: 5 mn)", grounded);
    assert!(offers_only(&help, &LENGTHS), "{help}");
    // `c_F` is a force: not `Nm`, a torque; nor is a sensed force norm.
    let help = unit_help("ConfigMotion(c_F.z: -8 nm)", grounded);
    assert!(offers_only(&help, &FORCES), "{help}");
    let help = unit_help("Wait(1 s)", "property(> gripper[ForceNorm] 10 nm)");
    assert!(offers_only(&help, &FORCES), "{help}");
    // A wait is a time; a vector's unit is its elements'.
    let help = unit_help("Wait(2 mn)", grounded);
    assert!(offers_only(&help, &TIMES), "{help}");
    let help = unit_help("ConfigMotion(x_off: [0, 0, 2] mn)", grounded);
    assert!(offers_only(&help, &LENGTHS), "{help}");
    // A close unit of the right dimension is named alone.
    let help = unit_help("ConfigMotion(x_off.z: 5 CM)", grounded);
    assert!(help.contains("did you mean `cm`?"), "{help}");
}
