//! Robot maps: a ROS `map_server` map opened and saved, and path cells as poses in metres.

use js_sys::{Float64Array, Object, Uint8Array};
use wasm_bindgen::prelude::*;

use super::args::{bad_arg, describe, str_arg, throw};
use super::objects::set;
use super::Planner;
use crate::formats::ros::{write_pgm, write_ros_yaml, Unknown, DEFAULT_RESOLUTION_M};

#[wasm_bindgen]
impl Planner {
    /// Loads a ROS map: the YAML's text, the bytes of the PGM image it names (binary `P5`
    /// or plain `P2`) and what unknown cells are (`"blocked"` or `"free"`). Start and goal
    /// move as with any loaded map; on error (a bad key, a cut image) the map stays.
    /// Returns how many cells were unknown.
    #[wasm_bindgen(js_name = loadRosMap)]
    pub fn load_ros_map(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] yaml: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Uint8Array")] image: JsValue,
        #[wasm_bindgen(unchecked_param_type = "\"blocked\" | \"free\"")] unknown: JsValue,
    ) -> Result<u32, JsValue> {
        let yaml = str_arg(&yaml, "yaml")?;
        if !image.is_instance_of::<Uint8Array>() {
            return Err(bad_arg(
                "image",
                format!(
                    "image must be a Uint8Array of the PGM file's bytes, got {}",
                    describe(&image)
                ),
            ));
        }
        let bytes = Uint8Array::from(image).to_vec();
        let unknown =
            Unknown::parse(&str_arg(&unknown, "unknown")?).map_err(|m| bad_arg("unknown", m))?;
        Ok(self.s.load_ros_map(&yaml, &bytes, unknown).map_err(throw)? as u32)
    }

    /// The image a ROS map's YAML names (as written in it), so a page can ask for that file;
    /// a YAML that cannot be read throws, naming the key at fault.
    #[wasm_bindgen(js_name = rosImageName)]
    pub fn ros_image_name(
        #[wasm_bindgen(unchecked_param_type = "string")] yaml: JsValue,
    ) -> Result<String, JsValue> {
        let yaml = str_arg(&yaml, "yaml")?;
        let meta =
            crate::formats::ros::parse_ros_yaml(&yaml).map_err(|e| throw(crate::Error::Map(e)))?;
        Ok(meta.image)
    }

    /// Where the loaded ROS map puts its cells: `{resolution, origin: [x, y, yaw]}` in
    /// metres and radians, or `null` for a map that is not one (any other load drops it).
    #[wasm_bindgen(
        unchecked_return_type = "{ resolution: number, origin: [number, number, number] } | null"
    )]
    pub fn placement(&self) -> JsValue {
        match self.s.placement() {
            Some(m) => {
                let o = Object::new();
                set(&o, "resolution", m.resolution);
                let origin = js_sys::Array::new();
                for v in m.origin {
                    origin.push(&v.into());
                }
                set(&o, "origin", origin);
                o.into()
            }
            None => JsValue::NULL,
        }
    }

    /// `x, y, yaw` of each cell of `path` (cell indices), three numbers a cell, in metres
    /// and radians (the cell's centre and the heading of the step out of it), or `null`
    /// when the map has no placement.
    #[wasm_bindgen(js_name = worldPoses, unchecked_return_type = "Float64Array | null")]
    pub fn world_poses(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Uint32Array")] path: JsValue,
    ) -> Result<JsValue, JsValue> {
        let cells = self.path_arg(&path)?;
        Ok(match self.s.world_poses(&cells) {
            Some(poses) => {
                let flat: Vec<f64> = poses.into_iter().flatten().collect();
                Float64Array::from(&flat[..]).into()
            }
            None => JsValue::NULL,
        })
    }

    /// The map as a ROS map: `{yaml, pgm}`, the YAML naming `image` and the PGM's bytes, as
    /// `map_saver` writes them (free 254, walls 0). The placement is the loaded ROS map's,
    /// or 0.05 m a cell at the origin. A map with terrain costs is refused (a ROS map has
    /// none).
    #[wasm_bindgen(js_name = toRosMap, unchecked_return_type = "{ yaml: string, pgm: Uint8Array }")]
    pub fn to_ros_map(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] image: JsValue,
    ) -> Result<Object, JsValue> {
        let image = str_arg(&image, "image")?;
        let grid = self.s.grid();
        if !grid.uniform() {
            return Err(bad_arg(
                "map",
                "this map has terrain costs, which a ROS map cannot carry; save it as matrix text",
            ));
        }
        let (resolution, origin) = self
            .s
            .placement()
            .map_or((DEFAULT_RESOLUTION_M, [0.0; 3]), |m| {
                (m.resolution, m.origin)
            });
        let o = Object::new();
        set(&o, "yaml", write_ros_yaml(&image, resolution, origin));
        set(&o, "pgm", Uint8Array::from(&write_pgm(grid)[..]));
        Ok(o)
    }
}
