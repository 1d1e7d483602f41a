#include "pkm/machines/upr_pru/vsi_map.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "pkm/machines/upr_pru/vsi_kernel.hpp"
#include "vsi_lanes.hpp"

namespace pkm::machines::upr_pru {

namespace {
// Row data of the symmetric-grid path: the row constants and UPR limb 1 at every column.
struct MirroredRow {
  machines::upr_pru::VsiRow row;
  std::vector<Mat6> K1;
  std::vector<char> ok1;
};

// Per-thread state of the 4-lane kernel: the row constants and the row's scratch.
struct LanesRow {
  VsiRow row;
  lanes::Row lr;
  std::vector<double> scratch;
};

static_assert(stiffness::singular_tolerance == 1e-12, "vsi_lanes_avx2.cpp has the tolerance written in");

lanes::Params lane_params(const Model& m) {
  lanes::Params p;
  p.l1 = m.l1;
  p.l2 = m.l2;
  const Vec6 H = beam::section_compliance(m.upr_section, m.upr_material);
  for (int i = 0; i < 6; ++i) p.H[i] = H(i);
  return p;
}

void lane_row(const VsiRow& row, lanes::Row& r) {
  r.cb = row.cb;
  r.sb = row.sb;
  r.ox = row.o.x();
  r.oz = row.o.z();
  r.ux = row.u.x();
  r.uz = row.u.z();
  const Vec3 un = row.u.normalized(), nn = row.n.normalized();
  r.unx = un.x();
  r.unz = un.z();
  r.nnx = nn.x();
  r.nnz = nn.z();
  for (int i = 0; i < 6; ++i) r.W_O[i] = row.W_O(i);
  int t = 0;
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) r.K_pru[t++] = row.K_pru(i, j);
}

bool use_avx2(MapKernel kernel) {
  switch (kernel) {
    case MapKernel::scalar:
      return false;
    case MapKernel::avx2:
      require(avx2_kernel_available(), "the AVX2 map kernel is not available (build or CPU without AVX2 and FMA)");
      return true;
    case MapKernel::automatic:
      break;
  }
  const char* env = std::getenv("PKM_VSI_KERNEL");
  if (env && std::strcmp(env, "scalar") == 0) return false;
  return avx2_kernel_available();
}

bool symmetric_about_zero(const std::vector<double>& g) {
  // g_j = -g_{n-1-j} for every j, to rounding
  return std::equal(g.begin(), g.end(), g.rbegin(),
                    [](double a, double b) { return std::abs(a + b) <= 1e-12 * (1.0 + std::abs(a)); });
}
}  // namespace

bool avx2_kernel_available() {
#if defined(__x86_64__) || defined(__i386__)
  static const bool available = [] {
    __builtin_cpu_init();
    return lanes::avx2_compiled() && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return available;
#else
  return false;
#endif
}

workspace::Map2D vsi_map(const Model& m, const Vec6& W_o, double z, const std::vector<double>& beta,
              const std::vector<double>& gamma, const workspace::Progress& progress, MapKernel kernel_choice) {
  using machines::upr_pru::VsiKernel;
  using machines::upr_pru::VsiRow;
  workspace::Map2D map;
  map.outer = beta;
  map.inner = gamma;
  const VsiKernel kernel(m, W_o);
  const std::size_t nc = gamma.size();
  std::vector<double> cg(nc), sg(nc);  // per-column constants
  for (std::size_t j = 0; j < nc; ++j) {
    cg[j] = std::cos(gamma[j]);
    sg[j] = std::sin(gamma[j]);
  }
  const bool reachable_gamma = std::all_of(gamma.begin(), gamma.end(), [](double g) { return std::abs(g) < M_PI_2; });
  const bool mirrored = symmetric_about_zero(gamma) && reachable_gamma;
  if (use_avx2(kernel_choice)) {
    const lanes::Params params = lane_params(m);
    workspace::sweep_whole_rows<LanesRow>(
        map,
        [&](double b, LanesRow& r, double* value, PoseStatus* status) {
          kernel.prepare_row(b, z, r.row);
          if (r.row.status != PoseStatus::ok) {
            std::fill(value, value + nc, std::numeric_limits<double>::quiet_NaN());
            std::fill(status, status + nc, r.row.status);
            return;
          }
          lane_row(r.row, r.lr);
          r.scratch.resize(lanes::scratch_size(nc));
          lanes::vsi_row_avx2(params, r.lr, gamma.data(), cg.data(), sg.data(), nc, mirrored, r.scratch.data(),
                              value, status);
        },
        progress);
    return map;
  }
  if (mirrored) {
    const Mat6& signs = machines::upr_pru::mirror_y_signs();
    // limb 2 at gamma_j is limb 1 at gamma_{n-1-j} mirrored: one UPR limb per pose
    workspace::sweep_rows<MirroredRow>(
        map,
        [&](double b, MirroredRow& r) {
          kernel.prepare_row(b, z, r.row);
          r.K1.resize(nc);
          r.ok1.resize(nc);
          if (r.row.status != PoseStatus::ok) return;
          for (std::size_t j = 0; j < nc; ++j) {
            r.K1[j].setZero();
            r.ok1[j] = kernel.add_upr_limb_lower(r.row, cg[j], sg[j], 0, r.K1[j]);
          }
        },
        [&](const MirroredRow& r, std::size_t j, double& kappa) {
          if (r.row.status != PoseStatus::ok) return r.row.status;
          if (!r.ok1[j] || !r.ok1[nc - 1 - j]) return PoseStatus::singular;
          const Mat6 K = r.row.K_pru + r.K1[j] + r.K1[nc - 1 - j].cwiseProduct(signs);
          return stiffness::vsi_from_lower(K, r.row.W_O, kappa);
        },
        progress);
    return map;
  }
  workspace::sweep_rows<VsiRow>(
      map, [&](double b, VsiRow& row) { kernel.prepare_row(b, z, row); },
      [&](const VsiRow& row, std::size_t j, double& kappa) { return kernel.vsi(row, gamma[j], cg[j], sg[j], kappa); },
      progress);
  return map;
}

}  // namespace pkm::machines::upr_pru
