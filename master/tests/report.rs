//! The study's Table 2 and report on `test.outcomes` (tests/common), whose outcomes are known
//! multiples of each trial's q(t) = a + b·t: the expected table values are computed here by
//! hand from the normalized curves q_k = a + b·T·k/99 (k = 0…99), not with the analysis
//! code.

mod common;

use common::{outcomes_scenario, run_outcomes, OutcomesRun, TRIALS};
use spine_master::report::SECTIONS;
use statrs::distribution::{ContinuousCDF, StudentsT};

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The normalized curve of a trial of `TRIALS`.
fn q(participant: &str, trial: &str) -> Vec<f64> {
    let (_, _, a, b, d) = TRIALS
        .iter()
        .find(|(p, t, ..)| *p == participant && *t == trial)
        .copied()
        .unwrap();
    (0..100).map(|k| a + b * d * k as f64 / 99.0).collect()
}

fn max(c: &[f64]) -> f64 {
    c.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}
fn min(c: &[f64]) -> f64 {
    c.iter().copied().fold(f64::INFINITY, f64::min)
}
fn mean(c: &[f64]) -> f64 {
    c.iter().sum::<f64>() / c.len() as f64
}
fn sd(c: &[f64]) -> f64 {
    let m = mean(c);
    (c.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (c.len() as f64 - 1.0)).sqrt()
}
/// (AB − TTA)/s_p and Student's two-sided p.
fn d_and_p(tta: &[f64], ab: &[f64]) -> (f64, f64) {
    let (n1, n2) = (tta.len() as f64, ab.len() as f64);
    let sp =
        (((n1 - 1.0) * sd(tta).powi(2) + (n2 - 1.0) * sd(ab).powi(2)) / (n1 + n2 - 2.0)).sqrt();
    let t = (mean(tta) - mean(ab)) / (sp * (1.0 / n1 + 1.0 / n2).sqrt());
    let p = 2.0 * StudentsT::new(0.0, 1.0, n1 + n2 - 2.0).unwrap().sf(t.abs());
    ((mean(ab) - mean(tta)) / sp, p)
}

/// The bar charts' value label: up to three decimals, trailing zeros dropped.
fn format_label(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

struct Row(Vec<String>);
impl Row {
    fn num(&self, i: usize) -> f64 {
        self.0[i]
            .parse()
            .unwrap_or_else(|_| panic!("column {i} of {:?}", self.0))
    }
}

fn row(csv: &str, metric: &str, location: &str, measure: &str) -> Row {
    let line = csv
        .lines()
        .find(|l| l.starts_with(&format!("{metric},{location},{measure},")))
        .unwrap_or_else(|| panic!("no row {metric},{location},{measure}"));
    Row(line.split(',').map(str::to_string).collect())
}

/// Asserts a row's TTA mean, SD, AB mean, SD, d and p (columns 3–8).
fn check(r: &Row, tta: &[f64], ab: &[f64], what: &str) {
    let (d, p) = d_and_p(tta, ab);
    let expect = [mean(tta), sd(tta), mean(ab), sd(ab), d, p];
    for (k, e) in expect.iter().enumerate() {
        let got = r.num(3 + k);
        // the same arithmetic in another order: achieved ≤ 5.0e-15 relative
        assert!(
            (got - e).abs() <= 5e-14 * e.abs().max(1e-3),
            "{what}, column {}: {got} vs {e}",
            3 + k
        );
    }
}

#[test]
fn table2_and_the_report_hold_the_values_computed_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = outcomes_scenario(dir.path());
    let out = dir.path().join("out");
    let OutcomesRun { files, html, .. } = run_outcomes(&scenario, &out);
    assert_eq!(files.tables.len(), 2);
    let csv = std::fs::read_to_string(out.join("table2.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 26, "header and the seed's 26 rows");
    assert!(csv.starts_with("metric,location,measure,TTA mean,TTA SD,AB mean,AB SD,effect size d (AB - TTA)/sp,p (Student two-sided)"));

    // axial rotation MAX (D/I), degrees, mirrored: A1 and B1 intact/dominant right (−q),
    // A2 and B2 left (+q); participants' means over their trials
    let a1 = (max(&q("A1", "T1").iter().map(|x| -x).collect::<Vec<_>>())
        + max(&q("A1", "T2").iter().map(|x| -x).collect::<Vec<_>>()))
        / 2.0;
    assert_eq!(a1, -0.25); // −min q: 0 and 0.5
    let tta = [a1 * DEG, max(&q("A2", "T1")) * DEG];
    let ab = [-min(&q("B1", "T1")) * DEG, max(&q("B2", "T1")) * DEG];
    let r = row(
        &csv,
        "Trunk–pelvis angle (°)",
        "Axial rotation",
        "MAX (D/I)",
    );
    check(&r, &tta, &ab, "axial rotation MAX");
    // df = 2: p = 1 − t/√(2 + t²) in closed form
    let t = (mean(&tta) - mean(&ab)).abs() / (((sd(&tta).powi(2) + sd(&ab).powi(2)) / 2.0).sqrt());
    assert!((r.num(8) - (1.0 - t / (2.0 + t * t).sqrt())).abs() < 1e-12);
    assert_eq!(&r.0[10], "participants");
    assert_eq!((r.num(11), r.num(12)), (2.0, 2.0));

    // symmetry index per trial: intact right → left/right peaks = 500/400, intact left → 0.8
    let r = row(&csv, "Symmetry index", "Vertical GRF", "N/A");
    check(&r, &[1.25, 1.25, 0.8], &[1.25, 0.8], "symmetry index");
    assert_eq!(&r.0[10], "trials");
    // published columns beside ours
    assert_eq!((r.num(14), r.num(16), r.num(18)), (0.83, 1.0, 1.647));

    // lateral bending TOT, degrees, mirrored (+q for intact right, −q for left): every point
    // of each participant's mean curve
    let mean_curve = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x + y) / 2.0)
            .collect::<Vec<f64>>()
    };
    let a1 = mean_curve(&q("A1", "T1"), &q("A1", "T2"));
    let pts = |curves: &[(&[f64], f64)]| -> Vec<f64> {
        curves
            .iter()
            .flat_map(|(c, f)| c.iter().map(move |x| x * f * DEG))
            .collect()
    };
    let tta = pts(&[(&a1, 1.0), (&q("A2", "T1"), -1.0)]);
    let ab = pts(&[(&q("B1", "T1"), 1.0), (&q("B2", "T1"), -1.0)]);
    let r = row(&csv, "Trunk–pelvis angle (°)", "Lateral bending", "TOT");
    check(&r, &tta, &ab, "lateral bending TOT");
    assert_eq!((&r.0[10][..], r.num(11)), ("curve points", 200.0));

    // intradiscal pressure TOT in MPa (1e6·q Pa), not mirrored
    let tta = pts(&[(&a1, 1.0 / DEG), (&q("A2", "T1"), 1.0 / DEG)]);
    let ab = pts(&[(&q("B1", "T1"), 1.0 / DEG), (&q("B2", "T1"), 1.0 / DEG)]);
    check(
        &row(&csv, "Intradiscal pressure (MPa)", "L4–L5", "TOT"),
        &tta,
        &ab,
        "IDP TOT",
    );

    // erector spinae RNG in BW (0.1·q), facet force RNG in N (100·q), compression MAX in BW
    let rng = |p: &str, t: &str| max(&q(p, t)) - min(&q(p, t));
    let per = |f: &dyn Fn(&str, &str) -> f64, s: f64| {
        (
            [s * (f("A1", "T1") + f("A1", "T2")) / 2.0, s * f("A2", "T1")],
            [s * f("B1", "T1"), s * f("B2", "T1")],
        )
    };
    let (tta, ab) = per(&rng, 0.1);
    check(
        &row(&csv, "Muscle force (BW)", "Erector spinae", "RNG"),
        &tta,
        &ab,
        "erector spinae RNG",
    );
    let (tta, ab) = per(&rng, 100.0);
    check(
        &row(&csv, "Facet contact force (N)", "L4–L5", "RNG"),
        &tta,
        &ab,
        "facet RNG",
    );
    let (tta, ab) = per(&|p, t| max(&q(p, t)), 1.5);
    check(
        &row(&csv, "Net joint loading (BW)", "L4–L5 compression", "MAX"),
        &tta,
        &ab,
        "compression MAX",
    );

    // every outcome × measure in the second file, e.g. L4–L5 lateral bending MIN (q/2 rad)
    let all = std::fs::read_to_string(out.join("table2_all.csv")).unwrap();
    assert_eq!(all.lines().count(), 1 + 1 + 4 * (3 + 6 + 2 + 3 + 3));
    let r = all
        .lines()
        .find(|l| l.starts_with("L4_L5.lateral_bending (°),") && l.contains(",MIN,"))
        .map(|l| Row(l.split(',').map(str::to_string).collect()))
        .unwrap();
    let m = |p: &str, t: &str, f: f64| {
        min(&q(p, t)
            .iter()
            .map(|x| 0.5 * f * x * DEG)
            .collect::<Vec<_>>())
    };
    let tta = [
        (m("A1", "T1", 1.0) + m("A1", "T2", 1.0)) / 2.0,
        m("A2", "T1", -1.0),
    ];
    let ab = [m("B1", "T1", 1.0), m("B2", "T1", -1.0)];
    check(&r, &tta, &ab, "L4-L5 lateral bending MIN");

    // the report: every section, every figure, the values by hand
    for (id, _) in SECTIONS {
        assert!(html.contains(&format!("<h2 id=\"{id}\">")), "section {id}");
    }
    assert!(!html.contains("class=\"missing\""), "nothing is missing");
    // Figs. 6 (3), 7 (6), net loads (2), 8 (9), 10 (3), 11 (3), connector moments (4)
    assert_eq!(html.matches("<figure><svg").count(), 30);
    // A1 T1: FX RMS = 0.5 %BW × RMS(k/99) = 0.5·√(99·100·199/6/100)/99
    let fx = 0.5 * (99.0f64 * 100.0 * 199.0 / 6.0 / 100.0).sqrt() / 99.0;
    assert_eq!(format!("{fx:.4}"), "0.2894");
    assert!(
        html.contains("<tr><td>A1</td><td>T1</td><td>0.2894</td>"),
        "residuals"
    );
    // strength factor per group, TTA 2, AB 1
    assert!(html.contains("<tr><td>TTA</td><td>2.000 (0)</td></tr>"));
    // the participant nearest 1.74 m / 72 kg among the able-bodied is B2 (1.70 m, 65 kg)
    assert!(html.contains("Participant B2 (1.700 m, 65.00 kg; the able-bodied participant nearest"));
    // Fig. 10: IDP at upright standing (the last point), group mean of the participants' means;
    // FE 1e6·q Pa; eq. (6) 1000·q N / (18 cm² · 0.66); AB: B1 ends at q = −0.5, B2 at 1.1
    let chart = |title: &str| {
        let from = &html[html.find(title).unwrap_or_else(|| panic!("{title}"))..];
        from[..from.find("</svg>").unwrap()].to_string()
    };
    let fig10 = chart("<title>L4–L5 IDP, upright standing");
    let ab_standing = (-0.5 + 1.1) / 2.0;
    let eq6 = 1000.0 / (18e-4 * 0.66) * 1e-6;
    for (source, value) in [("FE", ab_standing), ("MSK eq. (6)", eq6 * ab_standing)] {
        let bar = format!("<title>{source}: {}</title>", format_label(value));
        assert!(fig10.contains(&bar), "{bar}");
    }
    // TTA: A1 ends at q = 1 and 1.75 (mean 1.375), A2 at 2.0
    assert!(fig10.contains(&format!(
        "<title>FE: {}</title>",
        format_label((1.375 + 2.0) / 2.0)
    )));
    // Fig. 11: B2's one trial (its bar labelled T1), FE peak = 1.1 MPa
    assert!(
        chart("<title>B2: L4–L5 IDP, peak during sit-to-stand").contains("<title>T1: 1.1</title>")
    );
    // Table 2 beside the published: the published TTA SI
    assert!(html.contains("<td>0.83 (0.11)</td><td>1 (0.1)</td><td>1.647</td><td>0.000*</td>"));
}

#[test]
fn intact_side_attributes_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    outcomes_scenario(dir.path());
    let text = std::fs::read_to_string(dir.path().join("outcomes.xml")).unwrap();
    let bad = text.replace(
        r#"amputation="left">"#,
        r#"amputation="left" intact="left">"#,
    );
    std::fs::write(dir.path().join("bad.xml"), bad).unwrap();
    let e = spine_master::Scenario::from_file(&dir.path().join("bad.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.xml:5:80:") && e.contains("intact= names the amputated side"),
        "{e}"
    );
    let bad = text.replace(r#"intact="right""#, r#"intact="up""#);
    std::fs::write(dir.path().join("bad.xml"), bad).unwrap();
    let e = spine_master::Scenario::from_file(&dir.path().join("bad.xml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("intact=\"up\" is not one of left, right"), "{e}");
    let bad = text.replace(
        r#"<study normalize="100">"#,
        r#"<study normalize="100" wilke_match="AB9">"#,
    );
    std::fs::write(dir.path().join("bad.xml"), bad).unwrap();
    let e = spine_master::Scenario::from_file(&dir.path().join("bad.xml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("wilke_match=\"AB9\" is not a participant"),
        "{e}"
    );
    let s = spine_master::Scenario::from_file(&dir.path().join("outcomes.xml")).unwrap();
    let intact: Vec<_> = s
        .study
        .unwrap()
        .participants
        .iter()
        .map(|p| p.intact)
        .collect();
    use spine_master::scenario::Side::{Left, Right};
    assert_eq!(intact, [Some(Right), Some(Left), Some(Right), Some(Left)]);
}
