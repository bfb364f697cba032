//! Figures of simulated runs, each written as PNG (1600x1200) and SVG from
//! the same drawing code.
//!
//! Style: desired trajectories dashed, actual ones solid; non-finite samples
//! are skipped (a gap in the line); long series are thinned to at most a few
//! thousand points per line, keeping each bucket's minimum and maximum so
//! peaks survive. Text uses the embedded DejaVu Sans font.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::Run;
use super::stats::{
    Unit, column, combined_rms_12, error, joint_count, sample_interval, saturated_spans, unit,
};

/// Figure size in pixels (PNG; the SVG uses the same user units).
const SIZE: (u32, u32) = (1600, 1200);
/// The font family the DejaVu font is registered under.
const FONT: &str = "sans-serif";
/// Line width, px.
const STROKE: u32 = 2;
/// Dash length and gap, px.
const DASH: (u32, u32) = (12, 7);
/// At most this many buckets (two points each) per drawn line segment.
const MAX_BUCKETS: usize = 2000;

const ACTUAL: RGBColor = RGBColor(31, 119, 180);
const DESIRED: RGBColor = RGBColor(0, 0, 0);
const ERROR: RGBColor = RGBColor(214, 39, 40);
const GREY: RGBColor = RGBColor(110, 110, 110);
const SATURATION: RGBColor = RGBColor(255, 127, 14);

/// The figure of one run: 3 rows x 2 columns for joints 1 and 2 (columns):
/// desired (dashed) and actual (solid) position, the same for velocity, and
/// the tracking error `q_des - q`, with saturated intervals shaded.
/// Revolute joints are shown in deg and deg/s, prismatic ones in m and m/s.
///
/// Writes `<robot>_<controller>_payload<pp>.png` and `.svg` into `dir`
/// (created if missing) and returns their paths. A run with fewer than two
/// joints gets empty panels for the missing joint.
pub fn run_figure(run: &Run, dir: &Path) -> Result<Vec<PathBuf>, String> {
    let stem = format!(
        "{}_{}_payload{}",
        file_part(&run.robot),
        file_part(&run.controller),
        file_part(&run.payload_percent.to_string())
    );
    save(dir, &stem, &RunFigure { run })
}

/// Tracking error of joints 1 and 2 (one panel each) of every controller at
/// one payload: the runs in `runs` whose `payload_percent` equals
/// `payload_percent`, one line per run.
///
/// Writes `errors_payload<pp>.png` and `.svg` into `dir`; returns their
/// paths, or no paths (and writes nothing) when no run has that payload.
pub fn payload_figure(
    runs: &[Run],
    dir: &Path,
    payload_percent: f64,
) -> Result<Vec<PathBuf>, String> {
    let tolerance = 1e-9 * payload_percent.abs().max(1.0);
    let selected: Vec<&Run> = runs
        .iter()
        .filter(|r| (r.payload_percent - payload_percent).abs() <= tolerance)
        .collect();
    if selected.is_empty() {
        return Ok(Vec::new());
    }
    let stem = format!("errors_payload{}", file_part(&payload_percent.to_string()));
    save(
        dir,
        &stem,
        &PayloadFigure {
            all: runs,
            selected,
        },
    )
}

/// Estimated payload mass against time for every run that has an estimate:
/// one panel per controller, one solid line per payload, and a dashed
/// horizontal line of the same colour at that payload's true mass.
///
/// Writes `estimates.png` and `.svg` into `dir`; returns their paths, or no
/// paths (and writes nothing) when no run has an estimate.
pub fn estimate_figure(runs: &[Run], dir: &Path) -> Result<Vec<PathBuf>, String> {
    let adaptive: Vec<&Run> = runs
        .iter()
        .filter(|r| r.payload_estimate.is_some())
        .collect();
    if adaptive.is_empty() {
        return Ok(Vec::new());
    }
    save(dir, "estimates", &EstimateFigure { runs: adaptive })
}

/// RMS tracking error of joints 1 and 2 combined, `sqrt(mean(e1² + e2²))`
/// (deg for revolute joints), against payload percent: one line with a
/// marker per point for each controller (and robot, when there are several).
/// The y axis is logarithmic when the largest value exceeds 100 times the
/// smallest (all positive), linear from zero otherwise. Non-finite values
/// (diverged runs) are left out.
///
/// Writes `summary.png` and `.svg` into `dir`; returns their paths, or no
/// paths (and writes nothing) for an empty `runs`.
pub fn summary_figure(runs: &[Run], dir: &Path) -> Result<Vec<PathBuf>, String> {
    if runs.is_empty() {
        return Ok(Vec::new());
    }
    save(dir, "summary", &SummaryFigure { runs })
}

/// A line's points, (x, y).
pub type Points = Vec<(f64, f64)>;

/// One panel of [`series_figure`]: a caption, the y axis, and its lines
/// (label, points, dashed).
pub struct SeriesPanel {
    /// The panel's caption (e.g. the joint).
    pub caption: String,
    /// The y axis description.
    pub y_desc: String,
    /// The lines.
    pub lines: Vec<(String, Points, bool)>,
}

/// A figure of panels against time, two columns (one for a single panel),
/// each line in its own colour: the excitation of `dhgen excite`, the
/// measured and predicted torques of `dhgen identify --validate`.
///
/// Writes `<stem>.png` and `.svg` into `dir`; returns their paths.
pub fn series_figure(
    dir: &Path,
    stem: &str,
    title: &str,
    panels: Vec<SeriesPanel>,
) -> Result<Vec<PathBuf>, String> {
    save(
        dir,
        stem,
        &SeriesFigure {
            title: title.to_string(),
            panels,
        },
    )
}

// ---------------------------------------------------------------------------
// Writing both formats

/// A figure that can be drawn on any backend.
trait Figure {
    /// Draws the whole figure on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// Draws `figure` into `<dir>/<stem>.png` and `.svg`.
fn save(dir: &Path, stem: &str, figure: &impl Figure) -> Result<Vec<PathBuf>, String> {
    register_fonts()?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    guarded(&png, || {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        figure.draw(&root)?;
        root.present().map_err(|e| e.to_string())
    })?;
    guarded(&svg, || {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        figure.draw(&root)?;
        root.present().map_err(|e| e.to_string())
    })?;
    Ok(vec![png, svg])
}

/// Runs `draw`, turning its error or a panic inside the plotting library
/// into an error naming `path`.
fn guarded(path: &Path, draw: impl FnOnce() -> Result<(), String>) -> Result<(), String> {
    match catch_unwind(AssertUnwindSafe(draw)) {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(format!("cannot draw {}: {e}", path.display())),
        Err(_) => Err(format!(
            "cannot draw {}: the plotting library panicked",
            path.display()
        )),
    }
}

/// Registers the embedded DejaVu Sans as plotters' `sans-serif` (once).
fn register_fonts() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        for (style, bytes) in [
            (FontStyle::Normal, dejavu::sans::regular()),
            (FontStyle::Bold, dejavu::sans::bold()),
            (FontStyle::Oblique, dejavu::sans::oblique()),
            (FontStyle::Italic, dejavu::sans::oblique()),
        ] {
            plotters::style::register_font(FONT, style, bytes)
                .map_err(|_| "the embedded DejaVu font is invalid".to_string())?;
        }
        Ok(())
    })
    .clone()
}

/// Draws the figure title at the top of `root`; the area below it.
fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, String> {
    // plotters places ab_glyph text about a third of its size too high:
    // leave room above the title so it is not clipped.
    root.margin(16, 0, 0, 0)
        .titled(title, (FONT, 40))
        .map_err(|e| e.to_string())
}

/// `s` with anything but ASCII letters, digits, `-`, `_` and `.` replaced by `_`.
fn file_part(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------
// The figures

/// See [`run_figure`].
struct RunFigure<'a> {
    run: &'a Run,
}

impl Figure for RunFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let run = self.run;
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let title = format!(
            "{} · {} · payload {} % ({} kg)",
            run.robot,
            run.controller,
            run.payload_percent,
            short(run.payload_mass)
        );
        let body = titled(root, &title)?;
        let panels = body.split_evenly((3, 2));
        let t = &run.t;
        let dt = sample_interval(run);
        let bands: Vec<(f64, f64)> = saturated_spans(run)
            .into_iter()
            .map(|(a, b)| (t[a] - dt / 2.0, t[b] + dt / 2.0))
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .collect();
        for col in 0..2 {
            let j = col;
            let [pos, vel, err] = [&panels[col], &panels[2 + col], &panels[4 + col]];
            if j >= joint_count(run) {
                for (area, what) in [(pos, "position"), (vel, "velocity"), (err, "error")] {
                    let mut empty = Panel::new(format!("joint {}: {what}", j + 1), "t (s)", "");
                    empty.empty_message = format!("the robot has no joint {}", j + 1);
                    draw_panel(area, &empty)?;
                }
                continue;
            }
            let Unit {
                pos: pu, vel: vu, ..
            } = unit(run, j);
            let name = joint_label(run, j);
            let n = j + 1;

            let mut p = Panel::new(format!("{name}: position"), "t (s)", format!("q{n} ({pu})"));
            p.lines = vec![
                Line::new("desired", series(t, &column(run, &run.q_des, j)), DESIRED).dashed(),
                Line::new("actual", series(t, &column(run, &run.q, j)), ACTUAL),
            ];
            draw_panel(pos, &p)?;

            let mut v = Panel::new(
                format!("{name}: velocity"),
                "t (s)",
                format!("qd{n} ({vu})"),
            );
            v.lines = vec![
                Line::new("desired", series(t, &column(run, &run.qd_des, j)), DESIRED).dashed(),
                Line::new("actual", series(t, &column(run, &run.qd, j)), ACTUAL),
            ];
            draw_panel(vel, &v)?;

            let mut e = Panel::new(
                format!("{name}: tracking error"),
                "t (s)",
                format!("e{n} = q{n},des − q{n} ({pu})"),
            );
            e.lines = vec![Line::new("error", series(t, &error(run, j)), ERROR)];
            e.bands = bands.clone();
            e.y_zero = true;
            draw_panel(err, &e)?;
        }
        Ok(())
    }
}

/// See [`payload_figure`].
struct PayloadFigure<'a> {
    /// All runs, for colours consistent with the other figures.
    all: &'a [Run],
    /// The runs at this payload.
    selected: Vec<&'a Run>,
}

impl Figure for PayloadFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let first = self.selected[0];
        let title = format!(
            "{} · payload {} % ({} kg) · tracking error by controller",
            robots(self.selected.iter().copied()),
            first.payload_percent,
            short(first.payload_mass)
        );
        let body = titled(root, &title)?;
        let panels = body.split_evenly((2, 1));
        let keys = series_keys(self.all);
        for (j, area) in panels.iter().enumerate() {
            let with_joint: Vec<&Run> = self
                .selected
                .iter()
                .copied()
                .filter(|r| joint_count(r) > j)
                .collect();
            let (caption, pu) = match with_joint.first() {
                Some(r) => (
                    format!("{}: tracking error", joint_label(r, j)),
                    unit(r, j).pos,
                ),
                None => (format!("joint {}: tracking error", j + 1), "-"),
            };
            let n = j + 1;
            let mut panel = Panel::new(caption, "t (s)", format!("e{n} = q{n},des − q{n} ({pu})"));
            panel.y_zero = true;
            for r in with_joint {
                let key = series_key(self.all, r);
                let index = keys.iter().position(|k| *k == key).unwrap_or(0);
                panel.lines.push(Line::new(
                    key,
                    series(&r.t, &error(r, j)),
                    palette(index, keys.len()),
                ));
            }
            draw_panel(area, &panel)?;
        }
        Ok(())
    }
}

/// See [`estimate_figure`].
struct EstimateFigure<'a> {
    /// The runs with an estimate.
    runs: Vec<&'a Run>,
}

impl Figure for EstimateFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let title = format!(
            "{} · payload mass estimates (dashed: true mass)",
            robots(self.runs.iter().copied())
        );
        let body = titled(root, &title)?;
        let mut groups: Vec<String> = Vec::new();
        for r in &self.runs {
            let g = format!("{} · {}", r.robot, r.controller);
            if !groups.contains(&g) {
                groups.push(g);
            }
        }
        let mut payloads: Vec<f64> = self.runs.iter().map(|r| r.payload_percent).collect();
        payloads.sort_by(f64::total_cmp);
        payloads.dedup_by(|a, b| a.total_cmp(b).is_eq());
        let panels = body.split_evenly((groups.len(), 1));
        for (group, area) in groups.iter().zip(&panels) {
            let mut members: Vec<&Run> = self
                .runs
                .iter()
                .copied()
                .filter(|r| format!("{} · {}", r.robot, r.controller) == *group)
                .collect();
            members.sort_by(|a, b| a.payload_percent.total_cmp(&b.payload_percent));
            let mut panel = Panel::new(group.clone(), "t (s)", "payload mass (kg)");
            panel.y_zero = true;
            panel.legend = SeriesLabelPosition::LowerRight;
            let (t0, t1) = finite_bounds(members.iter().flat_map(|r| r.t.iter().copied()));
            for r in members {
                let index = payloads
                    .iter()
                    .position(|p| p.total_cmp(&r.payload_percent).is_eq())
                    .unwrap_or(0);
                let color = palette(index, payloads.len());
                let estimate = r.payload_estimate.as_deref().unwrap_or(&[]);
                panel.lines.push(Line::new(
                    format!("{} % ({} kg)", r.payload_percent, short(r.payload_mass)),
                    series(&r.t, estimate),
                    color,
                ));
                if let Some((t0, t1)) = t0.zip(t1) {
                    let m = r.payload_mass;
                    panel
                        .lines
                        .push(Line::unlabelled(vec![(t0, m), (t1, m)], color).dashed());
                }
            }
            draw_panel(area, &panel)?;
        }
        Ok(())
    }
}

/// See [`summary_figure`].
struct SummaryFigure<'a> {
    runs: &'a [Run],
}

impl Figure for SummaryFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let title = format!(
            "{} · RMS tracking error of joints 1–2 against payload",
            robots(self.runs.iter())
        );
        let body = titled(root, &title)?;
        let units: Vec<&str> = {
            let mut u: Vec<&str> = self
                .runs
                .iter()
                .flat_map(|r| (0..joint_count(r).min(2)).map(|j| unit(r, j).pos))
                .collect();
            u.dedup();
            u
        };
        let y_unit = match units.as_slice() {
            [] => "-".to_string(),
            [one] => one.to_string(),
            _ => "deg and m".to_string(),
        };
        let keys = series_keys(self.runs);
        let mut panel = Panel::new(
            String::new(),
            "payload (% of rated mass)",
            format!("RMS error, joints 1–2 ({y_unit})"),
        );
        panel.time_axis = false;
        panel.legend = SeriesLabelPosition::UpperLeft;
        let mut values = Vec::new();
        for (index, key) in keys.iter().enumerate() {
            let mut points: Vec<(f64, f64)> = self
                .runs
                .iter()
                .filter(|r| series_key(self.runs, r) == *key)
                .map(|r| (r.payload_percent, combined_rms_12(r)))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            values.extend(points.iter().map(|p| p.1));
            let mut line = Line::new(key.clone(), points, palette(index, keys.len()));
            line.markers = true;
            panel.lines.push(line);
        }
        let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if lo > 0.0 && hi / lo > 100.0 {
            panel.log_y = true;
            panel.y_range = Some((lo / 1.5, hi * 1.5));
        } else {
            panel.y_zero = true;
        }
        draw_panel(&body, &panel)
    }
}

/// See [`series_figure`].
struct SeriesFigure {
    title: String,
    panels: Vec<SeriesPanel>,
}

impl Figure for SeriesFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let body = titled(root, &self.title)?;
        let cols = if self.panels.len() > 1 { 2 } else { 1 };
        let rows = self.panels.len().div_ceil(cols).max(1);
        let areas = body.split_evenly((rows, cols));
        for (area, p) in areas.iter().zip(&self.panels) {
            let mut panel = Panel::new(p.caption.clone(), "t (s)", p.y_desc.clone());
            let n = p.lines.len();
            for (i, (label, points, dashed)) in p.lines.iter().enumerate() {
                let line = Line::new(label.clone(), points.clone(), palette(i, n));
                panel.lines.push(if *dashed { line.dashed() } else { line });
            }
            draw_panel(area, &panel)?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------
// Panels

/// One line of a panel.
struct Line {
    /// Legend text; `None` for no legend entry.
    label: Option<String>,
    /// Points; non-finite ones are skipped.
    points: Vec<(f64, f64)>,
    color: RGBColor,
    dashed: bool,
    /// A filled circle at every point.
    markers: bool,
}

impl Line {
    fn new(label: impl Into<String>, points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Self {
            label: Some(label.into()),
            points,
            color,
            dashed: false,
            markers: false,
        }
    }

    fn unlabelled(points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Self {
            label: None,
            ..Self::new("", points, color)
        }
    }

    fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    fn style(&self) -> ShapeStyle {
        self.color.stroke_width(STROKE)
    }
}

/// One chart: caption, axes, lines, shaded x intervals.
struct Panel {
    caption: String,
    x_desc: String,
    y_desc: String,
    lines: Vec<Line>,
    /// Shaded x intervals (saturation), with the legend entry "τ saturated".
    bands: Vec<(f64, f64)>,
    /// The y range includes zero.
    y_zero: bool,
    /// Logarithmic y axis (needs `y_range`).
    log_y: bool,
    /// A fixed y range instead of the data's.
    y_range: Option<(f64, f64)>,
    /// The x axis is time: exactly the data's range, no padding.
    time_axis: bool,
    legend: SeriesLabelPosition,
    /// Shown when no line has a finite point.
    empty_message: String,
}

impl Panel {
    fn new(
        caption: impl Into<String>,
        x_desc: impl Into<String>,
        y_desc: impl Into<String>,
    ) -> Self {
        Self {
            caption: caption.into(),
            x_desc: x_desc.into(),
            y_desc: y_desc.into(),
            lines: Vec::new(),
            bands: Vec::new(),
            y_zero: false,
            log_y: false,
            y_range: None,
            time_axis: true,
            legend: SeriesLabelPosition::UpperRight,
            empty_message: "no finite data".into(),
        }
    }
}

/// Draws `panel` filling `area`.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    // The x range covers every finite x, even where y is not finite: an
    // all-NaN run still gets its time axis.
    let xs = panel
        .lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0));
    let (x0, x1) = axis_range(xs, !panel.time_axis, false, (0.0, 1.0));
    let ys = panel
        .lines
        .iter()
        .flat_map(|l| finite(&l.points).map(|p| p.1));
    let (y0, y1) = panel
        .y_range
        .unwrap_or_else(|| axis_range(ys, true, panel.y_zero, (-1.0, 1.0)));
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(12)
        .margin_right(28)
        .x_label_area_size(60)
        .y_label_area_size(110);
    if !panel.caption.is_empty() {
        builder.caption(&panel.caption, (FONT, 28));
    }
    if panel.log_y && y0 > 0.0 {
        let chart = builder
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(|e| e.to_string())?;
        fill_chart(chart, panel, (y0, y1))
    } else {
        let chart = builder
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        fill_chart(chart, panel, (y0, y1))
    }
}

/// Draws the mesh, bands, lines and legend of `panel` on `chart`.
fn fill_chart<'a, DB, Y>(
    mut chart: ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y>>,
    panel: &Panel,
    (y0, y1): (f64, f64),
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    chart
        .configure_mesh()
        .x_desc(panel.x_desc.as_str())
        .y_desc(panel.y_desc.as_str())
        .label_style((FONT, 20))
        .axis_desc_style((FONT, 22))
        .bold_line_style(BLACK.mix(0.12))
        .light_line_style(BLACK.mix(0.04))
        .x_labels(10)
        .y_labels(8)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()
        .map_err(err)?;

    let mut legend = false;
    if !panel.bands.is_empty() {
        let style = SATURATION.mix(0.25).filled();
        chart
            .draw_series(
                panel
                    .bands
                    .iter()
                    .map(|&(a, b)| Rectangle::new([(a, y0), (b, y1)], style)),
            )
            .map_err(err)?
            .label("τ saturated")
            .legend(move |(x, y)| Rectangle::new([(x, y - 8), (x + 36, y + 8)], style));
        legend = true;
    }

    let mut any_point = false;
    for line in &panel.lines {
        let style = line.style();
        if let Some(label) = &line.label {
            // An empty series carries the legend entry, so a line whose every
            // point is NaN still appears in the legend.
            let anno = chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
                .map_err(err)?;
            anno.label(label.as_str());
            match (line.dashed, line.markers) {
                (true, _) => anno.legend(move |(x, y)| {
                    DashedPathElement::new(vec![(x, y), (x + 36, y)], DASH.0, DASH.1, style)
                }),
                (false, true) => anno.legend(move |(x, y)| {
                    EmptyElement::at((x + 18, y))
                        + PathElement::new(vec![(-18, 0), (18, 0)], style)
                        + Circle::new((0, 0), 6, style.filled())
                }),
                (false, false) => {
                    anno.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 36, y)], style))
                }
            };
            legend = true;
        }
    }
    // Solid lines first, dashed (desired, reference) lines on top of them so
    // a reference hidden under a close track still shows its dashes.
    let solid_then_dashed = panel
        .lines
        .iter()
        .filter(|l| !l.dashed)
        .chain(panel.lines.iter().filter(|l| l.dashed));
    for line in solid_then_dashed {
        let style = line.style();
        for segment in segments(&line.points) {
            any_point = true;
            let points = decimate(&segment);
            if points.len() == 1 || line.markers {
                chart
                    .draw_series(points.iter().map(|&p| Circle::new(p, 6, style.filled())))
                    .map_err(err)?;
            }
            if points.len() > 1 {
                if line.dashed {
                    chart
                        .draw_series(DashedLineSeries::new(points, DASH.0, DASH.1, style))
                        .map_err(err)?;
                } else {
                    chart
                        .draw_series(LineSeries::new(points, style))
                        .map_err(err)?;
                }
            }
        }
    }

    if !any_point {
        let plot = chart.plotting_area().strip_coord_spec();
        let (w, h) = plot.dim_in_pixel();
        let style = TextStyle::from((FONT, 26).into_font())
            .color(&GREY)
            .pos(Pos::new(HPos::Center, VPos::Center));
        plot.draw(&Text::new(
            panel.empty_message.as_str(),
            (w as i32 / 2, h as i32 / 2),
            style,
        ))
        .map_err(err)?;
    }

    if legend {
        chart
            .configure_series_labels()
            .position(panel.legend.clone())
            .label_font((FONT, 20))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .legend_area_size(44)
            .margin(12)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Data helpers

/// `(t[i], v[i])` for the samples both have.
fn series(t: &[f64], v: &[f64]) -> Vec<(f64, f64)> {
    t.iter().copied().zip(v.iter().copied()).collect()
}

/// The points with both coordinates finite.
fn finite(points: &[(f64, f64)]) -> impl Iterator<Item = &(f64, f64)> {
    points.iter().filter(|p| p.0.is_finite() && p.1.is_finite())
}

/// Runs of consecutive finite points.
fn segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|s| !s.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// At most `2 * MAX_BUCKETS` points: each bucket's minimum and maximum, in order.
fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= 2 * MAX_BUCKETS {
        return points.to_vec();
    }
    let bucket = points.len().div_ceil(MAX_BUCKETS);
    let mut out = Vec::with_capacity(2 * MAX_BUCKETS + 2);
    for chunk in points.chunks(bucket) {
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[lo].1 {
                lo = i;
            }
            if p.1 > chunk[hi].1 {
                hi = i;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push(chunk[a]);
        if b != a {
            out.push(chunk[b]);
        }
    }
    if out.last() != points.last() {
        out.extend(points.last());
    }
    out
}

/// Smallest and largest finite value.
fn finite_bounds(values: impl Iterator<Item = f64>) -> (Option<f64>, Option<f64>) {
    values
        .filter(|v| v.is_finite())
        .fold((None, None), |(lo, hi), v| {
            (
                Some(lo.map_or(v, |l: f64| l.min(v))),
                Some(hi.map_or(v, |h: f64| h.max(v))),
            )
        })
}

/// An axis range covering the finite `values` (and zero if `zero`), padded
/// by 5 % if `pad`; `empty` when there are none. Never empty or non-finite.
fn axis_range(
    values: impl Iterator<Item = f64>,
    pad: bool,
    zero: bool,
    empty: (f64, f64),
) -> (f64, f64) {
    const LIMIT: f64 = 1e300;
    let (lo, hi) = match finite_bounds(values) {
        (Some(lo), Some(hi)) => (lo.max(-LIMIT), hi.min(LIMIT)),
        _ => return empty,
    };
    let from_zero = zero && lo >= 0.0; // non-negative data: the axis starts at 0
    let (lo, hi) = if zero {
        (lo.min(0.0), hi.max(0.0))
    } else {
        (lo, hi)
    };
    let span = hi - lo;
    if span <= f64::MIN_POSITIVE * 1e10 || span < hi.abs().max(lo.abs()) * 1e-12 {
        let half = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - half, hi + half);
    }
    let pad = if pad { span * 0.05 } else { 0.0 };
    (if from_zero { lo } else { lo - pad }, hi + pad)
}

/// `"joint 1 (boom)"`, or `"joint 1"` without a name.
fn joint_label(run: &Run, j: usize) -> String {
    match run.joint_names.get(j).filter(|n| !n.is_empty()) {
        Some(name) => format!("joint {} ({name})", j + 1),
        None => format!("joint {}", j + 1),
    }
}

/// The robots' names, comma-separated, each once.
fn robots<'a>(runs: impl Iterator<Item = &'a Run>) -> String {
    let mut names: Vec<&str> = Vec::new();
    for r in runs {
        if !names.contains(&r.robot.as_str()) {
            names.push(&r.robot);
        }
    }
    names.join(", ")
}

/// The legend key of a run: its controller, prefixed by its robot when `all`
/// has more than one robot.
fn series_key(all: &[Run], run: &Run) -> String {
    if all.iter().any(|r| r.robot != run.robot) {
        format!("{} · {}", run.robot, run.controller)
    } else {
        run.controller.clone()
    }
}

/// The distinct legend keys of `runs`, in order of first appearance.
fn series_keys(runs: &[Run]) -> Vec<String> {
    let mut keys: Vec<String> = Vec::new();
    for r in runs {
        let k = series_key(runs, r);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys
}

/// Colour `i` of `n`: the Tableau 10 palette, or evenly spaced hues beyond ten.
fn palette(i: usize, n: usize) -> RGBColor {
    const TAB10: [RGBColor; 10] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    if n <= TAB10.len() {
        TAB10[i % TAB10.len()]
    } else {
        let (r, g, b) = HSLColor(i as f64 / n as f64, 0.75, 0.42)
            .to_backend_color()
            .rgb;
        RGBColor(r, g, b)
    }
}

/// A tick label: shortest decimal form (`0.5`, `30`, `-0.25`), scientific
/// notation for very large or small magnitudes.
fn tick(v: f64) -> String {
    let a = v.abs();
    if !v.is_finite() {
        format!("{v}")
    } else if a < 1e-12 {
        "0".into()
    } else if !(1e-4..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    } else {
        let s = format!("{v:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// A number for a title: integers without decimals, others with up to three.
fn short(x: f64) -> String {
    if x.is_finite() && x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else if x.is_finite() {
        let s = format!("{x:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::fixtures::{cleanup, scratch, sinusoid_run, sweep};

    /// The paths are a PNG of 1600x1200 over 10 kB and an SVG.
    fn check(paths: &[PathBuf], stem: &str) {
        assert_eq!(paths.len(), 2, "{paths:?}");
        assert_eq!(paths[0].file_name().unwrap(), &*format!("{stem}.png"));
        assert_eq!(paths[1].file_name().unwrap(), &*format!("{stem}.svg"));
        let png = std::fs::read(&paths[0]).expect("read PNG");
        assert!(
            png.len() > 10_000,
            "{} is {} bytes",
            paths[0].display(),
            png.len()
        );
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
        assert_eq!((width, height), SIZE);
        let svg = std::fs::read_to_string(&paths[1]).expect("read SVG");
        assert!(svg.contains("<svg"));
        assert!(svg.len() > 10_000);
    }

    #[test]
    fn every_figure_of_a_sweep() {
        let dir = scratch("plot-sweep");
        let runs = sweep(2001);
        let adaptive = runs.iter().find(|r| r.controller == "adaptive").unwrap();
        let paths = run_figure(adaptive, &dir).expect("run figure");
        check(&paths, "testbot_adaptive_payload0");
        let svg = std::fs::read_to_string(&paths[1]).unwrap();
        assert!(svg.contains("testbot · adaptive · payload 0 % (0 kg)"));
        assert!(svg.contains("desired") && svg.contains("actual"));
        let pd = runs.iter().rfind(|r| r.controller == "pd").unwrap();
        check(
            &run_figure(pd, &dir).expect("run figure"),
            "testbot_pd_payload20",
        );

        check(
            &payload_figure(&runs, &dir, 10.0).expect("payload"),
            "errors_payload10",
        );
        assert!(
            payload_figure(&runs, &dir, 7.0)
                .expect("payload")
                .is_empty()
        );
        let estimates = estimate_figure(&runs, &dir).expect("estimates");
        check(&estimates, "estimates");
        let svg = std::fs::read_to_string(&estimates[1]).unwrap();
        assert!(svg.contains("10 % (350 kg)"));
        check(&summary_figure(&runs, &dir).expect("summary"), "summary");
        cleanup(&dir);
    }

    #[test]
    fn degenerate_runs_do_not_panic() {
        let dir = scratch("plot-degenerate");
        assert!(summary_figure(&[], &dir).expect("summary").is_empty());
        assert!(estimate_figure(&[], &dir).expect("estimates").is_empty());
        assert!(payload_figure(&[], &dir, 0.0).expect("payload").is_empty());

        let mut nan = sinusoid_run("adaptive", 2.0, 300);
        for i in 100..150 {
            nan.q[i][0] = f64::NAN;
            nan.qd[i][1] = f64::INFINITY;
            nan.payload_estimate.as_mut().unwrap()[i] = f64::NAN;
        }
        nan.q[200][1] = 1e300;
        nan.t[250] = f64::NAN;
        let mut all_nan = sinusoid_run("ct", 4.0, 50);
        for row in all_nan.q.iter_mut().chain(all_nan.qd.iter_mut()) {
            row.fill(f64::NAN);
        }
        let one = sinusoid_run("slotine-li", 6.0, 1);
        let mut none = sinusoid_run("pd", 8.0, 0);
        none.joint_names.truncate(1);
        none.revolute.clear();
        let mut single_joint = sinusoid_run("pd", 10.0, 40);
        single_joint.joint_names.truncate(1);
        for rows in [
            &mut single_joint.q,
            &mut single_joint.q_des,
            &mut single_joint.qd,
            &mut single_joint.qd_des,
            &mut single_joint.tau,
        ] {
            rows.iter_mut().for_each(|r| r.truncate(1));
        }
        let runs = vec![nan, all_nan, one, none, single_joint];
        for run in &runs {
            let paths = run_figure(run, &dir).expect("run figure");
            assert_eq!(paths.len(), 2);
            assert!(paths.iter().all(|p| p.exists()));
        }
        for p in [2.0, 4.0, 6.0, 8.0, 10.0] {
            assert_eq!(payload_figure(&runs, &dir, p).expect("payload").len(), 2);
        }
        assert_eq!(estimate_figure(&runs, &dir).expect("estimates").len(), 2);
        assert_eq!(summary_figure(&runs, &dir).expect("summary").len(), 2);
        cleanup(&dir);
    }

    #[test]
    fn log_scale_summary_when_the_spread_is_large() {
        let dir = scratch("plot-log");
        let mut runs = sweep(201);
        for r in runs.iter_mut().filter(|r| r.controller == "pd") {
            for (q, qd) in r.q.iter_mut().zip(&r.q_des) {
                q[0] = qd[0] - 0.5 * (1.0 + r.payload_percent);
            }
        }
        check(&summary_figure(&runs, &dir).expect("summary"), "summary");
        cleanup(&dir);
    }

    #[test]
    fn thinning_keeps_extremes_and_ends() {
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                (
                    i as f64,
                    if i == 54_321 {
                        9.0
                    } else {
                        (i as f64 * 0.01).sin()
                    },
                )
            })
            .collect();
        let thin = decimate(&points);
        assert!(thin.len() <= 2 * MAX_BUCKETS + 1);
        assert!(thin.contains(&(54_321.0, 9.0)));
        assert_eq!(thin.first(), points.first());
        assert_eq!(thin.last(), points.last());
        assert!(thin.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(decimate(&points[..10]), points[..10].to_vec());
    }

    #[test]
    fn gaps_and_ranges() {
        let nan = f64::NAN;
        let s = segments(&[(0.0, 1.0), (1.0, nan), (2.0, 2.0), (3.0, 3.0), (nan, 1.0)]);
        assert_eq!(s, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
        assert_eq!(
            axis_range([].into_iter(), true, false, (0.0, 1.0)),
            (0.0, 1.0)
        );
        assert_eq!(
            axis_range([2.0, 2.0].into_iter(), false, false, (0.0, 1.0)),
            (1.8, 2.2)
        );
        assert_eq!(
            axis_range([1.0, 3.0].into_iter(), false, true, (0.0, 1.0)),
            (0.0, 3.0)
        );
        let (lo, hi) = axis_range([1.0, 3.0].into_iter(), true, true, (0.0, 1.0));
        assert_eq!(lo, 0.0);
        assert!((hi - 3.15).abs() < 1e-12);
        let (lo, hi) = axis_range([-1.0, 3.0].into_iter(), true, true, (0.0, 1.0));
        assert!((lo + 1.2).abs() < 1e-12 && (hi - 3.2).abs() < 1e-12);
        let (lo, hi) = axis_range([f64::MAX, -f64::MAX].into_iter(), true, false, (0.0, 1.0));
        assert!(lo.is_finite() && hi.is_finite() && lo < hi);
        assert_eq!(file_part("a b/c"), "a_b_c");
        assert_eq!(short(350.0), "350");
        assert_eq!(short(12.5), "12.5");
        assert_eq!(tick(30.0), "30");
        assert_eq!(tick(-0.25), "-0.25");
        assert_eq!(tick(-1e-17), "0");
        assert_eq!(tick(1.2e300), "1.2e300");
        assert_eq!(tick(2.5e-5), "2.5e-5");
    }
}
