//! Loading a casting scene: the TOML text parsed into a [`CastingConfig`] (errors
//! with line, column and key) and validated — every scalar against its range in the
//! registry ([`super::params`]), then the rules between fields. Data flows one way:
//! the configuration types, the registry built on them, the loading built on both.

use super::config::{CastingConfig, WindowConfig};
use super::params::casting_params;
use crate::config::error::parse_toml;
use crate::config::{format_number, ConfigError};

impl CastingConfig {
    /// Parses a TOML scene; errors carry the line, the column and the key.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let cfg: CastingConfig = parse_toml(text)?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Serialises back to TOML (for `castfmu` summaries and round trips).
    pub fn to_toml_string(&self) -> String {
        // Serialising plain data to TOML cannot fail: no maps with non-string keys.
        toml::to_string(self).unwrap_or_default()
    }

    /// Checks every scalar against its registry range, then cross-field rules.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for spec in casting_params() {
            spec.check((spec.get)(self))?;
        }
        self.output.validate()?;
        let inconsistent = |key: &str, value: f64, reason: String| ConfigError::Inconsistent {
            key: key.to_string(),
            value: format_number(value),
            reason,
        };
        let (w, h) = (self.domain.width, self.domain.height);
        if self.probe.x > w {
            return Err(inconsistent(
                "probe.x",
                self.probe.x,
                format!(
                    "the probe must lie inside the domain, x in [0, domain.width = {} m]",
                    format_number(w)
                ),
            ));
        }
        if self.probe.y > h {
            return Err(inconsistent(
                "probe.y",
                self.probe.y,
                format!(
                    "the probe must lie inside the domain, y in [0, domain.height = {} m]",
                    format_number(h)
                ),
            ));
        }
        self.window.check_inside(w, h)?;
        let si = &self.alloy.si;
        if si.c0 > 0.0 && si.c0 >= si.c_eutectic {
            return Err(inconsistent("alloy.si.c0", si.c0, format!("only hypoeutectic alloys are modelled: must be below alloy.si.c_eutectic = {} wt%", format_number(si.c_eutectic))));
        }
        let alloy = self.alloy.to_alloy();
        let table = crate::casting::solidification::EnthalpyTable::new(&alloy);
        if table.solidus() <= 0.0 {
            return Err(inconsistent("alloy.t_melt", self.alloy.t_melt, format!("the end of solidification would be at {} K, below 0 K: check the compositions and liquidus slopes alloy.si.c0, alloy.si.k, alloy.si.m, alloy.si.c_eutectic, alloy.mg.c0, alloy.mg.k, alloy.mg.m", format_number(table.solidus()))));
        }
        if self.physics.solutes.any() && self.initial.temperature < table.liquidus() {
            return Err(inconsistent("initial.temperature", self.initial.temperature, format!("transported solutes start from a fully liquid casting: must be at or above the liquidus {} K of alloy.t_melt with the composition alloy.si.c0, alloy.mg.c0", format_number(table.liquidus()))));
        }
        if self.physics.porosity && !self.physics.solutes.h {
            return Err(ConfigError::Inconsistent {
                key: "physics.porosity".into(),
                value: "true".into(),
                reason: "the pores grow from the dissolved hydrogen: set physics.solutes.h = true"
                    .into(),
            });
        }
        if self.physics.porosity {
            self.porosity
                .pore_params(&self.alloy, self.flow.lambda2)
                .validate()
                .map_err(|e| ConfigError::Inconsistent {
                    key: "porosity.n0".into(),
                    value: format_number(self.porosity.n0),
                    reason: e.to_string(),
                })?;
        }
        let n = self.numerics();
        for (key, v) in [("mesh.nx", n.nx), ("mesh.ny", n.ny)] {
            if !(1..=4000).contains(&v) {
                return Err(inconsistent(
                    key,
                    v as f64,
                    "the resolved cell count must be in [1, 4000]".into(),
                ));
            }
        }
        if n.nx * n.ny > 4_000_000 {
            return Err(inconsistent(
                "mesh.nx",
                n.nx as f64,
                format!("mesh.nx × mesh.ny = {} cells exceeds 4e6", n.nx * n.ny),
            ));
        }
        Ok(())
    }
}

impl WindowConfig {
    /// The window lies inside a `width × height` domain (m), to 1e-12 of its size;
    /// else the error names the key and the bound. (The registry checks each key's
    /// own range, x0, y0 >= 0 among them.)
    pub fn check_inside(&self, width: f64, height: f64) -> Result<(), ConfigError> {
        let tol = 1e-12 * width.max(height);
        let outside = |key: &str, value: f64, reason: String| ConfigError::Inconsistent {
            key: key.to_string(),
            value: format_number(value),
            reason,
        };
        for (key, value) in [("window.x0", self.x0), ("window.y0", self.y0)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(outside(
                    key,
                    value,
                    "the window's corner must lie in the domain: >= 0 m".into(),
                ));
            }
        }
        for (key, value) in [("window.width", self.width), ("window.height", self.height)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(outside(key, value, "the window needs a size: > 0 m".into()));
            }
        }
        if self.x0 + self.width > width + tol {
            return Err(outside("window.width", self.width, format!("the window must lie inside the domain: window.x0 + window.width <= domain.width = {} m (window.x0 = {} m)", format_number(width), format_number(self.x0))));
        }
        if self.y0 + self.height > height + tol {
            return Err(outside("window.height", self.height, format!("the window must lie inside the domain: window.y0 + window.height <= domain.height = {} m (window.y0 = {} m)", format_number(height), format_number(self.y0))));
        }
        Ok(())
    }
}
