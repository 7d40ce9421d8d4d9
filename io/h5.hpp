#pragma once
// A small RAII layer on the HDF5 C API: files, groups, attributes and chunked extendible datasets
// that grow by appending rows (time series written as the run goes). Every failure becomes a
// thicken::InputError naming the file and the object path; HDF5's own error printing is off.
// hdf5.h stays out of this header so that users of thicken_io do not compile it.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace thicken::io::h5 {

using hid = std::int64_t;  // hid_t in HDF5 >= 1.10 (checked in h5.cpp)

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = int (*)(hid);
  Handle() = default;
  Handle(hid id, Closer close) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset();
  hid get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

 private:
  hid id_ = -1;
  Closer close_ = nullptr;
};

// The element types datasets hold.
enum class Type { Double, Int64, UInt8 };
template <class T>
constexpr Type type_of();
template <>
constexpr Type type_of<double>() {
  return Type::Double;
}
template <>
constexpr Type type_of<std::int64_t>() {
  return Type::Int64;
}
template <>
constexpr Type type_of<std::uint8_t>() {
  return Type::UInt8;
}

// What files, groups and datasets share: a handle, a name for messages, attributes.
class Object {
 public:
  const std::string& file_name() const { return file_; }
  const std::string& path() const { return path_; }  // "/timeseries/stress"
  hid id() const { return h_.get(); }

  // Attributes replace an existing one of the same name.
  void set_attr(const std::string& name, const std::string& value);
  void set_attr(const std::string& name, const char* value) { set_attr(name, std::string(value)); }
  void set_attr(const std::string& name, double value);
  void set_attr(const std::string& name, std::int64_t value);
  void set_attr(const std::string& name, int value) { set_attr(name, static_cast<std::int64_t>(value)); }
  void set_attr(const std::string& name, std::uint64_t value) { set_attr(name, static_cast<std::int64_t>(value)); }
  void set_attr(const std::string& name, const std::vector<double>& value);
  void set_attr(const std::string& name, const std::vector<std::int64_t>& value);
  void set_attr(const std::string& name, const std::vector<std::string>& value);

  bool has_attr(const std::string& name) const;
  std::vector<std::string> attr_names() const;
  std::string attr_string(const std::string& name) const;
  double attr_double(const std::string& name) const;       // any numeric scalar
  std::int64_t attr_int64(const std::string& name) const;  // any integer scalar
  std::vector<double> attr_doubles(const std::string& name) const;

 protected:
  Object() = default;
  Object(Handle h, std::string file, std::string path)
      : h_(std::move(h)), file_(std::move(file)), path_(std::move(path)) {}
  // InputError "<file>: <path>: <what> (<innermost HDF5 message>)".
  [[noreturn]] void fail(const std::string& what) const;        // reading: InputError (exit 2)
  [[noreturn]] void fail_write(const std::string& what) const;  // writing: IoError (exit 1)
  std::string child_path(const std::string& name) const;

  Handle h_;
  std::string file_;
  std::string path_;
};

class Dataset : public Object {
 public:
  Dataset() = default;
  int rank() const { return static_cast<int>(dims().size()); }
  std::vector<std::uint64_t> dims() const;  // current extent
  std::size_t rows() const { return static_cast<std::size_t>(dims().at(0)); }
  std::size_t cols() const;      // 0 for a 1-D dataset
  std::size_t row_size() const;  // values per row: the product of all extents but the first
  Type type() const { return type_; }

  // Appends rows (row-major, rows * row_size() values) at the end, growing the dataset. The
  // element type must match the dataset's.
  template <class T>
  void append(std::span<const T> values) {
    append_raw(type_of<T>(), values.data(), values.size());
  }
  template <class T>
  void append(const std::vector<T>& values) {
    append(std::span<const T>(values));
  }
  template <class T>
  void append(std::initializer_list<T> values) {
    append(std::span<const T>(values.begin(), values.size()));
  }
  void append(double value) { append_raw(Type::Double, &value, 1); }

  // Keeps the first `rows` rows (a resumed run drops what was written after its checkpoint).
  void truncate(std::size_t rows) const;

  // Rows [first, first + count), row-major, converted to T by HDF5.
  template <class T>
  std::vector<T> read_rows(std::size_t first, std::size_t count) const {
    std::vector<T> out(count * row_size());
    read_rows_raw(type_of<T>(), first, count, out.data());
    return out;
  }

  // The whole dataset, row-major, converted to T by HDF5.
  template <class T>
  std::vector<T> read() const {
    std::vector<T> out(element_count());
    read_raw(type_of<T>(), out.data());
    return out;
  }

 private:
  friend class Group;
  Dataset(Handle h, std::string file, std::string path, Type t);
  void append_raw(Type t, const void* data, std::size_t count);
  void read_raw(Type t, void* out) const;
  void read_rows_raw(Type t, std::size_t first, std::size_t count, void* out) const;
  std::size_t element_count() const;
  Type type_ = Type::Double;
};

class Group : public Object {
 public:
  Group() = default;

  // The child group `name` ("a" or "a/b"), created with its parents if missing.
  Group group(const std::string& name);
  Group open_group(const std::string& name) const;  // must exist
  bool exists(const std::string& name) const;       // a link of that name (nested names allowed)
  std::vector<std::string> children() const;        // link names, alphabetical

  // An empty dataset that grows along its first axis: 1-D when cols = 0, else n x cols.
  // chunk_rows = 0 picks ~16 KiB chunks.
  Dataset create_dataset(const std::string& name, Type type, std::size_t cols = 0, std::size_t chunk_rows = 0);
  template <class T>
  Dataset create_dataset(const std::string& name, std::size_t cols = 0, std::size_t chunk_rows = 0) {
    return create_dataset(name, type_of<T>(), cols, chunk_rows);
  }
  // The same with rows of any shape: frames x N x 3 for an H5MD trajectory (shape = {N, 3}).
  Dataset create_frames(const std::string& name, Type type, const std::vector<std::size_t>& shape,
                        std::size_t chunk_rows = 0);
  Dataset open_dataset(const std::string& name) const;
  // The existing dataset `name`, or a new one as create_dataset makes it (a resumed run's writers).
  template <class T>
  Dataset dataset(const std::string& name, std::size_t cols = 0) {
    return exists(name) ? open_dataset(name) : create_dataset(name, type_of<T>(), cols, 0);
  }
  template <class T>
  Dataset frames(const std::string& name, const std::vector<std::size_t>& shape) {
    return exists(name) ? open_dataset(name) : create_frames(name, type_of<T>(), shape, 0);
  }
  void remove(const std::string& name);  // unlinks a child, if it exists
  template <class T>
  std::vector<T> read(const std::string& dataset) const {
    return open_dataset(dataset).read<T>();
  }

 protected:
  using Object::Object;
};

class File : public Group {
 public:
  File() = default;
  // Creates (truncating) for writing. File locking is off so that readers (h5py, h5dump,
  // thicken analyze) can open the file while a run is still writing it.
  static File create(const std::string& path);
  // Opens an existing file read-only.
  static File open(const std::string& path);
  // Opens an existing file for reading and writing (a run resumed from its checkpoint).
  static File open_rw(const std::string& path);

  // Writes everything buffered to disk: after flush() the file is readable by another process,
  // and stays readable if this one is killed.
  void flush();
  void close();  // flushes; the File is empty afterwards
  // The device and inode of the file this handle writes ({0, 0} if unknown): taken from the open
  // descriptor, so that a file renamed over the path meanwhile is not mistaken for it.
  std::pair<std::uint64_t, std::uint64_t> identity() const;

 private:
  using Group::Group;
  static File open_mode(const std::string& path, bool write);
};

// Stress datasets carry their component order (conventions.md): "xx yy zz xy xz yz".
inline constexpr const char* kStressComponents = "xx yy zz xy xz yz";
void set_stress_components(Object& dataset);

}  // namespace thicken::io::h5
