//! `ebt tree` draws the syntax tree, not the text: every file draws as its
//! formatted self (ascii, dot and the BehaviorTree.CPP export), whatever its
//! layout, and a comment never ends up in a drawing or a node's name.

use std::path::{Path, PathBuf};

use crate::binary::root;
use crate::cli::tempdir;
use crate::docs::blocks;

const FORMATS: [ebt_api::TreeFormat; 3] = [
    ebt_api::TreeFormat::Ascii,
    ebt_api::TreeFormat::Dot,
    ebt_api::TreeFormat::Btcpp,
];

/// The drawing of `file` from `skill` (its root when `None`), or `None` if it is refused.
fn draw(file: &Path, skill: Option<&str>, format: ebt_api::TreeFormat) -> Option<String> {
    ebt_api::tree(&ebt_api::TreeRequest {
        file: file.to_path_buf(),
        skill: skill.map(str::to_string),
        format,
        max_depth: 64,
        max_file_bytes: ebt_lang::MAX_FILE_BYTES,
    })
    .ok()
}

/// The names a file declares, each a root to draw from.
fn declared(text: &str) -> Vec<String> {
    let loaded = ebt_lang::load_str("t.skill", text.as_bytes());
    loaded
        .files
        .into_iter()
        .flat_map(|(_, f)| f.decls)
        .map(|d| d.name.text.to_string())
        .collect()
}

/// Every drawing of `file` (from its root and from each skill it declares)
/// equals that of `other`; how many there were.
fn same_drawings(file: &Path, other: &Path) -> usize {
    let text = std::fs::read_to_string(file).unwrap();
    let mut roots: Vec<Option<String>> = vec![None];
    roots.extend(declared(&text).into_iter().map(Some));
    let mut drawn = 0;
    for skill in &roots {
        for format in FORMATS {
            let Some(before) = draw(file, skill.as_deref(), format) else {
                continue;
            };
            let after = draw(other, skill.as_deref(), format);
            assert_eq!(
                after.as_ref(),
                Some(&before),
                "{} from {skill:?} as {format:?}: drawn otherwise",
                other.display()
            );
            drawn += 1;
        }
    }
    drawn
}

/// The skill texts to compare: the shipped files, the corpus and the docs' examples,
/// with the name each is written under (the uses of a directory resolve in it).
fn samples() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for dir in ["skills", "tests/integration/corpus"] {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "skill"))
            .collect();
        paths.sort();
        for p in paths {
            let name = format!("{dir}/{}", p.file_name().unwrap().to_string_lossy());
            out.push((name, std::fs::read_to_string(&p).unwrap()));
        }
    }
    for b in blocks().into_iter().filter(|b| b.info == "skill") {
        out.push((format!("docs/{}-{}.skill", b.doc, b.line), b.body));
    }
    out
}

/// The text with a comment and a line break after every `(` and `,` and before
/// every `)` outside strings and comments: a layout no one writes, of the same tree.
fn commented(text: &str) -> String {
    let mut out = String::with_capacity(2 * text.len());
    let (mut in_string, mut escaped, mut in_comment) = (false, false, false);
    for c in text.chars() {
        if in_comment || in_string {
            out.push(c);
            in_comment &= c != '\n';
            if in_string {
                (in_string, escaped) = (escaped || c != '"', !escaped && c == '\\');
            }
            continue;
        }
        match c {
            '(' | ',' => out.push_str(&format!("{c} # after {c}\n  ")),
            ')' => out.push_str(" # before )\n)"),
            _ => out.push(c),
        }
        in_string = c == '"';
        in_comment = c == '#';
    }
    out
}

/// Writes each sample as it is under `dir/as_written`, formatted (when it formats)
/// under `dir/formatted`, and with comments inside its lists under `dir/commented`.
fn write_all(dir: &Path, samples: &[(String, String)]) {
    for (name, text) in samples {
        let formatted = ebt_lang::format(name, text.as_bytes()).map_or(text.clone(), |f| f);
        for (side, body) in [
            ("as_written", text.clone()),
            ("formatted", formatted),
            ("commented", commented(text)),
        ] {
            let path = dir.join(side).join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, body).unwrap();
        }
    }
}

#[test]
fn every_file_draws_as_its_formatted_and_its_commented_self() {
    let dir = tempdir();
    let samples = samples();
    write_all(&dir, &samples);
    let mut drawn = 0;
    for (name, _) in &samples {
        let written = dir.join("as_written").join(name);
        for other in ["formatted", "commented"] {
            drawn += same_drawings(&written, &dir.join(other).join(name));
        }
    }
    assert!(drawn >= 200, "only {drawn} drawings compared");
}

/// One skill with conditions and calls, in the canonical layout.
const TIDY: &str = r#"skill insert : Insert {
    params { gripper: Gripper, target: Cylinder, zone: Region, f: 80 N }
    pre { property(> gripper[ForceNorm] 10 N)  not relation(zone, dz, gripper) }
    post { isGrounded(gripper)  isType(target, Cylinder)  hasProperty(gripper, ForceNorm) }
    processor: RetryOnFail(Serial*, 3)
    children { press, ConfigMotion(x_g: target, x_off: [0, 0, 0.02] m, k.z: 0 N/m), Wait(5 s) }
}

primitive press {
    params { target: Cylinder }
    exec: ConfigMotion(x_g: target, c_F.z: -10 N, v_max: 0.1 m/s)
}
"#;

/// The same skill laid out in other ways: blanks, line breaks, comments inside
/// conditions and calls, units against their numbers.
const LAYOUTS: [&str; 3] = [
    r#"skill insert:Insert{params{gripper:Gripper,target:Cylinder,zone:Region,f:80N}
pre{property(>gripper[ForceNorm]10N),not   relation(zone,dz,gripper)}
post{isGrounded( gripper )isType(target,Cylinder),hasProperty(gripper,ForceNorm)}
processor:RetryOnFail(Serial*,3)
children{press,ConfigMotion(x_g:target,x_off:[0,0,0.02]m,k.z:0N/m),Wait(5s)}}
primitive press{params{target:Cylinder}exec:ConfigMotion(x_g:target,c_F.z:-10N,v_max:0.1m/s)}
"#,
    r#"skill insert : Insert {
    params { gripper: Gripper, target: Cylinder, zone: Region, f: 80 N }
    pre {
        property(
            >   gripper[ForceNorm]
            10   N
        )
        not
        relation(zone,
                 dz,
                 gripper)
    }
    post {
        isGrounded(
            gripper
        )
        isType(target,
               Cylinder)
        hasProperty(gripper, ForceNorm,)
    }
    processor: RetryOnFail( Serial* ,  3 )
    children {
        press,
        ConfigMotion(
            x_g: target,
            x_off: [0,
                    0, 0.02] m,
            k.z: 0 N/m,
        ),
        Wait( 5 s ),
    }
}

primitive press {
    params { target: Cylinder }
    exec: ConfigMotion(
        x_g: target,
        c_F.z: -10 N,
        v_max: 0.1 m/s,
    )
}
"#,
    r#"skill insert : Insert {  # the skill
    params { gripper: Gripper, target: Cylinder, zone: Region, f: 80 N }
    pre { property(> # more than
          gripper[ForceNorm] 10 N # ten newtons
        )  not # negated
        relation(zone, dz, # along z
          gripper) }
    post { isGrounded(gripper # the hand
      ) isType(target, # its type
      Cylinder)  hasProperty(gripper, # which
      ForceNorm) }
    processor: RetryOnFail(Serial*, # twice more
      3)
    children { press, ConfigMotion(x_g: target, # aim
      x_off: [0, # x
      0, 0.02] m, k.z: 0 N/m # soft
      ), Wait(5 s # a while
      ) }
}

primitive press {
    params { target: Cylinder }
    exec: ConfigMotion(x_g: target, # aim
      c_F.z: -10 N, v_max: 0.1 m/s)  # slow
}
"#,
];

#[test]
fn layout_and_comments_do_not_change_the_drawings() {
    let dir = tempdir();
    let tidy = dir.join("tidy.skill");
    std::fs::write(&tidy, TIDY).unwrap();
    assert_eq!(
        ebt_lang::format("tidy.skill", TIDY.as_bytes()).unwrap(),
        TIDY
    );
    for (i, layout) in LAYOUTS.iter().enumerate() {
        let file = dir.join(format!("layout{i}.skill"));
        std::fs::write(&file, layout).unwrap();
        for format in FORMATS {
            let drawn = draw(&file, None, format).expect("the layout checks");
            assert_eq!(
                Some(drawn.clone()),
                draw(&tidy, None, format),
                "layout {i} as {format:?}:\n{drawn}"
            );
            let colourless = drawn.replace("\"#eeeeee\"", "");
            assert!(!colourless.contains('#'), "a comment is drawn:\n{drawn}");
        }
    }
}

#[test]
fn conditions_and_calls_draw_as_fmt_writes_them() {
    let dir = tempdir();
    let file = dir.join("l.skill");
    std::fs::write(&file, LAYOUTS[0]).unwrap();
    let ascii = draw(&file, None, ebt_api::TreeFormat::Ascii).unwrap();
    for expected in [
        "insert : Insert  [RetryOnFail(Serial*, 3)]  pre { property(> gripper[ForceNorm] 10 N), \
         not relation(zone, dz, gripper) }  post { isGrounded(gripper), isType(target, Cylinder), \
         hasProperty(gripper, ForceNorm) }",
        "ConfigMotion(x_g: target, x_off: [0, 0, 0.02] m, k.z: 0 N/m)",
        "press  primitive ConfigMotion(x_g: target, c_F.z: -10 N, v_max: 0.1 m/s)",
        "└── Wait(5 s)",
    ] {
        assert!(ascii.contains(expected), "no `{expected}` in\n{ascii}");
    }
    let xml = draw(&file, None, ebt_api::TreeFormat::Btcpp).unwrap();
    assert!(
        xml.contains(r#"name="property(&gt; gripper[ForceNorm] 10 N)""#),
        "{xml}"
    );
    assert!(
        xml.contains(r#"<Inverter name="not relation(zone, dz, gripper)">"#),
        "{xml}"
    );
}
