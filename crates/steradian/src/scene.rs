//! The TOML scene format: a receiver, an optional sky and any number of emitters.
//!
//! ```toml
//! [receiver]
//! point = [0.0, 0.0, 0.0]
//! normal = [0.0, 0.0, 1.0]
//! [sky]
//! model = "uniform"      # "uniform" | "cos_theta" | "cap"
//! radiance = 1.0
//! [[emitter]]
//! shape = "rectangle"
//! corner = [-0.5, -0.5, 1.0]
//! edges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
//! ```

use crate::error::{Error, Result};
use crate::geometry::Receiver;
use crate::radiometry::{Emitter, Sky};

/// A validated scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The receiver (point + normal).
    pub receiver: Receiver,
    /// The sky, if any.
    pub sky: Option<Sky>,
    /// The emitters, in file order.
    pub emitters: Vec<Emitter>,
}

impl Scene {
    /// Parses and validates a scene from TOML text.
    ///
    /// # Errors
    /// Any malformed input, with the field named.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let _ = text;
        Err(Error::not_applicable("scene", "not implemented yet"))
    }
}
