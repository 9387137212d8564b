//! `ebt`: the command line over the layer crates (`docs/architecture.md`).

mod cli;

fn main() {
    std::process::exit(cli::main(std::env::args_os()));
}
