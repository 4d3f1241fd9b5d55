//! URDF robots. Being written; see issue 2.
