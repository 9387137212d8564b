//! Building the executor: a checked program expanded into an instance tree
//! (`expand.rs`), grounded in a world (`ground.rs`), with the diagnostics of both.

use ebt_lang::{Code, Diagnostic, ParamType, Program, SkillId};
use ebt_world::World;

use crate::executor::Executor;
use crate::expand::Expander;
use crate::ground::{decide_facts, ground_objects};

/// Expands `root`'s tree and grounds it in `world`.
pub fn build(program: &Program, root: SkillId, world: &World) -> Result<Executor, Vec<Diagnostic>> {
    let mut x = Expander::new(world);
    x.expand(program, root).map_err(|d| vec![d])?;
    let mut diags = unused_settings(program, world, &x.used);
    ground_objects(
        world,
        &x.key_names,
        &x.key_info,
        &mut x.blackboard,
        &mut diags,
    );
    if !diags.is_empty() {
        return Err(diags);
    }
    decide_facts(world, &x.facts, &x.blackboard, &mut x.nodes);
    Ok(Executor::new(x.into_tree()))
}

/// A diagnostic for each of the world's `--set skill...` settings that replaced
/// nothing (`used` says which did): a misspelt skill or a parameter it does not set.
fn unused_settings(program: &Program, world: &World, used: &[bool]) -> Vec<Diagnostic> {
    let unused = world.skill_settings.iter().zip(used).filter(|(_, u)| !**u);
    unused.map(|(set, _)| {
        let near =
            ebt_lang::did_you_mean(&set.skill, program.skills.iter().map(|k| k.name.as_str()));
        let axis = set.axis.map_or(String::new(), |a| {
            format!(".{}", ["x", "y", "z"][a as usize])
        });
        let name = ebt_lang::params::info(set.param).name;
        Diagnostic::error(
            Code::BadSet,
            format!("`--set {}` changes nothing: no `ConfigMotion` of a skill `{}` in this tree sets `{name}{axis}`", set.key, set.skill),
        )
        .help(near.unwrap_or_else(|| {
            "a skill's setting replaces a value its ConfigMotion writes; name a skill of the tree and a parameter it sets".into()
        }))
    }).collect()
}

/// `ebt check --world`: the diagnostics of grounding the program in `world`, without running it.
/// A program with a root is expanded and grounded; a library's object parameters must
/// each find an object of their type. [`world_lint`](crate::world_lint)'s verdicts come first.
pub fn ground_check(program: &Program, world: &World) -> Vec<Diagnostic> {
    let mut diags = crate::world_lint(program, world);
    diags.extend(match program.root {
        Some(root) => build(program, root, world).err().unwrap_or_default(),
        None => library_grounding(program, world),
    });
    diags
}

/// The object parameters of a library (no root) that no object of the world could ground.
fn library_grounding(program: &Program, world: &World) -> Vec<Diagnostic> {
    program
        .skills
        .iter()
        .flat_map(|s| &s.params)
        .filter_map(|p| match &p.kind {
            ParamType::Object { ty, label }
                if world.candidates(ty, label.as_deref()).next().is_none() =>
            {
                Some(
                    Diagnostic::error(
                        Code::Grounding,
                        format!(
                            "parameter `{}` grounds in no object: the world has no {ty}",
                            p.name
                        ),
                    )
                    .label(p.span, "declared here")
                    .help("add such an object to the world, or change the parameter's type"),
                )
            }
            _ => None,
        })
        .collect()
}
