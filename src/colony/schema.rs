//! The parameter table's vocabulary: a value from outside, the kinds of values a parameter
//! takes, where it belongs in a form, and how a field's type reads and writes a value.

use std::fmt;

use crate::grid::Rule;

/// A parameter value as it comes from outside (JavaScript, a link): the one place that
/// maps the user-facing names (`ants`, `turnWeight`, ...) onto the struct.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number; integer fields take it only when it is whole.
    Num(f64),
    /// A word (`rule`, `deadEnd`, `seedMode`).
    Str(String),
    /// A switch.
    Bool(bool),
    /// Unset: an auto field (`maxSteps`, `maxBacktracks`) picks its value by rule.
    Null,
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Num(v) => write!(f, "{v}"),
            Value::Str(s) => write!(f, "{s:?}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Null => f.write_str("null"),
        }
    }
}

/// Where a parameter belongs, for grouping it in a form: the colony's own settings, what
/// only JPIACO reads (the switches and their settings), and the limits of a walk or a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Settings every colony reads (ants, exponents, evaporation, ...).
    Colony,
    /// The JPIACO switches and the settings only they read.
    Jpiaco,
    /// Limits of a walk or a run (iterations, move budget, seed).
    Limits,
}

impl Group {
    /// The group's name in `Planner.paramSchema()`, which the page's form groups by.
    pub fn name(self) -> &'static str {
        match self {
            Group::Colony => "colony",
            Group::Jpiaco => "jpiaco",
            Group::Limits => "limits",
        }
    }
}

/// The values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// An integer in `lo..=hi`; with `auto`, also unset (`null`: a documented rule picks it).
    Int {
        /// Smallest value.
        lo: u64,
        /// Largest value.
        hi: u64,
        /// Whether `null` (auto) is allowed too.
        auto: bool,
    },
    /// A finite number from `lo` to `hi`; `open_lo` / `open_hi` leave that end out.
    Real {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
        /// Whether `lo` itself is left out.
        open_lo: bool,
        /// Whether `hi` itself is left out.
        open_hi: bool,
    },
    /// One of these words.
    Choice(&'static [&'static str]),
    /// On or off: a switch that makes JPIACO of the classic colony (the classic board has
    /// every switch off).
    Switch,
}

impl Kind {
    /// What the kind allows, in words: "an integer in 1..=10000", "a number in (0, 1)".
    pub fn allowed(&self) -> String {
        match *self {
            Kind::Int { lo, hi, auto } => {
                let unset = if auto { ", or unset (auto)" } else { "" };
                format!("an integer in {lo}..={hi}{unset}")
            }
            Kind::Real {
                lo,
                hi,
                open_lo,
                open_hi,
            } => format!(
                "a number in {}{lo}, {hi}{}",
                if open_lo { '(' } else { '[' },
                if open_hi { ')' } else { ']' }
            ),
            Kind::Choice(words) => one_of(words),
            Kind::Switch => "true or false".into(),
        }
    }

    /// Whether `v` is a value of this kind (words are checked by their own parsers).
    pub(crate) fn admits(&self, v: &Value) -> bool {
        match (*self, v) {
            (Kind::Int { auto: true, .. }, Value::Null) => true,
            (Kind::Int { lo, hi, .. }, Value::Num(x)) => {
                x.is_finite() && x.fract() == 0.0 && *x >= lo as f64 && *x <= hi as f64
            }
            (
                Kind::Real {
                    lo,
                    hi,
                    open_lo,
                    open_hi,
                },
                Value::Num(x),
            ) => {
                x.is_finite()
                    && (if open_lo { *x > lo } else { *x >= lo })
                    && (if open_hi { *x < hi } else { *x <= hi })
            }
            (Kind::Choice(_), Value::Str(_)) | (Kind::Switch, Value::Bool(_)) => true,
            _ => false,
        }
    }
}

/// One parameter: its names, what it takes, where it belongs and what it means. `PARAMS`
/// lists them all; the setters by name, the CLI's flags, the page's form
/// (`Planner.paramSchema()`) and the table in docs/algorithm.md all come from it.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// The name in `setParams`, links and JSON.
    pub name: &'static str,
    /// The CLI flag, without `--`.
    pub flag: &'static str,
    /// A short label for a form.
    pub label: &'static str,
    /// Where a form groups it.
    pub group: Group,
    /// The values it takes, checked by the setters.
    pub kind: Kind,
    /// One line on what it does.
    pub meaning: &'static str,
}

pub(crate) const fn int(lo: u64, hi: u64) -> Kind {
    Kind::Int {
        lo,
        hi,
        auto: false,
    }
}

pub(crate) const fn real(lo: f64, hi: f64, open_lo: bool, open_hi: bool) -> Kind {
    Kind::Real {
        lo,
        hi,
        open_lo,
        open_hi,
    }
}

/// Integer bounds of the auto fields: unset (`null`) lets a rule pick the value.
pub(crate) const fn auto(lo: u64) -> Kind {
    Kind::Int {
        lo,
        hi: u32::MAX as u64,
        auto: true,
    }
}

/// `words` quoted, as a choice among them: `"a" or "b"`; `"a", "b", "c" or "d"`.
pub(crate) fn one_of(words: &[&str]) -> String {
    let quoted: Vec<String> = words.iter().map(|w| format!("{w:?}")).collect();
    match quoted.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => quoted.concat(),
    }
}

/// A field's type as the table reads and writes it: a value that its `Kind` admits (the
/// setters check that first) becomes the field, and the field becomes a value again.
pub(crate) trait FieldValue: Sized {
    /// The field from `v` (already admitted by its kind); the error is a word's own.
    fn read(v: &Value) -> Result<Self, String>;
    /// The field as a value.
    fn value(&self) -> Value;
}

/// The number an admitted value holds (NaN for any other value: never read).
fn num(v: &Value) -> f64 {
    match v {
        Value::Num(x) => *x,
        _ => f64::NAN,
    }
}

/// The word an admitted value holds (empty for any other value: its parser rejects it).
pub(crate) fn word(v: &Value) -> &str {
    match v {
        Value::Str(s) => s.as_str(),
        _ => "",
    }
}

impl FieldValue for f64 {
    fn read(v: &Value) -> Result<f64, String> {
        Ok(num(v))
    }
    fn value(&self) -> Value {
        Value::Num(*self)
    }
}

impl FieldValue for u32 {
    fn read(v: &Value) -> Result<u32, String> {
        Ok(num(v) as u32)
    }
    fn value(&self) -> Value {
        Value::Num(*self as f64)
    }
}

impl FieldValue for u64 {
    fn read(v: &Value) -> Result<u64, String> {
        Ok(num(v) as u64)
    }
    fn value(&self) -> Value {
        Value::Num(*self as f64)
    }
}

/// An auto field: unset (`null`) lets a rule pick the value.
impl FieldValue for Option<u32> {
    fn read(v: &Value) -> Result<Option<u32>, String> {
        Ok((!matches!(v, Value::Null)).then_some(num(v) as u32))
    }
    fn value(&self) -> Value {
        self.map_or(Value::Null, |v| Value::Num(v as f64))
    }
}

impl FieldValue for bool {
    fn read(v: &Value) -> Result<bool, String> {
        Ok(matches!(v, Value::Bool(true)))
    }
    fn value(&self) -> Value {
        Value::Bool(*self)
    }
}

impl FieldValue for Rule {
    fn read(v: &Value) -> Result<Rule, String> {
        Rule::parse(word(v))
    }
    fn value(&self) -> Value {
        Value::Str(self.name().into())
    }
}
