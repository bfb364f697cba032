//! Render: a derived [`Model`] written as the Rust module of one robot, its
//! constants, then one function per derived quantity, each with a doc comment
//! giving its operation counts. Nothing is derived here.

use proc_macro2::TokenStream;
use quote::quote;

use crate::derivatives::Derivatives;
use crate::description::{Convention, JointKind, Robot};
use crate::emit::{self, EmitOptions, FunctionStats};
use crate::ik::Family;
use crate::model::{DynamicsModel, Model};
use crate::sym::{Graph, Id};

/// The emitted text of a robot, and what it contains.
#[derive(Clone, Debug)]
pub struct Module {
    /// Formatted Rust source: the items of one module.
    pub source: String,
    /// FNV-1a 64 of the description's text (the module's `SOURCE_HASH`).
    pub source_hash: u64,
    /// One entry per emitted function.
    pub functions: Vec<FunctionStats>,
    /// The closed-form IK family (the module has `ik`), or why there is none.
    pub ik: Result<Family, String>,
    /// Why the module has no dynamics functions, if it has none.
    pub dynamics_missing: Option<String>,
    /// The base parameters, one readable line each (`None`: no dynamics).
    pub base_params: Option<Vec<String>>,
    /// The operation counts of the inverse dynamics' derivatives by each
    /// mode, and the mode kept (`None`: no dynamics).
    pub derivative_costs: Option<crate::derivatives::Costs>,
}

impl Module {
    /// Whether the module has `ik`, every closed-form branch.
    pub fn has_closed_form_ik(&self) -> bool {
        self.ik
            .as_ref()
            .is_ok_and(|f| !matches!(f, Family::FreeJoint { .. }))
    }

    /// The free joint of a seven-joint arm whose module has `ik_free`.
    pub fn free_joint(&self) -> Option<usize> {
        match self.ik {
            Ok(Family::FreeJoint { free, .. }) => Some(free),
            _ => None,
        }
    }

    /// Whether the module has the dynamics functions.
    pub fn has_dynamics(&self) -> bool {
        self.dynamics_missing.is_none()
    }
}

/// Where the description came from, for the header.
#[derive(Clone, Copy, Debug)]
pub struct Origin<'a> {
    /// The file name as the user gave it.
    pub label: &'a str,
    /// The file's text (hashed into the header).
    pub text: &'a str,
}

/// Writes `model` as a module.
pub fn render(model: &Model, origin: Origin<'_>, opts: EmitOptions) -> Module {
    let (g, robot, kin) = (&model.graph, &model.robot, &model.kinematics);
    let mut functions = Vec::new();
    let source_hash = emit::fnv1a64(origin.text);
    let hash = proc_macro2::Literal::u64_unsuffixed(source_hash);
    let mut items = vec![
        constants(robot),
        quote! {
            /// FNV-1a 64 hash of the description this module was generated from.
            pub const SOURCE_HASH: u64 = #hash;
        },
        kernel_items(opts),
    ];
    let n = robot.dof();
    let tool = kin.tool.entries();
    let frames: Vec<Id> = kin.link_frames.iter().flat_map(|f| f.entries()).collect();
    let jac: Vec<Id> = kin.jacobian.iter().flatten().copied().collect();
    let tool_and_jac: Vec<Id> = tool.iter().chain(&jac).copied().collect();
    let jac_shape = matrix_shape(n);
    let q = quote!(q: &[f64; DOF]);
    let kinematic = [
        Function {
            name: "fk",
            doc: "Forward kinematics: the base-to-tool pose, row-major 4x4 homogeneous matrix.",
            args: q.clone(),
            ret: quote!([[f64; 4]; 4]),
            outputs: &tool,
            shape: &|o: &[TokenStream]| pose(o),
            heavy: false,
        },
        Function {
            name: "link_frames",
            doc: "Every link frame: element i is the base-to-frame-i pose (row-major 4x4).",
            args: q.clone(),
            ret: quote!([[[f64; 4]; 4]; DOF]),
            outputs: &frames,
            shape: &|o: &[TokenStream]| {
                let poses = o.chunks(12).map(pose);
                quote!([#(#poses),*])
            },
            heavy: false,
        },
        Function {
            name: "jacobian",
            doc: "Geometric Jacobian (6 x DOF) of the tool origin in the base frame; rows vx vy vz wx wy wz.",
            args: q.clone(),
            ret: quote!([[f64; DOF]; 6]),
            outputs: &jac,
            shape: &jac_shape,
            heavy: false,
        },
        Function {
            name: "fk_jacobian",
            doc: "`fk` and `jacobian` together, sharing their terms (cheaper than the two calls).",
            args: q,
            ret: quote!(([[f64; 4]; 4], [[f64; DOF]; 6])),
            outputs: &tool_and_jac,
            shape: &|o: &[TokenStream]| {
                let (p, j) = (pose(&o[..12]), jac_shape(&o[12..]));
                quote!((#p, #j))
            },
            heavy: false,
        },
    ];
    for f in kinematic {
        items.push(function(g, &mut functions, opts, &f));
    }
    items.push(ik_numeric_items());
    if let Ok((family, solver)) = &model.ik {
        items.push(ik_closed_form_items(family, solver));
    }
    let mut base_params = None;
    if let Ok(dynamics) = &model.dynamics {
        let names = dynamics.base.describe();
        items.extend(dynamics_items(
            g,
            robot,
            dynamics,
            &names,
            &mut functions,
            opts,
        ));
        base_params = Some(names);
    }

    let header = format!(
        "// @generated by dhgen {} from `{}` (FNV-1a 64 of the file: {:016x}).\n\
         // Robot `{}`: {} joints, {} DH. Do not edit: regenerate instead.\n\
         // SI units throughout; poses are row-major 4x4 homogeneous matrices.\n\n",
        env!("CARGO_PKG_VERSION"),
        origin.label,
        source_hash,
        robot.name,
        robot.dof(),
        match robot.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        },
    );
    let mut source = header + &emit::format_items(quote!(#(#items)*));
    if opts.standalone {
        source += &standalone_kernels();
    }
    Module {
        source,
        source_hash,
        functions,
        ik: model
            .ik
            .as_ref()
            .map(|(f, _)| f.clone())
            .map_err(Clone::clone),
        dynamics_missing: model.dynamics.as_ref().err().cloned(),
        base_params,
        derivative_costs: model
            .dynamics
            .as_ref()
            .ok()
            .and_then(|d| d.derivatives.costs),
    }
}

/// How the module reaches the kernels (`dhgen-kernels`), and its maths
/// library for them: `f64`'s methods, or `libm` with `no_std`.
fn kernel_items(opts: EmitOptions) -> TokenStream {
    let reach = if opts.standalone {
        // The source itself follows the formatted items (see `standalone_kernels`).
        quote!()
    } else {
        quote!(
            use dhgen_kernels as kernels;
        )
    };
    let [sqrt, sin, cos, atan2, sin_cos] = if opts.no_std {
        [
            quote!(libm::sqrt(x)),
            quote!(libm::sin(x)),
            quote!(libm::cos(x)),
            quote!(libm::atan2(y, x)),
            quote!(libm::sincos(x)),
        ]
    } else {
        [
            quote!(x.sqrt()),
            quote!(x.sin()),
            quote!(x.cos()),
            quote!(y.atan2(x)),
            quote!(x.sin_cos()),
        ]
    };
    let batch = if opts.library_trig {
        quote!()
    } else {
        quote! {
            /// The batched sine and cosine of the kernels (`dhgen_kernels::sin_cos`).
            // Inlined in optimised builds (a call passes the arrays through
            // memory); not in debug builds, where the inlined scope, under the
            // thousands of nested `let` scopes of a large function, overflows
            // LLVM's DWARF writer.
            #[cfg_attr(debug_assertions, inline)]
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn sin_cos_joints<const K: usize>(x: [f64; K]) -> ([f64; K], [f64; K]) {
                kernels::sin_cos::sin_cos_joints::<PlatformMath, K>(x)
            }
        }
    };
    quote! {
        #reach
        #batch
        /// The maths library this module's kernels call.
        #[derive(Clone, Copy, Debug)]
        struct PlatformMath;
        impl kernels::math::Math for PlatformMath {
            #[inline(always)]
            fn sqrt(x: f64) -> f64 { #sqrt }
            #[inline(always)]
            fn sin(x: f64) -> f64 { #sin }
            #[inline(always)]
            fn cos(x: f64) -> f64 { #cos }
            #[inline(always)]
            fn atan2(y: f64, x: f64) -> f64 { #atan2 }
            #[inline(always)]
            fn sin_cos(x: f64) -> (f64, f64) { #sin_cos }
        }
    }
}

/// The kernels' source, verbatim from `dhgen_kernels::SOURCES`, as the
/// module's private `mod kernels` (standalone emission).
fn standalone_kernels() -> String {
    let mut out = format!(
        "\n/// dhgen-kernels {}, carried in this module (standalone emission).\n\
         #[allow(dead_code, unused_imports, clippy::all)]\nmod kernels {{\n",
        env!("CARGO_PKG_VERSION")
    );
    for (name, text) in dhgen_kernels::SOURCES {
        out += &format!("pub mod {name} {{\n{text}}}\n");
    }
    out + "}\n"
}

/// The numeric IK entry point: the kernels' solver on this robot's
/// generated fk and jacobian.
fn ik_numeric_items() -> TokenStream {
    quote! {
        pub use kernels::numeric_ik::{IkError, IK_MAX_ITERATIONS, IK_MAX_TRANSLATION, IK_MAX_WINDOWS, IK_RESTARTS, IK_TOLERANCE};
        /// Numeric inverse kinematics on this robot's generated `fk` and
        /// `jacobian` from `seed` (Levenberg-Marquardt with restarts; see
        /// `dhgen_kernels::numeric_ik::ik_solve` for the method, the
        /// iteration cap and the tolerance); the solution lies within `LIMITS`.
        #[doc = ""]
        #[doc = #IK_NON_FINITE]
        pub fn ik_numeric(target: &[[f64; 4]; 4], seed: &[f64; DOF]) -> Result<[f64; DOF], IkError> {
            kernels::numeric_ik::ik_solve::<PlatformMath, DOF>(fk, jacobian, &LIMITS, target, seed)
        }
    }
}

/// The closed-form solver of the robot's family, with this robot's table.
fn ik_closed_form_items(family: &Family, solver: &crate::ik::Solver) -> TokenStream {
    let method = family.describe();
    let specific = match solver {
        crate::ik::Solver::Free(t) => free_joint_items(t),
        crate::ik::Solver::General(t) => general_items(t),
        crate::ik::Solver::Calibrated(nominal, general) => {
            let (table, call, kernel) = solver_table(nominal);
            let (general_table, general_arg, fallback) = match general {
                Some(g) => (
                    general_table_item(g),
                    quote!(Some(&IK_GENERAL_TABLE)),
                    " Where that set is in doubt (the nominal closed form near a singular configuration of its structure, or a branch lost), the general solver on the real table adds every real solution (`IK_GENERAL_TABLE`).",
                ),
                None => (quote!(), quote!(None), ""),
            };
            let nudge = nominal.calibrated_nudge();
            let nudge_doc = if nudge {
                " There the nominal closed form at nudged targets (`kernels::calibrated::IK_CALIBRATED_NUDGE`) adds the branches the real arm has far from the nominal ones (near an alignment of the nominal structure)."
            } else {
                ""
            };
            let doc = format!(
                " The closed form of the nominal structure this calibrated table lies near (see `{kernel}`): every branch, to about the calibration offsets."
            );
            quote! {
                #table
                #[doc = #doc]
                #[doc = ""]
                #[doc = #IK_NON_FINITE]
                #[must_use]
                pub fn ik_nominal(target: &[[f64; 4]; 4]) -> IkSolutionSet<DOF> {
                    #call
                }
                #general_table
                /// Closed-form inverse kinematics of this calibrated arm: every branch of
                /// `ik_nominal` polished by Newton's method on `fk` and `fk_jacobian` (see
                /// `dhgen_kernels::calibrated::ik_calibrated`); a branch that does not converge
                /// is dropped.
                #[doc = #fallback]
                #[doc = #nudge_doc]
                #[doc = ""]
                #[doc = #IK_NON_FINITE]
                #[must_use]
                pub fn ik(target: &[[f64; 4]; 4]) -> IkSolutions {
                    kernels::calibrated::ik_calibrated::<PlatformMath, { kernels::solutions::MAX_IK_SOLUTIONS }, MAX_IK_SOLUTIONS>(
                        fk, fk_jacobian, &LIMITS, &PRISMATIC, ik_nominal, #general_arg, #nudge, target,
                    )
                }
            }
        }
        other => {
            let (table, call, kernel) = solver_table(other);
            let doc = match other {
                crate::ik::Solver::FiveJoint(_) => format!(
                    " Closed-form inverse kinematics of a five-joint arm whose axes 4 and 5 meet: every configuration reaching the target (see `{kernel}`); a target the arm cannot reach has no solution."
                ),
                crate::ik::Solver::PositionRoll(_) => format!(
                    " Closed-form inverse kinematics of a four-joint arm with its tool origin on axis 4: every configuration reaching the target (see `{kernel}`); a target whose rotation the arm cannot reach has no solution."
                ),
                crate::ik::Solver::TwoJoint(_) => format!(
                    " Closed-form position inverse kinematics of a two-joint chain: every configuration that puts the tool origin at the target's translation (see `{kernel}`); a translation off the surface the tool origin reaches has no solution, and the target's rotation is not used."
                ),
                crate::ik::Solver::Positioning(_) => format!(
                    " Closed-form position inverse kinematics: every configuration that puts the tool origin at the target's translation (see `{kernel}`); the target's rotation is not used."
                ),
                _ => format!(" Closed-form inverse kinematics: every branch (see `{kernel}`)."),
            };
            quote! {
                #table
                #[doc = #doc]
                #[doc = ""]
                #[doc = #IK_NON_FINITE]
                #[must_use]
                pub fn ik(target: &[[f64; 4]; 4]) -> IkSolutions {
                    #call
                }
            }
        }
    };
    let capacity = proc_macro2::Literal::usize_unsuffixed(match solver {
        crate::ik::Solver::General(_) | crate::ik::Solver::Calibrated(_, Some(_)) => {
            dhgen_kernels::raghavan_roth::IK_GENERAL_SOLUTIONS
        }
        _ => dhgen_kernels::MAX_IK_SOLUTIONS,
    });
    quote! {
        pub use kernels::solutions::{IkBranch, IkSolutionSet};
        /// Most solutions a closed-form query for this robot returns.
        pub const MAX_IK_SOLUTIONS: usize = #capacity;
        /// The solutions of a closed-form query for this robot.
        pub type IkSolutions = IkSolutionSet<DOF, MAX_IK_SOLUTIONS>;
        /// The structure dhgen found in this robot's table and the method its
        /// closed form uses (what `dhgen check` prints).
        pub const IK_METHOD: &str = #method;
        #specific
    }
}

fn literals(v: &[f64]) -> Vec<TokenStream> {
    v.iter().map(|&x| emit::literal(x)).collect()
}

/// Rows of numbers as nested array literals.
fn rows<const N: usize>(v: &[[f64; N]]) -> TokenStream {
    let rows = v.iter().map(|r| {
        let r = literals(r);
        quote!([#(#r),*])
    });
    quote!([#(#rows),*])
}

/// A six-joint (or planar) solver's table constant, the kernel call on
/// `target`, and the kernel's path.
fn solver_table(solver: &crate::ik::Solver) -> (TokenStream, TokenStream, &'static str) {
    let allow = emit::allow_attrs();
    match solver {
        crate::ik::Solver::Ur(t) => {
            let (theta, d) = (literals(&t.theta), literals(&t.d));
            let (base_inv, tool_inv) = (rows(&t.base_inv), rows(&t.tool_inv));
            let [a2, a3, s1, s4, s5, slack] =
                [t.a2, t.a3, t.s1, t.s4, t.s5, t.slack].map(emit::literal);
            (
                quote! {
                    pub use kernels::tables::IkUrTable;
                    /// This robot's constants for the closed-form solver.
                    #allow
                    pub const IK_TABLE: IkUrTable = IkUrTable {
                        theta: [#(#theta),*], d: [#(#d),*], a2: #a2, a3: #a3, s1: #s1, s4: #s4, s5: #s5,
                        base_inv: #base_inv, tool_inv: #tool_inv, slack: #slack,
                    };
                },
                quote!(kernels::ur::ik_ur::<PlatformMath, DOF>(
                    &IK_TABLE, &LIMITS, target
                )),
                "dhgen_kernels::ur::ik_ur",
            )
        }
        crate::ik::Solver::Wrist(t) => {
            let (theta, d, sg) = (literals(&t.theta), literals(&t.d), literals(&t.s));
            let (base_inv, tool_inv) = (rows(&t.base_inv), rows(&t.tool_inv));
            let [a1, a2, a3] = [t.a1, t.a2, t.a3].map(emit::literal);
            let prismatic3 = t.prismatic3;
            (
                quote! {
                    pub use kernels::tables::IkWristTable;
                    /// This robot's constants for the closed-form solver.
                    #allow
                    pub const IK_WRIST_TABLE: IkWristTable = IkWristTable {
                        theta: [#(#theta),*], d: [#(#d),*], a1: #a1, a2: #a2, a3: #a3, prismatic3: #prismatic3, s: [#(#sg),*],
                        base_inv: #base_inv, tool_inv: #tool_inv,
                    };
                },
                quote!(kernels::wrist::ik_wrist::<PlatformMath>(
                    &IK_WRIST_TABLE,
                    &LIMITS,
                    target
                )),
                "dhgen_kernels::wrist::ik_wrist",
            )
        }
        crate::ik::Solver::Planar(t) => {
            let (theta, a, tool) = (literals(&t.theta), literals(&t.a), literals(&t.tool));
            (
                quote! {
                    pub use kernels::tables::IkPlanarTable;
                    /// This robot's constants for the closed-form solver.
                    #allow
                    pub const IK_PLANAR_TABLE: IkPlanarTable = IkPlanarTable { theta: [#(#theta),*], a: [#(#a),*], tool: [#(#tool),*] };
                },
                quote!(kernels::planar::ik_planar::<PlatformMath, DOF>(
                    &IK_PLANAR_TABLE,
                    &LIMITS,
                    fk,
                    target
                )),
                "dhgen_kernels::planar::ik_planar",
            )
        }
        crate::ik::Solver::Pieper(t) => pieper_table(
            t,
            quote!(IK_PIEPER_TABLE),
            " This robot's constants for the closed-form solver: its chain in product-of-exponentials form at q = 0.",
            quote!(kernels::pieper::ik_pieper),
            "dhgen_kernels::pieper::ik_pieper",
        ),
        crate::ik::Solver::Parallel(t) => {
            let (chain, decoupled) = (chain_literal(&t.chain), t.decoupled);
            (
                quote! {
                    pub use kernels::tables::{IkChain, IkParallelTable};
                    /// This robot's constants for the closed-form solver: its chain in
                    /// product-of-exponentials form at q = 0.
                    #allow
                    pub const IK_PARALLEL_TABLE: IkParallelTable = IkParallelTable {
                        chain: #chain, decoupled: #decoupled,
                    };
                },
                quote!(kernels::three_parallel::ik_three_parallel::<PlatformMath>(
                    &IK_PARALLEL_TABLE,
                    &LIMITS,
                    target
                )),
                "dhgen_kernels::three_parallel::ik_three_parallel",
            )
        }
        crate::ik::Solver::TwoJoint(t) => {
            let (h, p, normal) = (rows(&t.h), rows(&t.p), rows(&t.normal));
            let [p1, p2] = t.prismatic;
            let size = emit::literal(t.size);
            (
                quote! {
                    pub use kernels::tables::IkTwoTable;
                    /// This robot's constants for the two-joint position solver: its
                    /// chain in product-of-exponentials form at q = 0.
                    #allow
                    pub const IK_TWO_TABLE: IkTwoTable = IkTwoTable {
                        h: #h, p: #p, prismatic: [#p1, #p2], normal: #normal, size: #size,
                    };
                },
                quote!(kernels::two_joint::ik_two_joint::<PlatformMath>(
                    &IK_TWO_TABLE,
                    &LIMITS,
                    target
                )),
                "dhgen_kernels::two_joint::ik_two_joint",
            )
        }
        crate::ik::Solver::Positioning(t) => pieper_table(
            t,
            quote!(IK_POSITION_TABLE),
            " This robot's constants for the position solver: its chain in product-of-exponentials form at q = 0, padded with three virtual axes meeting at the tool origin.",
            quote!(kernels::pieper::ik_pieper_position),
            "dhgen_kernels::pieper::ik_pieper_position",
        ),
        crate::ik::Solver::PositionRoll(t) => pieper_table(
            t,
            quote!(IK_POSITION_TABLE),
            " This robot's constants for the position-and-roll solver: its chain in product-of-exponentials form at q = 0, padded with two virtual axes meeting axis 4 at the tool origin.",
            quote!(kernels::pieper::ik_pieper_position_roll),
            "dhgen_kernels::pieper::ik_pieper_position_roll",
        ),
        crate::ik::Solver::FiveJoint(t) => pieper_table(
            t,
            quote!(IK_PIEPER_TABLE),
            " This robot's constants for the closed-form solver: its chain in product-of-exponentials form at q = 0, padded with a virtual sixth axis where axes 4 and 5 meet.",
            quote!(kernels::pieper::ik_pieper_five),
            "dhgen_kernels::pieper::ik_pieper_five",
        ),
        // Not nested: `derive` wraps only the structured six-joint solvers.
        crate::ik::Solver::Free(_)
        | crate::ik::Solver::Calibrated(..)
        | crate::ik::Solver::General(_) => (quote!(), quote!(IkSolutionSet::empty()), ""),
    }
}

/// A Pieper table constant named `name` and the call of `kernel` on it.
fn pieper_table(
    t: &crate::ik::IkPieperTable,
    name: TokenStream,
    doc: &str,
    kernel: TokenStream,
    kernel_name: &'static str,
) -> (TokenStream, TokenStream, &'static str) {
    let allow = emit::allow_attrs();
    let chain = chain_literal(&t.chain);
    let position = syn::Ident::new(&format!("{:?}", t.position), proc_macro2::Span::call_site());
    (
        quote! {
            pub use kernels::tables::{IkChain, IkPieperTable, IkPosition};
            #[doc = #doc]
            #allow
            pub const #name: IkPieperTable = IkPieperTable {
                chain: #chain, position: IkPosition::#position,
            };
        },
        quote!(#kernel::<PlatformMath>(&#name, &LIMITS, target)),
        kernel_name,
    )
}

/// An `IkChain` literal.
fn chain_literal(c: &crate::ik::IkChain) -> TokenStream {
    chain_literal_named(c, quote!(IkChain))
}

/// An `IkChain` literal with the type spelt `name`.
fn chain_literal_named(c: &crate::ik::IkChain, name: TokenStream) -> TokenStream {
    let (h, p, r6t) = (rows(&c.h), rows(&c.p), rows(&c.r6t));
    let (reversed, slack) = (c.reversed, emit::literal(c.slack));
    quote!(#name { h: #h, p: #p, r6t: #r6t, reversed: #reversed, slack: #slack })
}

/// The `IK_GENERAL_TABLE` constant (its types spelt by their paths, so that
/// it sits beside any other table's imports).
fn general_table_item(t: &crate::ik::IkGeneralTable) -> TokenStream {
    let allow = emit::allow_attrs();
    let chain = chain_literal_named(&t.chain, quote!(kernels::tables::IkChain));
    let left = rows(&t.left);
    let length = emit::literal(t.length);
    let hidden = proc_macro2::Literal::usize_unsuffixed(t.hidden);
    let multiply_last = t.multiply_last;
    let even = t.even;
    let mirror = match &t.mirror {
        Some(m) => {
            let m = rows(m);
            quote!(Some(#m))
        }
        None => quote!(None),
    };
    quote! {
        /// This robot's constants for the general solver: its chain in
        /// product-of-exponentials form at q = 0 (lengths in units of
        /// `length`) and the left side of Raghavan and Roth's equations.
        #allow
        pub const IK_GENERAL_TABLE: kernels::tables::IkGeneralTable = kernels::tables::IkGeneralTable {
            chain: #chain, length: #length, hidden: #hidden, multiply_last: #multiply_last,
            even: #even, mirror: #mirror, left: #left,
        };
    }
}

/// The table, `ik_unpolished` and `ik` of a general six-joint arm.
fn general_items(t: &crate::ik::IkGeneralTable) -> TokenStream {
    let table = general_table_item(t);
    quote! {
        pub use kernels::tables::{IkChain, IkGeneralTable};
        #table
        /// Every real solution of the elimination, to about 1e-10 (see
        /// `dhgen_kernels::raghavan_roth::ik_general`), before the polish: up
        /// to `IK_GENERAL_CANDIDATES`, near-repeats of one solution included.
        #[doc = ""]
        #[doc = #IK_NON_FINITE]
        #[must_use]
        pub fn ik_unpolished(
            target: &[[f64; 4]; 4],
        ) -> IkSolutionSet<DOF, { kernels::raghavan_roth::IK_GENERAL_CANDIDATES }> {
            kernels::raghavan_roth::ik_general::<PlatformMath>(&IK_GENERAL_TABLE, &LIMITS, target)
        }
        /// Inverse kinematics of this general six-joint arm: every real
        /// solution (up to 16) of `ik_unpolished`, polished by Newton's method
        /// on `fk` and `fk_jacobian` (see `dhgen_kernels::raghavan_roth::ik_general_polish`); a
        /// root that does not converge is dropped. On an arm with a mirror
        /// symmetry (`IK_GENERAL_TABLE.mirror`) each solution's image is added.
        #[doc = ""]
        #[doc = #IK_NON_FINITE]
        #[must_use]
        pub fn ik(target: &[[f64; 4]; 4]) -> IkSolutions {
            kernels::raghavan_roth::ik_general_polish(fk, fk_jacobian, &LIMITS, &PRISMATIC, &IK_GENERAL_TABLE, &ik_unpolished(target), target)
        }
    }
}

/// `IK_FREE_JOINT`, the table and `ik_free` of a seven-joint arm.
fn free_joint_items(t: &crate::ik::IkFreeTable) -> TokenStream {
    let allow = emit::allow_attrs();
    let (h, o, tool_r) = (rows(&t.h), rows(&t.o), rows(&t.tool_r));
    let tool_p = literals(&t.tool_p);
    let position = syn::Ident::new(&format!("{:?}", t.position), proc_macro2::Span::call_site());
    let (reversed, free) = (t.reversed, proc_macro2::Literal::usize_unsuffixed(t.free));
    quote! {
        pub use kernels::tables::{IkFreeTable, IkPosition};
        /// The joint `ik_free` holds (0-based).
        pub const IK_FREE_JOINT: usize = #free;
        /// This robot's constants for the free-joint solver: its chain in
        /// product-of-exponentials form at q = 0.
        #allow
        pub const IK_FREE_TABLE: IkFreeTable = IkFreeTable {
            h: #h, o: #o, tool_r: #tool_r, tool_p: [#(#tool_p),*], free: IK_FREE_JOINT,
            position: IkPosition::#position, reversed: #reversed,
        };
        /// Closed-form inverse kinematics with joint `IK_FREE_JOINT` held at
        /// `free` (rad): every branch of the other six (see
        /// `dhgen_kernels::free_joint::ik_free`). Sweeping `free` traces the
        /// arm's self-motion. A non-finite `free` gives no solution.
        #[doc = ""]
        #[doc = #IK_NON_FINITE]
        #[must_use]
        pub fn ik_free(target: &[[f64; 4]; 4], free: f64) -> IkSolutions {
            kernels::free_joint::ik_free::<PlatformMath>(&IK_FREE_TABLE, &LIMITS, target, free)
        }
    }
}

/// Row-major outputs as rows of `n` entries. With `n = 0` there are no
/// outputs but still `DOF` rows (a robot with no base parameter: a
/// `[[f64; 0]; DOF]`).
fn matrix_shape(n: usize) -> impl Fn(&[TokenStream]) -> TokenStream {
    move |o: &[TokenStream]| {
        if n == 0 {
            return quote!([[]; DOF]);
        }
        let rows = o.chunks(n).map(|r| quote!([#(#r),*]));
        quote!([#(#rows),*])
    }
}

fn vector_shape(o: &[TokenStream]) -> TokenStream {
    quote!([#(#o),*])
}

/// The constants and functions of a robot with dynamics.
fn dynamics_items(
    g: &Graph,
    robot: &Robot,
    model: &DynamicsModel,
    base_names: &[String],
    functions: &mut Vec<FunctionStats>,
    opts: EmitOptions,
) -> Vec<TokenStream> {
    let (n, dy, base) = (robot.dof(), &model.terms, &model.base);
    let nb = base.independent.len();
    let p_lits = model.params.iter().map(|&x| emit::literal(x));
    let grav = robot.gravity.map(emit::literal);
    let names_tokens = base_names.iter();
    let indices = base
        .independent
        .iter()
        .map(|&k| proc_macro2::Literal::usize_unsuffixed(k));
    let nb_lit = proc_macro2::Literal::usize_unsuffixed(nb);
    let allow = emit::allow_attrs();
    let mut items = vec![quote! {
        /// Number of standard inertial parameters, `PARAMS_PER_JOINT` per
        /// joint in the order of `PARAM_NAMES` (`dhgen_kernels::params`).
        pub const NUM_PARAMS: usize = kernels::params::PARAMS_PER_JOINT * DOF;
        pub use kernels::params::{PARAMS_PER_JOINT, PARAM_NAMES};
        /// The nominal standard parameters from the description (tensor about
        /// the frame origin, first moments, mass, rotor inertia, friction).
        #allow
        pub const PARAMS: [f64; NUM_PARAMS] = [#(#p_lits),*];
        /// Gravity in the base frame, m/s^2.
        #allow
        pub const GRAVITY: [f64; 3] = [#(#grav),*];
        /// Number of base (identifiable) parameters.
        pub const NUM_BASE_PARAMS: usize = #nb_lit;
        /// Each base parameter as a combination of the standard ones.
        pub const BASE_PARAM_NAMES: [&str; NUM_BASE_PARAMS] = [#(#names_tokens),*];
        /// The standard parameter each base parameter is kept in (its first
        /// term): `base_regressor` is `regressor` restricted to these columns.
        pub const BASE_PARAM_INDICES: [usize; NUM_BASE_PARAMS] = [#(#indices),*];
        /// A DOF x DOF matrix, row-major: the derivatives' element [i][j] is
        /// the derivative of output i with respect to input j.
        pub type JointMatrix = [[f64; DOF]; DOF];
    }];
    let q = quote!(q: &[f64; DOF]);
    let qd = quote!(qd: &[f64; DOF]);
    let qdd = quote!(qdd: &[f64; DOF]);
    let p = quote!(p: &[f64; NUM_PARAMS]);
    let mass: Vec<Id> = dy.mass_matrix.iter().flatten().copied().collect();
    let cor: Vec<Id> = dy.coriolis_matrix.iter().flatten().copied().collect();
    let reg: Vec<Id> = dy.regressor.iter().flatten().copied().collect();
    let reg_sl: Vec<Id> = dy.regressor_slotine_li.iter().flatten().copied().collect();
    let wide = matrix_shape(dy.p.len());
    let square = matrix_shape(n);
    let narrow = matrix_shape(nb);
    // Forward dynamics: the pivots are extra outputs, checked before returning.
    let mut fd = dy.forward_dynamics.clone();
    fd.extend(&dy.pivots);
    let guarded = |o: &[TokenStream]| {
        let (x, piv) = o.split_at(o.len() / 2);
        pivot_guard(piv, quote!([#(#x),*]), quote!([f64::NAN; DOF]))
    };
    // The derivatives: square matrices, then (where D^-1 is in them) the
    // pivots of D's LDL^T, checked before returning.
    let derivative_outputs = |d: &Derivatives| {
        let inv: Vec<Id> = [d.mass_matrix_inverse.concat(), d.pivots.clone()].concat();
        [d.id_outputs(), inv, d.fd_outputs()]
    };
    let [id_d, inv, fd_d] = derivative_outputs(&model.derivatives);
    let [id_d_nom, inv_nom, fd_d_nom] = derivative_outputs(&model.derivatives_nominal);
    let squares = |o: &[TokenStream], k: usize| -> Vec<TokenStream> {
        o.chunks(n * n).take(k).map(&square).collect()
    };
    let pair = |o: &[TokenStream]| {
        let [a, b] = <[TokenStream; 2]>::try_from(squares(o, 2)).expect("two matrices");
        quote!((#a, #b))
    };
    let nan = quote!([[f64::NAN; DOF]; DOF]);
    let guarded_inverse = |o: &[TokenStream]| {
        let (m, piv) = o.split_at(n * n);
        pivot_guard(piv, square(m), nan.clone())
    };
    // D^-1 and d tau at qdd = FD; d qdd = -D^-1 (d tau) by the kernel's loop.
    let guarded_triple = |o: &[TokenStream]| {
        let [inv, dq, dqd] = <[TokenStream; 3]>::try_from(squares(o, 3)).expect("three matrices");
        let value = quote! {{
            let inv: JointMatrix = #inv;
            (
                kernels::dense::neg_product(&inv, &#dq),
                kernels::dense::neg_product(&inv, &#dqd),
                inv,
            )
        }};
        pivot_guard(&o[3 * n * n..], value, quote!((#nan, #nan, #nan)))
    };
    let square_pair = quote!((JointMatrix, JointMatrix));
    let square_triple = quote!((JointMatrix, JointMatrix, JointMatrix));
    let table = [
        Function {
            name: "mass_matrix",
            doc: "The joint-space inertia matrix D(q), actuator inertia on the diagonal.",
            args: quote!(#q, #p),
            ret: quote!([[f64; DOF]; DOF]),
            outputs: &mass,
            shape: &square,
            heavy: false,
        },
        Function {
            name: "coriolis_matrix",
            doc: "The Christoffel-symbol Coriolis matrix C(q, qd): dD/dt - 2C is skew-symmetric.",
            args: quote!(#q, #qd, #p),
            ret: quote!([[f64; DOF]; DOF]),
            outputs: &cor,
            shape: &square,
            heavy: true,
        },
        Function {
            name: "gravity_torques",
            doc: "The gravity torques G(q).",
            args: quote!(#q, #p),
            ret: quote!([f64; DOF]),
            outputs: &dy.gravity,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "friction_torques",
            doc: "Friction `FV qd + FC sign(qd)`, sign(0) = 0.",
            args: quote!(#qd, #p),
            ret: quote!([f64; DOF]),
            outputs: &dy.friction,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "inverse_dynamics",
            doc: "Inverse dynamics tau = D qdd + C qd + G + F (recursive Newton-Euler).",
            args: quote!(#q, #qd, #qdd, #p),
            ret: quote!([f64; DOF]),
            outputs: &dy.inverse_dynamics,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "regressor",
            doc: "The regressor Y(q, qd, qdd): `Y p = inverse_dynamics(q, qd, qdd, p)`.",
            args: quote!(#q, #qd, #qdd),
            ret: quote!([[f64; NUM_PARAMS]; DOF]),
            outputs: &reg,
            shape: &wide,
            heavy: false,
        },
        Function {
            name: "regressor_slotine_li",
            doc: "The Slotine-Li regressor: `Y p = D(q) a + C(q, qd) v + G(q) + F(qd)`; the friction columns use the measured velocity qd.",
            args: quote!(#q, #qd, v: &[f64; DOF], a: &[f64; DOF]),
            ret: quote!([[f64; NUM_PARAMS]; DOF]),
            outputs: &reg_sl,
            shape: &wide,
            heavy: true,
        },
        Function {
            name: "base_params",
            doc: "The base parameters of a standard parameter vector (see `BASE_PARAM_NAMES`).",
            args: quote!(#p),
            ret: quote!([f64; NUM_BASE_PARAMS]),
            outputs: &model.base_values,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "base_regressor",
            doc: "The base regressor: `base_regressor(q, qd, qdd) · base_params(p) = inverse_dynamics(q, qd, qdd, p)`.",
            args: quote!(#q, #qd, #qdd),
            ret: quote!([[f64; NUM_BASE_PARAMS]; DOF]),
            outputs: &model.base_regressor,
            shape: &narrow,
            heavy: false,
        },
        Function {
            name: "mass_matrix_nominal",
            doc: "`mass_matrix(q, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q),
            ret: quote!([[f64; DOF]; DOF]),
            outputs: &model.mass_matrix_nominal,
            shape: &square,
            heavy: false,
        },
        Function {
            name: "gravity_torques_nominal",
            doc: "`gravity_torques(q, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q),
            ret: quote!([f64; DOF]),
            outputs: &model.gravity_nominal,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "inverse_dynamics_nominal",
            doc: "`inverse_dynamics(q, qd, qdd, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q, #qd, #qdd),
            ret: quote!([f64; DOF]),
            outputs: &model.inverse_dynamics_nominal,
            shape: &vector_shape,
            heavy: false,
        },
        Function {
            name: "forward_dynamics",
            doc: "Forward dynamics qdd = D^-1 (tau - C qd - G - F), by LDL^T of D in generated code; all NaN when D is not positive definite (non-physical p).",
            args: quote!(#q, #qd, tau: &[f64; DOF], #p),
            ret: quote!([f64; DOF]),
            outputs: &fd,
            shape: &guarded,
            heavy: false,
        },
        Function {
            name: "forward_dynamics_nominal",
            doc: "`forward_dynamics(q, qd, tau, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q, #qd, tau: &[f64; DOF]),
            ret: quote!([f64; DOF]),
            outputs: &model.forward_dynamics_nominal,
            shape: &guarded,
            heavy: false,
        },
        Function {
            name: "inverse_dynamics_derivatives",
            doc: "The partial derivatives of the inverse dynamics, (d tau / d q, d tau / d qd): element [i][j] is d tau_i / d q_j. Friction included: d(FV qd + FC sign qd)/d qd = diag(FV), the sign's derivative taken as 0.",
            args: quote!(#q, #qd, #qdd, #p),
            ret: square_pair.clone(),
            outputs: &id_d,
            shape: &pair,
            heavy: true,
        },
        Function {
            name: "mass_matrix_inverse",
            doc: "D(q)^-1, from the LDL^T factors of D in generated code; all NaN when D is not positive definite (non-physical p).",
            args: quote!(#q, #p),
            ret: quote!([[f64; DOF]; DOF]),
            outputs: &inv,
            shape: &guarded_inverse,
            heavy: true,
        },
        Function {
            name: "forward_dynamics_derivatives",
            doc: "The partial derivatives of the forward dynamics at qdd = forward_dynamics(q, qd, tau, p): (d qdd / d q, d qdd / d qd, d qdd / d tau = D^-1), from d qdd = -D^-1 d(inverse dynamics) at fixed tau; all NaN when D is not positive definite. The product -D^-1 d(inverse dynamics) is formed by `dhgen_kernels::dense::neg_product` (a loop, 2 DOF^3 multiply-adds, not counted in the cost below).",
            args: quote!(#q, #qd, tau: &[f64; DOF], #p),
            ret: square_triple.clone(),
            outputs: &fd_d,
            shape: &guarded_triple,
            heavy: true,
        },
        Function {
            name: "inverse_dynamics_derivatives_nominal",
            doc: "`inverse_dynamics_derivatives(q, qd, qdd, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q, #qd, #qdd),
            ret: square_pair,
            outputs: &id_d_nom,
            shape: &pair,
            heavy: true,
        },
        Function {
            name: "mass_matrix_inverse_nominal",
            doc: "`mass_matrix_inverse(q, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q),
            ret: quote!([[f64; DOF]; DOF]),
            outputs: &inv_nom,
            shape: &guarded_inverse,
            heavy: true,
        },
        Function {
            name: "forward_dynamics_derivatives_nominal",
            doc: "`forward_dynamics_derivatives(q, qd, tau, &PARAMS)` with the description's parameters folded into the code.",
            args: quote!(#q, #qd, tau: &[f64; DOF]),
            ret: square_triple,
            outputs: &fd_d_nom,
            shape: &guarded_triple,
            heavy: true,
        },
    ];
    let ops = |outputs: &[Id]| g.count_ops(outputs).total();
    for f in &table {
        if opts.lean && f.heavy {
            continue;
        }
        let twin = f
            .name
            .strip_suffix("_nominal")
            .and_then(|base| table.iter().find(|t| t.name == base));
        match twin {
            Some(t) if ops(f.outputs) * NOMINAL_GAIN_DEN >= ops(t.outputs) * NOMINAL_GAIN_NUM => {
                items.push(delegate(f, t.name, functions));
            }
            _ => items.push(function(g, functions, opts, f)),
        }
    }
    items
}

/// A `_nominal` function is emitted in full only where folding the
/// parameters in (regrouped on the base parameters, `model::regrouped`)
/// saves at least 1 - NUM/DEN of its twin's operations: 16-75 % on the arms
/// in `robots/`, 6-14 % (G about 65 %) when every parameter is non-zero, as
/// in an identified set or the random chains of `dhgen stats`; otherwise it
/// calls the twin with `&PARAMS`, which keeps the build of such a module
/// from growing by a quarter (`dhgen stats --build`: 8.6 s against 10.8 s at
/// six joints) for a tenth of the speed.
const NOMINAL_GAIN_NUM: usize = 85;
const NOMINAL_GAIN_DEN: usize = 100;

/// `f` (a `_nominal` function) as a call of its parametrised twin `twin` with
/// `&PARAMS`; its cost is the twin's.
fn delegate(f: &Function<'_>, twin: &str, stats: &mut Vec<FunctionStats>) -> TokenStream {
    let cost = stats
        .iter()
        .find(|s| s.name == twin)
        .cloned()
        .expect("the parametrised twin is emitted first");
    let names = crate::chunk::argument_names(&f.args).expect("parameter lists are names and types");
    let (name, twin) = (
        proc_macro2::Ident::new(f.name, proc_macro2::Span::call_site()),
        proc_macro2::Ident::new(twin, proc_macro2::Span::call_site()),
    );
    let doc = format!(
        " {} Here folding the parameters in would save under {} % of the operations, so this calls the twin. Cost: {}.",
        f.doc,
        100 - NOMINAL_GAIN_NUM * 100 / NOMINAL_GAIN_DEN,
        cost.ops
    );
    stats.push(FunctionStats {
        name: f.name.to_string(),
        ..cost
    });
    let (args, ret) = (&f.args, &f.ret);
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #NON_FINITE]
        #[must_use]
        pub fn #name(#args) -> #ret {
            #twin(#(#names,)* &PARAMS)
        }
    }
}

/// `value` when every LDL^T pivot of D is positive (D positive definite),
/// `otherwise` (NaN) when not.
fn pivot_guard(pivots: &[TokenStream], value: TokenStream, otherwise: TokenStream) -> TokenStream {
    quote! {
        if #(#pivots > 0.0)&&* { #value } else { #otherwise }
    }
}

/// One function to emit.
struct Function<'a> {
    name: &'a str,
    doc: &'a str,
    args: TokenStream,
    ret: TokenStream,
    outputs: &'a [Id],
    /// The returned value from the outputs' expressions.
    shape: &'a dyn Fn(&[TokenStream]) -> TokenStream,
    /// Left out by `EmitOptions::lean` (the largest functions, which most
    /// users do not need).
    heavy: bool,
}

/// What every expression function does with non-finite input.
const NON_FINITE: &str = " Non-finite input: a NaN or infinite argument gives NaN (or an infinity) in every output that depends on it, never a finite number (sign(NaN) is NaN); nothing panics.";

/// What every IK entry point does with a target it cannot take.
const IK_NON_FINITE: &str = " A target that is not a finite rigid transform, or whose translation exceeds `IK_MAX_TRANSLATION` (1e6 m), gives no solution (the numeric solver: an error); nothing panics.";

fn function(
    g: &Graph,
    stats: &mut Vec<FunctionStats>,
    opts: EmitOptions,
    f: &Function<'_>,
) -> TokenStream {
    let body = emit::body(g, f.outputs, opts);
    let lets = body.stmts.len();
    let counts = format!(" Cost: {} ({} temporaries).", body.ops, lets);
    stats.push(FunctionStats {
        name: f.name.to_string(),
        ops: body.ops,
        lets,
    });
    let name = proc_macro2::Ident::new(f.name, proc_macro2::Span::call_site());
    let doc = format!(" {}", f.doc);
    let (args, ret, stmts) = (&f.args, &f.ret, body.stmts);
    let value = (f.shape)(&body.outputs);
    let allow = emit::allow_attrs();
    // A long body is emitted in parts (see `chunk`): same statements, less
    // compile time.
    let split = crate::chunk::split(
        f.name,
        args,
        ret,
        &stmts,
        &value,
        &allow,
        crate::chunk::Sizes::DEFAULT,
    );
    // A long body that is not split gets a codegen unit of its own (a split
    // one has its parts in theirs).
    let unit_lets = if split.is_some() { 0 } else { lets };
    let (parts, body) = match split {
        Some(p) => (p.items, p.body),
        None => (TokenStream::new(), quote!(#(#stmts)* #value)),
    };
    let item = quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #NON_FINITE]
        #[doc = ""]
        #[doc = #counts]
        #allow
        #[must_use]
        pub fn #name(#args) -> #ret {
            #body
        }
    };
    let item = crate::chunk::own_unit(f.name, unit_lets, item);
    quote! {
        #parts
        #item
    }
}

/// A 4x4 pose from the 12 entries of a frame (rotation rows, translation).
fn pose(e: &[TokenStream]) -> TokenStream {
    let (r, p) = (&e[..9], &e[9..12]);
    let row = |i: usize| {
        let (a, b, c, d) = (&r[3 * i], &r[3 * i + 1], &r[3 * i + 2], &p[i]);
        quote!([#a, #b, #c, #d])
    };
    let (r0, r1, r2) = (row(0), row(1), row(2));
    quote!([#r0, #r1, #r2, [0.0, 0.0, 0.0, 1.0]])
}

fn constants(robot: &Robot) -> TokenStream {
    let dof = proc_macro2::Literal::usize_unsuffixed(robot.dof());
    let names = robot.joints.iter().map(|j| j.name.as_str());
    let home = robot.joints.iter().map(|j| emit::literal(j.home));
    let limits = robot.joints.iter().map(|j| {
        let [lo, hi] = j.position_limits().map(emit::literal_or_infinity);
        quote!([#lo, #hi])
    });
    let effort = robot
        .joints
        .iter()
        .map(|j| emit::literal_or_infinity(j.effort_limit()));
    let velocity = robot
        .joints
        .iter()
        .map(|j| emit::literal_or_infinity(j.velocity_limit()));
    let row = |r: &crate::description::DhRow| {
        let v = r.to_array().map(emit::literal);
        quote!([#(#v),*])
    };
    let dh = robot.joints.iter().map(|j| row(&j.dh));
    let prismatic = robot.joints.iter().map(|j| j.kind == JointKind::Prismatic);
    let modified = robot.convention == Convention::Modified;
    let tool = row(&robot.tool.unwrap_or_default());
    let name = robot.name.as_str();
    let allow = emit::allow_attrs();
    quote! {
        /// The robot's name, as in its description.
        pub const NAME: &str = #name;
        /// Number of joints (degrees of freedom).
        pub const DOF: usize = #dof;
        /// Joint names, base to tip.
        pub const JOINT_NAMES: [&str; DOF] = [#(#names),*];
        /// The configuration drawn in the reference figure (rad or m).
        #allow
        pub const HOME: [f64; DOF] = [#(#home),*];
        /// Joint limits `[min, max]` (rad or m); infinite where none is given.
        #allow
        pub const LIMITS: [[f64; 2]; DOF] = [#(#limits),*];
        /// Largest |torque| (N m) or |force| (N) per joint; infinite where none is given.
        #allow
        pub const EFFORT_LIMITS: [f64; DOF] = [#(#effort),*];
        /// Largest |qd| per joint (rad/s or m/s); infinite where none is given.
        #allow
        pub const VELOCITY_LIMITS: [f64; DOF] = [#(#velocity),*];
        /// True for Craig's modified DH convention, false for standard DH.
        pub const MODIFIED_DH: bool = #modified;
        /// The DH table, one row `[alpha, a, d, theta]` per joint, SI.
        #allow
        pub const DH: [[f64; 4]; DOF] = [#(#dh),*];
        /// True where the joint is prismatic.
        pub const PRISMATIC: [bool; DOF] = [#(#prismatic),*];
        /// The constant tool row `[alpha, a, d, theta]` (all zero: no tool).
        #allow
        pub const TOOL: [f64; 4] = #tool;
    }
}
