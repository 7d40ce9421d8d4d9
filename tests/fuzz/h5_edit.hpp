#pragma once
// Structured fuzzing of the HDF5 readers: a copy of a real seed file (tests/fuzz/corpus/<target>/)
// with a few edits made through the HDF5 library, chosen by the fuzz input: a dataset or group
// removed, a dataset replaced by one of another type, shape or length with chosen values (NaN,
// inf, huge, negative), an attribute removed or replaced by one of another type. The file stays
// valid HDF5, so the fuzzer explores thicken's reading code and not HDF5's own file parser
// (which hangs and leaks on some corrupt bytes: docs/fuzzing.md). THICKEN_FUZZ_RAW=1 in the
// environment fuzzes the raw bytes instead.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_input.hpp"

namespace thicken::fuzz {

inline bool raw_mode() {
  const char* e = std::getenv("THICKEN_FUZZ_RAW");
  return e && *e == '1';
}

namespace detail {

struct Names {
  std::vector<std::string> datasets, groups, objects;  // objects: both, plus "/"
};

inline herr_t visit(hid_t, const char* name, const H5O_info_t* info, void* out) {
  auto& n = *static_cast<Names*>(out);
  const std::string s = std::string("/") + name;
  if (info->type == H5O_TYPE_DATASET) n.datasets.push_back(s), n.objects.push_back(s);
  if (info->type == H5O_TYPE_GROUP) {
    if (s != "/.") n.groups.push_back(s);
    n.objects.push_back(s == "/." ? "/" : s);
  }
  return 0;
}

inline herr_t attr_name(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

template <class T>
const T& pick(FuzzedDataProvider& p, const std::vector<T>& v) {
  return v[p.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)];
}

// A value a reader may meet in a damaged file.
inline double odd_double(FuzzedDataProvider& p) {
  switch (p.ConsumeIntegralInRange(0, 7)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return p.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return p.ConsumeBool() ? 1e300 : -1e300;
    case 3:
      return 0.0;
    case 4:
      return -1.0;
    case 5:
      return static_cast<double>(p.ConsumeIntegralInRange<std::int64_t>(-3, 64));
    default:
      return p.ConsumeFloatingPoint<double>();
  }
}

inline std::int64_t odd_int(FuzzedDataProvider& p) {
  switch (p.ConsumeIntegralInRange(0, 5)) {
    case 0:
      return p.ConsumeIntegral<std::int64_t>();
    case 1:
      return std::numeric_limits<std::int32_t>::max() + p.ConsumeIntegralInRange<std::int64_t>(-1, 1);
    case 2:
      return -1;
    default:
      return p.ConsumeIntegralInRange<std::int64_t>(0, 64);
  }
}

// Replaces dataset `name` by a new one of a chosen type and shape, filled with chosen values.
inline void replace_dataset(hid_t file, const std::string& name, FuzzedDataProvider& p) {
  H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  const int rank = p.ConsumeIntegralInRange(0, 3);
  hsize_t dims[3] = {p.ConsumeIntegralInRange<hsize_t>(0, 80), p.ConsumeIntegralInRange<hsize_t>(1, 64),
                     p.ConsumeIntegralInRange<hsize_t>(1, 3)};
  const int kind = p.ConsumeIntegralInRange(0, 3);  // double, int64, uint8, string
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr);
  hsize_t count = 1;
  for (int r = 0; r < rank; ++r) count *= dims[r];
  hid_t type = kind == 0 ? H5T_NATIVE_DOUBLE : kind == 1 ? H5T_NATIVE_INT64 : H5T_NATIVE_UINT8;
  hid_t str = -1;
  if (kind == 3) {
    str = H5Tcopy(H5T_C_S1);
    H5Tset_size(str, 4);
    type = str;
  }
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t d = H5Dcreate2(file, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (d >= 0) {
    if (kind == 0) {
      std::vector<double> v(count);
      for (auto& x : v) x = odd_double(p);
      H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    } else if (kind == 1 || kind == 2) {
      std::vector<std::int64_t> v(count);
      for (auto& x : v) x = odd_int(p);
      H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    } else {
      const std::string s(4 * count, 'x');
      H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data());
    }
    H5Dclose(d);
  }
  H5Pclose(lcpl);
  if (str >= 0) H5Tclose(str);
  H5Sclose(space);
}

// Changes a few values of an existing numeric dataset in place (same type and shape).
inline void poke_dataset(hid_t file, const std::string& name, FuzzedDataProvider& p) {
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (d < 0) return;
  const hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n > 0 && n < (1 << 20)) {
    std::vector<double> v(static_cast<std::size_t>(n));
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0) {
      const int edits = p.ConsumeIntegralInRange(1, 4);
      for (int k = 0; k < edits; ++k) v[p.ConsumeIntegralInRange<std::size_t>(0, v.size() - 1)] = odd_double(p);
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
  }
  H5Sclose(space);
  H5Dclose(d);
}

inline void replace_attr(hid_t obj, const std::string& name, FuzzedDataProvider& p) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  if (p.ConsumeBool()) return;  // removed
  const int kind = p.ConsumeIntegralInRange(0, 3);
  const hsize_t n = kind == 3 ? p.ConsumeIntegralInRange<hsize_t>(0, 40) : 1;
  const hid_t space = kind == 3 ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_SCALAR);
  if (kind == 0) {  // a variable-length string
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const std::string s = p.ConsumeRandomLengthString(64);
    const char* c = s.c_str();
    const hid_t a = H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) H5Awrite(a, t, &c), H5Aclose(a);
    H5Tclose(t);
  } else if (kind == 1) {
    const double v = odd_double(p);
    const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) H5Awrite(a, H5T_NATIVE_DOUBLE, &v), H5Aclose(a);
  } else {
    std::vector<std::int64_t> v(n);
    for (auto& x : v) x = odd_int(p);
    const hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) H5Awrite(a, H5T_NATIVE_INT64, v.data()), H5Aclose(a);
  }
  H5Sclose(space);
}

}  // namespace detail

// A copy of `seed` in the scratch folder with the edits the input chooses; its path.
inline std::string edited_copy(const std::string& seed, const std::string& name, const std::uint8_t* data,
                               std::size_t size) {
  const std::string path = (scratch() / name).string();
  std::filesystem::copy_file(seed, path, std::filesystem::copy_options::overwrite_existing);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  FuzzedDataProvider p(data, size);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) broken("cannot open the seed " + seed);
  detail::Names names;
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, detail::visit, &names, H5O_INFO_BASIC);
  const int edits = p.ConsumeIntegralInRange(1, 5);
  for (int k = 0; k < edits && p.remaining_bytes() > 0; ++k) {
    switch (p.ConsumeIntegralInRange(0, 4)) {
      case 0:
        if (!names.groups.empty()) H5Ldelete(f, detail::pick(p, names.groups).c_str(), H5P_DEFAULT);
        break;
      case 1:
        detail::replace_dataset(f, detail::pick(p, names.datasets), p);
        break;
      case 2:
        detail::poke_dataset(f, detail::pick(p, names.datasets), p);
        break;
      default: {  // an attribute: an existing one or a new name on a chosen object
        const hid_t o = H5Oopen(f, detail::pick(p, names.objects).c_str(), H5P_DEFAULT);
        if (o < 0) break;
        std::vector<std::string> attrs;
        hsize_t idx = 0;
        H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, &idx, detail::attr_name, &attrs);
        if (!attrs.empty()) detail::replace_attr(o, detail::pick(p, attrs), p);
        H5Oclose(o);
      }
    }
  }
  H5Fclose(f);
  H5Eclear2(H5E_DEFAULT);
  return path;
}

// The file a target reads: the raw input bytes (THICKEN_FUZZ_RAW=1) or an edited copy of the seed.
inline std::string h5_input(const std::string& seed, const std::string& name, const std::uint8_t* data,
                            std::size_t size) {
  return raw_mode() ? write_input(name, data, size) : edited_copy(seed, name, data, size);
}

}  // namespace thicken::fuzz
