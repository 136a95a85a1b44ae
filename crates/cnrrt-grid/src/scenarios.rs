//! Scenario files (docs/conventions.md "Scenario files"): the one reader and the one writer
//! of `fixtures/maps/scenarios.json` and `fixtures/families/<family>/scenarios.json`.
//!
//! ```
//! use cnrrt_grid::generate::Scenario;
//! use cnrrt_grid::scenarios::load_scenarios;
//! let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/maps");
//! let scenarios: Vec<Scenario> = load_scenarios(dir.join("scenarios.json")).unwrap();
//! assert_eq!(scenarios.len(), 18);
//! ```
use crate::families::FamilyScenario;
use crate::generate::Scenario;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};

/// An entry of a scenario file: [`Scenario`] (the benchmark maps) or [`FamilyScenario`]
/// (a map family). Sealed: the two file kinds are the format.
pub trait ScenarioFormat: Serialize + DeserializeOwned + sealed::Sealed {
    /// What a file of these entries holds, for error messages.
    const EXPECTED: &'static str;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::Scenario {}
    impl Sealed for super::FamilyScenario {}
}

impl ScenarioFormat for Scenario {
    const EXPECTED: &'static str = "a JSON array of {\"map\", \"density\", \"start\": [x, y], \"goal\": [x, y], \"margin\"} objects (\"seed\" optional)";
}

impl ScenarioFormat for FamilyScenario {
    const EXPECTED: &'static str = "a JSON array of {\"map\", \"family\", \"start\": [x, y], \"goal\": [x, y], \"margin\", \"seed\"} objects";
}

/// Why a scenario file could not be read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario file {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not a scenario file of the kind asked for.
    #[error("scenario file {}: expected {expected}: {source}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// What the file should hold ([`ScenarioFormat::EXPECTED`]).
        expected: &'static str,
        /// Where and why parsing stopped.
        source: serde_json::Error,
    },
}

/// Reads the scenario file at `path`; the entry type says which kind it is.
///
/// ```
/// use cnrrt_grid::families::FamilyScenario;
/// use cnrrt_grid::scenarios::{load_scenarios, ScenarioError};
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
/// let maze: Vec<FamilyScenario> = load_scenarios(dir.join("families/maze/scenarios.json")).unwrap();
/// assert_eq!(maze.len(), 20);
/// // The benchmark file has no `family`: a typed error naming the file and the format.
/// let err = load_scenarios::<FamilyScenario>(dir.join("maps/scenarios.json")).unwrap_err();
/// assert!(matches!(err, ScenarioError::Parse { .. }));
/// assert!(err.to_string().contains("maps/scenarios.json") && err.to_string().contains("\"family\""));
/// ```
pub fn load_scenarios<T: ScenarioFormat>(path: impl AsRef<Path>) -> Result<Vec<T>, ScenarioError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|source| ScenarioError::Parse {
        path: path.to_path_buf(),
        expected: T::EXPECTED,
        source,
    })
}

/// `scenarios` as the text of a scenario file: a JSON array, one compact object per line.
///
/// ```
/// use cnrrt_grid::generate::{Density, Scenario};
/// use cnrrt_grid::scenarios::scenarios_to_json;
/// let s = Scenario { map: "hard/map1.png".into(), density: Density::Hard,
///     start: [1.0, 2.0], goal: [3.0, 4.0], margin: 2.0, seed: None };
/// let text = scenarios_to_json(&[s.clone()]);
/// assert_eq!(serde_json::from_str::<Vec<Scenario>>(&text).unwrap(), vec![s]);
/// ```
pub fn scenarios_to_json<T: ScenarioFormat>(scenarios: &[T]) -> String {
    let lines: Vec<String> = scenarios
        .iter()
        // Plain structs of strings, numbers and enums: serde_json cannot fail on them.
        .map(|s| serde_json::to_string(s).expect("a scenario always serialises"))
        .collect();
    if lines.is_empty() {
        return "[]\n".to_string();
    }
    format!("[\n  {}\n]\n", lines.join(",\n  "))
}
