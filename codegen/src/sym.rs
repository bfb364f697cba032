//! The symbolic engine: a hash-consed expression graph.
//!
//! Nodes live in an arena and are identified by [`Id`]. Building a node that
//! already exists returns the existing id, so common subexpressions are shared
//! by construction, and children always have smaller ids than their parents:
//! the arena order is a topological order. Constant folding and the trivial
//! identities (`x*0`, `x*1`, `x+0`, `-(-x)`, exact sin/cos at multiples of
//! 90 degrees) are applied when a node is built. Products are never expanded
//! into sums of monomials: that is what makes expression swell.

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;

/// A node of the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(u32);

impl Id {
    /// The id of arena position `i` (for walking the arena in order).
    pub(crate) fn from_index(i: usize) -> Self {
        Id(u32::try_from(i).expect("graph larger than 2^32 nodes"))
    }

    /// Position in the arena (also a topological rank).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// What a node computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored as the bits of a finite `f64` (`-0.0` is stored as `0.0`).
    Const(u64),
    /// The input variable with this index.
    Var(u32),
    /// `-x`.
    Neg(Id),
    /// `a + b` (operands sorted).
    Add(Id, Id),
    /// `a * b` (operands sorted).
    Mul(Id, Id),
    /// `a / b`.
    Div(Id, Id),
    /// `sin x`.
    Sin(Id),
    /// `cos x`.
    Cos(Id),
    /// `sqrt x`.
    Sqrt(Id),
    /// `atan2(y, x)`.
    Atan2(Id, Id),
    /// `sign x`: -1, 0 or 1 (0 at 0, as the friction model needs).
    Sign(Id),
}

/// Operation counts of a set of outputs, as the emitter writes them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Stand-alone negations (those folded into a subtraction are not counted).
    pub neg: usize,
    /// Sines.
    pub sin: usize,
    /// Cosines.
    pub cos: usize,
    /// Square roots.
    pub sqrt: usize,
    /// Two-argument arc tangents.
    pub atan2: usize,
    /// Signs (two comparisons each).
    pub sign: usize,
}

impl OpCounts {
    /// Every operation together.
    pub fn total(&self) -> usize {
        self.add
            + self.mul
            + self.div
            + self.neg
            + self.sin
            + self.cos
            + self.sqrt
            + self.atan2
            + self.sign
    }
}

impl std::fmt::Display for OpCounts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} add, {} mul", self.add, self.mul)?;
        for (n, name) in [
            (self.div, "div"),
            (self.neg, "neg"),
            (self.sin, "sin"),
            (self.cos, "cos"),
            (self.sqrt, "sqrt"),
            (self.atan2, "atan2"),
            (self.sign, "sign"),
        ] {
            if n > 0 {
                write!(f, ", {n} {name}")?;
            }
        }
        Ok(())
    }
}

/// The expression graph.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
    var_names: Vec<String>,
}

/// sin and cos of `x` when `x` is within 1e-12 rad of a multiple of 90 degrees.
pub fn exact_sin_cos(x: f64) -> Option<(f64, f64)> {
    let k = (x / FRAC_PI_2).round();
    if (x - k * FRAC_PI_2).abs() > 1e-12 {
        return None;
    }
    Some(match (k as i64).rem_euclid(4) {
        0 => (0.0, 1.0),
        1 => (1.0, 0.0),
        2 => (0.0, -1.0),
        _ => (-1.0, 0.0),
    })
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node has been built.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.index()]
    }

    /// Name of variable `index`.
    pub fn var_name(&self, index: u32) -> &str {
        &self.var_names[index as usize]
    }

    /// Number of variables declared.
    pub fn num_vars(&self) -> usize {
        self.var_names.len()
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("graph larger than 2^32 nodes"));
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    /// A new input variable (or the existing one of that name).
    pub fn var(&mut self, name: &str) -> Id {
        let index = match self.var_names.iter().position(|n| n == name) {
            Some(i) => i,
            None => {
                self.var_names.push(name.to_string());
                self.var_names.len() - 1
            }
        };
        self.intern(Node::Var(index as u32))
    }

    /// The index of input variable `id` in the values `eval` takes; panics
    /// when `id` is not a variable.
    pub fn var_index(&self, id: Id) -> usize {
        match self.node(id) {
            Node::Var(k) => k as usize,
            _ => panic!("{id:?} is not an input variable"),
        }
    }

    /// A constant; panics on a non-finite value (descriptions are validated first).
    pub fn constant(&mut self, value: f64) -> Id {
        assert!(
            value.is_finite(),
            "non-finite constant {value} in the graph"
        );
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    /// The value of a constant node.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// `0`.
    pub fn zero(&mut self) -> Id {
        self.constant(0.0)
    }

    /// `1`.
    pub fn one(&mut self) -> Id {
        self.constant(1.0)
    }

    fn is(&self, id: Id, value: f64) -> bool {
        self.as_const(id) == Some(value)
    }

    /// `-x`.
    pub fn neg(&mut self, x: Id) -> Id {
        match self.node(x) {
            Node::Const(_) => {
                let v = -self.as_const(x).expect("constant");
                self.constant(v)
            }
            Node::Neg(inner) => inner,
            _ => self.intern(Node::Neg(x)),
        }
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            return self.constant(x + y);
        }
        if self.is(a, 0.0) {
            return b;
        }
        if self.is(b, 0.0) {
            return a;
        }
        match (self.node(a), self.node(b)) {
            // (-x) + (-y) = -(x + y)
            (Node::Neg(x), Node::Neg(y)) => {
                let s = self.add(x, y);
                self.neg(s)
            }
            (Node::Neg(x), _) if x == b => self.zero(),
            (_, Node::Neg(y)) if y == a => self.zero(),
            _ => {
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Add(a, b))
            }
        }
    }

    /// `a - b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// `a * b`; a negation is pulled out of the product so that it can be
    /// folded into an enclosing sum.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            return self.constant(x * y);
        }
        if self.is(a, 0.0) || self.is(b, 0.0) {
            return self.zero();
        }
        if self.is(a, 1.0) {
            return b;
        }
        if self.is(b, 1.0) {
            return a;
        }
        if self.is(a, -1.0) {
            return self.neg(b);
        }
        if self.is(b, -1.0) {
            return self.neg(a);
        }
        if let Node::Neg(x) = self.node(a) {
            let p = self.mul(x, b);
            return self.neg(p);
        }
        if let Node::Neg(y) = self.node(b) {
            let p = self.mul(a, y);
            return self.neg(p);
        }
        // Negative constants are kept positive inside products.
        for (c, other) in [(a, b), (b, a)] {
            if let Some(v) = self.as_const(c)
                && v < 0.0
            {
                let pc = self.constant(-v);
                let p = self.mul(pc, other);
                return self.neg(p);
            }
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Mul(a, b))
    }

    /// `a / b`.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b))
            && y != 0.0
            && (x / y).is_finite()
        {
            return self.constant(x / y);
        }
        if self.is(a, 0.0) {
            return self.zero();
        }
        if self.is(b, 1.0) {
            return a;
        }
        self.intern(Node::Div(a, b))
    }

    /// `sin x`, exact at multiples of 90 degrees.
    pub fn sin(&mut self, x: Id) -> Id {
        if let Some(v) = self.as_const(x) {
            let s = exact_sin_cos(v).map_or(v.sin(), |(s, _)| s);
            return self.constant(s);
        }
        if let Node::Neg(inner) = self.node(x) {
            let s = self.sin(inner);
            return self.neg(s);
        }
        self.intern(Node::Sin(x))
    }

    /// `cos x`, exact at multiples of 90 degrees.
    pub fn cos(&mut self, x: Id) -> Id {
        if let Some(v) = self.as_const(x) {
            let c = exact_sin_cos(v).map_or(v.cos(), |(_, c)| c);
            return self.constant(c);
        }
        if let Node::Neg(inner) = self.node(x) {
            return self.cos(inner);
        }
        self.intern(Node::Cos(x))
    }

    /// sin and cos of `x + offset` for a constant offset: when the offset is a
    /// multiple of 90 degrees the result is `±sin x` / `±cos x` with no
    /// addition, otherwise the sum is formed once and shared by both.
    pub fn sin_cos_offset(&mut self, x: Id, offset: f64) -> (Id, Id) {
        match exact_sin_cos(offset) {
            Some((so, co)) => {
                let (s, c) = (self.sin(x), self.cos(x));
                let (so, co) = (self.constant(so), self.constant(co));
                // sin(x + o) = sin x cos o + cos x sin o; cos(x + o) = cos x cos o - sin x sin o
                let a = self.mul(s, co);
                let b = self.mul(c, so);
                let sin = self.add(a, b);
                let a = self.mul(c, co);
                let b = self.mul(s, so);
                let cos = self.sub(a, b);
                (sin, cos)
            }
            None => {
                let o = self.constant(offset);
                let arg = self.add(x, o);
                (self.sin(arg), self.cos(arg))
            }
        }
    }

    /// `sqrt x`.
    pub fn sqrt(&mut self, x: Id) -> Id {
        if let Some(v) = self.as_const(x)
            && v >= 0.0
        {
            return self.constant(v.sqrt());
        }
        self.intern(Node::Sqrt(x))
    }

    /// `atan2(y, x)`.
    pub fn atan2(&mut self, y: Id, x: Id) -> Id {
        if let (Some(a), Some(b)) = (self.as_const(y), self.as_const(x)) {
            return self.constant(a.atan2(b));
        }
        self.intern(Node::Atan2(y, x))
    }

    /// `sign x` with `sign 0 = 0`.
    pub fn sign(&mut self, x: Id) -> Id {
        if let Some(v) = self.as_const(x) {
            return self.constant(if v > 0.0 {
                1.0
            } else if v < 0.0 {
                -1.0
            } else {
                0.0
            });
        }
        if let Node::Neg(inner) = self.node(x) {
            let s = self.sign(inner);
            return self.neg(s);
        }
        self.intern(Node::Sign(x))
    }

    /// Sum of many terms.
    pub fn sum(&mut self, terms: impl IntoIterator<Item = Id>) -> Id {
        let mut acc = self.zero();
        for t in terms {
            acc = self.add(acc, t);
        }
        acc
    }

    /// Dot product of two equally long lists.
    pub fn dot(&mut self, a: &[Id], b: &[Id]) -> Id {
        let mut acc = self.zero();
        for (&x, &y) in a.iter().zip(b) {
            let p = self.mul(x, y);
            acc = self.add(acc, p);
        }
        acc
    }

    /// Marks every node that `outputs` depend on.
    pub fn reachable(&self, outputs: &[Id]) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            stack.extend(self.children(id));
        }
        seen
    }

    /// The operands of a node.
    pub fn children(&self, id: Id) -> impl Iterator<Item = Id> {
        let (a, b) = match self.node(id) {
            Node::Const(_) | Node::Var(_) => (None, None),
            Node::Neg(x) | Node::Sin(x) | Node::Cos(x) | Node::Sqrt(x) | Node::Sign(x) => {
                (Some(x), None)
            }
            Node::Add(x, y) | Node::Mul(x, y) | Node::Div(x, y) | Node::Atan2(x, y) => {
                (Some(x), Some(y))
            }
        };
        a.into_iter().chain(b)
    }

    /// The derivative of `f` with respect to the variable node `var`
    /// (forward mode over the nodes `f` depends on, in topological order).
    pub fn diff(&mut self, f: Id, var: Id) -> Id {
        self.diff_many(&[f], var)[0]
    }

    /// Derivatives of several outputs with respect to one variable, sharing work.
    pub fn diff_many(&mut self, outputs: &[Id], var: Id) -> Vec<Id> {
        let one = self.one();
        self.jvp(outputs, &[(var, one)])
    }

    /// Directional derivatives (forward mode): `sum_k d(output)/d(var_k) t_k`
    /// for the `(var_k, t_k)` pairs given; other variables have tangent 0.
    /// One pass over the nodes the outputs depend on, whatever the number of
    /// directions' variables.
    pub fn jvp(&mut self, outputs: &[Id], tangents: &[(Id, Id)]) -> Vec<Id> {
        let reach = self.reachable(outputs);
        let top = outputs.iter().map(|o| o.index()).max().unwrap_or(0);
        let zero = self.zero();
        let mut d: Vec<Id> = vec![zero; top + 1];
        for i in 0..=top {
            if !reach[i] {
                continue;
            }
            let id = Id(i as u32);
            d[i] = match self.node(id) {
                // sign is piecewise constant: its derivative is 0 wherever it exists.
                Node::Const(_) | Node::Sign(_) => zero,
                Node::Var(_) => tangents
                    .iter()
                    .find(|(v, _)| *v == id)
                    .map_or(zero, |&(_, t)| t),
                Node::Neg(x) => self.neg(d[x.index()]),
                Node::Add(x, y) => self.add(d[x.index()], d[y.index()]),
                Node::Mul(x, y) => {
                    let a = self.mul(d[x.index()], y);
                    let b = self.mul(x, d[y.index()]);
                    self.add(a, b)
                }
                Node::Div(x, y) => {
                    // (x/y)' = (x' - (x/y) y') / y
                    let q = id;
                    let t = self.mul(q, d[y.index()]);
                    let n = self.sub(d[x.index()], t);
                    self.div(n, y)
                }
                Node::Sin(x) => {
                    let c = self.cos(x);
                    self.mul(c, d[x.index()])
                }
                Node::Cos(x) => {
                    let s = self.sin(x);
                    let p = self.mul(s, d[x.index()]);
                    self.neg(p)
                }
                Node::Sqrt(x) => {
                    // (sqrt x)' = x' / (2 sqrt x)
                    let two = self.constant(2.0);
                    let den = self.mul(two, id);
                    self.div(d[x.index()], den)
                }
                Node::Atan2(y, x) => {
                    // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
                    let a = self.mul(x, d[y.index()]);
                    let b = self.mul(y, d[x.index()]);
                    let n = self.sub(a, b);
                    let xx = self.mul(x, x);
                    let yy = self.mul(y, y);
                    let den = self.add(xx, yy);
                    self.div(n, den)
                }
            };
        }
        outputs.iter().map(|o| d[o.index()]).collect()
    }

    /// Evaluates `outputs` with the variables set to `vars` (by index).
    pub fn eval(&self, outputs: &[Id], vars: &[f64]) -> Vec<f64> {
        let reach = self.reachable(outputs);
        let top = outputs.iter().map(|o| o.index()).max().map_or(0, |t| t + 1);
        let mut v = vec![0.0; top];
        for i in 0..top {
            if !reach[i] {
                continue;
            }
            v[i] = match self.nodes[i] {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Var(k) => vars[k as usize],
                Node::Neg(x) => -v[x.index()],
                Node::Add(x, y) => v[x.index()] + v[y.index()],
                Node::Mul(x, y) => v[x.index()] * v[y.index()],
                Node::Div(x, y) => v[x.index()] / v[y.index()],
                Node::Sin(x) => v[x.index()].sin(),
                Node::Cos(x) => v[x.index()].cos(),
                Node::Sqrt(x) => v[x.index()].sqrt(),
                Node::Atan2(y, x) => v[y.index()].atan2(v[x.index()]),
                Node::Sign(x) => {
                    let x = v[x.index()];
                    if x > 0.0 {
                        1.0
                    } else if x < 0.0 {
                        -1.0
                    } else {
                        // 0 for a zero, NaN for a NaN (as the emitted code).
                        x * 0.0
                    }
                }
            };
        }
        outputs.iter().map(|o| v[o.index()]).collect()
    }

    /// True when `id` is a negation that the emitter folds into every use
    /// (each use is an addition, written as a subtraction).
    pub fn folds_into_uses(&self, id: Id, uses: &[Vec<Id>]) -> bool {
        matches!(self.node(id), Node::Neg(_))
            && !uses[id.index()].is_empty()
            && uses[id.index()]
                .iter()
                .all(|&u| matches!(self.node(u), Node::Add(..)))
    }

    /// `outputs` with the variables in `values` replaced by constants,
    /// rebuilt through the simplifying constructors: terms multiplied by a
    /// zero parameter vanish, products of constants fold.
    pub fn substitute(&mut self, outputs: &[Id], values: &[(Id, f64)]) -> Vec<Id> {
        let nodes: Vec<(Id, Id)> = values.iter().map(|&(v, x)| (v, self.constant(x))).collect();
        self.compose(outputs, &nodes)
    }

    /// `outputs` with the variables in `values` replaced by the given nodes
    /// (which may themselves depend on variables), rebuilt through the
    /// simplifying constructors.
    pub fn compose(&mut self, outputs: &[Id], values: &[(Id, Id)]) -> Vec<Id> {
        let reach = self.reachable(outputs);
        let old = reach.len();
        let mut map: Vec<Id> = (0..old).map(|i| Id(i as u32)).collect();
        for &(v, x) in values {
            debug_assert!(
                matches!(self.node(v), Node::Var(_)),
                "only variables are substituted"
            );
            if v.index() < old {
                map[v.index()] = x;
            }
        }
        // Children precede their parents in the arena.
        for i in 0..old {
            if !reach[i] {
                continue;
            }
            let m = |c: Id| map[c.index()];
            map[i] = match self.node(Id(i as u32)) {
                Node::Const(_) | Node::Var(_) => continue,
                Node::Neg(x) => self.neg(m(x)),
                Node::Add(a, b) => self.add(m(a), m(b)),
                Node::Mul(a, b) => self.mul(m(a), m(b)),
                Node::Div(a, b) => self.div(m(a), m(b)),
                Node::Sin(x) => self.sin(m(x)),
                Node::Cos(x) => self.cos(m(x)),
                Node::Sqrt(x) => self.sqrt(m(x)),
                Node::Atan2(y, x) => self.atan2(m(y), m(x)),
                Node::Sign(x) => self.sign(m(x)),
            };
        }
        outputs.iter().map(|o| map[o.index()]).collect()
    }

    /// The Jacobian `d outputs[i] / d vars[j]` (row i, column j) in forward
    /// mode: one `jvp` per variable.
    pub fn jacobian_forward(&mut self, outputs: &[Id], vars: &[Id]) -> Vec<Vec<Id>> {
        let one = self.one();
        let columns: Vec<Vec<Id>> = vars
            .iter()
            .map(|&v| self.jvp(outputs, &[(v, one)]))
            .collect();
        (0..outputs.len())
            .map(|i| columns.iter().map(|c| c[i]).collect())
            .collect()
    }

    /// The Jacobian `d outputs[i] / d vars[j]` (row i, column j) in reverse
    /// mode: one adjoint sweep per output.
    pub fn jacobian_reverse(&mut self, outputs: &[Id], vars: &[Id]) -> Vec<Vec<Id>> {
        outputs.iter().map(|&o| self.gradient(o, vars)).collect()
    }

    /// `d f / d vars[j]` for every j by reverse mode (adjoints): one sweep
    /// from `f` down to the variables, each node's adjoint the sum over its
    /// uses of the use's adjoint times the local partial derivative.
    pub fn gradient(&mut self, f: Id, vars: &[Id]) -> Vec<Id> {
        let reach = self.reachable(&[f]);
        let zero = self.zero();
        let one = self.one();
        let mut adj: Vec<Id> = vec![zero; f.index() + 1];
        adj[f.index()] = one;
        for i in (0..=f.index()).rev() {
            let a = adj[i];
            if !reach[i] || a == zero {
                continue;
            }
            let id = Id(i as u32);
            let mut give = |g: &mut Self, c: Id, partial: Id| {
                let t = g.mul(a, partial);
                adj[c.index()] = g.add(adj[c.index()], t);
            };
            match self.node(id) {
                Node::Const(_) | Node::Var(_) | Node::Sign(_) => {}
                Node::Neg(x) => {
                    let m = self.constant(-1.0);
                    give(self, x, m);
                }
                Node::Add(x, y) => {
                    give(self, x, one);
                    give(self, y, one);
                }
                Node::Mul(x, y) => {
                    give(self, x, y);
                    give(self, y, x);
                }
                Node::Div(x, y) => {
                    // d(x/y) = dx / y - (x/y) dy / y
                    let r = self.div(one, y);
                    give(self, x, r);
                    let t = self.mul(id, r);
                    let t = self.neg(t);
                    give(self, y, t);
                }
                Node::Sin(x) => {
                    let c = self.cos(x);
                    give(self, x, c);
                }
                Node::Cos(x) => {
                    let s = self.sin(x);
                    let s = self.neg(s);
                    give(self, x, s);
                }
                Node::Sqrt(x) => {
                    let two = self.constant(2.0);
                    let den = self.mul(two, id);
                    let r = self.div(one, den);
                    give(self, x, r);
                }
                Node::Atan2(y, x) => {
                    let xx = self.mul(x, x);
                    let yy = self.mul(y, y);
                    let den = self.add(xx, yy);
                    let dy = self.div(x, den);
                    give(self, y, dy);
                    let dx = self.div(y, den);
                    let dx = self.neg(dx);
                    give(self, x, dx);
                }
            }
        }
        vars.iter()
            .map(|v| adj.get(v.index()).copied().unwrap_or(zero))
            .collect()
    }

    /// For each node, the reachable nodes that use it.
    pub fn uses(&self, reach: &[bool]) -> Vec<Vec<Id>> {
        let mut uses = vec![Vec::new(); self.nodes.len()];
        for (i, &r) in reach.iter().enumerate() {
            if r {
                for c in self.children(Id(i as u32)) {
                    uses[c.index()].push(Id(i as u32));
                }
            }
        }
        uses
    }

    /// Marks the nodes that are outputs (a set, for O(1) lookups).
    pub fn output_mask(&self, outputs: &[Id]) -> Vec<bool> {
        let mut mask = vec![false; self.nodes.len()];
        for o in outputs {
            mask[o.index()] = true;
        }
        mask
    }

    /// The operations the emitter writes for `outputs`.
    pub fn count_ops(&self, outputs: &[Id]) -> OpCounts {
        let reach = self.reachable(outputs);
        let uses = self.uses(&reach);
        let is_output = self.output_mask(outputs);
        let mut c = OpCounts::default();
        for (i, &r) in reach.iter().enumerate() {
            if !r {
                continue;
            }
            let id = Id(i as u32);
            match self.nodes[i] {
                Node::Const(_) | Node::Var(_) => {}
                Node::Neg(_) => {
                    // A negation used only in sums becomes a subtraction; one that
                    // is itself an output is still written as `-x`.
                    if !self.folds_into_uses(id, &uses) || is_output[i] {
                        c.neg += 1;
                    }
                }
                Node::Add(..) => c.add += 1,
                Node::Mul(..) => c.mul += 1,
                Node::Div(..) => c.div += 1,
                Node::Sin(_) => c.sin += 1,
                Node::Cos(_) => c.cos += 1,
                Node::Sqrt(_) => c.sqrt += 1,
                Node::Atan2(..) => c.atan2 += 1,
                Node::Sign(_) => c.sign += 1,
            }
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substitute_folds_zero_parameters_away() {
        let mut g = Graph::new();
        let (q, p0, p1) = (g.var("q[0]"), g.var("p[0]"), g.var("p[1]"));
        // f = sin(q) p0 + cos(q) p1 p0 + p1
        let s = g.sin(q);
        let c = g.cos(q);
        let a = g.mul(s, p0);
        let b0 = g.mul(c, p1);
        let b = g.mul(b0, p0);
        let f = g.sum([a, b, p1]);
        let out = g.substitute(&[f], &[(p0, 0.0), (p1, 2.5)]);
        // Only the constant 2.5 is left.
        assert_eq!(g.as_const(out[0]), Some(2.5));
        let out = g.substitute(&[f], &[(p0, 2.0)]);
        for x in [0.3f64, -1.2, 2.0] {
            let want = x.sin() * 2.0 + x.cos() * 0.7 * 2.0 + 0.7;
            let got = g.eval(&out, &[x, 0.0, 0.7])[0];
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
        // The original is untouched.
        assert!(
            (g.eval(&[f], &[0.3, 2.0, 0.7])[0] - (0.3f64.sin() * 2.0 + 0.3f64.cos() * 1.4 + 0.7))
                .abs()
                < 1e-15
        );
    }

    #[test]
    fn hash_consing_shares_nodes() {
        let mut g = Graph::new();
        let x = g.var("x");
        let y = g.var("y");
        let a = g.mul(x, y);
        let b = g.mul(y, x);
        assert_eq!(a, b);
        let n = g.len();
        let _ = g.add(a, b);
        let _ = g.add(b, a);
        assert_eq!(g.len(), n + 1);
    }

    #[test]
    fn identities_fold() {
        let mut g = Graph::new();
        let x = g.var("x");
        let zero = g.zero();
        let one = g.one();
        assert_eq!(g.mul(x, zero), zero);
        assert_eq!(g.mul(x, one), x);
        assert_eq!(g.add(x, zero), x);
        let nx = g.neg(x);
        assert_eq!(g.neg(nx), x);
        assert_eq!(g.add(x, nx), zero);
        let h = g.constant(FRAC_PI_2);
        let c = g.cos(h);
        assert_eq!(g.as_const(c), Some(0.0));
        let three_halves = g.constant(-3.0 * FRAC_PI_2);
        let s = g.sin(three_halves);
        assert_eq!(g.as_const(s), Some(1.0));
    }

    #[test]
    fn offsets_of_right_angles_need_no_addition() {
        let mut g = Graph::new();
        let q = g.var("q");
        let (s, c) = g.sin_cos_offset(q, -FRAC_PI_2);
        // sin(q - 90deg) = -cos q, cos(q - 90deg) = sin q
        let cq = g.cos(q);
        let sq = g.sin(q);
        assert_eq!(s, g.neg(cq));
        assert_eq!(c, sq);
    }

    #[test]
    fn derivative_matches_finite_difference() {
        let mut g = Graph::new();
        let x = g.var("x");
        let y = g.var("y");
        // f = sin(x) * y / (1 + x^2) + atan2(y, x) + sqrt(x*x + y*y) - cos(x*y)
        let sx = g.sin(x);
        let num = g.mul(sx, y);
        let xx = g.mul(x, x);
        let one = g.one();
        let den = g.add(one, xx);
        let t1 = g.div(num, den);
        let t2 = g.atan2(y, x);
        let yy = g.mul(y, y);
        let r2 = g.add(xx, yy);
        let t3 = g.sqrt(r2);
        let xy = g.mul(x, y);
        let t4 = g.cos(xy);
        let s = g.add(t1, t2);
        let s = g.add(s, t3);
        let f = g.sub(s, t4);
        let dfdx = g.diff(f, x);
        let dfdy = g.diff(f, y);
        let p = [0.7, -1.3];
        let h = 1e-6;
        let fd = |g: &Graph, dx: f64, dy: f64| {
            (g.eval(&[f], &[p[0] + dx, p[1] + dy])[0] - g.eval(&[f], &[p[0] - dx, p[1] - dy])[0])
                / (2.0 * h)
        };
        let got = g.eval(&[dfdx, dfdy], &p);
        assert!((got[0] - fd(&g, h, 0.0)).abs() < 1e-8, "{got:?}");
        assert!((got[1] - fd(&g, 0.0, h)).abs() < 1e-8, "{got:?}");
    }

    #[test]
    fn counts_fold_negations_into_subtractions() {
        let mut g = Graph::new();
        let x = g.var("x");
        let y = g.var("y");
        let d = g.sub(x, y);
        let c = g.count_ops(&[d]);
        assert_eq!((c.add, c.neg), (1, 0));
        let ny = g.neg(y);
        let c = g.count_ops(&[ny]);
        assert_eq!(c.neg, 1);
    }
}
