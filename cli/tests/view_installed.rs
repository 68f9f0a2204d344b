//! An installed or copied `kneesim` finds the meshes of view.html at run time, never where it
//! was built: in `$KNEESIM_DATA_DIR`, else in `data/` or `share/kneesim/data/` beside the
//! executable or above it. Without them a run still writes its results, and the warning (and
//! `kneesim view`'s error) says where it looked.
use std::path::{Path, PathBuf};
use std::process::Output;

use crate::fmu_export_installed::install;

const MESHES: [&str; 5] = [
    "femur-subchondral-bone",
    "tibia-bone",
    "tibia-cartilage",
    "patella-bone",
    "patella-cartilage",
];

/// The repository's data folder.
fn repo_data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../data")
}

/// The meshes the view reads, copied into `data/lenhart2015`.
fn copy_meshes(data: &Path) {
    let to = data.join("lenhart2015");
    std::fs::create_dir_all(&to).unwrap();
    for m in MESHES {
        let f = format!("lenhart2015-R-{m}.stl");
        std::fs::copy(repo_data().join("lenhart2015").join(&f), to.join(&f)).unwrap();
    }
}

/// `kneesim ARGS` in `cwd`, with `KNEESIM_DATA_DIR` set to `data_dir` or unset.
fn run(exe: &Path, cwd: &Path, args: &[&str], data_dir: Option<&Path>) -> Output {
    let mut c = std::process::Command::new(exe);
    c.args(args).current_dir(cwd).env_remove("KNEESIM_DATA_DIR");
    if let Some(d) = data_dir {
        c.env("KNEESIM_DATA_DIR", d);
    }
    c.output().unwrap()
}

fn simulate(exe: &Path, cwd: &Path, out: &str, data_dir: Option<&Path>) -> (PathBuf, String) {
    let o = run(
        exe,
        cwd,
        &["simulate", "--t-end", "0.015", "--out", out],
        data_dir,
    );
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{err}");
    (cwd.join(out).join("view.html"), err)
}

#[test]
fn an_installed_copy_finds_the_meshes_at_run_time() {
    // `bin/kneesim` alone in a fresh directory, far from the build tree.
    let (root, exe) = install(false);
    let r = root.path();

    // Nothing near the copy: the results are written, the view is not, and the warning names
    // the folders looked in and the variable.
    let (view, err) = simulate(&exe, r, "bare", None);
    assert!(!view.exists());
    assert!(r.join("bare/summary.json").is_file());
    let beside = r.join("bin/data");
    assert!(err.contains("no view.html written"), "{err}");
    assert!(err.contains(&beside.display().to_string()), "{err}");
    assert!(err.contains("KNEESIM_DATA_DIR"), "{err}");
    let o = run(&exe, r, &["view", "bare"], None);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains(&beside.display().to_string()));

    // An installed layout, share/kneesim/data beside bin/: the view is written, with the
    // meshes embedded (about 1.5 MB), and `kneesim view` draws it again from the folder.
    copy_meshes(&r.join("share/kneesim/data"));
    let (view, err) = simulate(&exe, r, "installed", None);
    assert!(view.is_file(), "{err}");
    assert!(std::fs::metadata(&view).unwrap().len() > 500_000);
    std::fs::remove_file(&view).unwrap();
    let o = run(&exe, r, &["view", "installed"], None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(view.is_file());

    // KNEESIM_DATA_DIR wins: one without the meshes is named in the warning, not passed over.
    let empty = r.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let (view, err) = simulate(&exe, r, "empty_var", Some(&empty));
    assert!(!view.exists());
    assert!(err.contains(&empty.display().to_string()), "{err}");
    let (view, err) = simulate(&exe, r, "var", Some(&repo_data()));
    assert!(view.is_file(), "{err}");
}
