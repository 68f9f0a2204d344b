//! `kneesim test ...`: the standard virtual knee tests on intact and ligament-cut knees.
use std::path::{Path, PathBuf};

use super::CliResult;
use clap::{Args, Subcommand};
use kneesim::model::LoadedModel;
use kneesim::vkt::knees::LigamentEdit;
use kneesim::vkt::protocols::TestKind;
use kneesim::vkt::{Bench, FixtureOptions, Knees, bench, output, plot};

/// Options shared by every test.
#[derive(Args, Debug, Clone)]
pub struct Common {
    /// Model file (TOML); the built-in Shin 2007 model when absent.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Bundles removed in the comparison knee (comma-separated; ACL, PCL, MCL, CAP name all
    /// their bundles).
    #[arg(long, default_value = "ACLa,ACLp")]
    cut: String,
    /// Scale a bundle's stiffness in both knees, NAME=FACTOR (repeatable; 0 cuts it).
    #[arg(long = "scale", value_name = "NAME=FACTOR")]
    scale: Vec<String>,
    /// Run only one knee: `intact` (the model as given) or `cut`.
    #[arg(long, value_parser = ["intact", "cut"])]
    only: Option<String>,
    /// Output directory (created); files are named by the test.
    #[arg(long, default_value = "results/test")]
    out: PathBuf,
    /// Ramp steps per load direction.
    #[arg(long, default_value_t = 20)]
    steps: usize,
    /// Constant quadriceps tension that seats the patella [N].
    #[arg(long, default_value_t = 20.0)]
    quadriceps: f64,
    /// Also load the hamstring and gastrocnemius cables with their model pretensions.
    #[arg(long)]
    muscles: bool,
    /// Leave out the extensor mechanism (patella, patellar tendon, quadriceps): only the tibia
    /// is solved. Default for passive flexion (see `--with-patella`).
    #[arg(long)]
    no_patella: bool,
}

#[derive(Args, Debug, Clone)]
pub struct DrawerArgs {
    /// Flexion angle held by the fixture [deg].
    #[arg(long, default_value_t = 25.0)]
    flexion: f64,
    /// Largest drawer force [N]; 134 N is the clinical KT-1000 load.
    #[arg(long, default_value_t = 134.0)]
    force: f64,
    /// Also run the posterior drawer (0 → −force).
    #[arg(long)]
    posterior: bool,
    /// Compressive preload along the tibial axis [N].
    #[arg(long, default_value_t = 0.0)]
    compression: f64,
    #[command(flatten)]
    common: Common,
}

#[derive(Args, Debug, Clone)]
pub struct VarusValgusArgs {
    /// Flexion angle held by the fixture [deg].
    #[arg(long, default_value_t = 25.0)]
    flexion: f64,
    /// Largest valgus and varus moment [N m].
    #[arg(long, default_value_t = 10.0)]
    moment: f64,
    /// Compressive preload along the tibial axis [N].
    #[arg(long, default_value_t = 0.0)]
    compression: f64,
    #[command(flatten)]
    common: Common,
}

#[derive(Args, Debug, Clone)]
pub struct InternalExternalArgs {
    /// Flexion angle held by the fixture [deg].
    #[arg(long, default_value_t = 25.0)]
    flexion: f64,
    /// Largest internal and external torque [N m].
    #[arg(long, default_value_t = 5.0)]
    torque: f64,
    /// Compressive preload along the tibial axis [N].
    #[arg(long, default_value_t = 0.0)]
    compression: f64,
    #[command(flatten)]
    common: Common,
}

#[derive(Args, Debug, Clone)]
pub struct PassiveFlexionArgs {
    /// First flexion angle of the range [deg].
    #[arg(long, default_value_t = 0.0)]
    from: f64,
    /// Last flexion angle of the range [deg].
    #[arg(long, default_value_t = 90.0)]
    to: f64,
    /// Small compressive load along the tibial axis [N].
    #[arg(long, default_value_t = 20.0)]
    compression: f64,
    /// Flexion steps over the range.
    #[arg(long, default_value_t = 90)]
    flexion_steps: usize,
    /// Include the patella, tendon and quadriceps (20 N; the cable wraps the distal-femur
    /// cylinder, so the path completes to 120°). Off by default: the tibia alone is solved.
    #[arg(long)]
    with_patella: bool,
    #[command(flatten)]
    common: Common,
}

#[derive(Subcommand, Debug)]
pub enum TestCommand {
    /// Anterior (and posterior) drawer: force ramp on the tibia at a held flexion.
    Drawer(DrawerArgs),
    /// Varus-valgus moment ramp at a held flexion.
    VarusValgus(VarusValgusArgs),
    /// Internal-external torque ramp at a held flexion.
    InternalExternal(InternalExternalArgs),
    /// Passive flexion (default 0° to 90°) under a small compressive load.
    PassiveFlexion(PassiveFlexionArgs),
}

/// The base model: the file plus `--scale` edits.
fn base_model(c: &Common) -> Result<LoadedModel, Box<dyn std::error::Error + Send + Sync>> {
    let mut base = match &c.model {
        Some(p) => LoadedModel::from_file(p)?,
        None => LoadedModel::default_shin2007(),
    };
    for s in &c.scale {
        LigamentEdit::parse_scale(s)?.apply(&mut base)?;
    }
    Ok(base)
}

fn execute(kind: TestKind, compression: f64, steps: usize, patella: bool, c: &Common) -> CliResult {
    let bench = Bench {
        kind,
        cut: c.cut.clone(),
        knees: match c.only.as_deref() {
            Some("intact") => Knees::IntactOnly,
            Some("cut") => Knees::CutOnly,
            _ => Knees::Both,
        },
        options: FixtureOptions {
            quadriceps_n: c.quadriceps,
            muscles: c.muscles,
            patella,
            ..FixtureOptions::default()
        },
        compression_n: compression,
        steps,
    };
    let base = base_model(c)?;
    let run = bench::run(&base, &bench, &|line| eprintln!("{line}"))?;
    std::fs::create_dir_all(&c.out).map_err(|e| format!("{}: {e}", c.out.display()))?;
    let name = kind.name();
    let csv = c.out.join(format!("{name}.csv"));
    let png = c.out.join(format!("{name}.png"));
    let sum = c.out.join(format!("{name}-summary.json"));
    output::write_csv(&csv, &run.results)?;
    plot::write_png(&png, &run.results)?;
    let model = c
        .model
        .as_deref()
        .map(Path::display)
        .map(|d| d.to_string())
        .unwrap_or_else(|| kneesim::model::DEFAULT_MODEL_NAME.to_string());
    let summary = output::summary(&run.results, bench::setup(&model, &bench, &run));
    output::write_json(&sum, &summary)?;
    outln!(
        "{}",
        serde_json::to_string_pretty(&summary["comparison"]).unwrap_or_default()
    )?;
    outln!(
        "wrote {}, {}, {}",
        csv.display(),
        png.display(),
        sum.display()
    )?;
    Ok(())
}

/// Entry point used by `cli::main`.
pub fn run(c: TestCommand) -> CliResult {
    match c {
        TestCommand::Drawer(a) => {
            let kind = TestKind::Drawer {
                flexion_deg: a.flexion,
                force_n: a.force,
                posterior: a.posterior,
            };
            execute(
                kind,
                a.compression,
                a.common.steps,
                !a.common.no_patella,
                &a.common,
            )
        }
        TestCommand::VarusValgus(a) => execute(
            TestKind::VarusValgus {
                flexion_deg: a.flexion,
                moment_nm: a.moment,
            },
            a.compression,
            a.common.steps,
            !a.common.no_patella,
            &a.common,
        ),
        TestCommand::InternalExternal(a) => execute(
            TestKind::InternalExternal {
                flexion_deg: a.flexion,
                torque_nm: a.torque,
            },
            a.compression,
            a.common.steps,
            !a.common.no_patella,
            &a.common,
        ),
        TestCommand::PassiveFlexion(a) => execute(
            TestKind::PassiveFlexion {
                from_deg: a.from,
                to_deg: a.to,
            },
            a.compression,
            a.flexion_steps,
            a.with_patella && !a.common.no_patella,
            &a.common,
        ),
    }
}
