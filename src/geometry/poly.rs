//! Small polynomial toolkit for rigorous range bounds.
