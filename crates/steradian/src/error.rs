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
}

/// Result alias with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An [`Error::Invalid`] for `field` with `reason`.
    pub fn invalid(field: impl fmt::Display, reason: impl fmt::Display) -> Self {
        Self::Invalid {
            field: field.to_string(),
            reason: reason.to_string(),
        }
    }

    /// An [`Error::NotApplicable`] for `what` with `reason`.
    pub fn not_applicable(what: impl fmt::Display, reason: impl fmt::Display) -> Self {
        Self::NotApplicable {
            what: what.to_string(),
            reason: reason.to_string(),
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

    /// The field or argument the error names (empty for [`Error::Cancelled`]).
    #[must_use]
    pub fn field(&self) -> &str {
        match self {
            Self::Invalid { field, .. } => field,
            Self::Syntax { location, .. } => location,
            Self::NotApplicable { what, .. } => what,
            Self::Cancelled => "",
        }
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
