// Code-generated Pinocchio (Pinocchio + CppADCodeGen), the third build of
// dhgen's Pinocchio peer benchmark.
//
//   bench_codegen --data DIR --out RESULTS.json [--check ROBOT,...] [--time ROBOT,...]
//                 [--work DIR] [--gcc PATH] [--batches N] [--rounds R] [--batch-us U]
//                 [--check-only]
//
// For every robot of --check it rebuilds the Pinocchio model of DIR/<robot>.model
// (model_io.hpp, as bench.cpp does) and, for each of six algorithms, with
// Pinocchio's own code generators (pinocchio/codegen/cppadcg-algo.hpp):
//
//   inverse_dynamics              CodeGenRNEA             x = [q; qd; qdd]  y = tau
//   mass_matrix                   CodeGenCRBA             x = q             y = upper triangle of M, row by row
//   forward_dynamics              CodeGenABA              x = [q; qd; tau]  y = qdd
//   inverse_dynamics_derivatives  CodeGenRNEADerivatives  x = [q; qd; qdd]  y = [dtau/dq; dtau/dqd; dtau/dqdd]
//   mass_matrix_inverse           CodeGenMinv             x = q             y = upper triangle of M^-1, row by row
//   forward_dynamics_derivatives  CodeGenABADerivatives   x = [q; qd; tau]  y = [dqdd/dq; dqdd/dqd; dqdd/dtau]
//
// (the derivative blocks are nv x nv, row-major), it
//  1. generates the C code: the class's constructor and initLib() (CppAD
//     records the algorithm on the robot's model, optimizes the tape), then the
//     C sources of the zero-order forward function, written to
//     --work/<robot>/<algorithm>/src/; only the function itself: the CppAD
//     Jacobian that CodeGenRNEA and CodeGenABA would also generate by default
//     is switched off (the derivatives are the two *Derivatives classes);
//  2. compiles it with gcc -O3 -march=native (the flags of bench_header; the
//     default of Pinocchio's compileLib() is -Ofast) into
//     --work/<robot>/<algorithm>/cg_<algorithm>_<robot>.so and loads it;
//  3. evaluates it (evalFunction, one stacked input vector x) at every state of
//     DIR/<robot>.states and compares with dhgen's numbers there, to 1e-9 of
//     max(1, largest |entry|) (model_io.hpp). Any mismatch: a message per
//     quantity and exit status 1, before anything is timed.
// The seconds spent in 1 and in 2 are recorded per robot and algorithm.
//
// Then, for every robot of --time (each must be in --check: only checked
// functions are timed), it times evalFunction(x) of the six generated
// functions at the first state, with bench.cpp's protocol (timing.hpp). The
// results file has bench.cpp's shape (variant "codegen", the timing keys are
// bench.cpp's), plus "generated_c" (compiler and flags of the generated code)
// and "codegen" (the generation and compile seconds and the size of the C
// sources per robot and algorithm).

#include <pinocchio/codegen/cppadcg-algo.hpp>

#include <cppad/cg/configure.hpp>

#include <filesystem>
#include <memory>

#include "model_io.hpp"
#include "timing.hpp"

#ifndef BENCH_FLAGS
#define BENCH_FLAGS ""
#endif

namespace fs = std::filesystem;

// The flags the generated C is compiled with.
static const std::vector<std::string> GENERATED_C_FLAGS = {"-O3", "-march=native"};

struct BuildTimes {
  double generate_s = 0, compile_s = 0, load_s = 0;
  size_t c_bytes = 0;
};

// Generates the C sources of a model library (CppADCodeGen keeps them for the
// compile step), so that generating and compiling can be timed apart.
// (ModelLibraryCSourceGen::saveSources does not compile with CppADCodeGen
// 2.4.3: it calls ModelCSourceGen::getSources() without its arguments.)
struct SourceGenerator : CppAD::cg::ModelLibraryProcessor<double> {
  using CppAD::cg::ModelLibraryProcessor<double>::ModelLibraryProcessor;
  // Generates, writes the files to `dir`, returns their total size in bytes.
  size_t generate(CppAD::cg::ModelCSourceGen<double> &model, const std::string &dir) {
    size_t bytes = 0;
    for (const auto *sources : {&getSources(model), &getLibrarySources()})
      for (const auto &[file, text] : *sources) {
        std::ofstream(dir + "/" + file) << text;
        bytes += text.size();
      }
    return bytes;
  }
};

// One of Pinocchio's CodeGen classes with its generate / compile / load steps
// driven from here (the paths, gcc's flags) and its input x and output y
// reachable.
template <class G>
struct Generated : G {
  using Base = pin::CodeGenBase<double>;

  Generated(const pin::Model &model, const std::string &function, const std::string &library)
      : G(model, function, library) {
    this->build_jacobian = false;
  }

  // Returns the size of the C sources in bytes.
  size_t generate(const std::string &src_dir) {
    this->initLib();
    return SourceGenerator(*this->libcgen_ptr).generate(*this->cgen_ptr, src_dir);
  }

  void compile(const std::string &gcc, const std::string &tmp_dir) {
    CppAD::cg::GccCompiler<double> compiler(gcc);
    compiler.setCompileFlags(GENERATED_C_FLAGS);
    compiler.setTemporaryFolder(tmp_dir);
    this->dynamicLibManager_ptr->createDynamicLibrary(compiler, false);
  }

  void load() { this->loadLib(false); }

  // Pinocchio's evalFunction on the stacked input (CodeGenBase's: the
  // classes' own overloads copy q, v, a into x first and y out into matrices).
  void eval(const VectorXd &x) { Base::evalFunction(x); }
  const VectorXd &out() const { return this->y; }
};

// The six generated functions of one robot.
struct RobotCodegen {
  std::unique_ptr<Generated<pin::CodeGenRNEA<double>>> rnea;
  std::unique_ptr<Generated<pin::CodeGenCRBA<double>>> crba;
  std::unique_ptr<Generated<pin::CodeGenABA<double>>> aba;
  std::unique_ptr<Generated<pin::CodeGenRNEADerivatives<double>>> rnea_derivatives;
  std::unique_ptr<Generated<pin::CodeGenMinv<double>>> minv;
  std::unique_ptr<Generated<pin::CodeGenABADerivatives<double>>> aba_derivatives;
  std::vector<std::pair<std::string, BuildTimes>> times;  // per timing key, in build order
};

// The timing key, Pinocchio's class and the C function name of each algorithm.
struct Algo {
  const char *key, *cls, *function;
};
static const Algo ALGOS[] = {
    {"inverse_dynamics", "CodeGenRNEA::evalFunction", "rnea"},
    {"mass_matrix", "CodeGenCRBA::evalFunction", "crba"},
    {"forward_dynamics", "CodeGenABA::evalFunction", "aba"},
    {"inverse_dynamics_derivatives", "CodeGenRNEADerivatives::evalFunction", "partial_rnea"},
    {"mass_matrix_inverse", "CodeGenMinv::evalFunction", "minv"},
    {"forward_dynamics_derivatives", "CodeGenABADerivatives::evalFunction", "partial_aba"},
};

// The quantities of the state file the generated functions give.
static const std::vector<std::string> CODEGEN_QUANTITIES = {
    "mass_matrix", "rnea", "aba", "rnea_dq", "rnea_dqd", "mass_matrix_inverse", "aba_dq", "aba_dqd"};

template <class G>
static std::unique_ptr<Generated<G>> build(const pin::Model &model, const Algo &a, const std::string &work,
                                           const std::string &gcc, RobotCodegen &rc) {
  const fs::path dir = fs::absolute(fs::path(work) / model.name / a.function);
  fs::remove_all(dir);
  fs::create_directories(dir / "src");
  BuildTimes t;
  auto t0 = clk::now();
  // The library file: <dir>/cg_<function>_<robot>.so (CodeGenBase appends "_" + model.name).
  auto g = std::make_unique<Generated<G>>(model, a.function, (dir / ("cg_" + std::string(a.function))).string());
  t.c_bytes = g->generate((dir / "src").string());
  t.generate_s = secs(clk::now() - t0);
  t0 = clk::now();
  g->compile(gcc, (dir / "tmp").string());
  t.compile_s = secs(clk::now() - t0);
  t0 = clk::now();
  g->load();
  t.load_s = secs(clk::now() - t0);
  std::printf("codegen %-10s %-29s generated in %6.3f s (%7zu bytes of C), compiled in %6.2f s\n",
              model.name.c_str(), a.key, t.generate_s, t.c_bytes, t.compile_s);
  std::fflush(stdout);
  rc.times.emplace_back(a.key, t);
  return g;
}

static std::unique_ptr<RobotCodegen> build_robot(const Robot &r, const std::string &work, const std::string &gcc) {
  pin::Model model = r.model;
  model.name = r.name;
  auto rc = std::make_unique<RobotCodegen>();
  rc->rnea = build<pin::CodeGenRNEA<double>>(model, ALGOS[0], work, gcc, *rc);
  rc->crba = build<pin::CodeGenCRBA<double>>(model, ALGOS[1], work, gcc, *rc);
  rc->aba = build<pin::CodeGenABA<double>>(model, ALGOS[2], work, gcc, *rc);
  rc->rnea_derivatives = build<pin::CodeGenRNEADerivatives<double>>(model, ALGOS[3], work, gcc, *rc);
  rc->minv = build<pin::CodeGenMinv<double>>(model, ALGOS[4], work, gcc, *rc);
  rc->aba_derivatives = build<pin::CodeGenABADerivatives<double>>(model, ALGOS[5], work, gcc, *rc);
  return rc;
}

static VectorXd stack(const VectorXd &a, const VectorXd &b, const VectorXd &c) {
  VectorXd x(a.size() + b.size() + c.size());
  x << a, b, c;
  return x;
}

// A symmetric matrix from its upper triangle, row by row (CodeGenCRBA's and
// CodeGenMinv's output), in dhgen's layout.
static VectorXd from_upper(const VectorXd &y, int n) {
  MatrixXd M(n, n);
  Eigen::Index k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) M(i, j) = M(j, i) = y[k++];
  if (k != y.size()) fail("upper triangle: unexpected output size");
  return rowmajor(M);
}

// The generated functions' numbers at one state, in dhgen's layout.
static State evaluate(RobotCodegen &g, int n, const State &s) {
  const VectorXd &q = s.at("q"), &qd = s.at("qd"), &qdd = s.at("qdd"), &tau = s.at("tau");
  const VectorXd x_id = stack(q, qd, qdd), x_fd = stack(q, qd, tau);
  const Eigen::Index nn = Eigen::Index(n) * n;
  State out;
  g.rnea->eval(x_id);
  out["rnea"] = g.rnea->out();
  g.crba->eval(q);
  out["mass_matrix"] = from_upper(g.crba->out(), n);
  g.aba->eval(x_fd);
  out["aba"] = g.aba->out();
  g.rnea_derivatives->eval(x_id);  // [dtau/dq; dtau/dqd; dtau/dqdd], row-major blocks
  out["rnea_dq"] = g.rnea_derivatives->out().segment(0, nn);
  out["rnea_dqd"] = g.rnea_derivatives->out().segment(nn, nn);
  g.minv->eval(q);
  out["mass_matrix_inverse"] = from_upper(g.minv->out(), n);
  g.aba_derivatives->eval(x_fd);  // [dqdd/dq; dqdd/dqd; dqdd/dtau], row-major blocks
  out["aba_dq"] = g.aba_derivatives->out().segment(0, nn);
  out["aba_dqd"] = g.aba_derivatives->out().segment(nn, nn);
  return out;
}

static std::string flags_text(const std::vector<std::string> &flags) {
  std::string s;
  for (const auto &f : flags) s += (s.empty() ? "" : " ") + f;
  return s;
}

int main(int argc, char **argv) {
  std::string work = "codegen", gcc = "/usr/bin/gcc";
  const Options o = parse_options(argc, argv, [&](const std::string &a, const std::function<std::string()> &next) {
    if (a == "--work") work = next();
    else if (a == "--gcc") gcc = next();
    else return false;
    return true;
  });
  for (const auto &name : o.check_only ? std::vector<std::string>{} : o.timed)
    if (std::find(o.check.begin(), o.check.end(), name) == o.check.end())
      fail("--time " + name + ": not in --check (only checked functions are timed)");

  const std::string cflags = flags_text(GENERATED_C_FLAGS);
  std::printf("Pinocchio %s, codegen build (%s; CppADCodeGen %s, CppAD %s; generated C: gcc %s)\n",
              PINOCCHIO_VERSION, BENCH_FLAGS, CPPAD_CG_VERSION, CPPAD_PACKAGE_STRING, cflags.c_str());

  // ------------------------------------------------ generate, compile, check; before any timing
  std::map<std::string, std::unique_ptr<RobotCodegen>> generated;
  std::ostringstream check_json;
  const auto make_eval = [&](const Robot &r) -> Evaluator {
    RobotCodegen *g = (generated[r.name] = build_robot(r, work, gcc)).get();
    const int n = r.model.nv;
    return [g, n](const State &s) { return evaluate(*g, n, s); };
  };
  if (!check_robots(o.data_dir, o.check, CODEGEN_QUANTITIES, "Pinocchio codegen", make_eval, check_json))
    return 1;

  std::ostringstream codegen_json;
  codegen_json << "  \"generated_c\": {\"compiler\": \"" << gcc << "\", \"flags\": \"" << cflags
               << "\", \"cppadcg\": \"" << CPPAD_CG_VERSION << "\", \"cppad\": \"" << CPPAD_PACKAGE_STRING
               << "\"},\n  \"codegen\": {\n";
  for (size_t ri = 0; ri < o.check.size(); ++ri) {
    const auto &times = generated.at(o.check[ri])->times;
    codegen_json << (ri ? ",\n" : "") << "    \"" << o.check[ri] << "\": {";
    for (size_t k = 0; k < times.size(); ++k) {
      const BuildTimes &t = times[k].second;
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "\"%s\": {\"generate_s\": %.3f, \"compile_s\": %.3f, \"load_s\": %.4f, \"c_bytes\": %zu}",
                    times[k].first.c_str(), t.generate_s, t.compile_s, t.load_s, t.c_bytes);
      codegen_json << (k ? ", " : "") << buf;
    }
    codegen_json << "}";
  }
  codegen_json << "\n  },\n";
  if (o.check_only) {
    if (!o.out_path.empty())
      write_results(o.out_path, PINOCCHIO_VERSION, "codegen", BENCH_FLAGS, TOL, check_json.str(), "",
                    codegen_json.str());
    return 0;
  }

  // ------------------------------------------------ timing
  std::ostringstream time_json;
  for (size_t ri = 0; ri < o.timed.size(); ++ri) {
    const std::string &name = o.timed[ri];
    RobotCodegen &g = *generated.at(name);
    const auto states = load_states(o.data_dir + "/" + name + ".states");
    const State &s = states.at(0);
    const VectorXd q = s.at("q"), x_id = stack(q, s.at("qd"), s.at("qdd")), x_fd = stack(q, s.at("qd"), s.at("tau"));

    std::vector<Bench> benches;
    auto add = [&](const Algo &a, auto &fn, const VectorXd &x) {
      auto *f = fn.get();
      benches.push_back(Bench{a.key, a.cls, batch_runner([f, &x] { f->eval(x); }, f->out().data())});
    };
    add(ALGOS[0], g.rnea, x_id);
    add(ALGOS[1], g.crba, q);
    add(ALGOS[2], g.aba, x_fd);
    add(ALGOS[3], g.rnea_derivatives, x_id);
    add(ALGOS[4], g.minv, q);
    add(ALGOS[5], g.aba_derivatives, x_fd);
    time_all(benches, o.batches, o.rounds, o.batch_us);
    report_timings(name, benches, ri == 0, time_json);
  }

  if (!o.out_path.empty())
    write_results(o.out_path, PINOCCHIO_VERSION, "codegen", BENCH_FLAGS, TOL, check_json.str(), time_json.str(),
                  codegen_json.str());
  return 0;
}
