// Fuzz harness: format-1 machine files from text (pkm::io::parse_format1, expressions
// included), then what every command does with a machine that loads: the mobility check, the
// home configuration and the stiffness at home. A loaded file must never crash the kinematics.
#include <cmath>

#include "harness.hpp"
#include "pkm/io/machine_format1.hpp"
#include "pkm/mechanism/chain.hpp"
#include "pkm/mechanism/limbs.hpp"
#include "pkm/mechanism/mobility.hpp"
#include "pkm/mechanism/pose.hpp"
#include "pkm/stiffness/assembly.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = pkm::fuzz::text_of(data, size);
  pkm::fuzz::expect_clean([&] {
    const pkm::mechanism::Machine m = pkm::io::parse_format1(text, "fuzz.yaml");
    const pkm::mechanism::Mobility mob = pkm::mechanism::mobility(m);
    if (!mob.ok()) return;  // the CLI stops here with exit 2
    pkm::mechanism::PoseData d;
    pkm::mechanism::reset_to_home(m, d);
    const auto limbs = pkm::mechanism::stiffness_limbs(m, d);
    pkm::Vec6 W_o;
    W_o << 100, -200, 300, 1e4, -2e4, 3e4;  // N, N*mm
    const pkm::stiffness::Result r = pkm::stiffness::evaluate(limbs, pkm::mechanism::reference_point(m, d), W_o);
    pkm::fuzz::require(r.K_o.allFinite() && r.D_o.allFinite() && std::isfinite(r.vsi),
                       "stiffness at home is finite when evaluate() returns");
  });
  return 0;
}
