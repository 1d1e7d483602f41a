// The dedicated formats the dispatch knows (see include/pkm/machines/dedicated.hpp): each reads
// its file by its own loader and translates it by its own table.
#include "pkm/machines/dedicated.hpp"

#include "pkm/machines/ptt3_2r/file.hpp"
#include "pkm/machines/upr_pru/accelerator.hpp"
#include "pkm/machines/upr_pru/file.hpp"

namespace pkm::machines {

namespace {

template <class Model, Model (*load)(const std::string&), const std::vector<Format1Field<Model>>& (*table)()>
io::Parameters read_with_table(const std::string& path) {
  return format1_parameters(load(path), table());
}

/// The 2-UPR-PRU map kernel, from the resolved description's parameters. The kernel knows no
/// joint limits, and only the dedicated model's parameters: a machine with limits, or a --set of
/// another parameter (z0), takes the generic path.
std::shared_ptr<const workspace::VsiMapAccelerator> upr_pru_accelerator(const mechanism::Machine& m,
                                                                        const io::Parameters& set) {
  if (m.has_limits() || !names_only_fields(set, upr_pru::format1_fields())) return nullptr;
  const auto model = model_from_format1(m.parameters, upr_pru::format1_fields());
  return model ? upr_pru::make_vsi_accelerator(*model) : nullptr;
}

}  // namespace

const std::vector<DedicatedFormat>& dedicated_formats() {
  static const std::vector<DedicatedFormat> f{
      {upr_pru::kName, read_with_table<upr_pru::Model, upr_pru::load_file, upr_pru::format1_fields>,
       upr_pru_accelerator},
      {ptt3_2r::kName, read_with_table<ptt3_2r::Model, ptt3_2r::load_file, ptt3_2r::format1_fields>, nullptr},
  };
  return f;
}

std::vector<std::string> dedicated_format_names() {
  std::vector<std::string> n;
  for (const auto& f : dedicated_formats()) n.push_back(f.name);
  return n;
}

const DedicatedFormat* find_dedicated_format(const std::string& name) {
  for (const auto& f : dedicated_formats())
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace pkm::machines
