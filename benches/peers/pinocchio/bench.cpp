// Pinocchio side of dhgen's peer benchmark.
//
//   bench --data DIR --out RESULTS.json [--check ROBOT,...] [--time ROBOT,...]
//         [--batches N] [--rounds R] [--batch-us U] [--check-only]
//
// For every robot of --check it rebuilds the Pinocchio model that
// export_model.py wrote (DIR/<robot>.model: joints RZ/PZ, placements,
// inertias, armature, tool frame, gravity) with the C++ API, evaluates at
// every state of DIR/<robot>.states the tool pose, the tool Jacobian
// (LOCAL_WORLD_ALIGNED), rnea, crba, computeGeneralizedGravity,
// computeCoriolisMatrix * qd, aba and computeJointTorqueRegressor * (dynamic
// parameters) + armature * qdd, and compares them with dhgen's numbers stored
// there, to 1e-9 of max(1, largest |entry|). Any mismatch: a message per
// quantity and exit status 1, before anything is timed.
//
// Then, for every robot of --time, it times each function at the first state:
// a warm-up of 0.2 s per function, then --batches batches (default 100) of N
// back-to-back calls, N chosen so that one batch lasts about --batch-us
// (default 2000 us), run in --rounds (default 5) round-robin passes over the
// functions; the figure is the median over batches of (batch time / N), in ns
// per call (criterion's figure for dhgen is a median over samples likewise).
//
// Built twice by setup.sh from this one file:
//   bench_header: every Pinocchio template instantiated here, from the headers,
//                 at -O3 -march=native (Pinocchio's best case on this CPU);
//   bench_lib:    -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the calls go to
//                 the wheel's precompiled libpinocchio_default.so (the extern
//                 templates take Eigen::Ref<const VectorXd> for most
//                 algorithms, VectorXd for computeFrameJacobian and the
//                 regressor; the calls below use exactly those types).

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <algorithm>
#include <chrono>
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

#ifndef BENCH_VARIANT
#define BENCH_VARIANT "header"
#endif
#ifndef BENCH_FLAGS
#define BENCH_FLAGS ""
#endif

namespace pin = pinocchio;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using In = Eigen::Ref<const VectorXd>;
using Matrix6x = Eigen::Matrix<double, 6, Eigen::Dynamic>;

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
    // q qd qdd tau + 8 quantities
    for (int k = 0; k < 12; ++k) {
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

// Pinocchio's numbers at one state, in dhgen's layout (row-major matrices).
static State evaluate(const Robot &r, pin::Data &data, const State &s) {
  const pin::Model &m = r.model;
  const int n = m.nv;
  const VectorXd &q = s.at("q"), &qd = s.at("qd"), &qdd = s.at("qdd"), &tau = s.at("tau");
  const In qi(q), qdi(qd), qddi(qdd), taui(tau);
  State out;
  auto rowmajor = [](const MatrixXd &M) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R = M;
    return VectorXd(Eigen::Map<const VectorXd>(R.data(), R.size()));
  };

  pin::forwardKinematics(m, data, qi);
  const pin::SE3 &T = pin::updateFramePlacement(m, data, r.tool);
  out["fk"] = rowmajor(T.toHomogeneousMatrix());

  Matrix6x J = Matrix6x::Zero(6, n);
  pin::computeFrameJacobian(m, data, q, r.tool, pin::LOCAL_WORLD_ALIGNED, J);
  out["jacobian"] = rowmajor(J);

  MatrixXd M = pin::crba(m, data, qi);
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();  // crba fills the upper triangle
  out["mass_matrix"] = rowmajor(M);

  out["gravity"] = pin::computeGeneralizedGravity(m, data, qi);
  out["rnea"] = pin::rnea(m, data, qi, qdi, qddi);
  out["coriolis_times_qd"] = pin::computeCoriolisMatrix(m, data, qi, qdi) * qd;

  const MatrixXd Y = pin::computeJointTorqueRegressor(m, data, q, qd, qdd);
  VectorXd pi(10 * n);
  for (int j = 0; j < n; ++j) pi.segment<10>(10 * j) = m.inertias[j + 1].toDynamicParameters();
  out["regressor_times_params"] = Y * pi + m.armature.cwiseProduct(qdd);

  out["aba"] = pin::aba(m, data, qi, qdi, taui);
  return out;
}

static const std::vector<std::string> QUANTITIES = {
    "fk", "jacobian", "mass_matrix", "gravity", "rnea", "coriolis_times_qd",
    "regressor_times_params", "aba"};

// dhgen's name of each quantity (the expected values are dhgen's).
static const std::map<std::string, std::string> DHGEN_NAME = {
    {"fk", "fk"},
    {"jacobian", "jacobian"},
    {"mass_matrix", "mass_matrix"},
    {"gravity", "gravity_torques"},
    {"rnea", "inverse_dynamics (FV = FC = 0)"},
    {"coriolis_times_qd", "coriolis_matrix * qd"},
    {"regressor_times_params", "regressor * p"},
    {"aba", "forward_dynamics"}};

static double rel_err(const VectorXd &got, const VectorXd &want) {
  if (got.size() != want.size()) return INFINITY;
  if (want.size() == 0) return 0.0;
  const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
  return (got - want).cwiseAbs().maxCoeff() / scale;
}

// ---------------------------------------------------------------- timing

static inline void clobber(const void *p) { asm volatile("" : : "g"(p) : "memory"); }

using clk = std::chrono::steady_clock;
static double secs(clk::duration d) { return std::chrono::duration<double>(d).count(); }

// One batch: N back-to-back calls, ns per call. F is the lambda's own type, so
// the calls are inlined in this loop; the std::function wrapper costs one
// indirect call per batch, not per call.
template <class F>
static std::function<double(long)> batch_runner(F f, const void *sink) {
  return [f, sink](long N) mutable {
    const auto t = clk::now();
    for (long i = 0; i < N; ++i) {
      f();
      clobber(sink);
    }
    return secs(clk::now() - t) * 1e9 / double(N);
  };
}

struct Bench {
  const char *key, *pinocchio;
  std::function<double(long)> run;
  long calls_per_batch = 0;
  std::vector<double> per_call_ns;
};

// Warm-up (0.2 s per function, which also sizes N to about batch_us per
// batch), then `rounds` round-robin passes over all functions, each running
// batches/rounds batches of one function: a spell of load from elsewhere on
// the machine is spread over every function instead of hitting one.
static void time_all(std::vector<Bench> &benches, int batches, int rounds, double batch_us) {
  for (auto &b : benches) {
    long calls = 0;
    const auto t0 = clk::now();
    while (secs(clk::now() - t0) < 0.2) {
      b.run(64);
      calls += 64;
    }
    const double per_call = secs(clk::now() - t0) / double(calls);
    b.calls_per_batch = std::max(1L, long(batch_us * 1e-6 / per_call));
  }
  const int per_round = std::max(1, batches / rounds);
  for (int r = 0; r < rounds; ++r)
    for (auto &b : benches)
      for (int k = 0; k < per_round; ++k) b.per_call_ns.push_back(b.run(b.calls_per_batch));
  for (auto &b : benches) std::sort(b.per_call_ns.begin(), b.per_call_ns.end());
}

int main(int argc, char **argv) {
  std::string data_dir, out_path;
  std::vector<std::string> check = {"excavator5", "ur5", "puma560"}, timed = check;
  int batches = 100, rounds = 5;
  double batch_us = 2000;
  bool check_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) fail("missing value after " + a);
      return argv[++i];
    };
    if (a == "--data") data_dir = next();
    else if (a == "--out") out_path = next();
    else if (a == "--check") check = split(next(), ',');
    else if (a == "--time") timed = split(next(), ',');
    else if (a == "--batches") batches = std::atoi(next().c_str());
    else if (a == "--batch-us") batch_us = std::atof(next().c_str());
    else if (a == "--rounds") rounds = std::atoi(next().c_str());
    else if (a == "--check-only") check_only = true;
    else fail("unknown argument " + a);
  }
  if (data_dir.empty()) fail("--data DIR is required");
  if (batches < 1 || rounds < 1) fail("--batches and --rounds must be >= 1");

  std::printf("Pinocchio %s, %s build (%s)\n", PINOCCHIO_VERSION, BENCH_VARIANT, BENCH_FLAGS);

  // ------------------------------------------------ correctness, before any timing
  std::ostringstream check_json;
  bool ok = true;
  for (size_t ri = 0; ri < check.size(); ++ri) {
    const std::string &name = check[ri];
    Robot r = load_model(data_dir + "/" + name + ".model");
    pin::Data data(r.model);
    const auto states = load_states(data_dir + "/" + name + ".states");
    std::map<std::string, double> worst;
    for (const auto &q : QUANTITIES) worst[q] = 0.0;
    for (const auto &s : states) {
      const State got = evaluate(r, data, s);
      for (const auto &q : QUANTITIES) worst[q] = std::max(worst[q], rel_err(got.at(q), s.at(q)));
    }
    std::printf("check %-10s %zu states, max error Pinocchio vs dhgen:", name.c_str(), states.size());
    check_json << (ri ? ",\n" : "") << "    \"" << name << "\": {\"states\": " << states.size();
    for (const auto &q : QUANTITIES) {
      std::printf(" %s %.1e", q.c_str(), worst[q]);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3e", worst[q]);
      check_json << ", \"" << q << "\": " << buf;
    }
    check_json << "}";
    std::printf("\n");
    for (const auto &q : QUANTITIES) {
      if (!(worst[q] <= TOL)) {
        ok = false;
        std::fprintf(stderr,
                     "MISMATCH %s: Pinocchio %s differs from dhgen's %s by %.3e of max(1, largest "
                     "entry) (tolerance %.0e)\n",
                     name.c_str(), q.c_str(), DHGEN_NAME.at(q).c_str(), worst[q], TOL);
      }
    }
  }
  if (!ok) {
    std::fprintf(stderr, "correctness check FAILED: nothing timed\n");
    return 1;
  }
  std::printf("correctness check passed (tolerance %.0e): Pinocchio's numbers equal dhgen's\n", TOL);
  if (check_only) return 0;

  // ------------------------------------------------ timing
  std::ostringstream time_json;
  for (size_t ri = 0; ri < timed.size(); ++ri) {
    const std::string &name = timed[ri];
    Robot r = load_model(data_dir + "/" + name + ".model");
    const pin::Model &m = r.model;
    pin::Data data(m);
    const auto states = load_states(data_dir + "/" + name + ".states");
    const State &s = states.at(0);
    const VectorXd q = s.at("q"), qd = s.at("qd"), qdd = s.at("qdd"), tau = s.at("tau");
    const In qi(q), qdi(qd), qddi(qdd), taui(tau);
    const pin::FrameIndex tool = r.tool;
    Matrix6x J = Matrix6x::Zero(6, m.nv);

    std::vector<Bench> benches;
    auto add = [&](const char *key, const char *pinocchio, auto f, const void *sink) {
      benches.push_back(Bench{key, pinocchio, batch_runner(f, sink)});
    };
    add("fk", "forwardKinematics + updateFramePlacement(tool)",
        [&] {
          pin::forwardKinematics(m, data, qi);
          pin::updateFramePlacement(m, data, tool);
        },
        &data);
    add("jacobian", "computeFrameJacobian(tool, LOCAL_WORLD_ALIGNED)",
        [&] { pin::computeFrameJacobian(m, data, q, tool, pin::LOCAL_WORLD_ALIGNED, J); }, J.data());
    add("inverse_dynamics", "rnea", [&] { pin::rnea(m, data, qi, qdi, qddi); }, &data);
    add("mass_matrix", "crba", [&] { pin::crba(m, data, qi); }, &data);
    add("coriolis_matrix", "computeCoriolisMatrix", [&] { pin::computeCoriolisMatrix(m, data, qi, qdi); },
        &data);
    add("gravity_torques", "computeGeneralizedGravity", [&] { pin::computeGeneralizedGravity(m, data, qi); },
        &data);
    add("forward_dynamics", "aba", [&] { pin::aba(m, data, qi, qdi, taui); }, &data);
    add("regressor", "computeJointTorqueRegressor",
        [&] { pin::computeJointTorqueRegressor(m, data, q, qd, qdd); }, &data);
    time_all(benches, batches, rounds, batch_us);

    time_json << (ri ? ",\n" : "") << "    \"" << name << "\": {";
    for (size_t k = 0; k < benches.size(); ++k) {
      const Bench &b = benches[k];
      const auto &v = b.per_call_ns;
      const double med = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      std::printf("time  %-10s %-17s %-48s median %8.1f ns  (min %.1f, max %.1f; %zu batches x %ld calls)\n",
                  name.c_str(), b.key, b.pinocchio, med, v.front(), v.back(), v.size(), b.calls_per_batch);
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "\"%s\": {\"pinocchio\": \"%s\", \"median_ns\": %.3f, \"min_ns\": %.3f, "
                    "\"max_ns\": %.3f, \"batches\": %zu, \"calls_per_batch\": %ld}",
                    b.key, b.pinocchio, med, v.front(), v.back(), v.size(), b.calls_per_batch);
      time_json << (k ? ", " : "") << buf;
    }
    std::fflush(stdout);
    time_json << "}";
  }

  if (!out_path.empty()) {
    std::ofstream o(out_path);
    o << "{\n  \"pinocchio_version\": \"" << PINOCCHIO_VERSION << "\",\n  \"variant\": \"" << BENCH_VARIANT
      << "\",\n  \"compiler\": \"g++ " << __VERSION__ << "\",\n  \"flags\": \"" << BENCH_FLAGS
      << "\",\n  \"tolerance\": " << TOL << ",\n  \"check\": {\n"
      << check_json.str() << "\n  },\n  \"timing\": {\n"
      << time_json.str() << "\n  }\n}\n";
    std::printf("wrote %s\n", out_path.c_str());
  }
  return 0;
}
