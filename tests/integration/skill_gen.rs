//! Random skill files from the grammar, and the property `ebt fmt` keeps on them.
//!
//! Shared by the integration test `fmt_property` (a few hundred inputs, in CI)
//! and the cargo-fuzz target `fmt` (fuzz/fuzz_targets/fmt.rs includes this file):
//! bytes drive a generator of valid skill text, laid out at random (blanks, tabs,
//! line breaks, comments between any two tokens), and [`fmt_keeps`] asserts that
//! formatting it is idempotent, keeps its syntax tree, every comment, and what
//! `ebt tree` draws of it.

use std::fmt::Write;

/// Choices read from the fuzzer's bytes; past their end every choice is the first.
pub(crate) struct Picks<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Picks<'_> {
    pub(crate) fn new(bytes: &[u8]) -> Picks<'_> {
        Picks { bytes, at: 0 }
    }

    /// A number below `n` (`n` > 0).
    fn below(&mut self, n: usize) -> usize {
        let b = self.bytes.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b as usize % n
    }

    fn one<'s>(&mut self, of: &[&'s str]) -> &'s str {
        of[self.below(of.len())]
    }

    fn chance(&mut self, in_four: usize) -> bool {
        self.below(4) < in_four
    }
}

/// The parameters every generated skill may declare: one type per name in a tree.
const PARAMS: [&str; 4] = [
    "gripper: Gripper",
    "target: Cylinder",
    "zone: Region",
    "hole: Cylinder(\"bore~#~2\")",
];

const CONDITIONS: [&str; 7] = [
    "isGrounded ( gripper )",
    "property ( > gripper[ForceNorm] {n}~N )",
    "property ( <= gripper[ForceNorm] , {n}\tmN )",
    "relation ( zone , dz , gripper )",
    "not relation ( target , px , gripper )",
    "isType ( target , Cylinder )",
    "not not hasProperty ( gripper , ForceNorm )",
];

const PROCESSORS: [&str; 8] = [
    "Serial",
    "Serial*",
    "Selector",
    "?*",
    "->",
    "RetryOnFail ( Serial* , 3 )",
    "Timeout ( Serial , {n}~s )",
    "NoFail ( RetryOnFail ( Selector , 2 ) )",
];

const MOTIONS: [&str; 5] = [
    "ConfigMotion ( x_g: target , k.z: {n}~N/m )",
    "ConfigMotion ( c_F.z: -{n}~N , x_off: [ 0 , 0 , 0.{n} ] m , )",
    "ConfigMotion ( phi_F.y: 90~deg , A_F.x: {n}N , f_F.x: 2~Hz )",
    "Wait ( {n}~ms )",
    "ConfigMotion ( x_off: [ 0~cm , 0cm , {n}\tcm ] , stop: false )",
];

/// The tokens of a template: separated by one blank, `{n}` a number, `~` a
/// blank inside a token (a quantity's, a string's), where no comment may go.
fn tokens(template: &str, p: &mut Picks, out: &mut Vec<String>) {
    for t in template.split(' ') {
        let n = (p.below(200) + 1).to_string();
        out.push(t.replace("{n}", &n).replace('~', " "));
    }
}

/// A skill `s{i}` of `count`: its children call only later skills, so there is no cycle.
fn skill(i: usize, count: usize, p: &mut Picks, out: &mut Vec<String>) {
    let primitive = i > 0 && p.chance(1);
    if p.chance(1) {
        out.push(format!("# about s{i}\n"));
    }
    tokens(if primitive { "primitive" } else { "skill" }, p, out);
    out.push(format!("s{i}"));
    if p.chance(2) {
        tokens(&format!(": T{}", p.below(3)), p, out);
    }
    out.push("{".into());
    out.push("params".into());
    out.push("{".into());
    for (k, param) in PARAMS.iter().enumerate() {
        if k < 3 || p.chance(2) {
            tokens(&format!("{param} ,"), p, out);
        }
    }
    out.push("}".into());
    for field in ["pre", "post"] {
        if p.chance(2) {
            out.push(field.into());
            out.push("{".into());
            for _ in 0..=p.below(3) {
                tokens(p.one(&CONDITIONS), p, out);
                if p.chance(2) {
                    out.push(",".into());
                }
            }
            out.push("}".into());
        }
    }
    if primitive {
        tokens(&format!("exec: {}", p.one(&MOTIONS)), p, out);
    } else {
        children(i, count, p, out);
    }
    out.push("}".into());
}

/// The processor and children of skill `s{i}`: the root runs the motion generator.
fn children(i: usize, count: usize, p: &mut Picks, out: &mut Vec<String>) {
    let processor = if i == 0 {
        "Parallel"
    } else {
        p.one(&PROCESSORS)
    };
    tokens(&format!("processor: {processor}"), p, out);
    out.push("children".into());
    out.push("{".into());
    let mut calls: Vec<String> = (i + 1..count).map(|j| format!("s{j}")).collect();
    for _ in 0..=p.below(2) {
        calls.push(p.one(&MOTIONS).to_string());
    }
    if i == 0 {
        calls.push("MotionCtrl".into());
    }
    for (k, call) in calls.iter().enumerate() {
        if k > 0 {
            out.push(",".into());
        }
        tokens(call, p, out);
    }
    out.push("}".into());
}

/// What may stand between two tokens; a comment ends its line.
const GAPS: [&str; 10] = [
    " ",
    " ",
    "",
    "  ",
    "\n",
    "\t",
    "\n    ",
    " # c\n",
    "\n# own line\n\n",
    "  #x, (y)\n  ",
];

fn wordy(c: Option<char>) -> bool {
    c.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '.')
}

/// A valid skill file of up to five skills, laid out at random.
pub(crate) fn generate(bytes: &[u8]) -> String {
    let mut p = Picks::new(bytes);
    let count = 1 + p.below(5);
    let mut toks = Vec::new();
    for i in 0..count {
        skill(i, count, &mut p, &mut toks);
    }
    let mut out = String::new();
    if p.chance(1) {
        out.push_str("# a generated file\n\n");
    }
    for t in &toks {
        let mut gap = p.one(&GAPS);
        // Two words need a blank between them, and an empty gap none.
        if gap.is_empty() && wordy(out.chars().last()) && wordy(t.chars().next()) {
            gap = " ";
        }
        if !out.is_empty() && !out.ends_with('\n') {
            out.push_str(gap);
        }
        out.push_str(t);
    }
    let _ = writeln!(out, "{}", if p.chance(1) { "  # the end" } else { "" });
    out
}

/// The syntax tree of a text, which must parse.
fn syntax_tree(text: &str) -> ebt_lang::ast::File {
    let loaded = ebt_lang::load_str("gen.skill", text.as_bytes());
    let errors: Vec<_> = loaded.diags.iter().filter(|d| d.is_error()).collect();
    assert!(errors.is_empty(), "{errors:?}\n{text}");
    loaded
        .files
        .into_iter()
        .next()
        .map(|(_, f)| f)
        .unwrap_or_default()
}

/// The comments of a text, in order, trailing blanks dropped (outside strings).
fn comments(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    for line in text.lines() {
        let (mut in_string, mut escaped) = (false, false);
        for (i, c) in line.char_indices() {
            match c {
                _ if escaped => escaped = false,
                '\\' if in_string => escaped = true,
                '"' => in_string = !in_string,
                '#' if !in_string => {
                    out.push(line[i..].trim_end());
                    break;
                }
                _ => {}
            }
        }
    }
    out
}

/// What `ebt tree` draws of a text (ascii, dot, BT.CPP), if it checks.
pub(crate) fn drawings(text: &str) -> Option<[String; 3]> {
    let checked = ebt_lang::check_bytes("gen.skill", text.as_bytes(), &Default::default());
    let root = checked.program.root.filter(|_| checked.is_valid())?;
    let (p, s) = (&checked.program, &checked.sources);
    Some([
        ebt_report::tree_text(p, s, root, 64),
        ebt_report::tree_dot(p, s, root),
        ebt_report::tree_btcpp(p, s, root),
    ])
}

/// The property: `text` (which parses) formats, and formatting is idempotent,
/// keeps its syntax tree (spans aside), every comment in order, and its drawings.
pub(crate) fn fmt_keeps(text: &str) {
    let once = match ebt_lang::format("gen.skill", text.as_bytes()) {
        Ok(once) => once,
        Err(e) => panic!("refused: {:?}\n{text}", e.diags),
    };
    let twice = ebt_lang::format("gen.skill", once.as_bytes()).ok();
    assert_eq!(twice.as_ref(), Some(&once), "fmt(fmt(x)) = fmt(x)\n{text}");
    assert!(
        syntax_tree(&once) == syntax_tree(text),
        "same tree\n{text}\n{once}"
    );
    assert_eq!(
        comments(&once),
        comments(text),
        "comments kept\n{text}\n{once}"
    );
    assert_eq!(
        drawings(&once),
        drawings(text),
        "same drawings\n{text}\n{once}"
    );
}
