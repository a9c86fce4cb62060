//! Configuration: TOML parsing, validation messages, parameter registry.
use castfmu_core::casting::{casting_params, find_param, CastingConfig};
use castfmu_core::config::{ConfigError, ParamKind, ParamValue};
use castfmu_core::verification::{PLATE_SCENE, STEFAN_SCENE};

#[test]
fn scenes_parse_and_validate() {
    let mut plate = CastingConfig::from_toml_str(PLATE_SCENE).expect("plate");
    // The plate scene is the documented default (its [output] is the CLI's).
    plate.output = Default::default();
    assert_eq!(plate, CastingConfig::default());
    CastingConfig::from_toml_str(STEFAN_SCENE).expect("stefan");
}

#[test]
fn negative_conductivity_message_names_key_value_range_unit() {
    let mut cfg = CastingConfig::default();
    cfg.alloy.k_l = -3.0;
    let e = cfg.validate().expect_err("refused");
    assert_eq!(
        e.to_string(),
        "alloy.k_l = -3 W/(m.K) is not allowed: must be in [0.1, 2000] W/(m.K)"
    );
}

#[test]
fn properties_outside_their_physical_range_are_refused_where_they_are_set() {
    // Issue 19: alloy.c_s = 1e-300 passed validation and failed at t = 0 as a
    // non-finite residual. Each of these is a number no metal has.
    type Case = (&'static str, fn(&mut CastingConfig), &'static str);
    let cases: [Case; 5] = [
        (
            "alloy.c_s",
            |c| c.alloy.c_s = 1e-300,
            "alloy.c_s = 1e-300 J/(kg.K) is not allowed: must be in [50, 1e4] J/(kg.K)",
        ),
        (
            "alloy.rho_l",
            |c| c.alloy.rho_l = 1.0,
            "alloy.rho_l = 1 kg/m3 is not allowed: must be in [100, 3e4] kg/m3",
        ),
        (
            "alloy.t_melt",
            |c| c.alloy.t_melt = 1e4,
            "alloy.t_melt = 1e4 K is not allowed: must be in [200, 4000] K",
        ),
        (
            "flow.viscosity",
            |c| c.flow.viscosity = 1e-9,
            "flow.viscosity = 1e-9 Pa.s is not allowed: must be in [1e-4, 10] Pa.s",
        ),
        (
            "porosity.sigma",
            |c| c.porosity.sigma = 0.0,
            "porosity.sigma = 0 N/m is not allowed: must be in [0.01, 5] N/m",
        ),
    ];
    for (key, set, message) in cases {
        let mut cfg = CastingConfig::default();
        set(&mut cfg);
        let e = cfg.validate().expect_err(key);
        assert_eq!(e.to_string(), message, "{key}");
    }
}

#[test]
fn nan_and_infinity_always_refused() {
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut cfg = CastingConfig::default();
        cfg.boundary.bottom.htc = v;
        let msg = cfg.validate().expect_err("refused").to_string();
        assert!(msg.starts_with("boundary.bottom.htc = "), "{msg}");
        assert!(msg.contains("W/(m2.K)"), "{msg}");
        // Optional values too: NaN is not "0 = from preset".
        let mut cfg = CastingConfig::default();
        cfg.time.dt = Some(v);
        assert!(cfg.validate().is_err());
    }
}

#[test]
fn physically_impossible_values_refused() {
    let mut cfg = CastingConfig::default();
    cfg.initial.temperature = 0.0;
    assert!(cfg
        .validate()
        .expect_err("0 K")
        .to_string()
        .starts_with("initial.temperature = 0 K"));
    let mut cfg = CastingConfig::default();
    cfg.domain.width = 0.0;
    assert!(cfg
        .validate()
        .expect_err("zero size")
        .to_string()
        .contains("domain.width"));
    let mut cfg = CastingConfig::default();
    cfg.mesh.nx = Some(5000);
    let msg = cfg.validate().expect_err("too many").to_string();
    assert!(msg.starts_with("mesh.nx = 5000"), "{msg}");
    let mut cfg = CastingConfig::default();
    cfg.time.dt = Some(1e-7);
    let msg = cfg.validate().expect_err("dt").to_string();
    assert_eq!(
        msg,
        "time.dt = 1e-7 s is not allowed: must be in {0 (from preset)} or [1e-6, 100] s"
    );
}

#[test]
fn cross_field_checks() {
    let mut cfg = CastingConfig::default();
    cfg.probe.y = 0.5;
    let msg = cfg.validate().expect_err("probe").to_string();
    assert!(
        msg.starts_with("probe.y = 0.5 is not allowed: the probe must lie inside the domain"),
        "{msg}"
    );
    let mut cfg = CastingConfig::default();
    cfg.window.x0 = 0.02;
    assert!(cfg
        .validate()
        .expect_err("window")
        .to_string()
        .starts_with("window.width"));
    let mut cfg = CastingConfig::default();
    cfg.alloy.si.c0 = 13.0;
    assert!(cfg
        .validate()
        .expect_err("hyper")
        .to_string()
        .contains("hypoeutectic"));
}

#[test]
fn toml_errors_carry_line_and_key() {
    let text = "preset = \"fast\"\n[alloy]\nk_l = 80.0\nconductivity = 3\n";
    match CastingConfig::from_toml_str(text) {
        Err(ConfigError::Parse { line, message, .. }) => {
            assert_eq!(line, 4);
            assert!(message.contains("conductivity"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    let text = "[boundary.bottom]\nkind = \"radiative\"\n";
    let msg = CastingConfig::from_toml_str(text)
        .expect_err("bad kind")
        .to_string();
    assert!(msg.contains("line 2") && msg.contains("radiative"), "{msg}");
    assert!(msg.contains("key boundary.bottom.kind"), "{msg}");
    let text = "[domain]\nwidth = \"wide\"\n";
    let msg = CastingConfig::from_toml_str(text)
        .expect_err("type")
        .to_string();
    assert!(
        msg.starts_with("scene line 2, column 9, key domain.width: "),
        "{msg}"
    );
    // A parsed but out-of-range value is reported by validation with its key.
    let msg = CastingConfig::from_toml_str("[alloy]\nk_s = -1\n")
        .expect_err("range")
        .to_string();
    assert!(msg.starts_with("alloy.k_s = -1 W/(m.K)"), "{msg}");
}

#[test]
fn registry_round_trips_every_parameter() {
    let cfg = CastingConfig::default();
    let mut keys = std::collections::HashSet::new();
    for p in casting_params() {
        assert!(keys.insert(p.key), "duplicate {}", p.key);
        let v = (p.get)(&cfg);
        p.check(v)
            .unwrap_or_else(|e| panic!("default of {} refused: {e}", p.key));
        let mut c2 = cfg.clone();
        (p.set)(&mut c2, v);
        assert_eq!(c2, cfg, "{}", p.key);
    }
    // Every wall has 4 parameters; ≥ 50 scalars in all.
    assert!(casting_params().len() >= 50);
}

#[test]
fn registry_sets_and_refuses() {
    let mut cfg = CastingConfig::default();
    let htc = find_param("boundary.bottom.htc").expect("key");
    htc.apply(&mut cfg, ParamValue::Real(5000.0)).expect("ok");
    assert_eq!(cfg.boundary.bottom.htc, 5000.0);
    assert!(htc.apply(&mut cfg, ParamValue::Real(f64::NAN)).is_err());
    assert_eq!(cfg.boundary.bottom.htc, 5000.0);
    let kind = find_param("alloy.microsegregation").expect("key");
    assert!(matches!(
        kind.kind,
        ParamKind::Integer { min: 0, max: 1, .. }
    ));
    let msg = kind
        .apply(&mut cfg, ParamValue::Integer(7))
        .expect_err("enum")
        .to_string();
    assert!(msg.contains("0 = lever, 1 = scheil"), "{msg}");
    let nx = find_param("mesh.nx").expect("key");
    nx.apply(&mut cfg, ParamValue::Integer(20)).expect("ok");
    assert_eq!(cfg.mesh.nx, Some(20));
    nx.apply(&mut cfg, ParamValue::Integer(0)).expect("ok");
    assert_eq!(cfg.mesh.nx, None);
    assert!(matches!(
        find_param("nope"),
        Err(ConfigError::UnknownKey(_))
    ));
}
