fn main() {
    std::process::exit(ebt::cli::main(std::env::args_os()));
}
