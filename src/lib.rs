//! jpiaco: jump point search seeding an improved ant colony on grid maps.
//!
//! The core is pure Rust with no web dependencies. `docs/algorithm.md` defines every step,
//! with the formulas in a page.
//!
//! The modules, in layers: each imports only from those above it in this list
//! (`scripts/check-modules.mjs` fails on a cycle).
//!
//! - [`error`]: the crate's error, by concern (`kind()`, `field()`), as JavaScript sees it;
//! - [`rng`]: the seeded random stream, the same natively and in wasm;
//! - [`grid`]: the map alone:
//!   [`cells`](grid::cells) (cells, moves), [`rule`](grid::rule) (diagonal rules),
//!   [`metrics`](grid::metrics) (path length, turns),
//!   [`field`](grid::field) (exact distance and turn fields),
//!   [`generate`](grid::generate) (random, block, room and maze maps);
//! - [`search`]: the exact searches:
//!   [`searcher`](search::searcher) (result, reused state),
//!   [`astar`](search::astar) (A*, Dijkstra), [`jps`](search::jps) (JPS, JPS2),
//!   [`jps_plus`](search::jps_plus) (JPS+ tables), [`landmarks`](search::landmarks) (ALT bounds),
//!   [`fewest_turns`](search::fewest_turns) (the fewest-turn optimum),
//!   [`smooth`](search::smooth) (any-angle shortcuts), [`exact`](search::exact) (all by name);
//! - [`colony`]: the ant colonies:
//!   [`engine`](colony::engine) (classic ACO and JPIACO behind one `step()`),
//!   [`params`](colony::params) (the validated parameters and their table),
//!   [`variant`](colony::variant) (which board runs which colony),
//!   [`explain`](colony::explain) (one ant's moves replayed), [`power`](colony::power) (exact powers);
//! - [`formats`]: text: [`map`](formats::map) (MovingAI, matrix, scenarios),
//!   [`link`](formats::link) (share links), [`script`](formats::script) (change scripts);
//! - [`session`]: [`state`](session::state) (the editing session and its run),
//!   [`report`](session::report) (run reports);
//! - [`experiment`]: what the CLI measures: [`compare`](mod@experiment::compare) (Table 2),
//!   [`scen`](experiment::scen) (scenario files), [`dynamic`](experiment::dynamic) (change
//!   scripts over seeds), [`suite`](experiment::suite) (the quality suite and its ablation);
//! - `wasm` (wasm32 only): the JavaScript class over a session, its argument checks, the
//!   objects it returns and their TypeScript types.
//!
//! # Quick start
//!
//! A map from text, its optimum by JPS, and a colony run until it finds that optimum:
//!
//! ```rust
//! use jpiaco::{formats::map::parse_map, Colony, Params, Rule, Searcher};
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

pub mod colony;
pub mod error;
pub mod experiment;
pub mod formats;
pub mod grid;
pub mod rng;
pub mod search;
pub mod session;

pub use colony::params::{DeadEnd, Params, SeedMode};
pub use colony::{Colony, StepStats};
pub use error::Error;
pub use error::ParamError;
pub use grid::{Grid, Rule};
pub use search::{SearchResult, Searcher};

#[cfg(target_arch = "wasm32")]
pub mod wasm;
