//! Cubic Hermite (PCHIP) and cubic-spline path curves.
