//! The fuzzer's bounded run (src/tools/fuzz.rs): every input of c_tests/fuzz_corpus
//! (reproducers of fixed findings among them) replayed, then a fixed-seed mutation run
//! of `SOFTGL_FUZZ_SECONDS` (default 20) seconds. Any panic in softgl fails the test;
//! a crash or hang fails it by ending the process (the input is in
//! target/fuzz_out/current).

use std::path::PathBuf;

use softgl::tools::fuzz;

#[test]
fn fuzz_corpus_and_bounded_run() {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let seconds = std::env::var("SOFTGL_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0);
    let opt = fuzz::Options {
        seconds,
        seed: 0x5eed,
        corpus: repo.join("c_tests/fuzz_corpus"),
        save: false,
        out: repo.join("target/fuzz_out"),
    };
    // The fuzzer's panic hook records panics instead of printing them, so a failure is
    // reported with eprintln before the test fails.
    let r = match fuzz::fuzz(&opt) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("the fuzz run could not start: {e}");
            panic!("fuzz run: {e}");
        }
    };
    for (input, msg) in &r.findings {
        eprintln!("softgl panicked on {}: {msg}", input.display());
    }
    println!(
        "{} executions in {:.1} s, {} replayed, corpus {}, {} features",
        r.executions, r.seconds, r.replayed, r.corpus, r.features
    );
    assert!(r.replayed > 0, "the corpus c_tests/fuzz_corpus is empty");
    assert!(r.executions > r.replayed as u64, "no mutated input ran");
    assert!(
        r.findings.is_empty(),
        "softgl panicked on: {:?}",
        r.findings
    );
}
