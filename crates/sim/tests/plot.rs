//! The figures as a user gets them: files that exist, decode, have the
//! promised size and carry their text (rasterized from the bundled font in
//! PNGs, as `<text>` elements in SVGs).

use std::path::{Path, PathBuf};

use afala_sim::SimError;
use afala_sim::plot::{LineChart, NetworkPicture, Panel, Series, line_chart, network_figure};

/// A fresh directory for one test's files, removed when the test ends.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let d = std::env::temp_dir().join(format!("afala-plot-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        Scratch(d)
    }

    fn join(&self, file: &str) -> PathBuf {
        self.0.join(file)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// A PNG's size and its pixels as RGB rows.
fn decode(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb, "{}", path.display());
    let px = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, px)
}

/// Pixels darker than mid-grey in rows `rows` (text is black; no line or
/// mark of these figures is drawn there).
fn dark_pixels(w: u32, px: &[[u8; 3]], rows: std::ops::Range<u32>) -> usize {
    rows.flat_map(|y| (0..w).map(move |x| (y * w + x) as usize))
        .filter(|&i| px[i].iter().all(|&c| c < 128))
        .count()
}

/// The contents of an SVG's `<text>` elements, trimmed.
fn texts(svg: &str) -> Vec<&str> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim())
        })
        .collect()
}

const TRUTH: [[f64; 2]; 5] = [
    [10.0, 10.0],
    [40.0, 10.0],
    [25.0, 35.0],
    [60.0, 40.0],
    [90.0, 90.0],
];

fn with_picture<T>(f: impl FnOnce(&NetworkPicture<'_>) -> T) -> T {
    let est = [
        Some([10.0, 10.0]),
        Some([40.0, 10.0]),
        Some([25.0, 35.0]),
        Some([61.0, 38.5]),
        None,
    ];
    f(&NetworkPicture {
        title: "afala: n = 5 — 4 localized".into(),
        side: 100.0,
        truth: &TRUTH,
        estimates: &est,
        initial: [0, 1, 2],
        links: &[(0, 1), (1, 2), (0, 2), (2, 3), (1, 3)],
        flipped: &[3],
    })
}

fn chart() -> LineChart {
    let series = |label: &str, color, dashed, k: f64| Series {
        label: label.into(),
        points: vec![(0.0, 100.0), (1.0, 80.0 - k), (2.0, f64::NAN), (3.0, 40.0)],
        color,
        dashed,
    };
    LineChart {
        title: "Fig. 5: initial triangle".into(),
        x_label: "δ (units)".into(),
        y_label: "localized nodes (%)".into(),
        log_y: false,
        y_range: Some((0.0, 105.0)),
        panels: vec![
            Panel {
                title: "n = 50".into(),
                series: vec![
                    series("tla (r△)", 2, true, 5.0),
                    series("afala (s△)", 0, false, 0.0),
                ],
            },
            Panel {
                title: "n = 100".into(),
                series: vec![series("afala (s△)", 0, false, 2.0)],
            },
        ],
    }
}

#[test]
fn network_png_has_its_size_and_visible_text() {
    let d = Scratch::new("net-png");
    let path = d.join("net.png");
    with_picture(|pic| network_figure(&path, pic)).unwrap();
    let (w, h, px) = decode(&path);
    assert_eq!((w, h), (820, 900));
    // The caption, above the chart's frame, and the legend strip, under it.
    assert!(dark_pixels(w, &px, 10..34) > 200, "no caption text");
    assert!(dark_pixels(w, &px, 900 - 64..900) > 200, "no legend text");
}

#[test]
fn network_svg_keeps_its_text_as_text() {
    let d = Scratch::new("net-svg");
    let path = d.join("net.SVG");
    with_picture(|pic| network_figure(&path, pic)).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains(r#"width="820" height="900""#));
    for text in [
        "afala: n = 5 — 4 localized",
        "x (units)",
        "y (units)",
        "not localized (1)",
        "flipped (1)",
        "initial triangle",
    ] {
        assert!(texts(&svg).contains(&text), "no text {text:?}");
    }
    assert!(svg.contains(r#"font-family="sans-serif""#));
}

#[test]
fn chart_png_has_its_size_and_visible_text() {
    let d = Scratch::new("chart-png");
    let path = d.join("c.png");
    line_chart(&path, &chart()).unwrap();
    let (w, h, px) = decode(&path);
    // Two panels of 520 pixels, at least 860, and the legend column.
    assert_eq!((w, h), (1040 + 190, 470));
    assert!(dark_pixels(w, &px, 0..24) > 200, "no title text");
    let log = LineChart {
        log_y: true,
        y_range: None,
        ..chart()
    };
    line_chart(&path, &log).unwrap();
    assert_eq!(decode(&path).0, 1230);
}

#[test]
fn chart_svg_names_axes_panels_and_each_series_once_in_the_legend() {
    let d = Scratch::new("chart-svg");
    let path = d.join("c.svg");
    line_chart(&path, &chart()).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    for text in [
        "Fig. 5: initial triangle",
        "δ (units)",
        "localized nodes (%)",
        "n = 50",
        "n = 100",
        "tla (r△)",
    ] {
        assert!(texts(&svg).contains(&text), "no text {text:?}");
    }
    let afala = texts(&svg).iter().filter(|&&t| t == "afala (s△)").count();
    assert_eq!(afala, 1, "one legend entry for two series of one label");
}

#[test]
fn other_extensions_are_refused_without_writing() {
    let d = Scratch::new("ext");
    for name in ["c.pdf", "c"] {
        let path = d.join(name);
        let err = line_chart(&path, &chart()).unwrap_err();
        assert!(matches!(err, SimError::Plot { .. }), "{err}");
        assert!(err.to_string().contains(".svg or .png"));
        assert!(!path.exists());
    }
}
