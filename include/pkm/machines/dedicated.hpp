#pragma once
/// \file The older dedicated machine files (`machine: 2upr-pru`, `machine: 3ptt-2r`) in format-1
/// terms. A dedicated file describes a machine that also has a built-in format-1 description of
/// the same name (machines/<name>.yaml); it is read by its own loader into its dedicated model,
/// and that model is translated into the parameters of the format-1 description by one table per
/// dedicated format (the format-1 parameter, where the dedicated file gives it, the unit both
/// files use, and where the dedicated model holds it). The dispatch (registry.hpp) goes through
/// dedicated_formats() only: a third dedicated format adds its table and one entry there.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pkm/io/expression.hpp"
#include "pkm/mechanism/model.hpp"
#include "pkm/workspace/vsi_map.hpp"

namespace pkm::machines {

/// One row of a dedicated format's table.
template <class Model>
struct Format1Field {
  const char* parameter;         ///< parameter of the format-1 description machines/<name>.yaml
  const char* key;               ///< where the dedicated file gives it ("geometry.l1", "head.d2[0]")
  const char* unit;              ///< file unit, the same in both files (mm, deg, kg, kg m^2, MPa, m/s^2)
  double (*get)(const Model&);   ///< the model's value in file units; NaN when the file does not give it
  void (*set)(Model&, double);   ///< the value in file units into the model (rows in table order)
};

/// The model's values as format-1 parameters (file units); rows whose value is NaN are left out.
template <class Model>
io::Parameters format1_parameters(const Model& m, const std::vector<Format1Field<Model>>& table) {
  io::Parameters p;
  for (const auto& f : table) {
    const double v = f.get(m);
    if (!std::isnan(v)) p[f.parameter] = v;
  }
  return p;
}

/// A dedicated model from format-1 parameter values (name, value in file units), starting from
/// `base`; nullopt when a row's parameter is missing from `values`. Validates the model.
template <class Model>
std::optional<Model> model_from_format1(const std::vector<std::pair<std::string, double>>& values,
                                        const std::vector<Format1Field<Model>>& table, Model base = Model{}) {
  for (const auto& f : table) {
    const auto it = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == f.parameter; });
    if (it == values.end()) return std::nullopt;
    f.set(base, it->second);
  }
  base.validate();
  return base;
}

/// True when every name in `set` is a parameter of `table` (the dedicated model has it).
template <class Model>
bool names_only_fields(const io::Parameters& set, const std::vector<Format1Field<Model>>& table) {
  for (const auto& entry : set) {  // (no structured binding: clang before 16 cannot capture one)
    const auto& name = entry.first;
    if (std::none_of(table.begin(), table.end(), [&](const auto& f) { return name == f.parameter; })) return false;
  }
  return true;
}

/// One dedicated format, as the dispatch sees it.
struct DedicatedFormat {
  std::string name;  ///< the value of `machine:`, also the built-in format-1 description it maps onto
  /// The file at `path` read by its loader (every problem with line:column, InvalidInput) and
  /// translated by its table into parameters of machines/<name>.yaml.
  io::Parameters (*read)(const std::string& path) = nullptr;
  /// The machine's dedicated accelerator of VSI maps, or null: `m` is the resolved description
  /// (built-in name or dedicated file), `set` the user's --set. Null when there is none for this
  /// machine, or when --set names a parameter the dedicated model does not have.
  std::shared_ptr<const workspace::VsiMapAccelerator> (*accelerator)(const mechanism::Machine& m,
                                                                     const io::Parameters& set) = nullptr;
};

/// Every dedicated format (2upr-pru, 3ptt-2r).
const std::vector<DedicatedFormat>& dedicated_formats();
/// Their names, in that order.
std::vector<std::string> dedicated_format_names();
/// The entry named `name`, or null.
const DedicatedFormat* find_dedicated_format(const std::string& name);

}  // namespace pkm::machines
