// The C++ side of the Pinocchio peer benchmark, shared by bench.cpp and
// codegen.cpp: the command line, the model and state files export_model.py
// writes (DIR/<robot>.model, DIR/<robot>.states) and the correctness check
// against dhgen's numbers stored in the state files.
//
// Include it after the Pinocchio headers of the program (codegen.cpp needs
// pinocchio/codegen/cppadcg-algo.hpp first of all).

#pragma once

#include <pinocchio/multibody.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;

static const double TOL = 1e-9;

[[noreturn]] static void fail(const std::string &msg) {
  std::fprintf(stderr, "error: %s\n", msg.c_str());
  std::exit(2);
}

static std::vector<std::string> split(const std::string &s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// ---------------------------------------------------------------- command line

//   --data DIR --out RESULTS.json [--check ROBOT,...] [--time ROBOT,...]
//   [--batches N] [--rounds R] [--batch-us U] [--check-only]
// plus the program's own options: `extra(arg, next)` returns true when it took
// `arg` (calling next() for its value).
struct Options {
  std::string data_dir, out_path;
  std::vector<std::string> check = {"excavator5", "ur5", "puma560"}, timed = check;
  int batches = 100, rounds = 5;
  double batch_us = 2000;
  bool check_only = false;
};

static Options parse_options(
    int argc, char **argv,
    const std::function<bool(const std::string &, const std::function<std::string()> &)> &extra = {}) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::function<std::string()> next = [&]() -> std::string {
      if (i + 1 >= argc) fail("missing value after " + a);
      return argv[++i];
    };
    if (a == "--data") o.data_dir = next();
    else if (a == "--out") o.out_path = next();
    else if (a == "--check") o.check = split(next(), ',');
    else if (a == "--time") o.timed = split(next(), ',');
    else if (a == "--batches") o.batches = std::atoi(next().c_str());
    else if (a == "--batch-us") o.batch_us = std::atof(next().c_str());
    else if (a == "--rounds") o.rounds = std::atoi(next().c_str());
    else if (a == "--check-only") o.check_only = true;
    else if (!(extra && extra(a, next))) fail("unknown argument " + a);
  }
  if (o.data_dir.empty()) fail("--data DIR is required");
  if (o.batches < 1 || o.rounds < 1) fail("--batches and --rounds must be >= 1");
  return o;
}

// ---------------------------------------------------------------- the model file

static double num(std::istream &in, const std::string &where) {
  std::string tok;
  if (!(in >> tok)) fail(where + ": unexpected end of file");
  char *end = nullptr;
  double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0') fail(where + ": not a number: " + tok);
  return v;
}

static void expect(std::istream &in, const std::string &word, const std::string &where) {
  std::string tok;
  if (!(in >> tok) || tok != word) fail(where + ": expected '" + word + "', got '" + tok + "'");
}

static pin::SE3 read_se3(std::istream &in, const std::string &where) {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = num(in, where);
  for (int k = 0; k < 3; ++k) p[k] = num(in, where);
  return pin::SE3(R, p);
}

struct Robot {
  std::string name;
  pin::Model model;
  pin::FrameIndex tool = 0;
};

static Robot load_model(const std::string &path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  Robot r;
  expect(in, "pinocchio-peer-model", path);
  expect(in, "1", path);
  expect(in, "name", path);
  in >> r.name;
  expect(in, "nq", path);
  const int n = static_cast<int>(num(in, path));
  expect(in, "gravity", path);
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) g[k] = num(in, path);
  std::vector<double> armature;
  for (int i = 0; i < n; ++i) {
    expect(in, "joint", path);
    std::string jname, kind;
    in >> jname >> kind;
    const auto parent = static_cast<pin::JointIndex>(num(in, path));
    const pin::SE3 placement = read_se3(in, path);
    const double mass = num(in, path);
    Eigen::Vector3d lever;
    for (int k = 0; k < 3; ++k) lever[k] = num(in, path);
    Eigen::Matrix3d I;
    for (int rr = 0; rr < 3; ++rr)
      for (int c = 0; c < 3; ++c) I(rr, c) = num(in, path);
    armature.push_back(num(in, path));
    pin::JointIndex jid;
    if (kind == "RZ")
      jid = r.model.addJoint(parent, pin::JointModelRZ(), placement, jname);
    else if (kind == "PZ")
      jid = r.model.addJoint(parent, pin::JointModelPZ(), placement, jname);
    else
      fail(path + ": unknown joint type " + kind);
    r.model.appendBodyToJoint(jid, pin::Inertia(mass, lever, pin::Symmetric3(I)),
                              pin::SE3::Identity());
  }
  expect(in, "tool", path);
  const auto tool_parent = static_cast<pin::JointIndex>(num(in, path));
  const pin::SE3 tool_placement = read_se3(in, path);
  r.tool = r.model.addFrame(pin::Frame("tool", tool_parent, tool_placement, pin::OP_FRAME), false);
  r.model.armature = Eigen::Map<VectorXd>(armature.data(), n);
  r.model.gravity.linear(g);
  if (r.model.nq != n || r.model.nv != n) fail(path + ": nq/nv mismatch");
  return r;
}

// ---------------------------------------------------------------- the state file

// Every quantity of the state file, in its order.
static const std::vector<std::string> QUANTITIES = {
    "fk", "jacobian", "mass_matrix", "gravity", "rnea", "coriolis_times_qd",
    "regressor_times_params", "aba", "rnea_dq", "rnea_dqd", "mass_matrix_inverse", "aba_dq",
    "aba_dqd"};

// dhgen's name of each quantity (the expected values are dhgen's).
static const std::map<std::string, std::string> DHGEN_NAME = {
    {"fk", "fk"},
    {"jacobian", "jacobian"},
    {"mass_matrix", "mass_matrix"},
    {"gravity", "gravity_torques"},
    {"rnea", "inverse_dynamics (FV = FC = 0)"},
    {"coriolis_times_qd", "coriolis_matrix * qd"},
    {"regressor_times_params", "regressor * p"},
    {"aba", "forward_dynamics"},
    {"rnea_dq", "inverse_dynamics_derivatives .0"},
    {"rnea_dqd", "inverse_dynamics_derivatives .1"},
    {"mass_matrix_inverse", "mass_matrix_inverse"},
    {"aba_dq", "forward_dynamics_derivatives .0"},
    {"aba_dqd", "forward_dynamics_derivatives .1"}};

using State = std::map<std::string, VectorXd>;

static std::vector<State> load_states(const std::string &path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  expect(in, "pinocchio-peer-states", path);
  expect(in, "1", path);
  expect(in, "states", path);
  const int count = static_cast<int>(num(in, path));
  std::vector<State> states;
  std::string tok;
  for (int s = 0; s < count; ++s) {
    expect(in, "state", path);
    num(in, path);
    State st;
    // q qd qdd tau, then the quantities
    for (size_t k = 0; k < 4 + QUANTITIES.size(); ++k) {
      std::string key;
      in >> key;
      const int len = static_cast<int>(num(in, path));
      VectorXd v(len);
      for (int i = 0; i < len; ++i) v[i] = num(in, path + " " + key);
      st[key] = v;
    }
    states.push_back(std::move(st));
  }
  return states;
}

// A matrix in dhgen's layout: its entries row by row.
static VectorXd rowmajor(const MatrixXd &M) {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R = M;
  return VectorXd(Eigen::Map<const VectorXd>(R.data(), R.size()));
}

static double rel_err(const VectorXd &got, const VectorXd &want) {
  if (got.size() != want.size()) return INFINITY;
  if (want.size() == 0) return 0.0;
  const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
  return (got - want).cwiseAbs().maxCoeff() / scale;
}

// ---------------------------------------------------------------- the check

// For every robot of `robots`: loads its model and states, asks `make_eval`
// for the robot's evaluator (state -> the `quantities` in dhgen's layout),
// evaluates at every state, prints the largest error per quantity, and
// appends the robot's entry of the results file's "check" object to `json`.
// Returns false (after a MISMATCH line per quantity on stderr) if any error
// exceeds TOL. `who` names the numbers checked ("Pinocchio").
using Evaluator = std::function<State(const State &)>;

static bool check_robots(const std::string &data_dir, const std::vector<std::string> &robots,
                         const std::vector<std::string> &quantities, const std::string &who,
                         const std::function<Evaluator(const Robot &)> &make_eval,
                         std::ostringstream &json) {
  bool ok = true;
  for (size_t ri = 0; ri < robots.size(); ++ri) {
    const std::string &name = robots[ri];
    const Robot r = load_model(data_dir + "/" + name + ".model");
    const auto states = load_states(data_dir + "/" + name + ".states");
    const Evaluator eval = make_eval(r);
    std::map<std::string, double> worst;
    for (const auto &q : quantities) worst[q] = 0.0;
    for (const auto &s : states) {
      const State got = eval(s);
      for (const auto &q : quantities) worst[q] = std::max(worst[q], rel_err(got.at(q), s.at(q)));
    }
    std::printf("check %-10s %zu states, max error %s vs dhgen:", name.c_str(), states.size(), who.c_str());
    json << (ri ? ",\n" : "") << "    \"" << name << "\": {\"states\": " << states.size();
    for (const auto &q : quantities) {
      std::printf(" %s %.1e", q.c_str(), worst[q]);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3e", worst[q]);
      json << ", \"" << q << "\": " << buf;
    }
    json << "}";
    std::printf("\n");
    std::fflush(stdout);
    for (const auto &q : quantities) {
      if (!(worst[q] <= TOL)) {
        ok = false;
        std::fprintf(stderr,
                     "MISMATCH %s: %s %s differs from dhgen's %s by %.3e of max(1, largest "
                     "entry) (tolerance %.0e)\n",
                     name.c_str(), who.c_str(), q.c_str(), DHGEN_NAME.at(q).c_str(), worst[q], TOL);
      }
    }
  }
  if (!ok) {
    std::fprintf(stderr, "correctness check FAILED: nothing timed\n");
    return false;
  }
  std::printf("correctness check passed (tolerance %.0e): %s's numbers equal dhgen's\n", TOL, who.c_str());
  return true;
}
