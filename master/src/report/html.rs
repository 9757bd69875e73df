//! `report.html`: the sections of the seed's results in its order (Table 2, symmetry, Figs.
//! 6, 7, net loads, 8, 10, 11), the coupling check (connector moments), residuals, then
//! provenance and trials. Each section that
//! lacks recorded variables says which instead of failing.

use super::figures::{connectors, curves, idp, loads_vs_rotations};
use super::svg::escape;
use super::tables;
use crate::study::people;
use crate::study::{StudySeries, TrialOutcome, TrialStatus};
use sha2::{Digest, Sha256};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Where the results come from: the scenario and every input file, hashed.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    pub scenario: PathBuf,
    /// Model, data and parameter files the study read.
    pub inputs: Vec<PathBuf>,
}

/// SHA-256 of a file, hex; an unreadable file says why instead.
fn sha256(path: &Path) -> String {
    match std::fs::read(path) {
        Ok(bytes) => Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect(),
        Err(e) => format!("unreadable: {e}"),
    }
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1150px;margin:2em auto;color:#222}\
table{border-collapse:collapse;margin:1em 0;font-size:12px}\
td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}th{background:#f3f3f3}\
.failed{color:#b00}.sig{font-weight:bold}.missing{color:#a60}figure{display:inline-block;margin:0.3em}\
code{font-size:12px}";

/// What the connector figure shows and means (docs/study.md, "The connector moments").
const CONNECTORS: &str = "<p>Magnitude of the moment each FE connector applies to the upper vertebra so that the FE spine takes the MSK rotations under the MSK loads (N·m; group means bold over every trial). It measures how far the MSK loads and rotations are from an equilibrium of the FE tissues, and it is the seed's method, not a defect of the chain: rotations prescribed from a rigid MSK spine onto a deformable FE spine. A connector carries (i) the moment the MSK lumbar rhythm's couplers move between levels (static optimization balances the independent coordinates, as OpenSim), (ii) the difference between the FE tissues' moment at the prescribed rotation under these loads (disc, ligaments, facet contact) and the MSK bushing's, and (iii) the weight and inertia of L1–L4, which the FE does not receive. Balanced at every level (<code>--set msk.equilibrium=every_level</code>), (i) is gone (on AB1 T1 the L4–L5 peak drops by about 40 %). The moments grow with the prescribed rotations: where one group's are larger, its FE tissue loads come from an FE spine held further from its own equilibrium. See docs/study.md, \"The connector moments\".</p>";

/// The report's sections, in order: (id, heading).
pub const SECTIONS: [(&str, &str); 12] = [
    ("table2", "Table 2: group comparison"),
    ("symmetry", "Symmetry index"),
    ("fig6", "Fig. 6: trunk–pelvis angles"),
    ("fig7", "Fig. 7: trunk muscle forces"),
    ("net-loads", "L4–L5 net joint loads"),
    ("fig8", "Fig. 8: L4–L5 tissue loads vs L4–L5 rotations"),
    ("fig10", "Fig. 10: L4–L5 intradiscal pressure"),
    (
        "fig11",
        "Fig. 11: the participant matched to Wilke et al. 2001",
    ),
    (
        "connectors",
        "Coupling check: FE connector moments per level",
    ),
    ("residuals", "Residuals, reserves and strength"),
    ("provenance", "Provenance"),
    ("trials", "Trials"),
];

fn section(h: &mut String, k: usize) {
    let (id, title) = SECTIONS[k];
    let _ = write!(h, "<h2 id=\"{id}\">{}</h2>", escape(title));
}

fn missing(h: &mut String, why: &str) {
    let _ = write!(h, "<p class=\"missing\">{}</p>", escape(why));
}

fn figures(h: &mut String, svgs: &[String]) {
    for svg in svgs {
        let _ = write!(h, "<figure>{svg}</figure>");
    }
}

/// Group-mean figures of some quantities, or the sentences naming what was not recorded.
fn group_figures(h: &mut String, s: &StudySeries, qs: &[people::Quantity]) {
    let mut svgs = Vec::new();
    for q in qs {
        match curves::group_figure(s, q, &q.label) {
            Ok(svg) => svgs.push(svg),
            Err(why) => missing(h, &why),
        }
    }
    figures(h, &svgs);
}

fn provenance_section(h: &mut String, provenance: &Provenance) {
    let _ = write!(
        h,
        "<p>spine {} · scenario <code>{}</code></p><table><tr><th>file</th><th>SHA-256</th></tr>",
        env!("CARGO_PKG_VERSION"),
        escape(&provenance.scenario.display().to_string())
    );
    for f in std::iter::once(&provenance.scenario).chain(&provenance.inputs) {
        let _ = write!(
            h,
            "<tr><td><code>{}</code></td><td><code>{}</code></td></tr>",
            escape(&f.display().to_string()),
            sha256(f)
        );
    }
    h.push_str("</table>");
}

fn trials_section(h: &mut String, outcomes: &[TrialOutcome]) {
    let failed = outcomes
        .iter()
        .filter(|o| matches!(o.status, TrialStatus::Failed(_)))
        .count();
    let _ = write!(
        h,
        "<p>{} trials, {failed} failed.</p><table><tr><th>participant</th><th>group</th><th>trial</th><th>outcome</th></tr>",
        outcomes.len()
    );
    for o in outcomes {
        let (class, what) = match &o.status {
            TrialStatus::Done => ("", "done".to_string()),
            TrialStatus::Skipped => ("", "results on disk from an earlier run".to_string()),
            TrialStatus::Failed(why) => ("failed", format!("failed: {why}")),
        };
        let _ = write!(
            h,
            "<tr class=\"{class}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&o.participant),
            escape(&o.group),
            escape(&o.trial),
            escape(&what)
        );
    }
    h.push_str("</table>");
}

fn idp_sections(h: &mut String, s: &StudySeries) {
    let wilke = "Wilke et al. 2001: 0.5 MPa upright standing, 1.1 MPa peak standing up from a chair (one volunteer, 1.74 m, 72 kg)";
    section(h, 6);
    let trials = match idp::trials(s) {
        Ok(t) => t,
        Err(why) => {
            missing(h, &why);
            section(h, 7);
            missing(h, &why);
            return;
        }
    };
    let _ = write!(
        h,
        "<p>L4–L5 IDP per trial at upright standing (the last point) and its peak, absolute and normalized (peak / standing); bars: group mean ± SD of the participants' means; FE: the FE component's nucleus pressure; MSK eq. (6): F<sub>C</sub> / (18 cm² × 0.66) (diagonal hatching); MSK eq. (7): Ghezelbash et al. 2016 with the L4–L5 flexion angle (crossed). {wilke} (grey).</p>"
    );
    for (k, (name, _)) in idp::SOURCES.iter().enumerate() {
        if trials.iter().all(|t| t.curves[k].is_none()) {
            missing(h, &format!("{name}: its variables were not recorded"));
        }
    }
    figures(h, &idp::fig10(s, &trials));
    section(h, 7);
    match idp::matched_participant(s) {
        None => missing(h, "no able-bodied participant with height and mass to match (name one with <study wilke_match=\"ID\">)"),
        Some(id) => {
            let (height, mass) = s.info(&id).map_or((f64::NAN, f64::NAN), |p| (p.height, p.mass));
            let _ = write!(
                h,
                "<p>Participant {} ({} m, {} kg; {}): one white bar per trial for each source (FE plain, MSK eq. (6) diagonal hatching, eq. (7) crossed), as the seed's Fig. 11. {wilke} (grey).</p>",
                escape(&id),
                tables::fmt(height),
                tables::fmt(mass),
                if s.wilke_match.is_some() { "named by the scenario" } else { "the able-bodied participant nearest 1.74 m and 72 kg" }
            );
            figures(h, &idp::fig11(&trials, &id));
        }
    }
}

/// Writes `<out>/report.html`.
pub fn write_report(
    name: &str,
    provenance: &Provenance,
    outcomes: &[TrialOutcome],
    series: &StudySeries,
    out: &Path,
) -> Result<PathBuf, String> {
    let s = series;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0} report</title>\
         <style>{STYLE}</style></head><body><h1>{0}</h1><p>Units: angles in degrees, forces in body weights (BW), stresses and pressures in MPa, facet forces in N (the per-trial CSV files are SI). Curves run from lift-off (0 %) to upright standing (100 %). Tables as CSV: <code>table2.csv</code>, <code>table2_all.csv</code> (every outcome and measure), <code>summary.csv</code>, <code>groups.csv</code>.</p><nav>",
        escape(name)
    );
    for (id, title) in SECTIONS {
        let _ = write!(h, "<a href=\"#{id}\">{}</a> · ", escape(title));
    }
    h.push_str("</nav>");
    section(&mut h, 0);
    h.push_str(&tables::table2(s));
    section(&mut h, 1);
    h.push_str(&tables::symmetry(s));
    section(&mut h, 2);
    h.push_str("<p>Group means bold (able-bodied red solid, TTA blue dashed) over every trial (light).</p>");
    group_figures(&mut h, s, &people::trunk_pelvis());
    section(&mut h, 3);
    h.push_str("<p>Summed force of each muscle group, both sides, in body weights.</p>");
    group_figures(&mut h, s, &people::muscle_groups());
    section(&mut h, 4);
    group_figures(&mut h, s, &people::l4_l5_loads());
    section(&mut h, 5);
    match loads_vs_rotations::figure(s) {
        Ok(svgs) => {
            h.push_str("<p>Each participant's mean curve, coloured from lift-off (cold) to standing (warm); TTA thick, able-bodied thin. Rotations: the L4–L5 intervertebral rotations (the level of the tissue loads), lateral bending and axial rotation + towards the intact/dominant side.</p>");
            figures(&mut h, &svgs);
        }
        Err(why) => missing(&mut h, &why),
    }
    idp_sections(&mut h, s);
    section(&mut h, 8);
    match connectors::figure(s) {
        Ok(svgs) => {
            h.push_str(CONNECTORS);
            figures(&mut h, &svgs);
        }
        Err(why) => missing(&mut h, &why),
    }
    section(&mut h, 9);
    h.push_str(&tables::residuals(s));
    section(&mut h, 10);
    provenance_section(&mut h, provenance);
    section(&mut h, 11);
    trials_section(&mut h, outcomes);
    h.push_str("</body></html>\n");
    let path = out.join("report.html");
    spine_api::files::write_atomically(&path, h.as_bytes())
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
