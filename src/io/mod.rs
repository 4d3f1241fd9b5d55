//! File formats: RON maps, ROS map_server maps (import), URDF robots, path output. The only module that knows about serde
//! schemas, RON and urdf-rs types.

pub mod map;
pub mod output;
pub mod ros_map;
pub mod urdf;
