//! L4–L5 intradiscal pressure (seed section 2.9, Figs. 10 and 11): from the FE component
//! directly (`L4_L5.intradiscal_pressure`) and from the MSK model's L4–L5 compression with
//! eq. (6) (Dreischarf 2013) and eq. (7) (Ghezelbash 2016, with the L4–L5 flexion angle),
//! per trial at upright standing (the last point) and at its peak, absolute and normalized to
//! standing, against Wilke et al. 2001 (0.5 MPa standing, 1.1 MPa peak standing up).
//!
//! Bars: group mean ± SD of the participants' means (Fig. 10: AB red, TTA blue, Wilke grey;
//! eq. (6) hatched diagonally, eq. (7) crossed); one white bar per trial of the matched
//! participant per source (Fig. 11).

use super::group_styles;
use crate::analysis::{idp_dreischarf, idp_ghezelbash, IdpSettings, Summary, WILKE_2001};
use crate::report::svg::colour::LITERATURE;
use crate::report::svg::{Bar, BarChart, BarGroup, Hatch};
use crate::study::StudySeries;
use spine_api::outcomes::L4_L5_COMPRESSION;

/// The three IDP sources.
pub const SOURCES: [(&str, Hatch); 3] = [
    ("FE", Hatch::None),
    ("MSK eq. (6)", Hatch::Diagonal),
    ("MSK eq. (7)", Hatch::Crossed),
];

/// One trial's L4–L5 IDP curves (MPa) per source (`None`: not recorded).
#[derive(Debug, Clone, PartialEq)]
pub struct TrialIdp {
    pub participant: String,
    pub group: String,
    pub trial: String,
    pub curves: [Option<Vec<f64>>; 3],
}

/// Standing (last point), peak and peak / standing of a curve.
pub fn standing_peak(c: &[f64]) -> [f64; 3] {
    let standing = *c.last().expect("a curve has points");
    let peak = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    [standing, peak, peak / standing]
}

/// Every trial's IDP by the three sources; an error names what is missing for all three.
pub fn trials(s: &StudySeries) -> Result<Vec<TrialIdp>, String> {
    let fe = s.column("L4_L5.intradiscal_pressure");
    let comp = s.column(L4_L5_COMPRESSION);
    let flex = s.column("L4_L5.flexion_extension");
    if fe.is_none() && comp.is_none() {
        return Err(format!(
            "not recorded: L4_L5.intradiscal_pressure (FE) and {L4_L5_COMPRESSION} (MSK)"
        ));
    }
    let settings = IdpSettings::default();
    Ok(s.trials
        .iter()
        .map(|t| {
            let fe = fe.map(|c| t.columns[c].iter().map(|p| p * 1e-6).collect());
            let eq6 = comp.map(|c| {
                t.columns[c]
                    .iter()
                    .map(|f| idp_dreischarf(*f, &settings) * 1e-6)
                    .collect()
            });
            // eq. (7) takes flexion positive; the contract's L4–L5 rotation is extension +
            let eq7 = comp.zip(flex).map(|(c, q)| {
                t.columns[c]
                    .iter()
                    .zip(&t.columns[q])
                    .map(|(f, a)| idp_ghezelbash(*f, -a, &settings) * 1e-6)
                    .collect()
            });
            TrialIdp {
                participant: t.participant.clone(),
                group: t.group.clone(),
                trial: t.trial.clone(),
                curves: [fe, eq6, eq7],
            }
        })
        .collect())
}

/// The panels: (title, unit, index into [`standing_peak`]).
pub const PANELS: [(&str, &str, usize); 3] = [
    ("normalized peak (peak / upright standing)", "", 2),
    ("upright standing (last point)", "MPa", 0),
    ("peak during sit-to-stand", "MPa", 1),
];

fn wilke(panel: usize) -> f64 {
    let (st, pk) = (
        WILKE_2001.standing * 1e-6,
        WILKE_2001.standing_up_peak * 1e-6,
    );
    [pk / st, st, pk][panel]
}

fn participant_value(trials: &[&TrialIdp], source: usize, panel: usize) -> Option<f64> {
    let v: Vec<f64> = trials
        .iter()
        .filter_map(|t| t.curves[source].as_ref())
        .map(|c| standing_peak(c)[PANELS[panel].2])
        .collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

fn wilke_group(panel: usize) -> BarGroup {
    BarGroup {
        label: "Wilke et al. 2001".into(),
        bars: vec![Bar {
            label: "in vivo".into(),
            value: wilke(panel),
            sd: None,
            fill: LITERATURE.into(),
            hatch: Hatch::None,
        }],
    }
}

/// One panel's chart: `title` before the panel's name, the panel's unit on y.
fn panel_chart(panel: usize, title: &str, groups: Vec<BarGroup>, id: &str, width: f64) -> String {
    let (name, unit, _) = PANELS[panel];
    BarChart {
        title: format!("{title}L4–L5 IDP, {name}"),
        y_label: if unit.is_empty() {
            "IDP / IDP standing".into()
        } else {
            format!("IDP ({unit})")
        },
        groups,
        id: format!("{id}-{panel}"),
        width,
    }
    .to_svg()
}

/// Fig. 10: per panel, each group's mean ± SD (over participants) per source, and Wilke.
pub fn fig10(s: &StudySeries, idp: &[TrialIdp]) -> Vec<String> {
    let styles = group_styles(s);
    (0..3)
        .map(|panel| {
            let mut groups = Vec::new();
            for g in &styles {
                let mut bars = Vec::new();
                for (k, (name, hatch)) in SOURCES.iter().enumerate() {
                    let values: Vec<f64> = s
                        .participants()
                        .into_iter()
                        .filter(|(_, pg)| *pg == g.group)
                        .filter_map(|(id, _)| {
                            let mine: Vec<&TrialIdp> =
                                idp.iter().filter(|t| t.participant == id).collect();
                            participant_value(&mine, k, panel)
                        })
                        .collect();
                    if values.is_empty() {
                        continue;
                    }
                    let sum = Summary::of(&values);
                    bars.push(Bar {
                        label: name.to_string(),
                        value: sum.mean,
                        sd: Some(sum.sd).filter(|v| v.is_finite()),
                        fill: g.colour.into(),
                        hatch: *hatch,
                    });
                }
                groups.push(BarGroup {
                    label: g.group.clone(),
                    bars,
                });
            }
            groups.push(wilke_group(panel));
            panel_chart(panel, "", groups, "fig10", 520.0)
        })
        .collect()
}

/// The participant compared alone with Wilke et al. (seed Fig. 11): the one the scenario
/// names, else the able-bodied (no amputation) participant nearest Wilke's volunteer
/// (1.74 m, 72 kg) by the sum of squared relative differences of height and mass.
pub fn matched_participant(s: &StudySeries) -> Option<String> {
    if let Some(id) = &s.wilke_match {
        return Some(id.clone());
    }
    let distance = |h: f64, m: f64| ((h - 1.74) / 1.74).powi(2) + ((m - 72.0) / 72.0).powi(2);
    s.cohort
        .iter()
        .filter(|p| p.amputation.is_none() && s.trials.iter().any(|t| t.participant == p.id))
        .min_by(|a, b| distance(a.height, a.mass).total_cmp(&distance(b.height, b.mass)))
        .map(|p| p.id.clone())
}

/// Fig. 11 (the seed's layout): one white bar per trial of the matched participant for
/// each source (FE plain, eq. (6) hatched diagonally, eq. (7) crossed), labelled with the
/// trial id, beside Wilke's volunteer (grey); per panel the trial's own value, no SD.
pub fn fig11(idp: &[TrialIdp], participant: &str) -> Vec<String> {
    let mine: Vec<&TrialIdp> = idp
        .iter()
        .filter(|t| t.participant == participant)
        .collect();
    (0..3)
        .map(|panel| {
            let mut groups: Vec<BarGroup> = SOURCES
                .iter()
                .enumerate()
                .filter_map(|(k, (name, hatch))| {
                    let bars: Vec<Bar> = mine
                        .iter()
                        .filter_map(|t| {
                            t.curves[k].as_ref().map(|c| Bar {
                                label: t.trial.clone(),
                                value: standing_peak(c)[PANELS[panel].2],
                                sd: None,
                                fill: "white".into(),
                                hatch: *hatch,
                            })
                        })
                        .collect();
                    let n = bars.len();
                    (n > 0).then(|| BarGroup {
                        label: format!("{name} ({n} trial{})", if n == 1 { "" } else { "s" }),
                        bars,
                    })
                })
                .collect();
            groups.push(wilke_group(panel));
            panel_chart(panel, &format!("{participant}: "), groups, "fig11", 760.0)
        })
        .collect()
}
