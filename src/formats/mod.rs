//! Text formats: maps and scenarios (MovingAI and matrix text, ROS map_server maps), the
//! share link, change scripts, lessons.

pub mod lesson;
pub mod link;
pub mod map;
pub mod ros;
pub mod script;
