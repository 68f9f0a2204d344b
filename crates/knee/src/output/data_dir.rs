//! Where kneesim's data folder (the repository's `data/`, with the Lenhart 2015 meshes in
//! `lenhart2015/`) is at run time. Nothing is fixed at build time, so that an installed
//! binary, a copied one and the Python package find it as the build tree does.
use std::path::{Path, PathBuf};

/// The environment variable that names the data folder (the one holding `lenhart2015/`).
pub const DATA_DIR_VAR: &str = "KNEESIM_DATA_DIR";

/// The data folder could not be found.
#[derive(Debug, thiserror::Error)]
#[error(
    "the kneesim data folder (with lenhart2015/) was not found: looked in {tried}; set {DATA_DIR_VAR} to the repository's data/ folder"
)]
pub struct DataDirNotFound {
    /// The folders looked in, in order.
    pub tried: String,
}

/// The folders looked in beside the executable `exe`: from its directory up to the root,
/// `data/` and `share/kneesim/data/` in each (an installed `bin/kneesim` beside `data/` or
/// `share/`, the build tree's `target/debug/kneesim` under the repository).
pub fn candidates(exe: &Path) -> Vec<PathBuf> {
    let dir = exe.parent().unwrap_or(exe);
    dir.ancestors()
        .flat_map(|a| [a.join("data"), a.join("share/kneesim/data")])
        .collect()
}

/// `$KNEESIM_DATA_DIR` when it is set (a folder without `lenhart2015/` there is an error, not
/// a fall-through); else the first of [`candidates`] of the running executable that holds
/// `lenhart2015/`. (The Python package sets the variable to its own data when it is unset.)
pub fn find_data_dir() -> Result<PathBuf, DataDirNotFound> {
    let all = match std::env::var_os(DATA_DIR_VAR) {
        Some(e) => vec![PathBuf::from(e)],
        None => std::env::current_exe()
            .map(|e| candidates(&e))
            .unwrap_or_default(),
    };
    all.iter()
        .find(|d| d.join("lenhart2015").is_dir())
        .cloned()
        .ok_or_else(|| DataDirNotFound {
            tried: all
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// The Lenhart 2015 meshes: `lenhart2015/` in [`find_data_dir`].
pub fn default_mesh_dir() -> Result<PathBuf, DataDirNotFound> {
    find_data_dir().map(|d| d.join("lenhart2015"))
}
