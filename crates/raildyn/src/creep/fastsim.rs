//! FASTSIM, Kalker's algorithm for his simplified theory of rolling contact (Kalker 1982).
//!
//! The ellipse is cut into `ny` strips along the rolling direction (cell-centred in y); each
//! strip of half-length `a_y = a·√(1 − y²/b²)` into `nx` cells. Marching from the leading edge
//! `x = a_y` with zero traction, the traction at each cell centre follows from the previous one by
//!
//! `px −= (ξ/L1 − φ·y/L3)·Δx`,  `py −= (η/L2 + φ·x/L3)·Δx`
//!
//! (x at the middle of the step), and where `|p|` exceeds the traction bound it is scaled down to
//! it (slip). The bound is normalised on the grid, so that full sliding gives exactly `μN`. Two
//! layouts of the cells are offered ([`GridLayout`]). Forces and spin moment are midpoint sums over the cells. The flexibilities are
//! Kalker's (CONTACT's `simpflex`), written with the f-coefficients so that given coefficients work
//! too: `L1 = 8a²b/(3f11)`, `L2 = 8a²b/(3f22)`, `L3 = π·a³·b/(4f23)`; with them the elastic limit
//! reproduces `Fx = −f11·ξ`, `Fy = −f22·η − f23·φ` (the spin moment is the simplified theory's,
//! not Kalker's `Mz`; docs/VALIDATION.md gives the difference). Bounds: parabolic
//! `μ·p0·(1 − x²/a² − y²/b²)`, `p0 = 2N/(πab)` (Kalker's original), or elliptic
//! `μ·(3N/(2πab))·√(1 − x²/a² − y²/b²)` (Vollebregt's advice); both integrate to `μN`.

use super::{CreepError, CreepForces, CreepInput, CreepLaw};
use crate::invalid::InvalidInput;
use std::f64::consts::PI;

/// The traction bound of FASTSIM (`creep.fastsim_bound`: `parabolic`, `elliptic`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TractionBound {
    /// Kalker's parabolic bound.
    Parabolic,
    /// The Hertzian (elliptic) bound.
    Elliptic,
}

/// How the ellipse is cut into cells (`creep.fastsim_grid_layout`: `strips`, `contact`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GridLayout {
    /// Kalker's strips: `ny` strips, each cut into `nx` cells of its own length, marching from the
    /// exact leading edge. Converges as O(1/n²) to the continuum simplified theory.
    Strips,
    /// CONTACT's rectangular grid: `nx × ny` cells over 1.1 × the ellipse's bounding box, the
    /// cells whose centres lie inside the ellipse active, and the first active cell of each row
    /// taking a full cell of slip, the flexibilities blended toward one at large creepage and
    /// the spin term taken a sixth of a cell toward the leading edge, as CONTACT's FASTSIM does
    /// (its `simpflex` and `facphi`). This reproduces CONTACT's FASTSIM runs (`tractcurv`, and
    /// `examples/fastsim` with spin, to 0.1 %); at 48 × 44 it carries a discretisation bias of
    /// about +2.7 % at small creepage (docs/VALIDATION.md).
    Contact,
}

/// Extent of CONTACT's grid relative to the ellipse (its `SCALE 1.1`).
pub const CONTACT_GRID_SCALE: f64 = 1.1;

/// FASTSIM with its grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fastsim {
    nx: usize,
    ny: usize,
    bound: TractionBound,
    layout: GridLayout,
}

impl Default for Fastsim {
    /// 48 × 44 strips and cells, parabolic bound.
    fn default() -> Self {
        Self {
            nx: 48,
            ny: 44,
            bound: TractionBound::Parabolic,
            layout: GridLayout::Strips,
        }
    }
}

impl Fastsim {
    /// `nx` cells along the rolling direction, `ny` across, both 1 … 10 000.
    pub fn new(
        nx: usize,
        ny: usize,
        bound: TractionBound,
        layout: GridLayout,
    ) -> Result<Self, CreepError> {
        for (name, n) in [("grid_nx", nx), ("grid_ny", ny)] {
            if !(1..=10_000).contains(&n) {
                return Err(CreepError::Invalid(InvalidInput::new(
                    name,
                    n as f64,
                    "must lie in 1 … 10 000",
                )));
            }
        }
        Ok(Self {
            nx,
            ny,
            bound,
            layout,
        })
    }

    /// Cells along the rolling direction.
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// Cells (strips) across.
    pub fn ny(&self) -> usize {
        self.ny
    }

    /// Traction bound.
    pub fn bound(&self) -> TractionBound {
        self.bound
    }

    /// Grid layout.
    pub fn layout(&self) -> GridLayout {
        self.layout
    }

    /// The row at `y`: centre of its first (leading) cell, the first step, the cell length and the
    /// number of cells.
    #[inline]
    fn row(&self, a: f64, ey: f64) -> (f64, f64, f64, usize) {
        match self.layout {
            GridLayout::Strips => {
                let ay = a * ey.sqrt();
                let dx = 2.0 * ay / self.nx as f64;
                (ay - 0.5 * dx, 0.5 * dx, dx, self.nx)
            }
            GridLayout::Contact => {
                let dx = 2.0 * CONTACT_GRID_SCALE * a / self.nx as f64;
                let ay = a * ey.sqrt();
                // Active cells: centres x_i = S·a − (i + ½)·dx with |x_i| < a_y.
                let first = ((CONTACT_GRID_SCALE * a - ay) / dx - 0.5).floor() as i64 + 1;
                let first = first.max(0) as usize;
                let x0 = CONTACT_GRID_SCALE * a - (first as f64 + 0.5) * dx;
                if x0 <= -ay || first >= self.nx {
                    return (0.0, 0.0, dx, 0);
                }
                let n = ((x0 + ay) / dx).ceil() as usize;
                (x0, dx, dx, n.min(self.nx - first))
            }
        }
    }

    #[inline]
    fn bound_shape(&self, e: f64) -> f64 {
        match self.bound {
            TractionBound::Parabolic => e,
            TractionBound::Elliptic => e.sqrt(),
        }
    }

    /// Strip centres and width across.
    #[inline]
    fn strips(&self, b: f64) -> (f64, f64) {
        match self.layout {
            GridLayout::Strips => (-b, 2.0 * b / self.ny as f64),
            GridLayout::Contact => {
                let dy = 2.0 * CONTACT_GRID_SCALE * b / self.ny as f64;
                (-CONTACT_GRID_SCALE * b, dy)
            }
        }
    }
}

/// CONTACT's blending of the three flexibilities toward one at large creepage (its `simpflex`,
/// for prescribed creepages): with the characteristic creepages `μN/f11`, `μN/f22` and
/// `f_crp = √((ξ² + η²)/((μN/f11)² + (μN/f22)²))`, each `L_i` moves toward
/// `L_crss = (ξ² + η² + (φ·3πa/32)²)/(ξ²/L1 + η²/L2 + (φ·3πa/32)²/L3)` with the weight
/// `min(1, f_crp/3)`. Takes and returns the inverse flexibilities `1/L_i`.
fn blended(k1: f64, k2: f64, k3: f64, i: &CreepInput) -> (f64, f64, f64) {
    let c = &i.coefficients;
    let mu_n = i.friction * i.normal_load_n;
    let (ch_x, ch_y) = (mu_n / c.f11_n, mu_n / c.f22_n);
    let (xi2, eta2) = (i.xi * i.xi, i.eta * i.eta);
    let characteristic = ch_x * ch_x + ch_y * ch_y;
    if !(characteristic.is_finite() && characteristic > 0.0) {
        return (k1, k2, k3);
    }
    let f_crp = ((xi2 + eta2) / characteristic).sqrt().max(1e-10);
    let w = (f_crp / 3.0).clamp(0.0, 1.0);
    let spin = i.phi_per_m * 3.0 * PI * i.a_m / 32.0;
    let spin2 = spin * spin;
    let numer = xi2 + eta2 + spin2;
    let denom = (xi2 * k1 + eta2 * k2 + spin2 * k3).max(1e-14 * numer);
    if !(numer > 0.0) {
        return (k1, k2, k3);
    }
    let l_crss = numer / denom;
    let blend = |k: f64| {
        if k > 0.0 {
            1.0 / ((1.0 - w) / k + w * l_crss)
        } else if w >= 1.0 {
            1.0 / l_crss
        } else {
            0.0
        }
    };
    (blend(k1), blend(k2), blend(k3))
}

impl CreepLaw for Fastsim {
    fn forces(&self, i: &CreepInput) -> CreepForces {
        let (a, b, n) = (i.a_m, i.b_m, i.normal_load_n);
        let c = &i.coefficients;
        // Inverse flexibilities 1/L1, 1/L2, 1/L3 (zero coefficient: no traction from it).
        let mut k1 = 3.0 * c.f11_n / (8.0 * a * a * b);
        let mut k2 = 3.0 * c.f22_n / (8.0 * a * a * b);
        let mut k3 = 4.0 * c.f23_n_m / (PI * a * a * a * b);
        if self.layout == GridLayout::Contact {
            (k1, k2, k3) = blended(k1, k2, k3, i);
        }
        // Where along its step the spin's x is taken: CONTACT a sixth of a cell toward the
        // leading edge (its `facphi`), the strips the middle of the step.
        let spin_offset = match self.layout {
            GridLayout::Contact => 1.0 / 6.0,
            GridLayout::Strips => 0.5,
        };
        let (rx, ry, rphi) = (i.xi * k1, i.eta * k2, i.phi_per_m * k3);
        let (y0, dy) = self.strips(b);
        // Normalise the bound on the grid so that full sliding gives exactly μN.
        let mut shape_sum = 0.0;
        for j in 0..self.ny {
            let y = y0 + (j as f64 + 0.5) * dy;
            let ey = 1.0 - (y / b) * (y / b);
            if ey <= 0.0 {
                continue;
            }
            let (x0, _, dx, cells) = self.row(a, ey);
            let mut row_sum = 0.0;
            for k in 0..cells {
                let xc = x0 - k as f64 * dx;
                row_sum += self.bound_shape((ey - (xc / a) * (xc / a)).max(0.0));
            }
            shape_sum += row_sum * dx * dy;
        }
        if shape_sum <= 0.0 {
            return CreepForces::default();
        }
        let g0 = i.friction * n / shape_sum;
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        for j in 0..self.ny {
            let y = y0 + (j as f64 + 0.5) * dy;
            let ey = 1.0 - (y / b) * (y / b);
            if ey <= 0.0 {
                continue;
            }
            let (x0, first_step, dx, cells) = self.row(a, ey);
            let rate_x = rx - rphi * y;
            let (mut px, mut py) = (0.0f64, 0.0f64);
            let (mut sx, mut sy, mut sm) = (0.0, 0.0, 0.0);
            for k in 0..cells {
                let xc = x0 - k as f64 * dx;
                let step = if k == 0 { first_step } else { dx };
                let xm = xc + spin_offset * step;
                px -= rate_x * step;
                py -= (ry + rphi * xm) * step;
                let g = g0 * self.bound_shape((ey - (xc / a) * (xc / a)).max(0.0));
                let p2 = px * px + py * py;
                if p2 > g * g {
                    let scale = g / p2.sqrt();
                    px *= scale;
                    py *= scale;
                }
                sx += px;
                sy += py;
                sm += xc * py - y * px;
            }
            let area = dx * dy;
            fx += sx * area;
            fy += sy * area;
            mz += sm * area;
        }
        CreepForces {
            fx_n: fx,
            fy_n: fy,
            mz_n_m: mz,
        }
    }

    fn name(&self) -> &'static str {
        "fastsim"
    }
}
