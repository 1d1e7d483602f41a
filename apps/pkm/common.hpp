#pragma once
// Parsing and validation of CLI values shared by subcommands. Every function throws
// pkm::InvalidInput with a message naming the flag and the bad value.
#include <filesystem>
#include <string>
#include <vector>

#include "pkm/spatial/types.hpp"

namespace pkm::cli {

/// Comma-separated numbers, exactly `n` of them (n = 0: any count >= 1), all finite.
std::vector<double> parse_list(const std::string& flag, const std::string& text, std::size_t n = 0);

/// Magnitudes a non-zero wrench component may have (N, N*mm): the deformation C W and the VSI
/// 1 / (W^T C W) stay representable for compliances of 1e-20 to 1e20.
inline constexpr double kMinWrench = 1e-100, kMaxWrench = 1e100;

/// "Fx,Fy,Fz,Mx,My,Mz" (N and N*mm) -> wrench: not all zero, each non-zero component within
/// [kMinWrench, kMaxWrench] in magnitude.
Vec6 parse_wrench(const std::string& flag, const std::string& text);

/// "FROM:TO:N" -> N equally spaced values from FROM to TO inclusive (N >= 1; N = 1 needs
/// FROM == TO).
std::vector<double> parse_range(const std::string& flag, const std::string& text);

/// A finite number.
double require_finite(const std::string& flag, double v);

/// True when stderr is a terminal (progress bars).
bool stderr_is_tty();

/// Prints a titled 6x6 matrix on stdout, one row a line (fmt_num entries).
void print_matrix(const char* title, const Mat6& M);

/// Formats a number for tables: 5 significant digits, scientific when small or large.
std::string fmt_num(double v);

/// `--out` of a command that writes a folder of files: refused (InvalidInput) when it ends in the
/// extension of one of the files (.csv, .npy, .h5, .hdf5, .png, .json), a file name by mistake.
void require_folder_name(const std::string& out);

/// Removes from `final_dir` the files an earlier run of the same command left that this run does
/// not write again (names matching `patterns`, '*' any text; none of `staged`), so that the folder
/// holds one run's results; says so on stderr. Call just before StagedDir::commit().
void remove_stale_outputs(const std::filesystem::path& final_dir, const std::filesystem::path& staged,
                          const std::vector<std::string>& patterns);

}  // namespace pkm::cli
