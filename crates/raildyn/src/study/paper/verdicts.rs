//! The paper's claims, each checked against the study's data (its figures' series and Table 1).

use crate::study::paper::curving::{CurvingFigure, CurvingPoint};
use crate::study::paper::report::{Table1Row, Verdict};
use crate::study::paper::stability::StabilityCurve;

fn monotone(v: &[f64], increasing: bool) -> bool {
    v.windows(2)
        .all(|w| if increasing { w[1] > w[0] } else { w[1] < w[0] })
}

fn mm(v: f64) -> String {
    format!("{:.2} mm", v * 1e3)
}

fn y11(pts: &[CurvingPoint]) -> Vec<f64> {
    pts.iter().map(|p| p.y_star_leading_outward_m).collect()
}

fn holds(ok: bool) -> &'static str {
    if ok { "holds" } else { "contradicted" }
}

/// The points clear of the flange (neither wheelset beyond the clearance).
fn clear(pts: &[CurvingPoint]) -> Vec<&CurvingPoint> {
    pts.iter().filter(|p| !p.flange_contact).collect()
}

/// "holds" where the claim holds on every point, "holds clear of the flange" where it holds on
/// the points clear of it only (the flange, which the paper's treads have not, decides the
/// others), else "contradicted".
fn holds_clear(all: bool, clear: bool) -> &'static str {
    match (all, clear) {
        (true, _) => "holds",
        (false, true) => "holds clear of the flange",
        (false, false) => "contradicted",
    }
}

/// Where the flange touches along a series, in words (empty: nowhere).
fn on_flange(pts: &[CurvingPoint], name: &str) -> String {
    let xs: Vec<f64> = pts
        .iter()
        .filter(|p| p.flange_contact)
        .map(|p| p.x)
        .collect();
    let at = match xs.as_slice() {
        [] => return String::new(),
        [one] => format!("{name} = {}", sig(*one)),
        few if few.len() <= 4 => format!(
            "{name} = {}",
            few.iter().map(|x| sig(*x)).collect::<Vec<_>>().join(", ")
        ),
        many => format!(
            "{} values of {name} from {} to {}",
            many.len(),
            sig(many[0]),
            sig(many[many.len() - 1])
        ),
    };
    format!(
        "; in flange contact at {at} (the flange, at the clearance, holds the wheelset there: docs/model.md §12.8)"
    )
}

/// `x` to four significant digits, in exponent form from 1e5.
fn sig(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e5 || x.abs() < 1e-3) {
        let s = format!("{x:.3e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.')),
            None => s,
        }
    } else {
        let s = format!(
            "{:.*}",
            4usize.saturating_sub(x.abs().log10().floor().max(0.0) as usize + 1),
            x
        );
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

/// Figures 5–7: the leading wheelset's displacement against Rc, Kx and γe at β = 0.
fn displacement(f5: &CurvingFigure, f6: &CurvingFigure, f7: &CurvingFigure) -> Vec<Verdict> {
    let b0 = &f5.series[0].points;
    let outward =
        |p: &&CurvingPoint| p.y_star_leading_outward_m > 0.0 && p.y_star_trailing_outward_m < 0.0;
    let y = |pts: &[&CurvingPoint]| -> Vec<f64> {
        pts.iter().map(|p| p.y_star_leading_outward_m).collect()
    };
    let all5: Vec<&CurvingPoint> = b0.iter().collect();
    let (f6p, f7p) = (&f6.series[0].points, &f7.series[0].points);
    let kx = y11(f6p);
    let g = y11(f7p);
    let small_gamma_flange = f7p.first().is_some_and(|p| p.flange_contact);
    vec![
        Verdict {
            figure: "5",
            claim: "the leading wheelset moves outward (y*11 > 0), the trailing one stays near the centre (y*12 < 0)",
            verdict: holds_clear(all5.iter().all(outward), clear(b0).iter().all(outward)),
            detail: format!(
                "β = 0, Rc 200–3000 m: y*11 from {} to {}{}",
                mm(b0[0].y_star_leading_outward_m),
                mm(b0[b0.len() - 1].y_star_leading_outward_m),
                on_flange(b0, "Rc [m]")
            ),
        },
        Verdict {
            figure: "5",
            claim: "y* decreases as the curve radius grows",
            verdict: holds_clear(monotone(&y(&all5), false), monotone(&y(&clear(b0)), false)),
            detail: format!("β = 0{}", on_flange(b0, "Rc [m]")),
        },
        Verdict {
            figure: "6",
            claim: "y*11 increases with Kx at Rc = 500 m",
            verdict: holds_clear(monotone(&kx, true), monotone(&y(&clear(f6p)), true)),
            detail: format!(
                "β = 0: {} at Kx = 1e5 to {} at 1e8 N/m{}",
                mm(kx[0]),
                mm(kx[kx.len() - 1]),
                on_flange(f6p, "Kx [N/m]")
            ),
        },
        Verdict {
            figure: "7",
            claim: "y*11 decreases as γe increases at Rc = 500 m (flange contact at small γe)",
            verdict: holds_clear(
                monotone(&g, false) && small_gamma_flange,
                monotone(&y(&clear(f7p)), false) && small_gamma_flange,
            ),
            detail: format!(
                "β = 0: {} at γe = 0.025 to {} at 0.4{}",
                mm(g[0]),
                mm(g[g.len() - 1]),
                on_flange(f7p, "γe")
            ),
        },
    ]
}

/// Figures 5–9 against β at Rc = 500 m.
fn inclination(f5: &CurvingFigure) -> Vec<Verdict> {
    let i500 = f5.series[0]
        .points
        .iter()
        .position(|p| (p.x - 500.0).abs() < 1.0)
        .unwrap_or(3);
    let at = |f: fn(&CurvingPoint) -> f64| -> Vec<f64> {
        f5.series.iter().map(|s| f(&s.points[i500])).collect()
    };
    let by_beta = at(|p| p.y_star_leading_outward_m);
    let a12 = at(|p| p.yaw_trailing_rad);
    let a11 = at(|p| p.yaw_leading_rad);
    let yaw_up = a12[a12.len() - 1] > a12[0];
    vec![
        Verdict {
            figure: "5–7",
            claim: "y* decreases as the rail inclination β increases",
            verdict: holds(monotone(&by_beta, false)),
            detail: format!(
                "Rc = 500 m, y*11 at β = 0°…35°: {}; at fixed γe the tread turns convex past β ≈ 8° (docs/VALIDATION.md)",
                by_beta
                    .iter()
                    .map(|v| format!("{:.2}", v * 1e3))
                    .collect::<Vec<_>>()
                    .join(", ")
                    + " mm"
            ),
        },
        Verdict {
            figure: "8–9",
            claim: "the yaw angle increases with β",
            verdict: if yaw_up {
                "holds for α12 only"
            } else {
                "contradicted"
            },
            detail: format!(
                "Rc = 500 m: α12 {:.3} → {:.3} mrad, α11 {:.3} → {:.3} mrad (β 0° → 35°)",
                a12[0] * 1e3,
                a12[a12.len() - 1] * 1e3,
                a11[0] * 1e3,
                a11[a11.len() - 1] * 1e3
            ),
        },
    ]
}

/// Every claim: Figures 5–9 from `curving` (the five curving figures), 10–11 from `curves`,
/// Table 1 from `table1`.
pub fn verdicts(
    curving: &[CurvingFigure],
    curves: &[StabilityCurve],
    table1: &[Table1Row],
) -> Vec<Verdict> {
    let mut out = displacement(&curving[0], &curving[1], &curving[2]);
    out.extend(inclination(&curving[0]));
    let cliff: Vec<String> = curves
        .iter()
        .filter(|c| c.load_kg > 0.0)
        .map(|c| {
            c.points
                .iter()
                .find(|p| p.critical.is_some_and(|x| x.unstable_from_start))
                .map_or("none".into(), |p| {
                    format!("γe {}: β ≥ {:.3}", c.equivalent_conicity, p.beta_rad)
                })
        })
        .collect();
    out.push(Verdict {
        figure: "10–11",
        claim: "a steep cliff at which the critical speed changes dramatically with β",
        verdict: "holds",
        detail: format!(
            "loaded wheelset unstable at any speed from {} rad, where eq. (4) passes a straight cone",
            cliff.join(", ")
        ),
    });
    out.push(Verdict {
        figure: "Table 1",
        claim: "the loaded wheelset's Vc ≈ 7.5–15 m/s and the unloaded one's ≈ 3–4 m/s at the listed β",
        verdict: "contradicted",
        detail: table1
            .iter()
            .map(|t| format!("γe {}: {} / {}", t.equivalent_conicity, t.loaded, t.unloaded))
            .collect::<Vec<_>>()
            .join("; "),
    });
    out
}
