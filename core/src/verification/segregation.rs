//! Inverse segregation at an impermeable chill: the mean composition the element at
//! the chill face reaches when it is fully solid, in closed form, for a binary alloy
//! with shrinkage β = (ρs − ρl)/ρl fed by the liquid (PHYSICS.md (2.1), (2.4)), no
//! solute diffusion, local equilibrium at the interface. The derivation (Flemings and
//! Nereo's local solute redistribution at the point where the feeding velocity is
//! zero): `core/tests/casting/inverse_segregation.rs`, which checks the model with it.

/// The binary alloy of the closed form (mass fractions, kg/m³).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BinaryAlloy {
    /// Nominal composition C0 (mass fraction).
    pub c0: f64,
    /// Partition coefficient k (–).
    pub k: f64,
    /// Eutectic composition C_E (mass fraction).
    pub c_eutectic: f64,
    /// Liquid density ρl (kg/m³).
    pub rho_l: f64,
    /// Solid density ρs (kg/m³).
    pub rho_s: f64,
}

impl BinaryAlloy {
    /// β = (ρs − ρl)/ρl (PHYSICS.md notation).
    pub fn beta(&self) -> f64 {
        (self.rho_s - self.rho_l) / self.rho_l
    }

    /// Scheil at the chill face: `C_l = C0 (1 − g_s)^(−q)`, `q = (1 − k)(1 + β)`.
    pub fn scheil_exponent(&self) -> f64 {
        (1.0 - self.k) * (1.0 + self.beta())
    }

    /// Solid fraction at which the chill-face liquid reaches C_E under Scheil,
    /// `1 − (C0/C_E)^(1/q)`.
    pub fn scheil_eutectic_fraction(&self) -> f64 {
        1.0 - (self.c0 / self.c_eutectic).powf(1.0 / self.scheil_exponent())
    }

    /// Final mean composition of the chill-face element under Scheil with the
    /// eutectic: the primary solid `k C_l` integrated to g_E, the rest eutectic at C_E,
    /// `C̄ = k C0 [(1 − g_E)^(1−q) − 1]/(q − 1) + C_E (1 − g_E)`.
    pub fn chill_face_scheil(&self) -> f64 {
        let q = self.scheil_exponent();
        let g_e = self.scheil_eutectic_fraction();
        let rest = 1.0 - g_e;
        let primary = if (q - 1.0).abs() < 1e-12 {
            -self.k * self.c0 * rest.ln()
        } else {
            self.k * self.c0 * (rest.powf(1.0 - q) - 1.0) / (q - 1.0)
        };
        primary + self.c_eutectic * rest
    }

    /// Lever rule at the chill face:
    /// `C_l = C0 [1 − (1 − (1 + β)k) g_s]^(−p)`, `p = (1 + β)(1 − k)/(1 − (1 + β)k)`.
    pub fn lever_exponent(&self) -> f64 {
        let a = (1.0 + self.beta()) * self.k;
        (1.0 + self.beta()) * (1.0 - self.k) / (1.0 - a)
    }

    /// Solid fraction at which the chill-face liquid reaches C_E under the lever
    /// rule, `(1 − (C0/C_E)^(1/p))/(1 − (1 + β)k)`; 1 or more: no eutectic.
    pub fn lever_eutectic_fraction(&self) -> f64 {
        let a = (1.0 + self.beta()) * self.k;
        (1.0 - (self.c0 / self.c_eutectic).powf(1.0 / self.lever_exponent())) / (1.0 - a)
    }

    /// Final mean composition of the chill-face element under the lever rule:
    /// `C_E (1 − (1 − k) g_E)` with a eutectic, `k C_l(g_s = 1)` without.
    pub fn chill_face_lever(&self) -> f64 {
        let g_e = self.lever_eutectic_fraction();
        if g_e < 1.0 {
            self.c_eutectic * (1.0 - (1.0 - self.k) * g_e)
        } else {
            let a = (1.0 + self.beta()) * self.k;
            self.k * self.c0 * a.powf(-self.lever_exponent())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn al_si() -> BinaryAlloy {
        BinaryAlloy {
            c0: 0.07,
            k: 0.13,
            c_eutectic: 0.126,
            rho_l: 2420.0,
            rho_s: 2580.0,
        }
    }

    /// Simpson on `n` (even) intervals.
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let inner: f64 = (1..n)
            .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(a) + f(b) + inner) * h / 3.0
    }

    #[test]
    fn the_closed_forms_equal_the_solute_balance_of_the_fed_element() {
        // The element's solute balance d(ρ̄C̄) = C_l dρ̄ integrated by quadrature:
        // ρs C̄ = ρl C0 + (ρs − ρl) ∫ C_l dg_s, with C_l of each rule up to g_E and C_E
        // after. An independent route to the same number: agreement to the
        // quadrature error (Simpson, 2e5 intervals, a smooth integrand: < 1e-12).
        let a = al_si();
        let b = a.beta();
        let q = a.scheil_exponent();
        let g_e = a.scheil_eutectic_fraction();
        let scheil = |g: f64| a.c0 * (1.0 - g).powf(-q);
        let balance = |cl: &dyn Fn(f64) -> f64, g_e: f64| {
            (a.c0 + b * (simpson(cl, 0.0, g_e, 200_000) + a.c_eutectic * (1.0 - g_e))) / (1.0 + b)
        };
        let s = balance(&scheil, g_e);
        assert!((s / a.chill_face_scheil() - 1.0).abs() < 1e-12, "{s}");
        let p = a.lever_exponent();
        let lever = |g: f64| a.c0 * (1.0 - (1.0 - (1.0 + b) * a.k) * g).powf(-p);
        let g_l = a.lever_eutectic_fraction();
        assert!((lever(g_l) / a.c_eutectic - 1.0).abs() < 1e-14);
        let l = balance(&lever, g_l);
        assert!((l / a.chill_face_lever() - 1.0).abs() < 1e-12, "{l}");
        // Without shrinkage there is no feeding flow: C̄ = C0 under both rules.
        let rigid = BinaryAlloy {
            rho_s: a.rho_l,
            ..a
        };
        for c in [rigid.chill_face_scheil(), rigid.chill_face_lever()] {
            assert!((c / a.c0 - 1.0).abs() < 1e-14, "{c}");
        }
        // Shrinkage draws solute-rich liquid to the chill: positive segregation.
        assert!(a.chill_face_scheil() > a.c0 && a.chill_face_lever() > a.c0);
    }

    #[test]
    fn without_a_eutectic_the_lever_element_ends_at_k_times_its_last_liquid() {
        let a = BinaryAlloy {
            c0: 0.01,
            c_eutectic: 0.5,
            ..al_si()
        };
        assert!(a.lever_eutectic_fraction() >= 1.0);
        let b = a.beta();
        let p = a.lever_exponent();
        let cl = |g: f64| a.c0 * (1.0 - (1.0 - (1.0 + b) * a.k) * g).powf(-p);
        let quad = (a.c0 + b * simpson(cl, 0.0, 1.0, 200_000)) / (1.0 + b);
        assert!((quad / a.chill_face_lever() - 1.0).abs() < 1e-12, "{quad}");
    }
}
