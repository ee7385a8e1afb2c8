//! The crate's error, one enum by concern, and the payloads it carries.
//!
//! A caller can tell a bad parameter from a bad map or an unreachable goal without reading
//! the message: `kind()` names the concern for
//! machines and `field()` the parameter or argument at fault, where there is one. The wasm
//! layer turns it into a JavaScript `Error` carrying both as properties.

use std::fmt;

/// Largest map a colony runs on (2048 x 2048 cells): a colony keeps about 80 bytes per cell,
/// so this bounds one at about 340 MB, within what a browser gives wasm.
pub const MAX_COLONY_CELLS: usize = 2048 * 2048;

/// A rejected parameter: which field, and what is allowed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamError {
    /// The field's user-facing name (as in `PARAMS`), or `params` for an unknown name,
    /// so a form can mark the input at fault.
    pub field: &'static str,
    /// What is allowed, and what was given.
    pub message: String,
}

impl ParamError {
    /// An error on `field` (a user-facing name).
    pub fn new(field: &'static str, message: String) -> Self {
        ParamError { field, message }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for ParamError {}

/// A parse error: the 1-based line it was found on (if any) and what was wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapError {
    /// The 1-based line, or `None` when the error concerns the whole text (a missing
    /// header, a wrong row count).
    pub line: Option<usize>,
    /// What was wrong and what was expected, for the user to read.
    pub message: String,
}

impl MapError {
    /// An error on the 1-based `line`.
    pub fn at(line: usize, message: impl Into<String>) -> Self {
        MapError {
            line: Some(line),
            message: message.into(),
        }
    }

    /// An error about the whole text.
    pub fn whole(message: impl Into<String>) -> Self {
        MapError {
            line: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for MapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for MapError {}

/// Why a call was refused. Every variant leaves the state it was called on unchanged.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A parameter is out of range or of the wrong type.
    Param(ParamError),
    /// Map, scenario or link text that cannot be read.
    Map(MapError),
    /// An argument (a coordinate, a size, a density, a seed, a format) that is not allowed.
    Argument {
        /// The argument's name, as the caller knows it (`x`, `width`, `format`).
        name: &'static str,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// Start or goal outside the map or on a wall.
    Endpoint {
        /// `start` or `goal`.
        which: &'static str,
        /// What was wrong, with the cell.
        message: String,
    },
    /// No path joins start and goal.
    Unreachable {
        /// Start cell index.
        start: u32,
        /// Goal cell index.
        goal: u32,
    },
    /// A run report that cannot be read ([`crate::session::report`]).
    Report {
        /// The 1-based line of malformed JSON, where there is one.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The map has more cells than a colony runs on.
    TooLarge {
        /// Cells of the map.
        cells: usize,
    },
}

impl Error {
    /// An endpoint error on `which` (`start` or `goal`).
    pub fn endpoint(which: &'static str, message: impl Into<String>) -> Error {
        Error::Endpoint {
            which,
            message: message.into(),
        }
    }

    /// An argument error.
    pub fn argument(name: &'static str, message: impl Into<String>) -> Error {
        Error::Argument {
            name,
            message: message.into(),
        }
    }

    /// The concern, for machines: `param`, `map`, `argument`, `endpoint`, `unreachable`,
    /// `report` or `too-large`.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Param(_) => "param",
            Error::Map(_) => "map",
            Error::Argument { .. } => "argument",
            Error::Endpoint { .. } => "endpoint",
            Error::Unreachable { .. } => "unreachable",
            Error::Report { .. } => "report",
            Error::TooLarge { .. } => "too-large",
        }
    }

    /// The parameter or argument at fault (`start`/`goal` for an endpoint), if any.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            Error::Param(e) => Some(e.field),
            Error::Argument { name, .. } => Some(name),
            Error::Endpoint { which, .. } => Some(which),
            _ => None,
        }
    }

    /// The 1-based line of a map or link error, if it has one.
    pub fn line(&self) -> Option<usize> {
        match self {
            Error::Map(e) => e.line,
            Error::Report { line, .. } => *line,
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Param(e) => write!(f, "{e}"),
            Error::Map(e) => write!(f, "{e}"),
            Error::Argument { message, .. } | Error::Endpoint { message, .. } => {
                f.write_str(message)
            }
            Error::Unreachable { start, goal } => write!(
                f,
                "goal (cell {}) is unreachable from start (cell {})",
                goal + 1,
                start + 1
            ),
            Error::Report { line, message } => match line {
                Some(l) => write!(f, "run report, line {l}: {message}"),
                None => write!(f, "run report: {message}"),
            },
            Error::TooLarge { cells } => write!(
                f,
                "the map has {cells} cells; a colony runs on at most {MAX_COLONY_CELLS} (2048 x 2048)"
            ),
        }
    }
}

impl std::error::Error for Error {}

/// The entry of `all` whose `name` is `s`, or the message `"{what} must be one of "a",
/// "b", got "s""` (the name tables of the rules and the exact searches read this way).
pub(crate) fn parse_named<T: Copy>(
    what: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
    s: &str,
) -> Result<T, String> {
    all.iter().copied().find(|&t| name(t) == s).ok_or_else(|| {
        let names: Vec<String> = all.iter().map(|&t| format!("{:?}", name(t))).collect();
        format!("{what} must be one of {}, got {s:?}", names.join(", "))
    })
}

impl From<ParamError> for Error {
    fn from(e: ParamError) -> Error {
        Error::Param(e)
    }
}

impl From<MapError> for Error {
    fn from(e: MapError) -> Error {
        Error::Map(e)
    }
}

#[cfg(test)]
mod tests {
    use crate::colony::params::Params;
    use crate::grid::Grid;
    use crate::session::Session;

    #[test]
    fn each_refusal_names_its_kind_and_field() {
        let mut p = Session::new(10, 10).unwrap();
        let e = p.set_cell(12, 3, true).unwrap_err();
        assert_eq!((e.kind(), e.field()), ("argument", Some("x")), "{e}");
        let e = p.set_cell(3, 10, true).unwrap_err();
        assert_eq!((e.kind(), e.field()), ("argument", Some("y")), "{e}");
        p.set_cell(5, 5, true).unwrap();
        let e = p.set_goal(5, 5).unwrap_err();
        assert_eq!((e.kind(), e.field()), ("endpoint", Some("goal")), "{e}");
        assert!(e.to_string().contains("wall"), "{e}");
        let bad = Params {
            rho: 2.0,
            ..Params::default()
        };
        let e = p.set_params(bad).unwrap_err();
        assert_eq!((e.kind(), e.field()), ("param", Some("rho")), "{e}");
        assert!(e.to_string().starts_with("rho: must be"), "{e}");
        let e = p
            .load_map_text("type octile\nheight 1\nwidth 2\nmap\n.\n")
            .unwrap_err();
        assert_eq!(e.kind(), "map", "{e}");
        assert!(e.line().is_some(), "{e}");
        let e = Session::new(0, 5).err().unwrap();
        assert_eq!((e.kind(), e.field()), ("argument", Some("width")), "{e}");
        // A wall between start and goal.
        let mut walled = Session::from_grid(Grid::new(3, 3).unwrap(), Params::default());
        for y in 0..3 {
            walled.set_cell(1, y, true).unwrap();
        }
        let e = walled.reset().unwrap_err();
        assert_eq!((e.kind(), e.field()), ("unreachable", None), "{e}");
        assert!(e.to_string().contains("unreachable"), "{e}");
        // Nothing above changed the planner's parameters.
        assert_eq!(p.params(), &Params::default());
    }
}
