//! The choice rule of [`crate::colony::explain::formula`] typeset: MathML Core, which
//! browsers lay out themselves (no script, no font files), with the colony's values filled
//! in, and each term of [`Formula::terms`] in the same notation, so the page's "where" list
//! reads like the formula above it. The ASCII `text` stays for the CLI and for scripts.
//!
//! The formulas are trees of MathML elements ([`Node`]), not markup text: the page builds
//! its elements from them one by one, and no text of any kind is ever parsed as markup.

use crate::colony::explain::{Formula, Heuristic};

/// A MathML element and its children, or a run of text inside one.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// An element (`math`, `mrow`, `mi`, `mn`, `mo`, `mfrac`, `msub`, `msubsup`,
    /// `munder`, `mtext`) and its children in order.
    El(&'static str, Vec<Node>),
    /// Text.
    Text(String),
}

impl Node {
    /// The markup of the tree, for reading in tests and docs (the page never parses it).
    pub fn markup(&self) -> String {
        match self {
            Node::Text(t) => t.clone(),
            Node::El(tag, kids) => {
                let inner: String = kids.iter().map(Node::markup).collect();
                format!("<{tag}>{inner}</{tag}>")
            }
        }
    }
}

fn el(tag: &'static str, kids: Vec<Node>) -> Node {
    Node::El(tag, kids)
}

fn leaf(tag: &'static str, s: &str) -> Node {
    el(tag, vec![Node::Text(s.to_string())])
}

fn mi(s: &str) -> Node {
    leaf("mi", s)
}

fn mn(v: f64) -> Node {
    leaf("mn", &v.to_string())
}

fn mo(s: &str) -> Node {
    leaf("mo", s)
}

fn row(parts: Vec<Node>) -> Node {
    el("mrow", parts)
}

fn sub(base: &str, index: &str) -> Node {
    el("msub", vec![mi(base), indices(index)])
}

fn subsup(base: &str, index: &str, power: f64) -> Node {
    el("msubsup", vec![mi(base), indices(index), mn(power)])
}

/// `ij` as two identifiers (one `<mi>ij</mi>` would be set upright, as a function name).
fn indices(index: &str) -> Node {
    row(index.chars().map(|c| mi(&c.to_string())).collect())
}

fn frac(num: Node, den: Node) -> Node {
    el("mfrac", vec![num, den])
}

/// `name(args)`: a function of cells, `d(j, G)`.
fn call(name: &str, args: &[&str]) -> Node {
    let mut parts = vec![mi(name), mo("(")];
    for (k, a) in args.iter().enumerate() {
        if k > 0 {
            parts.push(mo(","));
        }
        parts.push(mi(a));
    }
    parts.push(mo(")"));
    row(parts)
}

fn text(s: &str) -> Node {
    leaf("mtext", s)
}

/// One formula: a `math` element the page shows as a block.
fn block(parts: Vec<Node>) -> Node {
    el("math", vec![row(parts)])
}

/// `p(i → j)`.
fn p_ij() -> Node {
    row(vec![mi("p"), mo("("), mi("i"), mo("→"), mi("j"), mo(")")])
}

/// The detour or the regret of a step against a distance `h` (`c(i, j) + h(j) − h(i)`).
fn against(name: &str, h: &str) -> Node {
    row(vec![
        sub(name, "ij"),
        mo("="),
        call("c", &["i", "j"]),
        mo("+"),
        call(h, &["j"]),
        mo("−"),
        call(h, &["i"]),
    ])
}

/// The formulas of `f`, one `math` element each (shown as blocks): the choice rule, `η`, and
/// the detour or the regret `η` is made of, where it is.
pub fn formula(f: &Formula) -> Vec<Node> {
    let (a, b, w, dw) = (f.alpha, f.beta, f.turn_weight, f.detour_weight);
    let weight = |v: f64, term: Node| row(vec![mn(v), mo("·"), term]);
    let choice = block(vec![
        p_ij(),
        mo("="),
        frac(
            row(vec![subsup("τ", "j", a), subsup("η", "ij", b)]),
            row(vec![
                el(
                    "munder",
                    vec![mo("∑"), row(vec![mi("s"), mo("∈"), call("A", &["i"])])],
                ),
                subsup("τ", "s", a),
                subsup("η", "is", b),
            ]),
        ),
    ]);
    let eta = sub("η", "ij");
    let one = mn(1.0);
    let goal = text(&format!("  (η = {} when j = G)", f.eta_goal));
    let theta = frac(sub("θ", "ij"), row(vec![mn(45.0), mo("°")]));
    // The heuristic, and on a line of its own (narrow screens) the term it is made of: the
    // detour forms against the octile distance h, the field forms against the exact D.
    let over = |den: Vec<Node>| block(vec![eta.clone(), mo("="), frac(one.clone(), row(den))]);
    let turn = || vec![mo("+"), weight(w, sub("extra", "ij"))];
    let (second, definition) = match f.heuristic {
        Heuristic::Distance => (
            block(vec![
                eta.clone(),
                mo("="),
                frac(one.clone(), call("d", &["j", "G"])),
                goal,
            ]),
            None,
        ),
        Heuristic::DistanceTurns => (
            block(vec![
                eta.clone(),
                mo("="),
                frac(
                    one.clone(),
                    row(vec![call("d", &["j", "G"]), mo("+"), weight(w, theta)]),
                ),
                goal,
            ]),
            None,
        ),
        Heuristic::Detour | Heuristic::DetourTurns => {
            let mut den = vec![one.clone(), mo("+"), weight(dw, sub("detour", "ij"))];
            if f.heuristic == Heuristic::DetourTurns {
                den.extend(turn());
            }
            (over(den), Some(against("detour", "h")))
        }
        Heuristic::Field | Heuristic::FieldTurns => {
            let mut den = vec![one.clone(), mo("+"), sub("regret", "ij")];
            if f.heuristic == Heuristic::FieldTurns {
                den.extend(turn());
            }
            (over(den), Some(against("regret", "D")))
        }
    };
    // The turn term's own line: the step's turns less the fewest any allowed step has.
    let extra = |field: bool| {
        let mut parts = vec![sub("extra", "ij"), mo("="), sub("turn", "ij")];
        if field {
            parts.extend([mo("+"), call("Tn", &["j"])]);
        }
        parts.extend([
            mo("−"),
            el(
                "munder",
                vec![mi("min"), row(vec![mi("s"), mo("∈"), call("A", &["i"])])],
            ),
        ]);
        // The same terms for each allowed step s instead of j.
        if field {
            parts.extend([
                mo("("),
                sub("turn", "is"),
                mo("+"),
                call("Tn", &["s"]),
                mo(")"),
            ]);
        } else {
            parts.push(sub("turn", "is"));
        }
        block(vec![row(parts)])
    };
    let mut blocks = vec![choice, second];
    blocks.extend(definition.map(|d| block(vec![d])));
    match f.heuristic {
        Heuristic::DetourTurns => blocks.push(extra(false)),
        Heuristic::FieldTurns => blocks.push(extra(true)),
        _ => {}
    }
    blocks
}

/// Term `term` of [`Formula::terms`] (`tau_j`, `d(j, G)`, ...) in the notation of
/// [`formula`], or `None` for a name that is not a term.
pub fn term(term: &str) -> Option<Node> {
    let m = match term {
        "p(i->j)" => p_ij(),
        "tau_j" => sub("τ", "j"),
        "eta_ij" => sub("η", "ij"),
        "A(i)" => call("A", &["i"]),
        "d(j, G)" => call("d", &["j", "G"]),
        "G" => mi("G"),
        "theta_ij" => sub("θ", "ij"),
        "detour_ij" => sub("detour", "ij"),
        "c(i, j)" => call("c", &["i", "j"]),
        "h(j)" => call("h", &["j"]),
        "extra_ij" => sub("extra", "ij"),
        "turn_ij" => sub("turn", "ij"),
        "Tn(j)" => call("Tn", &["j"]),
        "regret_ij" => sub("regret", "ij"),
        "D(j)" => call("D", &["j"]),
        _ => return None,
    };
    Some(el("math", vec![m]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::explain;
    use crate::colony::params::Params;
    use crate::colony::Colony;
    use crate::grid::Grid;

    fn formula_of(params: Params) -> Formula {
        let c = Colony::new(Grid::new(6, 6).unwrap(), 0, 35, params).unwrap();
        explain::formula(&c)
    }

    /// Each form typesets as its formulas (the choice rule, `η`, and the term `η` is made
    /// of where there is one) with its values, and every term has a typeset form.
    #[test]
    fn every_form_typesets_with_its_values_and_terms() {
        let oracle = Params {
            field_heuristic: true,
            ..Params::default()
        };
        let paper = Params {
            detour_heuristic: false,
            ..Params::default()
        };
        for (params, has) in [
            (
                Params::classic(),
                vec!["<mn>7</mn>", "<mi>d</mi>", "η = 100 when j = G"],
            ),
            (
                Params::default(),
                vec!["<mn>0.25</mn>", "<mn>0.3</mn>", "detour"],
            ),
            (oracle, vec!["regret", "<mi>D</mi>", "Tn"]),
            (paper, vec!["<mn>45</mn>", "θ"]),
        ] {
            let f = formula_of(params);
            let blocks = formula(&f);
            // The distance forms have no term of their own; the detour and field forms
            // define theirs, and with turns `extra` too.
            let lines = match f.heuristic {
                Heuristic::Distance | Heuristic::DistanceTurns => 2,
                Heuristic::Detour | Heuristic::Field => 3,
                Heuristic::DetourTurns | Heuristic::FieldTurns => 4,
            };
            assert_eq!(blocks.len(), lines, "{:?}", f.heuristic);
            let m: String = blocks.iter().map(Node::markup).collect();
            assert!(
                blocks.iter().all(|b| matches!(b, Node::El("math", _))),
                "{m}"
            );
            assert!(m.contains("<mfrac>"), "{m}");
            for h in has {
                assert!(m.contains(h), "{h} not in {m}");
            }
            for (t, _) in &f.terms {
                assert!(term(t).is_some(), "term {t} has no typeset form");
            }
        }
        assert_eq!(term("tau_x"), None);
    }
}
