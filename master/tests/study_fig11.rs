//! Fig. 11 of the report (the seed's): the matched able-bodied participant's five trials, one
//! bar per trial for each IDP source (FE, MSK eq. (6), MSK eq. (7)), beside Wilke et al.
//! 2001. The bars are read back from the SVG and compared with `summary.csv` (the trials'
//! MAX and MIN, which for the monotone q = a + b·t of `test.outcomes` are the first and last
//! points).

mod common;

use common::{outcomes_study, run_outcomes};
use spine_master::analysis::{idp_ghezelbash, IdpSettings};

/// (participant, trial, a, b, duration): B1's five trials rise or fall, all positive.
const TRIALS: [(&str, &str, f64, f64, f64); 6] = [
    ("A1", "T1", 0.4, 1.0, 1.0),
    ("B1", "T1", 0.2, 1.0, 1.0),
    ("B1", "T2", 1.5, -1.0, 1.0),
    ("B1", "T3", 0.3, 0.8, 1.25),
    ("B1", "T4", 1.2, -0.5, 0.8),
    ("B1", "T5", 0.6, 0.5, 1.5),
];

/// The bar charts' value label: up to three decimals, trailing zeros dropped.
fn format_label(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// MAX and MIN of `variable` for B1's trial from summary.csv.
fn max_min(summary: &str, trial: &str, variable: &str) -> (f64, f64) {
    let line = summary
        .lines()
        .find(|l| l.starts_with(&format!("trial,B1,AB,{trial},body.{variable} ")))
        .unwrap_or_else(|| panic!("no summary row of B1 {trial} {variable}"));
    let f: Vec<&str> = line.split(',').collect();
    (f[6].parse().unwrap(), f[7].parse().unwrap())
}

/// The (label, value) of every bar of the chart titled `title`, in drawing order.
fn bars(html: &str, title: &str) -> Vec<(String, String)> {
    let from = &html[html.find(title).unwrap_or_else(|| panic!("{title}"))..];
    let svg = &from[..from.find("</svg>").unwrap()];
    svg.split("<title>")
        .skip(2) // the text before the chart's title, and the chart's title
        .map(|t| {
            let t = &t[..t.find("</title>").unwrap()];
            let (label, value) = t.rsplit_once(": ").unwrap();
            (label.to_string(), value.to_string())
        })
        .collect()
}

#[test]
fn fig11_has_one_bar_per_trial_and_source_with_the_summary_values() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = outcomes_study(
        dir.path(),
        &[
            (
                "A1",
                r#"group="TTA" height="1.84" mass="99" amputation="left""#,
            ),
            ("B1", r#"group="AB" height="1.74" mass="72" intact="right""#),
        ],
        &TRIALS,
    );
    let run = run_outcomes(&scenario, &dir.path().join("out"));
    let summary = std::fs::read_to_string(&run.files.summary).unwrap();
    let html = run.html;
    assert!(html.contains("Participant B1 (1.740 m, 72.00 kg; the able-bodied"));

    // per trial (standing, peak) of each source in MPa: the last point is MAX for a rising
    // trial (b > 0) and MIN for a falling one; the first point the other
    let s = IdpSettings::default();
    let mut expected: [Vec<[f64; 2]>; 3] = Default::default();
    for (_, trial, _, b, _) in TRIALS.iter().filter(|t| t.0 == "B1") {
        let ends = |v: &str| {
            let (max, min) = max_min(&summary, trial, v);
            if *b > 0.0 {
                [max, min]
            } else {
                [min, max]
            }
        };
        let fe = ends("L4_L5.intradiscal_pressure");
        let (fe_max, _) = max_min(&summary, trial, "L4_L5.intradiscal_pressure");
        let c = ends("L4_L5.compression");
        let (c_max, _) = max_min(&summary, trial, "L4_L5.compression");
        let flexion = ends("L4_L5.flexion_extension");
        // eq. (7) is convex along the monotone trial: its peak is at one end
        let eq7 = |k: usize| idp_ghezelbash(c[k], -flexion[k], &s) * 1e-6;
        expected[0].push([fe[0] * 1e-6, fe_max * 1e-6]);
        expected[1].push([c[0] / (18e-4 * 0.66) * 1e-6, c_max / (18e-4 * 0.66) * 1e-6]);
        expected[2].push([eq7(0), eq7(0).max(eq7(1))]);
    }
    for (panel, title) in [
        (None, "B1: L4–L5 IDP, normalized peak"),
        (Some(0), "B1: L4–L5 IDP, upright standing"),
        (Some(1), "B1: L4–L5 IDP, peak during sit-to-stand"),
    ] {
        let got = bars(&html, &format!("<title>{title}"));
        assert_eq!(
            got.len(),
            3 * 5 + 1,
            "{title}: 5 bars per source and Wilke's"
        );
        for (k, source) in expected.iter().enumerate() {
            for (j, e) in source.iter().enumerate() {
                let value = panel.map_or(e[1] / e[0], |p| e[p]);
                let (label, shown) = &got[5 * k + j];
                assert_eq!(label, &format!("T{}", j + 1), "{title}, source {k}");
                assert_eq!(
                    shown,
                    &format_label(value),
                    "{title}, source {k}, T{}",
                    j + 1
                );
            }
        }
        let wilke = panel.map_or(1.1 / 0.5, |p| [0.5, 1.1][p]);
        assert_eq!(got[15], ("in vivo".into(), format_label(wilke)), "{title}");
    }
    // every source hatched as the seed's: FE plain, eq. (6) diagonal, eq. (7) crossed
    let fig = &html[html.find("<title>B1: L4–L5 IDP, upright").unwrap()..];
    let fig = &fig[..fig.find("</svg>").unwrap()];
    assert_eq!(fig.matches("url(#fig11-1-diag)").count(), 5);
    assert_eq!(fig.matches("url(#fig11-1-cross)").count(), 5);
    assert_eq!(fig.matches(r##"fill="white" stroke="#222""##).count(), 15);
}
