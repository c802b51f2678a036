//! The crate's one error type. Every public fallible call returns [`Error`]; the Python
//! binding maps each variant to a `ValueError` whose message names the offending argument.

use thiserror::Error as ThisError;

/// What went wrong, always with enough context to name the bad argument.
#[derive(Clone, Debug, PartialEq, ThisError)]
pub enum Error {
    /// An argument or option is out of its documented domain (wrong size, NaN, out of range,
    /// unknown name).
    #[error("invalid {what}: {reason}")]
    Invalid {
        /// The argument or option.
        what: String,
        /// Why it is invalid.
        reason: String,
    },
    /// The stance set cannot support the body: fewer than three feet, or feet whose geometry
    /// makes the whole-body Jacobians undefined.
    #[error("invalid stance: {0}")]
    Stance(String),
    /// A foot target that no joint angles within the limits can reach.
    #[error("foot target out of reach for leg {leg}: {reason}")]
    OutOfReach {
        /// Leg name.
        leg: &'static str,
        /// Why.
        reason: String,
    },
}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(what: impl Into<String>, reason: impl Into<String>) -> Error {
        Error::Invalid {
            what: what.into(),
            reason: reason.into(),
        }
    }
}

/// Fails with [`Error::Invalid`] naming `what` unless every value is finite.
pub fn ensure_finite<'a>(
    what: &str,
    values: impl IntoIterator<Item = &'a f64>,
) -> Result<(), Error> {
    if values.into_iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::invalid(what, "contains NaN or infinite values"))
    }
}
