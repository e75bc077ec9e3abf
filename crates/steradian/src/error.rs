//! Typed errors. Every message is one line and starts with the name of the field or
//! argument at fault, e.g. `emitter[2].radius: must be > 0`.

use std::fmt;

/// The error type of the whole crate.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// A value is out of its domain: non-finite, zero where it must not be, a
    /// degenerate shape, a receiver inside a sphere.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the offending field (`emitter[2].radius`, `receiver.normal`).
        field: String,
        /// What is wrong, in a few words.
        reason: String,
    },
    /// The scene text is not valid TOML.
    #[error("{location}: invalid TOML: {reason}")]
    Syntax {
        /// `line L, column C` of the first error.
        location: String,
        /// The parser's message, folded onto one line.
        reason: String,
    },
    /// An operation does not apply to its input (e.g. an estimator that cannot
    /// sample this kind of emitter).
    #[error("{what}: {reason}")]
    NotApplicable {
        /// The operation or argument.
        what: String,
        /// Why it does not apply.
        reason: String,
    },
    /// The computation was cancelled by the caller.
    #[error("cancelled")]
    Cancelled,
    /// Reading or writing a file failed (from [`std::io::Error`], whose message it keeps).
    #[error("io: {reason}")]
    Io {
        /// The operating system's message, folded onto one line.
        reason: String,
    },
}

impl From<std::io::Error> for Error {
    /// An [`Error::Io`] with the error's message, so that `?` works on file reads in a
    /// function returning [`Result`].
    ///
    /// ```
    /// fn read(path: &str) -> steradian::Result<String> {
    ///     Ok(std::fs::read_to_string(path)?)
    /// }
    /// let e = read("no/such/file.toml").unwrap_err();
    /// assert!(e.to_string().starts_with("io: "), "{e}");
    /// ```
    fn from(e: std::io::Error) -> Self {
        Self::Io {
            reason: e
                .to_string()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" "),
        }
    }
}

/// Result alias with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::Invalid`] for `field` with `reason`; numbers in `reason` are shortened
    /// by [`short_numbers`] (`got -1e300`, not 301 digits).
    pub fn invalid(field: impl fmt::Display, reason: impl fmt::Display) -> Self {
        Self::Invalid {
            field: field.to_string(),
            reason: short_numbers(&reason.to_string()),
        }
    }

    /// An [`Error::NotApplicable`] for `what` with `reason`; numbers in `reason` are
    /// shortened by [`short_numbers`].
    pub fn not_applicable(what: impl fmt::Display, reason: impl fmt::Display) -> Self {
        Self::NotApplicable {
            what: what.to_string(),
            reason: short_numbers(&reason.to_string()),
        }
    }

    /// The same error with `prefix.` put before its field name, so that an error raised
    /// by a shape constructor (`radius: must be > 0`) reads `emitter[2].radius: …` when
    /// the scene parser reports it.
    #[must_use]
    pub fn prefixed(self, prefix: &str) -> Self {
        match self {
            Self::Invalid { field, reason } => Self::Invalid {
                field: if field.is_empty() {
                    prefix.to_string()
                } else {
                    format!("{prefix}.{field}")
                },
                reason,
            },
            Self::NotApplicable { what, reason } => Self::NotApplicable {
                what: format!("{prefix}.{what}"),
                reason,
            },
            other => other,
        }
    }

    /// The field or argument the error names (empty for [`Error::Cancelled`], `io` for
    /// [`Error::Io`]).
    #[must_use]
    pub fn field(&self) -> &str {
        match self {
            Self::Invalid { field, .. } => field,
            Self::Syntax { location, .. } => location,
            Self::NotApplicable { what, .. } => what,
            Self::Cancelled => "",
            Self::Io { .. } => "io",
        }
    }
}

/// `text` with every long decimal number in it written in short scientific form, so that
/// an error message quoting an f64 stays one short line: Rust's `{}` prints 1e300 as 301
/// digits and 1e-300 as 302 characters.
///
/// A number is a run of digits with at most one `.` and an optional leading `-`. It is
/// rewritten as the shortest scientific form that reads back to the same f64 (`{:e}`:
/// `1e300`, `-2.5e-12`) when its magnitude is at least 1e16 or below 1e-5 (the range
/// where Rust's `{:?}` switches to exponents too), except whole numbers of at most 20
/// digits, which stay exact (a `u64` such as 18446744073709551615 is not an f64).
/// Everything else is copied unchanged.
///
/// ```
/// use steradian::error::short_numbers;
/// let huge = format!("must be > 0 (got {})", -1e300);
/// assert_eq!(short_numbers(&huge), "must be > 0 (got -1e300)");
/// let tiny = format!("got {} and {}", 2.5e-300, 0.5);
/// assert_eq!(short_numbers(&tiny), "got 2.5e-300 and 0.5");
/// assert_eq!(short_numbers("got 18446744073709551615"), "got 18446744073709551615");
/// ```
#[must_use]
pub fn short_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let start = i;
        let starts_number = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        // A digit run glued to a name (`emitter2`, `1e300` already short) is left alone.
        let glued =
            start > 0 && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'.');
        if !starts_number || glued {
            let c = text[i..].chars().next().map_or(1, char::len_utf8);
            out.push_str(&text[i..i + c]);
            i += c;
            continue;
        }
        i += 1;
        let mut dot = false;
        while i < bytes.len() {
            if bytes[i].is_ascii_digit() {
                i += 1;
            } else if bytes[i] == b'.' && !dot && bytes.get(i + 1).is_some_and(u8::is_ascii_digit) {
                dot = true;
                i += 1;
            } else {
                break;
            }
        }
        let token = &text[start..i];
        let followed = bytes.get(i).is_some_and(u8::is_ascii_alphabetic);
        out.push_str(&shorten(token, dot, followed));
    }
    out
}

/// One number token of [`short_numbers`], shortened when it is long.
fn shorten(token: &str, dot: bool, followed: bool) -> String {
    let digits = token.trim_start_matches('-').len();
    if followed || (!dot && digits <= 20) {
        return token.to_string();
    }
    match token.parse::<f64>() {
        Ok(x) if x.is_finite() && x != 0.0 && !(1e-5..1e16).contains(&x.abs()) => {
            format!("{x:e}")
        }
        _ => token.to_string(),
    }
}

/// `Ok(x)` if `x` is finite, else an [`Error::Invalid`] naming `field`.
///
/// # Errors
/// When `x` is NaN or ±∞.
pub fn finite(field: &str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(field, format!("must be finite (got {x})")))
    }
}

/// `Ok(v)` if every component of `v` is finite, else an [`Error::Invalid`] naming `field`.
///
/// # Errors
/// When a component is NaN or ±∞.
pub fn finite_vec(field: &str, v: glam::DVec3) -> Result<glam::DVec3> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::invalid(
            field,
            format!("must be finite (got [{}, {}, {}])", v.x, v.y, v.z),
        ))
    }
}

/// Checks that a computed result is finite; a non-finite result is reported as an
/// error naming `what` instead of being returned silently.
///
/// # Errors
/// When `x` is NaN or ±∞ (e.g. an overflow from coordinates near 1e300).
pub fn finite_result(what: &str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(
            what,
            "result is not finite (inputs out of the representable range)",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_numbers_in_messages_are_short() {
        // Rust's `{}` writes 1e300 with 301 digits; the message must stay short.
        let e = Error::invalid("radius", format!("must be > 0 (got {})", -1e300));
        assert_eq!(e.to_string(), "radius: must be > 0 (got -1e300)", "huge");
        let e = Error::invalid("r", format!("must be > 0 (got {})", -4.9e-324));
        assert_eq!(e.to_string(), "r: must be > 0 (got -5e-324)", "subnormal");
        let e = Error::not_applicable("area", format!("got {}", 1.25e-7));
        assert_eq!(e.to_string(), "area: got 1.25e-7", "tiny");
        let e =
            finite_vec("receiver.point", glam::DVec3::new(1e300, f64::NAN, 0.5)).expect_err("NaN");
        assert_eq!(
            e.to_string(),
            "receiver.point: must be finite (got [1e300, NaN, 0.5])",
            "vector"
        );
    }

    #[test]
    fn ordinary_numbers_names_and_integers_are_kept() {
        for text in [
            "must be in 1..=4096 (got 0)",
            "emitter[12].radius: got 0.001 and 123456.75",
            "got 18446744073709551615",
            "at most 1e300; got 3",
            "emitter2 and version 1.2.3",
            "must be in (0, 2 pi] (got -0.5)",
        ] {
            assert_eq!(short_numbers(text), text, "unchanged: {text}");
        }
        // Whole numbers beyond u64's 20 digits are f64s: 1e21 printed by `{}`.
        assert_eq!(short_numbers(&format!("got {}", 1e21)), "got 1e21", "1e21");
        // Shortened numbers read back to the same double.
        let x: f64 = 1.234_567_890_123_456_7e-250;
        let s = short_numbers(&format!("{x}"));
        assert_eq!(s.parse::<f64>().map(f64::to_bits), Ok(x.to_bits()), "{s}");
        assert!(s.len() < 30, "short: {s}");
    }
}
