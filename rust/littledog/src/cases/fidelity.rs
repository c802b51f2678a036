//! Whether a cheaper simulation setting keeps the case table: a table compared with a
//! reference table (the finest setting), run by run.
//!
//! The criterion (docs/PERFORMANCE.md, "2. The solver"): the same runs fall, at the same time
//! within [`FALL_TIME_TOLERANCE_S`], and the RMS errors of the runs that stand are within
//! [`RMS_TOLERANCE_M`] of the reference. One run is exempt from the fall time:
//! [`CHAOTIC_RUN`], the hybrid in case 4, which rocks about a diagonal of its support triangle
//! for many seconds before it tips, and whose fall time moves between 17.0 and 19.0 s across the
//! settings of `docs/cases/sweep.csv` that keep the rest of the table (13.9 to 19.0 s across
//! all its 1–2 ms settings; 17.1 s at the finest); that it falls is still compared.

use super::plan::Case;
use super::run::RunResult;
use crate::controller::ControllerKind;

/// Largest difference of an RMS error from the reference's, m. Project choice: 0.3 mm, about
/// a thirtieth of the smallest three-foot error (case 2's, 9.7 mm) and twice the largest
/// difference between the two finest settings (0.15 mm, `docs/cases/sweep.csv`).
pub const RMS_TOLERANCE_M: f64 = 3e-4;
/// Largest difference of a fall time from the reference's, s (ten control steps).
pub const FALL_TIME_TOLERANCE_S: f64 = 0.1;
/// The run whose fall time is not compared (see the module doc).
pub const CHAOTIC_RUN: (Case, ControllerKind) = (Case::Four, ControllerKind::Hybrid);

/// How a table compares with the reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Fidelity {
    /// Largest |RMS − reference RMS| over the runs that stand in both, m.
    pub max_rms_difference: f64,
    /// Runs that fall in one table and not the other, or whose fall times differ by more
    /// than the tolerance ("case N controller: ..." lines).
    pub fall_mismatches: Vec<String>,
}

impl Fidelity {
    /// Whether the table is the reference's, by the criterion of the module doc.
    pub fn same(&self) -> bool {
        self.fall_mismatches.is_empty() && self.max_rms_difference <= RMS_TOLERANCE_M
    }
}

/// Compares `table` with `reference`, run by run (both from [`super::table::run_all`]).
pub fn compare(reference: &[RunResult], table: &[RunResult]) -> Fidelity {
    let mut max_rms_difference = 0.0f64;
    let mut fall_mismatches = Vec::new();
    for r in reference {
        let Some(t) = table
            .iter()
            .find(|t| t.case == r.case && t.controller == r.controller && t.replayed == r.replayed)
        else {
            fall_mismatches.push(format!("case {} {}: missing", r.case.number(), r.label()));
            continue;
        };
        let name = format!("case {} {}", r.case.number(), r.label());
        let (a, b) = (&r.metrics, &t.metrics);
        match (a.fell, b.fell) {
            (false, false) => {
                max_rms_difference = max_rms_difference.max((a.rms_error - b.rms_error).abs());
            }
            (true, true) => {
                let dt = (a.fall_time - b.fall_time).abs();
                if (r.case, r.controller) != CHAOTIC_RUN && dt > FALL_TIME_TOLERANCE_S {
                    fall_mismatches.push(format!(
                        "{name}: falls at {:.2} s, the reference at {:.2} s",
                        b.fall_time, a.fall_time
                    ));
                }
            }
            (true, false) => fall_mismatches.push(format!(
                "{name}: stands, the reference falls at {:.2} s",
                a.fall_time
            )),
            (false, true) => fall_mismatches.push(format!(
                "{name}: falls at {:.2} s, the reference stands",
                b.fall_time
            )),
        }
    }
    Fidelity {
        max_rms_difference,
        fall_mismatches,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases::run::Metrics;

    fn result(case: Case, controller: ControllerKind, rms: f64, fall: Option<f64>) -> RunResult {
        RunResult {
            case,
            controller,
            replayed: false,
            metrics: Metrics {
                rms_error: if fall.is_some() { f64::NAN } else { rms },
                com_rms_error: rms,
                fell: fall.is_some(),
                fall_time: fall.unwrap_or(f64::NAN),
                max_zmp_com_distance: 0.0,
                min_stability_margin: 0.0,
                max_slip: 0.0,
                body_rotation_rms: 0.0,
                limit_activations: 0,
                speed_limited_steps: 0,
                measured_s: 1.0,
            },
            series: Vec::new(),
        }
    }

    fn table(rms: f64, wc_fall: f64, hybrid4_fall: Option<f64>) -> Vec<RunResult> {
        vec![
            result(Case::One, ControllerKind::SingleLeg, rms, None),
            result(
                Case::One,
                ControllerKind::WorkspaceCentering,
                0.0,
                Some(wc_fall),
            ),
            result(Case::Four, ControllerKind::Hybrid, 0.0, hybrid4_fall),
        ]
    }

    #[test]
    fn the_same_table_within_the_tolerances() {
        let f = compare(
            &table(7.69e-3, 4.4, Some(17.0)),
            &table(7.9e-3, 4.45, Some(15.9)),
        );
        assert!((f.max_rms_difference - 0.21e-3).abs() < 1e-9);
        assert!(f.same(), "{f:?}");
    }

    #[test]
    fn an_rms_error_too_far_or_a_different_fall_is_another_table() {
        let reference = table(7.69e-3, 4.4, Some(17.0));
        assert!(!compare(&reference, &table(8.0e-3, 4.4, Some(17.0))).same());
        let late = compare(&reference, &table(7.69e-3, 4.6, Some(17.0)));
        assert_eq!(late.fall_mismatches.len(), 1, "{late:?}");
        // The chaotic run must still fall.
        let stands = compare(&reference, &table(7.69e-3, 4.4, None));
        assert!(!stands.same());
        assert!(stands.fall_mismatches[0].contains("stands"));
    }
}
