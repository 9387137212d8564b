//! Work off the interpreter's thread: on the library's big-stack thread (deep
//! trees are ticked and analysed recursively, as in the binary), the GIL
//! released so other Python threads run, and Ctrl-C heard.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;

use crate::error::EbtError;

/// How often the waiting interpreter thread looks for a signal (Ctrl-C); the
/// result itself is taken the moment it is sent.
const POLL: Duration = Duration::from_millis(20);

/// A flag the work reads to stop early: set when Python is interrupted.
#[derive(Clone, Default)]
pub(crate) struct StopFlag(Arc<AtomicBool>);

impl StopFlag {
    /// Whether the work should stop now.
    pub(crate) fn is_set(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    fn set(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

/// Runs `work` on its own thread and waits for it with the GIL released. A
/// signal (KeyboardInterrupt) sets the flag `work` was given, waits for it to
/// return (it stops within a tick of the run, or a trial of a sweep) and raises
/// the signal's exception: no thread is left running.
pub(crate) fn on_worker<T: Send + 'static>(
    py: Python<'_>,
    work: impl FnOnce(StopFlag) -> T + Send + 'static,
) -> PyResult<T> {
    let stop = StopFlag::default();
    let flag = stop.clone();
    let (sender, mut receiver) = mpsc::channel();
    let handle = ebt_api::big_stack()
        .spawn(move || {
            // The waiting thread may have gone (a signal): nobody to tell, then.
            let _ = sender.send(work(flag));
        })
        .map_err(|e| EbtError::new_err(format!("cannot start a thread: {e}")))?;
    let mut interrupted = None;
    let value = loop {
        // The receiver goes into the GIL-free closure and back: it is not `Sync`.
        let (got, back) = py.detach(move || (receiver.recv_timeout(POLL), receiver));
        receiver = back;
        match got {
            Ok(value) => break Some(value),
            Err(RecvTimeoutError::Disconnected) => break None,
            Err(RecvTimeoutError::Timeout) => {}
        }
        if interrupted.is_none()
            && let Err(e) = py.check_signals()
        {
            stop.set();
            interrupted = Some(e);
        }
    };
    let joined = py.detach(|| handle.join());
    match (interrupted, value, joined) {
        (Some(e), _, _) => Err(e),
        (None, Some(value), Ok(())) => Ok(value),
        _ => Err(EbtError::new_err(
            "ebt stopped unexpectedly (a defect: please report it)",
        )),
    }
}
