//! Reporting for `dhgen simulate`: per-run CSV files, figures (PNG and SVG)
//! and a plain-text / Markdown summary table.
//!
//! Everything here reads [`Run`]s and never panics on odd data: empty run
//! lists, runs with a single sample, ragged rows and NaN are all handled.
//! Statistics propagate NaN (a diverged run shows as `NaN` in the table);
//! figures skip non-finite samples, leaving gaps in the lines.

pub mod csv;
#[cfg(test)]
mod fixtures;
pub mod plot;
mod stats;
pub mod table;

/// One simulated run: one controller, one payload.
///
/// The per-sample vectors (`q`, `q_des`, `qd`, `qd_des`, `tau`, `saturated`,
/// `payload_estimate`) are expected to have one entry per element of `t`,
/// and each inner vector one entry per joint; missing entries read as NaN
/// (or "not saturated") rather than panicking.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Robot name, e.g. `"excavator5"`.
    pub robot: String,
    /// Controller name: `"pd"`, `"ct"`, `"adaptive"`, `"slotine-li"`.
    pub controller: String,
    /// Payload as a percentage of the rated mass: 0, 2, 4, ...
    pub payload_percent: f64,
    /// True payload mass, kg.
    pub payload_mass: f64,
    /// Joint names, one per joint.
    pub joint_names: Vec<String>,
    /// Whether each joint is revolute (angles in rad, shown in deg and deg/s)
    /// or prismatic (m, shown in m and m/s). One entry per joint; a joint
    /// without an entry is shown unconverted in SI units.
    pub revolute: Vec<bool>,
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Actual joint positions per sample, per joint (rad or m).
    pub q: Vec<Vec<f64>>,
    /// Desired joint positions per sample, per joint (rad or m).
    pub q_des: Vec<Vec<f64>>,
    /// Actual joint velocities per sample, per joint (rad/s or m/s).
    pub qd: Vec<Vec<f64>>,
    /// Desired joint velocities per sample, per joint (rad/s or m/s).
    pub qd_des: Vec<Vec<f64>>,
    /// Applied joint torques/forces per sample, per joint, after saturation (N·m or N).
    pub tau: Vec<Vec<f64>>,
    /// Per sample: whether any joint's torque was saturated.
    pub saturated: Vec<bool>,
    /// Estimated payload mass per sample, kg (adaptive controllers only).
    pub payload_estimate: Option<Vec<f64>>,
    /// Why the run ended before its duration (the state diverged, the mass
    /// matrix became singular), with the time; `None` for a complete run.
    pub stopped: Option<String>,
}
