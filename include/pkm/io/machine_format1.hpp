#pragma once
/// \file The loader of machine files in format `pkm-machine/1` (the format: docs/machine-format.md;
/// pkm's readings of it: docs/machine-format.md). It builds the generic mechanism::Machine in
/// internal units (mm, rad, t, t*mm^2, mm/s^2, MPa) from a file in engineering units (mm, deg,
/// kg, kg*m^2, m/s^2, MPa). It checks the file itself (keys, types, values, references); the
/// mobility check (mechanism::mobility) is the caller's.
/// io layer: machine files (the loader: builds a mechanism::Machine; README layer table)
#include <cstddef>
#include <string>

#include "pkm/io/expression.hpp"
#include "pkm/mechanism/model.hpp"

namespace pkm::io {

/// The one value of `format:` this loader reads.
inline constexpr const char* kFormat1 = "pkm-machine/1";

/// Limits on inputs (docs/machine-format.md, "Limits on inputs"), each an error naming the
/// place when exceeded: a file of at most 1 MiB, at most `max_limbs` limbs, at most
/// `max_parameters` parameters, at most mechanism::max_limb_freedoms joint freedoms a limb.
inline constexpr std::size_t max_limbs = 100;
inline constexpr std::size_t max_parameters = 10000;
/// Positions (joint points, home) at most 1e12 mm (1000 km) from the base origin in each
/// coordinate; the reference point o at most 1e6 machine sizes from the platform origin.
inline constexpr double max_coordinate_mm = 1e12;
inline constexpr double max_point_distance = 1e6;

/// Loads a format-1 file. `overrides` (--set): replaces parameter values before evaluation, so
/// derived parameters and every expression follow; each name must be a parameter of the file.
/// Throws InvalidInput listing EVERY problem found, each "file:line:column: message".
mechanism::Machine load_format1(const std::string& path, const Parameters& overrides = {});

/// Same from a string (built-in machines embedded in the binary, fuzzing); `label` is the file
/// name in messages. The returned Machine::file is empty.
mechanism::Machine parse_format1(const std::string& text, const std::string& label, const Parameters& overrides = {});

/// The kind of a machine file: "pkm-machine/1" when it has `format:` (any other format value is
/// returned as-is, so the caller can reject it), the value of `machine:` for the older dedicated
/// files (e.g. "2upr-pru", "3ptt-2r"), "" if neither. Throws InvalidInput if the file cannot be
/// read or is not YAML.
std::string machine_file_kind(const std::string& path);

}  // namespace pkm::io
