//! Trace files of a run: CSV with a header, or JSON lines; one row per tick.

use std::io::Write;

use ebt_sim::run::Row;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Csv,
    Jsonl,
}

impl Format {
    /// `.jsonl` gives JSON lines; anything else CSV.
    pub fn from_path(path: &std::path::Path) -> Format {
        match path.extension().and_then(|e| e.to_str()) {
            Some("jsonl") => Format::Jsonl,
            _ => Format::Csv,
        }
    }
}

pub const COLUMNS: [&str; 12] = [
    "t",
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "fx",
    "fy",
    "fz",
    "force_norm",
    "active",
];

/// Writes rows as they come; the same run writes the same bytes.
pub struct Trace<W: Write> {
    out: W,
    format: Format,
    line: String,
}

impl<W: Write> Trace<W> {
    pub fn new(mut out: W, format: Format) -> std::io::Result<Trace<W>> {
        if format == Format::Csv {
            writeln!(out, "{}", COLUMNS.join(","))?;
        }
        Ok(Trace {
            out,
            format,
            line: String::with_capacity(256),
        })
    }

    pub fn row(&mut self, r: &Row) -> std::io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let v = [
            r.t,
            r.ee.x.x,
            r.ee.x.y,
            r.ee.x.z,
            r.ee.v.x,
            r.ee.v.y,
            r.ee.v.z,
            r.force.x,
            r.force.y,
            r.force.z,
            r.force.norm(),
        ];
        match self.format {
            Format::Csv => {
                for x in v {
                    let _ = write!(self.line, "{x:.6},");
                }
                self.line.push_str(r.active);
            }
            Format::Jsonl => {
                self.line.push('{');
                for (name, x) in COLUMNS.iter().zip(v) {
                    let _ = write!(self.line, "\"{name}\":{x:.6},");
                }
                let _ = write!(
                    self.line,
                    "\"active\":{}}}",
                    serde_json::Value::from(r.active)
                );
            }
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    pub fn finish(mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}
