//! An installed copy exports without cargo or the source tree: the `kneesim` binary and the
//! FMU libraries copied into a temporary directory (as a release archive or `cargo install`
//! lays them out) package working FMUs there, whose modelDescription is the one compiled
//! into the copied binary; `--lib` and `KNEESIM_FMU_LIB_DIR` name a library elsewhere, and a
//! missing library is reported with where it was looked for.
use crate::builder;

use fmi2::import::Fmu;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const LIBS: [&str; 2] = ["libkneelanding_fmu.so", "libhillmuscle_fmu.so"];

/// `bin/kneesim` and, when `with_libs`, the FMU libraries beside it, in a fresh directory.
pub(crate) fn install(with_libs: bool) -> (tempfile::TempDir, PathBuf) {
    let root = tempfile::Builder::new()
        .prefix("installed kneesim ")
        .tempdir()
        .unwrap();
    let bin = root.path().join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::copy(env!("CARGO_BIN_EXE_kneesim"), bin.join("kneesim")).unwrap();
    if with_libs {
        for l in LIBS {
            std::fs::copy(builder::built(l), bin.join(l)).unwrap();
        }
    }
    (root, bin.join("kneesim"))
}

/// Run the installed copy in `cwd` with no cargo on PATH and no library directory set.
fn run(exe: &Path, cwd: &Path, args: &[&str]) -> Output {
    Command::new(exe)
        .args(args)
        .current_dir(cwd)
        .env("PATH", "/usr/bin:/bin")
        .env_remove("KNEESIM_FMU_LIB_DIR")
        .env_remove("CARGO")
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn an_installed_copy_exports_working_fmus_from_the_libraries_beside_it() {
    let (root, exe) = install(true);
    for (args, name, output) in [
        (&["fmu", "export"][..], "KneeLanding", "acl.relative_strain"),
        (&["fmu", "export", "--muscle"][..], "HillMuscle", "force"),
    ] {
        let o = run(&exe, root.path(), args);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let fmu_path = root.path().join(format!("{name}.fmu"));
        let fmu = Fmu::open(&fmu_path).expect("the exported FMU opens and validates");
        assert_eq!(fmu.model_description().model_name, name);
        // The packaged modelDescription is the one the packaged binary lists.
        let listed =
            fmi2::export::read_library(&root.path().join("bin").join(if name == "KneeLanding" {
                LIBS[0]
            } else {
                LIBS[1]
            }))
            .unwrap();
        let xml = &listed
            .files
            .iter()
            .find(|(n, _)| n == "modelDescription.xml")
            .unwrap()
            .1;
        assert_eq!(
            fmu.model_description().guid,
            fmi2::ModelDescription::parse(&String::from_utf8_lossy(xml), "listed")
                .unwrap()
                .guid
        );
        // It runs: the installed copy hosts it and writes finite outputs.
        let csv = root.path().join(format!("{name}.csv"));
        let o = run(
            &exe,
            root.path(),
            &[
                "fmu",
                "run",
                fmu_path.to_str().unwrap(),
                "--stop",
                "0.02",
                "--output",
                csv.to_str().unwrap(),
            ],
        );
        assert!(o.status.success(), "{name} run: {}", stderr(&o));
        let text = std::fs::read_to_string(&csv).unwrap();
        let header = text.lines().next().unwrap();
        assert!(
            header
                .split(',')
                .any(|h| h.trim_matches('"').contains(output)),
            "{name}: no `{output}` column in {header}"
        );
        let rows: Vec<&str> = text.lines().skip(1).collect();
        assert!(rows.len() >= 2, "{name}: {} rows", rows.len());
        for r in rows {
            for v in r.split(',') {
                assert!(
                    v.parse::<f64>().is_ok_and(f64::is_finite),
                    "{name}: `{v}` in {r}"
                );
            }
        }
    }
}

#[test]
fn a_library_elsewhere_is_found_with_lib_or_the_environment_and_a_missing_one_is_named() {
    let (root, exe) = install(false);
    let o = run(&exe, root.path(), &["fmu", "export"]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("libkneelanding_fmu.so was not found")
            && e.contains(&root.path().join("bin").display().to_string())
            && e.contains("--lib")
            && e.contains("KNEESIM_FMU_LIB_DIR"),
        "{e}"
    );
    let lib = builder::built(LIBS[0]);
    let o = run(
        &exe,
        root.path(),
        &[
            "fmu",
            "export",
            "--lib",
            lib.to_str().unwrap(),
            "-o",
            "a.fmu",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = Command::new(&exe)
        .args(["fmu", "export", "-o", "b.fmu"])
        .current_dir(root.path())
        .env("KNEESIM_FMU_LIB_DIR", lib.parent().unwrap())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["a.fmu", "b.fmu"] {
        let fmu = Fmu::open(root.path().join(f)).unwrap();
        assert_eq!(fmu.model_description().model_name, "KneeLanding");
    }
}
