// Loads libhdf5 on first use (hdf5_api.h).

#include "hdf5_api.h"

#include <dlfcn.h>

#include <string>

#include <fmt/format.h>

#include "suspsim/simulation/csv_writer.h"

#ifndef SUSPSIM_HDF5_LIBRARY
#error \
    "SUSPSIM_HDF5_LIBRARY (the path of libhdf5) must be defined by the build (src/CMakeLists.txt)"
#endif

namespace suspsim::detail {
namespace {

// The process's definition first: an executable that also links libhdf5 (the tests, which read
// the files back) holds copies of the library's global identifiers (copy relocations), and
// those are the ones the library updates; otherwise the definition is the loaded library's.
template <class T>
void Resolve(void* library, const char* name, T& out) {
  void* symbol = ::dlsym(RTLD_DEFAULT, name);
  if (symbol == nullptr) symbol = ::dlsym(library, name);
  if (symbol == nullptr) {
    throw OutputError(fmt::format("HDF5 library {}: no symbol {}", SUSPSIM_HDF5_LIBRARY, name));
  }
  out = reinterpret_cast<T>(symbol);  // NOLINT: dlsym's void* is the function or variable
}

Hdf5Api Load() {
  void* library = ::dlopen(SUSPSIM_HDF5_LIBRARY, RTLD_NOW | RTLD_GLOBAL);
  if (library == nullptr) {
    const char* why = ::dlerror();
    throw OutputError(fmt::format("cannot load the HDF5 library {}: {} (Debian: libhdf5-103-1)",
                                  SUSPSIM_HDF5_LIBRARY, why != nullptr ? why : "unknown error"));
  }
  Hdf5Api api{};
#define SUSPSIM_HDF5_RESOLVE(name) Resolve(library, #name, api.name)
  SUSPSIM_HDF5_RESOLVE(H5open);
  SUSPSIM_HDF5_RESOLVE(H5Eset_auto2);
  SUSPSIM_HDF5_RESOLVE(H5Fcreate);
  SUSPSIM_HDF5_RESOLVE(H5Fflush);
  SUSPSIM_HDF5_RESOLVE(H5Fclose);
  SUSPSIM_HDF5_RESOLVE(H5Pcreate);
  SUSPSIM_HDF5_RESOLVE(H5Pclose);
  SUSPSIM_HDF5_RESOLVE(H5Pset_chunk);
  SUSPSIM_HDF5_RESOLVE(H5Pset_chunk_cache);
  SUSPSIM_HDF5_RESOLVE(H5Pset_fclose_degree);
  SUSPSIM_HDF5_RESOLVE(H5Pset_fill_time);
  SUSPSIM_HDF5_RESOLVE(H5Pset_link_creation_order);
  SUSPSIM_HDF5_RESOLVE(H5Pset_obj_track_times);
  SUSPSIM_HDF5_RESOLVE(H5Screate);
  SUSPSIM_HDF5_RESOLVE(H5Screate_simple);
  SUSPSIM_HDF5_RESOLVE(H5Sselect_hyperslab);
  SUSPSIM_HDF5_RESOLVE(H5Sclose);
  SUSPSIM_HDF5_RESOLVE(H5Tcopy);
  SUSPSIM_HDF5_RESOLVE(H5Tset_cset);
  SUSPSIM_HDF5_RESOLVE(H5Tset_size);
  SUSPSIM_HDF5_RESOLVE(H5Tclose);
  SUSPSIM_HDF5_RESOLVE(H5Acreate2);
  SUSPSIM_HDF5_RESOLVE(H5Awrite);
  SUSPSIM_HDF5_RESOLVE(H5Aclose);
  SUSPSIM_HDF5_RESOLVE(H5Dcreate2);
  SUSPSIM_HDF5_RESOLVE(H5Dget_space);
  SUSPSIM_HDF5_RESOLVE(H5Dset_extent);
  SUSPSIM_HDF5_RESOLVE(H5Dwrite);
  SUSPSIM_HDF5_RESOLVE(H5Dclose);
  SUSPSIM_HDF5_RESOLVE(H5Gcreate2);
  SUSPSIM_HDF5_RESOLVE(H5Gclose);
#undef SUSPSIM_HDF5_RESOLVE
  Resolve(library, "H5P_CLS_FILE_CREATE_ID_g", api.file_create);
  Resolve(library, "H5P_CLS_FILE_ACCESS_ID_g", api.file_access);
  Resolve(library, "H5P_CLS_GROUP_CREATE_ID_g", api.group_create);
  Resolve(library, "H5P_CLS_DATASET_CREATE_ID_g", api.dataset_create);
  Resolve(library, "H5P_CLS_DATASET_ACCESS_ID_g", api.dataset_access);
  Resolve(library, "H5T_C_S1_g", api.c_s1);
  Resolve(library, "H5T_IEEE_F64LE_g", api.ieee_f64le);
  Resolve(library, "H5T_STD_I64LE_g", api.std_i64le);
  Resolve(library, "H5T_NATIVE_DOUBLE_g", api.native_double);
  Resolve(library, "H5T_NATIVE_INT64_g", api.native_int64);
  if (api.H5open() < 0) {
    throw OutputError(fmt::format("HDF5 library {}: H5open failed", SUSPSIM_HDF5_LIBRARY));
  }
  return api;  // the library stays loaded for the life of the process
}

}  // namespace

const Hdf5Api& Hdf5() {
  // initialised once, thread-safe; a load that throws is tried again by the next call
  static const Hdf5Api api = Load();
  return api;
}

}  // namespace suspsim::detail
