#include "pkm/fe/solid_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "motion.hpp"
#include "pkm/core/error.hpp"
#include "pkm/fe/process.hpp"
#include "pkm/io/output.hpp"

namespace fs = std::filesystem;

namespace pkm::fe {

double element_size_fraction(Mesh m) { return m == Mesh::coarse ? 0.5 : m == Mesh::medium ? 0.25 : 0.125; }

namespace {

const Program& gmsh_program() {
  static const Program p{"gmsh", "gmsh", "--gmsh", "PKM_GMSH", "gmsh"};
  return p;
}

// Runs gmsh on a .geo file in `dir`, returns wall seconds. ToolError(3) on failure.
double run_gmsh(const fs::path& exe, const fs::path& dir, const std::string& geo, const std::string& out) {
  const ProcessRun p =
      run_program(exe, {geo, "-3", "-format", "inp", "-o", out, "-nt", "1"}, dir, dir / (out + ".log"));
  if (!p.ok() || !fs::exists(dir / out)) {
    const std::string why = p.ok() ? "no mesh written" : p.failure("gmsh", exe);
    throw ToolError(3, fmt::format("gmsh failed to mesh {}: {} (see {})", (dir / geo).string(), why,
                                   p.log_path.string()));
  }
  return p.seconds;
}

struct RodMesh {
  std::vector<Vec3> nodes;                   // local frame: z along the axis, 0..L
  std::vector<std::array<int, 10>> tets;     // 0-based node indices, ccx C3D10 order
};

RodMesh read_gmsh_inp(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw ToolError(3, fmt::format("gmsh wrote no mesh {}", p.string()));
  RodMesh m;
  std::map<long, int> index;
  std::string line;
  enum { none, node, tet, other } mode = none;
  std::vector<long> pending;
  while (std::getline(f, line)) {
    if (!line.empty() && line[0] == '*') {
      std::string up = line;
      for (auto& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      if (up.rfind("*NODE", 0) == 0 && up.rfind("*NODE ", 0) != 0 && up.find("NSET") == std::string::npos)
        mode = node;
      else if (up.rfind("*ELEMENT", 0) == 0 && up.find("C3D10") != std::string::npos)
        mode = tet;
      else
        mode = other;
      continue;
    }
    if (mode == node) {
      long id;
      double x, y, z;
      char c1, c2, c3;
      std::stringstream s(line);
      if (s >> id >> c1 >> x >> c2 >> y >> c3 >> z) {
        index[id] = static_cast<int>(m.nodes.size());
        m.nodes.emplace_back(x, y, z);
      }
    } else if (mode == tet) {
      std::stringstream s(line);
      std::string tok;
      while (std::getline(s, tok, ','))
        if (tok.find_first_not_of(" \t\r") != std::string::npos) pending.push_back(std::stol(tok));
      if (pending.size() >= 11) {
        std::array<int, 10> t{};
        for (int k = 0; k < 10; ++k) {
          const auto it = index.find(pending[static_cast<std::size_t>(k + 1)]);
          if (it == index.end()) throw ToolError(3, fmt::format("{}: element refers to an unknown node", p.string()));
          t[static_cast<std::size_t>(k)] = it->second;
        }
        m.tets.push_back(t);
        pending.clear();
      }
    }
  }
  if (m.tets.empty()) throw ToolError(3, fmt::format("{} holds no C3D10 elements", p.string()));
  return m;
}

struct RodGeometry {
  std::string key;   // the shape and element size (with L, the mesh cache key)
  std::string text;  // the .geo file
};

// The gmsh description of a rod of `sec`'s shape, z along the axis from 0 to L, x and y the
// section's local axes (a rectangle's b along x, h along y). Element size: `fraction` of the
// outer size (diameter, or the shorter side), at most twice a tube or box wall.
RodGeometry rod_geometry(const beam::Section& sec, double L, double fraction) {
  using Shape = beam::Section::Shape;
  RodGeometry g;
  const char* head = "SetFactory(\"OpenCASCADE\");\n";
  std::string solid, what;
  double h = 0;
  switch (sec.shape) {
    case Shape::circle:
      h = fraction * sec.d;
      what = fmt::format("solid rod d = {} mm", sec.d);
      solid = fmt::format("Cylinder(1) = {{0, 0, 0, 0, 0, {:.17g}, {:.17g}}};\n", L, 0.5 * sec.d);
      break;
    case Shape::tube:
      h = std::min(fraction * sec.D, 2 * sec.t);
      what = fmt::format("tube d = {} mm, wall {} mm", sec.D, sec.t);
      solid = fmt::format("Cylinder(1) = {{0, 0, 0, 0, 0, {0:.17g}, {1:.17g}}};\n"
                          "Cylinder(2) = {{0, 0, 0, 0, 0, {0:.17g}, {2:.17g}}};\n"
                          "BooleanDifference(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};\n",
                          L, 0.5 * sec.D, 0.5 * sec.D - sec.t);
      break;
    case Shape::rectangle:
      h = fraction * std::min(sec.b, sec.h);
      what = fmt::format("solid rectangle b = {} mm (local x), h = {} mm (local y)", sec.b, sec.h);
      solid = fmt::format("Box(1) = {{{:.17g}, {:.17g}, 0, {:.17g}, {:.17g}, {:.17g}}};\n", -0.5 * sec.b, -0.5 * sec.h,
                          sec.b, sec.h, L);
      break;
    case Shape::box:
      h = std::min(fraction * std::min(sec.b, sec.h), 2 * sec.t);
      what = fmt::format("box b = {} mm (local x), h = {} mm (local y), wall {} mm", sec.b, sec.h, sec.t);
      solid = fmt::format("Box(1) = {{{:.17g}, {:.17g}, 0, {:.17g}, {:.17g}, {:.17g}}};\n"
                          "Box(2) = {{{:.17g}, {:.17g}, 0, {:.17g}, {:.17g}, {:.17g}}};\n"
                          "BooleanDifference(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};\n",
                          -0.5 * sec.b, -0.5 * sec.h, sec.b, sec.h, L, -0.5 * sec.b + sec.t, -0.5 * sec.h + sec.t,
                          sec.b - 2 * sec.t, sec.h - 2 * sec.t, L);
      break;
    case Shape::general:
      throw InvalidInput("fe: the solid model needs a section with a shape");
  }
  const int volume = sec.shape == Shape::tube || sec.shape == Shape::box ? 3 : 1;
  g.key = fmt::format("{}_{:.12g}_{:.12g}_{:.12g}_{:.12g}_{:.12g}_{:.12g}", static_cast<int>(sec.shape), sec.d, sec.D,
                      sec.b, sec.h, sec.t, h);
  g.text = fmt::format("// pkm fe-check: {}, L = {} mm, element size {} mm\n{}{}Physical Volume(1) = {{{}}};\n"
                       "Mesh.CharacteristicLengthMax = {:.17g};\nMesh.ElementOrder = 2;\nMesh.Optimize = 1;\n",
                       what, L, h, head, solid, volume, h);
  return g;
}

// faces of a C3D10: corners and mid-side nodes (ccx order 5:(1,2) 6:(2,3) 7:(3,1) 8:(1,4) 9:(2,4) 10:(3,4))
constexpr int kFaces[4][6] = {{0, 1, 2, 4, 5, 6}, {0, 1, 3, 4, 8, 7}, {1, 2, 3, 5, 9, 8}, {0, 2, 3, 6, 9, 7}};

struct Face {
  std::vector<int> nodes;       // deck ids
  std::vector<double> weights;  // tributary area (consistent loads of 6-node triangles: mid-sides A/3)
  Vec3 centre = Vec3::Zero();
};

}  // namespace

// long-function: checks the limbs, then meshes each rod and joins rods, junctions, springs and the
// platform into one deck over node and element numbers that every part shares; left whole in
// issue 15.
SolidDeck solid_deck(const std::vector<stiffness::Limb>& limbs, const Vec3& o, const SolidOptions& opt,
                     const fs::path& dir) {
  require(!limbs.empty(), "fe: the machine has no limbs");
  require(o.allFinite(), "fe: the platform origin o is not finite");
  for (const auto& limb : limbs) {
    require(!limb.segments.empty() || !limb.springs.empty(),
            fmt::format("fe: limb {} has neither an elastic segment nor an actuator spring", limb.name));
    for (std::size_t s = 0; s < limb.segments.size(); ++s) {
      const auto& sec = limb.segments[s].section;
      require(sec.shape != beam::Section::Shape::general,
              fmt::format("fe: limb {} segment {}: the solid model meshes circles, tubes, rectangles and boxes; a "
                          "section given by its properties ({{A, I, J}} or {{A, Iy, Iz, J}}) has no shape: use "
                          "--model beam",
                          limb.name, s + 1));
      limb.segments[s].material.validate(fmt::format("limb {} segment {}", limb.name, s + 1));
    }
  }
  const fs::path gmsh = find_program(gmsh_program(), opt.gmsh);
  SolidDeck out;
  Deck& d = out.deck;
  d.title = fmt::format("pkm fe-check: solid model (gmsh C3D10 rods, {} mesh, {} end faces), rigid platform, kinematic joints",
                        to_string(opt.mesh), to_string(opt.coupling));
  d.write_frd = true;
  d.platform_translation_node = d.add_node(o);
  d.platform_rotation_node = d.add_node(o);
  const detail::Motion platform = detail::platform_motion(d, o);
  const detail::Motion ground{};
  std::map<std::string, RodMesh> cache;
  int rod = 0;
  auto couple = [&](const Face& f, const detail::Motion& m) {
    if (opt.coupling == Coupling::rigid) {
      for (int n : f.nodes) detail::attach_translations(d, n, m);
    } else {
      std::vector<int> nodes;
      std::vector<double> w;
      for (std::size_t i = 0; i < f.nodes.size(); ++i)
        if (f.weights[i] > 0) {
          nodes.push_back(f.nodes[i]);
          w.push_back(f.weights[i]);
        }
      detail::attach_distributing(d, nodes, w, f.centre, m);
    }
  };
  for (const auto& limb : limbs) {
    // ground | actuator springs | junction 0 | rod 1 | junction 1 | ... | junction n | platform
    // (as the beam model)
    const std::string where = "limb " + limb.name;
    const auto chain = limb.joint_chain();
    const std::size_t nseg = limb.segments.size();
    const detail::Motion sprung = detail::through_springs(d, ground, limb);
    const detail::Motion base = detail::through_junction(d, sprung, chain.front(), where, 0, nseg);
    if (nseg == 0) {
      detail::attach_rigid_limb(d, base, platform, platform, "fe: " + where);
      continue;
    }
    const detail::Motion tip = detail::through_junction(d, platform, chain.back(), where, nseg, nseg);
    detail::Motion prev_body = base;  // the body the next rod's start face hangs on
    for (std::size_t s = 0; s < limb.segments.size(); ++s) {
      const auto& seg = limb.segments[s];
      const double L = seg.length();
      require(std::isfinite(L) && L > 0, fmt::format("limb {} segment {} has zero length", limb.name, s + 1));
      const auto geo = rod_geometry(seg.section, L, element_size_fraction(opt.mesh));
      const std::string key = fmt::format("{}_{:.12g}", geo.key, L);
      ++rod;
      if (!cache.count(key)) {
        const std::string stem = fmt::format("{}_rod{}", opt.job, rod);
        io::atomic_write(dir / (stem + ".geo"), geo.text);
        out.mesh_seconds += run_gmsh(gmsh, dir, stem + ".geo", stem + ".inp");
        cache[key] = read_gmsh_inp(dir / (stem + ".inp"));
      }
      const RodMesh& mesh = cache[key];
      const Mat3 F = seg.local_frame();
      std::vector<int> id(mesh.nodes.size());
      for (std::size_t i = 0; i < mesh.nodes.size(); ++i) id[i] = d.add_node(seg.p0 + F * mesh.nodes[i]);
      SolidBlock blk;
      blk.type = "C3D10";
      blk.E = seg.material.E;
      blk.nu = seg.material.poisson();
      for (const auto& t : mesh.tets) {
        std::vector<int> conn(10);
        for (int k = 0; k < 10; ++k) conn[static_cast<std::size_t>(k)] = id[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
        blk.elements.push_back(std::move(conn));
      }
      d.solids.push_back(std::move(blk));
      // end faces from the tetrahedra faces lying in z = 0 and z = L
      const double tol = 1e-6 * L;
      Face face[2];
      std::map<int, double> wsum[2];
      std::set<int> members[2];
      for (const auto& t : mesh.tets)
        for (const auto& fc : kFaces)
          for (int side = 0; side < 2; ++side) {
            const double zf = side == 0 ? 0.0 : L;
            bool on = true;
            for (int k = 0; k < 3; ++k) on = on && std::abs(mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(fc[k])])].z() - zf) < tol;
            if (!on) continue;
            const Vec3 a = mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(fc[0])])];
            const Vec3 b = mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(fc[1])])];
            const Vec3 c = mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(fc[2])])];
            const double area = 0.5 * (b - a).cross(c - a).norm();
            for (int k = 0; k < 6; ++k) {
              const int n = t[static_cast<std::size_t>(fc[k])];
              members[side].insert(n);
              if (k >= 3) wsum[side][n] += area / 3.0;
            }
          }
      for (int side = 0; side < 2; ++side) {
        require(members[side].size() >= 6, fmt::format("fe: rod {} has no end face at z = {}", rod, side ? L : 0.0));
        double W = 0;
        Vec3 c = Vec3::Zero();
        for (int n : members[side]) {
          const double w = wsum[side].count(n) ? wsum[side][n] : 0.0;
          face[side].nodes.push_back(id[static_cast<std::size_t>(n)]);
          face[side].weights.push_back(w);
          c += w * d.nodes[static_cast<std::size_t>(id[static_cast<std::size_t>(n)] - 1)];
          W += w;
        }
        face[side].centre = c / W;
      }
      couple(face[0], prev_body);
      if (s + 1 < limb.segments.size()) {
        // a rigid body between the two rods, then the passive joints of their junction
        const detail::Motion link = detail::free_body(d, 0.5 * (seg.p1 + limb.segments[s + 1].p0));
        couple(face[1], link);
        prev_body = detail::through_junction(d, link, chain[s + 1], where, s + 1, nseg);
      } else {
        couple(face[1], tip);
      }
    }
  }
  std::set<int> printed{d.platform_translation_node, d.platform_rotation_node};
  for (const auto& e : d.equations)
    for (const auto& t : e.terms) printed.insert(t.node);
  d.print_nodes.assign(printed.begin(), printed.end());
  return out;
}

}  // namespace pkm::fe
