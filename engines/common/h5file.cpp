// HDF5 writer with dimension scales, provenance and atomic rename (see h5file.hpp).
#include "h5file.hpp"

#include <H5DSpublic.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "build_info.hpp"

namespace granular {

namespace {

// An HDF5 identifier owned by this scope: closed by Close when the scope ends, also when a check throws.
template <herr_t (*Close)(hid_t)>
class Owned {
 public:
  explicit Owned(hid_t id) : id_(id) {}
  Owned(Owned&& o) noexcept : id_(std::exchange(o.id_, -1)) {}
  Owned& operator=(Owned&&) = delete;
  Owned(const Owned&) = delete;
  ~Owned() { close(); }
  operator hid_t() const { return id_; }  // NOLINT: an Owned is used wherever its hid_t would be
  herr_t close() { return id_ >= 0 ? Close(std::exchange(id_, -1)) : 0; }

 private:
  hid_t id_;
};
using Dataset = Owned<H5Dclose>;
using Dataspace = Owned<H5Sclose>;
using Datatype = Owned<H5Tclose>;
using Attribute = Owned<H5Aclose>;
using PropertyList = Owned<H5Pclose>;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

// Creation properties of every dataset: no time stamps (identical runs give identical bytes), and
// chunked with a Fletcher-32 checksum of every chunk, so that a corrupted byte is an error on reading
// instead of a wrong value. Chunks run along the leading dimension; large arrays are also shuffled
// and compressed (the checksum is of the stored bytes: last in the pipeline). An empty array has no
// bytes to check and cannot be chunked: it stays contiguous.
PropertyList dataset_plist(const std::vector<hsize_t>& shape) {
  PropertyList plist(check_id(H5Pcreate(H5P_DATASET_CREATE), "create dataset properties"));
  check(H5Pset_obj_track_times(plist, 0), "switch dataset time stamps off");
  hsize_t total = 1;
  for (auto s : shape) total *= s;
  if (total == 0 || shape.empty()) return plist;
  std::vector<hsize_t> chunk = shape;
  if (total >= 4096) {
    hsize_t rest = 1;
    for (std::size_t i = 1; i < shape.size(); ++i) rest *= shape[i];
    chunk[0] = shape.size() == 1 ? std::min<hsize_t>(shape[0], 65536)
                                 : (rest < 4096 ? std::min<hsize_t>(shape[0], 4096 / rest + 1) : 1);
  }
  check(H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data()), "chunk a dataset");
  if (total >= 4096) {
    check(H5Pset_shuffle(plist), "set the shuffle filter");
    check(H5Pset_deflate(plist, 4), "set the deflate filter");
  }
  check(H5Pset_fletcher32(plist), "set the Fletcher-32 checksum");
  return plist;
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  Datatype type(check_id(H5Tcopy(H5T_C_S1), "copy the string type"));
  check(H5Tset_size(type, value.empty() ? 1 : value.size()), "size a string type");
  check(H5Tset_strpad(type, H5T_STR_NULLTERM), "pad a string type");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "set a string type's character set");
  Dataspace space(check_id(H5Screate(H5S_SCALAR), "create a scalar dataspace"));
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "replace attribute " + name);
  Attribute attr(check_id(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                          "create attribute " + name));
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr, type, padded.data()), "write attribute " + name);
}

template <class T>
void write_numeric_attr(hid_t obj, const std::string& name, const T* data, hsize_t n, hid_t type, bool scalar) {
  Dataspace space(check_id(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr),
                           "create the dataspace of attribute " + name));
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "replace attribute " + name);
  Attribute attr(check_id(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                          "create attribute " + name));
  check(H5Awrite(attr, type, data), "write attribute " + name);
}

template <class T> hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }

// A dataset created and written whole, returned open (for its scales and attributes).
Dataset write_dataset(hid_t group, const std::string& name, hid_t file_type, hid_t memory_type,
                      const std::vector<hsize_t>& shape, const void* data) {
  Dataspace space(check_id(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                           "create the dataspace of " + name));
  const PropertyList plist = dataset_plist(shape);
  Dataset dset(check_id(H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT, plist, H5P_DEFAULT),
                        "create " + name));
  hsize_t total = 1;
  for (auto s : shape) total *= s;
  if (total > 0) check(H5Dwrite(dset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  return dset;
}

void describe(hid_t dset, const std::string& units, const std::string& long_name) {
  if (!units.empty()) write_string_attr(dset, "units", units);
  if (!long_name.empty()) write_string_attr(dset, "long_name", long_name);
}

}  // namespace

// The open file, shared by its groups. H5F_CLOSE_STRONG: closing it closes the groups still open.
struct H5FileState {
  hid_t id = -1;
  bool open() const { return id >= 0; }
  herr_t close() { return id >= 0 ? H5Fclose(std::exchange(id, -1)) : 0; }
  ~H5FileState() { close(); }
};

H5Group::H5Group(hid_t id, std::shared_ptr<H5FileState> file) : id_(id), file_(std::move(file)) {}
H5Group::H5Group(H5Group&& o) noexcept : id_(std::exchange(o.id_, -1)), file_(std::move(o.file_)) {}
H5Group& H5Group::operator=(H5Group&& o) noexcept {
  if (this != &o) {
    close();
    id_ = std::exchange(o.id_, -1);
    file_ = std::move(o.file_);
  }
  return *this;
}
H5Group::~H5Group() { close(); }
void H5Group::close() {
  if (id_ >= 0 && file_ && file_->open()) H5Gclose(id_);  // (after the file's close it is closed already)
  id_ = -1;
}

H5Group H5Group::group(const std::string& name) {
  const PropertyList plist(check_id(H5Pcreate(H5P_GROUP_CREATE), "create group properties"));
  check(H5Pset_obj_track_times(plist, 0), "switch group time stamps off");
  return H5Group(check_id(H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, plist, H5P_DEFAULT), "create group " + name),
                 file_);
}

void H5Group::coordinate(const std::string& name, const std::vector<double>& values, const std::string& units,
                         const std::string& long_name) {
  const Dataset dset = write_dataset(id_, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, {values.size()}, values.data());
  check(H5DSset_scale(dset, name.c_str()), "make " + name + " a dimension scale");
  describe(dset, units, long_name);
}

std::size_t H5Group::dim_length(const std::string& dim) const {
  const hid_t id = H5Dopen2(id_, dim.c_str(), H5P_DEFAULT);
  if (id < 0) throw std::runtime_error("HDF5: dimension '" + dim + "' has no coordinate in this group");
  const Dataset d(id);
  const Dataspace s(check_id(H5Dget_space(d), "read the shape of " + dim));
  hsize_t n = 0;
  check(H5Sget_simple_extent_dims(s, &n, nullptr), "read the length of " + dim);
  return n;
}

void H5Group::attach(hid_t dset, const std::vector<std::string>& dims) {
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const Dataset scale(check_id(H5Dopen2(id_, dims[i].c_str(), H5P_DEFAULT), "open dimension " + dims[i]));
    check(H5DSattach_scale(dset, scale, static_cast<unsigned>(i)), "attach dimension " + dims[i]);
  }
}

template <class T>
void H5Group::write_variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<T>& data,
                             hid_t type, const std::string& units, const std::string& long_name) {
  std::vector<hsize_t> shape;
  hsize_t total = 1;
  for (const auto& d : dims) {
    shape.push_back(dim_length(d));
    total *= shape.back();
  }
  if (total != data.size())
    throw std::runtime_error("HDF5: variable " + name + " has " + std::to_string(data.size()) +
                             " values for a shape of " + std::to_string(total));
  const Dataset dset = write_dataset(id_, name, type, native_type<T>(), shape, data.data());
  attach(dset, dims);
  describe(dset, units, long_name);
}

void H5Group::variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<double>& data,
                       const std::string& units, const std::string& long_name) {
  write_variable(name, dims, data, H5T_IEEE_F64LE, units, long_name);
}
void H5Group::variable(const std::string& name, const std::vector<std::string>& dims,
                       const std::vector<std::int32_t>& data, const std::string& units, const std::string& long_name) {
  write_variable(name, dims, data, H5T_STD_I32LE, units, long_name);
}
void H5Group::variable(const std::string& name, const std::vector<std::string>& dims, const std::vector<float>& data,
                       const std::string& units, const std::string& long_name) {
  write_variable(name, dims, data, H5T_IEEE_F32LE, units, long_name);
}

void H5Group::attribute(const std::string& name, const AttrValue& value) {
  if (const auto* d = std::get_if<double>(&value)) write_numeric_attr(id_, name, d, 1, H5T_NATIVE_DOUBLE, true);
  else if (const auto* i = std::get_if<std::int64_t>(&value)) write_numeric_attr(id_, name, i, 1, H5T_NATIVE_INT64, true);
  else if (const auto* s = std::get_if<std::string>(&value)) write_string_attr(id_, name, *s);
  else {
    const auto& v = std::get<std::vector<double>>(value);
    const double none = 0.0;
    write_numeric_attr(id_, name, v.empty() ? &none : v.data(), v.size(), H5T_NATIVE_DOUBLE, false);
  }
}

void H5Group::attributes(const Attributes& values) {
  for (const auto& [k, v] : values) attribute(k, v);
}

namespace {

// The temporary file being written, removed when SIGINT, SIGTERM or SIGHUP ends the program (the
// destructor does not run then; unlink is async-signal-safe). One file at a time: the engines write
// one. A signal the program inherited as ignored (nohup, background jobs) stays ignored. SIGKILL
// cannot be caught: its file stays, under the .tmp- name only.
char g_pending[4096];
volatile std::sig_atomic_t g_has_pending = 0;

extern "C" void remove_pending_and_reraise(int sig) {
  if (g_has_pending) unlink(g_pending);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void remove_on_signal(const std::string& tmp) {
  if (tmp.size() >= sizeof g_pending) return;
  g_has_pending = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  std::memcpy(g_pending, tmp.c_str(), tmp.size() + 1);
  std::atomic_signal_fence(std::memory_order_seq_cst);  // (the path is complete before the flag says so)
  g_has_pending = 1;
  struct sigaction action {};
  action.sa_handler = remove_pending_and_reraise;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &action, nullptr);
  }
}

}  // namespace

H5File::H5File(std::string path) : path_(std::move(path)) {
  tmp_ = temporary_path(path_);
  remove_on_signal(tmp_);  // (before the file exists: no window in which a signal leaves it)
  // A file whose flush failed (disk full) cannot be closed, and the library's exit handler would
  // close it again and crash: the handler is not installed, and every object is closed here.
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions with our own messages
  hid_t f = -1;
  {
    // No time stamps on the root group either; the format of HDF5 1.8, readable by every netCDF-4.
    const PropertyList fcpl(H5Pcreate(H5P_FILE_CREATE)), fapl(H5Pcreate(H5P_FILE_ACCESS));
    if (fcpl >= 0 && fapl >= 0 && H5Pset_obj_track_times(fcpl, 0) >= 0 &&
        H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18) >= 0 &&
        H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG) >= 0)
      f = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  }
  if (f < 0) {
    g_has_pending = 0;
    throw std::runtime_error("cannot write output file '" + path_ + "'");
  }
  file_ = std::make_shared<H5FileState>();
  file_->id = f;
  root_ = std::make_unique<H5Group>(check_id(H5Gopen2(f, "/", H5P_DEFAULT), "open root group"), file_);
}

H5File::~H5File() {
  if (!committed_) {
    root_.reset();
    if (file_) file_->close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  g_has_pending = 0;  // (after the removal: a signal before it still removes the file)
}

void H5File::provenance(const std::string& engine, const Attributes& parameters) {
  root_->attribute("engine", engine);
  root_->attribute("version", std::string(kVersion));
  root_->attribute("git_commit", std::string(kGitCommit));
  root_->attribute("hdf5_version", std::to_string(H5_VERS_MAJOR) + "." + std::to_string(H5_VERS_MINOR) + "." +
                                       std::to_string(H5_VERS_RELEASE));
  root_->attributes(parameters);
}

void H5File::commit() {
  if (committed_) return;
  root_.reset();
  if (H5Fflush(file_->id, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("HDF5: cannot flush " + tmp_);
  if (file_->close() < 0) throw std::runtime_error("HDF5: cannot close " + tmp_);
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  g_has_pending = 0;
  if (ec) throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
  committed_ = true;
}

}  // namespace granular
