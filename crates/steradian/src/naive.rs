//! Textbook formulas kept **on purpose** for the failure lessons, in f32 and f64.
//! Each is documented with where it is wrong; the robust versions live in
//! [`crate::solid_angle`] and [`crate::radiometry`].
