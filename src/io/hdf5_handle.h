#pragma once
// A small RAII layer over the HDF5 C API: identifiers that close themselves, and the few typed reads and
// writes results files need. Errors become Hdf5Error exceptions instead of HDF5's stderr stack dumps.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace spudsim {

class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one HDF5 identifier and closes it with the matching H5?close function.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id() = default;
  // Throws Hdf5Error("cannot <what>") when id < 0, the HDF5 convention for failure.
  H5Id(hid_t id, Closer closer, const std::string& what);
  ~H5Id() { reset(); }
  H5Id(H5Id&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  H5Id& operator=(H5Id&& o) noexcept;
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Turns off HDF5's automatic error printing for this process (our exceptions carry the message).
void silence_hdf5_errors();

// Creation properties of the given class (H5P_GROUP_CREATE, H5P_DATASET_CREATE, H5P_FILE_CREATE) with
// object timestamps off, so that identical runs write identical bytes.
H5Id untimed_creation(hid_t property_class);
H5Id create_group(hid_t parent, const std::string& name);
H5Id open_group(hid_t parent, const std::string& name);
bool link_exists(hid_t parent, const std::string& name);

// Datasets: `dims` empty means a scalar. Every dataset gets a "units" string attribute ("-": dimensionless).
void write_doubles(hid_t parent, const std::string& name, const double* data, const std::vector<hsize_t>& dims,
                   const std::string& units);
void write_uint64s(hid_t parent, const std::string& name, const std::uint64_t* data, const std::vector<hsize_t>& dims,
                   const std::string& units);
void write_int32s(hid_t parent, const std::string& name, const std::int32_t* data, const std::vector<hsize_t>& dims,
                  const std::string& units);

// Attributes on a file, group or dataset.
void write_attribute(hid_t object, const std::string& name, const std::string& text);
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::uint64_t value);

// Reads (for restarts, tests and analysis). Dims of a dataset; its values converted to double/uint64.
std::vector<hsize_t> dataset_dims(hid_t parent, const std::string& name);
std::vector<double> read_doubles(hid_t parent, const std::string& name);
std::vector<std::uint64_t> read_uint64s(hid_t parent, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::uint64_t read_uint64_attribute(hid_t object, const std::string& name);
// Names of a group's members in increasing name order.
std::vector<std::string> member_names(hid_t group);

}  // namespace spudsim
