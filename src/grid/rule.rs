//! The movement rule: which diagonal steps a cell allows; a straight one needs a free target.

use std::fmt;

/// The movement rule shared by every algorithm: which of the eight moves a cell allows.
/// A straight move needs its target free under every rule; the rules differ in diagonals,
/// by the two orthogonal cells beside the diagonal (the corner it passes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Rule {
    /// A diagonal step needs both orthogonal cells beside it free (no corner cutting).
    #[default]
    Strict,
    /// A diagonal step needs only its target free.
    Cut,
    /// Four-connected: no diagonal steps at all.
    Four,
    /// A diagonal step needs at least one of the two cells beside it free: it may pass one
    /// blocked corner, not squeeze between two (PathFinding.js' `IfAtMostOneObstacle`).
    One,
}

impl Rule {
    /// Every rule, in the order the CLI and the page list them (their declaration order,
    /// so [`Rule::index`] is the discriminant).
    pub const ALL: [Rule; 4] = [Rule::Strict, Rule::Cut, Rule::Four, Rule::One];

    /// `Strict` for true, `Cut` for false: the rule of code compiled for one of them.
    pub const fn of_strict(strict: bool) -> Rule {
        if strict {
            Rule::Strict
        } else {
            Rule::Cut
        }
    }

    /// For the jump point searches (JPS, JPS2, JPS+, JPS2+), defined for 8-connected
    /// uniform grids with or without corner cutting: `Some(true)` under `strict`,
    /// `Some(false)` under `cut`, `None` under a rule they are not defined for (the exact
    /// search there is A*: [`crate::search::Exact::under`]).
    pub const fn jump_strict(self) -> Option<bool> {
        match self {
            Rule::Strict => Some(true),
            Rule::Cut => Some(false),
            Rule::Four | Rule::One => None,
        }
    }

    /// Whether a diagonal step with a free target may be taken when the two orthogonal
    /// cells beside it are free (`a`, `b`) or blocked.
    #[inline(always)]
    pub const fn diagonal_ok(self, a: bool, b: bool) -> bool {
        match self {
            Rule::Strict => a && b,
            Rule::Cut => true,
            Rule::Four => false,
            Rule::One => a || b,
        }
    }

    /// Whether every move `other` allows, this rule allows too (so this rule's distances
    /// are lower bounds of `other`'s): `cut` over `one` over `strict` over `4`.
    pub const fn allows_all_of(self, other: Rule) -> bool {
        self.reach() >= other.reach()
    }

    /// The rules ordered by the moves they allow (each allows all of the ones below).
    const fn reach(self) -> u8 {
        match self {
            Rule::Four => 0,
            Rule::Strict => 1,
            Rule::One => 2,
            Rule::Cut => 3,
        }
    }

    /// The rules' names in the CLI, share links and the page, in the order of [`Rule::ALL`].
    pub const NAMES: [&'static str; 4] = ["strict", "cut", "4", "one"];

    /// The rule's name in the CLI, share links and the page.
    pub fn name(self) -> &'static str {
        Rule::NAMES[self.index()]
    }

    /// What the rule allows, in words.
    pub fn summary(self) -> &'static str {
        match self {
            Rule::Strict => "diagonals only past two free corners (no corner cutting)",
            Rule::Cut => "diagonals past any corner (corner cutting)",
            Rule::Four => "no diagonals (four-connected)",
            Rule::One => "diagonals past at most one blocked corner",
        }
    }

    /// Reads a name written by [`Rule::name`]; the error says which names are accepted.
    pub fn parse(s: &str) -> Result<Rule, String> {
        crate::error::parse_named("rule", &Rule::ALL, Rule::name, s)
    }

    /// The rule's index in [`Rule::ALL`] (its declaration order), for tables kept per rule.
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{dir_of, nb_moves, Grid};

    #[test]
    fn diagonal_rules() {
        // . #
        // . .
        let g = Grid::from_cells(2, 2, vec![0, 1, 0, 0]).unwrap();
        let se = dir_of(1, 1).unwrap();
        assert!(!g.can_step(0, 0, se, Rule::Strict));
        assert!(g.can_step(0, 0, se, Rule::Cut));
        // Squeezing between two diagonal walls is allowed only under cut.
        let g = Grid::from_cells(2, 2, vec![0, 1, 1, 0]).unwrap();
        assert!(g.can_step(0, 0, se, Rule::Cut));
        assert!(!g.can_step(0, 0, se, Rule::Strict));
    }

    /// The four rules on the three corners a diagonal can pass (both sides free, one
    /// blocked, both blocked), and the straight moves they share; the moves of a cell read
    /// from its neighbourhood agree with `can_step`.
    #[test]
    fn every_rule_on_every_corner() {
        let se = dir_of(1, 1).unwrap();
        let e = dir_of(1, 0).unwrap();
        // Cells (1,0) and (0,1) beside the diagonal from (0,0) to (1,1).
        let corners = [
            (vec![0, 0, 0, 0], "open"),
            (vec![0, 1, 0, 0], "one side"),
            (vec![0, 1, 1, 0], "both sides"),
        ];
        let allowed = |rule| match rule {
            Rule::Strict => [true, false, false],
            Rule::Cut => [true, true, true],
            Rule::Four => [false, false, false],
            Rule::One => [true, true, false],
        };
        for rule in Rule::ALL {
            for (k, (cells, what)) in corners.iter().enumerate() {
                let g = Grid::from_cells(2, 2, cells.clone()).unwrap();
                assert_eq!(
                    g.can_step(0, 0, se, rule),
                    allowed(rule)[k],
                    "{rule} past {what}"
                );
                let m = nb_moves(g.neighbourhood(0, 0), rule);
                for d in 0..8u8 {
                    assert_eq!(
                        m >> d & 1 == 1,
                        g.can_step(0, 0, d, rule),
                        "{rule}, {what}, direction {d}"
                    );
                }
            }
            let open = Grid::from_cells(2, 2, vec![0, 0, 0, 0]).unwrap();
            assert!(open.can_step(0, 0, e, rule), "{rule}: a straight step");
            assert_eq!(Rule::parse(rule.name()), Ok(rule));
            assert_eq!(Rule::ALL[rule.index()], rule);
        }
        assert!(Rule::parse("diag").unwrap_err().contains("\"4\", \"one\""));
        for (a, b) in [
            (Rule::Cut, Rule::One),
            (Rule::One, Rule::Strict),
            (Rule::Strict, Rule::Four),
        ] {
            assert!(a.allows_all_of(b) && !b.allows_all_of(a), "{a} over {b}");
        }
    }
}
