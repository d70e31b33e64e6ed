#include "support/hdf5_reader.h"

#include <stdexcept>

#include <hdf5.h>

namespace suspsim::testing {
namespace {

/// Closes an identifier at the end of a scope.
struct Closing {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Closing() {
    if (id >= 0) close(id);
  }
};

hid_t Check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

herr_t CollectName(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

}  // namespace

Hdf5Reader::Hdf5Reader(const std::filesystem::path& path)
    : file_(Check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path.string())) {}

Hdf5Reader::~Hdf5Reader() { H5Fclose(file_); }

std::vector<std::string> Hdf5Reader::Members(const std::string& group) const {
  const Closing g{Check(H5Gopen2(file_, group.c_str(), H5P_DEFAULT), "open " + group), H5Gclose};
  const Closing create{Check(H5Gget_create_plist(g.id), "read properties"), H5Pclose};
  unsigned order = 0;
  H5Pget_link_creation_order(create.id, &order);
  const H5_index_t index =
      (order & H5P_CRT_ORDER_INDEXED) != 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  if (H5Literate(g.id, index, H5_ITER_INC, nullptr, CollectName, &names) < 0) {
    throw std::runtime_error("HDF5: cannot list " + group);
  }
  return names;
}

std::vector<double> Hdf5Reader::Doubles(const std::string& dataset) const {
  const Closing d{Check(H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT), "open " + dataset),
                  H5Dclose};
  const Closing type{Check(H5Dget_type(d.id), "read the type"), H5Tclose};
  if (H5Tget_class(type.id) != H5T_FLOAT || H5Tget_size(type.id) != 8) {
    throw std::runtime_error(dataset + " is not float64");
  }
  const Closing space{Check(H5Dget_space(d.id), "read the space"), H5Sclose};
  if (H5Sget_simple_extent_ndims(space.id) != 1) throw std::runtime_error(dataset + " not 1-D");
  hsize_t rows = 0;
  H5Sget_simple_extent_dims(space.id, &rows, nullptr);
  std::vector<double> values(rows);
  if (rows > 0 &&
      H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::runtime_error("HDF5: cannot read " + dataset);
  }
  return values;
}

namespace {

/// The attribute, or -1 when the object has none of that name.
hid_t OpenAttribute(hid_t file, const std::string& object, const std::string& name) {
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return -1;
  return Check(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
               "open attribute " + name);
}

}  // namespace

std::optional<std::string> Hdf5Reader::TextAttribute(const std::string& object,
                                                     const std::string& name) const {
  const Closing a{OpenAttribute(file_, object, name), H5Aclose};
  if (a.id < 0) return std::nullopt;
  const Closing stored{Check(H5Aget_type(a.id), "read the type"), H5Tclose};
  if (H5Tget_class(stored.id) != H5T_STRING || H5Tis_variable_str(stored.id) <= 0) {
    throw std::runtime_error(object + " " + name + " is not a variable-length string");
  }
  const Closing memory{Check(H5Tcopy(H5T_C_S1), "copy a type"), H5Tclose};
  H5Tset_size(memory.id, H5T_VARIABLE);
  H5Tset_cset(memory.id, H5T_CSET_UTF8);  // the library converts no text between char sets
  char* text = nullptr;
  if (H5Aread(a.id, memory.id, &text) < 0) throw std::runtime_error("cannot read " + name);
  std::string value(text != nullptr ? text : "");
  H5free_memory(text);
  return value;
}

std::optional<std::int64_t> Hdf5Reader::IntegerAttribute(const std::string& object,
                                                         const std::string& name) const {
  const Closing a{OpenAttribute(file_, object, name), H5Aclose};
  if (a.id < 0) return std::nullopt;
  std::int64_t value = 0;
  if (H5Aread(a.id, H5T_NATIVE_INT64, &value) < 0) throw std::runtime_error("cannot read " + name);
  return value;
}

std::optional<double> Hdf5Reader::NumberAttribute(const std::string& object,
                                                  const std::string& name) const {
  const Closing a{OpenAttribute(file_, object, name), H5Aclose};
  if (a.id < 0) return std::nullopt;
  double value = 0.0;
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &value) < 0) throw std::runtime_error("cannot read " + name);
  return value;
}

Hdf5Reader::Layout Hdf5Reader::DatasetLayout(const std::string& dataset) const {
  const Closing d{Check(H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT), "open " + dataset),
                  H5Dclose};
  const Closing create{Check(H5Dget_create_plist(d.id), "read properties"), H5Pclose};
  Layout layout;
  if (H5Pget_layout(create.id) == H5D_CHUNKED) {
    hsize_t chunk = 0;
    H5Pget_chunk(create.id, 1, &chunk);
    layout.chunk_rows = static_cast<std::int64_t>(chunk);
  }
  const Closing space{Check(H5Dget_space(d.id), "read the space"), H5Sclose};
  hsize_t rows = 0, max_rows = 0;
  H5Sget_simple_extent_dims(space.id, &rows, &max_rows);
  layout.unlimited = max_rows == H5S_UNLIMITED;
  return layout;
}

}  // namespace suspsim::testing
