//! The rows of the convergence and comparison tables as they are written out, defined
//! once: the CLI's JSON and CSV, the browser probe's JSON and the estimator race's CSV
//! export all serialise these structs, with [`to_json`] (serde_json) and [`to_csv`] (the
//! `csv` crate). Both print every f64 as the shortest decimal that reads back to the same
//! bits (ryu), so a JSON parser recovers the exact doubles and the browser's numbers can
//! be compared with the CLI's bit for bit. Field names are the file formats' contract.

use super::runs::{CompareRow, Row};
use super::study::{ComparisonRow, Convergence};
use crate::error::{Error, Result};
use serde::Serialize;

/// One row of a convergence study as written out (`steradian converge`'s `rows[]` and CSV
/// lines): N, mean, standard error, RMSE and relative RMSE (W m⁻² except the last),
/// non-finite sample count, and the row's compute time in seconds. `seconds` is left out
/// of the output when `None` (the browser probe, whose timing is not comparable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConvergeRecord {
    /// N, samples per run (quadrature: nodes).
    pub samples: u64,
    /// Mean of the runs' estimates (W m⁻²).
    pub mean: f64,
    /// Root mean square of the runs' standard errors (W m⁻²).
    pub std_error: f64,
    /// RMSE against the reference (W m⁻²).
    pub rmse: f64,
    /// RMSE / |reference|.
    pub rel_rmse: f64,
    /// Non-finite samples over all runs.
    pub nonfinite: u64,
    /// Compute time of the row (s); not written when `None`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

impl ConvergeRecord {
    /// The record of `row`, with `seconds` as given (the row's own time, 0 for
    /// byte-comparable output, or `None` to leave the column out).
    #[must_use]
    pub fn new(row: &Row, seconds: Option<f64>) -> Self {
        Self {
            samples: row.samples,
            mean: row.mean,
            std_error: row.std_error,
            rmse: row.rmse,
            rel_rmse: row.rel_rmse,
            nonfinite: row.nonfinite,
            seconds,
        }
    }
}

/// A whole convergence study as written out (`steradian converge --json`, the browser
/// probe): the analytic reference E (W m⁻²), the estimator and point set names, the rule
/// of the levels N (`doubling`, `powers of 2`, `powers of 4`), the fitted log-log slope
/// of RMSE against N (`null` when it cannot be fitted) and the rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConvergeReport<'a> {
    /// The analytic reference E (W m⁻²).
    pub reference: f64,
    /// The estimator's name.
    pub estimator: &'a str,
    /// The point set's name (`grid` for quadrature).
    pub points: &'a str,
    /// The rule the levels N follow ([`super::study::level_rule`]).
    pub levels: &'a str,
    /// The fitted slope of log RMSE against log N.
    pub slope: Option<f64>,
    /// One record per N.
    pub rows: Vec<ConvergeRecord>,
}

impl<'a> ConvergeReport<'a> {
    /// The report of study `c`; `seconds(row seconds)` gives each record's `seconds`.
    #[must_use]
    pub fn new(c: &'a Convergence, seconds: impl Fn(f64) -> Option<f64>) -> Self {
        Self {
            reference: c.reference,
            estimator: c.estimator,
            points: c.points,
            levels: &c.levels,
            slope: c.slope,
            rows: c
                .rows
                .iter()
                .map(|r| ConvergeRecord::new(r, seconds(r.seconds)))
                .collect(),
        }
    }
}

/// One row of the speed-vs-accuracy table as written out (`steradian compare`'s `rows[]`
/// and CSV lines): see [`CompareRow`] for the formulas. `efficiency` is `None` (JSON
/// `null`, an empty CSV field) when the variance was not measured: a variance per sample
/// of 0 (one sample per run, every sample missed the emitters, or a rule that is exact)
/// or a time per sample of 0, where 1/(s² t) has no finite value. `ms_to_rel_1e-3` is
/// `None` when the estimator cannot reach a relative error of 1e-3 ([`CompareRow`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CompareRecord<'a> {
    /// The estimator's name.
    pub estimator: &'a str,
    /// The point set's name (`grid` for quadrature).
    pub points: &'a str,
    /// Mean of the runs' estimates (W m⁻²).
    pub mean: f64,
    /// RMSE against the reference (W m⁻²).
    pub rmse: f64,
    /// Variance of one sample's contribution ((W m⁻²)²).
    pub variance_per_sample: f64,
    /// Compute time per sample (ns).
    pub ns_per_sample: f64,
    /// 1 / (variance per sample × seconds per sample), `None` when not measured.
    pub efficiency: Option<f64>,
    /// Milliseconds to a relative error of 1e-3, `None` when it is not reached.
    #[serde(rename = "ms_to_rel_1e-3")]
    pub ms_to_rel_1e3: Option<f64>,
    /// How the variance and the time to 1e-3 were measured ([`ErrorBasis::name`](super::figures::ErrorBasis::name)):
    /// `iid`, `RMSE over runs`, `rule` or `exact`.
    pub error_basis: &'static str,
}

impl<'a> CompareRecord<'a> {
    /// The record of `row`; `time` maps each timing figure (ns per sample, efficiency,
    /// ms to 1e-3), e.g. to 0 for byte-comparable output.
    #[must_use]
    pub fn new(row: &'a ComparisonRow, time: impl Fn(f64) -> f64) -> Self {
        let f = &row.figures;
        Self {
            estimator: row.estimator,
            points: row.points,
            mean: f.mean,
            rmse: f.rmse,
            variance_per_sample: f.variance_per_sample,
            ns_per_sample: time(f.ns_per_sample),
            efficiency: measured_efficiency(f).map(&time),
            ms_to_rel_1e3: f.ms_to_rel_1e3.map(time),
            error_basis: row.basis.name(),
        }
    }
}

/// The efficiency of `f` when its variance and time per sample were measured (both > 0,
/// so 1/(s² t) is finite), else `None`; [`CompareRow::efficiency`] holds `f64::MAX` there.
#[must_use]
pub fn measured_efficiency(f: &CompareRow) -> Option<f64> {
    let measured = f.variance_per_sample > 0.0
        && f.ns_per_sample > 0.0
        && f.efficiency.is_finite()
        && f.efficiency < f64::MAX;
    measured.then_some(f.efficiency)
}

/// The speed-vs-accuracy table as written out (`steradian compare --json`): the analytic
/// reference E (W m⁻²) and the rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareReport<'a> {
    /// The analytic reference E (W m⁻²).
    pub reference: f64,
    /// One record per (estimator, point set).
    pub rows: Vec<CompareRecord<'a>>,
}

/// A study's figures at its last row, as the estimator race exports them: name, point
/// set, N, mean, standard error, RMSE, variance per sample, ns per sample, efficiency
/// (`None` when not measured) and ms to 1e-3 ([`CompareRecord`]'s rules).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FiguresRecord<'a> {
    /// The estimator's name.
    pub estimator: &'a str,
    /// The point set's name.
    pub points: &'a str,
    /// N of the last row.
    pub samples: u64,
    /// Mean of the runs' estimates (W m⁻²).
    pub mean: f64,
    /// Standard error of the last row (W m⁻²).
    pub std_error: f64,
    /// RMSE against the reference (W m⁻²).
    pub rmse: f64,
    /// Variance of one sample's contribution ((W m⁻²)²).
    pub variance_per_sample: f64,
    /// Compute time per sample (ns).
    pub ns_per_sample: f64,
    /// 1 / (variance per sample × seconds per sample), `None` when not measured.
    pub efficiency: Option<f64>,
    /// Milliseconds to a relative error of 1e-3, `None` when it is not reached.
    #[serde(rename = "ms_to_rel_1e-3")]
    pub ms_to_rel_1e3: Option<f64>,
    /// How the figures were measured ([`ErrorBasis::name`](super::figures::ErrorBasis::name)).
    pub error_basis: &'static str,
}

impl<'a> FiguresRecord<'a> {
    /// The record of figures `f` of study (`estimator`, `points`) whose last row is `last`,
    /// measured as `basis` says.
    #[must_use]
    pub fn new(
        estimator: &'a str,
        points: &'a str,
        last: &Row,
        (f, basis): (&CompareRow, super::figures::ErrorBasis),
    ) -> Self {
        Self {
            estimator,
            points,
            samples: last.samples,
            mean: f.mean,
            std_error: last.std_error,
            rmse: f.rmse,
            variance_per_sample: f.variance_per_sample,
            ns_per_sample: f.ns_per_sample,
            efficiency: measured_efficiency(f),
            ms_to_rel_1e3: f.ms_to_rel_1e3,
            error_basis: basis.name(),
        }
    }
}

/// One row of a named study with its running time, as the estimator race exports them:
/// [`Row`]'s fields and the cumulative seconds of the study up to this row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudyRowRecord<'a> {
    /// The estimator's name.
    pub estimator: &'a str,
    /// The point set's name.
    pub points: &'a str,
    /// N, samples per run.
    pub samples: u64,
    /// Mean of the runs' estimates (W m⁻²).
    pub mean: f64,
    /// Root mean square of the runs' standard errors (W m⁻²).
    pub std_error: f64,
    /// RMSE against the reference (W m⁻²).
    pub rmse: f64,
    /// RMSE / |reference|.
    pub rel_rmse: f64,
    /// Non-finite samples over all runs.
    pub nonfinite: u64,
    /// Zero-pdf samples over all runs.
    pub zero_pdf: u64,
    /// Compute time of the row (s).
    pub seconds: f64,
    /// Compute time of the study up to and including this row (s).
    pub cumulative_seconds: f64,
}

impl<'a> StudyRowRecord<'a> {
    /// The record of `row` of study (`estimator`, `points`), `cumulative_seconds` in.
    #[must_use]
    pub fn new(estimator: &'a str, points: &'a str, row: &Row, cumulative_seconds: f64) -> Self {
        Self {
            estimator,
            points,
            samples: row.samples,
            mean: row.mean,
            std_error: row.std_error,
            rmse: row.rmse,
            rel_rmse: row.rel_rmse,
            nonfinite: row.nonfinite,
            zero_pdf: row.zero_pdf,
            seconds: row.seconds,
            cumulative_seconds,
        }
    }
}

/// `value` as one line of JSON (no newline), floats in their shortest round-trip form,
/// non-finite floats as `null`.
///
/// # Errors
/// `json: …` if serialisation fails (it does not for these records).
pub fn to_json<T: Serialize + ?Sized>(value: &T) -> Result<String> {
    serde_json::to_string(value).map_err(|e| Error::invalid("json", e))
}

/// `records` as CSV: a header line of the field names, then one line per record, floats
/// in their shortest round-trip form, `None` as an empty field. With no records the
/// output is `header` alone (the field names cannot be taken from a record).
///
/// # Errors
/// `csv: …` if serialisation fails (it does not for these records).
pub fn to_csv<T: Serialize>(records: &[T], header: &str) -> Result<String> {
    if records.is_empty() {
        return Ok(format!("{header}\n"));
    }
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    for r in records {
        w.serialize(r).map_err(|e| Error::invalid("csv", e))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| Error::invalid("csv", e.error()))?;
    String::from_utf8(bytes).map_err(|e| Error::invalid("csv", e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row() -> Row {
        Row {
            samples: 64,
            mean: 0.1,
            std_error: 1e-300,
            rmse: 2.5e-7,
            rel_rmse: 1.0 / 3.0,
            nonfinite: 0,
            zero_pdf: 3,
            seconds: 0.5,
        }
    }

    #[test]
    fn json_and_csv_print_the_shortest_decimal_that_reads_back() {
        let r = ConvergeRecord::new(&row(), Some(0.5));
        let json = to_json(&r).expect("json");
        assert_eq!(
            json,
            "{\"samples\":64,\"mean\":0.1,\"std_error\":1e-300,\"rmse\":2.5e-7,\
             \"rel_rmse\":0.3333333333333333,\"nonfinite\":0,\"seconds\":0.5}",
            "field names and shortest forms"
        );
        let csv = to_csv(&[r], "unused").expect("csv");
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some("samples,mean,std_error,rmse,rel_rmse,nonfinite,seconds"),
            "header"
        );
        let fields: Vec<&str> = lines.next().expect("a row").split(',').collect();
        for (text, want) in fields[1..6].iter().zip([0.1, 1e-300, 2.5e-7, 1.0 / 3.0]) {
            let back: f64 = text.parse().expect("a number");
            assert_eq!(back.to_bits(), f64::to_bits(want), "{text} reads back");
        }
        let probe = ConvergeRecord::new(&row(), None);
        assert!(
            !to_json(&probe).expect("json").contains("seconds"),
            "no timing column"
        );
        assert_eq!(
            to_csv::<ConvergeRecord>(&[], "a,b").as_deref(),
            Ok("a,b\n"),
            "empty"
        );
    }

    #[test]
    fn efficiency_is_null_when_the_variance_was_not_measured() {
        let figures = |var: f64, ns: f64| CompareRow {
            mean: 1.0,
            rmse: 0.0,
            variance_per_sample: var,
            ns_per_sample: ns,
            efficiency: {
                let e = 1.0 / (var * ns * 1e-9);
                if e.is_finite() { e } else { f64::MAX }
            },
            ms_to_rel_1e3: None,
            nonfinite: 0,
        };
        let row = |f| ComparisonRow {
            estimator: "area",
            points: "random",
            figures: f,
            basis: crate::estimate::figures::ErrorBasis::Iid,
        };
        let unmeasured = row(figures(0.0, 10.0));
        let r = CompareRecord::new(&unmeasured, |x| x);
        assert_eq!(r.efficiency, None, "s² = 0");
        let json = to_json(&r).expect("json");
        assert!(json.contains("\"efficiency\":null"), "{json}");
        assert!(!json.contains("1.7976931348623157e308"), "{json}");
        let untimed = row(figures(2.0, 0.0));
        assert_eq!(
            CompareRecord::new(&untimed, |x| x).efficiency,
            None,
            "t = 0"
        );
        // s² = 2, t = 10 ns: 1 / (2 × 1e-8) = 5e7.
        let measured = row(figures(2.0, 10.0));
        let e = CompareRecord::new(&measured, |x| x)
            .efficiency
            .expect("measured");
        assert!((e / 5e7 - 1.0).abs() < 1e-12, "{e}");
        let csv = to_csv(&[CompareRecord::new(&unmeasured, |x| x)], "").expect("csv");
        assert!(
            csv.starts_with(
                "estimator,points,mean,rmse,variance_per_sample,ns_per_sample,efficiency,\
                 ms_to_rel_1e-3,error_basis\narea,random,1.0,0.0,0.0,10.0,,,iid\n"
            ),
            "{csv}"
        );
    }
}
