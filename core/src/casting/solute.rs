//! Solutes (2.4) of PHYSICS.md part A and the local-equilibrium closure of the mushy
//! zone with a transported composition: given a cell's enthalpy, solute contents and
//! solid history, find g_l, T and the liquid concentrations (T = T_m + Σ_j m_j C_l,j,
//! the state function H(T, g_l) of [`Alloy::enthalpy_at`]), with Scheil, lever-rule and
//! hydrogen (complete solid diffusion) partitioning and the Si eutectic plateau.
//!
//! [`SoluteSpec`] and [`Diffusivity`] describe a solute, [`Closure`] solves a cell's
//! state ([`Closure::state`], [`CellState`]), [`SoluteField`] holds the per-cell
//! contents; [`transport`] is the conservative finite-volume transport of (2.4).
//!
//! Derivation, the closed-cell checks and the default diffusivities:
//! `docs/NUMERICS.md`, "Solutes and the mushy-zone closure".

pub mod transport;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::casting::solidification::{Alloy, Microsegregation, State, SCHEIL_FLOOR};
use crate::numerics::mesh::Mesh;

pub use transport::{SoluteTransport, TransportReport, TransportStep};

/// Largest number of solutes a closure carries (Si, Mg, H and one spare).
pub const MAX_SOLUTES: usize = 4;

/// Molar gas constant R (J/(mol K)).
pub const GAS_CONSTANT: f64 = 8.314_462_618;

/// Default liquid diffusivity of Si and Mg in Al (m²/s) *(default: the value used
/// for both by the directChillFoam DC-casting code; Du et al. 2003 assess the same
/// order)*.
pub const DEFAULT_LIQUID_DIFFUSIVITY: f64 = 3.0e-9;

/// Name of the inclusion pseudo-solute ([`SoluteSpec::inclusions`]).
pub const INCLUSIONS: &str = "inclusions";

/// Pseudo-concentration of the nominal melt's inclusions (–): a scale only.
pub const INCLUSION_NOMINAL: f64 = 1e-3;

/// Hydrogen partition coefficient k_H (PHYSICS.md).
pub const HYDROGEN_PARTITION: f64 = 0.069;

/// A balance coefficient `a` below `A_MIN_REL · ρl` means no liquid and no new solid
/// in the step (a cell solid at both ends): C_l keeps its last value.
pub(crate) const A_MIN_REL: f64 = 1e-12;

/// Newton/bisection iterations of the closure (bisection alone halves [0, 1] to
/// 1e-16 in 53; Newton usually needs 2–6).
const MAX_CLOSURE_ITERATIONS: usize = 100;

/// Liquid diffusivity of a solute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Diffusivity {
    /// A constant (m²/s).
    Constant(f64),
    /// `D = d0 exp(−q/(R T))`, d0 in m²/s, q in J/mol.
    Arrhenius {
        /// Pre-exponential factor (m²/s).
        d0: f64,
        /// Activation energy (J/mol).
        activation_energy: f64,
    },
}

impl Diffusivity {
    /// D at temperature `t` (K), m²/s; 0 at or below 0 K.
    pub fn at(&self, t: f64) -> f64 {
        match *self {
            Diffusivity::Constant(d) => d,
            Diffusivity::Arrhenius {
                d0,
                activation_energy,
            } => {
                if t > 0.0 {
                    d0 * (-activation_energy / (GAS_CONSTANT * t)).exp()
                } else {
                    0.0
                }
            }
        }
    }
}

/// One transported solute, SI: concentrations as mass fractions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SoluteSpec {
    /// Name for messages and outputs ("Si", "Mg", "H").
    pub name: String,
    /// Nominal concentration C0 (mass fraction).
    pub c0: f64,
    /// Partition coefficient k = C_s*/C_l (–), in (0, 1).
    pub k: f64,
    /// Liquidus slope m (K per unit mass fraction); 0 for hydrogen.
    pub m: f64,
    /// Eutectic liquid concentration (mass fraction) if this solute ends
    /// solidification by a eutectic (Si).
    pub c_eutectic: Option<f64>,
    /// Scheil (no solid diffusion) or lever (complete diffusion in the solid).
    pub model: Microsegregation,
    /// True when the solute freezes into the eutectic at the liquid composition
    /// (Si, Mg); false for hydrogen (it equilibrates with all solid).
    pub eutectic_member: bool,
    /// Liquid diffusivity.
    pub diffusivity: Diffusivity,
    /// True when (2.4) transports it; false: it stays in the closure (it still sets
    /// the liquidus) and each cell's shrinkage is fed by melt of the cell's own
    /// liquid composition, `Q = Q^n − Δt/V ρl (Σ_f F_f) C_l` (no global balance).
    pub transported: bool,
}

impl SoluteSpec {
    /// The alloy's solutes (Si, then Mg) with the alloy's microsegregation model and
    /// the default liquid diffusivity; solutes with `c0 = 0` are left out.
    pub fn from_alloy(alloy: &Alloy) -> Vec<SoluteSpec> {
        let names = ["Si", "Mg", "X3", "X4"];
        alloy
            .solutes
            .iter()
            .enumerate()
            .filter(|(_, s)| s.c0 > 0.0)
            .map(|(i, s)| SoluteSpec {
                name: names.get(i).unwrap_or(&"X").to_string(),
                c0: s.c0,
                k: s.k,
                m: s.m,
                c_eutectic: s.c_eutectic,
                model: alloy.microsegregation,
                eutectic_member: true,
                diffusivity: Diffusivity::Constant(DEFAULT_LIQUID_DIFFUSIVITY),
                transported: true,
            })
            .collect()
    }

    /// The inclusions of the pore model (2.5a) as a passive pseudo-solute: no
    /// diffusion, no liquidus shift, Scheil partition `k` (1: engulfed). Its
    /// "concentration" is the inclusion density relative to the nominal melt's,
    /// scaled to [`INCLUSION_NOMINAL`]: `n = n0 C_l / INCLUSION_NOMINAL` in the
    /// liquid, `n̄ = n0 Q / (ρl INCLUSION_NOMINAL)` per cell.
    pub fn inclusions(k: f64) -> SoluteSpec {
        SoluteSpec {
            name: INCLUSIONS.into(),
            c0: INCLUSION_NOMINAL,
            k,
            m: 0.0,
            c_eutectic: None,
            model: Microsegregation::Scheil,
            eutectic_member: true,
            diffusivity: Diffusivity::Constant(0.0),
            transported: true,
        }
    }

    /// Dissolved hydrogen at `c0` (mass fraction; 1 wt% = 1.12e4 cc/100g):
    /// k_H = 0.069, lever rule over all solid, no liquidus shift, Arrhenius liquid
    /// diffusivity of Vashchenko et al. (PHYSICS.md).
    pub fn hydrogen(c0: f64) -> SoluteSpec {
        SoluteSpec {
            name: "H".into(),
            c0,
            k: HYDROGEN_PARTITION,
            m: 0.0,
            c_eutectic: None,
            model: Microsegregation::Lever,
            eutectic_member: false,
            diffusivity: Diffusivity::Arrhenius {
                d0: 2.34e-4,
                activation_energy: 62_760.0,
            },
            transported: true,
        }
    }
}

/// Bad input to the solute model, naming the solute or cell and the value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SoluteError {
    /// A solute or alloy parameter outside its range.
    #[error("solute {solute}: {parameter} = {value} is invalid: {allowed}")]
    InvalidParameter {
        /// Solute name (or "alloy").
        solute: String,
        /// Parameter name.
        parameter: &'static str,
        /// The refused value.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// More solutes than [`MAX_SOLUTES`].
    #[error("{count} solutes given, at most {max} are supported")]
    TooManySolutes {
        /// Solutes given.
        count: usize,
        /// The cap.
        max: usize,
    },
    /// A NaN or infinite input or result.
    #[error("cell {cell}: {quantity} = {value} is not finite")]
    NonFinite {
        /// Cell index (j*nx + i).
        cell: usize,
        /// What it was.
        quantity: &'static str,
        /// The value.
        value: f64,
    },
    /// A negative solute content.
    #[error("cell {cell}: solute {solute} content Q = {value:e} kg/m³ is negative")]
    NegativeContent {
        /// Cell index.
        cell: usize,
        /// Solute name.
        solute: String,
        /// Q (kg/m³).
        value: f64,
    },
    /// A liquid fraction outside [0, 1].
    #[error("cell {cell}: liquid fraction {value} outside [0, 1]")]
    FractionOutOfRange {
        /// Cell index.
        cell: usize,
        /// The value.
        value: f64,
    },
    /// Array sizes that do not match the mesh or the solute count.
    #[error("{what} has {got} values, expected {expected}")]
    SizeMismatch {
        /// Which input.
        what: &'static str,
        /// Length given.
        got: usize,
        /// Length expected.
        expected: usize,
    },
    /// A time step that is not finite and positive.
    #[error("time step dt = {dt} s must be finite and > 0")]
    InvalidStep {
        /// The step (s).
        dt: f64,
    },
    /// The linear solver failed.
    #[error("solute transport linear solve: {0}")]
    Linalg(String),
}

/// The local-equilibrium closure: material data and solute specifications.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Closure {
    alloy: Alloy,
    solutes: Vec<SoluteSpec>,
    /// Index of the solute carrying the eutectic (first member with `c_eutectic`).
    eutectic: Option<usize>,
    /// Lowest primary fraction: [`SCHEIL_FLOOR`] when a Scheil member exists.
    floor: f64,
}

/// The closure's answer for one cell: the [`State`] the energy Newton needs plus
/// the liquid concentrations and the solute balances `Q_j = a_j C_l,j + b_j`
/// linearised at this liquid fraction (exact in C_l at fixed g).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellState {
    /// Temperature (K).
    pub temperature: f64,
    /// Liquid fraction g_l (–).
    pub liquid_fraction: f64,
    /// dT/dH of the closure at fixed Q (m³ K/J); 0 on a plateau, clamped at 0 from
    /// below (see [`Closure::state`]).
    pub dt_dh: f64,
    /// Boundary g_p between primary and eutectic solid formed in the step.
    pub eutectic_boundary: f64,
    /// Number of solutes used in the arrays below.
    pub count: usize,
    /// Liquid concentrations (mass fraction).
    pub c_l: [f64; MAX_SOLUTES],
    /// Balance slopes a_j (kg/m³ per unit mass fraction).
    pub a: [f64; MAX_SOLUTES],
    /// Balance offsets b_j (kg/m³).
    pub b: [f64; MAX_SOLUTES],
    /// True where C_l,j is fixed by the closure, not by the balance (the eutectic
    /// solute inside its plateau, or a cell without liquid at both ends of the step).
    pub pinned: [bool; MAX_SOLUTES],
}

impl CellState {
    /// The energy solver's view: T, g_l, dT/dH.
    pub fn state(&self) -> State {
        State {
            temperature: self.temperature,
            liquid_fraction: self.liquid_fraction,
            dt_dh: self.dt_dh,
        }
    }

    /// Liquid concentrations of the solutes (mass fraction).
    pub fn liquid_concentration(&self) -> &[f64] {
        &self.c_l[..self.count]
    }
}

/// Per-cell inputs of the closure, copied out of a [`SoluteField`].
#[derive(Clone, Copy, Debug)]
struct CellInputs {
    q: [f64; MAX_SOLUTES],
    s: [f64; MAX_SOLUTES],
    c_old: [f64; MAX_SOLUTES],
    g_old: f64,
    e_old: f64,
}

/// C_l, T and their g-derivatives at one trial g.
#[derive(Clone, Copy, Debug)]
struct Trial {
    t: f64,
    dt_dg: f64,
    g_p: f64,
    c: [f64; MAX_SOLUTES],
    a: [f64; MAX_SOLUTES],
    b: [f64; MAX_SOLUTES],
    pinned: [bool; MAX_SOLUTES],
}

/// Balance of one solute in a cell, Q = a C_l + b (kg/m³), and its g-derivatives.
#[derive(Clone, Copy, Debug)]
struct Balance {
    a: f64,
    da: f64,
    b: f64,
    db: f64,
}

impl Closure {
    /// Builds the closure of `alloy` (densities, heats, T_m; its own solute list is
    /// not used — solutes not given here do not move the liquidus) for `solutes`.
    pub fn new(alloy: &Alloy, solutes: Vec<SoluteSpec>) -> Result<Self, SoluteError> {
        if solutes.len() > MAX_SOLUTES {
            return Err(SoluteError::TooManySolutes {
                count: solutes.len(),
                max: MAX_SOLUTES,
            });
        }
        let bad = |parameter, value, allowed| SoluteError::InvalidParameter {
            solute: "alloy".into(),
            parameter,
            value,
            allowed,
        };
        for (p, v) in [
            ("rho_l", alloy.rho_l),
            ("rho_s", alloy.rho_s),
            ("c_l", alloy.c_l),
            ("c_s", alloy.c_s),
            ("t_melt", alloy.t_melt),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(p, v, "finite and > 0"));
            }
        }
        if !(alloy.latent_heat.is_finite() && alloy.latent_heat >= 0.0) {
            return Err(bad("latent_heat", alloy.latent_heat, "finite and >= 0"));
        }
        for s in &solutes {
            let bad = |parameter, value, allowed| SoluteError::InvalidParameter {
                solute: s.name.clone(),
                parameter,
                value,
                allowed,
            };
            if !(s.c0.is_finite() && (0.0..1.0).contains(&s.c0)) {
                return Err(bad("c0", s.c0, "a mass fraction in [0, 1)"));
            }
            // A solute that leaves the liquidus alone (m = 0, no eutectic: the
            // inclusions) may be fully engulfed by the solid, k = 1.
            let passive = s.m == 0.0 && s.c_eutectic.is_none();
            let k_max_ok = if passive { s.k <= 1.0 } else { s.k < 1.0 };
            if !(s.k.is_finite() && s.k > 0.0 && k_max_ok) {
                return Err(bad("k", s.k, "in (0, 1), or (0, 1] when m = 0"));
            }
            // ρl − ρs k > 0 keeps the primary balance coefficient growing with g
            // (C_l falls as the liquid grows: a monotone closure); irrelevant to a
            // passive solute (it does not set T).
            if !passive && alloy.rho_l <= alloy.rho_s * s.k {
                return Err(bad("k", s.k, "below rho_l / rho_s"));
            }
            if !s.m.is_finite() || s.m > 0.0 {
                return Err(bad("m", s.m, "finite and <= 0 (K per mass fraction)"));
            }
            if let Some(ce) = s.c_eutectic {
                if !(ce.is_finite() && ce > 0.0 && ce < 1.0) {
                    return Err(bad("c_eutectic", ce, "a mass fraction in (0, 1)"));
                }
            }
            let d = match s.diffusivity {
                Diffusivity::Constant(d) => d,
                Diffusivity::Arrhenius { d0, .. } => d0,
            };
            if !(d.is_finite() && d >= 0.0) {
                return Err(bad("diffusivity", d, "finite and >= 0 (m²/s)"));
            }
        }
        let eutectic = solutes
            .iter()
            .position(|s| s.eutectic_member && s.c_eutectic.is_some());
        let floor = if solutes
            .iter()
            .any(|s| s.eutectic_member && s.model == Microsegregation::Scheil)
        {
            SCHEIL_FLOOR
        } else {
            0.0
        };
        Ok(Self {
            alloy: alloy.clone(),
            solutes,
            eutectic,
            floor,
        })
    }

    /// Index of the solute `name` ("Si", "Mg", "H") in the per-solute arrays.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.solutes.iter().position(|s| s.name == name)
    }

    /// The solutes, in the order of every per-solute array.
    pub fn solutes(&self) -> &[SoluteSpec] {
        &self.solutes
    }

    /// The alloy data (densities, heats).
    pub fn alloy(&self) -> &Alloy {
        &self.alloy
    }

    /// The state function H(T, g) (J/m³), [`Alloy::enthalpy_at`].
    pub fn enthalpy_at(&self, t: f64, g: f64) -> f64 {
        self.alloy.enthalpy_at(t, g)
    }

    /// Mixture density ρ̄ = ρl g + ρs (1 − g) (kg/m³).
    pub fn mixture_density(&self, g: f64) -> f64 {
        self.alloy.rho_l * g + self.alloy.rho_s * (1.0 - g)
    }

    fn inputs(&self, field: &SoluteField, cell: usize) -> Result<CellInputs, SoluteError> {
        let mut c = CellInputs {
            q: [0.0; MAX_SOLUTES],
            s: [0.0; MAX_SOLUTES],
            c_old: [0.0; MAX_SOLUTES],
            g_old: field.g[cell],
            e_old: field.eutectic[cell],
        };
        if !(0.0..=1.0).contains(&c.g_old) {
            return Err(SoluteError::FractionOutOfRange {
                cell,
                value: c.g_old,
            });
        }
        for (j, spec) in self.solutes.iter().enumerate() {
            let q = field.q[j][cell];
            let s = field.s[j][cell];
            for (quantity, v) in [("Q", q), ("S", s), ("C_l", field.c_l[j][cell])] {
                if !v.is_finite() {
                    return Err(SoluteError::NonFinite {
                        cell,
                        quantity,
                        value: v,
                    });
                }
            }
            // Round-off below zero (a solute-free liquid) is tolerated, not more.
            if q < -1e-9 * self.alloy.rho_l * spec.c0.max(1e-9) {
                return Err(SoluteError::NegativeContent {
                    cell,
                    solute: spec.name.clone(),
                    value: q,
                });
            }
            c.q[j] = q.max(0.0);
            c.s[j] = s;
            c.c_old[j] = field.c_l[j][cell];
        }
        Ok(c)
    }

    /// Liquid concentrations, temperature and the balances at liquid fraction `g`:
    /// the eutectic boundary, then per solute its balance Q = a C_l + b, C_l and its
    /// liquidus contribution T = T_m + Σ_j m_j C_l,j (Part A, mushy zone).
    fn trial(&self, x: &CellInputs, g: f64) -> Trial {
        let solidifying = g < x.g_old;
        // Eutectic boundary g_p ∈ [g, g^n] and dg_p/dg; `interior` = Si pinned at C_E.
        let (g_p, dgp, pinned_e) = if solidifying {
            self.eutectic_boundary(x, g)
        } else {
            (x.g_old, 0.0, false)
        };
        let mut tr = Trial {
            t: self.alloy.t_melt,
            dt_dg: 0.0,
            g_p,
            c: [0.0; MAX_SOLUTES],
            a: [0.0; MAX_SOLUTES],
            b: [0.0; MAX_SOLUTES],
            pinned: [false; MAX_SOLUTES],
        };
        for (j, sp) in self.solutes.iter().enumerate() {
            let balance = if !sp.eutectic_member && sp.model == Microsegregation::Lever {
                self.equilibrium_balance(sp, g)
            } else if solidifying {
                let (gpj, dgpj) = if sp.eutectic_member {
                    (g_p, dgp)
                } else {
                    (g, 1.0)
                };
                self.solidifying_balance(sp, x, x.s[j], g, gpj, dgpj)
            } else {
                self.remelting_balance(sp, x, x.s[j], g)
            };
            let (c, dc, pinned) = self.liquid_concentration(j, sp, x, &balance, pinned_e);
            tr.c[j] = c;
            tr.a[j] = balance.a;
            tr.b[j] = balance.b;
            tr.pinned[j] = pinned;
            let (c_liquidus, dc_liquidus) = self.liquidus_concentration(j, sp, c, dc);
            tr.t += sp.m * c_liquidus;
            tr.dt_dg += sp.m * dc_liquidus;
        }
        tr
    }

    /// The eutectic boundary of a solidifying cell: g_p ∈ [g, g^n], dg_p/dg and
    /// whether the eutectic solute is pinned at C_E (g_p strictly inside).
    fn eutectic_boundary(&self, x: &CellInputs, g: f64) -> (f64, f64, bool) {
        let (rl, rs) = (self.alloy.rho_l, self.alloy.rho_s);
        let (gn, en) = (x.g_old, x.e_old);
        let (raw, draw) = match self.eutectic {
            Some(e) => {
                let sp = &self.solutes[e];
                let ce = sp.c_eutectic.unwrap_or(1.0); // `eutectic` implies Some
                let p0 = match sp.model {
                    Microsegregation::Scheil => gn,
                    Microsegregation::Lever => 1.0 - en,
                };
                let den = rs * (1.0 - sp.k);
                (
                    ((x.q[e] - x.s[e]) / ce - rs * sp.k * p0 - (rl - rs) * g) / den,
                    -(rl - rs) / den,
                )
            }
            None => (f64::NEG_INFINITY, 0.0),
        };
        let (lower, dlower, from_eutectic) = if raw >= self.floor {
            (raw, draw, true)
        } else {
            (self.floor, 0.0, false)
        };
        if lower <= g {
            (g, 1.0, false)
        } else if lower >= gn {
            (gn, 0.0, false)
        } else {
            (lower, dlower, from_eutectic)
        }
    }

    /// Hydrogen: equilibrium with all solid (lever rule), no eutectic.
    fn equilibrium_balance(&self, sp: &SoluteSpec, g: f64) -> Balance {
        let (rl, rs) = (self.alloy.rho_l, self.alloy.rho_s);
        let k = sp.k;
        Balance {
            a: rl * g + rs * k * (1.0 - g),
            da: rl - rs * k,
            b: 0.0,
            db: 0.0,
        }
    }

    /// A solidifying cell: solid k C_l forms from the start p0 of this step's
    /// primary solid down to the boundary `gpj` (dgpj = d gpj/dg), the liquid's
    /// composition below it; the old solid holds `s`.
    fn solidifying_balance(
        &self,
        sp: &SoluteSpec,
        x: &CellInputs,
        s: f64,
        g: f64,
        gpj: f64,
        dgpj: f64,
    ) -> Balance {
        let (rl, rs) = (self.alloy.rho_l, self.alloy.rho_s);
        let (gn, en) = (x.g_old, x.e_old);
        let k = sp.k;
        let p0 = match sp.model {
            Microsegregation::Scheil => gn,
            Microsegregation::Lever => 1.0 - en,
        };
        Balance {
            a: rs * k * (p0 - gpj) + rs * (gpj - g) + rl * g,
            da: rs * (1.0 - k) * dgpj + rl - rs,
            b: s,
            db: 0.0,
        }
    }

    /// A remelting cell: Scheil remelts at the mean solid composition
    /// S/(ρs (1 − g^n)); lever melts the eutectic solid first, then the primary.
    fn remelting_balance(&self, sp: &SoluteSpec, x: &CellInputs, s: f64, g: f64) -> Balance {
        let (rl, rs) = (self.alloy.rho_l, self.alloy.rho_s);
        let (gn, en) = (x.g_old, x.e_old);
        let k = sp.k;
        let (a, da, b, db);
        match sp.model {
            Microsegregation::Scheil => {
                // Remelting at the mean solid composition S/(ρs (1 − g^n)).
                if gn < 1.0 {
                    b = s * (1.0 - g) / (1.0 - gn);
                    db = -s / (1.0 - gn);
                } else {
                    b = s;
                    db = 0.0;
                }
                a = rl * g;
                da = rl;
            }
            Microsegregation::Lever => {
                // Eutectic solid melts first, then the primary solid.
                let e1 = (en - (g - gn)).max(0.0);
                let de1 = if e1 > 0.0 { -1.0 } else { 0.0 };
                if en > 0.0 {
                    b = s * e1 / en;
                    db = s * de1 / en;
                } else {
                    b = s;
                    db = 0.0;
                }
                a = rs * k * (1.0 - g - e1) + rl * g;
                da = rl - rs * k * (1.0 + de1);
            }
        }
        Balance { a, da, b, db }
    }

    /// C_l = (Q − b)/a of solute `j`, dC_l/dg and whether it is pinned: at C_E on
    /// the eutectic plateau, at its old value where the balance degenerates (a → 0).
    fn liquid_concentration(
        &self,
        j: usize,
        sp: &SoluteSpec,
        x: &CellInputs,
        balance: &Balance,
        pinned_e: bool,
    ) -> (f64, f64, bool) {
        let Balance { a, da, b, db } = *balance;
        let rl = self.alloy.rho_l;
        if sp.eutectic_member && Some(j) == self.eutectic && pinned_e {
            (sp.c_eutectic.unwrap_or(0.0), 0.0, true)
        } else if a > A_MIN_REL * rl {
            let c = (x.q[j] - b) / a;
            if c >= 0.0 {
                (c, (-db - c * da) / a, false)
            } else {
                (0.0, 0.0, false)
            }
        } else {
            (x.c_old[j], 0.0, true)
        }
    }

    /// The concentration of solute `j` in the liquidus and its g-derivative. A
    /// liquid richer than C_E (only reachable by transport) is below its
    /// eutectic: the eutectic solute's liquidus contribution is capped at
    /// m C_E, so the cell sits on the eutectic plateau and freezes there
    /// (the solid it forms takes the liquid's composition, lumping eutectic
    /// and primary Si). Without the cap the extrapolated liquidus below T_E
    /// is a second branch the coupling alternates with (measured: a cell at
    /// g 0.22 flipping between 0.002 on the plateau and 0.224 at 843 K).
    fn liquidus_concentration(&self, j: usize, sp: &SoluteSpec, c: f64, dc: f64) -> (f64, f64) {
        match sp.c_eutectic {
            Some(ce) if Some(j) == self.eutectic && c > ce => (ce, 0.0),
            _ => (c, dc),
        }
    }

    fn cell_state(&self, tr: &Trial, t: f64, g: f64, dt_dh: f64) -> CellState {
        CellState {
            temperature: t,
            liquid_fraction: g,
            dt_dh,
            eutectic_boundary: tr.g_p,
            count: self.solutes.len(),
            c_l: tr.c,
            a: tr.a,
            b: tr.b,
            pinned: tr.pinned,
        }
    }

    /// The closure at a given liquid fraction `g` (no enthalpy): T = T(g) on the
    /// liquidus, C_l and the balances. For transport tests and diagnostics.
    pub fn at_fraction(
        &self,
        field: &SoluteField,
        cell: usize,
        g: f64,
    ) -> Result<CellState, SoluteError> {
        if !(0.0..=1.0).contains(&g) {
            return Err(SoluteError::FractionOutOfRange { cell, value: g });
        }
        let x = self.inputs(field, cell)?;
        let tr = self.trial(&x, g);
        let dhdg = self.alloy.rho_c(g) * tr.dt_dg + self.alloy.latent_volumetric(tr.t);
        let dt_dh = if dhdg > 0.0 {
            (tr.dt_dg / dhdg).max(0.0)
        } else {
            0.0
        };
        Ok(self.cell_state(&tr, tr.t, g, dt_dh))
    }

    /// The closure at enthalpy `h` (J/m³) with the cell's Q, S, g^n, E^n frozen:
    /// g_l, T, C_l,j and dT/dH (for the energy Newton: the same role as
    /// [`crate::casting::solidification::EnthalpyTable::state`]). All liquid above
    /// H(T(1), 1) (T from the liquid slope ρl cl), all solid below H(T(0), 0)
    /// (T = H/(ρs cs)); in between Newton on g in a bisection bracket.
    pub fn state(
        &self,
        field: &SoluteField,
        cell: usize,
        h: f64,
    ) -> Result<CellState, SoluteError> {
        if !h.is_finite() {
            return Err(SoluteError::NonFinite {
                cell,
                quantity: "H",
                value: h,
            });
        }
        let x = self.inputs(field, cell)?;
        let a = &self.alloy;
        let (rsc, rlc) = (a.rho_s * a.c_s, a.rho_l * a.c_l);
        let f = |tr: &Trial, g: f64| a.enthalpy_at(tr.t, g) - h;
        let t1 = self.trial(&x, 1.0);
        if f(&t1, 1.0) <= 0.0 {
            // All liquid: H(T, 1) = ρl cl (T − T_m) + ρs cs T_m + ρs L.
            let t = a.t_melt + (h - rsc * a.t_melt - a.rho_s * a.latent_heat) / rlc;
            return Ok(self.cell_state(&t1, t, 1.0, 1.0 / rlc));
        }
        let t0 = self.trial(&x, 0.0);
        if f(&t0, 0.0) >= 0.0 {
            return Ok(self.cell_state(&t0, h / rsc, 0.0, 1.0 / rsc));
        }
        // Bracket: F(lo) < 0 < F(hi). Start from g^n inside the bracket (a step
        // moves g little), else from the linear interpolation of the ends.
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let (f0, f1) = (f(&t0, 0.0), f(&t1, 1.0));
        let mut g = if x.g_old > 0.0 && x.g_old < 1.0 {
            x.g_old
        } else {
            (-f0 / (f1 - f0)).clamp(0.0, 1.0)
        };
        let tol_h = 4.0 * f64::EPSILON * h.abs().max(1.0);
        let mut best = (g, self.trial(&x, g));
        for _ in 0..MAX_CLOSURE_ITERATIONS {
            let tr = self.trial(&x, g);
            let fg = f(&tr, g);
            best = (g, tr);
            if fg.abs() <= tol_h {
                break;
            }
            if fg < 0.0 {
                lo = g;
            } else {
                hi = g;
            }
            if hi - lo <= 4.0 * f64::EPSILON {
                break;
            }
            let dfdg = a.rho_c(g) * tr.dt_dg + a.latent_volumetric(tr.t);
            let newton = g - fg / dfdg;
            g = if dfdg > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
        }
        let (g, tr) = best;
        let dhdg = a.rho_c(g) * tr.dt_dg + a.latent_volumetric(tr.t);
        // dT/dH < 0 only where transport left a liquid that grows richer as it
        // grows (remelting a solid richer than the cell mean); the Jacobian takes
        // max(0, ·) so that J = V/Δt + A·diag(dT/dH) stays an M-matrix — the root
        // itself is exact whatever this slope.
        let dt_dh = if dhdg > 0.0 {
            (tr.dt_dg / dhdg).max(0.0)
        } else {
            0.0
        };
        if !(tr.t.is_finite() && dt_dh.is_finite()) {
            return Err(SoluteError::NonFinite {
                cell,
                quantity: "T",
                value: tr.t,
            });
        }
        Ok(self.cell_state(&tr, tr.t, g, dt_dh))
    }

    /// The closure of every cell at enthalpies `h` (J/m³), into `out`.
    pub fn states(
        &self,
        field: &SoluteField,
        h: &[f64],
        out: &mut Vec<CellState>,
    ) -> Result<(), SoluteError> {
        if h.len() != field.len() {
            return Err(SoluteError::SizeMismatch {
                what: "enthalpy",
                got: h.len(),
                expected: field.len(),
            });
        }
        out.clear();
        for (cell, &hc) in h.iter().enumerate() {
            out.push(self.state(field, cell, hc)?);
        }
        Ok(())
    }
}

/// Per-cell solute state of all active solutes (arrays `[solute][cell]`).
/// `Clone` is deep; serde round trips are bit-exact (plain f64).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SoluteField {
    /// Q at the start of the step (kg/m³).
    q_old: Vec<Vec<f64>>,
    /// Q of the current iterate (kg/m³), what the closure reads.
    q: Vec<Vec<f64>>,
    /// Solute held in the solid (kg/m³), see the module doc.
    s: Vec<Vec<f64>>,
    /// Liquid concentration at the last commit (mass fraction).
    c_l: Vec<Vec<f64>>,
    /// Liquid fraction at the last commit g^n.
    g: Vec<f64>,
    /// Eutectic solid fraction at the last commit E^n.
    eutectic: Vec<f64>,
}

impl SoluteField {
    /// `n` cells of all-liquid melt at the nominal compositions: `Q = ρl C0`, S = 0.
    pub fn liquid(closure: &Closure, n: usize) -> Self {
        let rl = closure.alloy.rho_l;
        let q: Vec<Vec<f64>> = closure.solutes.iter().map(|s| vec![rl * s.c0; n]).collect();
        Self {
            q_old: q.clone(),
            s: vec![vec![0.0; n]; q.len()],
            c_l: closure.solutes.iter().map(|s| vec![s.c0; n]).collect(),
            q,
            g: vec![1.0; n],
            eutectic: vec![0.0; n],
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.g.len()
    }

    /// True with no cells.
    pub fn is_empty(&self) -> bool {
        self.g.is_empty()
    }

    /// Number of solutes.
    pub fn solute_count(&self) -> usize {
        self.q.len()
    }

    /// Q_j of the current iterate (kg/m³).
    pub fn content(&self, j: usize) -> &[f64] {
        &self.q[j]
    }

    /// Mutable Q_j of the current iterate (kg/m³), for tests and special sources.
    pub fn content_mut(&mut self, j: usize) -> &mut [f64] {
        &mut self.q[j]
    }

    /// Q_j at the start of the step (kg/m³).
    pub fn content_old(&self, j: usize) -> &[f64] {
        &self.q_old[j]
    }

    /// Solute in the solid S_j (kg/m³).
    pub fn solid_content(&self, j: usize) -> &[f64] {
        &self.s[j]
    }

    /// Liquid concentration C_l,j at the last commit (mass fraction).
    pub fn liquid_concentration(&self, j: usize) -> &[f64] {
        &self.c_l[j]
    }

    /// All liquid concentrations `[solute][cell]` at the last commit (the form the
    /// flow's solutal buoyancy takes).
    pub fn liquid_concentrations(&self) -> &[Vec<f64>] {
        &self.c_l
    }

    /// Macrosegregation C̄_j − C0_j of every cell (mass fraction).
    pub fn segregation_field(&self, closure: &Closure, j: usize) -> Vec<f64> {
        (0..self.len())
            .map(|c| self.segregation(closure, j, c))
            .collect()
    }

    /// Liquid fraction at the last commit.
    pub fn liquid_fraction(&self) -> &[f64] {
        &self.g
    }

    /// Eutectic solid fraction at the last commit.
    pub fn eutectic_fraction(&self) -> &[f64] {
        &self.eutectic
    }

    /// Mixture concentration C̄_j = Q_j / ρ̄ of a cell (mass fraction), ρ̄ at the
    /// committed g.
    pub fn mixture_concentration(&self, closure: &Closure, j: usize, cell: usize) -> f64 {
        self.q[j][cell] / closure.mixture_density(self.g[cell])
    }

    /// Macrosegregation C̄_j − C0_j of a cell (mass fraction).
    pub fn segregation(&self, closure: &Closure, j: usize, cell: usize) -> f64 {
        self.mixture_concentration(closure, j, cell) - closure.solutes[j].c0
    }

    /// Total solute mass Σ V Q_j of the current iterate (kg per metre of depth),
    /// Neumaier-compensated.
    pub fn total_mass(&self, j: usize, mesh: &Mesh) -> f64 {
        mesh.integrate(&self.q[j])
    }

    /// Makes `cell` an all-liquid cell at concentration `c` of solute `j` (an
    /// initial field: Q = ρl c, no solid content).
    pub fn set_liquid(&mut self, closure: &Closure, j: usize, cell: usize, c: f64) {
        let q = closure.alloy.rho_l * c;
        self.q[j][cell] = q;
        self.q_old[j][cell] = q;
        self.s[j][cell] = 0.0;
        self.c_l[j][cell] = c;
    }

    /// Removes `dq` (kg/m³) of a lever-rule solute that equilibrates with all solid
    /// (hydrogen) from `cell` after a commit: `Q = a C_l`, `a = ρl g + ρs k (1 − g)`,
    /// so C_l and the solid content follow. Used by the pore sink (2.12).
    pub fn withdraw(&mut self, closure: &Closure, j: usize, cell: usize, dq: f64) {
        let (rl, rs) = (closure.alloy.rho_l, closure.alloy.rho_s);
        let g = self.g[cell];
        let a = rl * g + rs * closure.solutes[j].k * (1.0 - g);
        let q = (self.q[j][cell] - dq).max(0.0);
        let c = if a > A_MIN_REL * rl { q / a } else { 0.0 };
        self.q[j][cell] = q;
        self.q_old[j][cell] = q;
        self.c_l[j][cell] = c;
        self.s[j][cell] = q - rl * g * c;
    }

    /// Scales the content of solute `j` in `cell` (liquid and solid alike) by
    /// `keep` ∈ [0, 1], after a commit: the inclusions consumed by new pores.
    pub fn scale(&mut self, j: usize, cell: usize, keep: f64) {
        let keep = keep.clamp(0.0, 1.0);
        self.q[j][cell] *= keep;
        self.q_old[j][cell] = self.q[j][cell];
        self.s[j][cell] *= keep;
        self.c_l[j][cell] *= keep;
    }

    /// Drops the current iterate (Q back to the start of the step), e.g. before
    /// retrying a failed step with a smaller Δt.
    pub fn reset_iterate(&mut self) {
        self.q.clone_from(&self.q_old);
    }

    /// Accepts the step: `states` are the closure at the converged enthalpies with
    /// the current Q. The solid content absorbs the solid formed, written as the
    /// exact balance (`S = Q − ρl g C_l` for Scheil and hydrogen,
    /// `S = Q − C_l (ρl g + ρs k (1 − g − E))` for lever), E gains the eutectic
    /// formed, and g^n, C_l, Q_old advance.
    pub fn commit(&mut self, closure: &Closure, states: &[CellState]) -> Result<(), SoluteError> {
        if states.len() != self.len() {
            return Err(SoluteError::SizeMismatch {
                what: "states",
                got: states.len(),
                expected: self.len(),
            });
        }
        let (rl, rs) = (closure.alloy.rho_l, closure.alloy.rho_s);
        for (cell, st) in states.iter().enumerate() {
            let (g, gn, en) = (st.liquid_fraction, self.g[cell], self.eutectic[cell]);
            let e1 = if g < gn {
                en + (st.eutectic_boundary - g).max(0.0)
            } else if gn < 1.0 {
                match closure.solutes.get(closure.eutectic.unwrap_or(usize::MAX)) {
                    Some(sp) if sp.model == Microsegregation::Lever => (en - (g - gn)).max(0.0),
                    _ => en * (1.0 - g) / (1.0 - gn),
                }
            } else {
                en
            };
            for (j, sp) in closure.solutes.iter().enumerate() {
                let c = st.c_l[j];
                let q = self.q[j][cell];
                self.s[j][cell] = if sp.eutectic_member && sp.model == Microsegregation::Lever {
                    q - c * (rl * g + rs * sp.k * (1.0 - g - e1).max(0.0))
                } else {
                    q - rl * g * c
                };
                self.c_l[j][cell] = c;
                self.q_old[j][cell] = q;
            }
            self.g[cell] = g;
            self.eutectic[cell] = e1.clamp(0.0, 1.0);
        }
        Ok(())
    }
}
