//! A checked tree as BehaviorTree.CPP v4 XML: one `<BehaviorTree>` per skill,
//! the processors as BT.CPP's controls and decorators, conditions and built-in
//! primitives as custom nodes declared in `<TreeNodesModel>`. docs/btcpp.md has
//! the mapping, why each choice is exact, and what does not map.
//!
//! Attribute values and texts are escaped by the writer (`xml.rs`), character by
//! character; quick-xml keeps the nesting. Values are written in SI units
//! (`values.rs`); `nodes.rs` maps a skill's tree, `model.rs` the models.

mod model;
mod nodes;
mod tree_id;
mod values;
mod xml;

use std::collections::HashSet;

use ebt_lang::{Binding, Child, Operand, ParamType, Program, SkillBody, SkillId, SourceMap};

use model::Models;
use nodes::Out;
use tree_id::tree_id;
use values::literal;
use xml::{Xml, attr};

/// Writes the tree under `root` as BehaviorTree.CPP v4 XML: every skill reached
/// from `root` once, `root` the tree to execute, every custom node in the model.
pub fn btcpp(p: &Program, sources: &SourceMap, root: SkillId) -> String {
    let (order, values) = walk(p, root);
    let mut out = Out {
        xml: Xml::new(),
        models: Models::default(),
    };
    let main = attr("main_tree_to_execute", &tree_id(&p.skill(root).name));
    out.xml.start("root", vec![attr("BTCPP_format", "4"), main]);
    for &id in &order {
        let s = p.skill(id);
        out.xml
            .start("BehaviorTree", vec![attr("ID", &tree_id(&s.name))]);
        let values: &[(String, String)] = if id == root { &values } else { &[] };
        out.skill(p, sources, s, values);
        out.xml.end("BehaviorTree");
    }
    let Out { mut xml, models } = out;
    models.write(&mut xml, p, &order);
    xml.end("root");
    xml.finish()
}

/// Every skill reached from `root`, each once, in preorder; and the value keys with
/// their initial values, as ebt's executor makes them: a key is a parameter's name
/// unless the parent binds it to one of its own, and starts at the literal of the
/// first declaration met in preorder.
fn walk(p: &Program, root: SkillId) -> (Vec<SkillId>, Vec<(String, String)>) {
    let (mut order, mut values) = (Vec::new(), Vec::new());
    let mut known = HashSet::new();
    let mut seen = HashSet::new();
    let mut stack: Vec<(SkillId, &[Binding])> = vec![(root, &[])];
    while let Some((id, bindings)) = stack.pop() {
        let s = p.skill(id);
        for (j, q) in s.params.iter().enumerate() {
            let to_parent = bindings
                .iter()
                .any(|b| b.param == j && matches!(b.value, Operand::Param(_)));
            if to_parent || !known.insert(q.name.as_str()) {
                continue;
            }
            if let ParamType::Value(lit) = &q.kind {
                values.push((q.name.clone(), literal(lit, false)));
            }
        }
        // A skill used again has the same children with the same bindings: no new keys.
        if !seen.insert(id) {
            continue;
        }
        order.push(id);
        if let SkillBody::Compound { children, .. } = &s.body {
            for c in children.iter().rev() {
                if let Child::Skill { id, bindings, .. } = c {
                    stack.push((*id, bindings));
                }
            }
        }
    }
    (order, values)
}
