//! A sweep's result as a table for people: a row per bin (per cell of a grid),
//! the success rate with its 95 % Wilson interval, time-outs and contacts.

use ebt_sim::SweepResult;

/// Prints `result` under the line `title`, each key's bins in `units` (mm, deg, N).
pub(crate) fn print(result: &SweepResult, title: &str, units: &[ebt_report::Unit]) {
    let unit = |i: usize| units.get(i).copied().unwrap_or(ebt_report::Unit::PLAIN);
    outln!("{title}");
    let cells = &result.cells;
    let names: Vec<&str> = cells
        .first()
        .map(|c| c.contacts.keys().map(String::as_str).collect())
        .unwrap_or_default();
    let grid = result.keys.len() != 1;
    // One key: `from` and `to` columns as published; a grid: a `from..to` column per key.
    let widths: Vec<usize> = if grid {
        result
            .keys
            .iter()
            .enumerate()
            .map(|(i, k)| {
                cells
                    .iter()
                    .map(|c| span(c.bounds[i], unit(i)).len())
                    .chain([unit(i).label(k).len()])
                    .max()
                    .unwrap_or(0)
            })
            .collect()
    } else {
        vec![12, 12]
    };
    let mut head = String::new();
    if grid {
        for (i, (k, w)) in result.keys.iter().zip(&widths).enumerate() {
            head.push_str(&format!("{:>w$} ", unit(i).label(k)));
        }
    } else {
        head.push_str(&format!(
            "{:>12} {:>12} ",
            unit(0).label("from"),
            unit(0).label("to")
        ));
    }
    head.push_str(&format!(
        "{:>7} {:>10} {:>6} {:>13} {:>9}",
        "trials", "successes", "rate", "95% interval", "timeouts"
    ));
    for n in &names {
        head.push_str(&format!(" {n:>w$}", w = n.len().max(12)));
    }
    outln!("{head}");
    for c in cells {
        let mut line = String::new();
        if grid {
            for (i, (b, w)) in c.bounds.iter().zip(&widths).enumerate() {
                line.push_str(&format!("{:>w$} ", span(*b, unit(i))));
            }
        } else {
            let [from, to] = c.bounds[0];
            line.push_str(&format!(
                "{:>12} {:>12} ",
                unit(0).number(from),
                unit(0).number(to)
            ));
        }
        let (lo, hi) = ebt_report::wilson(c.successes, c.trials);
        let rate = if c.trials == 0 {
            "-".to_string()
        } else {
            format!("{:.0}%", 100.0 * c.successes as f64 / c.trials as f64)
        };
        let interval = if c.trials == 0 {
            "-".to_string()
        } else {
            format!("{:.0}-{:.0}%", 100.0 * lo, 100.0 * hi)
        };
        line.push_str(&format!(
            "{:>7} {:>10} {rate:>6} {interval:>13} {:>9}",
            c.trials, c.successes, c.timeouts
        ));
        for (n, count) in names.iter().zip(c.contacts.values()) {
            line.push_str(&format!(" {:>w$}", count.trials, w = n.len().max(12)));
        }
        outln!("{line}");
    }
    if !names.is_empty() {
        outln!(
            "(contact columns: trials in which the pair touched; `--format json` adds how many of those succeeded)"
        );
    }
}

fn span([from, to]: [f64; 2], u: ebt_report::Unit) -> String {
    format!("{}..{}", u.number(from), u.number(to))
}
