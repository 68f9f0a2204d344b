//! The C entry points of the export layer (`entry_c`) with a tiny test model: dx/dt = u − x,
//! solved exactly over each step. Its "solver" fails (fmi2Discard) when u > 100 and it
//! panics when u = 13, to exercise the Discard path, the status queries and catch_unwind.
use fmi2::abi::{FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED, Fmi2Component, Fmi2FmuState};
use fmi2::export::entry_c as c;
use fmi2::export::{
    DefaultExperiment, Experiment, Fmi2Model, Instance, InstanceContext, Log, ModelInfo, Status,
    StepError, Values, Variable, VariableTable,
};
use std::sync::{Arc, Mutex, OnceLock};

struct Decay {
    x: f64,
}

const U: u32 = 0;
const X0: u32 = 1;
const X: u32 = 2;

/// The test model's one failure.
#[derive(Debug, thiserror::Error)]
#[error("u = {0} is too large for the solver")]
struct TooLarge(f64);

impl Fmi2Model for Decay {
    type State = f64;
    type Error = TooLarge;

    fn info() -> &'static ModelInfo {
        static I: OnceLock<ModelInfo> = OnceLock::new();
        I.get_or_init(|| {
            let t = VariableTable::new(vec![
                Variable::real_input("u", "1", 0.0, "input"),
                Variable::real_parameter("x0", "1", 1.0, "initial x"),
                Variable::real_output("x", "1", "state"),
            ])
            .unwrap();
            let de = DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            };
            ModelInfo::new("Decay", "dx/dt = u - x", t, de, &[])
        })
    }

    fn instantiate(_: &InstanceContext) -> Result<Self, TooLarge> {
        Ok(Decay { x: 0.0 })
    }

    fn initialize(&mut self, v: &Values, _: &Experiment, _: &mut Log) -> Result<(), TooLarge> {
        self.x = v.real(X0);
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &Values,
        t: f64,
        t_end: f64,
        _: &mut Log,
    ) -> Result<(), StepError<TooLarge>> {
        let h = t_end - t;
        let u = v.real(U);
        if u == 13.0 {
            panic!("test model panics on u = 13");
        }
        if u > 100.0 {
            self.x = f64::NAN; // a failed solver leaves garbage behind
            return Err(StepError::Discard(TooLarge(u)));
        }
        self.x = u + (self.x - u) * (-h).exp();
        Ok(())
    }

    fn write_outputs(&self, v: &mut Values) {
        v.set_real(X, self.x);
    }

    fn snapshot(&self) -> f64 {
        self.x
    }

    fn restore(&mut self, _: &Values, s: &f64) -> Result<(), TooLarge> {
        self.x = *s;
        Ok(())
    }
}

type Lines = Arc<Mutex<Vec<(Status, String)>>>;

fn component() -> (Fmi2Component, Lines) {
    let lines: Lines = Arc::default();
    let l = lines.clone();
    let sink =
        Box::new(move |s: Status, _: &str, m: &str| l.lock().unwrap().push((s, m.to_owned())));
    let mut inst =
        Instance::<Decay>::instantiate("d", true, &Decay::info().guid, None, false, sink).unwrap();
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    (c::into_component(inst), lines)
}

fn get_x(comp: Fmi2Component) -> f64 {
    let mut x = f64::NAN;
    // SAFETY: live component, one value reference and one output slot.
    assert_eq!(unsafe { c::get_real::<Decay>(comp, &X, 1, &mut x) }, 0);
    x
}

fn set_u(comp: Fmi2Component, u: f64) -> i32 {
    // SAFETY: live component, one value reference and one value.
    unsafe { c::set_real::<Decay>(comp, &U, 1, &u) }
}

#[test]
fn discard_then_status_queries_then_state_restore_recovers() {
    let (comp, lines) = component();
    // SAFETY (whole test): `comp` is live until free_instance; the pointers are to locals.
    unsafe {
        assert_eq!(c::do_step::<Decay>(comp, 0.0, 0.5, 1), Status::Ok.code());
        let mut saved: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(c::get_fmu_state::<Decay>(comp, &mut saved), 0);
        let x_saved = get_x(comp);
        assert!((x_saved - (-0.5f64).exp()).abs() < 1e-15);
        assert_eq!(set_u(comp, 1000.0), 0);
        assert_eq!(
            c::do_step::<Decay>(comp, 0.5, 0.5, 1),
            Status::Discard.code()
        );
        assert!(
            lines.lock().unwrap().last().unwrap().1.contains(
                "discarded: u = 1000 is too large for the solver; last successful time 0.5"
            )
        );
        let (mut term, mut last) = (0, 0.0);
        assert_eq!(
            c::get_boolean_status::<Decay>(comp, FMI2_TERMINATED, &mut term),
            0
        );
        assert_eq!(
            c::get_real_status::<Decay>(comp, FMI2_LAST_SUCCESSFUL_TIME, &mut last),
            0
        );
        // A discard is not a termination: the master may set a state and retry.
        assert_eq!((term, last), (0, 0.5));
        assert_eq!(
            get_x(comp),
            x_saved,
            "outputs stay those of the last good step"
        );
        assert_eq!(c::do_step::<Decay>(comp, 0.5, 0.5, 1), Status::Error.code());
        assert_eq!(c::set_fmu_state::<Decay>(comp, saved), 0);
        assert_eq!(set_u(comp, 0.0), 0);
        assert_eq!(c::do_step::<Decay>(comp, 0.5, 0.5, 1), 0);
        assert!((get_x(comp) - (-1.0f64).exp()).abs() < 1e-15);
        assert_eq!(c::free_fmu_state::<Decay>(comp, &mut saved), 0);
        assert!(saved.is_null());
        c::free_instance::<Decay>(comp);
    }
}

#[test]
fn a_panic_is_caught_logged_and_reset_recovers() {
    let (comp, lines) = component();
    // SAFETY (whole test): `comp` is live until free_instance.
    unsafe {
        assert_eq!(set_u(comp, 13.0), 0);
        assert_eq!(c::do_step::<Decay>(comp, 0.0, 0.1, 1), Status::Error.code());
        let msg = lines.lock().unwrap().last().unwrap().1.clone();
        assert!(
            msg.contains("fmi2DoStep: internal error (panic: test model panics on u = 13)"),
            "{msg}"
        );
        assert_eq!(
            c::do_step::<Decay>(comp, 0.0, 0.1, 1),
            Status::Error.code(),
            "Error phase"
        );
        assert_eq!(c::reset::<Decay>(comp), 0);
        assert_eq!(c::enter_initialization_mode::<Decay>(comp), 0);
        assert_eq!(c::exit_initialization_mode::<Decay>(comp), 0);
        assert_eq!(c::do_step::<Decay>(comp, 0.0, 0.1, 1), 0);
        assert!((get_x(comp) - (-0.1f64).exp()).abs() < 1e-15);
        c::free_instance::<Decay>(comp);
    }
}

#[test]
fn serialized_state_round_trips_through_the_c_functions() {
    let (comp, _) = component();
    // SAFETY (whole test): `comp` and `other` are live until freed; buffers sized by the FMU.
    unsafe {
        c::do_step::<Decay>(comp, 0.0, 0.3, 1);
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(c::get_fmu_state::<Decay>(comp, &mut st), 0);
        let mut size = 0usize;
        assert_eq!(
            c::serialized_fmu_state_size::<Decay>(comp, st, &mut size),
            0
        );
        let mut buf = vec![0 as std::ffi::c_char; size];
        assert_eq!(
            c::serialize_fmu_state::<Decay>(comp, st, buf.as_mut_ptr(), size),
            0
        );
        assert_eq!(
            c::serialize_fmu_state::<Decay>(comp, st, buf.as_mut_ptr(), size - 1),
            Status::Error.code(),
            "short buffer"
        );
        let (other, _) = component();
        let mut st2: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            c::deserialize_fmu_state::<Decay>(other, buf.as_ptr(), size, &mut st2),
            0
        );
        assert_eq!(c::set_fmu_state::<Decay>(other, st2), 0);
        assert_eq!(get_x(other), get_x(comp));
        assert_eq!(c::do_step::<Decay>(other, 0.3, 0.2, 1), 0);
        assert_eq!(c::do_step::<Decay>(comp, 0.3, 0.2, 1), 0);
        assert_eq!(get_x(other), get_x(comp));
        c::free_fmu_state::<Decay>(comp, &mut st);
        c::free_fmu_state::<Decay>(other, &mut st2);
        c::free_instance::<Decay>(other);
        c::free_instance::<Decay>(comp);
    }
}

#[test]
fn null_pointers_and_unsupported_functions_give_fmi2error() {
    let (comp, lines) = component();
    // SAFETY (whole test): NULL arguments are what is being tested; `comp` is live.
    unsafe {
        assert_eq!(
            c::do_step::<Decay>(std::ptr::null_mut(), 0.0, 0.1, 1),
            Status::Error.code()
        );
        assert_eq!(
            c::get_real::<Decay>(comp, std::ptr::null(), 1, std::ptr::null_mut()),
            Status::Error.code()
        );
        assert_eq!(
            c::get_real::<Decay>(comp, std::ptr::null(), 0, std::ptr::null_mut()),
            0,
            "empty arrays are fine"
        );
        assert_eq!(
            c::set_string::<Decay>(comp, std::ptr::null(), 0, std::ptr::null()),
            0
        );
        assert_eq!(
            c::set_string::<Decay>(comp, &X, 1, std::ptr::null()),
            Status::Error.code()
        );
        assert_eq!(c::cancel_step::<Decay>(comp), Status::Error.code());
        assert!(
            lines
                .lock()
                .unwrap()
                .last()
                .unwrap()
                .1
                .starts_with("fmi2CancelStep is not supported")
        );
        let mut st = 0;
        assert_eq!(
            c::get_status::<Decay>(comp, 0, &mut st),
            Status::Error.code()
        );
        assert_eq!(
            c::get_fmu_state::<Decay>(comp, std::ptr::null_mut()),
            Status::Error.code()
        );
        assert_eq!(
            c::set_fmu_state::<Decay>(comp, std::ptr::null_mut()),
            Status::Error.code()
        );
        c::free_instance::<Decay>(std::ptr::null_mut());
        c::free_instance::<Decay>(comp);
        assert_eq!(
            std::ffi::CStr::from_ptr(c::get_types_platform::<Decay>())
                .to_str()
                .unwrap(),
            "default"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(c::get_version::<Decay>())
                .to_str()
                .unwrap(),
            "2.0"
        );
    }
}

#[test]
fn instantiate_rejects_null_callbacks_without_crashing() {
    // SAFETY: NULL callbacks: the function must return NULL, touching nothing.
    let c = unsafe {
        c::instantiate::<Decay>(
            c"d".as_ptr(),
            1,
            c"x".as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}
