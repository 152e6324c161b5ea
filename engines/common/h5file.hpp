// HDF5 output shared by the engines (SPEC section 7).
//
// * Written to "<path>.tmp-<pid>" and renamed to <path> by commit(); a file that was never committed
//   (error, exception, SIGINT, SIGTERM, SIGHUP) is removed, so nothing under the final name is ever
//   half-written (after SIGKILL, which cannot be caught, the .tmp- file stays behind).
// * Coordinates are dimension scales, and variables attach them by name, so that
//   xarray.open_dataset(path, engine="h5netcdf", group=...) returns a fully labelled Dataset.
// * Object time stamps are off, so identical runs give identical bytes.
// * Every non-empty dataset is chunked with a Fletcher-32 checksum: a corrupted byte is a read error.
// * Every HDF5 identifier is owned by an object that closes it, also when a check throws.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "attribute.hpp"

namespace granular {

struct H5FileState;  // the open file, shared by its groups

class H5Group {
 public:
  H5Group(hid_t id, std::shared_ptr<H5FileState> file);
  H5Group(H5Group&&) noexcept;
  H5Group& operator=(H5Group&&) noexcept;
  H5Group(const H5Group&) = delete;
  ~H5Group();

  H5Group group(const std::string& name);  // creates a subgroup

  // A 1D coordinate variable that is also a dimension scale named `name`.
  void coordinate(const std::string& name, const std::vector<double>& values, const std::string& units = "",
                  const std::string& long_name = "");
  // A variable on dimensions previously made coordinates in this group; data in row-major order.
  void variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<double>& data,
                const std::string& units = "", const std::string& long_name = "");
  void variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<std::int32_t>& data,
                const std::string& units = "", const std::string& long_name = "");
  void variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<float>& data,
                const std::string& units = "", const std::string& long_name = "");

  void attribute(const std::string& name, const AttrValue& value);
  void attributes(const Attributes& values);

  hid_t id() const { return id_; }

 private:
  std::size_t dim_length(const std::string& dim) const;
  void attach(hid_t dset, const std::vector<std::string>& dims);
  void close();
  template <class T>
  void write_variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<T>& data,
                      hid_t type, const std::string& units, const std::string& long_name);
  hid_t id_ = -1;
  std::shared_ptr<H5FileState> file_;
};

class H5File {
 public:
  // Opens the temporary file; throws std::runtime_error naming the path if it cannot.
  explicit H5File(std::string path);
  ~H5File();  // removes the temporary file unless committed
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  H5Group& root() { return *root_; }
  // The temporary file written before the rename: path.tmp-<pid>, beside the final file.
  static std::string temporary_path(const std::string& path) { return path + ".tmp-" + std::to_string(getpid()); }
  // Provenance of SPEC section 7: engine, version, git commit, every parameter.
  void provenance(const std::string& engine, const Attributes& parameters);
  // Closes the file (and every group still open in it) and renames it to its final name.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return tmp_; }

 private:
  std::string path_, tmp_;
  std::shared_ptr<H5FileState> file_;
  std::unique_ptr<H5Group> root_;
  bool committed_ = false;
};

}  // namespace granular
