//! Tables of results as a person and a script read them: GitHub markdown (printed,
//! pasted into notes) and CSV (numbers at full precision for a spreadsheet).

/// A table of text cells under a header, every row as long as the header.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row; short rows are padded with empty cells, long ones cut to the
    /// header (a table never has ragged rows).
    pub fn push(&mut self, mut row: Vec<String>) {
        row.resize(self.header.len(), String::new());
        self.rows.push(row);
    }

    /// GitHub markdown with columns padded to their widest cell (in characters), text
    /// left-aligned; a `|` inside a cell is escaped.
    pub fn markdown(&self) -> String {
        let escape = |s: &str| s.replace('|', "\\|");
        let cells: Vec<Vec<String>> = std::iter::once(&self.header)
            .chain(&self.rows)
            .map(|r| r.iter().map(|c| escape(c)).collect())
            .collect();
        let widths: Vec<usize> = (0..self.header.len())
            .map(|k| {
                cells
                    .iter()
                    .map(|r| r[k].chars().count())
                    .max()
                    .unwrap_or(0)
                    .max(3)
            })
            .collect();
        let line = |r: &[String]| {
            let padded: Vec<String> = r
                .iter()
                .zip(&widths)
                .map(|(c, &w)| format!("{c}{}", " ".repeat(w - c.chars().count())))
                .collect();
            format!("| {} |\n", padded.join(" | "))
        };
        let mut out = line(&cells[0]);
        let rule: Vec<String> = widths.iter().map(|&w| "-".repeat(w)).collect();
        out += &format!("|-{}-|\n", rule.join("-|-"));
        for r in &cells[1..] {
            out += &line(r);
        }
        out
    }

    /// CSV: cells with a comma, quote or line break are double-quoted (quotes
    /// doubled), RFC 4180.
    pub fn csv(&self) -> String {
        let quote = |c: &String| {
            if c.contains([',', '"', '\n', '\r']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c.clone()
            }
        };
        std::iter::once(&self.header)
            .chain(&self.rows)
            .map(|r| r.iter().map(quote).collect::<Vec<_>>().join(",") + "\n")
            .collect()
    }
}

/// A number for a table: `digits` significant digits in exponent form outside
/// [1e-3, 1e5), "n/a" for NaN (no value: no pores, no fit).
pub fn sig(v: f64, digits: usize) -> String {
    if v.is_nan() {
        return "n/a".into();
    }
    let a = v.abs();
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if (1e-3..1e5).contains(&a) {
        let decimals = (digits as i32 - 1 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.*e}", digits.saturating_sub(1))
    }
}

/// A number in exponent form with `digits` significant digits (porosities, balances:
/// one format down a column), "n/a" for NaN.
pub fn sci(v: f64, digits: usize) -> String {
    if v.is_nan() {
        "n/a".into()
    } else if v == 0.0 || !v.is_finite() {
        format!("{v}")
    } else {
        format!("{v:.*e}", digits.saturating_sub(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_pads_columns_and_escapes_bars() {
        let mut t = Table::new(&["d0 (µm)", "f_P"]);
        t.push(vec!["3".into(), "1.2e-3".into()]);
        t.push(vec!["a|b".into()]);
        assert_eq!(
            t.markdown(),
            "| d0 (µm) | f_P    |\n\
             |---------|--------|\n\
             | 3       | 1.2e-3 |\n\
             | a\\|b    |        |\n"
        );
    }

    #[test]
    fn csv_quotes_only_what_needs_it() {
        let mut t = Table::new(&["run", "error"]);
        t.push(vec![
            "1".into(),
            "stopped at t = 3, \"Newton\"".into(),
            "extra".into(),
        ]);
        assert_eq!(
            t.csv(),
            "run,error\n1,\"stopped at t = 3, \"\"Newton\"\"\"\n"
        );
    }

    #[test]
    fn significant_digits() {
        assert_eq!(sig(0.0123456, 3), "0.0123");
        assert_eq!(sig(25.1, 3), "25.1");
        assert_eq!(sig(1.5e-6, 3), "1.50e-6");
        assert_eq!(sig(-0.156, 2), "-0.16");
        assert_eq!(sig(2e11, 2), "2.0e11");
        assert_eq!(sig(f64::NAN, 3), "n/a");
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(sci(0.00316228, 3), "3.16e-3");
        assert_eq!(sci(f64::NAN, 3), "n/a");
    }
}
