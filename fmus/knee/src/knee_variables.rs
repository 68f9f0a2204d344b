//! The one variable table of KneeLanding.fmu: inputs (the fields of [`Inputs`]), parameters
//! (each mapped to a model-file key of [`LoadedModel::set_param`]) and outputs (every
//! [`Session::channels`] channel, same names).
use fmi2::export::{Variable, VariableTable};
use kneesim::model::{CABLE_NAMES, LIGAMENT_NAMES, LoadedModel};
use kneesim::sim::{Inputs, Session};
use std::sync::OnceLock;

/// How a parameter value reaches the model file.
#[derive(Debug, Clone, PartialEq)]
pub enum Apply {
    /// `key` = value × factor (unit conversion from the SI variable to the file's unit).
    Set(String, f64),
    /// The FMU's own switch: play the model's impact profile (see [`crate::knee_fmu`]).
    BuiltinProfile,
}

/// A parameter of the knee FMU.
#[derive(Debug, Clone)]
pub struct KneeParam {
    pub vr: u32,
    pub start: f64,
    pub apply: Apply,
}

/// Value references of the knee FMU.
#[derive(Debug, Clone)]
pub struct KneeVrs {
    pub impact: u32,
    pub posterior: u32,
    pub valgus: u32,
    pub internal: u32,
    pub cables: [u32; 5],
    pub params: Vec<KneeParam>,
    /// Value reference of the first output; outputs follow in channel order.
    pub first_output: u32,
}

/// Name of the Boolean switch of the built-in impact profile.
pub const BUILTIN_PROFILE: &str = "loads.use_builtin_impact_profile";

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;
/// Declared range of `initial.flexion`, degrees: the flexions around the paper's 25° whose
/// pre-impact equilibrium the built-in start (the Lenhart 25° patella pose, interpolated to
/// the flexion) solves, checked every half degree by fmus/knee/tests/initial_flexion.rs.
/// Measured outside it (every degree over 15-35°, every 4.9° over 0-120°): no equilibrium
/// at 11.5°, 16.4°, 18°, 30-55°, 65° and most flexions beyond; a continuation from 25° in
/// 2.5° steps does not help (Newton then crawls in a soft patella mode at a residual of
/// 6e-3 instead of 1e-7).
const INITIAL_FLEXION_RANGE_DEG: (f64, f64) = (20.0, 29.0);

/// Build the table from the built-in model (start values) and the session's channels.
pub fn build() -> (VariableTable, KneeVrs) {
    let lm = LoadedModel::default_shin2007();
    let get = |k: &str| {
        lm.get_param(k)
            .unwrap_or_else(|e| panic!("built-in model: {e}"))
    };
    let mut v: Vec<Variable> = vec![
        Variable::real_input(
            "input.impact_force",
            "N",
            0.0,
            "downward impact force on the femoral slide (added to the built-in profile when that is on)",
        ),
        Variable::real_input(
            "input.posterior_force",
            "N",
            0.0,
            "posterior force at the mid plateau (loads.posterior_point_tibia_mm), tibia's posterior direction",
        ),
        Variable::real_input(
            "input.valgus_moment",
            "N.m",
            0.0,
            "external valgus moment on the tibia",
        ),
        Variable::real_input(
            "input.internal_moment",
            "N.m",
            0.0,
            "external internal-rotation moment on the tibia",
        ),
    ];
    for c in CABLE_NAMES {
        v.push(Variable::real_input(
            format!("input.cable.{c}.force"),
            "N",
            0.0,
            format!("force added to the {c} cable tension (e.g. from a muscle model FMU)"),
        ));
    }
    // (name, unit, description, start, apply)
    let mut params: Vec<(String, &'static str, String, f64, Apply)> = Vec::new();
    for l in LIGAMENT_NAMES {
        let k = get(&format!("ligaments.{l}.stiffness_n_per_mm"));
        let key = format!("ligaments.{l}.stiffness_scale");
        params.push((
            format!("ligament.{l}.stiffness_scale"),
            "1",
            format!(
                "factor on the {l} stiffness ({k} N/mm in the default model); 0 cuts the bundle"
            ),
            get(&key),
            Apply::Set(key, 1.0),
        ));
        let key = format!("ligaments.{l}.reference_strain");
        params.push((
            format!("ligament.{l}.reference_strain"),
            "1",
            format!("{l} reference strain at full extension (sets the slack length)"),
            get(&key),
            Apply::Set(key, 1.0),
        ));
    }
    for c in CABLE_NAMES {
        let key = format!("cables.{c}.pretension_n");
        let note = if c == "quadriceps" {
            " (replaced by the solved value while cable.solve_quadriceps_pretension)"
        } else {
            ""
        };
        params.push((
            format!("cable.{c}.pretension"),
            "N",
            format!("{c} cable pretension T0{note}"),
            get(&key),
            Apply::Set(key, 1.0),
        ));
        let key = format!("cables.{c}.stiffness_n_per_mm");
        params.push((
            format!("cable.{c}.stiffness"),
            "N/m",
            format!("{c} cable spring stiffness"),
            get(&key) * 1e3,
            Apply::Set(key, 1e-3),
        ));
    }
    params.push((
        "initial.flexion".into(),
        "rad",
        "knee flexion of the pre-impact equilibrium".into(),
        get("initial.flexion_deg") / DEG_PER_RAD,
        Apply::Set("initial.flexion_deg".into(), DEG_PER_RAD),
    ));
    params.push((
        "loads.posterior_ratio".into(),
        "1",
        "posterior force / impact force of the built-in profile".into(),
        get("loads.posterior_ratio"),
        Apply::Set("loads.posterior_ratio".into(), 1.0),
    ));
    for k in ["medial", "lateral", "patellofemoral"] {
        let key = format!("contact.{k}.law.stiffness_n_per_m_e");
        params.push((
            format!("contact.{k}.stiffness"),
            "N/m2",
            format!("{k} penalty contact stiffness k of F = k·δ²"),
            get(&key),
            Apply::Set(key, 1.0),
        ));
    }
    params.push((
        "solver.rtol".into(),
        "1",
        "IDA relative tolerance when fmi2SetupExperiment defines none".into(),
        get("solver.rtol"),
        Apply::Set("solver.rtol".into(), 1.0),
    ));
    let n_inputs = v.len();
    let mut knee_params = Vec::new();
    for (i, (name, unit, desc, start, apply)) in params.into_iter().enumerate() {
        let bounded = if name == "initial.flexion" {
            let (lo, hi) = INITIAL_FLEXION_RANGE_DEG;
            (Some(lo / DEG_PER_RAD), Some(hi / DEG_PER_RAD))
        } else if name.ends_with("reference_strain") {
            (Some(-0.5), Some(0.5))
        } else {
            (Some(0.0), None)
        };
        v.push(Variable::real_parameter(name, unit, start, desc).bounded(bounded.0, bounded.1));
        knee_params.push(KneeParam {
            vr: (n_inputs + i) as u32,
            start,
            apply,
        });
    }
    let b = lm.model.cables.solve_quadriceps_pretension;
    knee_params.push(KneeParam {
        vr: v.len() as u32,
        start: f64::from(u8::from(b)),
        apply: Apply::Set("cables.solve_quadriceps_pretension".into(), 1.0),
    });
    v.push(Variable::boolean_parameter(
        "cable.solve_quadriceps_pretension",
        b,
        "solve the quadriceps pretension that holds the initial flexion (the paper's procedure)",
    ));
    knee_params.push(KneeParam {
        vr: v.len() as u32,
        start: 1.0,
        apply: Apply::BuiltinProfile,
    });
    v.push(Variable::boolean_parameter(
        BUILTIN_PROFILE,
        true,
        "play the model's impact profile (start loads.impact.start_s), posterior force = posterior_ratio × impact, plus the inputs; false: the inputs alone",
    ));
    let first_output = v.len() as u32;
    for c in Session::channels() {
        v.push(Variable::real_output(c.name, c.unit, c.description));
    }
    let table = VariableTable::new(v).expect("unique knee variable names");
    let vr = |n: &str| table.expect_vr(n);
    let vrs = KneeVrs {
        impact: vr("input.impact_force"),
        posterior: vr("input.posterior_force"),
        valgus: vr("input.valgus_moment"),
        internal: vr("input.internal_moment"),
        cables: CABLE_NAMES.map(|c| vr(&format!("input.cable.{c}.force"))),
        params: knee_params,
        first_output,
    };
    (table, vrs)
}

/// The inputs of the knee from the variable values.
pub fn inputs_from(values: &fmi2::export::Values, v: &KneeVrs) -> Inputs {
    Inputs {
        impact_force_n: values.real(v.impact),
        posterior_force_n: values.real(v.posterior),
        valgus_moment_nm: values.real(v.valgus),
        internal_moment_nm: values.real(v.internal),
        cable_extra_force_n: v.cables.map(|vr| values.real(vr)),
    }
}

/// The first derivatives of the inputs (fmi2SetRealInputDerivatives; 0 when not set).
pub fn slopes_from(values: &fmi2::export::Values, v: &KneeVrs) -> Inputs {
    let d = |vr: u32| values.derivatives.get(vr as usize).copied().unwrap_or(0.0);
    Inputs {
        impact_force_n: d(v.impact),
        posterior_force_n: d(v.posterior),
        valgus_moment_nm: d(v.valgus),
        internal_moment_nm: d(v.internal),
        cable_extra_force_n: v.cables.map(d),
    }
}

pub(super) fn cached() -> &'static (fmi2::export::ModelInfo, KneeVrs) {
    static CELL: OnceLock<(fmi2::export::ModelInfo, KneeVrs)> = OnceLock::new();
    CELL.get_or_init(|| {
        let (table, vrs) = build();
        let lm = LoadedModel::default_shin2007();
        let de = fmi2::export::DefaultExperiment { start_time: 0.0, stop_time: lm.model.solver.t_end_s, tolerance: lm.model.solver.rtol, step_size: 1e-3 };
        let info = fmi2::export::ModelInfo::new(
            crate::knee_fmu::MODEL_NAME,
            "3D dynamic knee of Shin, Chaudhari & Andriacchi (2007) in a drop-landing rig, residual DAE solved with SUNDIALS IDA (kneesim)",
            table,
            de,
            &[],
        )
        .with_input_derivatives();
        (info, vrs)
    })
}
