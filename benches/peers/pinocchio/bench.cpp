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
// computeCoriolisMatrix * qd, aba, computeJointTorqueRegressor * (dynamic
// parameters) + armature * qdd, computeRNEADerivatives, computeABADerivatives
// and computeMinverse, and compares them with dhgen's numbers stored
// there, to 1e-9 of max(1, largest |entry|). Any mismatch: a message per
// quantity and exit status 1, before anything is timed.
//
// Then, for every robot of --time, it times each function at the first state:
// a warm-up of 0.2 s per function, then --batches batches (default 100) of N
// back-to-back calls, N chosen so that one batch lasts about --batch-us
// (default 2000 us), run in --rounds (default 5) round-robin passes over the
// functions; the figure is the median over batches of (batch time / N), in ns
// per call (criterion's figure for dhgen is a median over samples likewise).
// The model and state files, the check and this timing protocol live in
// model_io.hpp and timing.hpp, shared with codegen.cpp.
//
// Built twice by setup.sh from this one file:
//   bench_header: every Pinocchio template instantiated here, from the headers,
//                 at -O3 -march=native (Pinocchio's best case on this CPU);
//   bench_lib:    -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, so the calls go to
//                 the wheel's precompiled libpinocchio_default.so (the extern
//                 templates take Eigen::Ref<const VectorXd> for most
//                 algorithms, VectorXd for computeFrameJacobian and the
//                 regressor; the calls below use exactly those types).

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <memory>

#include "model_io.hpp"
#include "timing.hpp"

#ifndef BENCH_VARIANT
#define BENCH_VARIANT "header"
#endif
#ifndef BENCH_FLAGS
#define BENCH_FLAGS ""
#endif

using In = Eigen::Ref<const VectorXd>;
using Matrix6x = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Pinocchio's numbers at one state, in dhgen's layout (row-major matrices).
static State evaluate(const Robot &r, pin::Data &data, const State &s) {
  const pin::Model &m = r.model;
  const int n = m.nv;
  const VectorXd &q = s.at("q"), &qd = s.at("qd"), &qdd = s.at("qdd"), &tau = s.at("tau");
  const In qi(q), qdi(qd), qddi(qdd), taui(tau);
  State out;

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

  // The derivatives (Carpentier & Mansard 2018). D^-1: Pinocchio fills its
  // upper triangle only.
  pin::computeRNEADerivatives(m, data, qi, qdi, qddi);
  out["rnea_dq"] = rowmajor(data.dtau_dq);
  out["rnea_dqd"] = rowmajor(data.dtau_dv);
  pin::computeABADerivatives(m, data, qi, qdi, taui);
  out["aba_dq"] = rowmajor(data.ddq_dq);
  out["aba_dqd"] = rowmajor(data.ddq_dv);
  pin::computeMinverse(m, data, qi);
  MatrixXd Minv = data.Minv;
  Minv.triangularView<Eigen::StrictlyLower>() = Minv.transpose();
  out["mass_matrix_inverse"] = rowmajor(Minv);
  return out;
}

int main(int argc, char **argv) {
  const Options o = parse_options(argc, argv);

  std::printf("Pinocchio %s, %s build (%s)\n", PINOCCHIO_VERSION, BENCH_VARIANT, BENCH_FLAGS);

  // ------------------------------------------------ correctness, before any timing
  std::ostringstream check_json;
  const auto make_eval = [](const Robot &r) -> Evaluator {
    auto data = std::make_shared<pin::Data>(r.model);
    return [&r, data](const State &s) { return evaluate(r, *data, s); };
  };
  if (!check_robots(o.data_dir, o.check, QUANTITIES, "Pinocchio", make_eval, check_json)) return 1;
  if (o.check_only) return 0;

  // ------------------------------------------------ timing
  std::ostringstream time_json;
  for (size_t ri = 0; ri < o.timed.size(); ++ri) {
    const std::string &name = o.timed[ri];
    Robot r = load_model(o.data_dir + "/" + name + ".model");
    const pin::Model &m = r.model;
    pin::Data data(m);
    const auto states = load_states(o.data_dir + "/" + name + ".states");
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
    add("inverse_dynamics_derivatives", "computeRNEADerivatives",
        [&] { pin::computeRNEADerivatives(m, data, qi, qdi, qddi); }, &data);
    add("mass_matrix_inverse", "computeMinverse", [&] { pin::computeMinverse(m, data, qi); }, &data);
    add("forward_dynamics_derivatives", "computeABADerivatives",
        [&] { pin::computeABADerivatives(m, data, qi, qdi, taui); }, &data);
    time_all(benches, o.batches, o.rounds, o.batch_us);
    report_timings(name, benches, ri == 0, time_json);
  }

  if (!o.out_path.empty())
    write_results(o.out_path, PINOCCHIO_VERSION, BENCH_VARIANT, BENCH_FLAGS, TOL, check_json.str(),
                  time_json.str());
  return 0;
}
