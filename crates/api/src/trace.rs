//! A run's outputs beside its report: the trace file and the plot's recording.

use std::path::Path;

use crate::error::Error;

/// A trace being written: text rows, or an MCAP file.
enum TraceOut {
    Text(ebt_report::Trace<std::io::BufWriter<std::fs::File>>),
    Mcap(ebt_report::McapTrace),
}

impl TraceOut {
    /// Opens the trace file in the format its extension names; text writes its
    /// numbers with `decimals` decimals (`None`: every bit).
    fn open(path: &Path, decimals: Option<u8>) -> Result<TraceOut, Error> {
        let cannot = |e: &dyn std::fmt::Display| {
            Error::refused(format!("cannot write the trace `{}`: {e}", path.display()))
        };
        let mcap = path.extension().and_then(|e| e.to_str()) == Some("mcap");
        let format = ebt_report::TraceFormat::from_path(path);
        if format.is_none() && !mcap {
            return Err(Error::refused(format!(
                "--trace {}: a trace is written as `.csv`, `.jsonl` or `.mcap`",
                path.display()
            )));
        }
        let file = std::fs::File::create(path).map_err(|e| cannot(&e))?;
        match format {
            Some(format) => ebt_report::Trace::new(std::io::BufWriter::new(file), format)
                .map(|t| TraceOut::Text(t.with_decimals(decimals)))
                .map_err(|e| cannot(&e)),
            None => ebt_report::McapTrace::new(file)
                .map(TraceOut::Mcap)
                .map_err(|e| cannot(&e)),
        }
    }

    fn row(&mut self, row: &ebt_sim::Row) -> std::io::Result<()> {
        match self {
            TraceOut::Text(t) => t.row(row),
            TraceOut::Mcap(m) => {
                m.row(row);
                Ok(())
            }
        }
    }

    fn finish(self) -> Result<(), TraceError> {
        match self {
            TraceOut::Text(t) => t.finish().map_err(TraceError::Io),
            TraceOut::Mcap(m) => m.finish().map_err(TraceError::Mcap),
        }
    }
}

/// Why writing a trace failed.
#[derive(Debug)]
enum TraceError {
    Io(std::io::Error),
    Mcap(ebt_report::McapError),
}

impl std::fmt::Display for TraceError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            TraceError::Io(e) => e.fmt(f),
            TraceError::Mcap(e) => e.fmt(f),
        }
    }
}

/// What a run writes as it goes: its trace rows and the recording of its plot.
pub(crate) struct Outputs {
    trace: Option<TraceOut>,
    /// The first failed write of a row (the run goes on; the failure is reported after).
    write_error: Option<std::io::Error>,
    recording: Option<ebt_report::Recording>,
    /// The plot measures the error from this point (the goal's target as the robot believes it).
    reference: nalgebra::Vector3<f64>,
}

impl Outputs {
    /// Opens the trace (if asked for, its text numbers with `decimals` decimals)
    /// and starts the plot's recording (if asked for).
    pub(crate) fn open(
        trace: Option<&Path>,
        decimals: Option<u8>,
        plot: bool,
        world: &ebt_world::World,
    ) -> Result<Outputs, Error> {
        let trace = trace.map(|p| TraceOut::open(p, decimals)).transpose()?;
        let reference = world.goal.as_ref().map_or(nalgebra::Vector3::zeros(), |g| {
            let mut poses = Vec::new();
            world.poses(None, &mut poses);
            poses[g.target].translation.vector
        });
        Ok(Outputs {
            trace,
            write_error: None,
            recording: plot.then(ebt_report::Recording::default),
            reference,
        })
    }

    /// Takes one tick's row.
    pub(crate) fn row(&mut self, row: &ebt_sim::Row) {
        if let Some(t) = &mut self.trace
            && let Err(e) = t.row(row)
        {
            self.write_error.get_or_insert(e);
        }
        if let Some(r) = &mut self.recording {
            r.push(row, &self.reference);
        }
    }

    /// Draws the plot to `plot` under `title` (if recording), then finishes the trace.
    pub(crate) fn finish(self, plot: Option<&Path>, title: &str, goal: bool) -> Result<(), Error> {
        if let (Some(path), Some(r)) = (plot, &self.recording) {
            let of = if goal { "target" } else { "origin" };
            r.svg(path, title, of).map_err(|e| {
                Error::refused(format!("cannot write the plot `{}`: {e}", path.display()))
            })?;
        }
        let mut write_error = self.write_error.map(TraceError::Io);
        if let Some(t) = self.trace
            && let Err(e) = t.finish()
        {
            write_error.get_or_insert(e);
        }
        match write_error {
            Some(e) => Err(Error::refused(format!("writing the trace failed: {e}"))),
            None => Ok(()),
        }
    }
}
