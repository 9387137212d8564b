//! `ebt check` throughput against file size: parse + validate of generated
//! files of 100 kB, 1 MB and 10 MB (figures in docs/performance.md).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

mod generated {
    include!("gen.rs");
}

fn check_sizes(c: &mut Criterion) {
    let mut group = c.benchmark_group("check");
    group.sample_size(10);
    for bytes in [100_000usize, 1_000_000, 10_000_000] {
        let text = generated::generate(bytes);
        group.throughput(Throughput::Bytes(text.len() as u64));
        group.bench_with_input(BenchmarkId::from_parameter(bytes), &text, |b, text| {
            b.iter(|| {
                let checked =
                    ebt_lang::check_bytes("big.skill", text.as_bytes(), &Default::default());
                assert!(checked.is_valid());
                checked.program.skills.len()
            });
        });
    }
    group.finish();
}

criterion_group!(benches, check_sizes);
criterion_main!(benches);
