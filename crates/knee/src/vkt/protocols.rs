//! The tests: each settles the knee at its flexion under the preload, then ramps the test
//! load in equal steps, solving a static equilibrium at each (continuation from the previous
//! one). Passive flexion ramps the prescribed flexion instead.
use serde::Serialize;

use super::VktError;
use super::fixture::{BenchLoad, Fixture, Solved};
use super::record::{Kinematics, Sample, kinematics};

/// Largest flexion step while settling at the test's flexion (rad): 2.5°.
const SETTLE_STEP: f64 = 2.5 * std::f64::consts::PI / 180.0;

/// Which test and its parameters (degrees, N, N m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "test", rename_all = "kebab-case")]
pub enum TestKind {
    /// Anterior drawer 0 → `force`; with `posterior`, also 0 → −`force`.
    Drawer {
        flexion_deg: f64,
        force_n: f64,
        posterior: bool,
    },
    /// Valgus 0 → +`moment`, varus 0 → −`moment`.
    VarusValgus { flexion_deg: f64, moment_nm: f64 },
    /// Internal 0 → +`torque`, external 0 → −`torque`.
    InternalExternal { flexion_deg: f64, torque_nm: f64 },
    /// Flexion from `from_deg` to `to_deg`.
    PassiveFlexion { from_deg: f64, to_deg: f64 },
}

impl TestKind {
    /// Short name, used in file names.
    pub fn name(&self) -> &'static str {
        match self {
            TestKind::Drawer { .. } => "drawer",
            TestKind::VarusValgus { .. } => "varus-valgus",
            TestKind::InternalExternal { .. } => "internal-external",
            TestKind::PassiveFlexion { .. } => "passive-flexion",
        }
    }

    /// The ramped quantity's label with its unit.
    pub fn load_label(&self) -> &'static str {
        match self {
            TestKind::Drawer { .. } => "anterior force [N]",
            TestKind::VarusValgus { .. } => "valgus moment [N m]",
            TestKind::InternalExternal { .. } => "internal torque [N m]",
            TestKind::PassiveFlexion { .. } => "flexion [deg]",
        }
    }

    /// The ramped load's CSV column: name, SI unit, and the factor from the samples' unit
    /// (N, N m, degrees) to SI.
    pub fn load_column(&self) -> (&'static str, &'static str, f64) {
        match self {
            TestKind::Drawer { .. } => ("load.anterior_force", "N", 1.0),
            TestKind::VarusValgus { .. } => ("load.valgus_moment", "N.m", 1.0),
            TestKind::InternalExternal { .. } => ("load.internal_moment", "N.m", 1.0),
            TestKind::PassiveFlexion { .. } => {
                ("fixture.flexion", "rad", std::f64::consts::PI / 180.0)
            }
        }
    }
}

/// One direction of a ramp.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// "anterior", "posterior", "valgus", "varus", "internal", "external", "flexion".
    pub name: String,
    pub samples: Vec<Sample>,
}

/// The result of one test on one knee.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TestResult {
    pub kind: TestKind,
    pub knee: String,
    /// Compressive preload along the tibial axis during the whole test (N).
    pub compression_n: f64,
    pub steps: usize,
    /// The unloaded equilibrium the relative kinematics refer to.
    pub reference: Kinematics,
    pub branches: Vec<Branch>,
}

impl TestResult {
    pub fn branch(&self, name: &str) -> Option<&Branch> {
        self.branches.iter().find(|b| b.name == name)
    }
    /// Largest equilibrium residual of every sample (N).
    pub fn max_residual(&self) -> f64 {
        self.branches
            .iter()
            .flat_map(|b| b.samples.iter())
            .map(|s| s.residual_norm_n)
            .fold(0.0, f64::max)
    }
}

/// Ramps `load(v)` for v = 0, v_end/n, …, v_end from the settled `start`.
fn ramp(
    fixture: &Fixture,
    test: &str,
    start: &Solved,
    reference: &Kinematics,
    v_end: f64,
    steps: usize,
    load: impl Fn(f64) -> BenchLoad,
) -> Result<Vec<Sample>, VktError> {
    let mut cur = start.clone();
    let mut v_prev = 0.0;
    let mut out = vec![Sample::new(0.0, start, reference)];
    for k in 1..=steps {
        let v = v_end * k as f64 / steps as f64;
        let s = fixture
            .solve_from(&cur, &load(v_prev), &load(v))
            .map_err(|e| VktError::Step {
                test: test.into(),
                what: "load".into(),
                value: v,
                source: Box::new(e),
            })?;
        out.push(Sample::new(v, &s, reference));
        cur = s;
        v_prev = v;
    }
    Ok(out)
}

/// The compressive preload alone.
fn preload(compression_n: f64) -> BenchLoad {
    BenchLoad {
        compression: compression_n,
        ..BenchLoad::default()
    }
}

/// The unloaded equilibrium (under the compressive preload only) at `flexion_deg`, settled
/// the way every test settles: the pose the test's relative kinematics refer to.
pub fn rest(
    fixture: &Fixture,
    flexion_deg: f64,
    compression_n: f64,
) -> Result<Kinematics, VktError> {
    let s = fixture.settle(
        flexion_deg.to_radians(),
        &preload(compression_n),
        SETTLE_STEP,
    )?;
    Ok(kinematics(&s))
}

/// Runs a test with `steps` ramp steps per direction and a compressive preload.
pub fn run(
    fixture: &Fixture,
    kind: TestKind,
    knee: &str,
    compression_n: f64,
    steps: usize,
) -> Result<TestResult, VktError> {
    let pre = preload(compression_n);
    let test = kind.name();
    let two_sided = |flexion_deg: f64,
                     end: f64,
                     names: [&str; 2],
                     f: fn(BenchLoad, f64) -> BenchLoad,
                     both: bool| {
        let start = fixture.settle(flexion_deg.to_radians(), &pre, SETTLE_STEP)?;
        let reference = kinematics(&start);
        let mut branches = vec![Branch {
            name: names[0].into(),
            samples: ramp(fixture, test, &start, &reference, end, steps, |v| f(pre, v))?,
        }];
        if both {
            branches.push(Branch {
                name: names[1].into(),
                samples: ramp(fixture, test, &start, &reference, -end, steps, |v| {
                    f(pre, v)
                })?,
            });
        }
        Ok::<_, VktError>((reference, branches))
    };
    let (reference, branches) = match kind {
        TestKind::Drawer {
            flexion_deg,
            force_n,
            posterior,
        } => two_sided(
            flexion_deg,
            force_n,
            ["anterior", "posterior"],
            |p, v| BenchLoad {
                anterior_force: v,
                ..p
            },
            posterior,
        )?,
        TestKind::VarusValgus {
            flexion_deg,
            moment_nm,
        } => two_sided(
            flexion_deg,
            moment_nm,
            ["valgus", "varus"],
            |p, v| BenchLoad {
                valgus_moment: v,
                ..p
            },
            true,
        )?,
        TestKind::InternalExternal {
            flexion_deg,
            torque_nm,
        } => two_sided(
            flexion_deg,
            torque_nm,
            ["internal", "external"],
            |p, v| BenchLoad {
                internal_moment: v,
                ..p
            },
            true,
        )?,
        TestKind::PassiveFlexion { from_deg, to_deg } => {
            let start = fixture.settle(from_deg.to_radians(), &pre, SETTLE_STEP)?;
            let reference = kinematics(&start);
            let mut samples = vec![Sample::new(from_deg, &start, &reference)];
            let mut cur = start;
            for k in 1..=steps {
                let deg = from_deg + (to_deg - from_deg) * k as f64 / steps as f64;
                let s = fixture
                    .flex_from(&cur, deg.to_radians(), &pre)
                    .map_err(|e| VktError::Step {
                        test: test.into(),
                        what: "flexion (deg)".into(),
                        value: deg,
                        source: Box::new(e),
                    })?;
                samples.push(Sample::new(deg, &s, &reference));
                cur = s;
            }
            (
                reference,
                vec![Branch {
                    name: "flexion".into(),
                    samples,
                }],
            )
        }
    };
    Ok(TestResult {
        kind,
        knee: knee.to_string(),
        compression_n,
        steps,
        reference,
        branches,
    })
}
