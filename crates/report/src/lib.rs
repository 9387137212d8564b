//! What a person sees of a tree and of a run: tree drawings, trace files and
//! SVG plots. Nothing here runs anything: it draws what the other layers return.
//!
//! | what | items |
//! |---|---|
//! | a checked tree | [`tree_text`], [`tree_dot`] (Graphviz), [`tree_btcpp`] (BehaviorTree.CPP v4 XML); [`MAX_DEPTH_LIMIT`] |
//! | a run's ticks | [`Trace`] in a [`TraceFormat`] (CSV or JSON lines, [`COLUMNS`]); [`McapTrace`] for Foxglove and Rerun |
//! | a run as a figure | [`Recording`] of the rows, drawn as the paper's Fig. 8 |
//! | sweeps as curves | [`curves`] of [`Curve`]s and their [`CurveBin`]s, with [`wilson`] intervals; [`PlotError`] |
//! | rates compared | [`wilson`] intervals; [`Paired`] outcomes of the same trials: Newcombe's interval of the difference, McNemar's and Fisher's exact tests |
//! | units for people | [`Unit`]: mm, deg, N in plots and tables; files stay SI |
//! | what explains an outcome | [`first_order`] Sobol indices ([`FirstOrder`]) from one joint sample, with bootstrap intervals ([`SobolSettings`]); [`index_bars`] draws studies' [`Indices`] side by side |
//! | a grid over two keys | [`heat_map`] of a [`Map`]'s [`MapCell`]s: the success rate per cell, as colour and text |

mod btcpp;
mod curve;
mod indices;
mod map;
mod mcap;
mod plot;
mod sobol;
mod stats;
mod trace;
mod tree;
mod unit;

pub use btcpp::btcpp as tree_btcpp;
pub use curve::{Curve, CurveBin, curves};
pub use indices::{Indices, Study, index_bars};
pub use map::{Map, MapCell, heat_map};
pub use mcap::{McapError, McapTrace};
pub use plot::{PlotError, Recording};
pub use sobol::{FirstOrder, SobolSettings, first_order};
pub use stats::{Paired, fisher_p, wilson};
pub use trace::{COLUMNS, Trace, TraceFormat};
pub use tree::{MAX_DEPTH_LIMIT, ascii as tree_text, dot as tree_dot};
pub use unit::Unit;
