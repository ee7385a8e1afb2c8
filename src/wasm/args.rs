//! The argument checks: each JavaScript value taken by type and range, or refused.
//!
//! A refusal is an `Error` naming the argument and what is allowed (thrown, so nothing
//! changes).

use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::grid::MAX_SIDE;
use crate::wasm::objects::set;

/// The JavaScript `Error` a refusal throws: the message, and `kind` plus (where there is
/// one) `field` and `line` from the crate's `Error`, so a script can tell a bad parameter
/// from a bad map without reading the message.
pub(super) fn throw(e: impl Into<Error>) -> JsValue {
    let e = e.into();
    let js = js_sys::Error::new(&e.to_string());
    set(&js, "kind", e.kind());
    if let Some(field) = e.field() {
        set(&js, "field", field);
    }
    if let Some(line) = e.line() {
        set(&js, "line", line as f64);
    }
    js.into()
}

/// The refusal of argument `name`.
pub(super) fn bad_arg(name: &'static str, message: impl Into<String>) -> JsValue {
    throw(Error::argument(name, message))
}

pub(super) fn describe(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        format!("the string {s:?}")
    } else if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(b) = v.as_bool() {
        b.to_string()
    } else if let Some(n) = v.as_f64() {
        n.to_string()
    } else {
        format!(
            "a value of type {}",
            v.js_typeof().as_string().unwrap_or_default()
        )
    }
}

/// An integer argument in `lo..=hi`.
pub(super) fn int_arg(v: &JsValue, name: &'static str, lo: u32, hi: u32) -> Result<u32, JsValue> {
    match v.as_f64() {
        Some(n) if n.fract() == 0.0 && n >= lo as f64 && n <= hi as f64 => Ok(n as u32),
        _ => Err(bad_arg(
            name,
            format!(
                "{name} must be an integer in {lo}..={hi}, got {}",
                describe(v)
            ),
        )),
    }
}

pub(super) fn bool_arg(v: &JsValue, name: &'static str) -> Result<bool, JsValue> {
    v.as_bool().ok_or_else(|| {
        bad_arg(
            name,
            format!("{name} must be true or false, got {}", describe(v)),
        )
    })
}

pub(super) fn num_arg(v: &JsValue, name: &'static str) -> Result<f64, JsValue> {
    match v.as_f64() {
        Some(n) if n.is_finite() => Ok(n),
        _ => Err(bad_arg(
            name,
            format!("{name} must be a finite number, got {}", describe(v)),
        )),
    }
}

pub(super) fn str_arg(v: &JsValue, name: &'static str) -> Result<String, JsValue> {
    v.as_string().ok_or_else(|| {
        bad_arg(
            name,
            format!("{name} must be a string, got {}", describe(v)),
        )
    })
}

/// The arguments of a generated map with a wall density: sides, density in [0, 1], seed.
pub(super) fn size_density_seed(
    width: &JsValue,
    height: &JsValue,
    density: &JsValue,
    seed: &JsValue,
) -> Result<(u32, u32, f64, u64), JsValue> {
    let w = int_arg(width, "width", 1, MAX_SIDE)?;
    let h = int_arg(height, "height", 1, MAX_SIDE)?;
    let d = num_arg(density, "density")?;
    if !(0.0..=1.0).contains(&d) {
        return Err(bad_arg(
            "density",
            format!("density must be in [0, 1], got {d}"),
        ));
    }
    let seed = int_arg(seed, "seed", 0, u32::MAX)?;
    Ok((w, h, d, seed as u64))
}
