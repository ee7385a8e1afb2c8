//! The choice rule of [`crate::colony::explain::formula`] typeset: MathML Core, which browsers lay out
//! themselves (no script, no font files), with the colony's values filled in, and each term
//! of [`Formula::terms`] in the same notation, so the page's "where" list reads
//! like the formula above it. The ASCII `text` stays for the CLI and for scripts.
//!
//! Everything typeset here is the product's own text and numbers (no user input), so the
//! markup is written, not escaped.

use crate::colony::explain::{Formula, Heuristic};

fn mi(s: &str) -> String {
    format!("<mi>{s}</mi>")
}

fn mn(v: f64) -> String {
    format!("<mn>{v}</mn>")
}

fn mo(s: &str) -> String {
    format!("<mo>{s}</mo>")
}

fn row(parts: &[String]) -> String {
    format!("<mrow>{}</mrow>", parts.concat())
}

fn sub(base: &str, index: &str) -> String {
    format!("<msub>{}{}</msub>", mi(base), indices(index))
}

fn subsup(base: &str, index: &str, power: f64) -> String {
    format!(
        "<msubsup>{}{}{}</msubsup>",
        mi(base),
        indices(index),
        mn(power)
    )
}

/// `ij` as two identifiers (one `<mi>ij</mi>` would be set upright, as a function name).
fn indices(index: &str) -> String {
    row(&index
        .chars()
        .map(|c| mi(&c.to_string()))
        .collect::<Vec<_>>())
}

fn frac(num: String, den: String) -> String {
    format!("<mfrac>{num}{den}</mfrac>")
}

/// `name(args)`: a function of cells, `d(j, G)`.
fn call(name: &str, args: &[&str]) -> String {
    let mut parts = vec![mi(name), mo("(")];
    for (k, a) in args.iter().enumerate() {
        if k > 0 {
            parts.push(mo(","));
        }
        parts.push(mi(a));
    }
    parts.push(mo(")"));
    row(&parts)
}

fn text(s: &str) -> String {
    format!("<mtext>{s}</mtext>")
}

fn block(parts: &[String]) -> String {
    format!("<math display=\"block\">{}</math>", row(parts))
}

/// `p(i → j)`.
fn p_ij() -> String {
    row(&[mi("p"), mo("("), mi("i"), mo("→"), mi("j"), mo(")")])
}

/// The detour or the regret of a step against a distance `h` (`c(i, j) + h(j) − h(i)`).
fn against(name: &str, h: &str) -> String {
    row(&[
        sub(name, "ij"),
        mo("="),
        call("c", &["i", "j"]),
        mo("+"),
        call(h, &["j"]),
        mo("−"),
        call(h, &["i"]),
    ])
}

/// The formulas of `f`, one `<math display="block">` each: the choice rule, then `η`.
pub fn formula(f: &Formula) -> String {
    let (a, b, w, dw) = (f.alpha, f.beta, f.turn_weight, f.detour_weight);
    let weight = |v: f64, term: String| row(&[mn(v), mo("·"), term]);
    let choice = block(&[
        p_ij(),
        mo("="),
        frac(
            row(&[subsup("τ", "j", a), subsup("η", "ij", b)]),
            row(&[
                format!(
                    "<munder>{}{}</munder>",
                    mo("∑"),
                    row(&[mi("s"), mo("∈"), call("A", &["i"])])
                ),
                subsup("τ", "s", a),
                subsup("η", "is", b),
            ]),
        ),
    ]);
    let eta = sub("η", "ij");
    let one = mn(1.0);
    let goal = text(&format!("  (η = {} when j = G)", f.eta_goal));
    let theta = frac(sub("θ", "ij"), row(&[mn(45.0), mo("°")]));
    let second = match f.heuristic {
        Heuristic::Distance => block(&[eta, mo("="), frac(one, call("d", &["j", "G"])), goal]),
        Heuristic::DistanceTurns => block(&[
            eta,
            mo("="),
            frac(
                one,
                row(&[call("d", &["j", "G"]), mo("+"), weight(w, theta)]),
            ),
            goal,
        ]),
        Heuristic::Detour => block(&[
            eta,
            mo("="),
            frac(
                one.clone(),
                row(&[one, mo("+"), weight(dw, sub("detour", "ij"))]),
            ),
            mo(","),
            against("detour", "h"),
        ]),
        Heuristic::DetourTurns => block(&[
            eta,
            mo("="),
            frac(
                one.clone(),
                row(&[
                    one,
                    mo("+"),
                    weight(dw, sub("detour", "ij")),
                    mo("+"),
                    weight(w, sub("extra", "ij")),
                ]),
            ),
            mo(","),
            against("detour", "h"),
        ]),
        Heuristic::Field => block(&[
            eta,
            mo("="),
            frac(one.clone(), row(&[one, mo("+"), sub("regret", "ij")])),
            mo(","),
            against("regret", "D"),
        ]),
        Heuristic::FieldTurns => block(&[
            eta,
            mo("="),
            frac(
                one.clone(),
                row(&[
                    one,
                    mo("+"),
                    sub("regret", "ij"),
                    mo("+"),
                    weight(w, sub("extra", "ij")),
                ]),
            ),
            mo(","),
            against("regret", "D"),
        ]),
    };
    choice + &second
}

/// Term `term` of [`Formula::terms`] (`tau_j`, `d(j, G)`, ...) in the notation of
/// [`formula`], or `None` for a name that is not a term.
pub fn term(term: &str) -> Option<String> {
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
        "regret_ij" => sub("regret", "ij"),
        "D(j)" => call("D", &["j"]),
        _ => return None,
    };
    Some(format!("<math>{m}</math>"))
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

    /// Each form typesets with its values, its tags balanced, and every term of the formula
    /// has a typeset form.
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
            (oracle, vec!["regret", "<mi>D</mi>"]),
            (paper, vec!["<mn>45</mn>", "θ"]),
        ] {
            let f = formula_of(params);
            let m = formula(&f);
            assert_eq!(m.matches("<math display=\"block\">").count(), 2, "{m}");
            for h in has {
                assert!(m.contains(h), "{h} not in {m}");
            }
            for tag in ["math", "mrow", "mfrac", "msub", "msubsup", "munder"] {
                let open =
                    m.matches(&format!("<{tag}>")).count() + m.matches(&format!("<{tag} ")).count();
                assert_eq!(
                    open,
                    m.matches(&format!("</{tag}>")).count(),
                    "<{tag}> in {m}"
                );
            }
            for (t, _) in &f.terms {
                assert!(term(t).is_some(), "term {t} has no typeset form");
            }
        }
        assert_eq!(term("tau_x"), None);
    }
}
