//! What is written at an offset of a document: the name under the cursor and
//! what kind of thing it names, for hover and go to definition.

use ebt_lang::{Span, ast};

/// A name in the text and what it is.
pub(crate) enum Hit<'a> {
    /// A skill's or primitive's name: its declaration, or a use as a child or `exec:`.
    Skill(&'a str),
    /// A parameter of the declaration `decl`: where declared, or where used.
    Param { decl: &'a ast::Decl, name: &'a str },
    /// A ConfigMotion parameter, with its axis (`c_F.z`).
    Setting(&'a str),
    /// The name of a binding in a use of a skill: `target` in `push(target: hole)`.
    Binding { callee: &'a str, name: &'a str },
    /// A condition's name (`relation`).
    Condition(&'a str),
    /// An Allen relation or scene relation name (`dx`, `contain`).
    Relation(&'a str),
    /// A property in `object[Property]`.
    Property(&'a str),
    /// A processor's name (`Serial*`).
    Processor(&'a str),
    /// The path of a `use`.
    Use(&'a str),
}

fn inside(span: Span, offset: usize) -> bool {
    let r = span.range();
    r.start <= offset && offset <= r.end
}

/// The name at `offset` and its span.
pub(crate) fn at(file: &ast::File, offset: usize) -> Option<(Hit<'_>, Span)> {
    for u in &file.uses {
        if inside(u.span(), offset) {
            return Some((Hit::Use(&u.path), u.span()));
        }
    }
    let decl = file.decls.iter().find(|d| inside(d.span(), offset))?;
    if inside(decl.name.span(), offset) {
        return Some((Hit::Skill(&decl.name.text), decl.name.span()));
    }
    for p in &decl.params {
        if inside(p.name.span(), offset) {
            return Some((param(decl, &p.name), p.name.span()));
        }
    }
    let hit = (decl.pre.iter().chain(&decl.post))
        .filter(|c| inside(c.span, offset))
        .find_map(|c| in_condition(decl, c, offset));
    if hit.is_some() {
        return hit;
    }
    if let Some(p) = &decl.processor
        && let Some(hit) = processor(p, offset)
    {
        return Some(hit);
    }
    let calls = decl.children.iter().flatten().chain(decl.exec.as_ref());
    calls
        .filter(|call| inside(call.span(), offset))
        .find_map(|call| in_call(decl, call, offset))
}

/// A use of the parameter `name` of `decl`.
fn param<'a>(decl: &'a ast::Decl, name: &'a ast::Ident) -> Hit<'a> {
    Hit::Param {
        decl,
        name: &name.text,
    }
}

/// In the condition `c` of `decl`: its name, a parameter or relation it names, or
/// the object or property of an access.
fn in_condition<'a>(
    decl: &'a ast::Decl,
    c: &'a ast::Condition,
    offset: usize,
) -> Option<(Hit<'a>, Span)> {
    if inside(c.name.span(), offset) {
        return Some((Hit::Condition(&c.name.text), c.name.span()));
    }
    for a in &c.args {
        match a {
            ast::CondArg::Name(n) if inside(n.span(), offset) => {
                let declared = decl.params.iter().any(|p| p.name.text == n.text);
                let hit = if declared {
                    param(decl, n)
                } else {
                    Hit::Relation(&n.text)
                };
                return Some((hit, n.span()));
            }
            ast::CondArg::Access {
                object, property, ..
            } => {
                if inside(object.span(), offset) {
                    return Some((param(decl, object), object.span()));
                }
                if inside(property.span(), offset) {
                    return Some((Hit::Property(&property.text), property.span()));
                }
            }
            _ => {}
        }
    }
    None
}

/// In a use `call` (a child or `exec:`) within `decl`: the callee, an argument's
/// name (a setting of a built-in, a binding of a skill), or a parameter passed.
fn in_call<'a>(decl: &'a ast::Decl, call: &'a ast::Call, offset: usize) -> Option<(Hit<'a>, Span)> {
    if inside(call.name.span(), offset) {
        return Some((Hit::Skill(&call.name.text), call.name.span()));
    }
    for a in &call.args {
        if let Some(n) = &a.name
            && inside(n.span(), offset)
        {
            let hit = match call.name.text.as_str() {
                "ConfigMotion" | "MotionCtrl" | "Wait" => Hit::Setting(&n.text),
                callee => Hit::Binding {
                    callee,
                    name: &n.text,
                },
            };
            return Some((hit, n.span()));
        }
        if let ast::ArgValue::Name(n) = &a.value
            && inside(n.span(), offset)
        {
            return Some((param(decl, n), n.span()));
        }
    }
    None
}

fn processor(p: &ast::ProcExpr, offset: usize) -> Option<(Hit<'_>, Span)> {
    if inside(p.name.span(), offset) {
        return Some((Hit::Processor(&p.name.text), p.name.span()));
    }
    p.args.iter().flatten().find_map(|a| match a {
        ast::ProcArg::Proc(inner) => processor(inner, offset),
        ast::ProcArg::Number { .. } => None,
    })
}
