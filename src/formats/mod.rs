//! Text formats: maps and scenarios (MovingAI and matrix text), the share link, change
//! scripts, lessons.

pub mod lesson;
pub mod link;
pub mod map;
pub mod script;
