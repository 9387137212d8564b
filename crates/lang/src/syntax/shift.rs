//! Moving parsed text: the spans of a declaration (and of its diagnostics) that
//! now sits `by` bytes later in the file, after an edit before it.

use super::ast::*;
use crate::diag::{Diagnostic, Span};

pub(super) trait Shift {
    fn shift(&mut self, by: isize);
}

impl Shift for Span {
    fn shift(&mut self, by: isize) {
        let at = |x: u32| (x as isize + by) as u32;
        (self.start, self.end) = (at(self.start), at(self.end));
    }
}

impl<T: Shift> Shift for Vec<T> {
    fn shift(&mut self, by: isize) {
        self.iter_mut().for_each(|x| x.shift(by));
    }
}

impl<T: Shift> Shift for Box<T> {
    fn shift(&mut self, by: isize) {
        (**self).shift(by);
    }
}

impl<T: Shift> Shift for Option<T> {
    fn shift(&mut self, by: isize) {
        if let Some(x) = self {
            x.shift(by);
        }
    }
}

impl Shift for Diagnostic {
    fn shift(&mut self, by: isize) {
        self.labels.iter_mut().for_each(|l| l.span.shift(by));
    }
}

/// `span`, and every field given, moves by the same amount.
macro_rules! shift_fields {
    ($($t:ty => $($field:ident),*;)*) => {$(
        impl Shift for $t {
            fn shift(&mut self, by: isize) {
                $(self.$field.shift(by);)*
            }
        }
    )*};
}
shift_fields! {
    Ident => span;
    Use => span;
    Str => span;
    Quantity => span, unknown_unit;
    Decl => name, ty, params, pre, post, processor, children, exec, keyword, span;
    Param => name, kind;
    Condition => name, args, span;
    ProcExpr => name, args, span;
    Call => name, args, span;
    Arg => name, value, span;
}

impl Shift for ParamKind {
    fn shift(&mut self, by: isize) {
        match self {
            ParamKind::Object { ty, label } => {
                ty.shift(by);
                label.shift(by);
            }
            ParamKind::Value(v) => v.shift(by),
        }
    }
}

impl Shift for Value {
    fn shift(&mut self, by: isize) {
        match self {
            Value::Quantity(q) => q.shift(by),
            Value::Vector { items, span } => {
                items.shift(by);
                span.shift(by);
            }
            Value::Str(s) => s.shift(by),
            Value::Bool { span, .. } => span.shift(by),
        }
    }
}

impl Shift for CondArg {
    fn shift(&mut self, by: isize) {
        match self {
            CondArg::Comparator { span, .. } => span.shift(by),
            CondArg::Access {
                object,
                property,
                span,
            } => {
                object.shift(by);
                property.shift(by);
                span.shift(by);
            }
            CondArg::Value(v) => v.shift(by),
            CondArg::Name(i) => i.shift(by),
        }
    }
}

impl Shift for ProcArg {
    fn shift(&mut self, by: isize) {
        match self {
            ProcArg::Proc(p) => p.shift(by),
            ProcArg::Number { span, .. } => span.shift(by),
        }
    }
}

impl Shift for ArgValue {
    fn shift(&mut self, by: isize) {
        match self {
            ArgValue::Value(v) => v.shift(by),
            ArgValue::Name(i) => i.shift(by),
        }
    }
}

impl Shift for super::parser::Item {
    fn shift(&mut self, by: isize) {
        match self {
            super::parser::Item::Use(u) => u.shift(by),
            super::parser::Item::Library(s) => s.shift(by),
            super::parser::Item::Decl(d) => d.shift(by),
            super::parser::Item::Broken(name) => name.shift(by),
        }
    }
}
