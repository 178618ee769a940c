#pragma once
// Thin RAII over the HDF5 C API: 1-D chunked extendible datasets (the
// trajectory store), fixed N-D arrays (model.h5's weights), scalar/array
// attributes. Each failure throws lagat::Error naming the file.
// HDF5 (Debian's serial build) is not thread-safe: call from one thread only.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lagat::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  hid_t release() {  // gives up ownership without closing
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Element types as stored in the file (little-endian, fixed size) and in memory.
// kString columns hold NUL-padded UTF-8 strings of kStringBytes bytes (at most
// kStringBytes - 1 characters).
enum class Type { kU8, kI16, kI32, kI64, kF32, kF64, kString };
constexpr size_t kStringBytes = 256;

class File {
 public:
  // New files use the HDF5 1.8 format (checksummed metadata) and store every
  // string inline, so a damaged file is refused rather than misread.
  static File create(const std::string& path);  // truncates
  // Refuses files in the older HDF5 format; `legacy` opens them (and reads their
  // variable-length string attributes), for files of earlier lagat versions
  // whose content the caller trusts (model.h5).
  static File open(const std::string& path, bool writable, bool legacy = false);
  const std::string& path() const { return path_; }
  hid_t id() const { return file_.get(); }

  void create_group(const std::string& name);
  // A 1-D dataset of 0 rows, unlimited, chunked (deflated unless strings).
  void create_column(const std::string& name, Type type, hsize_t chunk);
  hsize_t extent(const std::string& name) const;
  // Sets the extent to offset + count and writes rows [offset, offset + count).
  void write_rows(const std::string& name, Type type, hsize_t offset, hsize_t count,
                  const void* data);
  void write_strings(const std::string& name, hsize_t offset, const std::vector<std::string>& rows);
  // Rows [offset, offset + count); throws when the dataset is shorter.
  void read_rows(const std::string& name, Type type, hsize_t offset, hsize_t count,
                 void* data) const;
  std::vector<std::string> read_strings(const std::string& name, hsize_t offset,
                                        hsize_t count) const;

  // A fixed-size N-D dataset (contiguous, row-major) of `dims`, written whole.
  void write_array(const std::string& name, Type type, const std::vector<hsize_t>& dims,
                   const void* data);
  bool has_dataset(const std::string& name) const;
  std::vector<hsize_t> dims(const std::string& name) const;  // throws when missing
  // Reads the whole dataset; throws when its element type is not `type`.
  void read_array(const std::string& name, Type type, void* data) const;
  std::vector<std::string> dataset_names() const;  // the root group's datasets, sorted

  void write_attr_i64s(const std::string& name, const std::vector<long long>& values);
  std::vector<long long> read_attr_i64s(const std::string& name) const;
  void write_attr_string(const std::string& name, const std::string& value);
  std::string read_attr_string(const std::string& name) const;
  bool has_attr(const std::string& name) const;
  void flush();
  void close();

 private:
  [[noreturn]] void fail(const std::string& what) const;
  void check_chunks(hid_t dataset, const std::string& name) const;
  std::string path_;
  Handle file_;
  bool allow_variable_strings_ = false;
};

}  // namespace lagat::h5
