//! Time series as CSV in the layout fmpy writes and reads (`fmpy.util.write_csv` /
//! `read_csv`, also the FMI cross-check rules): a header of double-quoted names with
//! `"time"` first, then one row per output time, comma-separated, no spaces.
//!
//! Floats are written with Rust's `{:e}`, the shortest decimal that parses back to the
//! same `f64` (so a value read back is bit-identical), in exponent form so that tiny
//! and huge values stay short. `NaN` and `inf` are written as such (Python's `float`
//! and Rust's `parse` both accept them).
//!
//! fmpy's `read_csv` splits the header on every comma, quotes or not, so a name with a
//! comma (such as a window element `window.T[3,4]`) would shift every column: such
//! names are refused here; fields belong in the VTK output.

use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum CsvError {
    #[error("cannot write `{path}`")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("column name `{0}` cannot be written: fmpy's CSV reader splits on every comma and does not allow quotes or line breaks in names")]
    BadName(String),
    #[error("`time` is the first column already; do not pass it among the variable names")]
    TimeGiven,
    #[error("row at time {time} has {got} values, the header has {expected} variables")]
    RowLength {
        time: f64,
        got: usize,
        expected: usize,
    },
    #[error("`{path}` line {line}: {message}")]
    Parse {
        path: PathBuf,
        line: usize,
        message: String,
    },
}

/// Writes a CSV time series row by row (each row is flushed to the buffer; the file
/// is complete after [`TimeSeriesWriter::finish`]).
pub struct TimeSeriesWriter {
    path: PathBuf,
    out: BufWriter<File>,
    columns: usize,
    line: String,
}

impl TimeSeriesWriter {
    /// Creates `path` and writes the header `"time","name1",...`.
    pub fn create(path: &Path, names: &[&str]) -> Result<Self, CsvError> {
        for name in names {
            if name.contains([',', '"', '\n', '\r']) {
                return Err(CsvError::BadName(name.to_string()));
            }
            if *name == "time" {
                return Err(CsvError::TimeGiven);
            }
        }
        let io = |source| CsvError::Io {
            path: path.to_path_buf(),
            source,
        };
        let file = File::create(path).map_err(io)?;
        let mut out = BufWriter::new(file);
        let header: Vec<String> = std::iter::once("time")
            .chain(names.iter().copied())
            .map(|n| format!("\"{n}\""))
            .collect();
        writeln!(out, "{}", header.join(",")).map_err(io)?;
        Ok(Self {
            path: path.to_path_buf(),
            out,
            columns: names.len(),
            line: String::new(),
        })
    }

    /// Appends one row: `time` and one value per variable, in header order.
    pub fn write_row(&mut self, time: f64, values: &[f64]) -> Result<(), CsvError> {
        if values.len() != self.columns {
            return Err(CsvError::RowLength {
                time,
                got: values.len(),
                expected: self.columns,
            });
        }
        use std::fmt::Write as _;
        self.line.clear();
        // Writing into a String cannot fail.
        let _ = write!(self.line, "{time:e}");
        for v in values {
            let _ = write!(self.line, ",{v:e}");
        }
        self.line.push('\n');
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|source| CsvError::Io {
                path: self.path.clone(),
                source,
            })
    }

    /// Flushes and closes the file; returns its path.
    pub fn finish(mut self) -> Result<PathBuf, CsvError> {
        self.out.flush().map_err(|source| CsvError::Io {
            path: self.path.clone(),
            source,
        })?;
        Ok(self.path)
    }
}

/// A CSV time series read back: the variable names (without `time`), the times and one
/// row of values per time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// The column of variable `name`.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|r| r[k]).collect())
    }
}

/// Reads a file in the layout [`TimeSeriesWriter`] (or fmpy) writes.
pub fn read_time_series(path: &Path) -> Result<TimeSeries, CsvError> {
    let parse = |line: usize, message: String| CsvError::Parse {
        path: path.to_path_buf(),
        line,
        message,
    };
    let file = File::open(path).map_err(|source| CsvError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut lines = BufReader::new(file).lines();
    let io = |source| CsvError::Io {
        path: path.to_path_buf(),
        source,
    };
    let header = lines
        .next()
        .ok_or_else(|| parse(1, "empty file, expected a header".into()))?
        .map_err(io)?;
    let mut names: Vec<String> = header
        .split(',')
        .map(|n| n.trim().trim_matches('"').to_string())
        .collect();
    if names.first().map(String::as_str) != Some("time") {
        return Err(parse(
            1,
            format!("first column is `{}`, expected `time`", names[0]),
        ));
    }
    names.remove(0);
    let mut series = TimeSeries {
        names,
        time: Vec::new(),
        rows: Vec::new(),
    };
    for (k, line) in lines.enumerate() {
        let line_no = k + 2;
        let line = line.map_err(io)?;
        if line.trim().is_empty() {
            continue;
        }
        let mut values = Vec::with_capacity(series.names.len() + 1);
        for literal in line.split(',') {
            let v: f64 = literal
                .trim()
                .parse()
                .map_err(|e| parse(line_no, format!("`{literal}` is not a number: {e}")))?;
            values.push(v);
        }
        if values.len() != series.names.len() + 1 {
            return Err(parse(
                line_no,
                format!(
                    "{} values, the header has {} columns",
                    values.len(),
                    series.names.len() + 1
                ),
            ));
        }
        series.time.push(values[0]);
        values.remove(0);
        series.rows.push(values);
    }
    Ok(series)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Awkward values: subnormals, extremes, values whose shortest decimal is long,
    /// negative zero, infinities. All must come back with the same bits.
    fn awkward() -> Vec<f64> {
        vec![
            0.1 + 0.2,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            1.0 / 3.0,
            std::f64::consts::PI * 1e17,
            933.47,
            f64::INFINITY,
            f64::NEG_INFINITY,
            123456789012345680.0,
            2.0_f64.powi(-1074),
            1e23,
        ]
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("probe.csv");
        let values = awkward();
        let names: Vec<String> = (0..values.len()).map(|k| format!("probe{k}.T")).collect();
        let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let mut w = TimeSeriesWriter::create(&path, &name_refs).unwrap();
        let times = [0.0, 1e-4, 0.1 + 0.2, 600.0];
        for (k, &t) in times.iter().enumerate() {
            let row: Vec<f64> = values.iter().map(|v| v * (k as f64 + 1.0)).collect();
            w.write_row(t, &row).unwrap();
        }
        w.finish().unwrap();

        let back = read_time_series(&path).unwrap();
        assert_eq!(back.names, names);
        assert_eq!(back.time.len(), times.len());
        for (k, &t) in times.iter().enumerate() {
            assert_eq!(back.time[k].to_bits(), t.to_bits());
            for (j, v) in values.iter().enumerate() {
                let expected = v * (k as f64 + 1.0);
                assert_eq!(
                    back.rows[k][j].to_bits(),
                    expected.to_bits(),
                    "row {k} column {j}: {expected:e} read back as {:e}",
                    back.rows[k][j]
                );
            }
        }
    }

    #[test]
    fn reads_what_fmpy_writes() {
        // fmpy's write_csv: quoted names, Python's repr of each float.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fmpy.csv");
        let text = "\"time\",\"body.T\",\"body.Q\"\n0.0,600.0,0.0\n0.30000000000000004,1e-07,nan\n2.5,-inf,1.7976931348623157e+308\n";
        std::fs::write(&path, text).unwrap();
        let s = read_time_series(&path).unwrap();
        assert_eq!(s.names, ["body.T", "body.Q"]);
        assert_eq!(s.time, [0.0, 0.1 + 0.2, 2.5]);
        assert_eq!(s.rows[1][0], 1e-7);
        assert!(s.rows[1][1].is_nan());
        assert_eq!(s.rows[2], [f64::NEG_INFINITY, f64::MAX]);
        assert_eq!(s.column("body.T").unwrap()[0], 600.0);
    }

    #[test]
    fn nan_survives() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("nan.csv");
        let mut w = TimeSeriesWriter::create(&path, &["x"]).unwrap();
        w.write_row(0.0, &[f64::NAN]).unwrap();
        w.finish().unwrap();
        assert!(read_time_series(&path).unwrap().rows[0][0].is_nan());
    }

    #[test]
    fn header_is_fmpy_layout() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("h.csv");
        let mut w = TimeSeriesWriter::create(&path, &["probe.T", "probe.fl"]).unwrap();
        w.write_row(0.5, &[933.47, 1.0]).unwrap();
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "\"time\",\"probe.T\",\"probe.fl\"\n5e-1,9.3347e2,1e0\n"
        );
    }

    #[test]
    fn names_fmpy_cannot_read_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.csv");
        let err = TimeSeriesWriter::create(&path, &["window.T[3,4]"])
            .err()
            .unwrap();
        assert!(matches!(err, CsvError::BadName(_)), "{err}");
    }

    #[test]
    fn wrong_row_length_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let mut w = TimeSeriesWriter::create(&dir.path().join("r.csv"), &["a", "b"]).unwrap();
        let err = w.write_row(1.0, &[1.0]).unwrap_err();
        assert!(err.to_string().contains("1 values"), "{err}");
    }
}
