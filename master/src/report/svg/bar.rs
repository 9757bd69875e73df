//! Grouped bar charts with ±SD error bars and hatching (seed Figs. 10 and 11: groups of
//! bars per source, literature values in grey, musculoskeletal estimates hatched: diagonal
//! for eq. (6), crossed for eq. (7)).

use super::{escape, label, padded_range, Frame};
use std::fmt::Write;

/// Hatching over a bar's fill.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Hatch {
    None,
    Diagonal,
    Crossed,
}

/// One bar: value and optional ±SD.
#[derive(Debug, Clone, PartialEq)]
pub struct Bar {
    pub label: String,
    pub value: f64,
    pub sd: Option<f64>,
    pub fill: String,
    pub hatch: Hatch,
}

/// Bars side by side under one category label.
#[derive(Debug, Clone, PartialEq)]
pub struct BarGroup {
    pub label: String,
    pub bars: Vec<Bar>,
}

/// A grouped bar chart.
#[derive(Debug, Clone, PartialEq)]
pub struct BarChart {
    pub title: String,
    pub y_label: String,
    pub groups: Vec<BarGroup>,
    /// Prefix of the hatch pattern ids, unique within the page.
    pub id: String,
    /// px (the height is 320 px).
    pub width: f64,
}

impl BarChart {
    /// The chart as an `<svg>` element, [`Self::width`] × 320 px; the value of every bar is
    /// printed above it.
    pub fn to_svg(&self) -> String {
        let values = self.groups.iter().flat_map(|g| {
            g.bars.iter().flat_map(|b| {
                let sd = b.sd.unwrap_or(0.0);
                [b.value - sd, b.value + sd, 0.0]
            })
        });
        let (y0, y1) = padded_range(values, true);
        let n = self.groups.len().max(1) as f64;
        let frame = Frame {
            width: self.width,
            height: 320.0,
            margins: [66.0, 20.0, 32.0, 56.0],
            x: (0.0, n),
            y: (y0.min(0.0), y1),
        };
        let mut s = frame.open(&self.title, "", &self.y_label, false);
        let id = escape(&self.id);
        let _ = write!(
            s,
            r##"<defs><pattern id="{id}-diag" width="6" height="6" patternUnits="userSpaceOnUse"><path d="M0,6 L6,0" stroke="#222" stroke-width="1"/></pattern><pattern id="{id}-cross" width="6" height="6" patternUnits="userSpaceOnUse"><path d="M0,6 L6,0 M0,0 L6,6" stroke="#222" stroke-width="1"/></pattern></defs>"##
        );
        let zero = frame.py(0.0);
        for (k, g) in self.groups.iter().enumerate() {
            let m = g.bars.len().max(1) as f64;
            let slot = (frame.px(1.0) - frame.px(0.0)) * 0.8 / m;
            let left = frame.px(k as f64 + 0.1);
            for (j, b) in g.bars.iter().enumerate() {
                let x = left + j as f64 * slot;
                let top = frame.py(b.value.max(0.0));
                let bottom = frame.py(b.value.min(0.0));
                let _ = write!(
                    s,
                    r##"<rect x="{x:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="{}" stroke="#222"><title>{}: {}</title></rect>"##,
                    slot * 0.9,
                    (bottom - top).max(0.0),
                    b.fill,
                    escape(&b.label),
                    label(b.value)
                );
                let pattern = match b.hatch {
                    Hatch::None => None,
                    Hatch::Diagonal => Some("diag"),
                    Hatch::Crossed => Some("cross"),
                };
                if let Some(p) = pattern {
                    let _ = write!(
                        s,
                        r##"<rect x="{x:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="url(#{id}-{p})" stroke="none"/>"##,
                        slot * 0.9,
                        (bottom - top).max(0.0)
                    );
                }
                let cx = x + slot * 0.45;
                let mut above = top;
                if let Some(sd) = b.sd.filter(|v| v.is_finite()) {
                    let (hi, lo) = (frame.py(b.value + sd), frame.py(b.value - sd));
                    let _ = write!(
                        s,
                        r##"<path d="M{cx:.1},{hi:.1} L{cx:.1},{lo:.1} M{:.1},{hi:.1} L{:.1},{hi:.1} M{:.1},{lo:.1} L{:.1},{lo:.1}" stroke="#000" stroke-width="1"/>"##,
                        cx - 3.0,
                        cx + 3.0,
                        cx - 3.0,
                        cx + 3.0
                    );
                    above = above.min(hi);
                }
                let _ = write!(
                    s,
                    r#"<text x="{cx:.1}" y="{:.1}" text-anchor="middle" font-size="9">{}</text><text x="{cx:.1}" y="{:.1}" text-anchor="end" font-size="9" transform="rotate(-35 {cx:.1} {:.1})">{}</text>"#,
                    above - 3.0,
                    label((b.value * 100.0).round() / 100.0),
                    zero.max(frame.py(frame.y.0)) + 12.0,
                    zero.max(frame.py(frame.y.0)) + 12.0,
                    escape(&b.label)
                );
            }
            let _ = write!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-weight="bold">{}</text>"#,
                frame.px(k as f64 + 0.5),
                frame.height - 6.0,
                escape(&g.label)
            );
        }
        s.push_str("</svg>");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::super::balanced;
    use super::*;

    #[test]
    fn bars_with_error_bars_and_hatching() {
        let bar = |label: &str, value, sd, hatch| Bar {
            label: label.into(),
            value,
            sd,
            fill: "#d62728".into(),
            hatch,
        };
        let c = BarChart {
            title: "IDP".into(),
            y_label: "MPa".into(),
            id: "fig10a".into(),
            width: 520.0,
            groups: vec![
                BarGroup {
                    label: "AB".into(),
                    bars: vec![
                        bar("FE", 1.0, Some(0.2), Hatch::None),
                        bar("eq. 6", 1.5, Some(0.3), Hatch::Diagonal),
                        bar("eq. 7", 1.2, None, Hatch::Crossed),
                    ],
                },
                BarGroup {
                    label: "Wilke 2001".into(),
                    bars: vec![bar("in vivo", 1.1, None, Hatch::None)],
                },
            ],
        };
        let svg = c.to_svg();
        assert_eq!(
            svg.matches("<rect").count(),
            2 + 4 + 2,
            "background, frame, bars, hatches"
        );
        assert!(svg.contains("url(#fig10a-diag)") && svg.contains("url(#fig10a-cross)"));
        assert_eq!(
            svg.matches(r##"stroke="#000""##).count(),
            2,
            "two error bars"
        );
        assert!(balanced(&svg), "{svg}");
    }
}
