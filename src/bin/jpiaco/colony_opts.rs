//! The colony options of `path`, `compare` and `suite`, built from the parameter table.
//!
//! Built at run time from `jpiaco::colony::params::PARAMS`: one flag per parameter, its
//! default and allowed range read from there, so the CLI cannot drift from the library.

use clap::builder::{PossibleValue, PossibleValuesParser, StringValueParser, TypedValueParser};
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use jpiaco::colony::params::{spec_of, Kind, Value};
use jpiaco::Params;

/// Parameters the subcommands take as their own flags (`--rule`, suite's `--rules`).
const NOT_COLONY_OPTIONS: &[&str] = &["rule"];

const OPTIONS_HEADING: &str = "Colony options";
const SWITCHES_HEADING: &str =
    "Colony switches (compare and suite set them per row; compare's custom variant takes them)";

/// The flag of a parameter, from its `Spec`: `etaGoal` is `--eta-goal`.
fn flag_of(field: &str) -> String {
    format!("--{}", spec_of(field).map_or(field, |s| s.flag))
}

/// Every parameter that has a colony flag, with its default.
fn colony_fields() -> impl Iterator<Item = (&'static str, Value)> {
    Params::default()
        .fields()
        .into_iter()
        .filter(|(f, _)| !NOT_COLONY_OPTIONS.contains(f))
}

/// A meaning from the table as the first words of a help line.
fn capitalized(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or_else(String::new, |f| f.to_uppercase().chain(c).collect())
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
    let spec = spec_of(field).expect("every field has a spec");
    let about = capitalized(spec.meaning);
    let shown = show_default(default);
    let arg = arg.help_heading(if spec.kind == Kind::Switch {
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
                spec.kind.allowed()
            ))
            .value_parser(StringValueParser::new().map(Value::Str)),
        Value::Num(_) | Value::Null if field == SEED_FIELD => arg
            .allow_negative_numbers(true)
            .help(format!(
                "{about}; {}, or \"{RANDOM_SEED}\" for a fresh one (printed on stderr) [default: {shown}]",
                spec.kind.allowed()
            ))
            .value_parser(seed_value),
        Value::Num(_) | Value::Null => arg
            .allow_negative_numbers(true)
            .help(format!(
                "{about}; {} [default: {shown}]",
                spec.kind.allowed()
            ))
            .value_parser(|s: &str| s.parse::<f64>().map(Value::Num)),
    }
}

/// The parameter `--seed random` draws for.
const SEED_FIELD: &str = "seed";
const RANDOM_SEED: &str = "random";

/// A seed as given, or a fresh one from the system for `random` (said on stderr, so the
/// run can be repeated with `--seed N`).
fn seed_value(s: &str) -> Result<Value, String> {
    if s != RANDOM_SEED {
        return s
            .parse::<f64>()
            .map(Value::Num)
            .map_err(|e| format!("{e} (a seed is an integer or \"{RANDOM_SEED}\")"));
    }
    let seed = jpiaco::rng::fresh_seed()?;
    eprintln!("jpiaco: --seed {RANDOM_SEED} drew {seed}");
    Ok(Value::Num(seed as f64))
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

    /// The options given, by parameter name, in the order given.
    pub fn given(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.given.iter().map(|(f, _)| *f)
    }

    /// These options without the one for parameter `field`.
    pub fn without(&self, field: &str) -> ColonyArgs {
        ColonyArgs {
            given: self
                .given
                .iter()
                .filter(|(f, _)| *f != field)
                .cloned()
                .collect(),
        }
    }

    /// The flag of parameter `field` (`jpsSeed` is `--jps-seed`).
    pub fn flag(field: &str) -> String {
        flag_of(field)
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
