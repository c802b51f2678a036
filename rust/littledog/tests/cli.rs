//! The `littledog` CLI's bench runs end to end with tiny budgets and prints what
//! docs/PERFORMANCE.md quotes from it (the figures themselves come from the full runs).

use std::process::Command;

fn littledog(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_littledog"))
        .args(args)
        .output()
        .expect("the littledog binary runs")
}

#[test]
fn bench_prints_the_step_table_and_the_batch_beside_its_ceiling() {
    let out = littledog(&[
        "bench",
        "--steps",
        "20",
        "--dt",
        "0.001,0.002",
        "--num-envs",
        "2",
        "--threads",
        "2",
        "--rounds",
        "1",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    // One row per physics time step (dt, iterations, PGS sweeps, steps/s, simulated s/s, and
    // with the `profile` feature three shares), then the three batch rows.
    let figures = if cfg!(feature = "profile") { 8 } else { 5 };
    let rows = text
        .lines()
        .filter(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            f.len() == figures && f[..5].iter().all(|x| x.parse::<f64>().is_ok())
        })
        .count();
    assert_eq!(rows, 2, "{text}");
    assert!(text.contains("batch of 2"), "{text}");
    assert!(text.contains("1 thread "), "{text}");
    assert!(text.contains("no per-step wait"), "{text}");
}

#[test]
fn bench_rejects_bad_settings_with_an_error() {
    for args in [
        &["bench", "--steps", "5", "--num-envs", "2", "--threads", "0"][..],
        &["bench", "--steps", "5", "--dt", "-0.001", "--num-envs", "0"][..],
        &[
            "bench",
            "--steps",
            "5",
            "--joints",
            "rubber",
            "--num-envs",
            "0",
        ][..],
        &[
            "bench",
            "--steps",
            "5",
            "--pgs-iterations",
            "0",
            "--num-envs",
            "0",
        ][..],
        &["cases", "--out", "/nonexistent/x", "--sweep", "0.001:x"][..],
        &["cases", "--out", "/nonexistent/x", "--sweep", "0.001:1:4:2"][..],
        &["cases", "--out", "/nonexistent/x", "--pgs-iterations", "65"][..],
    ] {
        let out = littledog(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("error"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn cases_refuse_bad_options_before_running_or_writing_anything() {
    let dir = std::env::temp_dir().join(format!("littledog-cli-{}", std::process::id()));
    let out_dir = dir.to_str().unwrap();
    for args in [
        &["cases", "--conditions", "ideal", "--out", out_dir][..],
        &[
            "cases",
            "--conditions",
            "paper",
            "--replay",
            "--replay-friction=-1",
            "--out",
            out_dir,
        ][..],
        &["cases", "--mass-matrix", "sometimes", "--out", out_dir][..],
        &["cases", "--sweep", "0.005:5:4:never", "--out", out_dir][..],
    ] {
        let out = littledog(args);
        assert!(!out.status.success(), "{args:?} should fail");
        assert!(
            !String::from_utf8_lossy(&out.stderr).is_empty(),
            "{args:?}: an error message"
        );
        assert!(!dir.exists(), "{args:?} wrote {out_dir}");
    }
}
