//! Plane angles (lecture Fig. 1): θ = s / r, and the angle a 2-D curve subtends at a point.
