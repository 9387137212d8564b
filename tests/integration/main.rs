//! Integration tests: the real `ebt` binary through its command line, the
//! diagnostic corpus, the grammar, and hostile input.

mod bad_input;
mod binary;
mod btcpp;
mod cli;
mod corpus;
mod diagnostics;
mod docs;
mod drawings;
mod enumerate;
mod explain;
mod fig6;
mod files_and_pipes;
mod fmt;
mod fmt_property;
mod grammar;
mod grid;
mod layering;
mod lsp;
mod merge_checks;
mod modules;
mod one_model;
mod physics;
mod piston;
mod properties;
mod published;
mod rough_edges;
mod seeds;
mod semantics;
mod shards;
mod skill_gen;
mod skill_setting;
mod sweep;
mod units;
mod world;
mod world_refusals;
