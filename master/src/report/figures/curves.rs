//! Group mean curves over light individual trials (seed Figs. 6 and 7): every trial of a
//! group as a light line in the group's colour, the group mean (of the participants' mean
//! curves) bold on top; x is the movement from lift-off (0 %) to standing (100 %).

use super::{group_styles, percent_axis};
use crate::analysis::mean_curve;
use crate::report::svg::{Curve, LineChart, Style};
use crate::study::people::Quantity;
use crate::study::StudySeries;

/// The participants' mean curves of a group (from the trials' curves of `q`).
pub fn participant_means(
    s: &StudySeries,
    curves: &[crate::study::TrialCurve],
    group: &str,
) -> Vec<(String, Vec<f64>)> {
    s.participants()
        .into_iter()
        .filter(|(_, g)| *g == group)
        .map(|(id, _)| {
            let mine: Vec<Vec<f64>> = curves
                .iter()
                .filter(|c| c.trial.participant == id)
                .map(|c| c.values.clone())
                .collect();
            (id.to_string(), mean_curve(&mine))
        })
        .collect()
}

/// The figure of one quantity, or the sentence saying it was not recorded.
pub fn group_figure(s: &StudySeries, q: &Quantity, title: &str) -> Result<String, String> {
    let curves = s
        .curves(q)
        .ok_or_else(|| format!("{title}: not recorded ({})", q.variable))?;
    Ok(group_figure_of(s, &curves, title, &q.axis()))
}

/// The figure of every trial's curve (light) under each group's mean of its participants'
/// mean curves (bold), y labelled `y_label`.
pub fn group_figure_of(
    s: &StudySeries,
    curves: &[crate::study::TrialCurve],
    title: &str,
    y_label: &str,
) -> String {
    let mut light = Vec::new();
    let mut bold = Vec::new();
    for g in group_styles(s) {
        for c in curves.iter().filter(|c| c.trial.group == g.group) {
            light.push(Curve::new(
                None,
                percent_axis(c.values.len()),
                c.values.clone(),
                Style::light(g.colour),
            ));
        }
        let means: Vec<Vec<f64>> = participant_means(s, curves, &g.group)
            .into_iter()
            .map(|(_, c)| c)
            .collect();
        if means.is_empty() {
            continue;
        }
        let mean = mean_curve(&means);
        bold.push(Curve::new(
            Some(&format!("{} mean (n = {})", g.group, means.len())),
            percent_axis(mean.len()),
            mean,
            Style::bold(g.colour, g.dashed),
        ));
    }
    light.extend(bold);
    LineChart::new(title, "movement, lift-off to standing (%)", y_label, light).to_svg()
}
