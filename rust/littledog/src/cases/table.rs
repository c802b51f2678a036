//! All four cases × the three controllers: the table (printed and as `cases.csv`) and each
//! run's time series (`series/case{N}_{controller}.csv`).

use std::path::Path;

use super::plan::Case;
use super::run::{replay_case, run_case, RunOptions, RunResult};
use crate::controller::ControllerKind;
use crate::error::Error;
use crate::model::{Leg, Model};

/// The columns of `cases.csv`, in order.
pub const TABLE_COLUMNS: [&str; 13] = [
    "case",
    "controller",
    "rms_error_m",
    "com_rms_error_m",
    "fell",
    "fall_time_s",
    "max_zmp_com_m",
    "min_stability_margin_m",
    "max_slip_m",
    "body_rotation_rms_rad",
    "limit_activations",
    "speed_limited_steps",
    "measured_s",
];

/// `f` of every item, on up to `threads` threads (item i on thread i mod threads), in order.
fn map_on_threads<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let threads = threads.clamp(1, items.len().max(1));
    let mut out: Vec<Option<R>> = (0..items.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let f = &f;
                scope.spawn(move || {
                    (t..items.len())
                        .step_by(threads)
                        .map(|i| (i, f(&items[i])))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (i, r) in h.join().expect("case worker panicked") {
                out[i] = Some(r);
            }
        }
    });
    out.into_iter()
        .map(|r| r.expect("every item ran"))
        .collect()
}

/// Runs every case with every controller, on up to `threads` threads (results do not depend
/// on the thread count: each run is independent and deterministic).
pub fn run_all(model: &Model, opts: &RunOptions, threads: usize) -> Result<Vec<RunResult>, Error> {
    let jobs: Vec<(Case, ControllerKind)> = Case::ALL
        .into_iter()
        .flat_map(|c| ControllerKind::ALL.into_iter().map(move |k| (c, k)))
        .collect();
    map_on_threads(&jobs, threads, |&(case, kind)| {
        run_case(model, case, kind, opts)
    })
    .into_iter()
    .collect()
}

/// Plays each of `recorded`'s runs of `controller` back feed-forward in `model` and `opts`
/// ([`replay_case`]), on up to `threads` threads, in `recorded`'s order.
pub fn replay_all(
    model: &Model,
    opts: &RunOptions,
    recorded: &[RunResult],
    controller: ControllerKind,
    threads: usize,
) -> Result<Vec<RunResult>, Error> {
    let runs: Vec<&RunResult> = recorded
        .iter()
        .filter(|r| r.controller == controller && !r.replayed)
        .collect();
    map_on_threads(&runs, threads, |r| replay_case(model, r, opts))
        .into_iter()
        .collect()
}

fn fmt(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else {
        format!("{x:.6}")
    }
}

/// One table row as strings, in [`TABLE_COLUMNS`] order.
pub fn row(r: &RunResult) -> Vec<String> {
    let m = &r.metrics;
    vec![
        r.case.number().to_string(),
        r.label(),
        fmt(m.rms_error),
        fmt(m.com_rms_error),
        m.fell.to_string(),
        fmt(m.fall_time),
        fmt(m.max_zmp_com_distance),
        fmt(m.min_stability_margin),
        fmt(m.max_slip),
        fmt(m.body_rotation_rms),
        m.limit_activations.to_string(),
        m.speed_limited_steps.to_string(),
        fmt(m.measured_s),
    ]
}

fn csv_error(e: impl std::fmt::Display) -> Error {
    Error::invalid("output", e.to_string())
}

/// Writes `cases.csv` and `series/*.csv` under `dir`.
pub fn write(dir: &Path, results: &[RunResult]) -> Result<(), Error> {
    std::fs::create_dir_all(dir.join("series")).map_err(csv_error)?;
    let mut w = csv::Writer::from_path(dir.join("cases.csv")).map_err(csv_error)?;
    w.write_record(TABLE_COLUMNS).map_err(csv_error)?;
    for r in results {
        w.write_record(row(r)).map_err(csv_error)?;
    }
    w.flush().map_err(csv_error)?;
    for r in results {
        let path = dir
            .join("series")
            .join(format!("case{}_{}.csv", r.case.number(), r.label()));
        let mut w = csv::Writer::from_path(path).map_err(csv_error)?;
        let mut header: Vec<String> = [
            "t",
            "measuring",
            "com_des_x",
            "com_des_y",
            "com_des_z",
            "com_x",
            "com_y",
            "com_z",
            "swing_des_x",
            "swing_des_y",
            "swing_des_z",
            "swing_x",
            "swing_y",
            "swing_z",
            "zmp_x",
            "zmp_y",
            "margin",
            "roll",
            "pitch",
            "yaw",
            "limited",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for leg in Leg::ALL {
            let n = leg.name();
            header.extend([format!("{n}_x"), format!("{n}_y"), format!("{n}_contact")]);
        }
        w.write_record(&header).map_err(csv_error)?;
        for rec in &r.series {
            let mut row = vec![fmt(rec.t), (rec.measuring as u8).to_string()];
            for v in [&rec.com_desired, &rec.com, &rec.swing_desired, &rec.swing] {
                row.extend(v.iter().map(|x| fmt(*x)));
            }
            row.extend([fmt(rec.zmp.x), fmt(rec.zmp.y), fmt(rec.margin)]);
            row.extend(rec.rpy.iter().map(|x| fmt(*x)));
            row.push(rec.limited.to_string());
            for i in 0..4 {
                row.extend([
                    fmt(rec.feet[i].x),
                    fmt(rec.feet[i].y),
                    (rec.contacts[i] as u8).to_string(),
                ]);
            }
            w.write_record(&row).map_err(csv_error)?;
        }
        w.flush().map_err(csv_error)?;
    }
    Ok(())
}

/// The table as aligned text.
pub fn format_table(results: &[RunResult]) -> String {
    let mut out = format!(
        "{:<4} {:<20} {:>9} {:>9} {:>6} {:>9} {:>9} {:>8} {:>8} {:>7}\n",
        "case",
        "controller",
        "rms_mm",
        "com_mm",
        "fell",
        "zmp_mm",
        "margin_mm",
        "slip_mm",
        "rot_deg",
        "limits"
    );
    for r in results {
        let m = &r.metrics;
        let fell = if m.fell {
            format!("{:.1}s", m.fall_time)
        } else {
            "no".into()
        };
        out.push_str(&format!(
            "{:<4} {:<20} {:>9.2} {:>9.2} {:>6} {:>9.2} {:>9.2} {:>8.2} {:>8.2} {:>7}\n",
            r.case.number(),
            r.label(),
            m.rms_error * 1e3,
            m.com_rms_error * 1e3,
            fell,
            m.max_zmp_com_distance * 1e3,
            m.min_stability_margin * 1e3,
            m.max_slip * 1e3,
            m.body_rotation_rms.to_degrees(),
            m.limit_activations
        ));
    }
    out
}
