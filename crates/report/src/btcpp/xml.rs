//! The XML writer: elements with their attributes, each value escaped here,
//! character by character; quick-xml keeps the nesting and the indentation.

use std::borrow::Cow;

use quick_xml::Writer;
use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::name::QName;

/// One attribute or port: its name and its value, unescaped.
pub(crate) type Attr = (String, String);

pub(crate) fn attr(name: &str, value: &str) -> Attr {
    (name.to_string(), value.to_string())
}

/// A document being written, in memory.
pub(crate) struct Xml {
    w: Writer<Vec<u8>>,
}

impl Xml {
    /// A document with its XML declaration.
    pub(crate) fn new() -> Xml {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        let decl = BytesDecl::new("1.0", Some("UTF-8"), None);
        write(&mut w, Event::Decl(decl));
        Xml { w }
    }

    pub(crate) fn start(&mut self, tag: &str, attrs: Vec<Attr>) {
        write(&mut self.w, Event::Start(element(tag, &attrs)));
    }

    pub(crate) fn end(&mut self, tag: &str) {
        write(&mut self.w, Event::End(BytesEnd::new(tag)));
    }

    pub(crate) fn empty(&mut self, tag: &str, attrs: Vec<Attr>) {
        write(&mut self.w, Event::Empty(element(tag, &attrs)));
    }

    /// A text, escaped here.
    pub(crate) fn text(&mut self, text: &str) {
        let text = escape(text);
        write(
            &mut self.w,
            Event::Text(BytesText::from_escaped(text.as_str())),
        );
    }

    /// The document, ending in a newline.
    pub(crate) fn finish(self) -> String {
        String::from_utf8(self.w.into_inner()).expect("the writer was given UTF-8 only") + "\n"
    }
}

fn write(w: &mut Writer<Vec<u8>>, event: Event<'_>) {
    w.write_event(event)
        .expect("writing into memory cannot fail");
}

/// An element with its attributes, each value escaped here.
fn element<'a>(tag: &'a str, attrs: &[Attr]) -> BytesStart<'a> {
    let mut e = BytesStart::new(tag);
    for (name, value) in attrs {
        e.push_attribute(Attribute {
            key: QName(name),
            value: Cow::Owned(escape(value)),
        });
    }
    e
}

/// XML-escapes an attribute value or a text: markup characters become entities,
/// tab and line breaks character references (a parser would turn them into blanks),
/// and the control characters XML 1.0 cannot carry at all U+FFFD.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if c < ' ' || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}
