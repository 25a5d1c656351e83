//! Draws the scaling chart of docs/performance.md from measured rows.
//!
//! `cargo run --release -p afala-experiments --bin scaling_chart -- OUT.svg n:seconds:peak_mb ...`

use afala_sim::plot::{LineChart, Panel, Series, line_chart};
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .ok_or("usage: scaling_chart OUT.svg n:seconds:peak_mb ...")?;
    let mut time = Vec::new();
    let mut per_node = Vec::new();
    let mut memory = Vec::new();
    for row in args {
        let v: Vec<f64> = row.split(':').map(str::parse).collect::<Result<_, _>>()?;
        let [n, secs, mb] = v[..] else {
            return Err(format!("bad row {row}").into());
        };
        time.push((n.log10(), secs));
        per_node.push((n.log10(), 1e6 * secs / n));
        memory.push((n.log10(), mb));
    }
    let panel = |title: &str, label: &str, points: Vec<(f64, f64)>, color| Panel {
        title: title.into(),
        series: vec![Series {
            label: label.into(),
            points,
            color,
            dashed: false,
        }],
    };
    line_chart(
        Path::new(&out),
        &LineChart {
            title: "afala localization at fixed density (n = 200 per 100×100, r = 30, ε = 0.2)"
                .into(),
            x_label: "log10 n (nodes)".into(),
            y_label: "value (see panel title)".into(),
            log_y: true,
            y_range: None,
            panels: vec![
                panel("localization time (s)", "time", time, 0),
                panel("time per node (µs)", "per node", per_node, 2),
                panel("peak memory (MB)", "peak RSS", memory, 3),
            ],
        },
    )?;
    Ok(())
}
