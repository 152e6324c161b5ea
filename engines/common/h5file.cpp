// HDF5 writer with dimension scales, provenance and atomic rename (see h5file.hpp).
#include "h5file.hpp"

#include <H5DSpublic.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "build_info.hpp"

namespace granular {

struct H5FileState {
  hid_t id = -1;
  bool open() const { return id >= 0; }
  void close() {
    if (id >= 0) H5Fclose(id);  // H5F_CLOSE_STRONG: closes the groups too
    id = -1;
  }
  ~H5FileState() { close(); }
};

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

// Property list that switches time stamps off (reproducible bytes) and, for large arrays, chunks
// and compresses along the leading dimension.
hid_t dataset_plist(const std::vector<hsize_t>& shape) {
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(plist, 0);
  hsize_t total = 1;
  for (auto s : shape) total *= s;
  if (total >= 4096 && !shape.empty() && shape[0] > 0) {
    std::vector<hsize_t> chunk = shape;
    chunk[0] = 1;
    hsize_t rest = 1;
    for (std::size_t i = 1; i < shape.size(); ++i) rest *= shape[i];
    if (shape.size() == 1) chunk[0] = std::min<hsize_t>(shape[0], 65536);
    else if (rest < 4096) chunk[0] = std::min<hsize_t>(shape[0], 4096 / rest + 1);
    H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(plist);
    H5Pset_deflate(plist, 4);
  }
  return plist;
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t attr = check_id(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr, type, padded.data()), "write attribute " + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

template <class T>
void write_numeric_attr(hid_t obj, const std::string& name, const T* data, hsize_t n, hid_t type, bool scalar) {
  hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t attr = check_id(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name);
  check(H5Awrite(attr, type, data), "write attribute " + name);
  H5Aclose(attr);
  H5Sclose(space);
}

template <class T> hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }

}  // namespace

H5Group::H5Group(hid_t id, std::shared_ptr<H5FileState> file) : id_(id), file_(std::move(file)) {}
H5Group::H5Group(H5Group&& o) noexcept : id_(o.id_), file_(std::move(o.file_)) { o.id_ = -1; }
H5Group& H5Group::operator=(H5Group&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && file_ && file_->open()) H5Gclose(id_);
    id_ = o.id_;
    file_ = std::move(o.file_);
    o.id_ = -1;
  }
  return *this;
}
H5Group::~H5Group() {
  if (id_ >= 0 && file_ && file_->open()) H5Gclose(id_);
}

H5Group H5Group::group(const std::string& name) {
  hid_t plist = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(plist, 0);
  hid_t g = check_id(H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, plist, H5P_DEFAULT), "create group " + name);
  H5Pclose(plist);
  return H5Group(g, file_);
}

void H5Group::coordinate(const std::string& name, const std::vector<double>& values, const std::string& units,
                         const std::string& long_name) {
  const hsize_t n = values.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t plist = dataset_plist({n});
  hid_t dset = check_id(H5Dcreate2(id_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT),
                        "create coordinate " + name);
  if (n > 0) check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + name);
  check(H5DSset_scale(dset, name.c_str()), "make " + name + " a dimension scale");
  if (!units.empty()) write_string_attr(dset, "units", units);
  if (!long_name.empty()) write_string_attr(dset, "long_name", long_name);
  H5Dclose(dset);
  H5Pclose(plist);
  H5Sclose(space);
}

std::size_t H5Group::dim_length(const std::string& dim) const {
  hid_t d = H5Dopen2(id_, dim.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("HDF5: dimension '" + dim + "' has no coordinate in this group");
  hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(s, &n, nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return n;
}

void H5Group::attach(hid_t dset, const std::vector<std::string>& dims, const std::vector<hsize_t>&) {
  for (std::size_t i = 0; i < dims.size(); ++i) {
    hid_t scale = H5Dopen2(id_, dims[i].c_str(), H5P_DEFAULT);
    check(H5DSattach_scale(dset, scale, static_cast<unsigned>(i)), "attach dimension " + dims[i]);
    H5Dclose(scale);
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
  hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  hid_t plist = dataset_plist(shape);
  hid_t dset = check_id(H5Dcreate2(id_, name.c_str(), type, space, H5P_DEFAULT, plist, H5P_DEFAULT),
                        "create variable " + name);
  if (total > 0) check(H5Dwrite(dset, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
  attach(dset, dims, shape);
  if (!units.empty()) write_string_attr(dset, "units", units);
  if (!long_name.empty()) write_string_attr(dset, "long_name", long_name);
  H5Dclose(dset);
  H5Pclose(plist);
  H5Sclose(space);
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
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions with our own messages
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V18);
  H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
  hid_t f = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  H5Pclose(fcpl);
  H5Pclose(fapl);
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
  file_->close();
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  g_has_pending = 0;
  if (ec) throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
  committed_ = true;
}

}  // namespace granular
