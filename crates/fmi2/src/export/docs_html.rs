//! documentation/index.html of an FMU, written from the model's variable table.
use super::model::ModelInfo;
use super::model_description_xml::esc;
use super::variables::Kind;
use std::fmt::Write;

/// The common part of every FMU's documentation: how the layer behaves.
const LAYER_BEHAVIOUR: &str = r#"<h2>How the FMU behaves (FMI 2.0 co-simulation)</h2>
<ul>
<li>Capabilities: variable communication step size, get/set and serialize FMU state (plain
data, restorable in another process), many instances per process and thread. No output
derivatives, no directional derivatives, no asynchronous steps.</li>
<li><b>Inputs are held constant over each communication step</b> (zero-order hold) at the
value set before <code>fmi2DoStep</code>. When the FMU declares
<code>canInterpolateInputs="true"</code>, <code>fmi2SetRealInputDerivatives</code> (order 1 only)
gives continuous inputs a slope: over a step the input is value + slope&middot;(t &minus; step
start); a slope holds until set again (fmi2SetReal does not reset it). Otherwise that function
returns fmi2Error. To follow a measured profile closely, use small communication steps (the
default experiment uses 1 ms).</li>
<li><code>fmi2DoStep</code> accepts a <code>currentCommunicationPoint</code> within
1e-9&middot;max(1,|t|) s of the FMU's time. A step size &le; 0, a step past the stop time given to
<code>fmi2SetupExperiment</code>, or a call in the wrong phase returns fmi2Error, logs why and
changes nothing.</li>
<li>A solver failure returns fmi2Discard: the FMU stays at the end of the last good step
(<code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code>, its outputs unchanged) and
<code>fmi2GetBooleanStatus(fmi2Terminated)</code> answers fmi2False: a discard is not a request to
end the simulation. <code>fmi2SetFMUstate</code> (then a shorter step) or <code>fmi2Reset</code>
continue; <code>fmi2Terminate</code> ends it.</li>
<li>A NaN or infinite value, or one outside a variable's min/max, given to <code>fmi2SetReal</code>
returns fmi2Error with a log line naming the variable, and is ignored (the instance keeps its
previous value). An impossible parameter combination is reported by
<code>fmi2ExitInitializationMode</code> (fmi2Error); <code>fmi2Reset</code> recovers.</li>
<li>A wrong GUID, a NULL logger or fmuType fmi2ModelExchange make <code>fmi2Instantiate</code>
return NULL (with a log line when a logger exists).</li>
<li>Logging: lines with status fmi2Error, fmi2Discard or fmi2Fatal are always logged; the other
categories follow <code>loggingOn</code> of <code>fmi2Instantiate</code> and
<code>fmi2SetDebugLogging</code>.</li>
<li>An internal panic is caught at the C boundary: fmi2Error, logged, the instance is in the
error phase and <code>fmi2Reset</code> recovers it.</li>
</ul>
"#;

/// The HTML page: title, model-specific usage, the variable table, the layer's behaviour.
pub fn documentation_html(info: &ModelInfo, usage_html: &str) -> String {
    let mut s = String::with_capacity(32 * 1024);
    let de = &info.default_experiment;
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:70em}}table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px;text-align:left}}</style></head><body>\n<h1>{name}</h1>\n<p>{desc}</p>\n<p>GUID <code>{guid}</code>. Default experiment: {} s to {} s, step {} s, tolerance {}.</p>\n",
        de.start_time,
        de.stop_time,
        de.step_size,
        de.tolerance,
        name = esc(info.model_name),
        desc = esc(info.description),
        guid = esc(&info.guid),
    );
    s.push_str("<h2>How to drive it</h2>\n");
    s.push_str(usage_html);
    s.push_str("\n<h2>Variables</h2>\n<table><tr><th>#</th><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n");
    for (i, v) in info.variables.iter().enumerate() {
        let (start, range) = match &v.kind {
            Kind::Real {
                start, min, max, ..
            } => {
                let r = match (min, max) {
                    (None, None) => String::new(),
                    (lo, hi) => format!(
                        "[{}, {}]",
                        lo.map_or("-inf".into(), |x| x.to_string()),
                        hi.map_or("inf".into(), |x| x.to_string())
                    ),
                };
                (start.map(|x| x.to_string()).unwrap_or_default(), r)
            }
            Kind::Integer { start } => (
                start.map(|x| x.to_string()).unwrap_or_default(),
                String::new(),
            ),
            Kind::Boolean { start } => (
                start.map(|x| x.to_string()).unwrap_or_default(),
                String::new(),
            ),
        };
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            i,
            esc(&v.name),
            v.causality,
            v.variability,
            v.type_name(),
            esc(v.unit().unwrap_or("1")),
            esc(&start),
            esc(&range),
            esc(&v.description)
        );
    }
    s.push_str("</table>\n<p>The value reference of each variable is its index (#).</p>\n");
    s.push_str(LAYER_BEHAVIOUR);
    s.push_str("<h2>Log categories</h2>\n<ul>\n");
    for (n, d) in super::log::LAYER_CATEGORIES
        .iter()
        .chain(info.extra_log_categories.iter())
    {
        let _ = writeln!(s, "<li><code>{}</code>: {}</li>", esc(n), esc(d));
    }
    s.push_str("</ul>\n</body></html>\n");
    s
}
