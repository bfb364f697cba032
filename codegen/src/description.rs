//! The robot description: the YAML format of `shared/ROBOT_YAML.md`, read with
//! serde-saphyr, validated rule by rule and converted to SI.
//!
//! Reading happens in two passes. serde-saphyr checks the syntax, the key set
//! (unknown and duplicate keys) and the value types; it stops at the first
//! such error. Every other rule (missing keys, ranges, finiteness, physical
//! plausibility) is checked here on values that carry their source position,
//! so all of those errors are reported together.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde_saphyr::Spanned;

use crate::diagnostic::{Diagnostic, LoadError, Severity};

/// The most joints a description may have.
pub const MAX_JOINTS: usize = 12;

/// Which Denavit-Hartenberg convention the rows follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// `Rz(theta) Tz(d) Tx(a) Rx(alpha)`, the seed paper's.
    Standard,
    /// Craig's `Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
    Modified,
}

/// What a joint's variable moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// The variable is added to `theta`.
    Revolute,
    /// The variable is added to `d`.
    Prismatic,
}

pub use dhgen_kernels::dh::DhRow;

/// Joint limits in SI units of the joint variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower bound of q.
    pub min: f64,
    /// Upper bound of q.
    pub max: f64,
    /// Largest |qd|, if given.
    pub velocity: Option<f64>,
    /// Largest |tau|, if given.
    pub effort: Option<f64>,
}

/// The rigid body moved by a joint, in that joint's DH frame, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// kg.
    pub mass: f64,
    /// Centre of mass in frame i, m.
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass, axes of frame i, kg m^2.
    pub tensor: [[f64; 3]; 3],
}

/// Actuator terms of a joint (all default 0).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuator {
    /// Rotor inertia reflected to the joint side.
    pub inertia: f64,
    /// Viscous friction coefficient.
    pub viscous: f64,
    /// Coulomb friction coefficient.
    pub coulomb: f64,
}

/// One joint of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Unique name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The DH row, SI.
    pub dh: DhRow,
    /// The configuration drawn in the reference figure, SI.
    pub home: f64,
    /// Limits, when given.
    pub limits: Option<Limits>,
    /// Inertial data, when given.
    pub inertia: Option<Inertia>,
    /// Actuator terms.
    pub actuator: Actuator,
}

impl Joint {
    /// `[min, max]` of q, infinite where the joint has no limits.
    pub fn position_limits(&self) -> [f64; 2] {
        self.limits
            .map_or([f64::NEG_INFINITY, f64::INFINITY], |l| [l.min, l.max])
    }

    /// The largest |qd|, infinite where not given.
    pub fn velocity_limit(&self) -> f64 {
        self.limits
            .and_then(|l| l.velocity)
            .unwrap_or(f64::INFINITY)
    }

    /// The largest |tau|, infinite where not given.
    pub fn effort_limit(&self) -> f64 {
        self.limits.and_then(|l| l.effort).unwrap_or(f64::INFINITY)
    }
}

/// A load carried at the tool frame (the simulator's business).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// kg.
    pub rated_mass: f64,
    /// Centre in the tool frame, m.
    pub com: [f64; 3],
}

/// A checked robot description, SI only.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Module name, `[a-z][a-z0-9_]*`.
    pub name: String,
    /// Free text.
    pub description: String,
    /// DH convention of every row.
    pub convention: Convention,
    /// Gravity in the base frame, m/s^2.
    pub gravity: [f64; 3],
    /// The joints, base to tip.
    pub joints: Vec<Joint>,
    /// Fixed transform from the last joint frame to the tool frame.
    pub tool: Option<DhRow>,
    /// The load the simulator adds.
    pub payload: Option<Payload>,
}

impl Robot {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The Rust type name: `excavator5` becomes `Excavator5`, `my_arm` `MyArm`.
    pub fn type_name(&self) -> String {
        type_name(&self.name)
    }

    /// True when every joint carries inertial data, so dynamics can be derived.
    pub fn has_dynamics(&self) -> bool {
        self.joints.iter().all(|j| j.inertia.is_some())
    }
}

/// CamelCase of a snake_case robot name.
pub fn type_name(name: &str) -> String {
    name.split('_')
        .filter(|s| !s.is_empty())
        .map(|s| {
            let mut c = s.chars();
            match c.next() {
                Some(f) => f.to_ascii_uppercase().to_string() + c.as_str(),
                None => String::new(),
            }
        })
        .collect()
}

/// A robot read from a file, with the warnings found on the way.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The checked description.
    pub robot: Robot,
    /// Non-fatal findings (e.g. a tensor that breaks the triangle inequality).
    pub warnings: Vec<Diagnostic>,
    /// The file as given.
    pub path: PathBuf,
    /// Its text (for rendering warnings and hashing).
    pub source_text: String,
    /// Line and column (1-based) of the robot's `name` value, for messages
    /// about the name itself (a clash with another robot's).
    pub name_at: (u64, u64),
}

impl Loaded {
    /// The warnings rendered in place, one after another.
    pub fn render_warnings(&self) -> String {
        let file = self.path.display().to_string();
        self.warnings
            .iter()
            .map(|w| w.render(&file, &self.source_text))
            .collect()
    }
}

/// Reads and checks a robot file.
pub fn load(path: impl AsRef<Path>) -> Result<Loaded, LoadError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| LoadError {
        path: path.to_path_buf(),
        source_text: String::new(),
        diagnostics: vec![Diagnostic::error(
            0,
            0,
            format!("cannot read the file: {e}"),
        )],
    })?;
    parse_bytes(path, &bytes)
}

/// Checks a robot description given as bytes (`path` only labels
/// messages): text that is not UTF-8 is rejected at its first bad byte.
pub fn parse_bytes(path: impl AsRef<Path>, bytes: &[u8]) -> Result<Loaded, LoadError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse(path, text),
        Err(e) => {
            // The position of the first bad byte; the text before it is
            // valid and shown as the snippet.
            let good = &bytes[..e.valid_up_to()];
            let text = String::from_utf8_lossy(good).into_owned();
            let line = text.matches('\n').count() as u64 + 1;
            let column = text.rsplit('\n').next().map_or(0, |l| l.chars().count()) as u64 + 1;
            Err(LoadError {
                path: path.as_ref().to_path_buf(),
                source_text: String::from_utf8_lossy(bytes).into_owned(),
                diagnostics: vec![Diagnostic::error(
                    line,
                    column,
                    format!(
                        "the file is not UTF-8 text: byte 0x{:02x} at offset {} does not belong here",
                        bytes[e.valid_up_to()],
                        e.valid_up_to()
                    ),
                )],
            })
        }
    }
}

/// Checks a robot description given as text; `path` only labels messages.
pub fn parse(path: impl AsRef<Path>, text: &str) -> Result<Loaded, LoadError> {
    // CR-LF and lone CR line breaks (YAML allows both) read as LF, so that
    // positions and snippets count lines as the YAML parser does.
    let normalised;
    let text = if text.contains('\r') {
        normalised = text.replace("\r\n", "\n").replace('\r', "\n");
        normalised.as_str()
    } else {
        text
    };
    let path = path.as_ref().to_path_buf();
    let fail = |diagnostics| LoadError {
        path: path.clone(),
        source_text: text.to_string(),
        diagnostics,
    };
    let options = serde_saphyr::options! { with_snippet: false };
    let raw: RawRobot = serde_saphyr::from_str_with_options(text, options)
        .map_err(|e| fail(vec![saphyr_diagnostic(&e, text)]))?;
    let mut checker = Checker {
        diagnostics: Vec::new(),
        text,
    };
    let name_at = raw.name.as_ref().map_or((1, 1), at);
    let robot = checker.robot(raw);
    if checker
        .diagnostics
        .iter()
        .any(|d| d.severity == Severity::Error)
    {
        checker.diagnostics.sort_by_key(|d| (d.line, d.column));
        return Err(fail(checker.diagnostics));
    }
    Ok(Loaded {
        robot: robot.expect("a robot is built whenever no error was reported"),
        warnings: checker.diagnostics,
        path,
        source_text: text.to_string(),
        name_at,
    })
}

fn saphyr_diagnostic(e: &serde_saphyr::Error, text: &str) -> Diagnostic {
    let (line, column) = e
        .location()
        .map(|l| (l.line(), l.column()))
        .unwrap_or((0, 0));
    // The user-facing wording (no advice on the library's options), without
    // the position, which the rendered diagnostic shows.
    use serde_saphyr::MessageFormatter as _;
    let mut message = serde_saphyr::UserMessageFormatter
        .format_message(e)
        .into_owned();
    if message == "invalid floating point" {
        message = match number_token(text, line, column) {
            // A decimal number f64 cannot hold (1e309, or hundreds of digits).
            Some(token) if token.parse::<f64>().is_ok_and(f64::is_infinite) => format!(
                "the number `{}` is too large for a 64-bit float (the largest is about 1.8e308)",
                shorten(token)
            ),
            _ => "expected a number here (a string or a boolean is not one)".to_string(),
        };
    }
    // The parser's own limits (its budget of nodes, aliases and depth), said
    // without its internal names.
    if message.starts_with("YAML document too large or too complex") {
        message = "the file holds too many values, aliases or levels of nesting to be a robot description".to_string();
    }
    // The parser's words for a value of the wrong kind, in the format's.
    for (parser, ours) in [
        ("expected sequence start", "expected a list here"),
        (
            "expected mapping start",
            "expected a mapping (`key: value` lines) here",
        ),
        (
            "expected string scalar",
            "expected a single value here, not a list or a mapping",
        ),
    ] {
        if message == parser {
            message = ours.to_string();
        }
    }
    // At an alias, say what it stands for.
    if let Some(alias) = token_at(text, line, column).filter(|t| t.starts_with('*')) {
        message = format!(
            "{message} (the alias `{alias}` stands for the value anchored as `&{}`)",
            &alias[1..]
        );
    }
    Diagnostic::error(line, column, message)
}

/// The token at `line:column` (1-based, the column in characters): up to the
/// next blank or YAML delimiter.
fn token_at(text: &str, line: u64, column: u64) -> Option<&str> {
    let l = text
        .lines()
        .nth(usize::try_from(line).ok()?.checked_sub(1)?)?;
    let start = l
        .char_indices()
        .nth(usize::try_from(column).ok()?.checked_sub(1)?)?
        .0;
    let rest = &l[start..];
    let end = rest
        .find(|c: char| c.is_whitespace() || ",[]{}#".contains(c))
        .unwrap_or(rest.len());
    (end > 0).then_some(&rest[..end])
}

/// The token at `line:column` (1-based, the column in characters) if it is
/// a decimal number: digits with an optional sign, point and exponent.
fn number_token(text: &str, line: u64, column: u64) -> Option<&str> {
    let token = token_at(text, line, column)?;
    let end = token
        .find(|c: char| !(c.is_ascii_digit() || "+-.eE_".contains(c)))
        .unwrap_or(token.len());
    let token = &token[..end];
    token.bytes().any(|b| b.is_ascii_digit()).then_some(token)
}

/// A long token cut to its first and last 12 characters.
fn shorten(token: &str) -> String {
    if token.len() <= 32 {
        token.to_string()
    } else {
        format!(
            "{}...{} ({} characters)",
            &token[..12],
            &token[token.len() - 12..],
            token.len()
        )
    }
}

// ---- raw, position-carrying serde types -------------------------------------

type Num = Spanned<f64>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRobot {
    name: Option<Spanned<String>>,
    description: Option<String>,
    convention: Option<Spanned<Convention>>,
    units: Option<RawUnits>,
    gravity: Option<Spanned<Vec<Num>>>,
    joints: Option<Spanned<Vec<Spanned<RawJoint>>>>,
    tool: Option<Spanned<RawDh>>,
    payload: Option<Spanned<RawPayload>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawUnits {
    length: Option<LengthUnit>,
    angle: Option<AngleUnit>,
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
enum LengthUnit {
    M,
    Mm,
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
enum AngleUnit {
    Deg,
    Rad,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawJoint {
    name: Option<Spanned<String>>,
    #[serde(rename = "type")]
    kind: Option<JointKind>,
    alpha: Option<Num>,
    a: Option<Num>,
    d: Option<Num>,
    theta: Option<Num>,
    home: Option<Num>,
    limits: Option<Spanned<RawLimits>>,
    inertia: Option<Spanned<RawInertia>>,
    actuator: Option<RawActuator>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDh {
    alpha: Option<Num>,
    a: Option<Num>,
    d: Option<Num>,
    theta: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLimits {
    min: Option<Num>,
    max: Option<Num>,
    velocity: Option<Num>,
    effort: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInertia {
    mass: Option<Num>,
    com: Option<Spanned<Vec<Num>>>,
    tensor: Option<Spanned<RawTensor>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTensor {
    xx: Option<Num>,
    yy: Option<Num>,
    zz: Option<Num>,
    xy: Option<Num>,
    xz: Option<Num>,
    yz: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawActuator {
    inertia: Option<Num>,
    viscous: Option<Num>,
    coulomb: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPayload {
    rated_mass: Option<Num>,
    com: Option<Spanned<Vec<Num>>>,
}

// ---- the checker ------------------------------------------------------------

/// Unit factors of one file.
#[derive(Clone, Copy)]
struct Units {
    length: f64,
    angle: f64,
}

impl Units {
    /// A length in the file's unit.
    fn length(self) -> Quantity {
        Quantity {
            scale: self.length,
            ..LENGTH
        }
    }

    /// An angle in the file's unit.
    fn angle(self) -> Quantity {
        Quantity {
            scale: self.angle,
            ..ANGLE
        }
    }

    /// A joint variable (angle or length) in the file's unit.
    fn variable(self, kind: JointKind) -> Quantity {
        match kind {
            JointKind::Revolute => self.angle(),
            JointKind::Prismatic => self.length(),
        }
    }

    /// A joint speed in the file's unit per second.
    fn velocity(self, kind: JointKind) -> Quantity {
        Quantity {
            max: MAX_VELOCITY,
            unit: "SI units (rad/s or m/s)",
            ..self.variable(kind)
        }
    }
}

/// How a number of the file becomes SI, and the largest magnitude that makes
/// physical sense (in SI; the format's table of bounds). Within these
/// bounds every product the code generator forms stays finite.
#[derive(Clone, Copy)]
struct Quantity {
    /// The factor to SI.
    scale: f64,
    /// The largest magnitude, SI.
    max: f64,
    /// The SI unit of `max`, for messages.
    unit: &'static str,
}

/// The largest length, m: a kilometre.
pub const MAX_LENGTH: f64 = 1e3;
/// The largest angle, rad (DH angles, revolute limits and `home`).
pub const MAX_ANGLE: f64 = 1e3;
/// The largest joint speed, rad/s or m/s.
pub const MAX_VELOCITY: f64 = 1e4;
/// The largest effort, N·m or N.
pub const MAX_EFFORT: f64 = 1e8;
/// The largest mass, kg (of a link and of the payload).
pub const MAX_MASS: f64 = 1e6;
/// The largest tensor entry, kg·m².
pub const MAX_TENSOR: f64 = 1e8;
/// The largest gravity component, m/s².
pub const MAX_GRAVITY: f64 = 1e3;
/// The largest actuator coefficient (rotor inertia, viscous and Coulomb
/// friction), SI.
pub const MAX_ACTUATOR: f64 = 1e8;

/// A quantity the file gives in SI.
const fn si(max: f64, unit: &'static str) -> Quantity {
    Quantity {
        scale: 1.0,
        max,
        unit,
    }
}

const LENGTH: Quantity = si(MAX_LENGTH, "m");
const ANGLE: Quantity = si(MAX_ANGLE, "rad");
const SI_EFFORT: Quantity = si(MAX_EFFORT, "N·m or N");
const SI_MASS: Quantity = si(MAX_MASS, "kg");
const SI_TENSOR: Quantity = si(MAX_TENSOR, "kg·m²");
const SI_GRAVITY: Quantity = si(MAX_GRAVITY, "m/s²");
const SI_ACTUATOR: Quantity = si(MAX_ACTUATOR, "SI units");

struct Checker<'t> {
    diagnostics: Vec<Diagnostic>,
    /// The source, to place errors about a whole mapping on its key's line.
    text: &'t str,
}

/// The line (and column) of the first key of the document.
fn first_key(text: &str) -> (u64, u64) {
    text.lines()
        .enumerate()
        .find(|(_, l)| {
            !l.trim().is_empty() && !l.trim_start().starts_with('#') && l.trim() != "---"
        })
        .map_or((1, 1), |(i, l)| {
            (i as u64 + 1, (l.len() - l.trim_start().len()) as u64 + 1)
        })
}

/// The line of `key:` at or above `line` (a block value starts below its key).
fn key_line(text: &str, line: u64, key: &str) -> (u64, u64) {
    let lines: Vec<&str> = text.lines().collect();
    let start = (line as usize).min(lines.len());
    for i in (0..start).rev() {
        let t = lines[i].trim_start();
        if t.starts_with(&format!("{key}:")) {
            return (i as u64 + 1, (lines[i].len() - t.len()) as u64 + 1);
        }
    }
    (line, 1)
}

fn at<T>(s: &Spanned<T>) -> (u64, u64) {
    (s.referenced.line(), s.referenced.column())
}

impl Checker<'_> {
    fn error(&mut self, pos: (u64, u64), message: impl Into<String>) {
        self.diagnostics
            .push(Diagnostic::error(pos.0, pos.1, message));
    }

    fn warning(&mut self, pos: (u64, u64), message: impl Into<String>) {
        self.diagnostics
            .push(Diagnostic::warning(pos.0, pos.1, message));
    }

    /// A finite number within its quantity's bound, scaled to SI; `None`
    /// (and an error) otherwise.
    fn number(&mut self, n: &Num, what: &str, q: Quantity) -> Option<f64> {
        if !n.value.is_finite() {
            self.error(
                at(n),
                format!("`{what}` must be a finite number, found {}", n.value),
            );
            return None;
        }
        let v = n.value * q.scale;
        if v.abs() > q.max {
            self.error(
                at(n),
                format!(
                    "`{what}` is out of range: {:e} {}, beyond the largest magnitude the format accepts ({:e} {}, docs/robot-format.md)",
                    v, q.unit, q.max, q.unit
                ),
            );
            return None;
        }
        Some(v)
    }

    /// A required number: reports a missing key at `parent`.
    fn required(
        &mut self,
        n: &Option<Num>,
        what: &str,
        q: Quantity,
        parent: (u64, u64),
        context: &str,
    ) -> Option<f64> {
        match n {
            Some(n) => self.number(n, what, q),
            None => {
                self.error(
                    parent,
                    format!("{context} is missing the required key `{what}`"),
                );
                None
            }
        }
    }

    /// An optional number that must be >= 0 (or > 0 when `strict`).
    fn non_negative(
        &mut self,
        n: &Option<Num>,
        what: &str,
        q: Quantity,
        strict: bool,
    ) -> Option<f64> {
        let n = n.as_ref()?;
        let v = self.number(n, what, q)?;
        if v < 0.0 || (strict && v == 0.0) {
            let bound = if strict { "positive" } else { ">= 0" };
            self.error(
                at(n),
                format!("`{what}` must be {bound}, found {}", n.value),
            );
            return None;
        }
        Some(v)
    }

    fn vector3(&mut self, v: &Spanned<Vec<Num>>, what: &str, q: Quantity) -> Option<[f64; 3]> {
        if v.value.len() != 3 {
            self.error(
                at(v),
                format!("`{what}` must have 3 entries, found {}", v.value.len()),
            );
            return None;
        }
        let x = self.number(&v.value[0], what, q);
        let y = self.number(&v.value[1], what, q);
        let z = self.number(&v.value[2], what, q);
        Some([x?, y?, z?])
    }

    fn robot(&mut self, raw: RawRobot) -> Option<Robot> {
        let top = first_key(self.text);
        let name = match &raw.name {
            Some(n) if valid_name(&n.value) => Some(n.value.clone()),
            Some(n) => {
                self.error(
                    at(n),
                    format!(
                        "`name` must match [a-z][a-z0-9_]* without `__` or a trailing `_`, and not be a Rust keyword or std, core, alloc or main, found `{}`",
                        n.value
                    ),
                );
                None
            }
            None => {
                self.error(top, "the robot is missing the required key `name`");
                None
            }
        };
        let convention = match &raw.convention {
            Some(c) => Some(c.value),
            None => {
                self.error(
                    top,
                    "the robot is missing the required key `convention` (standard | modified)",
                );
                None
            }
        };
        let units = Units {
            length: match raw.units.as_ref().and_then(|u| u.length) {
                Some(LengthUnit::Mm) => 1e-3,
                _ => 1.0,
            },
            angle: match raw.units.as_ref().and_then(|u| u.angle) {
                Some(AngleUnit::Rad) => 1.0,
                _ => std::f64::consts::PI / 180.0,
            },
        };
        let gravity = match &raw.gravity {
            Some(g) => self.vector3(g, "gravity", SI_GRAVITY),
            None => Some([0.0, 0.0, -9.81]),
        };
        let joints = match &raw.joints {
            None => {
                self.error(top, "the robot is missing the required key `joints`");
                None
            }
            Some(js) if js.value.is_empty() => {
                let pos = key_line(self.text, js.referenced.line(), "joints");
                self.error(pos, "`joints` must list at least one joint");
                None
            }
            Some(js) if js.value.len() > MAX_JOINTS => {
                let pos = key_line(self.text, js.referenced.line(), "joints");
                self.error(
                    pos,
                    format!(
                        "`joints` lists {} joints; at most {MAX_JOINTS} are supported",
                        js.value.len()
                    ),
                );
                None
            }
            Some(js) => self.joints(&js.value, units),
        };
        let tool = match &raw.tool {
            Some(t) => self.dh(&t.value, at(t), "the tool row", units).map(Some),
            None => Some(None),
        };
        let payload = match &raw.payload {
            Some(p) => self.payload(p, units).map(Some),
            None => Some(None),
        };
        Some(Robot {
            name: name?,
            description: raw.description.unwrap_or_default(),
            convention: convention?,
            gravity: gravity?,
            joints: joints?,
            tool: tool?,
            payload: payload?,
        })
    }

    fn joints(&mut self, raw: &[Spanned<RawJoint>], units: Units) -> Option<Vec<Joint>> {
        let mut out = Vec::with_capacity(raw.len());
        let mut names: Vec<&str> = Vec::new();
        for (i, rj) in raw.iter().enumerate() {
            let pos = at(rj);
            let ctx = format!("joint {}", i + 1);
            if let Some(n) = &rj.value.name {
                if names.contains(&n.value.as_str()) {
                    self.error(at(n), format!("joint name `{}` is used twice", n.value));
                }
                if n.value.trim().is_empty() {
                    self.error(at(n), "a joint name must not be empty");
                }
                names.push(&n.value);
            } else {
                self.error(pos, format!("{ctx} is missing the required key `name`"));
            }
            if let Some(j) = self.joint(&rj.value, pos, &ctx, units) {
                out.push(j);
            }
        }
        (out.len() == raw.len()).then_some(out)
    }

    fn dh(&mut self, raw: &RawDh, pos: (u64, u64), ctx: &str, units: Units) -> Option<DhRow> {
        let alpha = self.required(&raw.alpha, "alpha", units.angle(), pos, ctx);
        let a = self.required(&raw.a, "a", units.length(), pos, ctx);
        let d = self.required(&raw.d, "d", units.length(), pos, ctx);
        let theta = self.required(&raw.theta, "theta", units.angle(), pos, ctx);
        Some(DhRow {
            alpha: alpha?,
            a: a?,
            d: d?,
            theta: theta?,
        })
    }

    fn joint(&mut self, rj: &RawJoint, pos: (u64, u64), ctx: &str, units: Units) -> Option<Joint> {
        let kind = rj.kind.unwrap_or(JointKind::Revolute);
        let var = units.variable(kind);
        let dh = self.dh(
            &RawDh {
                alpha: rj.alpha.clone(),
                a: rj.a.clone(),
                d: rj.d.clone(),
                theta: rj.theta.clone(),
            },
            pos,
            ctx,
            units,
        );
        let limits = match &rj.limits {
            Some(l) => self.limits(l, var, units, kind, ctx).map(Some),
            None => Some(None),
        };
        let home = match &rj.home {
            Some(h) => {
                let v = self.number(h, "home", var);
                if let (Some(v), Some(Some(l))) = (v, limits)
                    && (v < l.min || v > l.max)
                {
                    self.error(
                        at(h),
                        format!("`home` of {ctx} ({}) lies outside its limits", h.value),
                    );
                }
                v
            }
            None => {
                if let Some(Some(l)) = limits
                    && (0.0 < l.min || 0.0 > l.max)
                {
                    self.error(
                        pos,
                        format!("the default `home` 0 of {ctx} lies outside its limits"),
                    );
                }
                Some(0.0)
            }
        };
        let inertia = match &rj.inertia {
            Some(i) => self.inertia(i, units, ctx).map(Some),
            None => Some(None),
        };
        let actuator = match &rj.actuator {
            Some(a) => Some(Actuator {
                inertia: self
                    .non_negative(&a.inertia, "inertia", SI_ACTUATOR, false)
                    .unwrap_or(0.0),
                viscous: self
                    .non_negative(&a.viscous, "viscous", SI_ACTUATOR, false)
                    .unwrap_or(0.0),
                coulomb: self
                    .non_negative(&a.coulomb, "coulomb", SI_ACTUATOR, false)
                    .unwrap_or(0.0),
            }),
            None => Some(Actuator::default()),
        };
        Some(Joint {
            name: rj.name.as_ref()?.value.clone(),
            kind,
            dh: dh?,
            home: home?,
            limits: limits?,
            inertia: inertia?,
            actuator: actuator?,
        })
    }

    fn limits(
        &mut self,
        l: &Spanned<RawLimits>,
        var: Quantity,
        units: Units,
        kind: JointKind,
        ctx: &str,
    ) -> Option<Limits> {
        let pos = at(l);
        let min = self.required(
            &l.value.min,
            "min",
            var,
            pos,
            &format!("the limits of {ctx}"),
        );
        let max = self.required(
            &l.value.max,
            "max",
            var,
            pos,
            &format!("the limits of {ctx}"),
        );
        let velocity = self.non_negative(&l.value.velocity, "velocity", units.velocity(kind), true);
        let effort = self.non_negative(&l.value.effort, "effort", SI_EFFORT, true);
        let (min, max) = (min?, max?);
        if min >= max {
            let at_min = at(l.value.min.as_ref().expect("min was read"));
            self.error(at_min, format!("the limits of {ctx} need min < max"));
            return None;
        }
        let failed = |v: &Option<Num>| {
            v.as_ref().is_some()
                && !v
                    .as_ref()
                    .is_some_and(|n| n.value > 0.0 && n.value.is_finite())
        };
        if failed(&l.value.velocity) || failed(&l.value.effort) {
            return None;
        }
        Some(Limits {
            min,
            max,
            velocity,
            effort,
        })
    }

    fn inertia(&mut self, i: &Spanned<RawInertia>, units: Units, ctx: &str) -> Option<Inertia> {
        let pos = at(i);
        let ictx = format!("the inertia of {ctx}");
        let mass = match &i.value.mass {
            Some(m) => {
                let v = self.number(m, "mass", SI_MASS);
                if v.is_some_and(|v| v < 0.0) {
                    self.error(at(m), format!("`mass` must be >= 0, found {}", m.value));
                    None
                } else {
                    v
                }
            }
            None => {
                self.error(pos, format!("{ictx} is missing the required key `mass`"));
                None
            }
        };
        let com = match &i.value.com {
            Some(c) => self.vector3(c, "com", units.length()),
            None => {
                self.error(pos, format!("{ictx} is missing the required key `com`"));
                None
            }
        };
        let tensor = match &i.value.tensor {
            Some(t) => self.tensor(t, &ictx),
            None => {
                self.error(pos, format!("{ictx} is missing the required key `tensor`"));
                None
            }
        };
        let (mass, com, tensor) = (mass?, com?, tensor?);
        if mass == 0.0 && tensor.iter().flatten().any(|&x| x != 0.0) {
            self.warning(pos, format!("{ictx} has zero mass but a non-zero tensor"));
        }
        Some(Inertia { mass, com, tensor })
    }

    fn tensor(&mut self, t: &Spanned<RawTensor>, ctx: &str) -> Option<[[f64; 3]; 3]> {
        let pos = at(t);
        let tctx = format!("the tensor of {ctx}");
        let xx = self.required(&t.value.xx, "xx", SI_TENSOR, pos, &tctx);
        let yy = self.required(&t.value.yy, "yy", SI_TENSOR, pos, &tctx);
        let zz = self.required(&t.value.zz, "zz", SI_TENSOR, pos, &tctx);
        // Products of inertia default to 0 (as in URDF's common use).
        let mut off = |n: &Option<Num>, w: &str| match n {
            Some(n) => self.number(n, w, SI_TENSOR),
            None => Some(0.0),
        };
        let xy = off(&t.value.xy, "xy");
        let xz = off(&t.value.xz, "xz");
        let yz = off(&t.value.yz, "yz");
        let m = [[xx?, xy?, xz?], [xy?, yy?, yz?], [xz?, yz?, zz?]];
        // On the tensor scaled to entries of at most 1 (no square overflows
        // or underflows in the eigenvalue computation), then scaled back.
        let size = m.iter().flatten().fold(0.0f64, |a, &x| a.max(x.abs()));
        let unit = if size > 0.0 { size } else { 1.0 };
        let eig = symmetric_eigenvalues(&m.map(|r| r.map(|x| x / unit))).map(|e| e * unit);
        let scale = eig
            .iter()
            .fold(0.0f64, |a, &e| a.max(e.abs()))
            .max(f64::MIN_POSITIVE);
        if eig[0] < -1e-9 * scale {
            self.error(
                pos,
                format!(
                    "{tctx} is not positive semi-definite (smallest principal moment {:.6e})",
                    eig[0]
                ),
            );
            return None;
        }
        // Principal moments must satisfy the triangle inequality for a real body.
        if eig[0] + eig[1] < eig[2] - 1e-9 * scale {
            self.warning(
                pos,
                format!(
                    "{tctx} breaks the triangle inequality (principal moments {:.4e}, {:.4e}, {:.4e}): no rigid body has it",
                    eig[0], eig[1], eig[2]
                ),
            );
        }
        Some(m)
    }

    fn payload(&mut self, p: &Spanned<RawPayload>, units: Units) -> Option<Payload> {
        let pos = at(p);
        let rated_mass = match &p.value.rated_mass {
            Some(m) => self.non_negative(&Some(m.clone()), "rated_mass", SI_MASS, false),
            None => {
                self.error(pos, "the payload is missing the required key `rated_mass`");
                None
            }
        };
        let com = match &p.value.com {
            Some(c) => self.vector3(c, "com", units.length()),
            None => Some([0.0; 3]),
        };
        Some(Payload {
            rated_mass: rated_mass?,
            com: com?,
        })
    }
}

fn valid_name(name: &str) -> bool {
    const KEYWORDS: &[&str] = &[
        "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum",
        "extern", "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod",
        "move", "mut", "pub", "ref", "return", "self", "static", "struct", "super", "trait",
        "true", "type", "unsafe", "use", "where", "while", "abstract", "become", "box", "do",
        "final", "macro", "override", "priv", "try", "typeof", "unsized", "virtual", "yield",
    ];
    // Crate names a module of this name would shadow where it is declared.
    const RESERVED: &[&str] = &["std", "core", "alloc", "main"];
    let mut chars = name.chars();
    matches!(chars.next(), Some('a'..='z'))
        && chars.all(|c| matches!(c, 'a'..='z' | '0'..='9' | '_'))
        && !KEYWORDS.contains(&name)
        && !RESERVED.contains(&name)
        // `a__b` and `a_b_` would share `a_b`'s type name `AB`.
        && !name.contains("__")
        && !name.ends_with('_')
}

/// Eigenvalues of a symmetric 3x3 matrix, ascending (nalgebra's symmetric
/// eigendecomposition, which scales the matrix first: entries near the top
/// of the f64 range do not overflow).
pub fn symmetric_eigenvalues(m: &[[f64; 3]; 3]) -> [f64; 3] {
    let matrix = nalgebra::Matrix3::from_fn(|r, c| m[r][c]);
    let mut e: [f64; 3] = nalgebra::SymmetricEigen::new(matrix).eigenvalues.into();
    e.sort_by(f64::total_cmp);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    const VALID: &str = "name: two
convention: standard
units: {length: m, angle: deg}
joints:
  - name: j1
    alpha: 0
    a: 1
    d: 0
    theta: 0
    limits: {min: -90, max: 90}
    inertia:
      mass: 1
      com: [0.5, 0, 0]
      tensor: {xx: 0.01, yy: 0.02, zz: 0.02, xy: 0, xz: 0, yz: 0}
  - name: j2
    type: prismatic
    alpha: 90
    a: 0
    d: 100
    theta: 0
";

    #[test]
    fn valid_file_converts_to_si() {
        let l = parse("t.yaml", VALID).expect("valid");
        let r = &l.robot;
        assert_eq!(r.dof(), 2);
        assert!((r.joints[0].limits.unwrap().max - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(r.joints[1].kind, JointKind::Prismatic);
        assert!((r.joints[1].dh.alpha - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(r.gravity, [0.0, 0.0, -9.81]);
        assert_eq!(r.type_name(), "Two");
    }

    #[test]
    fn several_semantic_errors_are_reported_together() {
        let bad = VALID
            .replace("mass: 1", "mass: -1")
            .replace("max: 90", "max: -100");
        let e = parse("t.yaml", &bad).unwrap_err();
        let lines: Vec<u64> = e.errors().map(|d| d.line).collect();
        assert_eq!(lines, vec![10, 12], "{e}");
    }

    #[test]
    fn text_that_is_not_utf8_is_rejected_at_its_first_bad_byte() {
        let mut bytes = VALID.as_bytes().to_vec();
        // Line 5 is `  - name: j1`; a bad byte after `j`.
        let at = VALID.find("j1").expect("j1") + 1;
        bytes.insert(at, 0xff);
        let e = parse_bytes("t.yaml", &bytes).unwrap_err();
        let d = &e.diagnostics[0];
        assert_eq!((d.line, d.column), (5, 12), "{e}");
        assert!(d.message.contains("0xff"), "{e}");
        assert!(e.to_string().contains("t.yaml:5:12"), "{e}");
    }

    #[test]
    fn cr_and_crlf_line_breaks_keep_positions_and_snippets() {
        let bad = VALID.replace("mass: 1", "mass: -1");
        for ending in ["\r", "\r\n"] {
            let text = bad.replace('\n', ending);
            let e = parse("t.yaml", &text).unwrap_err();
            let rendered = e.to_string();
            let line = 1 + bad[..bad.find("mass: -1").expect("mass")]
                .matches('\n')
                .count();
            assert!(
                rendered.contains(&format!("t.yaml:{line}:13")),
                "{ending:?}: {rendered}"
            );
            assert!(
                rendered.contains("mass: -1"),
                "{ending:?}: no snippet in {rendered}"
            );
        }
    }

    #[test]
    fn numbers_beyond_the_bounds_are_rejected_where_they_stand() {
        for (from, to) in [
            ("d: 100", "d: 1e200"),
            ("a: 1\n", "a: 2e6\n"),
            ("xy: 0,", "xy: 1e155,"),
            ("mass: 1", "mass: 1e7"),
            ("com: [0.5, 0, 0]", "com: [0.5, 1e200, 0]"),
        ] {
            let text = VALID.replace(from, to);
            assert_ne!(text, VALID, "{from}");
            let line = 1 + text[..text.find(to).expect("replaced")]
                .matches('\n')
                .count() as u64;
            let e = parse("t.yaml", &text).unwrap_err();
            let d = e.errors().next().expect("an error");
            assert_eq!(d.line, line, "{to}: {e}");
            assert!(d.message.contains("out of range"), "{to}: {e}");
        }
        // Within the bounds: a 1 km link and a 1e6 kg body are accepted.
        let text = VALID
            .replace("a: 1\n", "a: 1000\n")
            .replace("mass: 1", "mass: 1e6");
        parse("t.yaml", &text).expect("within the bounds");
    }

    #[test]
    fn a_value_of_the_wrong_kind_is_named_in_the_format_s_words() {
        let text = VALID
            .replace(
                "units: {length: m, angle: deg}",
                "units: &u {length: m, angle: deg}",
            )
            .replace("joints:\n", "joints: *u\nold:\n");
        let e = parse("t.yaml", &text).unwrap_err();
        let m = &e.errors().next().expect("an error").message;
        assert!(m.starts_with("expected a list here"), "{e}");
        assert!(m.contains("the alias `*u`"), "{e}");
    }

    #[test]
    fn a_number_too_large_for_f64_says_so() {
        let text = VALID.replace("d: 100", "d: 1e309");
        let e = parse("t.yaml", &text).unwrap_err();
        assert!(
            e.to_string().contains("too large for a 64-bit float"),
            "{e}"
        );
        let long = format!("d: {}", "9".repeat(10_000));
        let e = parse("t.yaml", &VALID.replace("d: 100", &long)).unwrap_err();
        assert!(e.to_string().contains("10000 characters"), "{e}");
    }

    #[test]
    fn eigenvalues_match_a_diagonal_rotation() {
        // A diagonal tensor diag(1, 2, 3) rotated by 30 degrees about z.
        let (s, c) = (0.5f64, 3f64.sqrt() / 2.0);
        let m = [
            [c * c * 1.0 + s * s * 2.0, c * s * (1.0 - 2.0), 0.0],
            [c * s * (1.0 - 2.0), s * s * 1.0 + c * c * 2.0, 0.0],
            [0.0, 0.0, 3.0],
        ];
        let e = symmetric_eigenvalues(&m);
        for (got, want) in e.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{e:?}");
        }
    }

    #[test]
    fn names_follow_the_rule() {
        assert!(valid_name("ur5"));
        assert!(!valid_name("2bad"));
        assert!(!valid_name("Bad"));
        assert!(!valid_name("fn"));
        for reserved in ["std", "core", "alloc", "main", "a__b", "arm_"] {
            assert!(!valid_name(reserved), "{reserved}");
        }
        assert!(valid_name("a_b") && valid_name("std_arm"));
        assert_eq!(type_name("my_arm_2"), "MyArm2");
    }
}
