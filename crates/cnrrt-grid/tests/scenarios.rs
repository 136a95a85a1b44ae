//! Scenario files that are not scenario files: a typed error that names the file and the
//! format, never a panic.
use cnrrt_grid::families::FamilyScenario;
use cnrrt_grid::generate::{Density, Scenario};
use cnrrt_grid::scenarios::{ScenarioError, load_scenarios, scenarios_to_json};
use std::path::PathBuf;

/// A fresh file `name` holding `text`, in a folder of this test process.
fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cnrrt-grid-scenarios-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn parse_error(name: &str, text: &str) -> String {
    let path = file(name, text);
    let err = load_scenarios::<Scenario>(&path).unwrap_err();
    assert!(
        matches!(err, ScenarioError::Parse { .. }),
        "{name}: {err:?}"
    );
    let message = err.to_string();
    assert!(message.contains(&*path.to_string_lossy()), "{message}");
    assert!(message.contains("a JSON array of"), "{message}");
    message
}

#[test]
fn bad_files_are_typed_errors_naming_the_file_and_the_format() {
    parse_error("not-json.json", "this is not JSON");
    parse_error("object.json", r#"{"map": "a.png"}"#);
    let missing = parse_error(
        "no-goal.json",
        r#"[{"map": "a.png", "density": "hard", "start": [1, 2], "margin": 2}]"#,
    );
    assert!(missing.contains("goal"), "{missing}");
    let density = parse_error(
        "density.json",
        r#"[{"map": "a.png", "density": "dense", "start": [1, 2], "goal": [3, 4], "margin": 2}]"#,
    );
    assert!(density.contains("dense"), "{density}");
    parse_error(
        "point.json",
        r#"[{"map": "a.png", "density": "hard", "start": [1], "goal": [3, 4], "margin": 2}]"#,
    );

    let absent = std::env::temp_dir().join("cnrrt-grid-no-such-folder/scenarios.json");
    let err = load_scenarios::<Scenario>(&absent).unwrap_err();
    assert!(matches!(err, ScenarioError::Read { .. }), "{err:?}");
    assert!(
        err.to_string().contains("cnrrt-grid-no-such-folder"),
        "{err}"
    );
}

#[test]
fn a_written_file_reads_back_and_the_kinds_are_not_confused() {
    let s = Scenario {
        map: "hard/map1.png".into(),
        density: Density::Hard,
        start: [1.0, 2.0],
        goal: [3.0, 4.0],
        margin: 2.0,
        seed: None,
    };
    let path = file("written.json", &scenarios_to_json(std::slice::from_ref(&s)));
    assert_eq!(load_scenarios::<Scenario>(&path).unwrap(), vec![s]);
    let err = load_scenarios::<FamilyScenario>(&path).unwrap_err();
    assert!(err.to_string().contains("\"family\""), "{err}");
    let empty = file("empty.json", &scenarios_to_json::<Scenario>(&[]));
    assert_eq!(load_scenarios::<Scenario>(&empty).unwrap(), vec![]);
}
