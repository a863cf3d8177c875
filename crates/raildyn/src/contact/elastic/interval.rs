//! One interval between two strip points of the elastic contact (`contact::elastic::strips`): the
//! cubic Hermite interpolant of the interpenetration h through the points' values and slopes,
//! its zeros and critical points, and its integrals by 3-point Gauss–Legendre; the integrals of a
//! piece of wheel, and the piece.

use super::strips::StripPoint;

/// 3-point Gauss–Legendre on [0, 1]: nodes and weights.
const GAUSS: [(f64, f64); 3] = [
    (0.112_701_665_379_258_3, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// The cubic Hermite interpolant at `t ∈ [0, 1]` through `v0` and `v1` with the slopes times the
/// length `m0`, `m1`.
#[inline]
pub(super) fn hermite(v0: f64, m0: f64, v1: f64, m1: f64, t: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    v0 * (2.0 * t3 - 3.0 * t2 + 1.0)
        + m0 * (t3 - 2.0 * t2 + t)
        + v1 * (3.0 * t2 - 2.0 * t3)
        + m1 * (t3 - t2)
}

/// The Hermite cubic of h between two points, `t ∈ [0, 1]`.
pub(super) struct Interval<'a> {
    pub(super) p0: &'a StripPoint,
    pub(super) p1: &'a StripPoint,
    /// The length, m.
    pub(super) w: f64,
    /// Slopes times the length.
    pub(super) m0: f64,
    pub(super) m1: f64,
    /// The interval's strip stiffness, N/m², and relative curvatures A, B, 1/m (set where it
    /// is wet).
    pub(super) c: f64,
    pub(super) a: f64,
    pub(super) b: f64,
}

impl<'a> Interval<'a> {
    pub(super) fn new(p0: &'a StripPoint, p1: &'a StripPoint, w: f64) -> Self {
        Self {
            p0,
            p1,
            w,
            m0: p0.dh * w,
            m1: p1.dh * w,
            c: 0.0,
            a: 0.0,
            b: 0.0,
        }
    }

    #[inline]
    pub(super) fn h(&self, t: f64) -> f64 {
        hermite(self.p0.h, self.m0, self.p1.h, self.m1, t)
    }

    #[inline]
    pub(super) fn dh(&self, t: f64) -> f64 {
        let (h0, h1) = (self.p0.h, self.p1.h);
        let t2 = t * t;
        6.0 * (h0 - h1) * (t2 - t)
            + self.m0 * (3.0 * t2 - 4.0 * t + 1.0)
            + self.m1 * (3.0 * t2 - 2.0 * t)
    }

    /// The critical points of the cubic inside the interval, ascending, each with its kind
    /// (`true`: a maximum of h, a peak; `false`: a minimum, a valley): the roots in (0, 1) of
    /// `h'(t) = A·t² + B·t + C`, by the quadratic formula in its stable form.
    pub(super) fn criticals(&self) -> ([(f64, bool); 2], usize) {
        let d = self.p0.h - self.p1.h;
        let a = 6.0 * d + 3.0 * (self.m0 + self.m1);
        let b = -6.0 * d - 4.0 * self.m0 - 2.0 * self.m1;
        let c = self.m0;
        // Most intervals have none: the slopes at both ends of one sign and the quadratic's
        // vertex outside (0, 1) or on the same side of zero.
        let (d0, d1) = (self.m0, self.m1);
        if d0 * d1 > 0.0 {
            let tv = -b / (2.0 * a);
            if !(tv > 0.0 && tv < 1.0) || (c - b * b / (4.0 * a)) * d0 > 0.0 {
                return ([(0.0, false); 2], 0);
            }
        }
        let mut roots = [f64::NAN; 2];
        let scale = b.abs().max(c.abs());
        if a.abs() <= 1e-12 * scale {
            if b != 0.0 {
                roots[0] = -c / b;
            }
        } else {
            let disc = b * b - 4.0 * a * c;
            if disc >= 0.0 {
                let q = -0.5 * (b + disc.sqrt().copysign(b));
                roots = [q / a, if q != 0.0 { c / q } else { f64::NAN }];
            }
        }
        if roots[1] < roots[0] {
            roots.swap(0, 1);
        }
        let mut out = [(0.0, false); 2];
        let mut n = 0;
        for t in roots {
            if t > 0.0 && t < 1.0 {
                // h''(t) = 2A·t + B.
                out[n] = (t, 2.0 * a * t + b < 0.0);
                n += 1;
            }
        }
        (out, n)
    }

    /// A peak above zero inside an interval whose ends are dry: its t.
    pub(super) fn bump(&self) -> Option<f64> {
        let (c, n) = self.criticals();
        c[..n]
            .iter()
            .find(|&&(t, peak)| peak && self.h(t) > 0.0)
            .map(|&(t, _)| t)
    }

    /// The zero of h between `a` and `b`, where h changes sign.
    pub(super) fn root(&self, a: f64, b: f64) -> f64 {
        let (mut a, mut b) = (a, b);
        let (mut fa, fb) = (self.h(a), self.h(b));
        if fa == 0.0 {
            return a;
        }
        if fb == 0.0 {
            return b;
        }
        let mut t = a - fa * (b - a) / (fb - fa);
        for _ in 0..40 {
            let f = self.h(t);
            if f == 0.0 {
                return t;
            }
            if (f > 0.0) == (fa > 0.0) {
                (a, fa) = (t, f);
            } else {
                b = t;
            }
            let d = self.dh(t);
            let next = if d != 0.0 { t - f / d } else { f64::NAN };
            let next = if next > a && next < b {
                next
            } else {
                0.5 * (a + b)
            };
            if (next - t).abs() < 1e-14 {
                return next;
            }
            t = next;
        }
        t
    }

    /// Adds the integrals over `[ta, tb]` (S of t = 0: `s0`).
    #[inline]
    pub(super) fn integrate(&self, ta: f64, tb: f64, s0: f64, out: &mut Integrals) {
        let len = tb - ta;
        if len <= 0.0 {
            return;
        }
        let (p0, p1) = (self.p0, self.p1);
        // I0 = ∫h dt and I1 = ∫t·h dt over [ta, tb]: closed forms of the cubic over the whole
        // interval (∫ of the Hermite basis: 1/2, 1/12, 1/2, −1/12; with t: 3/20, 1/30, 7/20,
        // −1/20), 3-point Gauss–Legendre (exact for the cubic) over a part.
        let (i0, i1) = if ta == 0.0 && tb == 1.0 {
            let (h0, h1) = (p0.h, p1.h);
            (
                0.5 * (h0 + h1) + (self.m0 - self.m1) / 12.0,
                0.15 * h0 + 0.35 * h1 + self.m0 / 30.0 - 0.05 * self.m1,
            )
        } else {
            GAUSS.iter().fold((0.0, 0.0), |(i0, i1), &(x, w)| {
                let t = ta + len * x;
                let h = w * len * self.h(t).max(0.0);
                (i0 + h, i1 + h * t)
            })
        };
        let f = self.c * self.w;
        out.load += f * i0;
        out.moment += f * (s0 * i0 + self.w * i1);
        out.sin += f * (p0.sin * i0 + (p1.sin - p0.sin) * i1);
        out.cos += f * (p0.cos * i0 + (p1.cos - p0.cos) * i1);
        out.a += f * self.a * i0;
        out.b += f * self.b * i0;
    }
}

/// The integrals over a piece of wheel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Integrals {
    /// `∫c·h dS`, N.
    pub load: f64,
    /// `∫c·h·S dS`, N·m.
    pub moment: f64,
    /// `∫c·h·sin δ dS`, `∫c·h·cos δ dS`, N.
    pub sin: f64,
    pub cos: f64,
    /// `∫c·h·A dS`, `∫c·h·B dS` (B as the strip stiffness takes it), N/m.
    pub a: f64,
    pub b: f64,
}

impl Integrals {
    fn add(&mut self, o: &Integrals) {
        self.load += o.load;
        self.moment += o.moment;
        self.sin += o.sin;
        self.cos += o.cos;
        self.a += o.a;
        self.b += o.b;
    }
}

/// A piece of the interpenetration: its integrals, its deepest interpenetration, its extent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Piece {
    pub int: Integrals,
    pub peak: f64,
    pub from: f64,
    pub to: f64,
}

impl Piece {
    pub(super) fn empty(at: f64) -> Self {
        Self {
            int: Integrals::default(),
            peak: 0.0,
            from: at,
            to: at,
        }
    }

    pub(super) fn merged(&self, o: &Piece) -> Piece {
        let mut int = self.int;
        int.add(&o.int);
        Piece {
            int,
            peak: self.peak.max(o.peak),
            from: self.from.min(o.from),
            to: self.to.max(o.to),
        }
    }
}
