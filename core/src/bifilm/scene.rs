//! Loading a bifilm scene: the TOML text parsed into a [`BifilmConfig`] (errors with
//! line, column and key), validated — every scalar against its range in the registry
//! ([`super::params`]), then the rules between fields — and the preset resolved into
//! [`BifilmNumerics`] ([`super::preset`]). Data flows one way: the configuration types,
//! the registry and presets built on them, the loading built on all three.

use super::config::{BifilmConfig, BifilmNumerics, ModeKind, ShapeKind, MODEL_NAME};
use super::params::bifilm_params;
use super::preset::rule;
use crate::config::error::parse_toml;
use crate::config::{format_number, ConfigError};

/// Most solid particles a scene may ask for.
pub const MAX_PARTICLES: usize = 50_000;

impl BifilmConfig {
    /// Parses a TOML scene; errors carry the line, the column and the key.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let cfg: BifilmConfig = parse_toml(text)?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Serialises back to TOML.
    pub fn to_toml_string(&self) -> String {
        // Plain data with string keys: serialising cannot fail.
        toml::to_string(self).unwrap_or_default()
    }

    /// Checks every scalar against its registry range, then the cross-field rules.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let inconsistent = |key: &str, value: String, reason: String| ConfigError::Inconsistent {
            key: key.to_string(),
            value,
            reason,
        };
        if self.model != MODEL_NAME {
            return Err(inconsistent(
                "model",
                format!("\"{}\"", self.model),
                format!("a bifilm scene says model = \"{MODEL_NAME}\""),
            ));
        }
        for spec in bifilm_params() {
            spec.check((spec.get)(self))?;
        }
        self.validate_output()?;
        let (w, h) = (self.domain.width, self.domain.height);
        let s = &self.solid;
        // The solid starts inside the fluid domain, off the walls: the MLS supports of
        // the coupling need fluid nodes all round it.
        let half = 0.5 * s.size;
        let sides = [
            ("solid.centre_x", s.centre_x, w, "domain.width"),
            ("solid.centre_y", s.centre_y, h, "domain.height"),
        ];
        for (key, c, len, len_key) in sides {
            if c - half <= 0.0 || c + half >= len {
                return Err(inconsistent(
                    key,
                    format!("{} m", format_number(c)),
                    format!(
                        "the solid (half size {} m) must start inside the domain: \
                         {key} in ({}, {}) m for {len_key} = {} m",
                        format_number(half),
                        format_number(half),
                        format_number(len - half),
                        format_number(len)
                    ),
                ));
            }
        }
        if self.channel.enabled && self.farfield.enabled {
            return Err(inconsistent(
                "channel.enabled",
                "true".into(),
                "the channel's walls and the far field's are exclusive: set farfield.enabled \
                 = false or channel.enabled = false"
                    .into(),
            ));
        }
        if s.poisson >= 0.5 && self.coupling.mode == ModeKind::Elastic {
            return Err(inconsistent(
                "solid.poisson",
                format_number(s.poisson),
                "an elastic solid needs ν < 0.5 (plane strain is singular at 0.5)".into(),
            ));
        }
        let n = self.numerics();
        if n.nx * n.ny > 400_000 {
            return Err(inconsistent(
                "mesh.nx",
                n.nx.to_string(),
                format!(
                    "mesh.nx × mesh.ny = {} elements exceeds 4e5 (a direct LU per step)",
                    n.nx * n.ny
                ),
            ));
        }
        if self.solid.shape == ShapeKind::Square && n.per_side < 2 {
            return Err(inconsistent(
                "solid.per_side",
                n.per_side.to_string(),
                "a square needs at least 2 particles per side".into(),
            ));
        }
        if self.solid.shape == ShapeKind::Ring {
            self.ring().check().map_err(|(datum, reason)| {
                let (key, value) = match datum {
                    "length" => ("solid.size", format_number(s.size)),
                    "layers" => ("solid.layers", self.numerics().layers.to_string()),
                    _ => ("solid.wall", format_number(s.wall)),
                };
                inconsistent(key, value, reason)
            })?;
        }
        let particles = self.particle_count();
        if particles > MAX_PARTICLES {
            let key = match self.solid.shape {
                ShapeKind::Disk => "solid.rings",
                ShapeKind::Square => "solid.per_side",
                ShapeKind::Ring => "solid.layers",
            };
            return Err(inconsistent(
                key,
                particles.to_string(),
                format!(
                    "{particles} solid particles exceed {MAX_PARTICLES} (the EFG tables and the \
                     MLS map grow with them): fewer rows, or a thicker ring wall"
                ),
            ));
        }
        if self.refinement.levels > 0 {
            let elements = self.fluid_mesh()?.n_elements();
            if elements > 400_000 {
                return Err(inconsistent(
                    "refinement.levels",
                    self.refinement.levels.to_string(),
                    format!(
                        "the refined mesh has {elements} elements, more than 4e5 (a direct LU \
                         per step): fewer levels or a coarser base mesh"
                    ),
                ));
            }
        }
        // The solid must span a few fluid elements, or the MLS coupling sees it as a
        // point: at least 2 (refined) elements across its size.
        let fine = f64::from(1u32 << self.refinement.levels.min(8));
        let hx = w / n.nx as f64 / fine;
        let hy = h / n.ny as f64 / fine;
        if s.size < 2.0 * hx.min(hy) {
            return Err(inconsistent(
                "solid.size",
                format!("{} m", format_number(s.size)),
                format!(
                    "the solid must span at least 2 fluid elements (element {} m × {} m): \
                     refine mesh.nx/mesh.ny or enlarge the solid",
                    format_number(hx),
                    format_number(hy)
                ),
            ));
        }
        Ok(())
    }

    fn validate_output(&self) -> Result<(), ConfigError> {
        let end = self.run.end;
        let refuse = |key: &str, value: f64, range: String, unit: &str| ConfigError::OutOfRange {
            key: key.to_string(),
            value: format_number(value),
            range,
            unit: unit.to_string(),
        };
        if let Some(dt) = self.output.interval {
            if !(dt.is_finite() && dt > 0.0 && dt <= end) {
                return Err(refuse(
                    "output.interval",
                    dt,
                    format!("(0, run.end = {}]", format_number(end)),
                    "s",
                ));
            }
        }
        if let Some(&t) = self
            .output
            .pictures
            .iter()
            .find(|t| !(t.is_finite() && **t >= 0.0 && **t <= end))
        {
            return Err(refuse(
                "output.pictures",
                t,
                format!("[0, run.end = {}]", format_number(end)),
                "s",
            ));
        }
        if self.output.fields_every == 0 {
            return Err(refuse(
                "output.fields_every",
                0.0,
                "[1, 2^32)".into(),
                "intervals",
            ));
        }
        Ok(())
    }

    /// Applies the preset where no explicit value is given.
    pub fn numerics(&self) -> BifilmNumerics {
        let r = rule(self.numerics.preset);
        let (pnx, pny) = r.cells(self.domain.width, self.domain.height);
        let nx = self.mesh.nx.map_or(pnx, |v| v as usize);
        let ny = self.mesh.ny.map_or(pny, |v| v as usize);
        let speed = self.flow_speed_scale();
        let f = &self.fluid;
        BifilmNumerics {
            nx,
            ny,
            grading_x: self.mesh.grading_x.unwrap_or(1.0),
            grading_y: self.mesh.grading_y.unwrap_or(1.0),
            rings: self.solid.rings.map_or(r.rings, |v| v as usize),
            per_side: self.solid.per_side.map_or(r.per_side, |v| v as usize),
            layers: self.solid.layers.map_or(r.layers, |v| v as usize),
            solid_support: self.solid.support.unwrap_or(r.solid_support),
            gauss_order: r.gauss_order,
            fluid_support: self.coupling.fluid_support.unwrap_or(r.fluid_support),
            max_step: self.coupling.max_step.unwrap_or(r.max_step),
            safety: self.coupling.safety.unwrap_or(r.safety),
            // λ = 1e6 × max(μ, ρ U L) (crate::flow::FluidNumerics::for_flow): U the
            // constant-C_D terminal speed or the channel's centre-line speed, L the
            // solid's size.
            penalty: f
                .penalty
                .unwrap_or(1e6 * f.viscosity.max(f.density * speed * self.solid.size)),
            nonlinear: self.numerics.nonlinear.unwrap_or(r.nonlinear),
            fluid_tolerance: self.numerics.fluid_tolerance.unwrap_or(r.fluid_tolerance),
            fluid_max_iterations: self
                .numerics
                .fluid_max_iterations
                .map_or(r.fluid_max_iterations, |v| v as usize),
            refinement_margin: self.refinement.margin.unwrap_or(r.refinement_margin),
        }
    }

    /// Number of solid particles the resolved numerics give.
    pub fn particle_count(&self) -> usize {
        let n = self.numerics();
        match self.solid.shape {
            ShapeKind::Disk => 1 + 3 * n.rings * (n.rings + 1),
            ShapeKind::Square => n.per_side * n.per_side,
            ShapeKind::Ring => {
                let ring = self.ring();
                (0..ring.layers).fold(0usize, |n, k| n.saturating_add(ring.row_count(k)))
            }
        }
    }
}
