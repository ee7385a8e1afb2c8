//! The determinism fixture: runs defined by their inputs, replayed through the editing
//! session natively (tests/determinism.rs) and through the JavaScript API in wasm
//! (tests/wasm_api.rs).

/// The inputs of one run, as written on a fixture line.
#[derive(Clone, Debug)]
pub struct Case {
    pub map: String,
    pub rule: String,
    pub variant: String,
    pub seed: u64,
    pub dead_end: String,
    pub iters: u32,
    /// An edit during the run, `K:X0,Y0,X1,Y1`: a wall painted from (X0,Y0) to (X1,Y1)
    /// after iteration K (the run goes on on the changed map).
    pub edit: Option<(u32, [u32; 4])>,
    /// Outputs recorded for this case, if the line has them.
    pub length_bits: Option<String>,
    pub stabilized: Option<String>,
    pub ants: Option<String>,
    pub path: Option<String>,
}

pub const CLASSIC20: &str = include_str!("../../maps/classic20.txt");

pub fn parse(text: &str) -> Vec<Case> {
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let get = |k: &str| {
                l.split_whitespace()
                    .find_map(|kv| kv.strip_prefix(k).and_then(|v| v.strip_prefix('=')))
                    .map(str::to_string)
            };
            Case {
                map: get("map").expect("map"),
                rule: get("rule").expect("rule"),
                variant: get("variant").expect("variant"),
                seed: get("seed").expect("seed").parse().unwrap(),
                dead_end: get("deadEnd").expect("deadEnd"),
                iters: get("iters").expect("iters").parse().unwrap(),
                edit: get("edit").map(|e| {
                    let (k, xy) = e.split_once(':').expect("edit=K:X0,Y0,X1,Y1");
                    let v: Vec<u32> = xy.split(',').map(|n| n.parse().unwrap()).collect();
                    (k.parse().unwrap(), [v[0], v[1], v[2], v[3]])
                }),
                length_bits: get("length"),
                stabilized: get("stabilized"),
                ants: get("ants"),
                path: get("path"),
            }
        })
        .collect()
}

impl Case {
    pub fn inputs(&self) -> String {
        let edit = self.edit.map_or(String::new(), |(k, [a, b, c, d])| {
            format!(" edit={k}:{a},{b},{c},{d}")
        });
        format!(
            "map={} rule={} variant={} seed={} deadEnd={} iters={}{edit}",
            self.map, self.rule, self.variant, self.seed, self.dead_end, self.iters
        )
    }
}

/// FNV-1a over the cells, as text in the fixture.
pub fn fnv(cells: &[u32]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for c in cells {
        for b in c.to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

pub fn outputs(length: Option<f64>, stabilized: Option<u32>, ants: &[u32], path: &[u32]) -> String {
    let path: Vec<String> = path.iter().map(u32::to_string).collect();
    format!(
        "length={} stabilized={} ants={} path={}",
        length.map_or("none".into(), |l| format!("{:016x}", l.to_bits())),
        stabilized.map_or("none".into(), |k| k.to_string()),
        fnv(ants),
        if path.is_empty() {
            "none".into()
        } else {
            path.join(",")
        }
    )
}
