#include "lagat/h5/h5_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <mutex>

#include "lagat/util/error.hpp"

namespace lagat::h5 {

namespace {

// HDF5 prints its error stack by default; our errors say what failed instead.
void quiet_hdf5() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

// Variable-length strings: only for reading attributes of older files (their
// bytes live in HDF5's global heap, which libhdf5 1.10 reads unsafely from a
// damaged file). Everything written is fixed-length.
Handle variable_string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// ": <strerror>" after a failed HDF5 call that did I/O (libhdf5 leaves errno set).
std::string io_reason() { return errno ? std::string(": ") + std::strerror(errno) : std::string(); }

// A NUL-padded UTF-8 string of `bytes` bytes, stored inline (in the chunk or the
// object header, both covered by HDF5's checksums or deflate's).
Handle fixed_string_type(size_t bytes) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), bytes);
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// Files are written in the HDF5 1.8 format: superblock v2 and v2 object
// headers, whose metadata carry checksums, so that a damaged file is refused by
// libhdf5 instead of being misread. Not 1.10's (superblock v3): its
// file-consistency flags leave a file whose writer was killed unopenable until
// h5clear runs, and a killed append must leave a readable file.
Handle access_properties() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  return fapl;
}

// An element type as stored in the file (little-endian, fixed size) and in
// memory; strings have neither (a fixed_string_type is made per use).
struct TypePair {
  hid_t file = -1, memory = -1;
};

TypePair types_of(Type t) {
  switch (t) {
    case Type::kU8:
      return {H5T_STD_U8LE, H5T_NATIVE_UINT8};
    case Type::kI16:
      return {H5T_STD_I16LE, H5T_NATIVE_INT16};
    case Type::kI32:
      return {H5T_STD_I32LE, H5T_NATIVE_INT32};
    case Type::kI64:
      return {H5T_STD_I64LE, H5T_NATIVE_INT64};
    case Type::kF32:
      return {H5T_IEEE_F32LE, H5T_NATIVE_FLOAT};
    case Type::kF64:
      return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
    case Type::kString:
      break;
  }
  return {};
}

hid_t file_type(Type t) { return types_of(t).file; }
hid_t memory_type(Type t) { return types_of(t).memory; }

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

void File::fail(const std::string& what) const { throw Error(path_ + ": HDF5: " + what); }

File File::create(const std::string& path) {
  quiet_hdf5();
  File f;
  f.path_ = path;
  const Handle fapl = access_properties();
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.get(), false);  // the root group: no timestamps either
  errno = 0;
  f.file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
  if (!f.file_.valid()) f.fail("cannot create the file" + io_reason());
  return f;
}

File File::open(const std::string& path, bool writable, bool legacy) {
  quiet_hdf5();
  File f;
  f.path_ = path;
  f.allow_variable_strings_ = legacy;
  if (H5Fis_hdf5(path.c_str()) <= 0) f.fail("not an HDF5 file (or unreadable)");
  f.file_ = Handle(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT),
                   H5Fclose);
  if (!f.file_.valid()) f.fail(writable ? "cannot open for writing" : "cannot open");
  if (!legacy) {
    H5F_info2_t info;
    if (H5Fget_info2(f.id(), &info) < 0 || info.super.version < 2)
      f.fail(
          "in the HDF5 format before 1.8 (no metadata checksums), which lagat reads only for "
          "shipped models (a dataset of an earlier version? pack it again with dataset pack)");
  }
  return f;
}

void File::create_group(const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), false);  // reproducible files: no timestamps
  Handle g(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail("cannot create group " + name);
}

void File::create_column(const std::string& name, Type type, hsize_t chunk) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(props.get(), false);  // reproducible files: no timestamps
  H5Pset_chunk(props.get(), 1, &chunk);
  Handle str;
  hid_t ftype = file_type(type);
  if (type == Type::kString) {
    str = fixed_string_type(kStringBytes);
    ftype = str.get();
  }
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    H5Pset_shuffle(props.get());
    H5Pset_deflate(props.get(), 4);
  }
  Handle d(
      H5Dcreate2(id(), name.c_str(), ftype, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT),
      H5Dclose);
  if (!d.valid()) fail("cannot create dataset " + name);
}

hsize_t File::extent(const std::string& name) const {
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail("missing dataset " + name);
  Handle space(H5Dget_space(d.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) fail(name + " is not one-dimensional");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  return n;
}

namespace {

// The file space of dset with rows [offset, offset + count) selected.
Handle select_rows(hid_t dset, hsize_t offset, hsize_t count) {
  Handle space(H5Dget_space(dset), H5Sclose);
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &offset, nullptr, &count, nullptr);
  return space;
}

// Rows [offset, offset + count) of dataset `d` and the memory side of a transfer:
// what write_rows and read_rows share.
struct RowTransfer {
  Handle file_space, memory_space, string_memory_type;
  hid_t memory = -1;
};

RowTransfer row_transfer(hid_t d, Type type, hsize_t offset, hsize_t count) {
  RowTransfer t;
  t.file_space = select_rows(d, offset, count);
  t.memory_space = Handle(H5Screate_simple(1, &count, nullptr), H5Sclose);
  t.memory = memory_type(type);
  if (type == Type::kString) {
    t.string_memory_type = fixed_string_type(kStringBytes);
    t.memory = t.string_memory_type.get();
  }
  return t;
}

}  // namespace

void File::write_rows(const std::string& name, Type type, hsize_t offset, hsize_t count,
                      const void* data) {
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail("missing dataset " + name);
  const hsize_t size = offset + count;
  if (H5Dset_extent(d.get(), &size) < 0) fail("cannot extend " + name);
  if (count == 0) return;
  const RowTransfer t = row_transfer(d.get(), type, offset, count);
  errno = 0;
  if (H5Dwrite(d.get(), t.memory, t.memory_space.get(), t.file_space.get(), H5P_DEFAULT, data) < 0)
    fail("cannot write " + name + io_reason());
  // Closing writes the dataset's cached chunks: its failure (a full disk) is a
  // failed write, not something for a destructor to drop.
  if (H5Dclose(d.release()) < 0) fail("cannot write " + name + io_reason());
}

void File::write_strings(const std::string& name, hsize_t offset,
                         const std::vector<std::string>& rows) {
  std::vector<char> bytes(rows.size() * kStringBytes, '\0');
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].size() >= kStringBytes || rows[k].find('\0') != std::string::npos)
      fail(name + ": '" + rows[k].substr(0, 40) + "...' does not fit " +
           std::to_string(kStringBytes - 1) + " bytes without NUL");
    std::copy(rows[k].begin(), rows[k].end(), bytes.begin() + k * kStringBytes);
  }
  write_rows(name, Type::kString, offset, rows.size(), bytes.data());
}

// The chunk index of the 1.8 format carries no checksum, and libhdf5 1.10.8
// copies past a chunk's buffer when a damaged index says a deflated chunk skipped
// its filter (found by fuzzing). Every chunk is checked before a read: all
// filters applied (lagat never skips one) and stored inside the file.
void File::check_chunks(hid_t d, const std::string& name) const {
  Handle dcpl(H5Dget_create_plist(d), H5Pclose);
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return;
  const int filters = H5Pget_nfilters(dcpl.get());
  Handle space(H5Dget_space(d), H5Sclose);
  hsize_t chunks = 0, file_bytes = 0;
  if (H5Dget_num_chunks(d, space.get(), &chunks) < 0 || H5Fget_filesize(id(), &file_bytes) < 0)
    fail(name + ": cannot list its chunks (a damaged file?)");
  for (hsize_t k = 0; k < chunks; ++k) {
    hsize_t at[H5S_MAX_RANK] = {}, bytes = 0;
    unsigned mask = 0;
    haddr_t addr = HADDR_UNDEF;
    if (H5Dget_chunk_info(d, space.get(), k, at, &mask, &addr, &bytes) < 0 || addr == HADDR_UNDEF ||
        (filters > 0 && mask != 0) || bytes == 0 || addr > file_bytes || bytes > file_bytes - addr)
      fail(name + ": chunk " + std::to_string(k) + " is damaged (a damaged file?)");
  }
}

void File::read_rows(const std::string& name, Type type, hsize_t offset, hsize_t count,
                     void* data) const {
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail("missing dataset " + name);
  check_chunks(d.get(), name);
  if (extent(name) < offset + count) fail(name + " holds fewer rows than committed");
  if (count == 0) return;
  const RowTransfer t = row_transfer(d.get(), type, offset, count);
  {
    Handle ft(H5Dget_type(d.get()), H5Tclose);
    if (H5Tget_class(ft.get()) != H5Tget_class(t.memory) ||
        H5Tget_size(ft.get()) != H5Tget_size(t.memory) ||
        (type == Type::kString && H5Tis_variable_str(ft.get()) != 0))
      fail(name + " has an unexpected element type" +
           (type == Type::kString
                ? std::string(" (not strings of ") + std::to_string(kStringBytes) + " bytes)"
                : std::string()));
  }
  if (H5Dread(d.get(), t.memory, t.memory_space.get(), t.file_space.get(), H5P_DEFAULT, data) < 0)
    fail("cannot read " + name);
}

std::vector<std::string> File::read_strings(const std::string& name, hsize_t offset,
                                            hsize_t count) const {
  std::vector<char> bytes(count * kStringBytes, '\0');
  read_rows(name, Type::kString, offset, count, bytes.data());
  std::vector<std::string> out(count);
  for (hsize_t k = 0; k < count; ++k) {
    const char* p = bytes.data() + k * kStringBytes;
    out[k].assign(p, std::find(p, p + kStringBytes, '\0'));
  }
  return out;
}

void File::write_array(const std::string& name, Type type, const std::vector<hsize_t>& dims,
                       const void* data) {
  if (type == Type::kString) fail("write_array takes numbers, not strings (" + name + ")");
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), false);  // reproducible files: no timestamps
  Handle d(H5Dcreate2(id(), name.c_str(), file_type(type), space.get(), H5P_DEFAULT, dcpl.get(),
                      H5P_DEFAULT),
           H5Dclose);
  if (!d.valid()) fail("cannot create dataset " + name);
  errno = 0;
  if (H5Dwrite(d.get(), memory_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write " + name + io_reason());
  if (H5Dclose(d.release()) < 0) fail("cannot write " + name + io_reason());
}

bool File::has_dataset(const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos ||
      H5Lexists(id(), name.c_str(), H5P_DEFAULT) <= 0)
    return false;
  const Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);  // fails on a group
  return d.valid();
}

std::vector<hsize_t> File::dims(const std::string& name) const {
  if (!has_dataset(name)) fail("missing dataset " + name);
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("cannot read the shape of " + name);
  std::vector<hsize_t> out(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), out.data(), nullptr);
  return out;
}

void File::read_array(const std::string& name, Type type, void* data) const {
  if (!has_dataset(name)) fail("missing dataset " + name);
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle ft(H5Dget_type(d.get()), H5Tclose);
  const hid_t mtype = memory_type(type);
  if (type == Type::kString || H5Tget_class(ft.get()) != H5Tget_class(mtype) ||
      H5Tget_size(ft.get()) != H5Tget_size(mtype))
    fail(name + " has an unexpected element type");
  if (H5Dread(d.get(), mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("cannot read " + name);
}

std::vector<std::string> File::dataset_names() const {
  std::vector<std::string> names;
  auto visit = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  };
  if (H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, visit, &names) < 0)
    fail("cannot list the datasets");
  names.erase(std::remove_if(names.begin(), names.end(),
                             [this](const std::string& n) { return !has_dataset(n); }),
              names.end());
  return names;
}

void File::write_attr_i64s(const std::string& name, const std::vector<long long>& values) {
  const hsize_t n = values.size();
  if (H5Aexists(id(), name.c_str()) > 0) {
    Handle a(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(n))
      fail("attribute " + name + " changed size");
    if (H5Awrite(a.get(), H5T_NATIVE_LLONG, values.data()) < 0)
      fail("cannot write attribute " + name);
    return;
  }
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle a(H5Acreate2(id(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), H5T_NATIVE_LLONG, values.data()) < 0)
    fail("cannot write attribute " + name);
}

std::vector<long long> File::read_attr_i64s(const std::string& name) const {
  if (!has_attr(name)) fail("missing attribute " + name);
  Handle a(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0 || n > (1 << 20)) fail("attribute " + name + " has a bad size");
  std::vector<long long> v(static_cast<size_t>(n));
  Handle t(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(t.get()) != H5T_INTEGER || H5Aread(a.get(), H5T_NATIVE_LLONG, v.data()) < 0)
    fail("cannot read attribute " + name);
  return v;
}

void File::write_attr_string(const std::string& name, const std::string& value) {
  if (H5Aexists(id(), name.c_str()) > 0) H5Adelete(id(), name.c_str());
  Handle t = fixed_string_type(value.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(id(), name.c_str(), t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), t.get(), value.c_str()) < 0)
    fail("cannot write attribute " + name);
}

std::string File::read_attr_string(const std::string& name) const {
  if (!has_attr(name)) fail("missing attribute " + name);
  Handle a(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle ft(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(ft.get()) != H5T_STRING) fail("attribute " + name + " is not a string");
  if (H5Tis_variable_str(ft.get()) > 0) {
    if (!allow_variable_strings_) fail("attribute " + name + " is a variable-length string");
    Handle t = variable_string_type();
    char* p = nullptr;
    if (H5Aread(a.get(), t.get(), &p) < 0) fail("cannot read attribute " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  std::string s(H5Tget_size(ft.get()), '\0');
  if (H5Aread(a.get(), ft.get(), s.data()) < 0) fail("cannot read attribute " + name);
  return s.substr(0, s.find('\0'));
}

bool File::has_attr(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

void File::flush() {
  errno = 0;
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush" + io_reason());
}

void File::close() {
  errno = 0;
  const hid_t f = file_.release();
  if (f >= 0 && H5Fclose(f) < 0) fail("cannot close" + io_reason());
}

}  // namespace lagat::h5
