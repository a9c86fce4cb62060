//! Bifilm configuration: TOML parsing, validation messages, the parameter registry,
//! presets, scene routing and the far-field grid.

use castfmu_core::bifilm::{
    bifilm_params, find_bifilm_param, BifilmConfig, FarField, ModeKind, SchemeKind,
};
use castfmu_core::config::{scene_model, SceneModel};
use castfmu_core::config::{ConfigError, ParamKind, ParamValue, Preset};
use castfmu_core::exchange::{GRID_NX, GRID_NY};
use castfmu_core::flow::{Wall, WallBc};
use castfmu_core::numerics::node_mesh::{Grading, NodeMesh};

fn scene(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenes")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

const SCENES: [&str; 4] = [
    "bifilm-rigid-disk.toml",
    "bifilm-soft-disk.toml",
    "bifilm-soft-square.toml",
    "bifilm-creeping.toml",
];

#[test]
fn the_bifilm_scenes_parse_validate_and_say_their_model() {
    for name in SCENES {
        let text = scene(name);
        assert_eq!(scene_model(&text), Ok(SceneModel::Bifilm), "{name}");
        let cfg = BifilmConfig::from_toml_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        // Table 3.1: 10 x 20 mm, 41 x 81 elements (the creeping case 81 x 161, see
        // its comment), rho_f 8800, nu 0.3, g 9.81.
        let n = cfg.numerics();
        let cells = if name == "bifilm-creeping.toml" {
            (81, 161)
        } else {
            (41, 81)
        };
        assert_eq!((n.nx, n.ny), cells, "{name}");
        assert_eq!(cfg.fluid.density, 8800.0);
        assert_eq!(cfg.solid.poisson, 0.3);
        assert_eq!(cfg.gravity.y, -9.81);
        assert_eq!((cfg.domain.width, cfg.domain.height), (0.010, 0.020));
    }
    let square = BifilmConfig::from_toml_str(&scene("bifilm-soft-square.toml")).unwrap();
    assert_eq!(square.particle_count(), 121);
    let creeping = BifilmConfig::from_toml_str(&scene("bifilm-creeping.toml")).unwrap();
    // Re = rho_f U d / mu < 0.5 at the Faxen speed 2.98e-3 m/s of the scene's comment.
    assert!(8800.0 * 2.98e-3 * 2e-3 / creeping.fluid.viscosity < 0.5);
    // The casting scenes have no model key and stay casting scenes.
    for name in ["a356-plate-thermal.toml", "stefan.toml"] {
        assert_eq!(scene_model(&scene(name)), Ok(SceneModel::Casting), "{name}");
    }
}

#[test]
fn the_default_is_the_rigid_disk_and_round_trips_through_toml() {
    let cfg = BifilmConfig::default();
    cfg.validate().expect("defaults are valid");
    assert_eq!(cfg.coupling.mode, ModeKind::Rigid);
    let back = BifilmConfig::from_toml_str(&cfg.to_toml_string()).unwrap();
    assert_eq!(back, cfg);
    // the rigid-disk scene is the default with its [output] and explicit keys
    let mut rigid = BifilmConfig::from_toml_str(&scene("bifilm-rigid-disk.toml")).unwrap();
    assert_eq!(rigid.numerics(), cfg.numerics());
    rigid.output = cfg.output.clone();
    rigid.mesh = cfg.mesh.clone();
    rigid.solid.rings = None;
    // the scene runs the implicit coupling (the explicit one needs ~4x more steps)
    assert_eq!(rigid.coupling.scheme, SchemeKind::Implicit);
    rigid.coupling.scheme = cfg.coupling.scheme;
    assert_eq!(rigid, cfg);
}

#[test]
fn scene_model_refuses_an_unknown_model() {
    let err = scene_model("model = \"casting-2\"\n").unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("model") && msg.contains("bifilm"), "{msg}");
    // a broken bifilm file is still routed to the bifilm parser, which names the line
    let broken = "model = \"bifilm\"\n[solid]\nsize = = 3\n";
    assert_eq!(scene_model(broken), Ok(SceneModel::Bifilm));
    assert!(matches!(
        BifilmConfig::from_toml_str(broken),
        Err(ConfigError::Parse { line: 3, .. })
    ));
}

#[test]
fn validation_names_key_value_range_and_unit() {
    let mut cfg = BifilmConfig::default();
    cfg.fluid.viscosity = -1.0;
    assert_eq!(
        cfg.validate().unwrap_err().to_string(),
        "fluid.viscosity = -1 Pa.s is not allowed: must be in [1e-6, 1e4] Pa.s"
    );
    let mut cfg = BifilmConfig::default();
    cfg.solid.poisson = 0.5;
    assert_eq!(
        cfg.validate().unwrap_err().to_string(),
        "solid.poisson = 0.5 is not allowed: must be in [0, 0.5)"
    );
    // NaN is not "0 = from preset"
    for v in [f64::NAN, f64::INFINITY, -1e-3] {
        let mut cfg = BifilmConfig::default();
        cfg.coupling.max_step = Some(v);
        let msg = cfg.validate().unwrap_err().to_string();
        assert!(
            msg.starts_with("coupling.max_step = ") && msg.contains("{0 (from preset)}"),
            "{msg}"
        );
    }
    let mut cfg = BifilmConfig::default();
    cfg.solid.youngs_modulus = 0.0;
    let msg = cfg.validate().unwrap_err().to_string();
    assert!(msg.starts_with("solid.youngs_modulus = 0 Pa"), "{msg}");
}

#[test]
fn cross_field_rules() {
    // the solid must start inside the domain
    let mut cfg = BifilmConfig::default();
    cfg.solid.centre_y = 0.0195;
    let msg = cfg.validate().unwrap_err().to_string();
    assert!(
        msg.contains("solid.centre_y") && msg.contains("(0.001, 0.019) m"),
        "{msg}"
    );
    // a solid smaller than two fluid elements is refused with the element size
    let mut cfg = BifilmConfig::default();
    cfg.solid.size = 3e-4;
    let msg = cfg.validate().unwrap_err().to_string();
    assert!(
        msg.contains("solid.size") && msg.contains("2 fluid elements"),
        "{msg}"
    );
    // output times inside the run
    let mut cfg = BifilmConfig::default();
    cfg.output.interval = Some(1.0);
    let msg = cfg.validate().unwrap_err().to_string();
    assert!(
        msg.contains("output.interval = 1 s") && msg.contains("run.end"),
        "{msg}"
    );
    let mut cfg = BifilmConfig::default();
    cfg.output.pictures = vec![0.01, 0.5];
    assert!(cfg
        .validate()
        .unwrap_err()
        .to_string()
        .contains("output.pictures = 0.5"));
    // a scene for another model
    let cfg = BifilmConfig {
        model: "casting".into(),
        ..Default::default()
    };
    assert!(cfg.validate().unwrap_err().to_string().contains("model"));
    // a one-particle-per-side square
    let mut cfg = BifilmConfig::default();
    cfg.solid.shape = castfmu_core::bifilm::ShapeKind::Square;
    cfg.solid.per_side = Some(1);
    assert!(cfg
        .validate()
        .unwrap_err()
        .to_string()
        .contains("solid.per_side"));
}

#[test]
fn toml_errors_carry_line_and_key() {
    let text = "model = \"bifilm\"\n\n[solid]\nsize = 2e-3\ncolour = 3\n";
    match BifilmConfig::from_toml_str(text) {
        Err(ConfigError::Parse {
            line, key, message, ..
        }) => {
            assert_eq!(line, 5);
            assert_eq!(key, "solid.colour");
            assert!(message.contains("colour"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    let text = "model = \"bifilm\"\n[coupling]\nmode = \"floppy\"\n";
    let err = BifilmConfig::from_toml_str(text).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("line 3") && msg.contains("coupling.mode") && msg.contains("elastic"),
        "{msg}"
    );
    let text = "model = \"bifilm\"\n[fluid]\ndensity = \"heavy\"\n";
    assert!(matches!(
        BifilmConfig::from_toml_str(text),
        Err(ConfigError::Parse { line: 3, .. })
    ));
}

/// A valid value of `kind` different from `current`.
fn another_value(kind: ParamKind, current: ParamValue) -> ParamValue {
    match (kind, current) {
        (ParamKind::Real { min, max, .. }, ParamValue::Real(x)) => {
            let (lo, hi) = (min.max(-1e3), max.min(1e3));
            let mut v = lo + 0.37 * (hi - lo);
            if v == x {
                v = lo + 0.61 * (hi - lo);
            }
            ParamValue::Real(v)
        }
        (ParamKind::Integer { min, max, .. }, ParamValue::Integer(i)) => {
            ParamValue::Integer(if i == max { min.max(max - 1) } else { max })
        }
        (ParamKind::Boolean, ParamValue::Boolean(b)) => ParamValue::Boolean(!b),
        other => panic!("getter returned the wrong type: {other:?}"),
    }
}

#[test]
fn registry_round_trips_every_parameter() {
    let keys: Vec<&str> = bifilm_params().iter().map(|p| p.key).collect();
    let unique: std::collections::HashSet<_> = keys.iter().collect();
    assert_eq!(unique.len(), keys.len(), "duplicate keys");
    for spec in bifilm_params() {
        let mut cfg = BifilmConfig::default();
        let start = (spec.get)(&cfg);
        spec.check(start)
            .unwrap_or_else(|e| panic!("default of {} refused: {e}", spec.key));
        let v = another_value(spec.kind, start);
        assert_ne!(v, start, "{}", spec.key);
        spec.apply(&mut cfg, v).unwrap();
        assert_eq!((spec.get)(&cfg), v, "{} did not round-trip", spec.key);
        // and through the scene text: every key is its TOML path
        let back: BifilmConfig = toml::from_str(&cfg.to_toml_string()).unwrap();
        assert_eq!((spec.get)(&back), v, "{} through TOML", spec.key);
        assert_eq!(find_bifilm_param(spec.key).unwrap().key, spec.key);
    }
    assert!(matches!(
        find_bifilm_param("solid.colour"),
        Err(ConfigError::UnknownKey(_))
    ));
}

/// Every enumeration code means the word a scene file uses for it: the fmpy scene
/// script maps words to codes through the FMU's descriptions ("0 = tracer, ...").
#[test]
fn enum_codes_are_the_scene_words() {
    let mut checked = 0;
    for spec in bifilm_params() {
        let ParamKind::Integer { meanings, .. } = spec.kind else {
            continue;
        };
        for &(code, word) in meanings {
            // Codes that mean "no value" rather than a scene word.
            if word == "from preset" || word == "unlimited" || word == "no refinement" {
                continue;
            }
            let mut cfg = BifilmConfig::default();
            spec.apply(&mut cfg, ParamValue::Integer(code)).unwrap();
            let text = cfg.to_toml_string();
            let field = spec.key.rsplit('.').next().unwrap();
            assert!(
                text.contains(&format!("{field} = \"{word}\"")),
                "{} = {code} should serialise as \"{word}\":\n{text}",
                spec.key
            );
            checked += 1;
        }
    }
    // preset 3 + shape 3 + material 2 + mode 4 + scheme 2 + nonlinear 2 + outflow 2
    // + time scheme 2 + the four thermal walls' kind 4 × 5
    assert_eq!(checked, 40);
    // an unknown code is refused, not ignored
    let spec = find_bifilm_param("coupling.mode").unwrap();
    let err = spec
        .apply(&mut BifilmConfig::default(), ParamValue::Integer(4))
        .unwrap_err();
    assert!(err.to_string().contains("3 = fixed"), "{err}");
    // a Real for an Integer parameter is refused
    assert!(spec
        .apply(&mut BifilmConfig::default(), ParamValue::Real(1.0))
        .is_err());
}

#[test]
fn presets_give_the_documented_meshes_and_explicit_keys_win() {
    let mut cfg = BifilmConfig::default();
    for (preset, cells) in [
        (Preset::Fast, (21, 41)),
        (Preset::Balanced, (41, 81)),
        (Preset::Accurate, (81, 161)),
    ] {
        cfg.numerics.preset = preset;
        let n = cfg.numerics();
        assert_eq!((n.nx, n.ny), cells, "{preset:?}");
        assert!(n.max_step > 0.0 && n.safety > 0.0 && n.safety <= 1.0);
    }
    cfg.numerics.preset = Preset::Fast;
    cfg.mesh.nx = Some(30);
    cfg.coupling.max_step = Some(2e-5);
    cfg.solid.rings = Some(4);
    let n = cfg.numerics();
    assert_eq!((n.nx, n.ny, n.max_step, n.rings), (30, 41, 2e-5, 4));
    assert_eq!(cfg.particle_count(), 1 + 3 * 4 * 5);
    // penalty: 1e6 max(mu, rho_f U d) with U the C_D = 1 terminal speed (0.106 m/s)
    let u = castfmu_core::bifilm::terminal_speed_estimate(&cfg);
    assert!((u - 0.1059).abs() < 1e-3, "{u}");
    assert!((n.penalty - 1e6 * 8800.0 * u * 2e-3).abs() < 1e-6 * n.penalty);
}

/// Bilinear interpolation reproduces a linear field exactly: the wall velocities of a
/// graded mesh equal the field at the wall nodes to rounding (1e-15 of values ~1).
#[test]
fn farfield_walls_reproduce_a_linear_field_exactly() {
    let (w, h) = (0.010, 0.020);
    let f = |x: f64, y: f64| [0.3 + 20.0 * x - 7.0 * y, -0.1 + 5.0 * x + 11.0 * y];
    let grid = FarField::sampled(w, h, f);
    assert_eq!(grid.u.len(), GRID_NX * GRID_NY);
    assert_eq!(grid.point(GRID_NX - 1, GRID_NY - 1), [w, h]);
    let mesh = NodeMesh::graded(
        w,
        h,
        17,
        33,
        Grading::Geometric { ratio: 1.07 },
        Grading::BothEnds { beta: 1.3 },
    )
    .unwrap();
    let walls = grid.wall_conditions(&mesh);
    for wall in Wall::ALL {
        let nodes = mesh.wall_nodes(wall);
        let WallBc::Nodal(values) = walls.get(wall) else {
            panic!("{wall:?} is not nodal")
        };
        assert_eq!(values.len(), nodes.len());
        for (k, v) in nodes.iter().zip(values) {
            let [x, y] = mesh.node_xy(*k);
            let exact = f(x, y);
            for c in 0..2 {
                assert!(
                    (v[c] - exact[c]).abs() < 1e-14,
                    "{wall:?} node ({x}, {y}): {} vs {}",
                    v[c],
                    exact[c]
                );
            }
        }
    }
    // interior points too, and outside points clamp to the boundary
    let p = grid.velocity_at(0.00123, 0.01777);
    let e = f(0.00123, 0.01777);
    assert!((p[0] - e[0]).abs() < 1e-14 && (p[1] - e[1]).abs() < 1e-14);
    assert_eq!(grid.velocity_at(-1.0, 0.0), grid.velocity_at(0.0, 0.0));
    assert!(grid
        .velocity_at(f64::NAN, 0.0)
        .iter()
        .all(|v| v.is_finite()));
}

/// `numerics.time_scheme`: backward Euler unless asked, "bdf2" reaches the fluid solver,
/// an unknown name is refused naming the key's values, and the FMU parameter maps
/// 0/1 to the two.
#[test]
fn time_scheme_key_reaches_the_fluid() {
    use castfmu_core::flow::TimeScheme;
    let base = "model = \"bifilm\"\n[numerics]\npreset = \"fast\"\n";
    let default = BifilmConfig::from_toml_str(base).unwrap();
    assert_eq!(
        default.setup().unwrap().fluid_numerics.time_scheme,
        TimeScheme::BackwardEuler
    );
    let bdf2 = BifilmConfig::from_toml_str(&format!("{base}time_scheme = \"bdf2\"\n")).unwrap();
    assert_eq!(
        bdf2.setup().unwrap().fluid_numerics.time_scheme,
        TimeScheme::Bdf2
    );
    let err = BifilmConfig::from_toml_str(&format!("{base}time_scheme = \"crank\"\n"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("backward_euler") && err.contains("bdf2"),
        "{err}"
    );
    let param = find_bifilm_param("numerics.time_scheme").unwrap();
    let mut cfg = default.clone();
    (param.set)(&mut cfg, ParamValue::Integer(1));
    assert_eq!(
        cfg.setup().unwrap().fluid_numerics.time_scheme,
        TimeScheme::Bdf2
    );
    assert_eq!((param.get)(&cfg), ParamValue::Integer(1));
}
