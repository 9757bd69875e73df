//! The coupled chain's consistency figure (docs/study.md, "The connector moments"): per FE
//! level the magnitude of the connector reaction moment (`<level>.reaction_moment.{x,y,z}`,
//! N·m: what the connector must apply to the upper vertebra so that the FE spine takes the
//! MSK rotations under the MSK loads) over the normalized trial, every trial light under the
//! group means of the participants' mean curves.

use super::curves::group_figure_of;
use crate::study::{StudySeries, TrialCurve};
use spine_api::coupling::Level;

/// One figure per FE level (L1_L2 … L4_L5), or the sentence naming what was not recorded.
pub fn figure(s: &StudySeries) -> Result<Vec<String>, String> {
    Level::FE
        .iter()
        .map(|level| {
            let name = level.name();
            let columns = ["x", "y", "z"]
                .map(|c| s.column(&format!("{name}.reaction_moment.{c}")))
                .into_iter()
                .collect::<Option<Vec<usize>>>()
                .ok_or_else(|| format!("not recorded: {name}.reaction_moment.{{x,y,z}}"))?;
            let curves: Vec<TrialCurve> = s
                .trials
                .iter()
                .map(|t| TrialCurve {
                    trial: t,
                    values: (0..t.time.len())
                        .map(|k| {
                            columns
                                .iter()
                                .map(|&c| t.columns[c][k].powi(2))
                                .sum::<f64>()
                                .sqrt()
                        })
                        .collect(),
                })
                .collect();
            Ok(group_figure_of(
                s,
                &curves,
                &format!("{}: connector reaction moment", name.replace('_', "–")),
                "|moment| (N·m)",
            ))
        })
        .collect()
}
