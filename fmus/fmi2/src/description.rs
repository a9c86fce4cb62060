//! modelDescription.xml and documentation/index.html, generated from a model's
//! [`ModelInfo`] — never written by hand.
//!
//! A small writer rather than `fmi-schema`'s types: fmi-schema 0.8 (hard-xml) writes
//! the whole document on one line, which makes the committed modelDescription.xml
//! unreviewable in a diff, and it would bring an XML stack into every FMU binary, which
//! needs the description at run time for the GUID check. This writer emits one
//! element per line in a fixed attribute order (so the text, and with it the GUID, is
//! a pure function of the table), escapes every attribute value, and writes numbers in
//! Rust's shortest round-trip form. The tests parse the output back with roxmltree and
//! with fmi-schema's strict FMI 2.0 reader.

use std::fmt::Write as _;

use crate::variables::{Causality, Initial, ModelInfo, ScalarVariable, VariableKind};

/// The namespace of the name-based GUIDs (a fixed random UUID of this project).
const GUID_NAMESPACE: uuid::Uuid = uuid::Uuid::from_u128(0x6a1f_3c2e_95d4_4b7a_8e0f_2d9c_71b3_a5e4);

/// The `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!("castfmu-fmi2 ", env!("CARGO_PKG_VERSION"));

/// Escapes text for an XML attribute value (or element content). Characters XML 1.0
/// cannot hold (control characters other than tab, newline, return) become U+FFFD.
pub fn xml_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// A real number as xs:double: Rust's shortest representation that reads back to the
/// same bits (`0.1`, `1e-7`, `300.0`).
fn real(x: f64) -> String {
    format!("{x:?}")
}

/// One attribute ` name="value"`, escaped.
fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", xml_escape(value));
}

/// Attributes one per line (for the two elements with many), so that a change of one
/// is one line of a diff.
fn attr_lines(out: &mut String, indent: &str, pairs: &[(&str, &str)]) {
    for (name, value) in pairs {
        let _ = write!(out, "\n{indent}{name}=\"{}\"", xml_escape(value));
    }
}

/// The 1-based indices (ModelVariables order) of the outputs and of the initial
/// unknowns, as FMI 2.0 section 2.2.8 defines them for co-simulation: every output,
/// and as initial unknowns the outputs with initial approx or calculated plus every
/// calculated parameter.
pub fn model_structure(info: &ModelInfo) -> (Vec<usize>, Vec<usize>) {
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (i, v) in info.variables.iter().enumerate() {
        let index = i + 1;
        if v.causality == Causality::Output {
            outputs.push(index);
            if matches!(
                v.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            ) {
                initial_unknowns.push(index);
            }
        } else if v.causality == Causality::CalculatedParameter {
            initial_unknowns.push(index);
        }
    }
    (outputs, initial_unknowns)
}

fn write_variable(out: &mut String, index: usize, v: &ScalarVariable) {
    let _ = writeln!(out, "    <!-- {index} -->");
    out.push_str("    <ScalarVariable");
    attr(out, "name", &v.name);
    attr(out, "valueReference", &v.value_reference.to_string());
    if !v.description.is_empty() {
        attr(out, "description", &v.description);
    }
    attr(out, "causality", v.causality.name());
    attr(out, "variability", v.variability.name());
    if let Some(initial) = v.initial {
        attr(out, "initial", initial.name());
    }
    out.push_str(">\n      <");
    out.push_str(v.variable_type().name());
    match &v.kind {
        VariableKind::Real {
            unit,
            start,
            min,
            max,
        } => {
            if let Some(u) = unit {
                attr(out, "unit", u);
            }
            if let Some(x) = min {
                attr(out, "min", &real(*x));
            }
            if let Some(x) = max {
                attr(out, "max", &real(*x));
            }
            if let Some(x) = start {
                attr(out, "start", &real(*x));
            }
        }
        VariableKind::Integer { start, min, max } => {
            if let Some(x) = min {
                attr(out, "min", &x.to_string());
            }
            if let Some(x) = max {
                attr(out, "max", &x.to_string());
            }
            if let Some(x) = start {
                attr(out, "start", &x.to_string());
            }
        }
        VariableKind::Boolean { start } => {
            if let Some(x) = start {
                attr(out, "start", if *x { "true" } else { "false" });
            }
        }
        VariableKind::String { start } => {
            if let Some(x) = start {
                attr(out, "start", x);
            }
        }
    }
    out.push_str("/>\n    </ScalarVariable>\n");
}

/// modelDescription.xml with the given `guid` attribute value.
fn xml_with_guid(info: &ModelInfo, guid: &str) -> String {
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    let mut root = vec![
        ("fmiVersion", "2.0"),
        ("modelName", info.model_name.as_str()),
        ("guid", guid),
    ];
    if !info.description.is_empty() {
        root.push(("description", &info.description));
    }
    if !info.version.is_empty() {
        root.push(("version", &info.version));
    }
    root.extend([
        ("generationTool", GENERATION_TOOL),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ]);
    attr_lines(&mut out, "  ", &root);
    out.push_str(">\n  <CoSimulation");
    attr_lines(
        &mut out,
        "    ",
        &[
            ("modelIdentifier", info.model_identifier.as_str()),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            // (sic) the attribute is spelled this way in the FMI 2.0 schema
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );
    out.push_str("/>\n");

    if !info.units.is_empty() {
        out.push_str("  <UnitDefinitions>\n");
        for u in &info.units {
            out.push_str("    <Unit");
            attr(&mut out, "name", &u.name);
            out.push_str(">\n      <BaseUnit");
            for (name, e) in [
                ("kg", u.kg),
                ("m", u.m),
                ("s", u.s),
                ("A", u.a),
                ("K", u.k),
                ("mol", u.mol),
                ("cd", u.cd),
                ("rad", u.rad),
            ] {
                if e != 0 {
                    attr(&mut out, name, &e.to_string());
                }
            }
            out.push_str("/>\n    </Unit>\n");
        }
        out.push_str("  </UnitDefinitions>\n");
    }

    out.push_str("  <LogCategories>\n");
    for c in info.all_log_categories() {
        out.push_str("    <Category");
        attr(&mut out, "name", &c.name);
        if !c.description.is_empty() {
            attr(&mut out, "description", &c.description);
        }
        out.push_str("/>\n");
    }
    out.push_str("  </LogCategories>\n");

    if let Some(d) = &info.default_experiment {
        out.push_str("  <DefaultExperiment");
        attr(&mut out, "startTime", &real(d.start_time));
        attr(&mut out, "stopTime", &real(d.stop_time));
        if let Some(t) = d.tolerance {
            attr(&mut out, "tolerance", &real(t));
        }
        attr(&mut out, "stepSize", &real(d.step_size));
        out.push_str("/>\n");
    }

    out.push_str("  <ModelVariables>\n");
    for (i, v) in info.variables.iter().enumerate() {
        write_variable(&mut out, i + 1, v);
    }
    out.push_str("  </ModelVariables>\n");

    let (outputs, initial_unknowns) = model_structure(info);
    out.push_str("  <ModelStructure>\n");
    for (element, list) in [
        ("Outputs", &outputs),
        ("InitialUnknowns", &initial_unknowns),
    ] {
        if list.is_empty() {
            continue;
        }
        let _ = writeln!(out, "    <{element}>");
        for index in list {
            let _ = writeln!(out, "      <Unknown index=\"{index}\"/>");
        }
        let _ = writeln!(out, "    </{element}>");
    }
    out.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    out
}

/// The GUID of a model: the RFC 4122 name-based (SHA-1, version 5) UUID of its
/// modelDescription.xml written with an empty guid attribute, in braces. Any change
/// of the table (a variable, a unit, a start value, the layer version) changes it.
pub fn guid(info: &ModelInfo) -> String {
    let text = xml_with_guid(info, "");
    let id = uuid::Uuid::new_v5(&GUID_NAMESPACE, text.as_bytes());
    format!("{{{}}}", id.hyphenated())
}

/// The complete modelDescription.xml of a model (FMI 2.0, co-simulation).
pub fn model_description_xml(info: &ModelInfo) -> String {
    xml_with_guid(info, &guid(info))
}

/// documentation/index.html: the model, its log categories, and one table row per
/// variable with name, causality, variability, type, unit, start, range and meaning.
pub fn documentation_html(info: &ModelInfo) -> String {
    let e = xml_escape;
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
         <style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}th{{background:#eee}}</style>\n\
         </head>\n<body>\n<h1>{name}</h1>\n<p>{desc}</p>\n\
         <p>FMI 2.0 co-simulation FMU, model identifier <code>{id}</code>, version {version}, GUID <code>{guid}</code>, generated by {tool}.</p>\n",
        name = e(&info.model_name),
        desc = e(&info.description),
        id = e(&info.model_identifier),
        version = e(&info.version),
        guid = e(&guid(info)),
        tool = e(GENERATION_TOOL),
    );
    if let Some(d) = &info.default_experiment {
        let _ = writeln!(
            out,
            "<p>Default experiment: from {} s to {} s, communication step {} s{}.</p>",
            real(d.start_time),
            real(d.stop_time),
            real(d.step_size),
            d.tolerance
                .map_or(String::new(), |t| format!(", tolerance {}", real(t)))
        );
    }
    out.push_str("<h2>Log categories</h2>\n<table>\n<tr><th>category</th><th>meaning</th></tr>\n");
    for c in info.all_log_categories() {
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td>{}</td></tr>",
            e(&c.name),
            e(&c.description)
        );
    }
    out.push_str("</table>\n");
    let _ = writeln!(
        out,
        "<h2>Variables ({})</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>causality</th>\
         <th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>meaning</th></tr>",
        info.variables.len()
    );
    for v in &info.variables {
        let (start, range) = match &v.kind {
            VariableKind::Real {
                start, min, max, ..
            } => (
                start.map(real),
                (min.is_some() || max.is_some()).then(|| {
                    format!(
                        "[{}, {}]",
                        min.map_or("-inf".into(), real),
                        max.map_or("+inf".into(), real)
                    )
                }),
            ),
            VariableKind::Integer { start, min, max } => (
                start.map(|s| s.to_string()),
                (min.is_some() || max.is_some()).then(|| {
                    format!(
                        "[{}, {}]",
                        min.map_or("-inf".into(), |x| x.to_string()),
                        max.map_or("+inf".into(), |x| x.to_string())
                    )
                }),
            ),
            VariableKind::Boolean { start } => (start.map(|s| s.to_string()), None),
            VariableKind::String { start } => (start.clone(), None),
        };
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            e(&v.name),
            v.value_reference,
            v.causality.name(),
            v.variability.name(),
            v.variable_type().name(),
            e(v.unit().unwrap_or("")),
            e(start.as_deref().unwrap_or("")),
            e(range.as_deref().unwrap_or("")),
            e(&v.description)
        );
    }
    out.push_str("</table>\n</body>\n</html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping() {
        assert_eq!(
            xml_escape("a<b & \"c\"\n"),
            "a&lt;b &amp; &quot;c&quot;&#10;"
        );
        assert_eq!(xml_escape("\u{1}"), "\u{FFFD}");
    }

    #[test]
    fn reals_round_trip() {
        for x in [0.1, 1e-7, 300.0, -0.0, 1.234_567_890_123_456_7e300, 5e-324] {
            assert_eq!(real(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }
}
