//! The exact searches by name: the one list the CLI, scenario runs, session and `findPath` read.

use crate::grid::{Grid, Rule};
use crate::search::jps_plus::JumpTable;
use crate::search::SearchResult;
use crate::search::Searcher;

/// The exact searches a scenario run can use. Every one is exact under every rule: the
/// 8-connected jump point searches are defined for `strict` and `cut`; under `4` each of
/// them runs as the four-connected JPS ([`Searcher::jps4`]) and under `one` as A*
/// ([`Exact::under`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exact {
    /// Online jump point search, the fast one without preprocessing.
    Jps,
    /// Plain A*, the baseline JPS is timed against.
    Astar,
    /// JPS with JPS2's pruning of intermediate nodes: a diagonal jump generates the jump
    /// points its straight scans find instead of the diagonal cell they start from.
    Jps2,
    /// JPS+: jumps read from a table built once per map ([`crate::search::jps_plus`]).
    JpsPlus,
    /// JPS2+: JPS2's pruning on JPS+'s table ([`Searcher::jps2_plus`]).
    Jps2Plus,
}

impl Exact {
    /// Every exact search, in the order the CLI and the benchmarks list them.
    pub const ALL: [Exact; 5] = [
        Exact::Jps,
        Exact::Jps2,
        Exact::JpsPlus,
        Exact::Jps2Plus,
        Exact::Astar,
    ];

    /// The name the CLI takes and prints (`jps`, `astar`, `jps2`, `jpsplus` or
    /// `jps2plus`), also the `algo` of the JS API's `findPath`.
    pub fn name(self) -> &'static str {
        match self {
            Exact::Jps => "jps",
            Exact::Astar => "astar",
            Exact::Jps2 => "jps2",
            Exact::JpsPlus => "jpsplus",
            Exact::Jps2Plus => "jps2plus",
        }
    }

    /// What the search is, in a few words (the CLI's help for its name).
    pub fn summary(self) -> &'static str {
        match self {
            Exact::Jps => "Online jump point search",
            Exact::Astar => "Plain A*",
            Exact::Jps2 => "JPS with JPS2's pruning of intermediate nodes",
            Exact::JpsPlus => "JPS+ (its jump table built first and timed apart)",
            Exact::Jps2Plus => "JPS2+ (JPS2's pruning on the JPS+ table)",
        }
    }

    /// The search that runs for this one on `grid` under `rule`: itself where it is
    /// defined; under `4` a jump point search is JPS (its four-connected form,
    /// [`Searcher::jps4`], which has no JPS2 or table form here); under `one`, where no JPS
    /// is defined, and on a map with cell costs, where the jump point searches are not
    /// exact, A*. Results say this name, so a page or a report names the search that ran.
    pub fn under(self, grid: &Grid, rule: Rule) -> Exact {
        match (grid.uniform(), rule, self) {
            (false, _, _) => Exact::Astar,
            (_, _, Exact::Astar) | (_, Rule::Strict | Rule::Cut, _) => self,
            (_, Rule::Four, _) => Exact::Jps,
            (_, Rule::One, _) => Exact::Astar,
        }
    }

    /// Whether the search reads a [`JumpTable`] of the map (built once, then kept up to
    /// date while the map is edited).
    pub fn needs_table(self) -> bool {
        matches!(self, Exact::JpsPlus | Exact::Jps2Plus)
    }

    /// Reads a name written by [`Exact::name`]; the error lists the accepted names.
    pub fn parse(s: &str) -> Result<Exact, String> {
        crate::error::parse_named("algo", &Exact::ALL, Exact::name, s)
    }

    /// One query with `searcher`; `table` must be the map's jump table under `rule` for
    /// the searches that [need one](Exact::needs_table) (the others ignore it).
    ///
    /// # Panics
    /// For JPS+ or JPS2+ without a table.
    pub fn run(
        self,
        searcher: &mut Searcher,
        grid: &Grid,
        table: Option<&JumpTable>,
        start: u32,
        goal: u32,
        rule: Rule,
    ) -> SearchResult {
        match self.under(grid, rule) {
            Exact::Jps => searcher.jps(grid, start, goal, rule),
            Exact::Astar => searcher.astar(grid, start, goal, rule),
            Exact::Jps2 => searcher.jps2(grid, start, goal, rule),
            Exact::JpsPlus => {
                let t = table.expect("JPS+ needs its jump table");
                debug_assert_eq!(t.rule(), rule);
                searcher.jps_plus(grid, t, start, goal)
            }
            Exact::Jps2Plus => {
                let t = table.expect("JPS2+ needs its jump table");
                debug_assert_eq!(t.rule(), rule);
                searcher.jps2_plus(grid, t, start, goal)
            }
        }
    }
}
