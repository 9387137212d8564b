//! Our pest → diagnostic adapter: the file, the position, and human names for what was expected.

use super::parser::Rule;
use crate::Code;
use crate::diag::{Diagnostic, FileId, Span};

/// Adapts a pest error to a diagnostic with the file, the exact position and
/// human names for what was expected (pest's own miette support loses the file).
pub(super) fn pest_error(
    file: FileId,
    src: &str,
    base: usize,
    e: pest::error::Error<Rule>,
) -> Diagnostic {
    let attempts = e.parse_attempts();
    let at = base
        + match (&attempts, e.location) {
            (Some(a), _) => a.max_position,
            (None, pest::error::InputLocation::Pos(p)) => p,
            (None, pest::error::InputLocation::Span((s, _))) => s,
        };
    let rest = &src[at..];
    let found_len = match rest.chars().next() {
        None => 0,
        Some(c) if c.is_alphanumeric() || c == '_' => rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len()),
        Some(c) => c.len_utf8(),
    };
    let found = if found_len == 0 {
        "the end of the file".to_string()
    } else {
        format!("`{}`", &rest[..found_len])
    };
    let mut owned: Vec<String> = Vec::new();
    if let Some(a) = &attempts {
        for t in a.expected_tokens() {
            // Literal tokens display as themselves; ranges and built-ins say little to a user.
            let token = t.to_string();
            let name = token_name(&token);
            // But for `value_start`'s, whose ranges are named "a value".
            let range = token.chars().count() == 4 && token.contains("..");
            let noise = matches!(
                token.as_str(),
                " " | "\n" | "\t" | "\r" | "#" | "BUILTIN_RULE"
            ) || (range && name != "a value");
            if !noise {
                owned.push(name);
            }
        }
        for stack in a.call_stacks() {
            let rule = stack.deepest.get_rule().copied().or(stack.parent);
            if let Some(name) = rule.and_then(rule_name) {
                owned.push(name.to_string());
            }
        }
    }
    if owned.is_empty()
        && let pest::error::ErrorVariant::ParsingError { positives, .. } = &e.variant
    {
        owned.extend(
            positives
                .iter()
                .filter_map(|r| rule_name(*r))
                .map(String::from),
        );
    }
    owned.retain(|n| !n.is_empty());
    owned.sort_unstable();
    owned.dedup();
    let expected: Vec<&str> = owned.iter().map(String::as_str).collect();
    let expected_text = match expected.as_slice() {
        [] => "something else".to_string(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    };
    let help = if found_len == 0 {
        Some("a block is not closed: each `{` needs its `}`, each `(` its `)`".to_string())
    } else if ["`skill`", "`primitive`", "`use`", "`library`"].contains(&found.as_str()) {
        Some("the declaration before this one is not closed: its `{` needs a `}`".to_string())
    } else if expected.contains(&"`:`") {
        Some(
            "a `:` goes between a name and what it is: `processor: Serial`, `gripper: Gripper`"
                .to_string(),
        )
    } else if expected
        .contains(&"a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)")
    {
        Some(
            "a skill's body holds only its fields; children go inside `children { ... }`"
                .to_string(),
        )
    } else if expected.contains(&"`skill`, `primitive`, `use` or `library`") {
        Some(
            "a file holds `skill` and `primitive` declarations, `use \"file.skill\"` and `library`"
                .to_string(),
        )
    } else {
        None
    };
    let next_item = ["`skill`", "`primitive`", "`use`", "`library`"].contains(&found.as_str());
    if (found_len == 0 || next_item)
        && let Some((o, misplaced)) = super::unclosed::unclosed(src, base, at)
    {
        let bracket = &src[o..=o];
        let close = match bracket {
            "{" => "}",
            "(" => ")",
            _ => "]",
        };
        let here = if found_len == 0 {
            "the file ends here"
        } else {
            "the next declaration starts here"
        };
        return Diagnostic::error(Code::Syntax, format!("this `{bracket}` is not closed"))
            .label(Span::new(file, o, o + 1), format!("this `{bracket}` has no `{close}`"))
            .label(Span::new(file, at, at + found_len), here)
            .help(if misplaced {
                format!("add its `{close}`: the `{close}` below it, at another indentation, closed the outer block instead")
            } else {
                format!("add a `{close}` where the block it opens ends")
            });
    }
    Diagnostic::error(
        Code::Syntax,
        format!("expected {expected_text}, found {found}"),
    )
    .label(
        Span::new(file, at, at + found_len),
        format!("expected {expected_text}"),
    )
    .help_opt(help)
}

/// What an expected literal token is called in messages: structural tokens as
/// themselves, the rest by what they begin; empty for tokens that only continue a word.
pub(super) fn token_name(token: &str) -> String {
    match token {
        // `_` only continues a word; `nan` and `inf` are parsed only to be refused.
        "_" | "NAN" | "INF" | "INFINITY" => String::new(),
        "!=" | "<=" | "<" | "=" | ">=" | ">" => "a comparison operator".into(),
        // The ranges are `value_start`'s.
        "\"" | "+" | "-" | "[" | "true" | "false" | "\"..\"" | "[..[" => "a value".into(),
        "children" | "exec" | "params" | "post" | "pre" | "processor" => {
            "a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)".into()
        }
        "library" | "primitive" | "skill" | "use" => {
            "`skill`, `primitive`, `use` or `library`".into()
        }
        other => format!("`{other}`"),
    }
}

/// What a rule is called in messages; `None` for rules that only make noise there.
pub(super) fn rule_name(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::EOI => "the end of the file",
        Rule::use_decl | Rule::library_decl | Rule::skill | Rule::primitive => {
            "`skill`, `primitive`, `use` or `library`"
        }
        Rule::kw_use | Rule::kw_library | Rule::kw_skill | Rule::kw_primitive => {
            "`skill`, `primitive`, `use` or `library`"
        }
        Rule::name | Rule::ident => "a name",
        Rule::skill_type => "a type",
        Rule::body => "`{`",
        Rule::params
        | Rule::pre
        | Rule::post
        | Rule::processor
        | Rule::children
        | Rule::exec
        | Rule::kw_params
        | Rule::kw_pre
        | Rule::kw_post
        | Rule::kw_processor
        | Rule::kw_children
        | Rule::kw_exec => "a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)",
        Rule::param => "a parameter (`name: Type` or `name: value`)",
        Rule::object_type => "an object type",
        Rule::condition | Rule::negation => "a condition",
        Rule::comparator => "a comparison operator",
        Rule::access => "`object[Property]`",
        Rule::proc_expr | Rule::proc_name => "a processor",
        Rule::call => "a skill or primitive",
        Rule::arg | Rule::arg_name => "an argument",
        Rule::value | Rule::quantity | Rule::number => "a value",
        Rule::vector => "a vector",
        Rule::unit | Rule::unit_factor => "a unit",
        Rule::string | Rule::string_body => "a string",
        Rule::boolean => "`true` or `false`",
        _ => return None,
    })
}
