// Speed of the 2-UPR-PRU stiffness: per-pose compliance, per-pose VSI (one thread) and a
// 1001 x 1001 VSI map (all cores), each against a straightforward baseline measured in the
// same run: fixed-size Eigen, the paper's formulas (eqs. 3, 4, 10, 12, 15, 21), full inverses
// of every limb compliance and of K, no row reuse. Run bench/run_benchmarks.sh for the ratios.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <vector>

#include "pkm/core/units.hpp"
#include "pkm/machines/upr_pru/limbs.hpp"
#include "pkm/machines/upr_pru/vsi_kernel.hpp"
#include "pkm/machines/upr_pru/vsi_map.hpp"

using namespace pkm;
namespace up = pkm::machines::upr_pru;

namespace {

const up::Model kModel = up::Model::table1();

Vec6 wrench() {
  Vec6 W;
  W << 1, 1, 1, 1000, 1000, 1000;
  return W;
}

// ---- the baseline: textbook evaluation with full inverses ----
bool baseline_compliance(const up::Pose& p, Mat6& C_o, Vec3& o) {
  const auto k = up::inverse_kinematics(kModel, p);
  if (k.status != PoseStatus::ok) return false;
  const auto W = up::limb_wrenches(k);
  Mat6 K = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    const Mat3 Ki = up::paper_limb_compliance(kModel, k, i).inverse();
    K += W[i] * Ki * W[i].transpose();
  }
  const Mat6 C_O = K.inverse();
  const Mat6 X = spatial::wrench_transport(k.o, Vec3::Zero());
  C_o = X.transpose() * C_O * X;
  o = k.o;
  return true;
}

double baseline_vsi(const up::Pose& p, const Vec6& W_o) {
  Mat6 C;
  Vec3 o;
  if (!baseline_compliance(p, C, o)) return 0;
  return 1.0 / W_o.dot(C * W_o);
}

std::vector<double> grid(int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = (-40.0 + 80.0 * i / (n - 1)) * units::deg;
  return v;
}

// Poses cycled through by the per-pose benchmarks (so nothing is constant-folded).
std::vector<up::Pose> poses() {
  std::vector<up::Pose> p;
  for (int i = 0; i < 64; ++i) p.push_back({(-35.0 + i) * units::deg, (30.0 - 0.9 * i) * units::deg, 300.0 + i});
  return p;
}

void BM_PoseCompliance_Baseline(benchmark::State& st) {
  const auto P = poses();
  std::size_t i = 0;
  Mat6 C;
  Vec3 o;
  for (auto _ : st) {
    baseline_compliance(P[i++ & 63], C, o);
    benchmark::DoNotOptimize(C);
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseCompliance_Baseline);

void BM_PoseCompliance_Pkm(benchmark::State& st) {
  const auto P = poses();
  const up::VsiKernel k(kModel, wrench());
  up::VsiRow row;
  std::size_t i = 0;
  Mat6 C;
  for (auto _ : st) {
    const auto& p = P[i++ & 63];
    k.prepare_row(p.beta, p.z, row);  // a single pose pays its row constants too
    k.compliance_at_o(row, p.gamma, C);
    benchmark::DoNotOptimize(C);
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseCompliance_Pkm);

void BM_PoseVsi_Baseline(benchmark::State& st) {
  const auto P = poses();
  const Vec6 W = wrench();
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(baseline_vsi(P[i++ & 63], W));
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseVsi_Baseline);

void BM_PoseVsi_Pkm(benchmark::State& st) {
  const auto P = poses();
  const up::VsiKernel k(kModel, wrench());
  up::VsiRow row;
  std::size_t i = 0;
  double kappa = 0;
  for (auto _ : st) {
    const auto& p = P[i++ & 63];
    k.prepare_row(p.beta, p.z, row);
    k.vsi(row, p.gamma, kappa);
    benchmark::DoNotOptimize(kappa);
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()));
}
BENCHMARK(BM_PoseVsi_Pkm);

// 1001 x 1001 map at z = 400 mm, all cores.
void BM_Map1001_Baseline(benchmark::State& st) {
  const auto b = grid(1001), g = grid(1001);
  const Vec6 W = wrench();
  std::vector<double> out(b.size() * g.size());
  for (auto _ : st) {
    const long n = static_cast<long>(b.size());
#pragma omp parallel for schedule(dynamic, 2)
    for (long i = 0; i < n; ++i)
      for (std::size_t j = 0; j < g.size(); ++j)
        out[static_cast<std::size_t>(i) * g.size() + j] = baseline_vsi({b[static_cast<std::size_t>(i)], g[j], 400.0}, W);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * static_cast<int64_t>(out.size())));
}
BENCHMARK(BM_Map1001_Baseline)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The dedicated kernel: `Pkm` as maps run it (the 4-lane AVX2 kernel where the CPU has it),
// `PkmScalar` the scalar VsiKernel it falls back to (the kernel before the vector one).
void map1001(benchmark::State& st, up::MapKernel kernel, bool symmetric = true) {
  const auto b = grid(1001);
  auto g = grid(1001);
  if (!symmetric)  // -40 .. 39.92 deg: not symmetric about 0, both UPR limbs per pose
    for (double& x : g) x -= 0.04 * units::deg;
  for (auto _ : st) {
    auto m = machines::upr_pru::vsi_map(kModel, wrench(), 400.0, b, g, {}, kernel);
    benchmark::DoNotOptimize(m.value.data());
  }
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * 1001 * 1001));
  st.SetLabel(kernel == up::MapKernel::scalar ? "scalar" : up::avx2_kernel_available() ? "avx2" : "scalar (no AVX2)");
}
void BM_Map1001_PkmScalar(benchmark::State& st) { map1001(st, up::MapKernel::scalar); }
BENCHMARK(BM_Map1001_PkmScalar)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
void BM_Map1001_Pkm(benchmark::State& st) { map1001(st, up::MapKernel::automatic); }
BENCHMARK(BM_Map1001_Pkm)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
void BM_Map1001Asym_PkmScalar(benchmark::State& st) { map1001(st, up::MapKernel::scalar, false); }
BENCHMARK(BM_Map1001Asym_PkmScalar)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
void BM_Map1001Asym_Pkm(benchmark::State& st) { map1001(st, up::MapKernel::automatic, false); }
BENCHMARK(BM_Map1001Asym_Pkm)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
