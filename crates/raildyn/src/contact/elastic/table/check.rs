//! The check of a cell of the elastic contact's table (`contact::elastic::table`) against the
//! direct search, on the cell's (or its half's) first use.

use super::{
    CELL_LOAD_TOLERANCE, CELL_POSITION_TOLERANCE_M, Context, Node, Span, WheelTable, pose_at,
};
use crate::contact::elastic::strips::{ElasticScratch, WheelPose};

impl WheelTable {
    /// Whether the interpolation between nodes `na` and `nb` — a cell from `u_O` = `u0` (m),
    /// `width` wide, or a half of one — at its quarter points along `u_O` (at the rolls between
    /// its nodes' there) agrees with the direct search at depths from 2 µm to 0.3 mm below the
    /// interpolated deepest minimum: the load within [`CELL_LOAD_TOLERANCE`] (and 20 N), its
    /// centre along S within [`CELL_POSITION_TOLERANCE_M`]. Where the basins change faster than
    /// the nodes resolve (a conformal stretch where the minimum runs along the wheel) a cell
    /// fails and is split; a half that fails too is evaluated directly.
    pub(super) fn span_agrees(
        &self,
        cx: &Context<'_>,
        u0: f64,
        width: f64,
        na: &Node,
        nb: &Node,
    ) -> bool {
        let mut st = ElasticScratch::default();
        let sums = |st: &ElasticScratch| {
            st.pieces
                .iter()
                .fold((0.0, 0.0), |(l, m), p| (l + p.int.load, m + p.int.moment))
        };
        for t in [0.25, 0.5, 0.75] {
            let roll = (1.0 - t) * na.roll + t * nb.roll;
            let u = u0 + t * width;
            let Some(span) = Span::new(na, nb, width, roll) else {
                return false;
            };
            let deepest = span.deepest(t);
            let pose = pose_at(cx.ws, self.sigma, u, roll, cx.reduction);
            for d in [2e-6, 1e-5, 4e-5, 1.2e-4, 3e-4] {
                let level = deepest + d;
                if span.pieces(t, level, cx.reduction, &mut st).is_none() {
                    continue;
                }
                let (lt, mt) = sums(&st);
                let at = WheelPose {
                    height: pose.height - level,
                    ..pose
                };
                if cx
                    .strips
                    .evaluate(cx.ws, cx.stiffness, &at, &mut st)
                    .is_err()
                {
                    continue;
                }
                let (ld, md) = sums(&st);
                let centre = |l: f64, m: f64| if l > 0.0 { m / l } else { 0.0 };
                if (lt - ld).abs() > CELL_LOAD_TOLERANCE * ld + 20.0
                    || (ld > 1e3
                        && (centre(lt, mt) - centre(ld, md)).abs() > CELL_POSITION_TOLERANCE_M)
                {
                    return false;
                }
            }
        }
        true
    }
}
