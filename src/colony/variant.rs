//! The colonies side by side: a named parameter set, and the one rule for which board runs
//! which colony.

use crate::colony::params::{
    spec_of, switches, Group, Params, SeedMode, Value, MMAS_UPDATE, PAPER_SWITCHES,
    PAPER_TURN_WEIGHT,
};

/// A row of the comparison: a named variant of the parameters.
#[derive(Clone, Debug)]
pub struct Variant {
    /// The row's label in the report (`aco`, `jpiaco`, `jpiaco_no_field`, ...).
    pub name: &'static str,
    /// The parameters every seed of the row runs with (the seed itself is replaced).
    pub params: Params,
}

/// The two colonies every side-by-side comparison runs (the page's two boards, `jpiaco
/// dynamic`, the quality suite), in the order they are shown: the classic colony (`aco`,
/// every switch off) and JPIACO (`jpiaco`) with `base`'s switches as set. The one place
/// that says which board runs which colony.
pub fn comparison(base: &Params) -> [Variant; 2] {
    [
        Variant {
            name: "aco",
            params: base.with_switches(false),
        },
        Variant {
            name: "jpiaco",
            params: base.clone(),
        },
    ]
}

/// The paper's form of JPIACO on `base`'s shared settings: its four improvements
/// ([`PAPER_SWITCHES`]) as `base` has them, Max-Min with the Max-Min ant system's update
/// ([`MMAS_UPDATE`]), every change of ours off, jump-point seeding, and the turn weight of
/// the paper's tuning (the Euclidean heuristic's).
pub fn paper_form(base: &Params) -> Params {
    let mut p = base.clone();
    for name in switches().filter(|s| !PAPER_SWITCHES.contains(s)) {
        let on = name == MMAS_UPDATE && base.max_min;
        p.set_field(name, &Value::Bool(on))
            .expect("every switch is a boolean parameter");
    }
    Params {
        seed_mode: SeedMode::JumpPoints,
        turn_weight: PAPER_TURN_WEIGHT,
        ..p
    }
}

/// JPIACO reading the exact distance-to-goal field (`fieldHeuristic`) on `base`: the
/// heuristic then knows the walls and hands the colony the answer, a reference to compare
/// with, not JPIACO.
pub fn oracle(base: &Params) -> Params {
    Params {
        field_heuristic: true,
        ..base.clone()
    }
}

/// The switch sets a user picks by name (the page's presets, a lesson's steps): the
/// classic colony, the paper's JPIACO, JPIACO as the defaults set it, and the oracle.
/// Each keeps `base`'s shared settings (ants, iterations, rule, seed); only what makes
/// the colony what it is changes.
pub const PRESETS: [Preset; 4] = [
    Preset {
        name: "classic",
        short: "Classic",
        label: "Classic ACO (every improvement off)",
    },
    Preset {
        name: "paper",
        short: "Paper's JPIACO",
        label: "The paper's JPIACO (its four improvements)",
    },
    Preset {
        name: "jpiaco",
        short: "JPIACO (default)",
        label: "JPIACO (the defaults)",
    },
    Preset {
        name: "oracle",
        short: "Oracle",
        label: "Oracle (reads the exact cost-to-go: a reference, not JPIACO)",
    },
];

/// A switch preset's names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Preset {
    /// The name a lesson and `presetParams` take.
    pub name: &'static str,
    /// A button's text.
    pub short: &'static str,
    /// What it is, in words.
    pub label: &'static str,
}

/// The parameters of preset `name` ([`PRESETS`]) on `base`'s shared settings, or `None`
/// for a name that is not one.
pub fn preset(name: &str, base: &Params) -> Option<Params> {
    let defaults = base.with_defaults_of(Group::Jpiaco);
    Some(match name {
        "classic" => defaults.with_switches(false),
        "paper" => paper_form(&defaults),
        "jpiaco" => defaults,
        "oracle" => oracle(&defaults),
        _ => return None,
    })
}

/// A colony's name for a board's title, a chart's legend or a variant's row, by how it
/// differs from the defaults: the preset whose switches and switch settings it has ("Classic
/// ACO", "Paper's JPIACO", "JPIACO"), else the preset it differs least from with each such
/// setting it changes ("JPIACO, JPS seeding off"; "Classic ACO, JPS seeding on": ties go to
/// the first in [`PRESETS`]), then each colony setting that is not the defaults' ("...,
/// beta 2"), all in the parameter table's order. The limits of a run (iterations, seed,
/// move budget) are not part of the name.
pub fn describe(p: &Params) -> String {
    let defaults = Params::default();
    let group_of = |name: &str| spec_of(name).map(|s| s.group);
    // The JPIACO-group fields in which `q` differs from `p`.
    let differences = |q: &Params| -> Vec<&'static str> {
        p.fields()
            .into_iter()
            .zip(q.fields())
            .filter(|((n, x), (_, y))| x != y && group_of(n) == Some(Group::Jpiaco))
            .map(|((n, _), _)| n)
            .collect()
    };
    let (base, changed) = if p.is_classic() {
        ("classic", Vec::new())
    } else {
        PRESETS
            .iter()
            .filter_map(|k| preset(k.name, p).map(|q| (k.name, differences(&q))))
            .min_by_key(|(_, d)| d.len())
            .expect("there are presets")
    };
    let mut parts = vec![match base {
        "classic" => "Classic ACO".to_string(),
        "jpiaco" => "JPIACO".to_string(),
        name => PRESETS
            .iter()
            .find(|k| k.name == name)
            .map_or(name, |k| k.short)
            .to_string(),
    }];
    for ((name, v), (_, d)) in p.fields().into_iter().zip(defaults.fields()) {
        let Some(spec) = spec_of(name) else { continue };
        let counts = match spec.group {
            Group::Colony => v != d,
            Group::Jpiaco => changed.contains(&name),
            Group::Limits => false,
        };
        if counts {
            parts.push(setting(spec.label, &v));
        }
    }
    parts.join(", ")
}

/// A setting in the words of [`describe`] and [`change`]: `JPS seeding off`, `beta 2`.
fn setting(label: &str, v: &Value) -> String {
    match v {
        Value::Bool(on) => format!("{label} {}", if *on { "on" } else { "off" }),
        Value::Num(x) => format!("{label} {x}"),
        Value::Str(w) => format!("{label} {w}"),
        Value::Null => format!("{label} auto"),
    }
}

/// What changed from parameters `from` to `to`, in [`describe`]'s words: each setting of
/// `to` that differs from `from` (`"JPS seeding off"`, `"beta 2, seed 5"`), the limits of
/// a run included (they change its curve); empty when they are the same. The chart's
/// label for the previous run's curves.
pub fn change(from: &Params, to: &Params) -> String {
    let mut parts = Vec::new();
    for ((name, was), (_, now)) in from.fields().into_iter().zip(to.fields()) {
        if was != now {
            parts.push(setting(spec_of(name).map_or(name, |s| s.label), &now));
        }
    }
    parts.join(", ")
}

/// The variant that is no preset: the parameters as given (the page's current settings,
/// `jpiaco compare`'s flags), named by [`describe`]. It is listed after the presets.
pub const CUSTOM: &str = "custom";

/// The names a variants view or `compare --variants` takes: the presets' ([`PRESETS`]),
/// then [`CUSTOM`].
pub fn variant_names() -> impl Iterator<Item = &'static str> {
    PRESETS.iter().map(|p| p.name).chain([CUSTOM])
}

/// The variants named in `names` on `base` (the variants view's boards, `compare
/// --variants`), in [`variant_names`] order: each preset named by its preset, and
/// [`CUSTOM`], `base` itself. An unknown or repeated name, or none at all, is refused with
/// the names there are.
pub fn preset_variants<S: AsRef<str>>(names: &[S], base: &Params) -> Result<Vec<Variant>, String> {
    let known = || variant_names().collect::<Vec<_>>().join(", ");
    if names.is_empty() {
        return Err(format!("name at least one variant of {}", known()));
    }
    let all: Vec<&'static str> = variant_names().collect();
    let mut chosen = vec![false; all.len()];
    for n in names {
        let n = n.as_ref();
        let Some(i) = all.iter().position(|&p| p == n) else {
            return Err(format!("no preset \"{n}\"; the variants are {}", known()));
        };
        if std::mem::replace(&mut chosen[i], true) {
            return Err(format!("variant \"{n}\" is named twice"));
        }
    }
    Ok(all
        .into_iter()
        .zip(chosen)
        .filter(|(_, on)| *on)
        .map(|(name, _)| Variant {
            name,
            params: if name == CUSTOM {
                base.clone()
            } else {
                preset(name, base).expect("a preset of PRESETS")
            },
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_set_the_colony_and_keep_the_shared_settings() {
        let base = Params {
            ants: 7,
            seed: 9,
            turn_weight: 3.0,
            ..Params::classic()
        };
        let got = |name| preset(name, &base).unwrap();
        assert!(got("classic").is_classic());
        assert_eq!(got("jpiaco").switches_on(), Params::default().switches_on());
        assert_eq!(got("jpiaco").turn_weight, Params::default().turn_weight);
        assert_eq!(got("paper"), paper_form(&got("jpiaco")));
        assert!(got("oracle").field_heuristic && !got("jpiaco").field_heuristic);
        for name in PRESETS.map(|p| p.name) {
            let p = got(name);
            p.validate().unwrap();
            assert_eq!((p.ants, p.seed, p.rule), (7, 9, base.rule), "{name}");
        }
        assert!(preset("nope", &base).is_none());
    }

    #[test]
    fn preset_variants_come_in_preset_order_and_refuse_bad_names() {
        let base = Params::default();
        let v = preset_variants(&["oracle", "classic"], &base).unwrap();
        let names: Vec<_> = v.iter().map(|v| v.name).collect();
        assert_eq!(names, ["classic", "oracle"]);
        assert!(v[0].params.is_classic());
        assert_eq!(v[1].params, preset("oracle", &base).unwrap());
        let none: [&str; 0] = [];
        for (bad, says) in [
            (&["pso"][..], "no preset \"pso\""),
            (&["paper", "paper"][..], "named twice"),
            (&none[..], "at least one"),
        ] {
            let e = preset_variants(bad, &base).unwrap_err();
            assert!(e.contains(says), "{e}");
        }
    }

    #[test]
    fn a_colony_is_named_by_how_it_differs_from_the_defaults() {
        let d = Params::default();
        assert_eq!(describe(&d), "JPIACO");
        assert_eq!(
            describe(&Params {
                seed: 5,
                iterations: 7,
                ..d.clone()
            }),
            "JPIACO"
        );
        assert_eq!(describe(&d.with_switches(false)), "Classic ACO");
        assert_eq!(describe(&preset("paper", &d).unwrap()), "Paper's JPIACO");
        assert_eq!(describe(&preset("oracle", &d).unwrap()), "Oracle");
        let no_seed = Params {
            jps_seed: false,
            ..d.clone()
        };
        assert_eq!(describe(&no_seed), "JPIACO, JPS seeding off");
        let beta = Params {
            beta: 2.0,
            ..d.with_switches(false)
        };
        assert_eq!(describe(&beta), "Classic ACO, beta 2");
        let both = Params {
            beta: 2.0,
            turn_weight: 1.0,
            ..d
        };
        assert_eq!(describe(&both), "JPIACO, beta 2, turn weight 1");
        let seeded_classic = Params {
            jps_seed: true,
            ..d.with_switches(false)
        };
        assert_eq!(describe(&seeded_classic), "Classic ACO, JPS seeding on");
    }

    #[test]
    fn a_change_names_the_settings_of_the_second_that_differ() {
        let d = Params::default();
        assert_eq!(change(&d, &d), "");
        let off = Params {
            jps_seed: false,
            ..d.clone()
        };
        assert_eq!(change(&d, &off), "JPS seeding off");
        assert_eq!(change(&off, &d), "JPS seeding on");
        let more = Params {
            beta: 2.0,
            seed: 5,
            ..off.clone()
        };
        assert_eq!(change(&off, &more), "beta 2, seed 5");
    }

    #[test]
    fn the_custom_variant_is_the_base_after_the_presets() {
        let base = Params {
            jps_seed: false,
            beta: 2.0,
            ..Params::default()
        };
        let v = preset_variants(&[CUSTOM, "jpiaco"], &base).unwrap();
        let names: Vec<_> = v.iter().map(|v| v.name).collect();
        assert_eq!(names, ["jpiaco", CUSTOM]);
        assert_eq!(v[1].params, base);
        assert!(v[0].params.jps_seed, "a preset sets its own switches");
        assert_eq!(describe(&v[1].params), "JPIACO, beta 2, JPS seeding off");
        let e = preset_variants(&["custom", "custom"], &base).unwrap_err();
        assert!(e.contains("named twice"), "{e}");
        let e = preset_variants(&["mine"], &base).unwrap_err();
        assert!(e.ends_with("classic, paper, jpiaco, oracle, custom"), "{e}");
    }
}
