// io layer: outputs (result writers, above what they report; README layer table)
#include "pkm/io/hdf5.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>

#include "pkm/core/error.hpp"

namespace pkm::io {

namespace {

/// Closes an HDF5 handle when it goes out of scope.
struct Handle {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0 && close) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::vector<hsize_t> dims(const std::vector<std::size_t>& shape) {
  std::vector<hsize_t> d(shape.begin(), shape.end());
  return d;
}

}  // namespace

Hdf5File::Hdf5File(const std::filesystem::path& path) : path_(path) {
  quiet();
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw InvalidInput(fmt::format("cannot write {}: HDF5 could not create the file", path.string()));
}

Hdf5File::~Hdf5File() {
  for (auto c : columns_) H5Dclose(static_cast<hid_t>(c));
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void Hdf5File::close() {
  if (file_ < 0) return;
  for (auto c : columns_) H5Dclose(static_cast<hid_t>(c));
  columns_.clear();
  const herr_t e = H5Fclose(static_cast<hid_t>(file_));
  file_ = -1;
  if (e < 0) throw InvalidInput(fmt::format("cannot write {}: HDF5 could not close the file (disk full?)", path_.string()));
}

namespace {

void write_dataset(hid_t file, const std::filesystem::path& path, const std::string& name, hid_t mem_type,
                   hid_t file_type, const void* data, const std::vector<std::size_t>& shape) {
  const auto d = dims(shape);
  Handle space(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // contiguous and uncompressed: written at disk speed, read by any HDF5 reader
  Handle set(space.id < 0 ? H5I_INVALID_HID
                          : H5Dcreate2(file, name.c_str(), file_type, space.id, H5P_DEFAULT, plist.id, H5P_DEFAULT),
             H5Dclose);
  if (set.id < 0 || H5Dwrite(set.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw InvalidInput(fmt::format("cannot write {}: HDF5 could not write the dataset '{}'", path.string(), name));
}

}  // namespace

void Hdf5File::dataset(const std::string& name, const double* data, const std::vector<std::size_t>& shape) {
  require(file_ >= 0, "hdf5: the file is closed");
  write_dataset(static_cast<hid_t>(file_), path_, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, shape);
}

void Hdf5File::dataset(const std::string& name, const std::uint8_t* data, const std::vector<std::size_t>& shape) {
  require(file_ >= 0, "hdf5: the file is closed");
  write_dataset(static_cast<hid_t>(file_), path_, name, H5T_NATIVE_UINT8, H5T_STD_U8LE, data, shape);
}

std::size_t Hdf5File::column(const std::string& name, std::size_t chunk_rows) {
  require(file_ >= 0, "hdf5: the file is closed");
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = std::max<std::size_t>(1, chunk_rows);
  Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hid_t set = H5I_INVALID_HID;
  if (space.id >= 0 && plist.id >= 0 && H5Pset_chunk(plist.id, 1, &chunk) >= 0)
    set = H5Dcreate2(static_cast<hid_t>(file_), name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, plist.id,
                     H5P_DEFAULT);
  if (set < 0) throw InvalidInput(fmt::format("cannot write {}: HDF5 could not create the dataset '{}'", path_.string(), name));
  columns_.push_back(set);
  lengths_.push_back(0);
  names_.push_back(name);
  return columns_.size() - 1;
}

void Hdf5File::append(std::size_t index, const double* data, std::size_t n) {
  require(file_ >= 0 && index < columns_.size(), "hdf5: no such column");
  if (n == 0) return;
  const auto set = static_cast<hid_t>(columns_[index]);
  const hsize_t start = lengths_[index], count = n, total = start + n;
  bool ok = H5Dset_extent(set, &total) >= 0;
  if (ok) {
    Handle file_space(H5Dget_space(set), H5Sclose);
    Handle mem_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    ok = file_space.id >= 0 && mem_space.id >= 0 &&
         H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr) >= 0 &&
         H5Dwrite(set, H5T_NATIVE_DOUBLE, mem_space.id, file_space.id, H5P_DEFAULT, data) >= 0;
  }
  if (!ok)
    throw InvalidInput(fmt::format("cannot write {}: HDF5 could not append to '{}' (disk full?)", path_.string(), names_[index]));
  lengths_[index] = total;
}

void Hdf5File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  require(file_ >= 0, "hdf5: the file is closed");
  const auto fail = [&] {
    return InvalidInput(fmt::format("cannot write {}: HDF5 could not write the attribute '{}' of '{}'", path_.string(),
                                    name, object));
  };
  // a variable-length UTF-8 string: h5py reads it as str, MATLAB's h5readatt as char
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.id < 0 || H5Tset_size(type.id, H5T_VARIABLE) < 0 || H5Tset_cset(type.id, H5T_CSET_UTF8) < 0) throw fail();
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle obj(H5Oopen(static_cast<hid_t>(file_), object.c_str(), H5P_DEFAULT), H5Oclose);
  if (space.id < 0 || obj.id < 0) throw fail();
  Handle attr(H5Acreate2(obj.id, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* text = value.c_str();
  if (attr.id < 0 || H5Awrite(attr.id, type.id, &text) < 0) throw fail();
}

}  // namespace pkm::io
