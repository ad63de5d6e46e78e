//! documentation/index.html of an FMU: what it is and its whole interface, from the signal table.

use std::fmt::Write;

use signals::{Causality, Interface};

use crate::model_description::{causality_name, escape, variability_name};

pub fn index_html(interface: &Interface) -> String {
    let info = &interface.info;
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{name}</title>\n\
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:2px 6px;font-size:90%}}th{{background:#eee}}</style></head>\n\
<body>\n<h1>{name}</h1>\n<p>{description}</p>\n<p>FMI 2.0 Co-Simulation, GUID <code>{guid}</code>. Values are SI; display units are given for reading.\n\
Per-cylinder variables are indexed 1..20: A1..A10 are 1..10, B1..B10 are 11..20.</p>\n",
        name = escape(info.model_name),
        description = escape(info.description),
        guid = interface.guid()
    );
    for (title, causality) in [
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
        ("Parameters", Causality::Parameter),
        ("Local variables", Causality::Local),
    ] {
        let vars: Vec<_> = interface.variables.iter().filter(|v| v.causality == causality).collect();
        if vars.is_empty() {
            continue;
        }
        let _ = write!(
            html,
            "<h2>{title} ({})</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>type</th><th>unit</th><th>display unit</th><th>causality</th><th>variability</th><th>start</th><th>range</th><th>description</th></tr>\n",
            vars.len()
        );
        for v in vars {
            let unit = v.signal.unit.map(|u| u.name).unwrap_or("");
            let display = v.signal.unit.and_then(|u| u.display).map(|d| d.name).unwrap_or("");
            let start = if v.initial == signals::Initial::Exact { format!("{}", v.start()) } else { String::new() };
            let range = match (v.signal.min, v.signal.max) {
                (Some(a), Some(b)) => format!("{a} .. {b}"),
                _ => String::new(),
            };
            let _ = writeln!(
                html,
                "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(&v.name),
                v.value_reference,
                v.var_type(),
                escape(unit),
                escape(display),
                causality_name(v.causality),
                variability_name(v.variability),
                start,
                range,
                escape(&v.description)
            );
        }
        html.push_str("</table>\n");
    }
    html.push_str("</body>\n</html>\n");
    html
}
