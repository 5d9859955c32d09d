#include "io/hdf5_handle.h"

#include <algorithm>

namespace spudsim {

H5Id::H5Id(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
  if (id_ < 0) throw Hdf5Error("HDF5: cannot " + what);
}

H5Id& H5Id::operator=(H5Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void H5Id::reset() {
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
  id_ = H5I_INVALID_HID;
}

void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

H5Id untimed_creation(hid_t property_class) {
  H5Id plist(H5Pcreate(property_class), H5Pclose, "create object creation properties");
  // Without this HDF5 stamps every object with its creation time, and two identical runs differ in bytes.
  if (H5Pset_obj_track_times(plist.get(), false) < 0) throw Hdf5Error("HDF5: cannot switch off object timestamps");
  return plist;
}

H5Id create_group(hid_t parent, const std::string& name) {
  const H5Id gcpl = untimed_creation(H5P_GROUP_CREATE);
  return H5Id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose, "create group " + name);
}

H5Id open_group(hid_t parent, const std::string& name) {
  return H5Id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "open group " + name);
}

bool link_exists(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }

namespace {

H5Id make_space(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return H5Id(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  return H5Id(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, "create a dataspace");
}

H5Id string_type(std::size_t length) {
  H5Id type(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string type");
  H5Tset_size(type.get(), length + 1);  // fixed length, null terminated: readable by h5py and h5dump
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type, const void* data,
                   const std::vector<hsize_t>& dims, const std::string& units) {
  const H5Id space = make_space(dims);
  const H5Id dcpl = untimed_creation(H5P_DATASET_CREATE);
  const H5Id set(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 H5Dclose, "create dataset " + name);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (count > 0 && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw Hdf5Error("HDF5: cannot write dataset " + name);
  write_attribute(set.get(), "units", units);
}

void write_attribute_raw(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type, const void* data) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  const H5Id space = make_space({});
  const H5Id attr(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                  "create attribute " + name);
  if (H5Awrite(attr.get(), memory_type, data) < 0) throw Hdf5Error("HDF5: cannot write attribute " + name);
}

H5Id open_dataset(hid_t parent, const std::string& name) {
  return H5Id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
}

template <typename T>
std::vector<T> read_all(hid_t parent, const std::string& name, hid_t memory_type) {
  const H5Id set = open_dataset(parent, name);
  const H5Id space(H5Dget_space(set.get()), H5Sclose, "get the dataspace of " + name);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  // A corrupt file can announce any size: no more values than the file's bytes could hold (spudsim
  // writes its datasets uncompressed) are allocated.
  hsize_t file_bytes = 0;
  const H5Id file(H5Iget_file_id(set.get()), H5Fclose, "get the file of " + name);
  if (H5Fget_filesize(file.get(), &file_bytes) < 0 || (count > 0 && hsize_t(count) > file_bytes / sizeof(T)))
    throw Hdf5Error("HDF5: dataset " + name + " announces " + std::to_string(count) + " values, more than the file's " +
                    std::to_string(file_bytes) + " bytes hold: the file is corrupt");
  std::vector<T> v(std::size_t(count > 0 ? count : 0));
  if (!v.empty() && H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw Hdf5Error("HDF5: cannot read dataset " + name);
  return v;
}

H5Id open_attribute(hid_t object, const std::string& name) {
  return H5Id(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
}

}  // namespace

void write_doubles(hid_t parent, const std::string& name, const double* data, const std::vector<hsize_t>& dims,
                   const std::string& units) {
  write_dataset(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, dims, units);
}

void write_uint64s(hid_t parent, const std::string& name, const std::uint64_t* data, const std::vector<hsize_t>& dims,
                   const std::string& units) {
  write_dataset(parent, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, data, dims, units);
}

void write_int32s(hid_t parent, const std::string& name, const std::int32_t* data, const std::vector<hsize_t>& dims,
                  const std::string& units) {
  write_dataset(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT32, data, dims, units);
}

void write_attribute(hid_t object, const std::string& name, const std::string& text) {
  const H5Id type = string_type(text.size());
  write_attribute_raw(object, name, type.get(), type.get(), text.c_str());
}

void write_attribute(hid_t object, const std::string& name, double value) {
  write_attribute_raw(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(hid_t object, const std::string& name, std::uint64_t value) {
  write_attribute_raw(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

std::vector<hsize_t> dataset_dims(hid_t parent, const std::string& name) {
  const H5Id set = open_dataset(parent, name);
  const H5Id space(H5Dget_space(set.get()), H5Sclose, "get the dataspace of " + name);
  std::vector<hsize_t> dims(std::size_t(std::max(0, H5Sget_simple_extent_ndims(space.get()))));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::vector<double> read_doubles(hid_t parent, const std::string& name) {
  return read_all<double>(parent, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::uint64_t> read_uint64s(hid_t parent, const std::string& name) {
  return read_all<std::uint64_t>(parent, name, H5T_NATIVE_UINT64);
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  const H5Id attr = open_attribute(object, name);
  const H5Id type(H5Aget_type(attr.get()), H5Tclose, "get the type of attribute " + name);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    throw Hdf5Error("HDF5: attribute " + name + " is not a fixed-length string");
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > (std::size_t(256) << 20))  // the longest, the scene's text, is some kB
    throw Hdf5Error("HDF5: attribute " + name + " announces a string of " + std::to_string(size) + " bytes");
  std::string s(size, '\0');
  if (H5Aread(attr.get(), type.get(), s.data()) < 0) throw Hdf5Error("HDF5: cannot read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

double read_double_attribute(hid_t object, const std::string& name) {
  const H5Id attr = open_attribute(object, name);
  double v = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) throw Hdf5Error("HDF5: cannot read attribute " + name);
  return v;
}

std::uint64_t read_uint64_attribute(hid_t object, const std::string& name) {
  const H5Id attr = open_attribute(object, name);
  std::uint64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_UINT64, &v) < 0) throw Hdf5Error("HDF5: cannot read attribute " + name);
  return v;
}

std::vector<std::string> member_names(hid_t group) {
  std::vector<std::string> names;
#if H5_VERSION_GE(1, 12, 0)
  using LinkInfo = H5L_info2_t;
#else
  using LinkInfo = H5L_info_t;
#endif
  const auto collect = [](hid_t, const char* name, const LinkInfo*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t index = 0;
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &index, collect, &names) < 0)
    throw Hdf5Error("HDF5: cannot list a group's members");
  return names;
}

}  // namespace spudsim
