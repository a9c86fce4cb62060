//! modelDescription.xml, the GUID and documentation/index.html of the fixture: well
//! formed, accepted by fmi-schema's strict FMI 2.0 reader, and with the ModelStructure
//! the standard requires.

#[allow(dead_code)]
#[path = "../examples/cooling.rs"]
mod cooling;

use castfmu_fmi2::{documentation_html, guid, model_description_xml, Fmi2Model, ModelInfo};
use cooling::Cooling;

fn info() -> &'static ModelInfo {
    Cooling::model_info()
}

#[test]
fn the_table_is_valid() {
    info().validate().unwrap();
}

#[test]
fn xml_is_well_formed_and_complete() {
    let xml = model_description_xml(info());
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "fmiModelDescription");
    assert_eq!(root.attribute("fmiVersion"), Some("2.0"));
    assert_eq!(root.attribute("guid"), Some(guid(info()).as_str()));
    assert_eq!(
        root.attribute("variableNamingConvention"),
        Some("structured")
    );
    assert!(root
        .attribute("generationTool")
        .unwrap()
        .starts_with("castfmu-fmi2 "));

    let child = |name: &str| {
        root.children()
            .find(|n| n.has_tag_name(name))
            .unwrap_or_else(|| panic!("no <{name}>"))
    };
    let cs = child("CoSimulation");
    for (a, v) in [
        ("modelIdentifier", "cooling"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canInterpolateInputs", "false"),
        ("providesDirectionalDerivative", "false"),
    ] {
        assert_eq!(cs.attribute(a), Some(v), "{a}");
    }
    let units: Vec<&str> = child("UnitDefinitions")
        .children()
        .filter(|n| n.has_tag_name("Unit"))
        .map(|n| n.attribute("name").unwrap())
        .collect();
    assert!(units.contains(&"W/(m2.K)"));
    let categories: Vec<&str> = child("LogCategories")
        .children()
        .filter(|n| n.has_tag_name("Category"))
        .map(|n| n.attribute("name").unwrap())
        .collect();
    for c in [
        "logEvents",
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
        "logAll",
        "logSolver",
    ] {
        assert!(categories.contains(&c), "{c}");
    }
    let de = child("DefaultExperiment");
    assert_eq!(de.attribute("stopTime"), Some("100.0"));

    let vars: Vec<roxmltree::Node> = child("ModelVariables")
        .children()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    assert_eq!(vars.len(), info().variables.len());
    for (node, v) in vars.iter().zip(&info().variables) {
        assert_eq!(node.attribute("name"), Some(v.name.as_str()));
        assert_eq!(
            node.attribute("valueReference"),
            Some(v.value_reference.to_string().as_str())
        );
        assert_eq!(node.attribute("causality"), Some(v.causality.name()));
        let typed = node.children().find(|n| n.is_element()).unwrap();
        assert_eq!(typed.tag_name().name(), v.variable_type().name());
        assert_eq!(typed.attribute("unit"), v.unit());
    }
    // Escaping: the label's description has <, & and quotes, and reads back intact.
    let label = vars
        .iter()
        .find(|n| n.attribute("name") == Some("body.label"))
        .unwrap();
    assert_eq!(
        label.attribute("description"),
        Some("A name for the body <free text & \"quotes\">")
    );
    // Exact reals: the start values read back to the same bits.
    let sigma = vars
        .iter()
        .find(|n| n.attribute("name") == Some("sigma"))
        .unwrap();
    let start: f64 = sigma
        .children()
        .find(|n| n.is_element())
        .unwrap()
        .attribute("start")
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(start.to_bits(), 5.670_374_419e-8f64.to_bits());
}

/// Outputs: every output, 1-based, ascending. InitialUnknowns: outputs with initial
/// approx/calculated and calculated parameters (FMI 2.0 section 2.2.8).
#[test]
fn model_structure_lists_outputs_and_initial_unknowns() {
    let xml = model_description_xml(info());
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let indices = |element: &str| -> Vec<usize> {
        doc.descendants()
            .find(|n| n.has_tag_name(element))
            .unwrap_or_else(|| panic!("no <{element}>"))
            .children()
            .filter(|n| n.has_tag_name("Unknown"))
            .map(|n| n.attribute("index").unwrap().parse().unwrap())
            .collect()
    };
    let position = |name: &str| {
        info()
            .variables
            .iter()
            .position(|v| v.name == name)
            .unwrap()
            + 1
    };
    assert_eq!(
        indices("Outputs"),
        vec![position("body.T"), position("body.Q")]
    );
    assert_eq!(
        indices("InitialUnknowns"),
        vec![position("body.T"), position("body.Q"), position("body.tau")]
    );
}

#[test]
fn fmi_schema_reads_it_strictly() {
    use fmi_schema::traits::FmiModelDescription;
    let xml = model_description_xml(info());
    let md =
        fmi_schema::fmi2::Fmi2ModelDescription::deserialize(&xml).expect("fmi-schema accepts it");
    assert_eq!(md.model_name, "Cooling");
    assert_eq!(md.guid, guid(info()));
    assert_eq!(md.model_variables.variables.len(), info().variables.len());
}

#[test]
fn guid_is_derived_from_the_content() {
    let g = guid(info());
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    assert_eq!(&g[15..16], "5", "name-based SHA-1 UUID (version 5)");
    assert_eq!(g, guid(info()), "deterministic");
    let mut changed = info().clone();
    changed.variables[0].description.push('!');
    assert_ne!(guid(&changed), g);
    let mut changed = info().clone();
    if let castfmu_fmi2::VariableKind::Real { start, .. } = &mut changed.variables[0].kind {
        *start = Some(601.0);
    }
    assert_ne!(guid(&changed), g);
}

#[test]
fn documentation_lists_every_variable() {
    let html = documentation_html(info());
    assert!(html.starts_with("<!DOCTYPE html>"));
    for v in &info().variables {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
    assert!(html.contains("W/(m2.K)"));
    assert!(html.contains("A name for the body &lt;free text &amp; &quot;quotes&quot;&gt;"));
    assert!(html.contains("[0.0, +inf]"));
}

#[test]
fn validation_names_the_defects() {
    let mut bad = info().clone();
    bad.variables[1].name = bad.variables[0].name.clone();
    if let castfmu_fmi2::VariableKind::Real { unit, .. } = &mut bad.variables[2].kind {
        *unit = Some("furlong".into());
    }
    bad.variables[6].kind = castfmu_fmi2::VariableKind::Real {
        unit: None,
        start: Some(1.0),
        min: None,
        max: None,
    };
    bad.variables[7].variability = castfmu_fmi2::Variability::Fixed;
    bad.variables[1].initial = Some(castfmu_fmi2::Initial::Exact);
    let e = bad.validate().unwrap_err();
    let text = e.problems.join("\n");
    assert!(text.contains("duplicate variable name `body.T0`"), "{text}");
    assert!(text.contains("undeclared unit `furlong`"), "{text}");
    assert!(text.contains("`body.T` has initial calculated"), "{text}");
    assert!(
        text.contains("`body.Q`: causality output with variability fixed is not allowed"),
        "{text}"
    );
    assert!(
        text.contains("initial exact is not allowed for causality input"),
        "{text}"
    );
}
