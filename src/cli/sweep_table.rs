//! A sweep's result as a table for people: a row per bin (per cell of a grid),
//! the success rate with its 95 % Wilson interval, time-outs and contacts.

use ebt_report::Unit;
use ebt_sim::{CellResult, SweepResult};

/// Prints `result` under the line `title`, each key's bins in `units` (mm, deg, N).
pub(crate) fn print(result: &SweepResult, title: &str, units: &[Unit]) {
    outln!("{title}");
    let table = Table::new(result, units);
    outln!("{}", table.head());
    for c in &result.cells {
        outln!("{}", table.row(c));
    }
    if !table.contacts.is_empty() {
        outln!(
            "(contact columns: trials in which the pair touched; `--format json` adds how many of those succeeded)"
        );
    }
}

/// The layout of the table: its keys, their units and column widths, the contact pairs.
struct Table<'a> {
    keys: &'a [String],
    units: &'a [Unit],
    /// A grid (several keys): a `from..to` column per key; one key: `from` and `to` columns as published.
    grid: bool,
    /// Each key column's width (a grid's).
    widths: Vec<usize>,
    /// The contact monitors' names, a column each.
    contacts: Vec<&'a str>,
}

impl<'a> Table<'a> {
    fn new(result: &'a SweepResult, units: &'a [Unit]) -> Table<'a> {
        let cells = &result.cells;
        let contacts = cells
            .first()
            .map(|c| c.contacts.keys().map(String::as_str).collect())
            .unwrap_or_default();
        let mut table = Table {
            keys: &result.keys,
            units,
            grid: result.keys.len() != 1,
            widths: vec![12, 12],
            contacts,
        };
        if table.grid {
            table.widths = (0..result.keys.len())
                .map(|i| {
                    let u = table.unit(i);
                    cells
                        .iter()
                        .map(|c| span(c.bounds[i], u).len())
                        .chain([u.label(&result.keys[i]).len()])
                        .max()
                        .unwrap_or(0)
                })
                .collect();
        }
        table
    }

    /// Key `i`'s unit.
    fn unit(&self, i: usize) -> Unit {
        self.units.get(i).copied().unwrap_or(Unit::PLAIN)
    }

    /// The header line.
    fn head(&self) -> String {
        let mut head = String::new();
        if self.grid {
            for (i, (k, w)) in self.keys.iter().zip(&self.widths).enumerate() {
                head.push_str(&format!("{:>w$} ", self.unit(i).label(k)));
            }
        } else {
            let u = self.unit(0);
            head.push_str(&format!("{:>12} {:>12} ", u.label("from"), u.label("to")));
        }
        head.push_str(&format!(
            "{:>7} {:>10} {:>6} {:>13} {:>9}",
            "trials", "successes", "rate", "95% interval", "timeouts"
        ));
        for n in &self.contacts {
            head.push_str(&format!(" {n:>w$}", w = n.len().max(12)));
        }
        head
    }

    /// The line of cell `c`.
    fn row(&self, c: &CellResult) -> String {
        let mut line = String::new();
        if self.grid {
            for (i, (b, w)) in c.bounds.iter().zip(&self.widths).enumerate() {
                line.push_str(&format!("{:>w$} ", span(*b, self.unit(i))));
            }
        } else {
            let [from, to] = c.bounds[0];
            let u = self.unit(0);
            line.push_str(&format!("{:>12} {:>12} ", u.number(from), u.number(to)));
        }
        let (lo, hi) = ebt_report::wilson(c.successes, c.trials);
        let (rate, interval) = if c.trials == 0 {
            ("-".to_string(), "-".to_string())
        } else {
            let rate = 100.0 * c.successes as f64 / c.trials as f64;
            (
                format!("{rate:.0}%"),
                format!("{:.0}-{:.0}%", 100.0 * lo, 100.0 * hi),
            )
        };
        line.push_str(&format!(
            "{:>7} {:>10} {rate:>6} {interval:>13} {:>9}",
            c.trials, c.successes, c.timeouts
        ));
        for (n, count) in self.contacts.iter().zip(c.contacts.values()) {
            line.push_str(&format!(" {:>w$}", count.trials, w = n.len().max(12)));
        }
        line
    }
}

fn span([from, to]: [f64; 2], u: Unit) -> String {
    format!("{}..{}", u.number(from), u.number(to))
}
