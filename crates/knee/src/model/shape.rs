//! The shape of a model file beyond what serde checks: an array of fixed length (a point
//! `[x, y, z]`, three moments of inertia) read from a longer TOML array would silently drop
//! the extra elements, so every array of the text must have the length it has in the model
//! read from it.
use super::ModelError;
use super::schema::Model;

/// Compares every array of `text` (already parsed into `model`) with the same key of the
/// model written back; `file` names the source in the error.
pub fn check_array_lengths(text: &str, model: &Model, file: &str) -> Result<(), ModelError> {
    let err = |message: String| ModelError::Parse {
        file: file.to_string(),
        message,
    };
    let read: toml::Table =
        toml::from_str(text).map_err(|e: toml::de::Error| err(e.to_string()))?;
    let back = toml::Value::try_from(model).map_err(|e| err(e.to_string()))?;
    compare(&toml::Value::Table(read), &back, "").map_err(|(key, message)| ModelError::Invalid {
        file: file.to_string(),
        key,
        message,
    })
}

fn compare(read: &toml::Value, back: &toml::Value, key: &str) -> Result<(), (String, String)> {
    let child = |k: &str| {
        if key.is_empty() {
            k.to_string()
        } else {
            format!("{key}.{k}")
        }
    };
    match (read, back) {
        (toml::Value::Table(r), toml::Value::Table(b)) => r
            .iter()
            .filter_map(|(k, v)| b.get(k).map(|w| (k, v, w)))
            .try_for_each(|(k, v, w)| compare(v, w, &child(k))),
        (toml::Value::Array(r), toml::Value::Array(b)) => {
            if r.len() != b.len() {
                return Err((
                    key.to_string(),
                    format!(
                        "has {} elements, expected {} (extra elements would be ignored)",
                        r.len(),
                        b.len()
                    ),
                ));
            }
            r.iter()
                .zip(b)
                .enumerate()
                .try_for_each(|(i, (v, w))| compare(v, w, &child(&i.to_string())))
        }
        _ => Ok(()),
    }
}
