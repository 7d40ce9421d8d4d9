// HDF5 1.10 C API behind RAII (conventions.md: output). Errors: the innermost message of HDF5's
// error stack, with the file and object path, as an InputError (a bad or truncated file is bad input).
#include "io/h5.hpp"

#include <fmt/format.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <type_traits>

#include "engine/errors.hpp"
#include "io/output_path.hpp"

namespace thicken::io::h5 {

static_assert(std::is_same_v<hid_t, hid>, "HDF5 >= 1.10 uses 64-bit identifiers");

namespace {

// HDF5 prints its error stack to stderr by default; we report errors ourselves. The setting is per
// thread in the thread-safe library Debian ships, hence thread_local.
void quiet() {
  thread_local bool done = false;
  // HDF5's exit handler closes what is still open, and crashes (HDF5 1.10) on a file whose close
  // failed, such as one on a full disk. Every file here is closed by its RAII handle before exit.
  static const bool no_atexit = [] {
    H5dont_atexit();
    return true;
  }();
  (void)no_atexit;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    done = true;
  }
}

herr_t innermost(unsigned n, const H5E_error2_t* e, void* out) {
  if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
  return 0;
}

std::string paren(const std::string& why) { return why.empty() ? std::string() : fmt::format(" ({})", why); }

// The most specific message of the current error stack, then clears the stack.
std::string hdf5_reason() {
  std::string msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &msg);
  H5Eclear2(H5E_DEFAULT);
  // The system's failures come as "file write failed: time = ..., filename = ..., errno = 28, error
  // message = 'No space left on device', buf = ...": keep the head and the system's words, one line.
  if (const auto em = msg.find("error message = '"); em != std::string::npos) {
    const auto from = em + 17, to = msg.find('\'', from);
    msg =
        msg.substr(0, msg.find(':')) + ": " + msg.substr(from, to == std::string::npos ? std::string::npos : to - from);
  }
  for (char& c : msg)
    if (c == '\n') c = ' ';
  return msg;
}

hid_t native(Type t) {
  switch (t) {
    case Type::Double:
      return H5T_NATIVE_DOUBLE;
    case Type::Int64:
      return H5T_NATIVE_INT64;
    case Type::UInt8:
      return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_DOUBLE;
}

std::size_t type_size(Type t) { return t == Type::UInt8 ? 1 : 8; }

const char* type_name(Type t) {
  switch (t) {
    case Type::Double:
      return "double";
    case Type::Int64:
      return "int64";
    case Type::UInt8:
      return "uint8";
  }
  return "?";
}

int close_file(hid id) { return H5Fclose(id); }
int close_group(hid id) { return H5Gclose(id); }
int close_dataset(hid id) { return H5Dclose(id); }
int close_attr(hid id) { return H5Aclose(id); }
int close_space(hid id) { return H5Sclose(id); }
int close_type(hid id) { return H5Tclose(id); }
int close_plist(hid id) { return H5Pclose(id); }

// Variable-length UTF-8 strings: h5py reads them as str.
Handle string_type() {
  Handle t(H5Tcopy(H5T_C_S1), close_type);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

}  // namespace

// ---- Handle ----------------------------------------------------------------------------------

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

// ---- Object: errors and attributes ------------------------------------------------------------

void Object::fail(const std::string& what) const {
  const std::string why = hdf5_reason();
  throw InputError(fmt::format("{}: {}: {}{}", file_, path_, what, paren(why)));
}

void Object::fail_write(const std::string& what) const {
  const std::string why = hdf5_reason();
  throw IoError(fmt::format("{}: {}: {}{}", file_, path_, what, paren(why)));
}

std::string Object::child_path(const std::string& name) const {
  return fmt::format("{}/{}", path_ == "/" ? "" : path_, name);
}

namespace {

// Creates attribute `name` with the given type and space on `obj`, replacing an existing one.
Handle new_attr(hid obj, const std::string& name, hid type, hid space) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  return Handle(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), close_attr);
}

}  // namespace

void Object::set_attr(const std::string& name, const std::string& value) {
  quiet();
  const Handle type = string_type();
  const Handle space(H5Screate(H5S_SCALAR), close_space);
  const Handle a = new_attr(id(), name, type.get(), space.get());
  const char* p = value.c_str();
  if (!a || H5Awrite(a.get(), type.get(), &p) < 0) fail_write(fmt::format("cannot write attribute '{}'", name));
}

void Object::set_attr(const std::string& name, double value) {
  quiet();
  const Handle space(H5Screate(H5S_SCALAR), close_space);
  const Handle a = new_attr(id(), name, H5T_NATIVE_DOUBLE, space.get());
  if (!a || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail_write(fmt::format("cannot write attribute '{}'", name));
}

void Object::set_attr(const std::string& name, std::int64_t value) {
  quiet();
  const Handle space(H5Screate(H5S_SCALAR), close_space);
  const Handle a = new_attr(id(), name, H5T_NATIVE_INT64, space.get());
  if (!a || H5Awrite(a.get(), H5T_NATIVE_INT64, &value) < 0)
    fail_write(fmt::format("cannot write attribute '{}'", name));
}

void Object::set_attr(const std::string& name, const std::vector<double>& value) {
  quiet();
  const hsize_t n = value.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), close_space);
  const Handle a = new_attr(id(), name, H5T_NATIVE_DOUBLE, space.get());
  if (!a || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, value.data()) < 0)
    fail_write(fmt::format("cannot write attribute '{}'", name));
}

void Object::set_attr(const std::string& name, const std::vector<std::int64_t>& value) {
  quiet();
  const hsize_t n = value.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), close_space);
  const Handle a = new_attr(id(), name, H5T_NATIVE_INT64, space.get());
  if (!a || H5Awrite(a.get(), H5T_NATIVE_INT64, value.data()) < 0)
    fail_write(fmt::format("cannot write attribute '{}'", name));
}

void Object::set_attr(const std::string& name, const std::vector<std::string>& value) {
  quiet();
  const Handle type = string_type();
  const hsize_t n = value.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), close_space);
  const Handle a = new_attr(id(), name, type.get(), space.get());
  std::vector<const char*> p;
  for (const auto& v : value) p.push_back(v.c_str());
  if (!a || H5Awrite(a.get(), type.get(), p.data()) < 0) fail_write(fmt::format("cannot write attribute '{}'", name));
}

bool Object::has_attr(const std::string& name) const {
  quiet();
  const htri_t e = H5Aexists(id(), name.c_str());
  if (e < 0) fail(fmt::format("cannot look up attribute '{}'", name));
  return e > 0;
}

namespace {
herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> Object::attr_names() const {
  quiet();
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &names) < 0) fail("cannot list attributes");
  return names;
}

namespace {
Handle open_attr(const Object& o, const std::string& name) {
  return Handle(H5Aopen(o.id(), name.c_str(), H5P_DEFAULT), close_attr);
}
}  // namespace

std::string Object::attr_string(const std::string& name) const {
  quiet();
  const Handle a = open_attr(*this, name);
  if (!a) fail(fmt::format("no attribute '{}'", name));
  const Handle ftype(H5Aget_type(a.get()), close_type);
  if (H5Tget_class(ftype.get()) != H5T_STRING) fail(fmt::format("attribute '{}' is not a string", name));
  if (H5Tis_variable_str(ftype.get()) > 0) {
    const Handle mtype = string_type();
    char* p = nullptr;
    if (H5Aread(a.get(), mtype.get(), &p) < 0) fail(fmt::format("cannot read attribute '{}'", name));
    std::string out = p ? p : "";
    H5free_memory(p);
    return out;
  }
  // Fixed-length strings (written by other tools): read as such, drop the padding.
  const std::size_t size = H5Tget_size(ftype.get());
  Handle mtype(H5Tcopy(H5T_C_S1), close_type);
  H5Tset_size(mtype.get(), size + 1);
  std::string buf(size + 1, '\0');
  if (H5Aread(a.get(), mtype.get(), buf.data()) < 0) fail(fmt::format("cannot read attribute '{}'", name));
  buf.resize(buf.find('\0') == std::string::npos ? size : buf.find('\0'));
  return buf;
}

namespace {
template <class T>
T read_scalar_attr(const Object& o, const std::string& name, hid_t mtype, const char* what,
                   void (*fail)(const Object&, const std::string&)) {
  const Handle a = open_attr(o, name);
  if (!a) fail(o, fmt::format("no attribute '{}'", name));
  const Handle space(H5Aget_space(a.get()), close_space);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(o, fmt::format("attribute '{}' is not a scalar", name));
  const Handle ftype(H5Aget_type(a.get()), close_type);
  const H5T_class_t c = H5Tget_class(ftype.get());
  if (c != H5T_INTEGER && c != H5T_FLOAT) fail(o, fmt::format("attribute '{}' is not {}", name, what));
  T v{};
  if (H5Aread(a.get(), mtype, &v) < 0) fail(o, fmt::format("cannot read attribute '{}' as {}", name, what));
  return v;
}
}  // namespace

double Object::attr_double(const std::string& name) const {
  quiet();
  return read_scalar_attr<double>(*this, name, H5T_NATIVE_DOUBLE, "a number",
                                  [](const Object& o, const std::string& w) { o.fail(w); });
}

std::int64_t Object::attr_int64(const std::string& name) const {
  quiet();
  return read_scalar_attr<std::int64_t>(*this, name, H5T_NATIVE_INT64, "an integer",
                                        [](const Object& o, const std::string& w) { o.fail(w); });
}

std::vector<double> Object::attr_doubles(const std::string& name) const {
  quiet();
  const Handle a = open_attr(*this, name);
  if (!a) fail(fmt::format("no attribute '{}'", name));
  const Handle space(H5Aget_space(a.get()), close_space);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(fmt::format("cannot read attribute '{}'", name));
  std::vector<double> v(static_cast<std::size_t>(n));
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()) < 0)
    fail(fmt::format("cannot read attribute '{}' as numbers", name));
  return v;
}

void set_stress_components(Object& dataset) { dataset.set_attr("components", std::string(kStressComponents)); }

// ---- Dataset --------------------------------------------------------------------------------

Dataset::Dataset(Handle h, std::string file, std::string path, Type t)
    : Object(std::move(h), std::move(file), std::move(path)), type_(t) {}

std::vector<std::uint64_t> Dataset::dims() const {
  quiet();
  const Handle space(H5Dget_space(id()), close_space);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("cannot read the dataset's shape");
  std::vector<hsize_t> d(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  if (rank == 0) return {1};  // a scalar reads as one element
  return std::vector<std::uint64_t>(d.begin(), d.end());
}

std::size_t Dataset::cols() const {
  const auto d = dims();
  return d.size() < 2 ? 0 : static_cast<std::size_t>(d[1]);
}

std::size_t Dataset::row_size() const {
  const auto d = dims();
  std::size_t w = 1;
  for (std::size_t k = 1; k < d.size(); ++k) w *= static_cast<std::size_t>(d[k]);
  return w;
}

std::size_t Dataset::element_count() const {
  std::size_t n = 1;
  for (const auto d : dims()) n *= static_cast<std::size_t>(d);
  return n;
}

void Dataset::append_raw(Type t, const void* data, std::size_t count) {
  quiet();
  if (t != type_)
    throw InputError(
        fmt::format("{}: {}: appending {} values to a {} dataset", file_, path_, type_name(t), type_name(type_)));
  const auto d = dims();
  std::size_t width = 1;
  for (std::size_t k = 1; k < d.size(); ++k) width *= static_cast<std::size_t>(d[k]);
  if (width == 0 || count % width != 0)
    throw InputError(fmt::format("{}: {}: {} values are not whole rows of {}", file_, path_, count, width));
  const hsize_t add = count / width;
  if (add == 0) return;
  const int rank = static_cast<int>(d.size());
  std::vector<hsize_t> start(d.size(), 0), size(d.begin(), d.end()), extent(d.begin(), d.end());
  start[0] = d[0], size[0] = add, extent[0] = d[0] + add;
  if (H5Dset_extent(id(), extent.data()) < 0) fail_write(fmt::format("cannot extend to {} rows", extent[0]));
  const Handle fspace(H5Dget_space(id()), close_space);
  if (H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, size.data(), nullptr) < 0)
    fail_write("cannot select the new rows");
  const Handle mspace(H5Screate_simple(rank, size.data(), nullptr), close_space);
  if (H5Dwrite(id(), native(t), mspace.get(), fspace.get(), H5P_DEFAULT, data) < 0)
    fail_write(fmt::format("cannot write {} rows", add));
}

void Dataset::truncate(std::size_t rows) const {
  quiet();
  auto d = dims();
  if (rows >= d.at(0)) return;
  std::vector<hsize_t> extent(d.begin(), d.end());
  extent[0] = rows;
  if (H5Dset_extent(id(), extent.data()) < 0) fail_write(fmt::format("cannot cut to {} rows", rows));
}

void Dataset::read_raw(Type t, void* out) const {
  quiet();
  if (element_count() == 0) return;
  if (H5Dread(id(), native(t), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail(fmt::format("cannot read as {}", type_name(t)));
}

void Dataset::read_rows_raw(Type t, std::size_t first, std::size_t count, void* out) const {
  quiet();
  const auto d = dims();
  if (first + count > d.at(0))
    throw InputError(fmt::format("{}: {}: rows {}..{} asked of {}", file_, path_, first, first + count, d.at(0)));
  if (count == 0 || row_size() == 0) return;
  std::vector<hsize_t> start(d.size(), 0), size(d.begin(), d.end());
  start[0] = first, size[0] = count;
  const Handle fspace(H5Dget_space(id()), close_space);
  const Handle mspace(H5Screate_simple(static_cast<int>(d.size()), size.data(), nullptr), close_space);
  if (H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, size.data(), nullptr) < 0 ||
      H5Dread(id(), native(t), mspace.get(), fspace.get(), H5P_DEFAULT, out) < 0)
    fail(fmt::format("cannot read rows {}..{} as {}", first, first + count, type_name(t)));
}

// ---- Group ----------------------------------------------------------------------------------

void Group::remove(const std::string& name) {
  quiet();
  if (!exists(name)) return;
  if (H5Ldelete(id(), name.c_str(), H5P_DEFAULT) < 0) fail_write(fmt::format("cannot remove {}", name));
}

bool Group::exists(const std::string& name) const {
  quiet();
  // H5Lexists needs every intermediate link to exist: walk "a/b/c" one level at a time.
  std::string sofar;
  std::size_t pos = 0;
  while (pos <= name.size()) {
    const std::size_t slash = name.find('/', pos);
    const std::string part = name.substr(pos, slash == std::string::npos ? std::string::npos : slash - pos);
    if (!part.empty()) {
      if (!sofar.empty()) sofar += '/';
      sofar += part;
      if (H5Lexists(id(), sofar.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    if (slash == std::string::npos) break;
    pos = slash + 1;
  }
  return true;
}

Group Group::group(const std::string& name) {
  quiet();
  if (exists(name)) return open_group(name);
  // Create missing parents too, so group("analysis/k4") works on a fresh file.
  const Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle g(H5Gcreate2(id(), name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), close_group);
  if (!g) fail_write(fmt::format("cannot create group '{}'", name));
  return Group(std::move(g), file_, child_path(name));
}

Group Group::open_group(const std::string& name) const {
  quiet();
  Handle g(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), close_group);
  if (!g) {
    const std::string why = hdf5_reason();
    throw InputError(fmt::format("{}: {}: no group here{}", file_, child_path(name), paren(why)));
  }
  return Group(std::move(g), file_, child_path(name));
}

namespace {
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> Group::children() const {
  quiet();
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_link, &names) < 0) fail("cannot list the group");
  return names;
}

Dataset Group::create_dataset(const std::string& name, Type type, std::size_t cols, std::size_t chunk_rows) {
  return create_frames(name, type, cols == 0 ? std::vector<std::size_t>{} : std::vector<std::size_t>{cols}, chunk_rows);
}

Dataset Group::create_frames(const std::string& name, Type type, const std::vector<std::size_t>& shape,
                             std::size_t chunk_rows) {
  quiet();
  std::size_t width = 1;
  for (const auto e : shape) width *= e;
  width = std::max<std::size_t>(width, 1);
  if (chunk_rows == 0) chunk_rows = std::max<std::size_t>(16, 16384 / (width * type_size(type)));
  const int rank = 1 + static_cast<int>(shape.size());
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_rows};
  for (const auto e : shape) dims.push_back(e), maxdims.push_back(e), chunk.push_back(e);
  const Handle space(H5Screate_simple(rank, dims.data(), maxdims.data()), close_space);
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), close_plist);
  H5Pset_chunk(dcpl.get(), rank, chunk.data());
  const Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle d(H5Dcreate2(id(), name.c_str(), native(type), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
           close_dataset);
  if (!d) {
    const std::string why = hdf5_reason();
    throw IoError(fmt::format("{}: {}: cannot create dataset{}", file_, child_path(name), paren(why)));
  }
  return Dataset(std::move(d), file_, child_path(name), type);
}

Dataset Group::open_dataset(const std::string& name) const {
  quiet();
  Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), close_dataset);
  if (!d) {
    const std::string why = hdf5_reason();
    throw InputError(fmt::format("{}: {}: no dataset here{}", file_, child_path(name), paren(why)));
  }
  // Remember the stored element class so that append() can insist on matching types.
  const Handle t(H5Dget_type(d.get()), close_type);
  Type type = Type::Double;
  if (H5Tget_class(t.get()) == H5T_INTEGER) type = H5Tget_size(t.get()) == 1 ? Type::UInt8 : Type::Int64;
  return Dataset(std::move(d), file_, child_path(name), type);
}

// ---- File -----------------------------------------------------------------------------------

namespace {
// A writer's metadata stays in memory until a flush: HDF5's cache would otherwise evict dirty
// entries at any moment, and a process killed between such an eviction and the next flush leaves an
// object on disk that points past the file's recorded end (unreadable: "addr overflow"). Without
// evictions what is on disk is always the state of the last flush. The cache then grows with the
// file's metadata (a few MB for a run's output).
void keep_metadata_until_flush(hid_t fapl) {
  H5AC_cache_config_t c;
  c.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (H5Pget_mdc_config(fapl, &c) < 0) return;
  c.incr_mode = H5C_incr__off;
  c.flash_incr_mode = H5C_flash_incr__off;
  c.decr_mode = H5C_decr__off;
  c.evictions_enabled = false;
  c.set_initial_size = true;
  c.initial_size = 4 << 20;
  c.max_size = std::max<std::size_t>(c.max_size, c.initial_size);
  H5Pset_mdc_config(fapl, &c);
}
}  // namespace

File File::create(const std::string& path) {
  quiet();
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), close_plist);
  H5Pset_file_locking(fapl.get(), 0, 1);
  keep_metadata_until_flush(fapl.get());
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), close_file);
  if (!f) {
    const std::string why = hdf5_reason();
    throw InputError(fmt::format("{}: cannot create HDF5 file{}", path, paren(why)));
  }
  return File(std::move(f), path, "/");
}

File File::open(const std::string& path) { return open_mode(path, false); }
File File::open_rw(const std::string& path) { return open_mode(path, true); }

File File::open_mode(const std::string& path, bool write) {
  quiet();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(fmt::format("{}: HDF5 file not found", path));
  check_regular_input(path, "the HDF5 file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    const std::string why = hdf5_reason();
    throw InputError(fmt::format("{}: not a readable HDF5 file{}", path, paren(why)));
  }
  // No lock either: a reader must not stop a run from reopening its own file, and vice versa.
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), close_plist);
  H5Pset_file_locking(fapl.get(), 0, 1);
  if (write) keep_metadata_until_flush(fapl.get());
  Handle f(H5Fopen(path.c_str(), write ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()), close_file);
  if (!f) {
    const std::string why = hdf5_reason();
    throw InputError(fmt::format("{}: cannot open HDF5 file{}", path, paren(why)));
  }
  return File(std::move(f), path, "/");
}

void File::flush() {
  quiet();
  if (h_ && H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) fail_write("cannot flush");
}

std::pair<std::uint64_t, std::uint64_t> File::identity() const {
  void* handle = nullptr;
  struct stat st {};
  if (!h_ || H5Fget_vfd_handle(id(), H5P_DEFAULT, &handle) < 0 || !handle ||
      ::fstat(*static_cast<int*>(handle), &st) != 0)  // the default (sec2) driver's handle is an fd
    return {0, 0};
  return {static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

void File::close() {
  if (!h_) return;
  flush();
  h_.reset();
}

}  // namespace thicken::io::h5
