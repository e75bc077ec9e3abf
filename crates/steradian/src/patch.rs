//! Patches: the small-patch approximation ω ≈ dA cosθ / r² and the spherical
//! (θ, φ) patch of the lecture's Fig. 5.
