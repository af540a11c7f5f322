/// @file fetrans_bench.cpp
/// The fetrans side of `./run bench` (issue 11): times the hot paths and prints one JSON object
/// {"figures": [{"name", "unit", "value", ...}]} on stdout. Every figure is the median of
/// `--repeats` timed runs after one untimed warm-up run, on one thread unless its name says
/// otherwise. bench/run_bench.py runs this and the Python peers and computes ratios and targets.
///
///     fetrans_bench [--repeats 5] [--workdir DIR] [--only gemm,cd,omp,gen,dtw,c3d] [--clock cpu]
///
/// --clock cpu times by the process's CPU time instead of the wall clock: on a machine whose
/// cores other jobs share, it counts the time this process ran, not the time it waited (the
/// one-thread figures only; a 2-thread figure's CPU time says nothing about its speed-up).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "fetrans/core/random.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/model/generator.hpp"
#include "fetrans/preprocess/dtw.hpp"
#include "fetrans/preprocess/stabilise.hpp"

namespace {

using namespace fetrans;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

int g_repeats = 5;
bool g_cpu_clock = false;

double seconds_of(const std::function<void()>& fn) {
  if (g_cpu_clock) {
    const std::clock_t c0 = std::clock();
    fn();
    return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  const auto t0 = Clock::now();
  fn();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Median seconds of `repeats` runs of fn after one warm-up run.
double median_seconds(const std::function<void()>& fn, int repeats = g_repeats) {
  fn();
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) t.push_back(seconds_of(fn));
  return median(t);
}

/// Median seconds of a and of b, timed in turns (a, b, a, b, …) after one warm-up run of each:
/// on a machine whose speed drifts (other virtual machines on the host), a ratio of the two
/// then compares runs made at the same moments.
std::pair<double, double> interleaved_median_seconds(const std::function<void()>& a,
                                                     const std::function<void()>& b) {
  a();
  b();
  std::vector<double> ta, tb;
  for (int r = 0; r < g_repeats; ++r) {
    ta.push_back(seconds_of(a));
    tb.push_back(seconds_of(b));
  }
  return {median(ta), median(tb)};
}

Json figure(const std::string& name, const std::string& unit, double value) {
  return Json{{"name", name}, {"unit", unit}, {"value", value}};
}

template <class Scalar>
Matrix<Scalar> normal_matrix(Index rows, Index cols, double scale, std::uint64_t id) {
  RandomStream rng(7, {id});
  Matrix<Scalar> m(rows, cols);
  for (Index j = 0; j < cols; ++j)
    for (Index i = 0; i < rows; ++i) m(i, j) = static_cast<Scalar>(scale * rng.normal());
  return m;
}

/// A smooth 30-dimensional random walk: #frames × dims.
MatrixXd random_walk(Index frames, Index dims, std::uint64_t id) {
  MatrixXd m = normal_matrix<double>(frames, dims, 0.1, id);
  for (Index t = 1; t < frames; ++t) m.row(t) += m.row(t - 1);
  return m;
}

// ---- Single-thread GEMM peak: the yardstick of the training GFLOP/s. ----
constexpr Index kGemmSize = 512;

/// One 512 × 512 GEMM; its rate is 2·512³ FLOPs over its time.
template <class Scalar>
struct GemmProbe {
  Matrix<Scalar> a = normal_matrix<Scalar>(kGemmSize, kGemmSize, 1.0, 1);
  Matrix<Scalar> b = normal_matrix<Scalar>(kGemmSize, kGemmSize, 1.0, 2);
  Matrix<Scalar> c = Matrix<Scalar>(kGemmSize, kGemmSize);
  void operator()() { c.noalias() = a * b; }
  static double gflops(double seconds) { return 2.0 * std::pow(double(kGemmSize), 3) / seconds * 1e-9; }
};

template <class Scalar>
double gemm_peak_gflops() {
  GemmProbe<Scalar> probe;
  for (int i = 0; i < 50; ++i) probe();  // about 0.2 s: the core at its working clock first
  return GemmProbe<Scalar>::gflops(median_seconds([&] { probe(); }));
}

// ---- CD-k training throughput at the paper's shapes (30 dims each side, N = 4, M = 6). ----
constexpr Index kDims = 30;
constexpr int kInputOrder = 4, kOutputOrder = 6;

template <class Scalar>
SequenceSet<Scalar> training_set(Index sequences, Index frames) {
  SequenceSet<Scalar> data(kDims, kDims);
  for (Index n = 0; n < sequences; ++n)
    data.add(random_walk(frames, kDims, 100 + 2 * n).template cast<Scalar>(),
             random_walk(frames, kDims, 101 + 2 * n).template cast<Scalar>());
  return data;
}

/// FLOPs of one CD-k step per frame (cd_trainer.hpp's count).
double cd_flops_per_frame(Index hidden, int k) {
  const double dx = kOutputOrder * kDims + kInputOrder * kDims;
  return 4.0 * dx * (kDims + hidden) + (6.0 + 4.0 * k) * kDims * hidden;
}

std::string cd_name(int k, Index hidden, const std::string& scalar, int threads) {
  return "cd" + std::to_string(k) + "_train_h" + std::to_string(hidden) + "_" + scalar +
         (threads > 1 ? "_t" + std::to_string(threads) : "");
}

template <class Scalar>
Json bench_cd(const std::string& scalar, Index hidden, int k, int threads, int epochs) {
  // 10 sequences of 1006 frames: 10,000 valid frames, 100 minibatches of 100 per epoch.
  const SequenceSet<Scalar> data = training_set<Scalar>(10, 1006);
  const double frames = 10 * (1006 - first_valid_time(kInputOrder, kOutputOrder));
  IotrbmParams mp;
  mp.hidden_units = static_cast<int>(hidden);
  mp.input_order = kInputOrder;
  mp.output_order = kOutputOrder;
  CdParams cp;
  cp.cd_steps = k;
  cp.batch_size = 100;
  cp.epochs = epochs;
  cp.ar_init = false;
  cp.validation_fraction = 0.0;
  cp.patience = 0;
  cp.threads = threads;
  const CdTrainer<Scalar> trainer(mp, cp);
  auto train = [&] { (void)trainer.train(data); };
  Json f;
  if (threads == 1) {
    // The GEMM peak timed in turns with the training: the fraction of the peak compares runs
    // made at the same moments.
    GemmProbe<Scalar> probe;
    const auto [sec, gemm_sec] = interleaved_median_seconds(train, [&] { probe(); });
    f = figure(cd_name(k, hidden, scalar, threads), "frames/s", frames * epochs / sec);
    f["gemm_peak_gflops"] = GemmProbe<Scalar>::gflops(gemm_sec);
  } else {
    // The one-thread run timed in turns with this one: the speed-up compares runs made at the
    // same moments.
    cp.threads = 1;
    const CdTrainer<Scalar> one(mp, cp);
    const auto [sec, one_sec] = interleaved_median_seconds(train, [&] { (void)one.train(data); });
    f = figure(cd_name(k, hidden, scalar, threads), "frames/s", frames * epochs / sec);
    f["one_thread_value"] = frames * epochs / one_sec;
  }
  f["flops_per_frame"] = cd_flops_per_frame(hidden, k);
  f["gflops"] = f["value"].get<double>() * cd_flops_per_frame(hidden, k) * 1e-9;
  f["threads"] = threads;
  return f;
}

// ---- Generation with 30 Gibbs steps. ----
template <class Scalar>
Iotrbm<Scalar> random_model(Index hidden) {
  IotrbmParams mp;
  mp.hidden_units = static_cast<int>(hidden);
  mp.input_order = kInputOrder;
  mp.output_order = kOutputOrder;
  Iotrbm<Scalar> model(mp, kDims, kDims);
  model.W() = normal_matrix<Scalar>(kDims, hidden, 0.01, 11);
  model.directed() = normal_matrix<Scalar>(kDims + hidden, model.history_dims(), 0.01, 12);
  model.d().setConstant(Scalar(-0.5));
  return model;
}

/// FLOPs of one generated frame (generator.hpp's loop): the dynamic biases, then G products
/// v·W and G products with Wᵀ (G − 1 sampled steps and the mean-field output).
double generation_flops_per_frame(Index hidden, int gibbs_steps) {
  const double dx = kOutputOrder * kDims + kInputOrder * kDims;
  return 2.0 * dx * (kDims + hidden) + 4.0 * gibbs_steps * kDims * hidden;
}

/// One stream (2000 frames, the NumPy peer's shape), 100 sequences of 300 frames together, and
/// the latency of GeneratorStream::step (p50, p90 and p99 of 2000 steps, wall clock; double
/// only).
template <class Scalar>
std::vector<Json> bench_generation(Index hidden, const std::string& suffix) {
  const Iotrbm<Scalar> model = random_model<Scalar>(hidden);
  GeneratorParams gp;  // 30 Gibbs steps, stochastic, one run
  const Generator<Scalar> gen(model, gp);
  const Index seed = gen.seed_frames();
  std::vector<Json> out;
  const std::string h = "_h" + std::to_string(hidden) + suffix;
  auto rate = [&](const std::string& name, double frames, double sec) {
    Json f = figure(name, "frames/s", frames / sec);
    f["flops_per_frame"] = generation_flops_per_frame(hidden, gp.gibbs_steps);
    f["gflops"] = frames / sec * generation_flops_per_frame(hidden, gp.gibbs_steps) * 1e-9;
    return f;
  };
  {
    const std::vector<Matrix<Scalar>> in{random_walk(2000, kDims, 21).cast<Scalar>()},
        init{random_walk(seed, kDims, 22).cast<Scalar>()};
    const double sec = median_seconds([&] { (void)gen.generate(in, init); });
    out.push_back(rate("generate" + h, static_cast<double>(2000 - seed), sec));
  }
  {
    std::vector<Matrix<Scalar>> in, init;
    for (int n = 0; n < 100; ++n) {
      in.push_back(random_walk(300, kDims, 1000 + n).cast<Scalar>());
      init.push_back(random_walk(seed, kDims, 2000 + n).cast<Scalar>());
    }
    const double sec = median_seconds([&] { (void)gen.generate(in, init); });
    out.push_back(rate("generate_batched100" + h, 100.0 * static_cast<double>(300 - seed), sec));
  }
  if (suffix.empty()) {
    const Matrix<Scalar> in = random_walk(2000 + seed, kDims, 23).cast<Scalar>(),
                         init = random_walk(seed, kDims, 24).cast<Scalar>();
    GeneratorStream<Scalar> stream(model, gp, init);
    for (Index t = 0; t < seed; ++t) (void)stream.step(in.row(t));
    std::vector<double> lat;
    lat.reserve(2000);
    for (Index t = seed; t < seed + 2000; ++t) {
      const auto t0 = Clock::now();
      (void)stream.step(in.row(t));
      lat.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(lat.begin(), lat.end());
    out.push_back(figure("stream_step_p50" + h, "ms", lat[lat.size() / 2]));
    out.push_back(figure("stream_step_p90" + h, "ms", lat[lat.size() * 9 / 10]));
    out.push_back(figure("stream_step_p99" + h, "ms", lat[lat.size() * 99 / 100]));
  }
  return out;
}

// ---- DTW, 30 dims, full and 10% band. ----
std::vector<Json> bench_dtw() {
  std::vector<Json> out;
  for (auto [n, m] : {std::pair<Index, Index>{600, 700}, {2000, 2300}}) {
    const MatrixXd x = random_walk(n, kDims, 31), y = random_walk(m, kDims, 32);
    for (double band : {0.0, 0.1}) {
      DtwParams p;
      p.band = band;
      const int repeats = n > 1000 ? std::min(g_repeats, 3) : g_repeats;
      const double sec = median_seconds([&] { (void)dtw(x, y, p); }, repeats);
      out.push_back(figure("dtw_" + std::to_string(n) + "x" + std::to_string(m) +
                               (band > 0 ? "_band10" : "_full"),
                           "ms", sec * 1e3));
    }
  }
  return out;
}

// ---- A 60-marker × 36,000-frame take: C3D write/read, stabilisation. ----
/// A head that moves rigidly, four stable markers among 60, every marker jittering.
MotionClip moving_head_take(Index frames) {
  const Index markers = 60;
  MotionClip clip;
  clip.fps = 100.0;
  for (Index k = 0; k < markers; ++k) clip.marker_names.push_back("M" + std::to_string(k));
  const MatrixXd rest = normal_matrix<double>(markers, 3, 50.0, 41);
  const MatrixXd jitter = normal_matrix<double>(frames, markers * 3, 0.2, 42);
  clip.data.resize(frames, markers * 3);
  for (Index t = 0; t < frames; ++t) {
    const double a = 0.2 * std::sin(t * 0.01), b = 0.1 * std::cos(t * 0.013);
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Vector3d shift(10 * std::sin(t * 0.002), 5 * std::cos(t * 0.003), 1000.0);
    for (Index k = 0; k < markers; ++k)
      clip.data.row(t).segment<3>(3 * k) =
          (r * rest.row(k).transpose() + shift).transpose() + jitter.row(t).segment<3>(3 * k);
  }
  return clip;
}

std::vector<Json> bench_take(const std::filesystem::path& workdir) {
  std::vector<Json> out;
  const MotionClip take = moving_head_take(36000);
  const std::string path = (workdir / "fetrans_take.c3d").string();
  const double w = median_seconds([&] { write_c3d(path, take); });
  out.push_back(figure("c3d_write_60x36000", "ms", w * 1e3));
  const double r = median_seconds([&] { (void)read_c3d(path); });
  out.push_back(figure("c3d_read_60x36000", "ms", r * 1e3));

  MarkerRoles roles;
  roles.stable = {"M0", "M1", "M2", "M3"};
  Stabiliser stab(roles);
  stab.fit(take);
  const double s = median_seconds([&] { (void)stab.apply(take); });
  out.push_back(figure("stabilise_60x36000", "ms", s * 1e3));
  return out;
}

bool wanted(const std::string& only, const std::string& part) {
  return only.empty() || ("," + only + ",").find("," + part + ",") != std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  std::filesystem::path workdir = std::filesystem::temp_directory_path();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--repeats") g_repeats = std::max(1, std::stoi(argv[i + 1]));
    else if (a == "--workdir") workdir = argv[i + 1];
    else if (a == "--only") only = argv[i + 1];
    else if (a == "--clock") g_cpu_clock = std::string(argv[i + 1]) == "cpu";
    else {
      std::cerr << "fetrans_bench: unknown option " << a
                << " (expected --repeats N, --workdir DIR, --only gemm,cd,omp,gen,dtw,c3d, --clock wall|cpu)\n";
      return 2;
    }
  }
  try {
    Eigen::setNbThreads(1);  // one thread unless a figure says otherwise
    Json figures = Json::array();
    auto emit = [&](Json f) {
      std::cerr << "  " << f["name"].get<std::string>() << ": " << f["value"].get<double>() << " "
                << f["unit"].get<std::string>() << "\n";
      figures.push_back(std::move(f));
    };
    if (wanted(only, "gemm")) {
      emit(figure("gemm_peak_double", "GFLOP/s", gemm_peak_gflops<double>()));
      emit(figure("gemm_peak_float", "GFLOP/s", gemm_peak_gflops<float>()));
    }
    if (wanted(only, "cd")) {
      emit(bench_cd<double>("double", 3, 1, 1, 3));
      emit(bench_cd<float>("float", 3, 1, 1, 3));
      emit(bench_cd<double>("double", 100, 1, 1, 1));
      emit(bench_cd<float>("float", 100, 1, 1, 1));
      emit(bench_cd<double>("double", 200, 1, 1, 1));
      for (Index hidden : {3, 100, 200}) emit(bench_cd<double>("double", hidden, 10, 1, 1));
    }
    if (wanted(only, "omp")) emit(bench_cd<double>("double", 100, 1, 2, 3));
    if (wanted(only, "gen")) {
      for (Json& f : bench_generation<double>(100, "")) emit(std::move(f));
      for (Json& f : bench_generation<float>(100, "_float")) emit(std::move(f));
    }
    if (wanted(only, "dtw"))
      for (Json& f : bench_dtw()) emit(std::move(f));
    if (wanted(only, "c3d"))
      for (Json& f : bench_take(workdir)) emit(std::move(f));
    std::cout << Json{{"program", "fetrans_bench"},
                      {"repeats", g_repeats},
                      {"clock", g_cpu_clock ? "cpu" : "wall"},
                      {"figures", figures}}.dump(1)
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fetrans_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
