//! The report as one self-contained HTML page (figures inlined as SVG).

use super::{
    critical, curve_entry_text, esc, hunting_text, jumps, profile_cells, profile_curving_text,
    raildyn_column, strip_xml_header,
};
use raildyn::study::paper::report::PaperStudy;
use std::fmt::Write as _;

const HEAD: &str = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>raildyn report</title>\n<style>body{font-family:sans-serif;max-width:960px;margin:auto;padding:1em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px;font-size:13px}.wide{overflow-x:auto}td.text{min-width:10em}svg{max-width:100%;height:auto}.holds{color:#1a7f37}.partial{color:#9a6700}.contradicted{color:#c62828}.stamp{color:#555;font-size:13px}pre{background:#f6f6f6;padding:8px;font-size:12px;overflow-x:auto}nav ul{columns:2}h2 a.anchor{color:#bbb;text-decoration:none;margin-left:.3em}</style>\n</head>\n<body>\n<h1>raildyn: the paper's study recomputed</h1>\n";

fn verdicts(s: &mut String, study: &PaperStudy) {
    s.push_str("<h2>The paper's claims</h2>\n<table>\n<tr><th>Figure</th><th>Claim</th><th>Verdict</th><th>raildyn</th></tr>\n");
    for v in &study.verdicts {
        let class = match (v.holds(), v.verdict == "holds") {
            (true, true) => "holds",
            (true, false) => "partial",
            (false, _) => "contradicted",
        };
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td class=\"text\">{}</td><td class=\"{class} text\">{}</td><td class=\"text\">{}</td></tr>",
            v.figure,
            esc(v.claim),
            v.verdict,
            esc(&v.detail)
        );
    }
}

fn contact(s: &mut String, study: &PaperStudy) {
    s.push_str("</table>\n<h2>Contact geometry per rail inclination</h2>\n<p>R from eq. (4) at γe of the model; R &lt; 0 is a convex tread. Data: <a href=\"contact.csv\">contact.csv</a>.</p>\n<table>\n<tr><th>β [°]</th><th>β [rad]</th><th>δ'0 [rad]</th><th>R [m]</th><th>Γ [rad/m]</th><th>γe</th><th>tread</th><th>note</th></tr>\n");
    let mut set = "";
    for r in &study.contact {
        if r.used_by != set {
            set = r.used_by;
            let _ = writeln!(
                s,
                "<tr><th colspan=\"8\">the inclinations of {set}</th></tr>"
            );
        }
        let k = &r.constants;
        let _ = writeln!(
            s,
            "<tr><td>{:.2}</td><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td>{:.3}</td><td>{}</td><td class=\"text\">{}</td></tr>",
            r.beta_deg,
            r.beta_rad,
            k.effective_contact_angle_rad,
            k.wheel_transverse_radius_m,
            k.roll_coefficient,
            k.equivalent_conicity,
            r.tread,
            esc(&r.note)
        );
    }
    s.push_str("</table>\n");
}

fn table1(s: &mut String, study: &PaperStudy) {
    let column = raildyn_column(study);
    let _ = write!(
        s,
        "<h2>Table 1</h2>\n<p>Data: <a href=\"table1.csv\">table1.csv</a>. Creep coefficients of the loaded wheel in both columns (docs/model.md §6.4).</p>\n<table>\n<tr><th>γe</th><th>β [rad]</th><th>paper W = 17 000 kg</th><th>{}</th><th>paper W = 0</th><th>raildyn</th></tr>\n",
        esc(&column)
    );
    for t in &study.table1 {
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{} m/s</td><td>{}</td><td>{} m/s</td><td>{}</td></tr>",
            t.equivalent_conicity,
            t.beta_rad,
            t.paper_vc_m_s.0,
            esc(&t.loaded.to_string()),
            t.paper_vc_m_s.1,
            esc(&t.unloaded.to_string())
        );
    }
}

fn profiles(s: &mut String, study: &PaperStudy) {
    s.push_str("</table>\n<h2>Measured profiles</h2>\n");
    s.push_str("<p>S1002 on 60E1. Without roll (EN 15302): Δr by 0.1 mm, tan γe by Annex B integration. With roll: the contact table's harmonic linearisation at 3 mm and the bogie's critical speed on it (<code>raildyn stability --model bogie</code>).</p>\n<table><tr><th>rail inclination</th><th>tan γe at 3 mm, no roll (EN 15302 Annex B)</th><th>flange contact from y</th><th>γe at 3 mm with roll (harmonic linearisation of the table)</th><th>bogie critical speed</th></tr>\n");
    for r in &study.profiles.rows {
        let c = profile_cells(r);
        let _ = writeln!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&c[0]),
            esc(&c[1]),
            esc(&c[2]),
            esc(&c[3]),
            esc(&c[4])
        );
    }
    s.push_str("</table>\n");
    let _ = writeln!(
        s,
        "<p>At 1:40 with roll the contact point jumps at: {}. The figure <code>profiles</code> shows the contact angle of both wheels; the flange contact is the jump to δ ≈ 1 rad. The rigid contact has one point per wheel and no equilibrium at a jump; curving runs on the elastic multi-point contact, which shares the load between the touches.</p>\n<h2>Curving on real profiles</h2>\n<p>{} Figures <code>curving_profiles_y</code>, <code>_attack</code>, <code>_yq</code>, <code>_sumy</code>.</p>",
        esc(&jumps(study)),
        esc(&profile_curving_text(study))
    );
}

/// Gives every `<h2>` an id (a slug of its title, unique) with a link to itself, and puts a table
/// of contents of them where `<!--contents-->` stands.
fn with_contents(page: &str) -> String {
    let mut out = String::with_capacity(page.len() + 4096);
    let mut toc = String::from("<nav><h2>Contents</h2>\n<ul>\n");
    let mut used: Vec<String> = Vec::new();
    let mut rest = page;
    while let Some(i) = rest.find("<h2>") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 4..];
        let Some(j) = after.find("</h2>") else {
            rest = &rest[i..];
            break;
        };
        let title = &after[..j];
        let mut slug: String = title
            .chars()
            .map(|c| {
                if c.is_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '-'
                }
            })
            .collect::<String>()
            .split('-')
            .filter(|p| !p.is_empty())
            .collect::<Vec<_>>()
            .join("-");
        if slug.is_empty() {
            slug = "section".into();
        }
        let base = slug.clone();
        let mut n = 2;
        while used.contains(&slug) {
            slug = format!("{base}-{n}");
            n += 1;
        }
        used.push(slug.clone());
        let _ = writeln!(toc, "<li><a href=\"#{slug}\">{title}</a></li>");
        let _ = write!(
            out,
            "<h2 id=\"{slug}\">{title}<a class=\"anchor\" href=\"#{slug}\" aria-label=\"link to this section\">#</a></h2>"
        );
        rest = &after[j + 5..];
    }
    out.push_str(rest);
    toc.push_str("</ul></nav>\n");
    out.replacen("<!--contents-->", &toc, 1)
}

/// The page; `svgs` the figures' SVG in the order of `study.figures`, `params` the config as
/// TOML, `stamp` what made it.
pub fn page(study: &PaperStudy, svgs: &[String], params: &str, stamp: &str) -> String {
    let mut s = String::from(HEAD);
    let _ = writeln!(s, "<p class=\"stamp\">{}</p>", esc(stamp));
    let _ = writeln!(
        s,
        "<p>Curving on inclined rails (the paper's §2.3, Figures 5–9) and the free wheelset's stability (§3, Figures 10–11, Table 1), recomputed from the parameters below. Free wheelset at {}: critical speed {}.</p>",
        if study.on_defaults {
            "the defaults"
        } else {
            "these parameters"
        },
        critical(study)
    );
    s.push_str("<!--contents-->\n");
    verdicts(&mut s, study);
    contact(&mut s, study);
    for (f, svg) in study.figures.iter().zip(svgs) {
        let _ = writeln!(
            s,
            "<h2>{}</h2>\n{}<p>Data: <a href=\"{id}.csv\">{id}.csv</a>, figure: <a href=\"{id}.svg\">{id}.svg</a>, <a href=\"{id}.png\">{id}.png</a>.</p>",
            esc(&f.title),
            strip_xml_header(svg),
            id = f.id
        );
    }
    table1(&mut s, study);
    profiles(&mut s, study);
    let _ = writeln!(
        s,
        "<h2>Nonlinear hunting</h2>\n<p>{}</p>",
        esc(&hunting_text(study))
    );
    let _ = writeln!(
        s,
        "<h2>Curve entry</h2>\n<p>{}</p>",
        esc(&curve_entry_text(study))
    );
    s.push_str("<h2>Assumptions</h2>\n<ul>\n<li>Parameters the paper does not give are assumed (inertias, half wheelbase, bogie distance, spring spacing, heights, dampers, E, ν, μ, the curving speed of 20 m/s); each has its reason in docs/model.md §9.</li>\n<li>Where the paper's printed equations are wrong or undefined the derivation is used: (A.26), (A.43), (A.45)–(A.49), eq. (17)–(24) (docs/model.md §10).</li>\n<li>At fixed γe, R follows from eq. (4) at each β and turns convex past the straight-cone pole.</li>\n</ul>\n<h2>Parameters</h2>\n<pre>");
    s.push_str(&esc(params));
    s.push_str("</pre>\n</body>\n</html>\n");
    with_contents(&s)
        .replace("<table>", "<div class=\"wide\"><table>")
        .replace("</table>", "</table></div>")
}
