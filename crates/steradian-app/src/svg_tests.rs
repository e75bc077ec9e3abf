use super::*;
use quick_xml::Reader;
use quick_xml::events::Event;

/// Every element of `svg` with its attributes, parsed by an XML reader (which also
/// fails on a document that is not well formed).
fn elements(svg: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut r = Reader::from_str(svg);
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).expect("utf-8");
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.expect("attribute");
                        (
                            String::from_utf8(a.key.as_ref().to_vec()).expect("utf-8"),
                            a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .expect("value")
                                .into_owned(),
                        )
                    })
                    .collect();
                out.push((name, attrs));
            }
            _ => {}
        }
    }
    out
}

fn attr<'a>(attrs: &'a [(String, String)], key: &str) -> &'a str {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map_or("", |(_, v)| v.as_str())
}

fn num(attrs: &[(String, String)], key: &str) -> f64 {
    attr(attrs, key).parse().expect("a number")
}

fn sample() -> Chart {
    Chart {
        title: "RMSE against N".into(),
        x_label: "N".into(),
        y_label: "RMSE <rel.>".into(),
        series: vec![
            Series {
                name: "area & shadow ray".into(),
                color: Color32::from_rgb(255, 140, 30),
                dash: Dash::Solid,
                // N = 10^1.5 … 10^4, RMSE = 0.3 N^-1/2.
                points: (0..6)
                    .map(|k| {
                        let x = 1.5 + 0.5 * f64::from(k);
                        [x, 0.3f64.log10() - 0.5 * x]
                    })
                    .collect(),
            },
            Series {
                name: "solid angle".into(),
                color: Color32::from_rgb(90, 170, 255),
                dash: Dash::Dashed,
                points: vec![[2.0, -2.2], [3.0, -2.7]],
            },
        ],
        linear_x: false,
        linear_y: false,
    }
}

#[test]
fn axes_span_whole_decades_around_the_points() {
    assert_eq!(decades([1.5, 4.0, -0.2].into_iter()), Some((-1.0, 4.0)));
    assert_eq!(
        decades([2.0].into_iter()),
        Some((2.0, 3.0)),
        "at least one decade"
    );
    assert_eq!(decades([f64::NEG_INFINITY, f64::NAN].into_iter()), None);
    // Case (g)'s flat bias: relative RMSE 0.63–0.65 stays inside [10⁻¹, 10⁰].
    let flat = [0.63_f64, 0.65, 0.64].map(f64::log10);
    assert_eq!(decades(flat.into_iter()), Some((-1.0, 0.0)));
    let (x, y) = axes(&sample());
    assert_eq!((x.lo, x.hi), (1.0, 4.0));
    // y from log10(0.3) − 2 = −2.52 to log10(0.3) − 0.75 = −1.27.
    assert_eq!((y.lo, y.hi), (-3.0, -1.0));
}

#[test]
fn linear_axes_take_steps_of_1_2_or_5_times_a_power_of_ten() {
    // z from −0.7 to 0.7 (case (e)): steps of 0.2 from −0.8 to 0.8, eight intervals.
    assert_eq!(linear_ticks([-0.7, 0.1, 0.7].into_iter()), (-0.8, 0.8, 0.2));
    let (lo, hi, step) = linear_ticks([3.0, 47.0].into_iter());
    assert_eq!((lo, hi, step), (0.0, 50.0, 10.0));
    assert_eq!(linear_ticks(std::iter::empty()), (0.0, 1.0, 0.2));
    let a = Axis::linear([-0.7, 0.7].into_iter());
    let labels: Vec<&str> = a.ticks.iter().map(|(_, l)| l.as_str()).collect();
    assert_eq!(
        labels,
        [
            "−0.8", "−0.6", "−0.4", "−0.2", "0.0", "0.2", "0.4", "0.6", "0.8"
        ]
    );
    // A chart with a linear x puts x as it is on the axis.
    let mut c = sample();
    c.linear_x = true;
    c.series[0].points = vec![[-0.7, -1.5], [0.7, -2.5]];
    c.series[1].points.clear();
    let svg = charts_svg(std::slice::from_ref(&c), true);
    let els = elements(&svg);
    let line = els
        .iter()
        .find(|(n, a)| n == "polyline" && attr(a, "class") == "series")
        .map(|(_, a)| attr(a, "points").to_owned())
        .expect("a series");
    // x ∈ [−0.8, 0.8] over 640 units from 90: −0.7 → 130, 0.7 → 690; y ∈ [−3, −1] over
    // 360 from 40: −1.5 → 130, −2.5 → 310.
    assert_eq!(line, "130.00,130.00 690.00,310.00");
}

#[test]
fn every_point_lands_where_the_layout_puts_it_and_every_decade_is_labelled() {
    let c = sample();
    let svg = charts_svg(std::slice::from_ref(&c), true);
    let els = elements(&svg);
    let lines: Vec<&Vec<(String, String)>> = els
        .iter()
        .filter(|(n, a)| n == "polyline" && attr(a, "class") == "series")
        .map(|(_, a)| a)
        .collect();
    assert_eq!(lines.len(), 2, "one polyline per series");
    // The layout by hand: x ∈ [1, 4] over 640 units from 90, y ∈ [−3, −1] over 360 from 40.
    for (line, series) in lines.iter().zip(&c.series) {
        let pts: Vec<[f64; 2]> = attr(line, "points")
            .split(' ')
            .map(|p| {
                let (x, y) = p.split_once(',').expect("x,y");
                [x.parse().expect("x"), y.parse().expect("y")]
            })
            .collect();
        assert_eq!(pts.len(), series.points.len());
        for (p, q) in pts.iter().zip(&series.points) {
            let want = [
                90.0 + 640.0 * (q[0] - 1.0) / 3.0,
                40.0 + 360.0 * (-1.0 - q[1]) / 2.0,
            ];
            assert!((p[0] - want[0]).abs() < 0.006 && (p[1] - want[1]).abs() < 0.006);
        }
    }
    let text = |class: &str| -> usize {
        els.iter()
            .filter(|(n, a)| n == "text" && attr(a, "class") == class)
            .count()
    };
    assert_eq!(text("xtick"), 4, "10¹ … 10⁴");
    assert_eq!(text("ytick"), 3, "10⁻³ … 10⁻¹");
    assert!(
        svg.contains(">10⁻³<") && svg.contains(">10⁴<"),
        "superscript exponents"
    );
    assert!(svg.contains("area &amp; shadow ray") && svg.contains("RMSE &lt;rel.&gt;"));
    assert!(
        svg.contains("stroke-dasharray=\"10 6\""),
        "the dashed series is dashed"
    );
}

#[test]
fn the_legend_is_beside_the_plot_and_the_background_follows_the_choice() {
    let c = sample();
    for light in [true, false] {
        let svg = charts_svg(std::slice::from_ref(&c), light);
        let els = elements(&svg);
        let plot = els
            .iter()
            .find(|(n, a)| n == "rect" && attr(a, "class") == "plot")
            .map(|(_, a)| a)
            .expect("the plot's frame");
        let right = num(plot, "x") + num(plot, "width");
        // Every legend line starts right of the plot: no key over a curve.
        let keys: Vec<f64> = els
            .windows(2)
            .filter(|w| w[0].0 == "g" && attr(&w[0].1, "class") == "legend")
            .map(|w| num(&w[1].1, "x1"))
            .collect();
        assert_eq!(keys.len(), 2);
        assert!(
            keys.iter().all(|&x| x >= right + 1.0),
            "{keys:?} right of {right}"
        );
        let bg = els
            .iter()
            .find(|(n, _)| n == "rect")
            .map(|(_, a)| attr(a, "fill").to_owned())
            .expect("background");
        assert_eq!(bg, if light { "#ffffff" } else { "#161616" });
    }
}

#[test]
fn long_axes_label_every_few_decades_and_long_names_widen_the_legend() {
    let mut c = sample();
    c.series[1].points = vec![[2.0, -17.3], [3.0, 0.4]];
    c.series[1].name = "x".repeat(80);
    let svg = charts_svg(std::slice::from_ref(&c), true);
    let els = elements(&svg);
    let ticks = els
        .iter()
        .filter(|(n, a)| n == "text" && attr(a, "class") == "ytick")
        .count();
    assert_eq!(ticks, 20, "10⁻¹⁸ … 10¹: a tick each");
    // 19 decades: every second labelled, counting down from the top one.
    assert!(svg.contains(">10¹<") && svg.contains(">10⁻¹<") && !svg.contains(">10⁰<"));
    let width: f64 = attr(&els[0].1, "width").parse().expect("width");
    assert!(width >= 90.0 + 640.0 + 24.0 + 44.0 + 8.6 * 80.0, "{width}");
}

#[test]
fn stacked_charts_do_not_overlap() {
    let c = sample();
    let svg = charts_svg(&[c.clone(), c], false);
    let els = elements(&svg);
    let plots: Vec<(f64, f64)> = els
        .iter()
        .filter(|(n, a)| n == "rect" && attr(a, "class") == "plot")
        .map(|(_, a)| (num(a, "y"), num(a, "y") + num(a, "height")))
        .collect();
    assert_eq!(plots.len(), 2);
    assert!(
        plots[1].0 > plots[0].1 + 40.0,
        "{plots:?}: room for the axis labels"
    );
}
