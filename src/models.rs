//! Finding the shipped guidance model without configuration.
use std::path::{Path, PathBuf};

/// The shipped model's file name.
pub const MODEL_FILE: &str = "guidance.onnx";
/// The environment variable that names a model file, overriding the lookup.
pub const MODEL_ENV: &str = "CNRRT_MODEL";

/// The places [`find_model`] looks, in order (docs/decisions.md, "model lookup"):
/// 1. `explicit`, when given (a `--model` argument, say): nothing else is tried;
/// 2. the file named by `$CNRRT_MODEL`, when set: nothing else is tried either, so a wrong
///    path is an error rather than a silent fallback to another model;
/// 3. `fixtures/models/guidance.onnx` under the current directory (running from the
///    repository root);
/// 4. the same path next to the running executable and up to four folders above it
///    (`target/release/cnrrt`, `target/release/examples/…` inside a checkout);
/// 5. the same path in the checkout this crate was built from.
///
/// ```
/// let places = cnrrt::models::candidates(Some(std::path::Path::new("my.onnx")));
/// assert_eq!(places, vec![std::path::PathBuf::from("my.onnx")]);
/// assert!(cnrrt::models::candidates(None).len() >= 2);
/// ```
pub fn candidates(explicit: Option<&Path>) -> Vec<PathBuf> {
    if let Some(p) = explicit {
        return vec![p.to_path_buf()];
    }
    let relative = Path::new("fixtures").join("models").join(MODEL_FILE);
    if let Some(p) = std::env::var_os(MODEL_ENV) {
        return vec![PathBuf::from(p)];
    }
    let mut places = vec![relative.clone()];
    if let Ok(exe) = std::env::current_exe() {
        for dir in exe.ancestors().skip(1).take(5) {
            places.push(dir.join(&relative));
        }
    }
    places.push(Path::new(env!("CARGO_MANIFEST_DIR")).join(&relative));
    places.dedup();
    places
}

/// The first existing file among [`candidates`], or an error listing every place tried.
///
/// ```
/// let err = cnrrt::models::find_model(Some(std::path::Path::new("/no/such/model.onnx"))).unwrap_err();
/// assert!(err.to_string().contains("/no/such/model.onnx"));
/// ```
pub fn find_model(explicit: Option<&Path>) -> Result<PathBuf, crate::PlanError> {
    let places = candidates(explicit);
    match places.iter().find(|p| p.is_file()).cloned() {
        Some(found) => Ok(found),
        None => Err(crate::PlanError::ModelNotFound(places)),
    }
}

#[cfg(feature = "neural")]
/// Loads the model found by [`crate::models::find_model`] (`explicit` overrides the lookup).
///
/// ```no_run
/// let predictor = cnrrt::load_predictor(None)?;
/// # Ok::<(), cnrrt::PlanError>(())
/// ```
pub fn load_predictor(explicit: Option<&Path>) -> Result<crate::Predictor, crate::PlanError> {
    let path = crate::models::find_model(explicit)?;
    Ok(crate::Predictor::load(path)?)
}
