//! `kneesim view RUN_DIR`: (re)writes the 3D view of a run folder from what the folder holds.
use std::path::PathBuf;

use clap::Args;
use kneesim::output::{Meshes, default_mesh_dir, write_view_of};

use super::CliResult;

#[derive(Args, Debug)]
pub struct ViewArgs {
    /// A run folder of `kneesim simulate`, `validate` (its `validation/`, `posterior_r*/`) or
    /// `sweep` (one per value): it holds model.toml, timeseries.csv and poses.csv.
    pub run_dir: PathBuf,
    /// Directory of the Lenhart 2015 meshes (lenhart2015-R-*.stl) [default: lenhart2015/ in
    /// $KNEESIM_DATA_DIR, else in data/ or share/kneesim/data/ beside this program or above it]
    #[arg(long, value_name = "DIR")]
    pub meshes: Option<PathBuf>,
}

pub fn run(a: ViewArgs) -> CliResult {
    let dir = match a.meshes {
        Some(d) => d,
        None => default_mesh_dir()?,
    };
    let meshes = Meshes::load(&dir)?;
    let view = write_view_of(&a.run_dir, &meshes)?;
    outln!("wrote {}", view.display())?;
    Ok(())
}
