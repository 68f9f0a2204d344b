//! Checks of a [`SessionState`] read from outside (an FMU state deserialized by a host):
//! every field in range before a session restores it. The profiles inside were already
//! checked when deserialized (`Profile` deserializes through `Profile::new`).
use crate::physics::state::N_STATE;

use super::SimError;
use super::inputs::{Inputs, LoadSource, ProfileLoads};
use super::session::SessionState;

/// `Ok` when `s` can be restored; the error ([`SimError::BadState`]) names the field at fault.
pub fn check_session_state(s: &SessionState) -> Result<(), SimError> {
    check(s).map_err(|message| SimError::BadState { message })
}

fn check(s: &SessionState) -> Result<(), String> {
    if !(s.t.is_finite() && s.t >= 0.0) {
        return Err(format!("time {} is not a finite time from 0", s.t));
    }
    for (name, v) in [("y", &s.y), ("y'", &s.yp)] {
        if v.len() != N_STATE {
            return Err(format!(
                "{name} has {} entries, the knee has {N_STATE}",
                v.len()
            ));
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!("{name}[{i}] is not finite"));
        }
    }
    if !(s.rtol.is_finite() && s.rtol > 0.0 && s.rtol < 1.0) {
        return Err(format!("tolerance {} is not in (0, 1)", s.rtol));
    }
    if !s.rest_loads.is_finite() {
        return Err("the loads at rest are not finite".into());
    }
    match &s.loads {
        LoadSource::Profile(p) => check_profile_loads(p),
        LoadSource::Held { value, slope, t0 } => {
            if !t0.is_finite() {
                return Err(format!("input hold time {t0} is not finite"));
            }
            check_inputs("inputs", value)?;
            check_inputs("input slopes", slope)
        }
    }
}

fn check_inputs(what: &str, v: &Inputs) -> Result<(), String> {
    if v.to_loads().is_finite() {
        Ok(())
    } else {
        Err(format!("{what} are not finite"))
    }
}

fn check_profile_loads(p: &ProfileLoads) -> Result<(), String> {
    let fields = [
        ("impact start", p.start),
        ("posterior ratio", p.posterior_ratio),
        ("valgus moment", p.valgus_moment),
        ("internal moment", p.internal_moment),
    ];
    if let Some((name, v)) = fields.iter().find(|(_, v)| !v.is_finite()) {
        return Err(format!("{name} {v} is not finite"));
    }
    if p.start < 0.0 {
        return Err(format!("impact start {} s is negative", p.start));
    }
    Ok(())
}
