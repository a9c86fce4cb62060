//! `castfmu couple SCENE --export-ssp chain.ssp`: the chain as an SSP 1.0 package
//! (System Structure and Parameterization, Modelica Association 2019) for any
//! SSP-capable master — `SystemStructure.ssd` and the FMUs under `resources/`.
//!
//! What a static system structure can and cannot say of our chain:
//! - SSP has no moving window, so every bifilm gets a Casting component of its own,
//!   its window parameters set over that bifilm's domain (the casting is
//!   deterministic: the copies are the same casting, at N times its cost);
//! - every `window.u/v[i,j]` → `farfield.u/v[i,j]` is a connection (and
//!   `window.T[i,j]` → `farfield.T[i,j]` for a thermal bifilm, exact). SSP 1.0
//!   connections transform linearly only (factor, offset), and the liquid's own
//!   velocity is the window's divided by another signal, the liquid fraction: an SSP
//!   master sends the superficial velocity, equal to ours above the liquidus;
//! - the immersion start, the freeze-in and the pore-origin feedback are the master's
//!   logic, not data: they are not in the package. Each bifilm's component starts at
//!   t = 0 in an SSP master.
//!
//! Written through serde with `serde-xml-rs`: prefixed element names and attributes
//! (`@name`) are all SSP needs.

use std::io::Write as _;
use std::path::Path;

use anyhow::Context as _;
use castfmu_core::config::{ParamSpec, ParamValue};
use castfmu_core::exchange::{GRID_NX, GRID_NY};
use serde::Serialize;

use super::scene::CoupleScene;

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Ssd {
    #[serde(rename = "@xmlns:ssd")]
    ns_ssd: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'static str,
    #[serde(rename = "@xmlns:ssv")]
    ns_ssv: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssd:System")]
    system: System,
    #[serde(rename = "ssd:DefaultExperiment")]
    experiment: Experiment,
}

#[derive(Serialize)]
struct System {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<Component>,
}

#[derive(Serialize)]
struct Component {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
    #[serde(rename = "ssd:ParameterBindings")]
    bindings: Bindings,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<Connector>,
}

#[derive(Serialize)]
struct Connector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "ssc:Real")]
    real: Empty,
}

#[derive(Serialize)]
struct Empty {}

#[derive(Serialize)]
struct Bindings {
    #[serde(rename = "ssd:ParameterBinding")]
    binding: Binding,
}

#[derive(Serialize)]
struct Binding {
    #[serde(rename = "ssd:ParameterValues")]
    values: ParameterValues,
}

#[derive(Serialize)]
struct ParameterValues {
    #[serde(rename = "ssv:ParameterSet")]
    set: ParameterSet,
}

#[derive(Serialize)]
struct ParameterSet {
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Parameters")]
    parameters: Parameters,
}

#[derive(Serialize)]
struct Parameters {
    #[serde(rename = "ssv:Parameter")]
    parameters: Vec<Parameter>,
}

/// `<ssv:Parameter name>` with exactly one of its typed values.
#[derive(Serialize, Default)]
struct Parameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Real", skip_serializing_if = "Option::is_none")]
    real: Option<Typed<String>>,
    #[serde(rename = "ssv:Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<Typed<i32>>,
    #[serde(rename = "ssv:Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<Typed<bool>>,
}

#[derive(Serialize)]
struct Typed<T> {
    #[serde(rename = "@value")]
    value: T,
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<Connection>,
}

#[derive(Serialize)]
struct Connection {
    #[serde(rename = "@startElement")]
    start_element: String,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: String,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

#[derive(Serialize)]
struct Experiment {
    #[serde(rename = "@startTime")]
    start: f64,
    #[serde(rename = "@stopTime")]
    stop: f64,
}

/// The parameter values of `config` for the parameters a model's FMU declares.
fn parameters<C>(specs: &[&ParamSpec<C>], config: &C) -> Vec<Parameter> {
    specs
        .iter()
        .map(|spec| {
            let name = spec.key.to_string();
            match (spec.get)(config) {
                // `{:e}` prints the shortest text that reads back to the same double.
                ParamValue::Real(x) => Parameter {
                    name,
                    real: Some(Typed {
                        value: format!("{x:e}"),
                    }),
                    ..Default::default()
                },
                ParamValue::Integer(i) => Parameter {
                    name,
                    integer: Some(Typed { value: i }),
                    ..Default::default()
                },
                ParamValue::Boolean(b) => Parameter {
                    name,
                    boolean: Some(Typed { value: b }),
                    ..Default::default()
                },
            }
        })
        .collect()
}

/// The window's (output) or the far field's (input) velocity connectors.
fn grid_connectors(prefix: &str, kind: &'static str, fields: &[&str]) -> Vec<Connector> {
    let mut out = Vec::with_capacity(fields.len() * GRID_NX * GRID_NY);
    for field in fields {
        for j in 1..=GRID_NY {
            for i in 1..=GRID_NX {
                out.push(Connector {
                    name: format!("{prefix}.{field}[{i},{j}]"),
                    kind,
                    real: Empty {},
                });
            }
        }
    }
    out
}

/// The system structure of `scene`.
fn system_structure(scene: &CoupleScene, name: &str) -> Ssd {
    let mut components = Vec::new();
    let mut connections = Vec::new();
    for b in &scene.bifilms {
        // A thermal bifilm also takes the casting's temperature (exact: window.T is
        // farfield.T, no transform).
        let fields: &[&str] = if b.config.physics.thermal {
            &["u", "v", "T"]
        } else {
            &["u", "v"]
        };
        let casting_name = format!("casting-{}", b.name);
        let mut casting = scene.casting.clone();
        let (w, h) = b.size();
        (casting.window.x0, casting.window.y0) = (b.x0, b.y0);
        (casting.window.width, casting.window.height) = (w, h);
        components.push(Component {
            name: casting_name.clone(),
            kind: FMU_TYPE,
            source: "resources/Casting.fmu".into(),
            connectors: Connectors {
                connectors: grid_connectors("window", "output", fields),
            },
            bindings: binding(
                &casting_name,
                parameters(casting::parameters().specs(), &casting),
            ),
        });
        components.push(Component {
            name: b.name.clone(),
            kind: FMU_TYPE,
            source: "resources/Bifilm.fmu".into(),
            connectors: Connectors {
                connectors: grid_connectors("farfield", "input", fields),
            },
            bindings: binding(&b.name, parameters(bifilm::parameters().specs(), &b.config)),
        });
        for (from, to) in grid_connectors("window", "output", fields)
            .into_iter()
            .zip(grid_connectors("farfield", "input", fields))
        {
            connections.push(Connection {
                start_element: casting_name.clone(),
                start_connector: from.name,
                end_element: b.name.clone(),
                end_connector: to.name,
            });
        }
    }
    Ssd {
        ns_ssd: NS_SSD,
        ns_ssc: NS_SSC,
        ns_ssv: NS_SSV,
        version: "1.0",
        name: name.to_string(),
        system: System {
            name: "chain",
            elements: Elements { components },
            connections: Connections { connections },
        },
        experiment: Experiment {
            start: 0.0,
            stop: scene.master.end,
        },
    }
}

fn binding(name: &str, parameters: Vec<Parameter>) -> Bindings {
    Bindings {
        binding: Binding {
            values: ParameterValues {
                set: ParameterSet {
                    version: "1.0",
                    name: name.to_string(),
                    parameters: Parameters { parameters },
                },
            },
        },
    }
}

/// `SystemStructure.ssd` of `scene` as text.
pub fn ssd_text(scene: &CoupleScene, name: &str) -> anyhow::Result<String> {
    serde_xml_rs::to_string(&system_structure(scene, name))
        .map_err(|e| anyhow::anyhow!("cannot write SystemStructure.ssd: {e}"))
}

/// Writes the SSP package of `scene` to `path`: SystemStructure.ssd and the scene's
/// Casting.fmu and Bifilm.fmu (every bifilm must use the same Bifilm.fmu).
pub fn export(scene: &CoupleScene, path: &Path) -> anyhow::Result<()> {
    if scene.bifilms.is_empty() {
        anyhow::bail!("the scene has no [[bifilm]]: an SSP of the casting alone is Casting.fmu");
    }
    if let Some(other) = scene.bifilms.iter().find(|b| b.fmu != scene.bifilms[0].fmu) {
        anyhow::bail!(
            "bifilm `{}` uses {}, the others {}: one SSP package holds one Bifilm.fmu",
            other.name,
            other.fmu.display(),
            scene.bifilms[0].fmu.display()
        );
    }
    let name = path
        .file_stem()
        .map_or("chain".into(), |s| s.to_string_lossy().into_owned());
    let ssd = ssd_text(scene, &name)?;
    let read = |p: &Path| {
        std::fs::read(p).with_context(|| {
            format!(
                "cannot read {}: run `cargo run --release -p castfmu -- pack` first",
                p.display()
            )
        })
    };
    let entries = [
        ("SystemStructure.ssd", ssd.into_bytes()),
        ("resources/Casting.fmu", read(&scene.casting_fmu)?),
        ("resources/Bifilm.fmu", read(&scene.bifilms[0].fmu)?),
    ];
    let file = std::fs::File::create(path)
        .with_context(|| format!("cannot create `{}`", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (entry, bytes) in entries {
        zip.start_file(entry, options)
            .with_context(|| format!("cannot add `{entry}` to `{}`", path.display()))?;
        zip.write_all(&bytes)?;
    }
    zip.finish()
        .with_context(|| format!("cannot finish `{}`", path.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tracer_scene() -> CoupleScene {
        let root = crate::pack::workspace_root().unwrap();
        let path = root.join("scenes/coupled-plate-tracer.toml");
        CoupleScene::load(&path, None, &root.join("target/fmu")).unwrap()
    }

    #[test]
    fn the_system_structure_names_every_component_parameter_and_connection() {
        let scene = tracer_scene();
        let text = ssd_text(&scene, "chain").unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
        let root = doc.root_element();
        assert_eq!(root.tag_name().namespace(), Some(NS_SSD));
        assert_eq!(root.tag_name().name(), "SystemStructureDescription");
        let named = |name: &str| {
            doc.descendants()
                .filter(|n| n.tag_name().name() == name)
                .collect::<Vec<_>>()
        };
        // A casting and a bifilm per bifilm.
        let components = named("Component");
        assert_eq!(components.len(), 2 * scene.bifilms.len());
        // Every window velocity to the far field of the same point.
        let connections = named("Connection");
        assert_eq!(
            connections.len(),
            scene.bifilms.len() * 2 * GRID_NX * GRID_NY
        );
        for c in &connections {
            let from = c.attribute("startConnector").unwrap();
            let to = c.attribute("endConnector").unwrap();
            assert_eq!(from.replace("window.", "farfield."), to);
            assert_eq!(
                c.attribute("startElement").unwrap(),
                format!("casting-{}", c.attribute("endElement").unwrap())
            );
        }
        // The riser's casting has its window over the riser's box, exactly.
        let riser = components
            .iter()
            .find(|c| c.attribute("name") == Some("casting-riser"))
            .unwrap();
        let x0 = riser
            .descendants()
            .find(|n| n.attribute("name") == Some("window.x0"))
            .and_then(|p| p.first_element_child())
            .and_then(|v| v.attribute("value"))
            .unwrap();
        assert_eq!(x0.parse::<f64>().unwrap(), scene.bifilms[0].x0);
        let stop = named("DefaultExperiment")[0].attribute("stopTime").unwrap();
        assert_eq!(stop.parse::<f64>().unwrap(), scene.master.end);
    }

    /// A thermal bifilm's component takes the temperature too: window.T → farfield.T
    /// at every point, beside the velocities.
    #[test]
    fn a_thermal_bifilm_gets_the_temperature_connections() {
        let root = crate::pack::workspace_root().unwrap();
        let path = root.join("scenes/coupled-plate-thermal.toml");
        let scene = CoupleScene::load(&path, None, &root.join("target/fmu")).unwrap();
        let text = ssd_text(&scene, "chain").unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let connections: Vec<_> = doc
            .descendants()
            .filter(|n| n.tag_name().name() == "Connection")
            .collect();
        assert_eq!(
            connections.len(),
            scene.bifilms.len() * 3 * GRID_NX * GRID_NY
        );
        let temperature = connections
            .iter()
            .filter(|c| {
                c.attribute("endConnector")
                    .unwrap()
                    .starts_with("farfield.T[")
            })
            .count();
        assert_eq!(temperature, scene.bifilms.len() * GRID_NX * GRID_NY);
    }

    #[test]
    fn every_real_parameter_reads_back_to_the_same_double() {
        let scene = tracer_scene();
        let text = ssd_text(&scene, "chain").unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let mut checked = 0;
        for p in doc
            .descendants()
            .filter(|n| n.tag_name().name() == "Parameter")
        {
            let Some(value) = p.first_element_child() else {
                continue;
            };
            if value.tag_name().name() == "Real" {
                let text = value.attribute("value").unwrap();
                let x: f64 = text.parse().unwrap();
                assert_eq!(format!("{x:e}"), text);
                checked += 1;
            }
        }
        assert!(checked > 100, "{checked} Real parameters");
    }
}
