//! Fuzzing the parsers with proptest: arbitrary bytes never panic, a corrupted valid file is
//! refused with the line (and column) of the corruption, a cut or changed link is refused,
//! and the size limits are errors, not memory exhaustion.
#![cfg(not(target_arch = "wasm32"))]

use jpiaco::formats::link::{self, LinkState, MAX_LINK_BYTES};
use jpiaco::formats::map::{
    parse_map, parse_matrix, parse_movingai, parse_scen, write_matrix, write_movingai,
    MAX_TEXT_BYTES,
};
use jpiaco::formats::ros::{
    parse_pgm, parse_ros_yaml, ros_map, write_pgm, write_ros_yaml, Placement, Unknown,
    MAX_YAML_BYTES,
};
use jpiaco::grid::generate::random_obstacles;
use jpiaco::grid::Grid;
use jpiaco::Params;
use proptest::prelude::*;

fn grid_strategy() -> impl Strategy<Value = Grid> {
    (1u32..30, 1u32..30, 0.0f64..0.6, any::<u64>())
        .prop_map(|(w, h, d, seed)| random_obstacles(w, h, d, seed).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..4096)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = parse_map(&text);
        let _ = parse_movingai(&text);
        let _ = parse_matrix(&text);
        let _ = parse_scen(&text);
        let _ = link::decode(&text);
        let _ = parse_movingai(&format!("type octile\nheight 4\nwidth 4\nmap\n{text}"));
        let _ = parse_scen(&format!("version 1\n{text}"));
        let _ = parse_ros_yaml(&text);
        let _ = parse_ros_yaml(&format!("image: m.pgm\nresolution: {text}\n"));
        let _ = parse_pgm(&bytes);
        for head in [&b"P5\n"[..], b"P2\n", b"P5\n3 2\n255\n", b"P2 4 4 65535 "] {
            let _ = parse_pgm(&[head, &bytes[..]].concat());
        }
    }

    /// A ROS map written and read back is the same map; cut short, its image is refused
    /// naming how many pixels it has, and a changed byte of its YAML is the same map or a
    /// named refusal.
    #[test]
    fn ros_maps_round_trip_and_cut_images_are_refused(
        g in grid_strategy(),
        cut in any::<prop::sample::Index>(),
        flip in any::<prop::sample::Index>(),
        junk in prop::sample::select(vec![b'x', b':', b'[', b'-', b' ', b'\n', b'9']),
    ) {
        let pgm = write_pgm(&g);
        let yaml = write_ros_yaml("m.pgm", 0.05, [-1.0, 2.5, 0.0]);
        let meta = parse_ros_yaml(&yaml).unwrap();
        prop_assert_eq!(ros_map(meta, &parse_pgm(&pgm).unwrap(), Unknown::Blocked).unwrap().grid, g.clone());
        let header = pgm.len() - (g.width() * g.height()) as usize;
        let at = header + cut.index((g.width() * g.height()) as usize);
        let e = parse_pgm(&pgm[..at]).unwrap_err();
        prop_assert!(e.message.contains("cut short"), "{}", e);
        let mut bytes = yaml.into_bytes();
        let i = flip.index(bytes.len());
        bytes[i] = junk;
        if let Ok(changed) = String::from_utf8(bytes) {
            match parse_ros_yaml(&changed) {
                Ok(m) => { prop_assert!(m.resolution > 0.0 && m.free_thresh <= m.occupied_thresh); }
                Err(e) => { prop_assert!(!e.message.is_empty()); }
            }
        }
    }

    #[test]
    fn corrupted_movingai_names_line_and_column(
        g in grid_strategy(),
        row in any::<prop::sample::Index>(),
        col in any::<prop::sample::Index>(),
        bad in prop::sample::select(vec!['x', '#', '1', '?', '~', 'é']),
    ) {
        let text = write_movingai(&g);
        prop_assert_eq!(parse_movingai(&text).unwrap(), g.clone());
        let r = row.index(g.height() as usize);
        let c = col.index(g.width() as usize);
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let line = 4 + r; // four header lines
        let mut chars: Vec<char> = lines[line].chars().collect();
        chars[c] = bad;
        lines[line] = chars.into_iter().collect();
        let e = parse_movingai(&(lines.join("\n") + "\n")).unwrap_err();
        prop_assert_eq!(e.line, Some(line + 1));
        let col_text = format!("column {}", c + 1);
        prop_assert!(e.message.contains(&col_text), "{}", e);
    }

    #[test]
    fn corrupted_matrix_names_the_line(
        g in grid_strategy(),
        row in any::<prop::sample::Index>(),
        ragged in any::<bool>(),
    ) {
        let text = write_matrix(&g);
        prop_assert_eq!(parse_matrix(&text).unwrap(), g.clone());
        let r = row.index(g.height() as usize);
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        if ragged {
            lines[r].push('0');
        } else {
            lines[r].insert(0, 'z');
        }
        if ragged && g.height() == 1 {
            // A single row cannot be ragged against itself.
            return Ok(());
        }
        let e = parse_matrix(&(lines.join("\n") + "\n")).unwrap_err();
        let want = if ragged && r == 0 { 2 } else { r + 1 };
        prop_assert_eq!(e.line, Some(want), "{}", e);
    }

    #[test]
    fn truncated_maps_are_whole_or_refused(g in grid_strategy(), cut in any::<prop::sample::Index>()) {
        // MovingAI has a header: a cut file is the whole map (only the last newline cut) or an error.
        let text = write_movingai(&g);
        match parse_movingai(&text[..cut.index(text.len())]) {
            Ok(h) => prop_assert_eq!(h, g.clone()),
            Err(e) => prop_assert!(!e.message.is_empty()),
        }
        // Matrix text has none: a prefix of whole rows is a smaller valid map, a cut row an error.
        let text = write_matrix(&g);
        let at = cut.index(text.len());
        match parse_matrix(&text[..at]) {
            Ok(h) => {
                prop_assert!(h.height() <= g.height());
                prop_assert!(h.width() == g.width() || h.height() == 1);
                prop_assert_eq!(h.cells(), &g.cells()[..h.len()]);
            }
            Err(e) => prop_assert!(e.line.is_some() || e.message.contains("no cells"), "{}", e),
        }
    }

    #[test]
    fn corrupted_scen_field_is_named(field in 2usize..9, junk in "[a-z#-]{1,4}") {
        let names = ["bucket", "map", "width", "height", "sx", "sy", "gx", "gy", "optimal_length"];
        let mut f = vec!["0", "maps/a.map", "49", "49", "1", "11", "1", "12", "1"];
        f[field] = &junk;
        let text = format!("version 1\n0 maps/a.map 49 49 1 1 2 2 1.41421\n{}\n", f.join("\t"));
        let e = parse_scen(&text).unwrap_err();
        prop_assert_eq!(e.line, Some(3));
        prop_assert!(e.message.contains(names[field]), "{}", e);
    }

    #[test]
    fn cut_or_changed_links_are_refused(
        g in grid_strategy(),
        cut in any::<prop::sample::Index>(),
        flip in any::<prop::sample::Index>(),
        seed in 0u64..1000,
        placed in prop::option::of((1e-4f64..100.0, -1e6f64..1e6, -1e6f64..1e6, -4f64..4.0)),
    ) {
        let goal = (g.width() - 1, g.height() - 1);
        let placement = placed.map(|(r, x, y, yaw)| Placement::new(r, [x, y, yaw]).unwrap());
        let state = LinkState { grid: g, start: (0, 0), goal, params: Params { seed, ..Params::default() }, placement };
        let link = link::encode(&state);
        prop_assert_eq!(link::decode(&link).unwrap(), state);
        let at = cut.index(link.len());
        prop_assert!(link::decode(&link[..at]).is_err());
        let i = flip.index(link.len());
        let mut bytes = link.clone().into_bytes();
        bytes[i] = if bytes[i] == b'0' { b'1' } else { b'0' };
        let changed = String::from_utf8(bytes).unwrap();
        if changed != link {
            prop_assert!(link::decode(&changed).is_err(), "changed byte {} accepted", i);
        }
    }
}

#[test]
fn size_limits_are_errors() {
    let big = "0".repeat(MAX_TEXT_BYTES + 1);
    for e in [parse_map(&big), parse_matrix(&big), parse_movingai(&big)] {
        let e = e.unwrap_err();
        assert!(e.message.contains("largest accepted"), "{e}");
    }
    assert!(parse_scen(&big)
        .unwrap_err()
        .message
        .contains("largest accepted"));
    let e = link::decode(&"v".repeat(MAX_LINK_BYTES + 1)).unwrap_err();
    assert!(e.message.contains("largest accepted"), "{e}");
    // A header promising a huge map is refused before any allocation.
    let e = parse_movingai("type octile\nheight 5000\nwidth 5000\nmap\n").unwrap_err();
    assert!(e.message.contains("1..=4096"), "{e}");
    let e = parse_matrix(&format!("{}\n", "0".repeat(5000))).unwrap_err();
    assert!(e.message.contains("4096"), "{e}");
    // ROS maps: a huge YAML, and an image header promising a huge image, refused up front.
    let e = parse_ros_yaml(&" ".repeat(MAX_YAML_BYTES + 1)).unwrap_err();
    assert!(e.message.contains("largest accepted"), "{e}");
    let e = parse_pgm(b"P5\n5000 5000\n255\n").unwrap_err();
    assert!(e.message.contains("1..=4096"), "{e}");
}
