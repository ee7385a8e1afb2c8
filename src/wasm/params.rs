//! Parameters and boards: the colonies' parameters and presets, and the boards run.
//!
//! Setting and describing parameters and switch presets, and choosing the boards a
//! planner runs.

use js_sys::{Array, Object};
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, describe, str_arg, throw};
use super::objects::{js_value, params_object, set};
use super::Planner;
use crate::colony::params::{Kind, ParamError, Value};
use crate::session::Boards;

#[wasm_bindgen]
impl Planner {
    /// Runs the variants named in `names` side by side (the page's variants view): switch
    /// presets, and `"custom"`, the parameters as set (named by `describeParams`). One board
    /// each, named by its variant and shown in the order of `switchPresets()` then
    /// `"custom"`, all on this map with the current shared settings; a change drops the
    /// run. Throws (`field` `"boards"`), changing nothing, on a name that is not a variant,
    /// a repeated one or none.
    #[wasm_bindgen(js_name = setVariants)]
    pub fn set_variants(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "VariantName[]")] names: JsValue,
    ) -> Result<(), JsValue> {
        let list: Vec<String> = match names.dyn_ref::<Array>() {
            Some(a) => a
                .iter()
                .map(|v| str_arg(&v, "boards"))
                .collect::<Result<_, _>>()?,
            None => {
                return Err(bad_arg(
                    "boards",
                    format!(
                        "boards must be an array of variant names, got {}",
                        describe(&names)
                    ),
                ))
            }
        };
        self.s.set_boards(Boards::presets(&list).map_err(throw)?);
        Ok(())
    }

    /// The boards' names, in the order `stepBoards()` reports them.
    #[wasm_bindgen(unchecked_return_type = "BoardName[]")]
    pub fn boards(&self) -> Array {
        self.s
            .boards()
            .names()
            .into_iter()
            .map(JsValue::from_str)
            .collect()
    }

    /// The parameters board `board` runs with (undefined: the last board): in a comparison,
    /// `"aco"` has every switch off.
    #[wasm_bindgen(js_name = boardParams, unchecked_return_type = "Params")]
    pub fn board_params(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "BoardName | number")] board: JsValue,
    ) -> Result<Object, JsValue> {
        let i = self.board_of(&board)?;
        Ok(params_object(&self.s.board_variants()[i].params))
    }

    /// Sets parameters by name (see `params()`); all or nothing.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] params: JsValue,
    ) -> Result<(), JsValue> {
        let fields = param_fields(&params, "setParams")?;
        let p = self
            .s
            .params()
            .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
            .map_err(throw)?;
        self.s.set_params(p).map_err(throw)
    }

    /// A colony's name by how it differs from the defaults (`colony::describe`): `"Classic
    /// ACO"`, `"Paper's JPIACO"`, `"JPIACO"`, `"JPIACO, JPS seeding off"`, ... for a board's
    /// title, a chart's legend or a variant's row. `params` is laid over the defaults.
    #[wasm_bindgen(js_name = describeParams)]
    pub fn describe_params(
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] params: JsValue,
    ) -> Result<String, JsValue> {
        let fields = param_fields(&params, "describeParams")?;
        let p = crate::colony::params::Params::default()
            .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
            .map_err(throw)?;
        Ok(crate::colony::describe(&p))
    }

    /// What changed from parameters `from` to `to` (`colony::change`), both laid over the
    /// defaults: `"JPS seeding off"`, `"beta 2, seed 5"`, `""` when nothing did. The page's
    /// chart labels the previous run's curves with it.
    #[wasm_bindgen(js_name = describeChange)]
    pub fn describe_change(
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] from: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Partial<Params>")] to: JsValue,
    ) -> Result<String, JsValue> {
        let over_defaults = |v: &JsValue| -> Result<crate::colony::params::Params, JsValue> {
            let fields = param_fields(v, "describeChange")?;
            crate::colony::params::Params::default()
                .with_fields(fields.iter().map(|(k, v)| (k.as_str(), v.clone())))
                .map_err(throw)
        };
        Ok(crate::colony::change(
            &over_defaults(&from)?,
            &over_defaults(&to)?,
        ))
    }

    /// The current parameters as a plain object.
    #[wasm_bindgen(unchecked_return_type = "Params")]
    pub fn params(&self) -> Object {
        params_object(self.s.params())
    }

    /// The switch presets a user picks by name (`colony::PRESETS`): `{name, short, label}` for
    /// `classic`, `paper` (the paper's JPIACO), `jpiaco` (the defaults) and `oracle`.
    #[wasm_bindgen(js_name = switchPresets, unchecked_return_type = "SwitchPreset[]")]
    pub fn switch_presets() -> Array {
        crate::colony::PRESETS
            .iter()
            .map(|p| {
                let o = Object::new();
                set(&o, "name", p.name);
                set(&o, "short", p.short);
                set(&o, "label", p.label);
                JsValue::from(o)
            })
            .collect()
    }

    /// The parameters of switch preset `name` on the current ones: what makes the colony
    /// (the JPIACO switches and their settings) is the preset's, the shared settings (ants,
    /// iterations, rule, seed, ...) stay. Pass the result to `setParams`.
    #[wasm_bindgen(js_name = presetParams, unchecked_return_type = "Params")]
    pub fn preset_params(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<Object, JsValue> {
        let name = str_arg(&name, "name")?;
        let p = crate::colony::preset(&name, self.s.params()).ok_or_else(|| {
            let names: Vec<&str> = crate::colony::PRESETS.iter().map(|p| p.name).collect();
            bad_arg(
                "name",
                format!(
                    "a switch preset is one of {}, got {name:?}",
                    names.join(", ")
                ),
            )
        })?;
        Ok(params_object(&p))
    }

    /// Runs one board of the comparison alone (`"aco"` or `"jpiaco"`), named and run as
    /// there, on this planner's map and parameters: each of the page's workers steps one.
    /// A change drops the run. Throws (`field` `"board"`), changing nothing, on another name.
    #[wasm_bindgen(js_name = keepBoard)]
    pub fn keep_board(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "BoardName")] name: JsValue,
    ) -> Result<(), JsValue> {
        let name = str_arg(&name, "board")?;
        self.s
            .set_boards(Boards::of_comparison(&name).map_err(throw)?);
        Ok(())
    }

    /// Each board's title: the colony it runs, named by how it differs from the defaults
    /// (`colony::describe`), in board order (`"Classic ACO"`, `"JPIACO"`; in a lesson's
    /// first step `"Classic ACO"` twice).
    #[wasm_bindgen(js_name = boardTitles, unchecked_return_type = "string[]")]
    pub fn board_titles(&self) -> Array {
        self.s
            .board_variants()
            .iter()
            .map(|v| JsValue::from_str(&crate::colony::describe(&v.params)))
            .collect()
    }

    /// Every parameter, in display order, from the one table in Rust (`params::PARAMS`):
    /// `{name, flag, label, group, kind, min, max, minOpen, maxOpen, auto, choices,
    /// default, meaning, allowed}`. `kind` is `"int"`, `"real"`, `"choice"` or `"switch"`;
    /// `min`/`max` are set for numbers, `choices` for words; `allowed` says it in words.
    /// The page builds its parameter form from it.
    #[wasm_bindgen(js_name = paramSchema, unchecked_return_type = "ParamSpec[]")]
    pub fn param_schema() -> Array {
        let defaults = crate::colony::params::Params::default().fields();
        crate::colony::params::PARAMS
            .iter()
            .zip(defaults)
            .map(|(spec, (_, default))| {
                let o = Object::new();
                set(&o, "name", spec.name);
                set(&o, "flag", format!("--{}", spec.flag));
                set(&o, "label", spec.label);
                set(&o, "group", spec.group.name());
                set(&o, "meaning", spec.meaning);
                set(&o, "allowed", spec.kind.allowed());
                set(&o, "default", js_value(default));
                let kind = match spec.kind {
                    Kind::Int { lo, hi, auto } => {
                        set(&o, "min", lo as f64);
                        set(&o, "max", hi as f64);
                        set(&o, "auto", auto);
                        "int"
                    }
                    Kind::Real {
                        lo,
                        hi,
                        open_lo,
                        open_hi,
                    } => {
                        set(&o, "min", lo);
                        set(&o, "max", hi);
                        set(&o, "minOpen", open_lo);
                        set(&o, "maxOpen", open_hi);
                        "real"
                    }
                    Kind::Choice(words) => {
                        let a: Array = words.iter().map(|w| JsValue::from_str(w)).collect();
                        set(&o, "choices", a);
                        "choice"
                    }
                    Kind::Switch => "switch",
                };
                set(&o, "kind", kind);
                JsValue::from(o)
            })
            .collect()
    }

    /// The names of the switches that make JPIACO of the classic colony (`setParams`
    /// names, in order): the classic board runs with all of them off.
    #[wasm_bindgen(unchecked_return_type = "SwitchName[]")]
    pub fn switches() -> Array {
        crate::colony::params::switches()
            .map(JsValue::from_str)
            .collect()
    }

    /// A fresh seed from the system (`crypto.getRandomValues` in a browser), at most
    /// 2^53 - 1 so that a JavaScript number holds it exactly: the page's "New seed".
    #[wasm_bindgen(js_name = freshSeed)]
    pub fn fresh_seed() -> Result<f64, JsValue> {
        crate::rng::fresh_seed()
            .map(|s| s as f64)
            .map_err(|m| bad_arg("seed", m))
    }
}

/// The entries of a parameters object (`setParams`, `describeParams`) as named values; a
/// value that is no number, word, switch or null is refused naming its field.
fn param_fields(params: &JsValue, call: &str) -> Result<Vec<(String, Value)>, JsValue> {
    if !params.is_object() || Array::is_array(params) {
        return Err(bad_arg(
            "params",
            format!(
                "{call} takes an object of parameters, got {}",
                describe(params)
            ),
        ));
    }
    let obj: &Object = params.unchecked_ref();
    let mut fields = Vec::new();
    for entry in Object::entries(obj).iter() {
        let pair: Array = entry.unchecked_into();
        let key = pair.get(0).as_string().unwrap_or_default();
        let v = pair.get(1);
        let value = if let Some(b) = v.as_bool() {
            Value::Bool(b)
        } else if let Some(n) = v.as_f64() {
            Value::Num(n)
        } else if let Some(s) = v.as_string() {
            Value::Str(s)
        } else if v.is_null() {
            Value::Null
        } else {
            // A known parameter is the field at fault; an unknown one is named in words.
            let (field, which) = match crate::colony::params::spec_of(&key) {
                Some(spec) => (spec.name, String::new()),
                None => ("params", format!("{key:?} ")),
            };
            return Err(throw(ParamError::new(
                field,
                format!(
                    "{which}must be a number, string or boolean, got {}",
                    describe(&v)
                ),
            )));
        };
        fields.push((key, value));
    }
    Ok(fields)
}
