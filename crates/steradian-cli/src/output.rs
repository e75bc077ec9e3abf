//! Output helpers shared by the subcommands: exit codes, one-line errors, JSON and
//! aligned text tables.

use std::io::Write as _;
use std::process::ExitCode;

/// Exit code of every error (bad input, bad arguments, unreadable files).
pub const EXIT_ERROR: u8 = 2;

/// Exit code when stdout was closed by the reader (`steradian compare … | head -c 10`):
/// 128 + SIGPIPE, the status a shell reports for `yes | head`.
pub const EXIT_BROKEN_PIPE: u8 = 141;

/// Prints `text` on stdout; exit code 0, 141 without a message when the reader closed
/// stdout, or 2 when stdout cannot be written for another reason.
pub fn succeed(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::from(EXIT_BROKEN_PIPE),
        Err(e) => fail(&format!("stdout: {e}")),
    }
}

/// Prints `steradian: <message>` as one line on stderr (control characters escaped);
/// exit code 2.
pub fn fail(message: &str) -> ExitCode {
    let line = one_line(message);
    let line = if line.is_empty() { "error" } else { &line };
    let _ = writeln!(std::io::stderr().lock(), "steradian: {line}");
    ExitCode::from(EXIT_ERROR)
}

/// Prints `steradian: note: <message>` as one line on stderr (control characters
/// escaped); the run goes on.
pub fn note(message: &str) {
    let _ = writeln!(
        std::io::stderr().lock(),
        "steradian: note: {}",
        one_line(message)
    );
}

/// `text` with every run of whitespace (newlines included) folded into one space and
/// every other control character escaped ([`escape`]): safe to print on a terminal.
pub fn one_line(text: &str) -> String {
    escape(&text.split_whitespace().collect::<Vec<_>>().join(" "))
}

/// `text` with control characters (C0, DEL, C1) and the bidirectional-override
/// characters written as `\u{1b}`, so that a scene file's title, keys or strings cannot
/// move the cursor, recolour or reorder the user's terminal.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        let bidi = matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}');
        if c.is_control() || bidi {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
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

    /// Appends a row of cells (control characters escaped, see [`escape`]).
    pub fn row<I, S>(&mut self, cells: I)
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        self.rows
            .push(cells.into_iter().map(|c| escape(&c.into())).collect());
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

/// The one-line message of a core error from an estimator study, with the core's field
/// names for the study's parameters (`samples`, `runs`, `points`, `estimator`,
/// `estimators`, `seed`) written as this command's options (`--samples`, ...).
pub fn study_error(e: &steradian::Error) -> String {
    const OPTIONS: [&str; 6] = [
        "samples",
        "runs",
        "points",
        "estimator",
        "estimators",
        "seed",
    ];
    let field = e.field();
    if OPTIONS.contains(&field) {
        let text = e.to_string();
        format!("--{text}")
    } else {
        e.to_string()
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
    fn control_characters_are_escaped() {
        assert_eq!(
            one_line("a\u{1b}[31mred\n\tb\u{7f}\u{9b}\u{202e}"),
            "a\\u{1b}[31mred b\\u{7f}\\u{9b}\\u{202e}",
            "escapes; whitespace folded"
        );
        assert_eq!(escape("Ω/4π é"), "Ω/4π é", "printable text kept");
    }

    #[test]
    fn table_aligns_columns() {
        let mut t = Table::new();
        t.row(["a", "bb", "c"]);
        t.row(["Ω/4π", "d", ""]);
        assert_eq!(t.render(), "a     bb  c\nΩ/4π  d\n", "aligned by chars");
    }
}
