//! Trace files of a run: CSV with a header, or JSON lines; one row per tick.

use std::io::Write;

use serde::Serialize;

use ebt_sim::Row;

/// One JSON line of a trace: the CSV's columns by name.
#[derive(Serialize)]
struct JsonRow<'a> {
    t: f64,
    x: f64,
    y: f64,
    z: f64,
    vx: f64,
    vy: f64,
    vz: f64,
    fx: f64,
    fy: f64,
    fz: f64,
    force_norm: f64,
    active: &'a str,
    qw: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    tx: f64,
    ty: f64,
    tz: f64,
    nodes: Vec<NodeJson<'a>>,
}

/// A node of the tree in a JSON line: its path and what it returned in the tick;
/// for one skipped or failed by a test of its own, the condition that was false and
/// the values it compared.
#[derive(Serialize)]
struct NodeJson<'a> {
    path: &'a str,
    status: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    condition: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    values: Option<Vec<ebt_exec::Reading>>,
}

/// How a trace is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceFormat {
    /// CSV with a header.
    Csv,
    /// One JSON object per line.
    Jsonl,
}

impl TraceFormat {
    /// `.csv` gives CSV, `.jsonl` JSON lines; another extension neither.
    pub fn from_path(path: &std::path::Path) -> Option<TraceFormat> {
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => Some(TraceFormat::Csv),
            Some("jsonl") => Some(TraceFormat::Jsonl),
            _ => None,
        }
    }
}

/// The trace's columns, in order: the contract's twelve (docs/cli.md), then the end
/// effector's orientation (a unit quaternion) and the sensed torque (N m).
pub const COLUMNS: [&str; 19] = [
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
    "qw",
    "qx",
    "qy",
    "qz",
    "tx",
    "ty",
    "tz",
];

/// Writes rows as they come; the same run writes the same bytes.
pub struct Trace<W: Write> {
    out: W,
    format: TraceFormat,
    /// Decimals of every number; `None`: the shortest decimal that reads back as the
    /// same double (Rust's `Display`, serde_json's `ryu`).
    decimals: Option<u8>,
    line: String,
    /// A number written with its decimals, for JSON lines.
    number: String,
}

impl<W: Write> Trace<W> {
    /// A trace into `out`; a CSV starts with its header.
    pub fn new(mut out: W, format: TraceFormat) -> std::io::Result<Trace<W>> {
        if format == TraceFormat::Csv {
            writeln!(out, "{}", COLUMNS.join(","))?;
        }
        Ok(Trace {
            out,
            format,
            decimals: None,
            line: String::with_capacity(256),
            number: String::with_capacity(32),
        })
    }

    /// Every number with `decimals` decimals; `None` (the default) keeps every bit.
    pub fn with_decimals(mut self, decimals: Option<u8>) -> Trace<W> {
        self.decimals = decimals;
        self
    }

    /// `x` in CSV: with the trace's decimals, or the shortest round-trip form.
    fn csv_number(&mut self, x: f64) {
        use std::fmt::Write as _;
        let _ = match self.decimals {
            Some(n) => write!(self.line, "{x:.*}", usize::from(n)),
            None => write!(self.line, "{x}"),
        };
    }

    /// `x` for JSON: the double nearest its decimals, which serde_json writes as them.
    fn json_number(&mut self, x: f64) -> f64 {
        use std::fmt::Write as _;
        let Some(n) = self.decimals else { return x };
        self.number.clear();
        let _ = write!(self.number, "{x:.*}", usize::from(n));
        self.number.parse().unwrap_or(x)
    }

    /// Writes one row.
    pub fn row(&mut self, r: &Row) -> std::io::Result<()> {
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
            r.force_norm(),
        ];
        let q = r.ee.q.quaternion();
        let extra = [q.w, q.i, q.j, q.k, r.torque.x, r.torque.y, r.torque.z];
        match self.format {
            TraceFormat::Csv => {
                for x in v {
                    self.csv_number(x);
                    self.line.push(',');
                }
                self.line.push_str(r.active);
                for x in extra {
                    self.line.push(',');
                    self.csv_number(x);
                }
            }
            TraceFormat::Jsonl => {
                let v = v.map(|x| self.json_number(x));
                let extra = extra.map(|x| self.json_number(x));
                let row = JsonRow {
                    t: v[0],
                    x: v[1],
                    y: v[2],
                    z: v[3],
                    vx: v[4],
                    vy: v[5],
                    vz: v[6],
                    fx: v[7],
                    fy: v[8],
                    fz: v[9],
                    force_norm: v[10],
                    active: r.active,
                    qw: extra[0],
                    qx: extra[1],
                    qy: extra[2],
                    qz: extra[3],
                    tx: extra[4],
                    ty: extra[5],
                    tz: extra[6],
                    nodes: r
                        .tree
                        .tree()
                        .iter()
                        .map(|(i, n)| {
                            let why = r.tree.why(i, r.world, r.state);
                            NodeJson {
                                path: &n.path,
                                status: ebt_exec::Status::name(r.tree.last_status(i)),
                                values: why.as_ref().map(|w| w.values.clone()),
                                condition: why.and_then(|w| w.condition),
                            }
                        })
                        .collect(),
                };
                serde_json::to_writer(&mut self.out, &row)?;
                return self.out.write_all(b"\n");
            }
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    /// Flushes what is buffered.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}
