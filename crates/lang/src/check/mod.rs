//! Validation: from parsed files to a checked [`Program`], with every error found in one run.
//!
//! Names are collected first, each declaration is then resolved on its own
//! (`decl`), and the skill graph is checked last: cycles, the root, skills
//! never reached, and parameters that one blackboard key would carry with two types.

mod decl;
mod motion_ctrl;
pub(crate) mod program;
mod report;
mod timeout;

use crate::Code;
use std::collections::{HashMap, HashSet};

pub(crate) use program::*;
pub use report::{CheckReport, FileReport, RefusalReport};

use crate::diag::{Diagnostic, FileId};
use crate::syntax::{Loaded, ast};

/// What the checker is asked.
#[derive(Debug, Clone)]
pub struct Options {
    /// The root skill to use; otherwise the entry file's only unused skill.
    pub skill: Option<String>,
    /// The largest file `check_path` reads, the entry file and every file it uses.
    pub max_file_bytes: u64,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            skill: None,
            max_file_bytes: crate::read::MAX_FILE_BYTES,
        }
    }
}

/// Checks loaded files. The program is complete only when no diagnostic is an error.
pub fn check(loaded: Loaded, opts: &Options) -> Checked {
    let Loaded {
        sources,
        files: parsed,
        mut diags,
    } = loaded;
    // After a syntax error some skills are missing: root and reachability would only mislead.
    let parsed_whole = !diags.iter().any(Diagnostic::is_error);
    let entry = parsed.first().map(|(id, _)| *id);
    let library = parsed.first().is_some_and(|(_, f)| f.library.is_some());

    // Names and signatures first, so that each declaration can then be resolved
    // and dropped: a 10 MB file never has its AST and its program in memory whole.
    let names = Names::collect(&parsed, &mut diags);
    let (skills, files) = names.resolve(parsed, &mut diags);
    let mut program = Program {
        skills,
        root: None,
        library,
    };
    let graph = Graph {
        files: &files,
        entry,
        parsed_whole,
        opts,
    };
    graph.check(&mut program, &mut diags);
    crate::diag::finish(&mut diags);
    Checked {
        sources,
        program,
        diags,
    }
}

/// Every declaration's name and signature, collected before any is resolved.
struct Names {
    ids: HashMap<String, SkillId>,
    sigs: Vec<decl::Signature>,
    /// Per declaration, in load order: whether its name was accepted.
    keep: Vec<bool>,
    /// The names of declarations that did not parse, whose errors are reported.
    broken: HashSet<String>,
}

impl Names {
    /// The names of every file's declarations; a built-in's name or one declared
    /// before is reported and that declaration left out.
    fn collect(parsed: &[(FileId, ast::File)], diags: &mut Vec<Diagnostic>) -> Names {
        let count = parsed.iter().map(|(_, f)| f.decls.len()).sum();
        let mut names = Names {
            ids: HashMap::with_capacity(count),
            sigs: Vec::with_capacity(count),
            keep: Vec::with_capacity(count),
            broken: parsed
                .iter()
                .flat_map(|(_, f)| &f.broken)
                .map(|name| name.text.to_string())
                .collect(),
        };
        for d in parsed.iter().flat_map(|(_, f)| &f.decls) {
            let problem = names.refusal(d);
            names.keep.push(problem.is_none());
            match problem {
                Some(p) => diags.push(p),
                None => {
                    let id = SkillId(names.sigs.len() as u32);
                    names.ids.insert(d.name.text.to_string(), id);
                    names.sigs.push(decl::signature(d));
                }
            }
        }
        names
    }

    /// Why `d`'s name cannot be a skill's: a built-in's, or already declared.
    fn refusal(&self, d: &ast::Decl) -> Option<Diagnostic> {
        let name = d.name.text.as_str();
        if decl::BUILTINS.contains(&name) {
            return Some(
                Diagnostic::error(
                    Code::BuiltinName,
                    format!("`{name}` is a built-in primitive"),
                )
                .label(d.name.span, "this name is taken")
                .help(format!(
                    "name it after what it does, e.g. `my_{}`",
                    name.to_lowercase()
                )),
            );
        }
        self.ids.get(name).map(|first| {
            Diagnostic::error(Code::DuplicateSkill, format!("`{name}` is declared twice"))
                .label(d.name.span, "declared again here")
                .label(self.sigs[first.0 as usize].name_span, "first declared here")
                .help("names are unique across a file and the files it uses; rename one")
        })
    }

    /// Resolves each kept declaration, dropping its AST as it goes; returns the skills
    /// and the file of each.
    fn resolve(
        self,
        parsed: Vec<(FileId, ast::File)>,
        diags: &mut Vec<Diagnostic>,
    ) -> (Vec<Skill>, Vec<FileId>) {
        let scope = decl::Scope {
            ids: &self.ids,
            sigs: &self.sigs,
            broken: &self.broken,
        };
        let mut skills = Vec::with_capacity(self.sigs.len());
        let mut files = Vec::with_capacity(self.sigs.len());
        let mut keep = self.keep.iter();
        for (file, f) in parsed {
            for d in f.decls {
                if keep.next() == Some(&true) {
                    skills.push(decl::resolve(&d, &scope, diags));
                    files.push(file);
                }
            }
        }
        (skills, files)
    }
}

/// What the checks of the skill graph need besides the program.
struct Graph<'a> {
    /// The file of each skill.
    files: &'a [FileId],
    entry: Option<FileId>,
    /// No syntax error: every skill the author wrote is there.
    parsed_whole: bool,
    opts: &'a Options,
}

impl Graph<'_> {
    /// Cycles, the root, skills never reached, blackboard types and MotionCtrl; sets
    /// the program's root.
    fn check(&self, program: &mut Program, diags: &mut Vec<Diagnostic>) {
        let opts = self.opts;
        let finished = cycles(program, diags);
        let mut graph_diags = Vec::new();
        program.root = root(program, self.files, self.entry, opts, &mut graph_diags);
        // Roots are only worth discussing in a file without errors: an unknown child or
        // a syntax error leaves skills unused that the author did mean to use.
        let clean = self.parsed_whole && !diags.iter().any(Diagnostic::is_error);
        if clean || opts.skill.is_some() {
            diags.append(&mut graph_diags);
        }
        let reached = match program.root {
            Some(root) => reach(program, root),
            None => vec![true; program.skills.len()],
        };
        if program.root.is_some() && opts.skill.is_none() && clean {
            self.unreached(program, &reached, diags);
        }
        blackboard_types(program, &reached, diags);
        if let Some(root) = program.root {
            motion_ctrl::motion_without_ctrl(program, root, &reached, diags);
        }
        if clean {
            motion_ctrl::two_motion_ctrls(program, &finished, &reached, diags);
        }
        timeout::timeouts_never_firing(program, diags);
    }

    /// Warns of each skill of the entry file that the root never reaches.
    fn unreached(&self, program: &Program, reached: &[bool], diags: &mut Vec<Diagnostic>) {
        for (i, s) in program.skills.iter().enumerate() {
            if !reached[i] && Some(self.files[i]) == self.entry {
                diags.push(
                    Diagnostic::warning(
                        Code::Unreachable,
                        format!("skill `{}` is never reached from the root", s.name),
                    )
                    .label(s.span, "never ticked")
                    .help("use it as a child, or remove it"),
                );
            }
        }
    }
}

fn child_skills(s: &Skill) -> impl Iterator<Item = (SkillId, &Child)> {
    let children: &[Child] = match &s.body {
        SkillBody::Compound { children, .. } => children,
        SkillBody::Primitive(_) => &[],
    };
    children.iter().filter_map(|c| match c {
        Child::Skill { id, .. } => Some((*id, c)),
        Child::Builtin(_) => None,
    })
}

/// Reports each cycle of the skill graph once, at the child reference that closes it.
/// Iterative, so that a chain of 20,000 skills does not exhaust the stack. Returns
/// the skills in the order their search finished: without a cycle, every skill
/// after all its children.
fn cycles(p: &Program, diags: &mut Vec<Diagnostic>) -> Vec<usize> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let n = p.skills.len();
    let mut mark = vec![Mark::New; n];
    let mut finished = Vec::with_capacity(n);
    for start in 0..n {
        if mark[start] != Mark::New {
            continue;
        }
        // (skill, index of the next child to visit)
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        mark[start] = Mark::Open;
        while let Some(&mut (u, ref mut next)) = stack.last_mut() {
            let child = child_skills(&p.skills[u]).nth(*next);
            *next += 1;
            match child {
                None => {
                    mark[u] = Mark::Done;
                    finished.push(u);
                    stack.pop();
                }
                Some((v, c)) => {
                    let v = v.0 as usize;
                    match mark[v] {
                        Mark::New => {
                            mark[v] = Mark::Open;
                            stack.push((v, 0));
                        }
                        Mark::Open => {
                            let from = stack.iter().position(|&(s, _)| s == v).unwrap_or(0);
                            let mut path: Vec<&str> = stack[from..]
                                .iter()
                                .map(|&(s, _)| p.skills[s].name.as_str())
                                .collect();
                            path.push(&p.skills[v].name);
                            let shown = if path.len() > 12 {
                                format!(
                                    "{} → … ({} skills) → {}",
                                    path[..5].join(" → "),
                                    path.len() - 1,
                                    path[path.len() - 1]
                                )
                            } else {
                                path.join(" → ")
                            };
                            diags.push(
                                Diagnostic::error(Code::Cycle, format!("skill `{}` contains itself: {shown}", p.skills[v].name))
                                    .label(c.span(), "this child closes the cycle")
                                    .label(p.skills[v].span, "the cycle starts here")
                                    .help("children must form a directed acyclic graph; to repeat children, give their parent the processor `RetryOnFail(p, n)`"),
                            );
                        }
                        Mark::Done => {}
                    }
                }
            }
        }
    }
    finished
}

fn root(
    p: &Program,
    files: &[FileId],
    entry: Option<FileId>,
    opts: &Options,
    diags: &mut Vec<Diagnostic>,
) -> Option<SkillId> {
    if let Some(name) = &opts.skill {
        let found = p.find(name);
        if found.is_none() {
            diags.push(
                Diagnostic::error(
                    Code::UnknownRoot,
                    format!("there is no skill `{name}` to start from"),
                )
                .help(
                    crate::suggest::did_you_mean(name, p.skills.iter().map(|s| s.name.as_str()))
                        .unwrap_or_else(|| {
                            format!(
                                "the skills are: {}",
                                p.skills
                                    .iter()
                                    .take(20)
                                    .map(|s| s.name.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        }),
                ),
            );
        }
        return found;
    }
    if p.library {
        return None;
    }
    let mut used = vec![false; p.skills.len()];
    for s in &p.skills {
        for (c, _) in child_skills(s) {
            used[c.0 as usize] = true;
        }
    }
    let candidates: Vec<usize> = (0..p.skills.len())
        .filter(|&i| !used[i] && Some(files[i]) == entry)
        .collect();
    match candidates.as_slice() {
        [one] => Some(SkillId(*one as u32)),
        [] => {
            let any = (0..p.skills.len()).any(|i| Some(files[i]) == entry);
            let mut d = if any {
                Diagnostic::error(
                    Code::NoRoot,
                    "no root: every skill of this file is some other skill's child",
                )
                .help("a tree needs one skill that nothing else uses; is there a cycle?")
            } else {
                Diagnostic::error(Code::NoRoot, "this file declares no skill")
                    .help("declare one: `skill insert : Insert { processor: Parallel  children { ... } }`")
            };
            if let Some(s) = (0..p.skills.len()).find(|&i| Some(files[i]) == entry) {
                d = d.label(p.skills[s].span, "used as a child elsewhere");
            }
            diags.push(d);
            None
        }
        many => {
            let names: Vec<&str> = many.iter().map(|&i| p.skills[i].name.as_str()).collect();
            let mut d = Diagnostic::error(Code::SeveralRoots, format!("{} skills could be the root", many.len())).help(
                format!(
                    "pick one with `--skill {}`, or write `library` at the top if this file only defines skills for other files to use",
                    names[0]
                ),
            );
            for &i in many.iter().take(6) {
                d = d.label(p.skills[i].span, "used by no other skill");
            }
            diags.push(d);
            None
        }
    }
}

/// Which skills the root reaches.
fn reach(p: &Program, root: SkillId) -> Vec<bool> {
    let mut seen = vec![false; p.skills.len()];
    let mut stack = vec![root];
    seen[root.0 as usize] = true;
    while let Some(u) = stack.pop() {
        for (c, _) in child_skills(p.skill(u)) {
            if !std::mem::replace(&mut seen[c.0 as usize], true) {
                stack.push(c);
            }
        }
    }
    seen
}

/// One blackboard key, one type: a parameter name must mean the same in every skill.
fn blackboard_types(p: &Program, reached: &[bool], diags: &mut Vec<Diagnostic>) {
    let mut first: HashMap<&str, (&Param, String)> = HashMap::new();
    for (i, s) in p.skills.iter().enumerate() {
        if !reached[i] {
            continue;
        }
        for param in &s.params {
            let ty = key_type(&param.kind);
            match first.get(param.name.as_str()) {
                None => {
                    first.insert(&param.name, (param, ty));
                }
                Some((other, other_ty)) if *other_ty != ty => {
                    diags.push(
                        Diagnostic::error(
                            Code::BlackboardType,
                            format!("blackboard key `{}` is {ty} here and {other_ty} elsewhere", param.name),
                        )
                        .label(param.span, ty.clone())
                        .label(other.span, other_ty.clone())
                        .help("skills share parameters by name through the blackboard; rename one, or bind it: `child(param: other_key)`"),
                    );
                }
                Some(_) => {}
            }
        }
    }
}

/// The type a blackboard key carries: the object type, or the value's kind and dimension.
fn key_type(kind: &ParamType) -> String {
    match kind {
        ParamType::Object { ty, .. } => format!("an object of type {ty}"),
        ParamType::Value(Literal::Number { dim, .. }) => dim
            .map(super::vocab::units::Dim::describe)
            .unwrap_or("a number".into()),
        ParamType::Value(Literal::Vector { dim, .. }) => {
            format!(
                "a vector of {}",
                dim.map(super::vocab::units::Dim::describe)
                    .unwrap_or("numbers".into())
            )
        }
        ParamType::Value(Literal::Str(_)) => "a string".into(),
        ParamType::Value(Literal::Bool(_)) => "a boolean".into(),
    }
}

/// A checked file: its sources (for rendering diagnostics), the program and the diagnostics.
#[derive(Debug)]
pub struct Checked {
    /// The files read, for rendering diagnostics.
    pub sources: crate::diag::SourceMap,
    /// The checked program (complete only without errors).
    pub program: Program,
    /// Every diagnostic, in file order.
    pub diags: Vec<Diagnostic>,
}

impl Checked {
    /// No error among the diagnostics.
    pub fn is_valid(&self) -> bool {
        !self.diags.iter().any(Diagnostic::is_error)
    }
    /// How many errors.
    pub fn errors(&self) -> usize {
        self.diags.iter().filter(|d| d.is_error()).count()
    }
    /// How many warnings.
    pub fn warnings(&self) -> usize {
        self.diags.len() - self.errors()
    }
}

/// Loads a skill file with the files it uses, and checks it.
pub fn check_path(path: &std::path::Path, opts: &Options) -> Checked {
    check(crate::syntax::load_limited(path, opts.max_file_bytes), opts)
}

/// Checks the text of `path` as an editor holds it; the files it `use`s are read from disk.
pub fn check_edited(path: &std::path::Path, text: &[u8], opts: &Options) -> Checked {
    check(
        crate::syntax::load_edited(path, text, opts.max_file_bytes),
        opts,
    )
}

/// Checks text that is not in a file; `use` is not followed.
pub fn check_bytes(name: &str, bytes: &[u8], opts: &Options) -> Checked {
    check(crate::syntax::load_str(name, bytes), opts)
}
