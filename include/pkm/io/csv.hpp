#pragma once
/// \file CSV forms of results.
#include <string>

#include "pkm/workspace/map.hpp"

namespace pkm::io {

/// A map as CSV with header `<outer_name>,<inner_name>,<value_name>,status`; coordinates
/// are multiplied by `coord_scale` (e.g. rad -> deg); the value is empty unless status is
/// `ok` or `ill-conditioned` (kept, flagged); status is ok / ill-conditioned / singular /
/// unreachable / limit. Rows are formatted in parallel.
std::string map_csv(const workspace::Map2D& map, const std::string& outer_name, const std::string& inner_name,
                    const std::string& value_name, double coord_scale);
/// Same with one scale per coordinate (e.g. an angle in deg against a length in mm).
std::string map_csv(const workspace::Map2D& map, const std::string& outer_name, const std::string& inner_name,
                    const std::string& value_name, double outer_scale, double inner_scale);

}  // namespace pkm::io
