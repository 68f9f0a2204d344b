//! The validation table: our value beside the paper's experiment and simulation and the
//! acceptance band, as aligned text (stdout) and as markdown (`validation.md`).
use crate::study::bands::{BandResult, with_unit};

/// The columns of the table.
pub const HEADERS: [&str; 6] = [
    "quantity",
    "ours",
    "paper exp.",
    "paper sim.",
    "band",
    "result",
];

fn value_with_unit(text: String, unit: &str) -> String {
    if text == "not run" || text == "n/a" {
        text
    } else {
        with_unit(text, unit)
    }
}

/// One band's row as shown: quantity, ours, paper exp., paper sim., band, result.
pub fn cells(r: &BandResult) -> [String; 6] {
    let b = r.band;
    [
        b.label.to_string(),
        value_with_unit(r.shown.clone(), b.unit),
        b.paper_experiment.describe(b.decimals, b.unit),
        b.paper_simulation.describe(b.decimals, b.unit),
        b.check.describe(b.unit),
        if r.pass { "pass" } else { "FAIL" }.to_string(),
    ]
}

/// An aligned plain-text table, one band per row, and a closing count line.
pub fn text_table(results: &[BandResult]) -> String {
    let rows: Vec<[String; 6]> = results.iter().map(cells).collect();
    let mut width = HEADERS.map(|h| h.chars().count());
    for r in &rows {
        for (w, c) in width.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cols: &[String]| {
        let mut s = String::new();
        for (i, (c, w)) in cols.iter().zip(width).enumerate() {
            let pad = w - c.chars().count();
            // Text columns left-aligned, numbers right-aligned.
            if i == 0 || i == 5 {
                s.push_str(c);
                s.push_str(&" ".repeat(pad));
            } else {
                s.push_str(&" ".repeat(pad));
                s.push_str(c);
            }
            s.push_str("  ");
        }
        s.trim_end().to_string() + "\n"
    };
    let mut out = line(&HEADERS.map(String::from));
    out.push_str(&line(&width.map(|w| "-".repeat(w))));
    for r in &rows {
        out.push_str(&line(r));
    }
    out.push_str(&summary_line(results));
    out
}

fn summary_line(results: &[BandResult]) -> String {
    let passed = results.iter().filter(|r| r.pass).count();
    format!("{passed} of {} bands pass\n", results.len())
}

/// A markdown table with a title line.
pub fn markdown_table(results: &[BandResult], title: &str) -> String {
    let mut out = format!("# {title}\n\n");
    out.push_str(&format!("| {} |\n", HEADERS.join(" | ")));
    out.push_str(&format!("|{}\n", " --- |".repeat(HEADERS.len())));
    for r in results {
        let mut c = cells(r);
        if !r.pass {
            c[5] = "**FAIL**".to_string();
        }
        out.push_str(&format!(
            "| {} |\n",
            c.map(|s| s.replace('|', "\\|")).join(" | ")
        ));
    }
    out.push('\n');
    out.push_str(&summary_line(results));
    out
}
