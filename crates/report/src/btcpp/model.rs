//! `<TreeNodesModel>`: the custom nodes a document used, each with the ports its
//! uses wrote, and each skill with parameters as a SubTree model (Groot2 shows
//! them as its ports).

use std::collections::BTreeMap;

use ebt_lang::{ParamType, Program, SkillId};

use super::tree_id::tree_id;
use super::values::literal;
use super::xml::{Attr, Xml, attr};

/// A port of a custom node as one use writes it, with what the model says of it.
pub(crate) struct PortUse {
    pub(crate) name: String,
    pub(crate) value: String,
    /// The C++ type, where every value the port can take has one.
    ty: Option<&'static str>,
    doc: String,
}

impl PortUse {
    pub(crate) fn new(name: &str, value: String, ty: Option<&'static str>, doc: &str) -> PortUse {
        let (name, doc) = (name.to_string(), doc.to_string());
        PortUse {
            name,
            value,
            ty,
            doc,
        }
    }
}

/// A custom node's entry in `<TreeNodesModel>`: `Action` or `Condition`, and its ports.
struct Model {
    kind: &'static str,
    /// Port name → (type, description); the type is dropped when two uses disagree.
    ports: BTreeMap<String, (Option<&'static str>, String)>,
}

/// The models of the custom nodes used so far, by node ID.
#[derive(Default)]
pub(crate) struct Models(BTreeMap<&'static str, Model>);

impl Models {
    /// Records a use of the custom node `id` with `ports`.
    pub(crate) fn record(&mut self, kind: &'static str, id: &'static str, ports: &[PortUse]) {
        let model = self.0.entry(id).or_insert_with(|| Model {
            kind,
            ports: BTreeMap::new(),
        });
        for port in ports {
            model
                .ports
                .entry(port.name.clone())
                .and_modify(|(ty, _)| {
                    if *ty != port.ty {
                        *ty = None;
                    }
                })
                .or_insert((port.ty, port.doc.clone()));
        }
    }

    /// Writes `<TreeNodesModel>`: every custom node used, then the skills of
    /// `order` that have parameters.
    pub(crate) fn write(&self, xml: &mut Xml, p: &Program, order: &[SkillId]) {
        xml.start("TreeNodesModel", vec![]);
        for (id, m) in &self.0 {
            let ports = m.ports.iter().map(|(name, (ty, doc))| {
                let mut attrs = vec![attr("name", name)];
                if let Some(ty) = ty {
                    attrs.push(attr("type", ty));
                }
                (attrs, doc.clone())
            });
            model(xml, m.kind, id, "input_port", ports.collect());
        }
        for &id in order {
            let s = p.skill(id);
            let ports = s.params.iter().map(|q| {
                let doc = match &q.kind {
                    ParamType::Object { ty, label: None } => format!("an object: {ty}"),
                    ParamType::Object { ty, label: Some(l) } => format!("an object: {ty}(\"{l}\")"),
                    ParamType::Value(lit) => format!("a value, initially {}", literal(lit, false)),
                };
                (vec![attr("name", &q.name)], doc)
            });
            let ports: Vec<_> = ports.collect();
            if !ports.is_empty() {
                model(xml, "SubTree", &tree_id(&s.name), "inout_port", ports);
            }
        }
        xml.end("TreeNodesModel");
    }
}

/// One model: its ID, and each port's element with its description as its text.
fn model(xml: &mut Xml, kind: &str, id: &str, port: &str, ports: Vec<(Vec<Attr>, String)>) {
    if ports.is_empty() {
        xml.empty(kind, vec![attr("ID", id)]);
        return;
    }
    xml.start(kind, vec![attr("ID", id)]);
    for (attrs, doc) in ports {
        xml.start(port, attrs);
        xml.text(&doc);
        xml.end(port);
    }
    xml.end(kind);
}
