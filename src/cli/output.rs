//! Printing: diagnostics to stderr (coloured only on a terminal), JSON documents to stdout.

use std::fmt;
use std::io::{IsTerminal, Write};

use serde::Serialize;

use ebt_lang::Style;

/// Colour only on a terminal, and never when NO_COLOR is set (to anything non-empty).
pub(crate) fn stderr_style() -> Style {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    Style {
        color: !no_color && std::io::stderr().is_terminal(),
        ..Style::default()
    }
}

/// Diagnostics rendered for people, in the style of stderr.
pub(crate) fn render(sources: &ebt_lang::SourceMap, diags: &[ebt_lang::Diagnostic]) -> String {
    let style = stderr_style();
    diags
        .iter()
        .map(|d| ebt_lang::render_human(sources, d, style))
        .collect()
}

/// [`render`] of a library's diagnostics.
pub(crate) fn render_diagnostics(d: &ebt_api::Diagnostics) -> String {
    render(&d.sources, &d.diags)
}

/// Diagnostics on stderr, each written as it is rendered.
pub(crate) fn print_diagnostics(sources: &ebt_lang::SourceMap, diags: &[ebt_lang::Diagnostic]) {
    let style = stderr_style();
    let mut err = std::io::stderr().lock();
    for d in diags {
        let _ = write!(err, "{}", ebt_lang::render_human(sources, d, style));
    }
}

/// `println!` for results: a closed pipe (`ebt enumerate | head`) ends the process
/// quietly with exit 0, as `ls | head` does; any other write error (a full disk) is
/// one line on stderr and exit 2.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::cli::output::write_stdout(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `print!` for results, with [`outln!`]'s handling of write errors.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::output::write_stdout(format_args!($($arg)*))
    };
}

pub(crate) fn write_stdout(args: fmt::Arguments<'_>) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = stdout.write_fmt(args).and_then(|()| stdout.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write the output: {e}");
        std::process::exit(2);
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
        outln!(
            "{}",
            serde_json::to_string_pretty(&value).expect("JSON values always serialise")
        );
    } else {
        outln!("{value}");
    }
}
