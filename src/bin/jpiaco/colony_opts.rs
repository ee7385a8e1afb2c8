//! The colony options of `path`, `compare` and `suite`, built at run time from the
//! parameter table of `jpiaco::params` (`Params::fields()`): one flag per parameter, its
//! default and allowed range read from there, so the CLI cannot drift from the library.

use clap::builder::{PossibleValue, PossibleValuesParser, StringValueParser, TypedValueParser};
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use jpiaco::params::{Value, SWITCHES};
use jpiaco::Params;

/// Parameters the subcommands take as their own flags (`--rule`, suite's `--rules`).
const NOT_COLONY_OPTIONS: &[&str] = &["rule"];

/// Flags that do not follow from their parameter's name (kept from the first CLI).
const RENAMED: &[(&str, &str)] = &[("iterations", "iters")];

const OPTIONS_HEADING: &str = "Colony options";
const SWITCHES_HEADING: &str = "Colony switches (compare and suite set them per row)";

/// The flag of a parameter: `etaGoal` is `--eta-goal`.
fn flag_of(field: &str) -> String {
    if let Some((_, flag)) = RENAMED.iter().find(|(f, _)| *f == field) {
        return format!("--{flag}");
    }
    let mut flag = String::from("--");
    for c in field.chars() {
        if c.is_ascii_uppercase() {
            flag.push('-');
        }
        flag.push(c.to_ascii_lowercase());
    }
    flag
}

/// Every parameter that has a colony flag, with its default.
fn colony_fields() -> impl Iterator<Item = (&'static str, Value)> {
    Params::default()
        .fields()
        .into_iter()
        .filter(|(f, _)| !NOT_COLONY_OPTIONS.contains(f))
}

/// What a parameter means, for the help (from the doc comments of `Params`). A parameter
/// added to `params.rs` gets its flag anyway, with no words until it is added here.
fn describe(field: &str) -> &'static str {
    match field {
        "ants" => "Ants per iteration (m)",
        "alpha" => "Pheromone exponent",
        "beta" => "Heuristic exponent",
        "rho" => "Evaporation rate",
        "q" => "Deposit constant Q",
        "iterations" => "Iterations of a run (K; also the length of the Pau schedule)",
        "tau0" => "Uniform initial pheromone of the classic colony",
        "etaGoal" => "Heuristic value of a step onto the goal",
        "deadEnd" => "What an ant with no allowed neighbour does",
        "maxSteps" => "Moves (forward and back) before an ant gives up; unset: a multiple of the optimal path's steps, grown until an ant arrives",
        "maxBacktracks" => "Back-steps before a backtracking ant gives up; unset: no bound of its own",
        "seed" => "Seed of the run's random stream (compare and suite run seeds 1..=--seeds)",
        "jpsSeed" => "Improvement 1: JPS seeding of the initial pheromone",
        "gau" => "Seed cells get this many times the base pheromone",
        "seedMode" => "Which cells JPS seeding raises",
        "turnHeuristic" => "Improvement 2: turn-aware heuristic",
        "turnWeight" => "Weight of one 45-degree turn, in cells of distance",
        "rewardPunish" => "Improvement 3: adaptive reward and punishment",
        "pauMax" => "Reward/punishment factor Pau in the first iteration",
        "pauMin" => "Pau in the last iteration",
        "maxMin" => "Improvement 4: Max-Min pheromone bounds",
        "fieldHeuristic" => "The heuristic reads the exact distance-to-goal field",
        "seedFewestTurns" => "Seed the optimal path with the fewest turns, not JPS's path",
        "turnTieBreak" => "An equally short path with fewer turns replaces the best",
        "eliteDeposit" => "Only the iteration's best ant and the best so far deposit",
        _ => "",
    }
}

/// What `jpiaco::params` accepts for `field`, in its own words ("a number in [0, 20]").
/// Each range is stated once, in the validation, so the help asks the validation: the
/// message for a value below every range (a number) or no word at all (a word).
fn accepted(field: &str, default: &Value) -> String {
    let probe = match default {
        Value::Str(_) => Value::Str(String::new()),
        _ => Value::Num(-f64::MAX),
    };
    let Err(e) = Params::default().with_fields([(field, probe)]) else {
        return String::from("any number");
    };
    let what = e.message.strip_prefix("must be ").unwrap_or(&e.message);
    what.split_once(", got")
        .map_or(what, |(w, _)| w)
        .to_string()
}

fn show_default(v: &Value) -> String {
    match v {
        Value::Num(x) => x.to_string(),
        Value::Str(s) => s.clone(),
        Value::Bool(b) => (if *b { "on" } else { "off" }).to_string(),
        Value::Null => "unset".to_string(),
    }
}

/// The clap argument of one parameter. No clap default: an option not given leaves the
/// subcommand's base parameters alone (`path --algo aco` starts with every switch off).
fn arg(field: &'static str, default: &Value) -> Arg {
    let flag = flag_of(field);
    let long = flag.trim_start_matches('-').to_string();
    let arg = Arg::new(field)
        .long(long.clone())
        .action(ArgAction::Set)
        .value_name(long.to_uppercase().replace('-', "_"));
    let about = describe(field);
    let shown = show_default(default);
    let arg = arg.help_heading(if SWITCHES.contains(&field) {
        SWITCHES_HEADING
    } else {
        OPTIONS_HEADING
    });
    match default {
        Value::Bool(_) => arg
            .value_name("on|off")
            .hide_possible_values(true)
            .help(format!("{about} [default: {shown}]"))
            .value_parser(
                PossibleValuesParser::new([
                    PossibleValue::new("on"),
                    PossibleValue::new("off"),
                    PossibleValue::new("true").hide(true),
                    PossibleValue::new("false").hide(true),
                ])
                .map(|s| Value::Bool(s == "on" || s == "true")),
            ),
        Value::Str(_) => arg
            .help(format!(
                "{about}: {} [default: {shown}]",
                accepted(field, default)
            ))
            .value_parser(StringValueParser::new().map(Value::Str)),
        Value::Num(_) | Value::Null => arg
            .allow_negative_numbers(true)
            .help(format!(
                "{about}; {} [default: {shown}]",
                accepted(field, default)
            ))
            .value_parser(|s: &str| s.parse::<f64>().map(Value::Num)),
    }
}

/// The colony options given on the command line, applied on top of a subcommand's base
/// parameters by `params`.
#[derive(Clone, Debug, Default)]
pub struct ColonyArgs {
    given: Vec<(&'static str, Value)>,
}

impl ColonyArgs {
    /// `base` with the rule and every given option set, checked by `Params::validate`.
    pub fn params(&self, base: Params, rule: jpiaco::Rule) -> Result<Params, String> {
        let mut p = Params { rule, ..base };
        for (field, value) in &self.given {
            p.set_field(field, value)
                .map_err(|e| format!("{}: {}", flag_of(field), e.message))?;
        }
        p.validate()
            .map_err(|e| format!("{} ({}): {}", flag_of(e.field), e.field, e.message))?;
        Ok(p)
    }
}

impl FromArgMatches for ColonyArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut args = ColonyArgs::default();
        args.update_from_arg_matches(m)?;
        Ok(args)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for (field, _) in colony_fields() {
            if let Some(v) = m.get_one::<Value>(field) {
                self.given.retain(|(f, _)| *f != field);
                self.given.push((field, v.clone()));
            }
        }
        Ok(())
    }
}

impl Args for ColonyArgs {
    fn augment_args(cmd: Command) -> Command {
        cmd.args(colony_fields().map(|(field, default)| arg(field, &default)))
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}
