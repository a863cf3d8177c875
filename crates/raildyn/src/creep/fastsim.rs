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
//! layouts of the cells are offered ([`GridLayout`]). Forces and spin moment are midpoint sums
//! over the cells. The flexibilities are Kalker's, written with the f-coefficients so that given
//! coefficients work too: `L1 = 8a²b/(3f11)`, `L2 = 8a²b/(3f22)`, `L3 = π·a³·b/(4f23)`; with
//! them the elastic limit reproduces `Fx = −f11·ξ`, `Fy = −f22·η − f23·φ` (the spin moment is the
//! simplified theory's, not Kalker's `Mz`; docs/VALIDATION.md gives the difference). By default
//! they are blended toward one as the creepage grows, so that full sliding opposes the slip
//! ([`Flexibility`]). Bounds: parabolic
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
    /// exact leading edge. Converges as O(1/n²) to the continuum simplified theory (the spin's x
    /// at the middle of each step).
    Strips,
    /// CONTACT's rectangular grid: `nx × ny` cells over 1.1 × the ellipse's bounding box, the
    /// cells whose centres lie inside the ellipse active, and the first active cell of each row
    /// taking a full cell of slip, the spin term taken a sixth of a cell toward the leading
    /// edge, as CONTACT's FASTSIM does (its `facphi`; with [`Flexibility::Blended`], its
    /// `simpflex`). This reproduces CONTACT's FASTSIM runs (`tractcurv`, and
    /// `examples/fastsim` with spin, to 0.1 %); at 48 × 44 it carries a discretisation bias of
    /// about +2.7 % at small creepage (docs/VALIDATION.md).
    Contact,
}

/// FASTSIM's flexibilities (`creep.fastsim_flexibility`: `blended`, `constant`).
///
/// With Kalker's three constant flexibilities L1 ≠ L2 the traction of a saturated cell points
/// along the accumulated `(ξ/L1, η/L2)`, not along the slip `(ξ, η)`: in full sliding the force
/// is turned away from the direction friction gives it (against CONTACT's exact theory on the
/// Manchester benchmark, the saturated tread's Fx +8 … +13 %, the flange's −11 … −14 %).
/// Blending the three toward one combined flexibility as the creepage grows (CONTACT's
/// `simpflex`) turns it back: at small creepage the three of Kalker, so the linear limit is
/// his; in full slip one, so the force opposes the slip (docs/model.md §4.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Flexibility {
    /// Kalker's L1, L2, L3 blended toward `L_crss` with the weight `min(1, f_crp/3)` (the
    /// default; docs/model.md §4.4).
    Blended,
    /// Kalker's three, constant (his 1982 algorithm as published).
    Constant,
}

/// Extent of CONTACT's grid relative to the ellipse (its `SCALE 1.1`).
pub const CONTACT_GRID_SCALE: f64 = 1.1;

/// FASTSIM with its grid.
#[derive(Debug, Clone)]
pub struct Fastsim {
    nx: usize,
    ny: usize,
    bound: TractionBound,
    layout: GridLayout,
    flexibility: Flexibility,
    /// `Σ shape·(dx/a)·(dy/b)` over the grid: the traction bound's integral on the unit
    /// ellipse, which the grid alone decides (computed on first use).
    unit_shape_sum: std::sync::OnceLock<f64>,
}

impl PartialEq for Fastsim {
    fn eq(&self, other: &Self) -> bool {
        (self.nx, self.ny, self.bound, self.layout, self.flexibility)
            == (
                other.nx,
                other.ny,
                other.bound,
                other.layout,
                other.flexibility,
            )
    }
}

/// Most strips marched together: their recurrences are independent, so interleaving up to 32 of
/// them (eight AVX2 vectors) hides the latency of each cell's square root and division; the
/// strips are split into groups of near-equal size so that no short group runs alone
/// (docs/PERFORMANCE.md, "Contact mechanics").
const LANES: usize = 32;

impl Default for Fastsim {
    /// 48 × 44 strips and cells, parabolic bound, blended flexibilities.
    fn default() -> Self {
        Self {
            nx: 48,
            ny: 44,
            bound: TractionBound::Parabolic,
            layout: GridLayout::Strips,
            flexibility: Flexibility::Blended,
            unit_shape_sum: std::sync::OnceLock::new(),
        }
    }
}

impl Fastsim {
    /// `nx` cells along the rolling direction, `ny` across, both 1 … 10 000; the flexibilities
    /// blended ([`Fastsim::with_flexibility`] sets them).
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
            flexibility: Flexibility::Blended,
            unit_shape_sum: std::sync::OnceLock::new(),
        })
    }

    /// This FASTSIM with the flexibilities `f`.
    pub fn with_flexibility(mut self, f: Flexibility) -> Self {
        self.flexibility = f;
        self
    }

    /// The flexibilities.
    pub fn flexibility(&self) -> Flexibility {
        self.flexibility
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

    /// The bound's integral over the unit ellipse on this grid, `Σ shape·(dx/a)·(dy/b)`.
    fn unit_shape_sum(&self) -> f64 {
        *self.unit_shape_sum.get_or_init(|| self.shape_sum(1.0, 1.0))
    }

    /// The bound's integral on the grid of the ellipse (a, b), summed cell by cell.
    fn shape_sum(&self, a: f64, b: f64) -> f64 {
        let (y0, dy) = self.strips(b);
        let mut sum = 0.0;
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
            sum += row_sum * dx * dy;
        }
        sum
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
    if numer.is_nan() || numer <= 0.0 {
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
        if self.flexibility == Flexibility::Blended {
            (k1, k2, k3) = blended(k1, k2, k3, i);
        }
        // Where along its step the spin's x is taken: CONTACT a sixth of a cell toward the
        // leading edge (its `facphi`), the strips the middle of the step.
        let spin_offset = match self.layout {
            GridLayout::Contact => 1.0 / 6.0,
            GridLayout::Strips => 0.5,
        };
        let rates = Rates {
            x: i.xi * k1,
            y: i.eta * k2,
            phi: i.phi_per_m * k3,
            spin_offset,
            inv_a: 1.0 / a,
            a,
        };
        let (y0, dy) = self.strips(b);
        // Normalise the bound on the grid so that full sliding gives exactly μN. The parabolic
        // bound's integral scales with a·b exactly; the elliptic one's square root magnifies
        // the last bit of 1 − (x/a)² − (y/b)² at the rim, so it is summed on the actual grid.
        let shape_sum = match self.bound {
            TractionBound::Parabolic => self.unit_shape_sum() * a * b,
            TractionBound::Elliptic => self.shape_sum(a, b),
        };
        if shape_sum.is_nan() || shape_sum <= 0.0 {
            return CreepForces::default();
        }
        let g0 = i.friction * n / shape_sum;
        let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
        let groups = self.ny.div_ceil(LANES);
        let size = self.ny.div_ceil(groups).next_multiple_of(4).min(LANES);
        let arch = pulp::Arch::new();
        for j0 in (0..self.ny).step_by(size) {
            let mut lanes = Lanes {
                strips: size.min(self.ny - j0),
                ..Lanes::default()
            };
            for l in 0..lanes.strips {
                let y = y0 + ((j0 + l) as f64 + 0.5) * dy;
                let ey = 1.0 - (y / b) * (y / b);
                lanes.y[l] = y;
                lanes.ey[l] = ey;
                if ey > 0.0 {
                    let (x0, first_step, dx, cells) = self.row(a, ey);
                    lanes.x0[l] = x0;
                    lanes.first_step[l] = first_step;
                    lanes.dx[l] = dx;
                    lanes.cells[l] = cells;
                    lanes.rate_x[l] = rates.x - rates.phi * y;
                }
            }
            // pulp compiles the march for the CPU's vector units (AVX2, else baseline) and
            // picks at run time; the arithmetic is the same, lane by lane, in every case.
            let sums = arch.dispatch(March {
                lanes: &lanes,
                rates: &rates,
                g0,
                elliptic: self.bound == TractionBound::Elliptic,
            });
            for (l, (&cells, &dx)) in lanes.cells.iter().zip(&lanes.dx).enumerate() {
                if l >= lanes.strips || cells == 0 {
                    continue;
                }
                let area = dx * dy;
                fx += sums[0][l] * area;
                fy += sums[1][l] * area;
                mz += sums[2][l] * area;
            }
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

/// The creepage rates of a call: `ξ/L1`, `η/L2`, `φ/L3` (per m of rolling), where along a step
/// the spin's x is taken, 1/a and a.
struct Rates {
    x: f64,
    y: f64,
    phi: f64,
    spin_offset: f64,
    inv_a: f64,
    a: f64,
}

/// [`LANES`] strips: each lane's y, `1 − (y/b)²`, leading cell centre, first step, cell length,
/// number of cells (0: an empty strip or a padding lane) and `ξ/L1 − y·φ/L3`.
#[derive(Default)]
struct Lanes {
    y: [f64; LANES],
    ey: [f64; LANES],
    x0: [f64; LANES],
    first_step: [f64; LANES],
    dx: [f64; LANES],
    cells: [usize; LANES],
    rate_x: [f64; LANES],
    /// Lanes holding a strip (the first ones).
    strips: usize,
}

/// [`march`] as a [`pulp::WithSimd`] operation, for pulp's run-time dispatch.
struct March<'a> {
    lanes: &'a Lanes,
    rates: &'a Rates,
    g0: f64,
    elliptic: bool,
}

impl pulp::WithSimd for March<'_> {
    type Output = [[f64; LANES]; 3];

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> Self::Output {
        // Strips of equal cell counts (Kalker's layout) need no masks: a padding lane marches
        // zeros of its own, unread.
        let l = self.lanes;
        let masked = l.cells[..l.strips].iter().any(|&c| c != l.cells[0]);
        match (self.elliptic, masked) {
            (false, false) => march::<S, false, false>(simd, l, self.rates, self.g0),
            (false, true) => march::<S, false, true>(simd, l, self.rates, self.g0),
            (true, false) => march::<S, true, false>(simd, l, self.rates, self.g0),
            (true, true) => march::<S, true, true>(simd, l, self.rates, self.g0),
        }
    }
}

/// Marches the lanes' strips from their leading edges, cell by cell, all lanes together in
/// vectors of `S` (eight lanes: two AVX2 vectors, or eight scalars): each lane does exactly what
/// a strip alone would — the same operations in the same order, so the result does not depend
/// on the vector width — and a padding lane or a finished strip takes steps of zero under an
/// infinite bound and adds nothing. Returns Σpx, Σpy and Σ(x·py − y·px) per lane.
#[inline(always)]
fn march<S: pulp::Simd, const ELLIPTIC: bool, const MASKED: bool>(
    simd: S,
    lanes: &Lanes,
    r: &Rates,
    g0: f64,
) -> [[f64; LANES]; 3] {
    let limit: [f64; LANES] = std::array::from_fn(|l| lanes.cells[l] as f64);
    let cells = lanes.cells.iter().copied().max().unwrap_or(0);
    fn vectors<S: pulp::Simd>(a: &[f64; LANES]) -> &[S::f64s] {
        S::as_simd_f64s(a).0
    }
    let (y, ey, x0) = (
        vectors::<S>(&lanes.y),
        vectors::<S>(&lanes.ey),
        vectors::<S>(&lanes.x0),
    );
    let (first, dx, rate_x) = (
        vectors::<S>(&lanes.first_step),
        vectors::<S>(&lanes.dx),
        vectors::<S>(&lanes.rate_x),
    );
    let limit = vectors::<S>(&limit);
    let width = LANES / y.len();
    // The vectors that hold a strip (a short last group leaves the others out).
    let n = lanes.strips.div_ceil(width);
    let zero = simd.splat_f64s(0.0);
    let one = simd.splat_f64s(1.0);
    let infinity = simd.splat_f64s(f64::INFINITY);
    let (ry, rphi, offset) = (
        simd.splat_f64s(r.y),
        simd.splat_f64s(r.phi),
        simd.splat_f64s(r.spin_offset),
    );
    let bounds = Bounds {
        a: simd.splat_f64s(r.a),
        inv_a: simd.splat_f64s(r.inv_a),
        g0: simd.splat_f64s(g0),
        zero,
        infinity,
    };
    let mut px = [zero; LANES];
    let mut py = [zero; LANES];
    let mut sx = [zero; LANES];
    let mut sy = [zero; LANES];
    let mut sm = [zero; LANES];
    for k in 0..cells {
        let kf = simd.splat_f64s(k as f64);
        for v in 0..n {
            let active = simd.less_than_f64s(kf, limit[v]);
            let xc = simd.sub_f64s(x0[v], simd.mul_f64s(kf, dx[v]));
            let step = if k == 0 { first[v] } else { dx[v] };
            let step = if MASKED {
                simd.select_f64s(active, step, zero)
            } else {
                step
            };
            let xm = simd.add_f64s(xc, simd.mul_f64s(offset, step));
            let qx = simd.sub_f64s(px[v], simd.mul_f64s(rate_x[v], step));
            let qy = simd.sub_f64s(
                py[v],
                simd.mul_f64s(simd.add_f64s(ry, simd.mul_f64s(rphi, xm)), step),
            );
            let g = bound::<S, ELLIPTIC, MASKED>(simd, xc, ey[v], active, &bounds);
            let p2 = simd.add_f64s(simd.mul_f64s(qx, qx), simd.mul_f64s(qy, qy));
            let over = simd.greater_than_f64s(p2, simd.mul_f64s(g, g));
            if simd.first_true_m64s(over) < width {
                // Some lane of the vector slips: its traction back onto its bound.
                let scale = simd.select_f64s(over, simd.div_f64s(g, simd.sqrt_f64s(p2)), one);
                px[v] = simd.mul_f64s(qx, scale);
                py[v] = simd.mul_f64s(qy, scale);
            } else {
                px[v] = qx;
                py[v] = qy;
            }
            // A finished strip adds zeros (its traction stays as it ended).
            let (tx, ty) = if MASKED {
                (
                    simd.select_f64s(active, px[v], zero),
                    simd.select_f64s(active, py[v], zero),
                )
            } else {
                (px[v], py[v])
            };
            sx[v] = simd.add_f64s(sx[v], tx);
            sy[v] = simd.add_f64s(sy[v], ty);
            let moment = simd.sub_f64s(simd.mul_f64s(xc, ty), simd.mul_f64s(y[v], tx));
            sm[v] = simd.add_f64s(sm[v], moment);
        }
    }
    let mut out = [[0.0f64; LANES]; 3];
    for (o, acc) in out.iter_mut().zip([&sx, &sy, &sm]) {
        let (head, _) = S::as_mut_simd_f64s(o);
        head[..n].copy_from_slice(&acc[..n]);
    }
    out
}

/// The constants of the traction bound, splat.
struct Bounds<V> {
    a: V,
    inv_a: V,
    g0: V,
    zero: V,
    infinity: V,
}

/// The traction bound `g0·√(ey − (x/a)²)` (elliptic) or `g0·(ey − (x/a)²)` (parabolic) at
/// `xc`, infinite in a lane that is not `active` (`MASKED`).
#[inline(always)]
fn bound<S: pulp::Simd, const ELLIPTIC: bool, const MASKED: bool>(
    simd: S,
    xc: S::f64s,
    ey: S::f64s,
    active: S::m64s,
    b: &Bounds<S::f64s>,
) -> S::f64s {
    // x/a: the elliptic bound's square root magnifies the last bit of 1 − (x/a)² at the rim,
    // so there it is the division itself; the parabolic bound takes 1/a.
    let xa = if ELLIPTIC {
        simd.div_f64s(xc, b.a)
    } else {
        simd.mul_f64s(xc, b.inv_a)
    };
    let e = simd.max_f64s(simd.sub_f64s(ey, simd.mul_f64s(xa, xa)), b.zero);
    let shape = if ELLIPTIC { simd.sqrt_f64s(e) } else { e };
    let g = simd.mul_f64s(b.g0, shape);
    if MASKED {
        simd.select_f64s(active, g, b.infinity)
    } else {
        g
    }
}

#[cfg(test)]
#[path = "fastsim_reference.rs"]
mod tests;
