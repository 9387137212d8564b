//! Processors: the paper's Serial, Selector, Parallel and decorators, with their arguments.

use super::*;

impl Resolver<'_, '_> {
    /// The processor `p` names, its arguments checked; `None` once reported.
    pub(super) fn processor(&mut self, p: &ast::ProcExpr) -> Option<Processor> {
        let simple = |proc: Processor, this: &mut Self| this.simple_processor(p, proc);
        match p.name.text.as_str() {
            "Serial" | "->" => simple(Processor::Serial { memory: false }, self),
            "Serial*" | "->*" => simple(Processor::Serial { memory: true }, self),
            "Selector" | "?" => simple(Processor::Selector { memory: false }, self),
            "Selector*" | "?*" => simple(Processor::Selector { memory: true }, self),
            "ParallelFf" => simple(Processor::ParallelFf, self),
            "ParallelFs" => simple(Processor::ParallelFs, self),
            "Parallel" => simple(Processor::Parallel, self),
            "NoFail" | "RetryOnFail" | "Timeout" => self.decorator(p),
            _ => {
                self.unknown_processor(p);
                None
            }
        }
    }

    /// A processor without arguments: any given are reported, and only a
    /// non-empty list drops it.
    fn simple_processor(&mut self, p: &ast::ProcExpr, proc: Processor) -> Option<Processor> {
        let name = p.name.text.as_str();
        if let Some(a) = p.args.as_deref() {
            self.err(
                Diagnostic::error(Code::Arity, format!("`{name}` takes no arguments"))
                    .label(p.span, "arguments given here")
                    .help(format!("write `processor: {name}`")),
            );
            if !a.is_empty() {
                return None;
            }
        }
        Some(proc)
    }

    /// `NoFail(p)`, `RetryOnFail(p, n)` or `Timeout(p, d)`: a processor decorated.
    fn decorator(&mut self, p: &ast::ProcExpr) -> Option<Processor> {
        let name = p.name.text.as_str();
        let form = match name {
            "NoFail" => "NoFail(Serial)",
            "RetryOnFail" => "RetryOnFail(Serial, 3)",
            _ => "Timeout(Serial, 5 s)",
        };
        let want = if name == "NoFail" { 1 } else { 2 };
        let a = p.args.as_deref().unwrap_or(&[]);
        if a.len() != want {
            self.err(
                Diagnostic::error(
                    Code::Arity,
                    format!(
                        "`{name}` takes {want} argument{}, found {}",
                        if want == 1 { "" } else { "s" },
                        a.len()
                    ),
                )
                .label(p.span, format!("expected `{form}`"))
                .help(format!(
                    "`{name}` decorates a processor: `processor: {form}`"
                )),
            );
            return None;
        }
        let inner = self.decorated(name, form, &a[0])?;
        match name {
            "NoFail" => Some(Processor::NoFail(Box::new(inner))),
            "Timeout" => self.timeout(inner, &a[1]),
            _ => self.retry_on_fail(inner, &a[1]),
        }
    }

    /// A decorator's first argument: the processor it decorates.
    fn decorated(&mut self, name: &str, form: &str, arg: &ast::ProcArg) -> Option<Processor> {
        match arg {
            ast::ProcArg::Proc(inner) => self.processor(inner),
            ast::ProcArg::Number { span, .. } => {
                self.err(
                    Diagnostic::error(
                        Code::ProcessorArg,
                        format!("`{name}` decorates a processor, not a number"),
                    )
                    .label(*span, "expected a processor")
                    .help(format!("write `processor: {form}`")),
                );
                None
            }
        }
    }

    /// `RetryOnFail(p, n)`'s count: a whole number of tries, at least 1, without a unit.
    fn retry_on_fail(&mut self, inner: Processor, n: &ast::ProcArg) -> Option<Processor> {
        match n {
            ast::ProcArg::Number {
                value, dim: None, ..
            } if *value >= 1.0 && value.fract() == 0.0 && *value <= u32::MAX as f64 => {
                Some(Processor::RetryOnFail(Box::new(inner), *value as u32))
            }
            other => {
                let (span, timed) = match other {
                    ast::ProcArg::Number { span, dim, .. } => (*span, dim.is_some()),
                    ast::ProcArg::Proc(e) => (e.span, false),
                };
                self.err(
                    Diagnostic::error(
                        Code::RetryCount,
                        "the number of tries must be a whole number of at least 1",
                    )
                    .label(span, "not a count of tries")
                    .help(if timed {
                        "a count has no unit; to bound the time, use `Timeout(Serial, 3 s)`"
                    } else {
                        "write `RetryOnFail(Serial, 3)` to try up to 3 times"
                    }),
                );
                None
            }
        }
    }

    /// A processor of no known name, with the paper's name for a BehaviorTree.CPP one.
    fn unknown_processor(&mut self, p: &ast::ProcExpr) {
        let name = p.name.text.as_str();
        let hint = match name {
            "Sequence" | "ReactiveSequence" => {
                Some("did you mean `Serial`? (ebt uses the paper's names)".to_string())
            }
            "SequenceWithMemory" | "SequenceStar" | "SerialStar" => {
                Some("did you mean `Serial*`?".to_string())
            }
            "Fallback" | "ReactiveFallback" => {
                Some("did you mean `Selector`? (ebt uses the paper's names)".to_string())
            }
            "SelectorStar" => Some("did you mean `Selector*`?".to_string()),
            _ => did_you_mean(name, PROCESSORS),
        };
        self.err(
            Diagnostic::error(
                Code::UnknownProcessor,
                format!("unknown processor `{name}`"),
            )
            .label(p.name.span, "not a processor")
            .help(hint.unwrap_or_else(|| {
                "the processors are Serial, Serial*, Selector, Selector*, ParallelFf, ParallelFs, \
                     Parallel, NoFail(p), RetryOnFail(p, n) and Timeout(p, d)"
                    .into()
            })),
        );
    }

    /// `Timeout(p, d)`'s duration: a time (a bare number is seconds), finite and positive.
    fn timeout(&mut self, inner: Processor, d: &ast::ProcArg) -> Option<Processor> {
        let (value, dim, span) = match d {
            ast::ProcArg::Number { value, dim, span } => (*value, *dim, *span),
            ast::ProcArg::Proc(e) => {
                self.err(
                    Diagnostic::error(Code::TimeoutDuration, "`Timeout` needs a duration")
                        .label(e.span, "a processor, not a duration")
                        .help("write `Timeout(Serial, 5 s)`: fail the children after 5 s"),
                );
                return None;
            }
        };
        if let Some(d) = dim.filter(|d| *d != Dim::TIME) {
            self.err(
                Diagnostic::error(
                    Code::Dimension,
                    format!("`Timeout`'s duration is a time, given {}", d.describe()),
                )
                .label(span, "not a time")
                .help("write seconds: `5 s`, `500 ms`"),
            );
            return None;
        }
        if !(value.is_finite() && value > 0.0) {
            self.err(
                Diagnostic::error(
                    Code::TimeoutDuration,
                    format!("a timeout must be longer than 0 s, not {value} s"),
                )
                .label(span, "not a positive duration")
                .help("a Timeout of 0 s would fail before its children run"),
            );
            return None;
        }
        Some(Processor::Timeout(Box::new(inner), value))
    }
}
