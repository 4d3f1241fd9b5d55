//! File formats: RON maps, URDF robots, path output. The only module that knows about serde
//! schemas, RON and urdf-rs types.

pub mod map;
pub mod output;
pub mod urdf;
