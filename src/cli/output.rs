//! Printing: diagnostics to stderr (coloured only on a terminal), JSON documents to stdout.

use std::io::{IsTerminal, Write};

use serde::Serialize;

use ebt_lang::{Checked, Style};

/// Colour only on a terminal, and never when NO_COLOR is set (to anything non-empty).
pub(crate) fn stderr_style() -> Style {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    Style {
        color: !no_color && std::io::stderr().is_terminal(),
        ..Style::default()
    }
}

pub(crate) fn print_diagnostics(checked: &Checked) {
    let style = stderr_style();
    let mut err = std::io::stderr().lock();
    for d in &checked.diags {
        let _ = write!(
            err,
            "{}",
            ebt_lang::render_human(&checked.sources, d, style)
        );
    }
}

pub(crate) fn plural(n: usize, word: &str) -> String {
    format!("{n} {word}{}", if n == 1 { "" } else { "s" })
}

/// One JSON document on stdout, keys sorted (the order `docs/cli.md` shows).
pub(crate) fn print_json(doc: &impl Serialize, pretty: bool) {
    // Through a `Value`, whose maps are sorted: the output does not depend on field order.
    let value = serde_json::to_value(doc).expect("typed reports always serialise");
    if pretty {
        println!(
            "{}",
            serde_json::to_string_pretty(&value).expect("JSON values always serialise")
        );
    } else {
        println!("{value}");
    }
}
