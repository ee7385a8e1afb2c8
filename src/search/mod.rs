//! The exact searches.
//!
//! One reusable searcher and open list, A* and Dijkstra, JPS and its variants, landmark
//! bounds, the fewest-turn optimum, the optimum under a turn limit, any-angle smoothing.

pub mod astar;
pub mod exact;
pub mod fewest_turns;
pub mod jps;
pub mod jps4;
pub mod jps_plus;
pub mod landmarks;
mod open_list;
pub mod searcher;
pub mod smooth;
mod successors;
pub mod turn_limited;

pub use exact::Exact;
pub(crate) use searcher::{prefetch, Corners, Popped, NO_DIR};
pub use searcher::{SearchResult, Searcher};
