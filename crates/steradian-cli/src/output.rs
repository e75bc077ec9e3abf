//! Output helpers shared by the subcommands: exit codes, one-line errors, JSON and
//! aligned text tables.

use std::io::Write as _;
use std::process::ExitCode;

/// Exit code of every error (bad input, bad arguments, unreadable files).
pub const EXIT_ERROR: u8 = 2;

/// Prints `text` on stdout; exit code 0, or 2 when stdout cannot be written.
pub fn succeed(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail(&format!("stdout: {e}")),
    }
}

/// Prints `steradian: <message>` as one line on stderr; exit code 2.
pub fn fail(message: &str) -> ExitCode {
    let line = one_line(message);
    let line = if line.is_empty() { "error" } else { &line };
    let _ = writeln!(std::io::stderr().lock(), "steradian: {line}");
    ExitCode::from(EXIT_ERROR)
}

/// `text` with every run of whitespace (newlines included) folded into one space.
pub fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The first paragraph of a rendered clap error, without its `error: ` prefix and folded
/// onto one line: `invalid value 'x' for '--theta0 <THETA0>': invalid float literal`, or
/// `the following required arguments were not provided: --dphi <DPHI>`.
pub fn clap_message(rendered: &str) -> String {
    let paragraph: Vec<&str> = rendered
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .collect();
    let text = one_line(&paragraph.join(" "));
    text.strip_prefix("error: ").unwrap_or(&text).to_string()
}

/// `value` as one line of JSON and a newline. Floats print as the shortest decimal
/// that reads back to the same f64.
///
/// # Errors
/// `json: …` if serialisation fails (it does not for finite numbers).
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, String> {
    serde_json::to_string(value)
        .map(|s| s + "\n")
        .map_err(|e| format!("json: {e}"))
}

/// A float for tables: the shortest decimal that reads back to the same f64
/// (exponent form below 1e-5 and from 1e16 on).
pub fn num(x: f64) -> String {
    format!("{x:?}")
}

/// A text table with left-aligned columns separated by two spaces.
#[derive(Debug, Default)]
pub struct Table {
    rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a row of cells.
    pub fn row<I, S>(&mut self, cells: I)
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        self.rows.push(cells.into_iter().map(Into::into).collect());
    }

    /// The table as text, one line per row, trailing spaces trimmed.
    pub fn render(&self) -> String {
        let columns = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..columns)
            .map(|c| {
                self.rows
                    .iter()
                    .filter_map(|r| r.get(c))
                    .map(|s| s.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut out = String::new();
        for row in &self.rows {
            let mut line = String::new();
            for (cell, width) in row.iter().zip(&widths) {
                line.push_str(cell);
                let pad = width - cell.chars().count() + 2;
                line.extend(std::iter::repeat_n(' ', pad));
            }
            out.push_str(line.trim_end());
            out.push('\n');
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clap_messages_fold_to_one_line() {
        let missing = "error: the following required arguments were not provided:\n  \
                       --dphi <DPHI>\n\nUsage: steradian patch --dphi <DPHI>\n";
        assert_eq!(
            clap_message(missing),
            "the following required arguments were not provided: --dphi <DPHI>",
            "missing argument"
        );
        assert_eq!(
            clap_message("error: unrecognized subcommand 'x'\n\nUsage: steradian\n"),
            "unrecognized subcommand 'x'",
            "first paragraph only"
        );
    }

    #[test]
    fn table_aligns_columns() {
        let mut t = Table::new();
        t.row(["a", "bb", "c"]);
        t.row(["Ω/4π", "d", ""]);
        assert_eq!(t.render(), "a     bb  c\nΩ/4π  d\n", "aligned by chars");
    }
}
