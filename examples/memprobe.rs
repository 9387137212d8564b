fn rss() -> String {
    std::fs::read_to_string("/proc/self/status")
        .unwrap()
        .lines()
        .filter(|l| l.starts_with("VmRSS") || l.starts_with("VmHWM"))
        .collect::<Vec<_>>()
        .join(" ")
}
fn main() {
    sizes();
    let p = std::path::PathBuf::from(std::env::args().nth(1).unwrap());
    let t = std::time::Instant::now();
    let loaded = ebt::syntax::load(&p);
    eprintln!("load {:?} {}", t.elapsed(), rss());
    let t = std::time::Instant::now();
    let c = ebt::check::check(loaded, &Default::default());
    let (prog, d) = (c.program, c.diags);
    eprintln!(
        "check {:?} {} {} {}",
        t.elapsed(),
        rss(),
        prog.skills.len(),
        d.len()
    );
}
#[allow(dead_code)]
fn sizes() {
    use ebt::syntax::ast::*;
    eprintln!(
        "Decl {} Ident {} Param {} Condition {} CondArg {} Call {} Arg {} Value {} Quantity {}",
        std::mem::size_of::<Decl>(),
        std::mem::size_of::<Ident>(),
        std::mem::size_of::<Param>(),
        std::mem::size_of::<Condition>(),
        std::mem::size_of::<CondArg>(),
        std::mem::size_of::<Call>(),
        std::mem::size_of::<Arg>(),
        std::mem::size_of::<Value>(),
        std::mem::size_of::<Quantity>()
    );
}
