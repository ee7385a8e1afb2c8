//! The share-link format: map, start, goal and parameters in one URL-safe string, so a page
//! state survives a reload (localStorage) and travels as a link (URL hash).
//!
//! `v1;WxH;s=X,Y;g=X,Y;m=CELLS;p=NAME:VALUE,...;c=SUM` where `CELLS` is `r` + run lengths
//! in base 36 joined by `.` (alternating free and blocked, free first), or `b` + the cells
//! as bits (row-major, least significant bit first) in base64url, whichever is shorter.
//! `SUM` (FNV-1a of everything before `;c=`, base 36) makes a link cut short an error
//! instead of a different map. A map with cell costs adds `;k=COSTS` before `;c=`: runs of
//! equal cost, each the cost's digit and its length in base 36, joined by `.`; a map
//! without costs has no `k` part, so its links are what they were. A map placed in the world
//! (a ROS map) adds `;o=RES,X,Y,YAW` after that: metres a cell and the origin, each number
//! written as Rust's shortest form that reads back to the same `f64`.

use crate::colony::params::{Params, Value};
use crate::formats::map::MapError;
use crate::formats::ros::Placement;
use crate::grid::{Grid, MAX_COST, MAX_SIDE};

/// Everything a link carries.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkState {
    /// The map.
    pub grid: Grid,
    /// Start (x, y); inside the map, but not checked to be free.
    pub start: (u32, u32),
    /// Goal (x, y); inside the map, but not checked to be free.
    pub goal: (u32, u32),
    /// The colony parameters, validated on decoding.
    pub params: Params,
    /// Where the cells sit in the world (a ROS map's resolution and origin), if anywhere.
    pub placement: Option<Placement>,
}

/// Largest link accepted (a 4096x4096 map as bits is under 3 MB).
pub const MAX_LINK_BYTES: usize = 4 * 1024 * 1024;

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// The link text of `state` (without a leading `#`), choosing the shorter cell encoding.
pub fn encode(state: &LinkState) -> String {
    let g = &state.grid;
    let params: Vec<String> = state
        .params
        .fields()
        .into_iter()
        .map(|(k, v)| match v {
            Value::Str(s) => format!("{k}:{s}"),
            v => format!("{k}:{v}"),
        })
        .collect();
    let mut body = format!(
        "v1;{}x{};s={},{};g={},{};m={};p={}",
        g.width(),
        g.height(),
        state.start.0,
        state.start.1,
        state.goal.0,
        state.goal.1,
        encode_cells(g.cells()),
        params.join(",")
    );
    if let Some(costs) = g.costs() {
        body.push_str(";k=");
        body.push_str(&encode_costs(costs));
    }
    if let Some(p) = &state.placement {
        let [x, y, yaw] = p.origin;
        body.push_str(&format!(";o={},{x},{y},{yaw}", p.resolution));
    }
    let sum = to_base36(checksum(&body) as u64);
    format!("{body};c={sum}")
}

/// 32-bit FNV-1a.
fn checksum(s: &str) -> u32 {
    s.bytes().fold(0x811c_9dc5u32, |h, b| {
        (h ^ b as u32).wrapping_mul(0x0100_0193)
    })
}

fn encode_cells(cells: &[u8]) -> String {
    let mut runs = String::from("r");
    let mut cur = 0u8;
    let mut len = 0u64;
    let mut first = true;
    let mut push = |len: u64, runs: &mut String| {
        if !first {
            runs.push('.');
        }
        first = false;
        runs.push_str(&to_base36(len));
    };
    for &c in cells {
        if c == cur {
            len += 1;
        } else {
            push(len, &mut runs);
            cur = c;
            len = 1;
        }
    }
    push(len, &mut runs);
    let mut bits = String::from("b");
    for chunk in cells.chunks(6) {
        let mut v = 0usize;
        for (k, &c) in chunk.iter().enumerate() {
            v |= (c as usize & 1) << k;
        }
        bits.push(B64[v] as char);
    }
    if runs.len() <= bits.len() {
        runs
    } else {
        bits
    }
}

/// Runs of equal cost: the cost's digit, then the run's length in base 36, joined by `.`.
fn encode_costs(costs: &[u8]) -> String {
    let mut runs: Vec<String> = Vec::new();
    let mut k = 0;
    while k < costs.len() {
        let c = costs[k];
        let len = costs[k..].iter().take_while(|&&x| x == c).count();
        runs.push(format!("{c}{}", to_base36(len as u64)));
        k += len;
    }
    runs.join(".")
}

/// Reads [`encode_costs`]' runs for a map of `n` cells.
fn decode_costs(k: &str, n: usize) -> Result<Vec<u8>, MapError> {
    let mut costs = Vec::with_capacity(n);
    for run in k.split('.') {
        let mut chars = run.chars();
        let cost = chars
            .next()
            .and_then(|c| c.to_digit(10))
            .filter(|&c| (1..=MAX_COST as u32).contains(&c))
            .ok_or_else(|| {
                err(format!(
                    "cost run {:?} must start with a cost in 1..={MAX_COST}",
                    clip(run)
                ))
            })?;
        let len = u64::from_str_radix(chars.as_str(), 36)
            .ok()
            .filter(|&l| l > 0 && l as usize <= n - costs.len())
            .ok_or_else(|| {
                err(format!(
                    "cost run {:?} needs a base-36 length that fits the map",
                    clip(run)
                ))
            })?;
        costs.resize(costs.len() + len as usize, cost as u8);
    }
    if costs.len() != n {
        return Err(err(format!(
            "the cost runs cover {} cells, the map has {n}",
            costs.len()
        )));
    }
    Ok(costs)
}

fn to_base36(mut v: u64) -> String {
    if v == 0 {
        return "0".into();
    }
    let mut d = Vec::new();
    while v > 0 {
        d.push(std::char::from_digit((v % 36) as u32, 36).unwrap());
        v /= 36;
    }
    d.iter().rev().collect()
}

fn err(message: impl Into<String>) -> MapError {
    MapError {
        line: None,
        message: format!("link: {}", message.into()),
    }
}

/// Reads a link written by [`encode`] (a leading `#` is allowed). A wrong checksum, part
/// or parameter is an error saying which; parameters the link leaves out keep their
/// defaults.
pub fn decode(text: &str) -> Result<LinkState, MapError> {
    if text.len() > MAX_LINK_BYTES {
        return Err(err(format!(
            "{} bytes; the largest accepted is {MAX_LINK_BYTES}",
            text.len()
        )));
    }
    let text = text.trim().trim_start_matches('#');
    let (body, sum) = text.rsplit_once(";c=").ok_or_else(|| {
        err("incomplete: the closing checksum \";c=...\" is missing (was the link cut short?)")
    })?;
    if u64::from_str_radix(sum, 36).ok() != Some(checksum(body) as u64) {
        return Err(err("checksum mismatch: the link was changed or cut short"));
    }
    let parts: Vec<&str> = body.split(';').collect();
    if parts.first() != Some(&"v1") {
        return Err(err("expected it to begin with \"v1;\""));
    }
    if !(6..=8).contains(&parts.len()) {
        return Err(err(format!(
            "expected 6 parts (v1;WxH;s=X,Y;g=X,Y;m=...;p=...), then k=... for cell costs and o=... for a placement, found {}",
            parts.len()
        )));
    }
    // The optional parts, in their order: k= then o=, each at most once.
    let mut extra = parts[6..].iter().peekable();
    let costs = extra.next_if(|p| p.starts_with("k="));
    let placement = extra.next_if(|p| p.starts_with("o="));
    if let Some(p) = extra.next() {
        return Err(err(format!(
            "expected k=... (cell costs) then o=... (placement) after the parameters, got {:?}",
            clip(p)
        )));
    }
    let (w, h) = parts[1]
        .split_once('x')
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .filter(|&(w, h)| (1..=MAX_SIDE).contains(&w) && (1..=MAX_SIDE).contains(&h))
        .ok_or_else(|| {
            err(format!(
                "size must be WxH with each side in 1..={MAX_SIDE}, got {:?}",
                clip(parts[1])
            ))
        })?;
    let point = |part: &str, key: &str| -> Result<(u32, u32), MapError> {
        part.strip_prefix(key)
            .and_then(|p| p.split_once(','))
            .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
            .filter(|&(x, y)| x < w && y < h)
            .ok_or_else(|| {
                err(format!(
                    "expected {key}X,Y inside the {w}x{h} map, got {:?}",
                    clip(part)
                ))
            })
    };
    let start = point(parts[2], "s=")?;
    let goal = point(parts[3], "g=")?;
    let m = parts[4]
        .strip_prefix("m=")
        .ok_or_else(|| err("expected the cells as m=..."))?;
    let n = w as usize * h as usize;
    let cells = decode_cells(m, n)?;
    let mut grid = Grid::from_cells(w, h, cells).map_err(|e| err(e.to_string()))?;
    if let Some(k) = costs {
        let k = &k["k=".len()..];
        for (i, c) in decode_costs(k, n)?.into_iter().enumerate() {
            let (x, y) = grid.coords(i as u32);
            grid.set_cost(x, y, c).map_err(|e| err(e.to_string()))?;
        }
    }
    let p = parts[5]
        .strip_prefix("p=")
        .ok_or_else(|| err("expected the parameters as p=..."))?;
    let mut fields = Vec::new();
    for kv in p.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv
            .split_once(':')
            .ok_or_else(|| err(format!("parameter {:?} is not NAME:VALUE", clip(kv))))?;
        let value = match v {
            "true" => Value::Bool(true),
            "false" => Value::Bool(false),
            "null" => Value::Null,
            _ => match v.parse::<f64>() {
                Ok(x) => Value::Num(x),
                Err(_) => Value::Str(v.to_string()),
            },
        };
        fields.push((k, value));
    }
    let params = Params::link_base()
        .with_fields(fields)
        .map_err(|e| err(e.to_string()))?;
    let placement = placement
        .map(|o| decode_placement(&o["o=".len()..]))
        .transpose()?;
    Ok(LinkState {
        grid,
        start,
        goal,
        params,
        placement,
    })
}

/// `RES,X,Y,YAW` as a [`Placement`].
fn decode_placement(o: &str) -> Result<Placement, MapError> {
    let v: Vec<f64> = o.split(',').filter_map(|x| x.parse().ok()).collect();
    match v[..] {
        [r, x, y, yaw] if o.split(',').count() == 4 => {
            Placement::new(r, [x, y, yaw]).map_err(|m| err(format!("placement o=: {m}")))
        }
        _ => Err(err(format!(
            "expected the placement as o=RES,X,Y,YAW (four numbers), got {:?}",
            clip(o)
        ))),
    }
}

fn decode_cells(m: &str, n: usize) -> Result<Vec<u8>, MapError> {
    if let Some(runs) = m.strip_prefix('r') {
        let mut cells = Vec::with_capacity(n);
        let mut cur = 0u8;
        for r in runs.split('.') {
            let len = u64::from_str_radix(r, 36)
                .ok()
                .filter(|&l| l as usize <= n - cells.len())
                .ok_or_else(|| {
                    err(format!(
                        "run {:?} is not a base-36 length that fits the map",
                        clip(r)
                    ))
                })?;
            cells.resize(cells.len() + len as usize, cur);
            cur ^= 1;
        }
        if cells.len() != n {
            return Err(err(format!(
                "the runs cover {} cells, the map has {n}",
                cells.len()
            )));
        }
        Ok(cells)
    } else if let Some(bits) = m.strip_prefix('b') {
        if bits.len() != n.div_ceil(6) {
            return Err(err(format!(
                "{} bit characters, a map of {n} cells needs {}",
                bits.len(),
                n.div_ceil(6)
            )));
        }
        let mut cells = Vec::with_capacity(n);
        for ch in bits.bytes() {
            let v = B64
                .iter()
                .position(|&b| b == ch)
                .ok_or_else(|| err(format!("{:?} is not a base64url character", ch as char)))?;
            for k in 0..6 {
                if cells.len() < n {
                    cells.push(((v >> k) & 1) as u8);
                }
            }
        }
        Ok(cells)
    } else {
        Err(err("cells must start with r (runs) or b (bits)"))
    }
}

fn clip(s: &str) -> String {
    s.chars().take(40).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::generate::random_obstacles;

    fn state(grid: Grid) -> LinkState {
        let goal = (grid.width() - 1, grid.height() - 1);
        LinkState {
            grid,
            start: (0, 0),
            goal,
            params: Params {
                ants: 12,
                seed: 77,
                rule: crate::Rule::Cut,
                ..Params::default()
            },
            placement: None,
        }
    }

    #[test]
    fn round_trips_both_encodings() {
        let sparse = state(Grid::new(30, 20).unwrap());
        let enc = encode(&sparse);
        assert!(enc.contains(";m=r"), "{enc}");
        assert_eq!(decode(&enc).unwrap(), sparse);
        let dense = state(random_obstacles(50, 40, 0.5, 3).unwrap());
        let enc = encode(&dense);
        assert!(enc.contains(";m=b"), "{enc}");
        assert_eq!(decode(&format!("#{enc}")).unwrap(), dense);
    }

    #[test]
    fn broken_links_are_errors() {
        let good = encode(&state(random_obstacles(10, 10, 0.3, 1).unwrap()));
        for cut in [5, 10, 20, good.len() / 2, good.len() - 3] {
            let _ = decode(&good[..cut]); // never panics
        }
        assert!(decode(&good.replace("ants:12", "ants:13")).is_err());
        for bad in [
            "",
            "v2;1x1;s=0,0;g=0,0;m=r1;p=",
            "v1;0x5;s=0,0;g=0,0;m=r0;p=",
            "v1;2x2;s=0,0;g=5,0;m=r4;p=",
            "v1;2x2;s=0,0;g=1,1;m=r3;p=",
            "v1;2x2;s=0,0;g=1,1;m=r9;p=",
            "v1;2x2;s=0,0;g=1,1;m=b!;p=",
            "v1;2x2;s=0,0;g=1,1;m=r4;p=ants:0",
            "v1;2x2;s=0,0;g=1,1;m=r4;p=bogus:1",
        ] {
            let sealed = format!("{bad};c={}", to_base36(checksum(bad) as u64));
            let e = decode(&sealed).unwrap_err();
            assert!(e.message.starts_with("link: "), "{bad}: {e}");
        }
    }

    /// A map with costs carries them in `k=` and reads back equal; one without has no `k`
    /// part; a bad cost part is refused naming it.
    #[test]
    fn costs_travel_in_links() {
        let mut grid = random_obstacles(20, 12, 0.2, 3).unwrap();
        let plain = LinkState {
            grid: grid.clone(),
            start: (0, 0),
            goal: (19, 11),
            params: Params::default(),
            placement: None,
        };
        assert!(!encode(&plain).contains(";k="));
        for (i, c) in [(3u32, 9u8), (4, 9), (50, 2), (200, 5)] {
            let (x, y) = grid.coords(i);
            grid.set_blocked(x, y, false);
            grid.set_cost(x, y, c).unwrap();
        }
        let costed = LinkState { grid, ..plain };
        let text = encode(&costed);
        assert!(text.contains(";k="), "{text}");
        assert_eq!(decode(&text).unwrap(), costed);
        // A cost part with a bad run, re-summed so that only the part is wrong.
        let body = text.rsplit_once(";c=").unwrap().0;
        let (head, _) = body.rsplit_once(";k=").unwrap();
        for bad in ["k=0a", "k=9zz", "k=", "x=12"] {
            let b = format!("{head};{bad}");
            let t = format!("{b};c={}", to_base36(checksum(&b) as u64));
            let e = decode(&t).unwrap_err();
            assert!(e.message.contains("cost"), "{bad}: {}", e.message);
        }
    }

    /// A placed map carries its placement in `o=`, every number read back to the same
    /// `f64`; a link without one has no `o` part; a bad placement is refused naming it.
    #[test]
    fn placements_travel_in_links() {
        let grid = random_obstacles(20, 12, 0.2, 3).unwrap();
        let plain = state(grid);
        assert!(!encode(&plain).contains(";o="));
        let placed = LinkState {
            placement: Some(Placement::new(0.05, [-1.0, 0.1 + 0.2, 1e-17]).unwrap()),
            ..plain.clone()
        };
        let text = encode(&placed);
        assert!(
            text.contains(";o=0.05,-1,0.30000000000000004,0.00000000000000001;"),
            "{text}"
        );
        assert_eq!(decode(&text).unwrap(), placed);
        let body = text.rsplit_once(";c=").unwrap().0;
        let (head, _) = body.rsplit_once(";o=").unwrap();
        for (bad, says) in [
            ("o=0,0,0,0", "resolution"),
            ("o=-1,0,0,0", "resolution"),
            ("o=0.05,0,0", "four numbers"),
            ("o=0.05,0,0,0,0", "four numbers"),
            ("o=0.05,x,0,0", "four numbers"),
            ("o=0.05,inf,0,0", "origin"),
            ("o=0.05,0,0,0;k=12", "k=... (cell costs) then o="),
        ] {
            let b = format!("{head};{bad}");
            let t = format!("{b};c={}", to_base36(checksum(&b) as u64));
            let e = decode(&t).unwrap_err();
            assert!(e.message.contains(says), "{bad}: {}", e.message);
        }
    }
}
