//! jpiaco: jump point search seeding an improved ant colony on grid maps.
//!
//! The core is pure Rust with no web dependencies. `docs/algorithm.md` defines every step,
//! with the formulas in a page.
//!
//! - [`grid`]: cells, the eight moves, the `strict` and `cut` diagonal rules;
//! - [`mapfmt`]: MovingAI `.map` / `.scen` and matrix text;
//! - [`jps`], [`astar`]: the exact searches (JPS and its A* / Dijkstra reference);
//! - [`jps_plus`]: JPS+ jump tables, built once and updated locally after an edit;
//! - [`fewest_turns`]: the exact shortest path with the fewest turns;
//! - [`colony`]: classic ACO and JPIACO behind one `step()`;
//! - [`explain`]: one ant's moves replayed, each candidate's factors and chance, the draw;
//! - [`dynamic`]: change scripts replayed on both colonies (`jpiaco dynamic`);
//! - [`error`]: the crate's error, by concern (`kind()`, `field()`), as JavaScript sees it;
//! - [`planner`]: an editing session (map, endpoints, parameters, colony), wrapped by the wasm API;
//! - [`smooth`]: any-angle shortcuts of a grid path (string pulling with line of sight);
//! - [`params`]: the validated parameter struct;
//! - [`linkfmt`]: the share-link format (map, start, goal, parameters);
//! - [`metrics`]: path length, turns and turn angles;
//! - [`generate`]: random and maze maps;
//! - [`experiment`]: the scenario run and the ACO / JPIACO comparison the CLI prints.
//!
//! # Quick start
//!
//! A map from text, its optimum by JPS, and a colony run until it finds that optimum:
//!
//! ```rust
//! use jpiaco::{mapfmt::parse_map, Colony, Params, Rule, Searcher};
//!
//! // Matrix text, 0 free and 1 blocked (MovingAI `.map` text is read as well).
//! let grid = parse_map(
//!     "00000\n\
//!      01100\n\
//!      00010\n\
//!      01000\n\
//!      00000\n",
//! )
//! .unwrap();
//! let (start, goal) = (grid.index(0, 0), grid.index(4, 4));
//!
//! // The exact optimum: six straight steps and one diagonal, no corner cut (`strict`).
//! let jps = Searcher::new().jps(&grid, start, goal, Rule::Strict);
//! assert!(jps.found);
//! assert_eq!(jps.length, 6.0 + std::f64::consts::SQRT_2);
//!
//! // JPIACO with the default parameters, stepped through all its iterations, ends on
//! // that optimum.
//! let mut colony = Colony::new(grid, start, goal, Params::default()).unwrap();
//! let last = colony.step_many(colony.params().iterations).unwrap();
//! assert!(colony.finished());
//! assert_eq!(last.best.unwrap().length, jps.length);
//! ```

#![warn(missing_docs)]

pub mod astar;
pub mod colony;
pub mod dynamic;
pub mod error;
pub mod experiment;
pub mod explain;
pub mod fewest_turns;
pub mod field;
pub mod generate;
pub mod grid;
pub mod jps;
pub mod jps_plus;
pub mod landmarks;
pub mod linkfmt;
pub mod mapfmt;
pub mod metrics;
pub mod params;
pub mod planner;
pub mod power;
pub mod rng;
pub mod runreport;
pub mod search;
pub mod smooth;
pub mod suite;

pub use colony::{Colony, StepStats};
pub use error::Error;
pub use grid::{Grid, Rule};
pub use params::{DeadEnd, ParamError, Params, SeedMode};
pub use search::{SearchResult, Searcher};

#[cfg(target_arch = "wasm32")]
pub mod wasm;
