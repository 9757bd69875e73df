//! The report's figures in the layout of the seed's: trunk–pelvis angles (Fig. 6),
//! muscle-group forces (Fig. 7) and L4–L5 net loads as group means over individual trials
//! ([`curves`]); L4–L5 tissue loads against the L4–L5 rotations ([`loads_vs_rotations`],
//! Fig. 8); L4–L5 intradiscal pressure from the FE component and from the MSK load with
//! eqs. (6) and (7) against Wilke et al. 2001 ([`idp`], Figs. 10 and 11); the FE connector
//! reaction moments per level, the coupled chain's consistency check ([`connectors`]). A
//! figure whose variables were not recorded is replaced by a sentence naming them.

pub mod connectors;
pub mod curves;
pub mod idp;
pub mod loads_vs_rotations;

use crate::report::svg::colour::{AB, PALETTE, TTA};
use crate::study::table2::group_pair;
use crate::study::StudySeries;

/// How a group is drawn: colour and dashes (the seed: AB red solid, TTA blue dashed).
#[derive(Debug, Clone, PartialEq)]
pub struct GroupStyle {
    pub group: String,
    pub colour: &'static str,
    pub dashed: bool,
}

/// Every group of the study with its style: a group with a participant who has an
/// amputation is drawn as TTA, one without as able-bodied (the Table 2 pair when there is one,
/// else from the scenario's participants; other groups in palette colours).
pub fn group_styles(s: &StudySeries) -> Vec<GroupStyle> {
    let pair = group_pair(s);
    let amputee = |g: &str| {
        s.cohort
            .iter()
            .any(|p| p.group == g && p.amputation.is_some())
    };
    let known = |g: &str| s.cohort.iter().any(|p| p.group == g);
    s.groups
        .iter()
        .enumerate()
        .map(|(k, g)| {
            let (colour, dashed) = match &pair {
                Some((tta, _)) if tta == g => (TTA, true),
                Some((_, ab)) if ab == g => (AB, false),
                None if known(g) && amputee(g) => (TTA, true),
                None if known(g) => (AB, false),
                _ => (PALETTE[(k + 2) % PALETTE.len()], false),
            };
            GroupStyle {
                group: g.clone(),
                colour,
                dashed,
            }
        })
        .collect()
}

/// The normalized movement axis, 0–100 % over `n` points.
pub fn percent_axis(n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| 100.0 * k as f64 / (n.max(2) - 1) as f64)
        .collect()
}
