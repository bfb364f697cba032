// The timing protocol of the Pinocchio peer benchmark, shared by bench.cpp
// and codegen.cpp, and the results file both write.
//
// Every function is timed at one state: a warm-up of 0.2 s per function, then
// `batches` batches (default 100) of N back-to-back calls, N chosen so that
// one batch lasts about `batch_us` (default 2000 us), run in `rounds` (default
// 5) round-robin passes over the functions; the figure is the median over
// batches of (batch time / N), in ns per call (criterion's figure for dhgen is
// a median over samples likewise).

#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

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

// One robot's timings: a line per function on stdout, and the robot's entry
// of the results file's "timing" object appended to `json` (`first`: no
// leading comma).
static void report_timings(const std::string &name, const std::vector<Bench> &benches, bool first,
                           std::ostringstream &json) {
  json << (first ? "" : ",\n") << "    \"" << name << "\": {";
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
    json << (k ? ", " : "") << buf;
  }
  std::fflush(stdout);
  json << "}";
}

// The results file: the build, the check's largest errors, the timings, and
// `extra` (more top-level members, each line ending in ",\n"; empty: none).
static void write_results(const std::string &path, const char *version, const char *variant,
                          const char *flags, double tolerance, const std::string &check_json,
                          const std::string &time_json, const std::string &extra = "") {
  std::ofstream o(path);
  o << "{\n  \"pinocchio_version\": \"" << version << "\",\n  \"variant\": \"" << variant
    << "\",\n  \"compiler\": \"g++ " << __VERSION__ << "\",\n  \"flags\": \"" << flags << "\",\n"
    << extra << "  \"tolerance\": " << tolerance << ",\n  \"check\": {\n"
    << check_json << "\n  },\n  \"timing\": {\n"
    << time_json << "\n  }\n}\n";
  std::printf("wrote %s\n", path.c_str());
}
