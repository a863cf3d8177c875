//! The report as Markdown (figures linked as PNG).

use super::{
    curve_entry_text, hunting_text, jumps, profile_cells, profile_curving_text, raildyn_column,
};
use raildyn::study::paper::report::PaperStudy;
use std::fmt::Write as _;

fn profiles(s: &mut String, study: &PaperStudy) {
    s.push_str("\n## Measured profiles\n\nS1002 on 60E1. Without roll (EN 15302): Δr by 0.1 mm, tan γe by Annex B integration. With roll: the contact table's harmonic linearisation at 3 mm and the bogie's critical speed on it.\n\n| rail inclination | tan γe at 3 mm, no roll (EN 15302 Annex B) | flange contact from y | γe at 3 mm with roll (harmonic linearisation of the table) | bogie critical speed |\n|---|---|---|---|---|\n");
    for r in &study.profiles.rows {
        let _ = writeln!(s, "| {} |", profile_cells(r).join(" | "));
    }
    let _ = writeln!(
        s,
        "\nAt 1:40 with roll the contact point jumps at: {}. The rigid contact has one point per wheel and no equilibrium at a jump; curving runs on the elastic multi-point contact, which shares the load between the touches.\n\n## Curving on real profiles\n\n{} Figures: curving_profiles_y, _attack, _yq, _sumy (above).",
        jumps(study),
        profile_curving_text(study)
    );
}

/// The page; `stamp` what made it.
pub fn page(study: &PaperStudy, stamp: &str) -> String {
    let mut s = format!(
        "# raildyn: the paper's study recomputed\n\n{stamp}\n\n## The paper's claims\n\n| Figure | Claim | Verdict | raildyn |\n|---|---|---|---|\n",
    );
    for v in &study.verdicts {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            v.figure, v.claim, v.verdict, v.detail
        );
    }
    s.push_str("\n## Contact geometry per rail inclination\n\n| β [°] | β [rad] | δ'0 [rad] | R [m] | Γ [rad/m] | γe | tread | note |\n|---|---|---|---|---|---|---|---|\n");
    let mut set = "";
    for r in &study.contact {
        if r.used_by != set {
            set = r.used_by;
            let _ = writeln!(s, "| **the inclinations of {set}** | | | | | | | |");
        }
        let k = &r.constants;
        let _ = writeln!(
            s,
            "| {:.2} | {:.4} | {:.4} | {:.4} | {:.4} | {:.3} | {} | {} |",
            r.beta_deg,
            r.beta_rad,
            k.effective_contact_angle_rad,
            k.wheel_transverse_radius_m,
            k.roll_coefficient,
            k.equivalent_conicity,
            r.tread,
            r.note
        );
    }
    for f in &study.figures {
        let _ = writeln!(
            s,
            "\n## {}\n\n![{id}]({id}.png)\n\nData: [{id}.csv]({id}.csv), vector: [{id}.svg]({id}.svg)",
            f.title,
            id = f.id
        );
    }
    profiles(&mut s, study);
    let _ = write!(s, "\n\n## Nonlinear hunting\n\n{}\n", hunting_text(study));
    let _ = write!(s, "\n## Curve entry\n\n{}\n", curve_entry_text(study));
    let _ = write!(
        s,
        "\n## Table 1\n\n| γe | β [rad] | paper W = 17 000 kg | {} | paper W = 0 | raildyn |\n|---|---|---|---|---|---|\n",
        raildyn_column(study)
    );
    for t in &study.table1 {
        let _ = writeln!(
            s,
            "| {} | {} | {} m/s | {} | {} m/s | {} |",
            t.equivalent_conicity,
            t.beta_rad,
            t.paper_vc_m_s.0,
            t.loaded,
            t.paper_vc_m_s.1,
            t.unloaded
        );
    }
    s
}
