#pragma once
/// @file hdf5_api.h
/// The libhdf5 functions the trajectory files use, loaded with dlopen on first use instead of
/// linked: Debian's libhdf5 brings 35 more shared libraries (libcurl, TLS, Kerberos, LDAP) that
/// would add about 15 ms to the start of every suspsim process, also of those that write no HDF5
/// file. hdf5.h still gives the types and constants; the macros that name the library's global
/// identifiers (H5P_FILE_CREATE, H5T_NATIVE_DOUBLE, ...) are redefined to read them through the
/// loaded library. Include this header instead of <hdf5.h>, and call the functions as
/// Hdf5().H5Fcreate(...).

#include <hdf5.h>

namespace suspsim::detail {

struct Hdf5Api {
  decltype(&::H5open) H5open;
  decltype(&::H5Eset_auto2) H5Eset_auto2;
  decltype(&::H5Fcreate) H5Fcreate;
  decltype(&::H5Fflush) H5Fflush;
  decltype(&::H5Fclose) H5Fclose;
  decltype(&::H5Pcreate) H5Pcreate;
  decltype(&::H5Pclose) H5Pclose;
  decltype(&::H5Pset_chunk) H5Pset_chunk;
  decltype(&::H5Pset_chunk_cache) H5Pset_chunk_cache;
  decltype(&::H5Pset_fclose_degree) H5Pset_fclose_degree;
  decltype(&::H5Pset_fill_time) H5Pset_fill_time;
  decltype(&::H5Pset_link_creation_order) H5Pset_link_creation_order;
  decltype(&::H5Pset_obj_track_times) H5Pset_obj_track_times;
  decltype(&::H5Screate) H5Screate;
  decltype(&::H5Screate_simple) H5Screate_simple;
  decltype(&::H5Sselect_hyperslab) H5Sselect_hyperslab;
  decltype(&::H5Sclose) H5Sclose;
  decltype(&::H5Tcopy) H5Tcopy;
  decltype(&::H5Tset_cset) H5Tset_cset;
  decltype(&::H5Tset_size) H5Tset_size;
  decltype(&::H5Tclose) H5Tclose;
  decltype(&::H5Acreate2) H5Acreate2;
  decltype(&::H5Awrite) H5Awrite;
  decltype(&::H5Aclose) H5Aclose;
  decltype(&::H5Dcreate2) H5Dcreate2;
  decltype(&::H5Dget_space) H5Dget_space;
  decltype(&::H5Dset_extent) H5Dset_extent;
  decltype(&::H5Dwrite) H5Dwrite;
  decltype(&::H5Dclose) H5Dclose;
  decltype(&::H5Gcreate2) H5Gcreate2;
  decltype(&::H5Gclose) H5Gclose;
  // the library's global identifiers, valid after H5open()
  const hid_t* file_create;
  const hid_t* file_access;
  const hid_t* group_create;
  const hid_t* dataset_create;
  const hid_t* dataset_access;
  const hid_t* c_s1;
  const hid_t* ieee_f64le;
  const hid_t* std_i64le;
  const hid_t* native_double;
  const hid_t* native_int64;
};

/// The loaded library, initialised (H5open) on the first call; thread-safe. Throws OutputError
/// (csv_writer.h) naming the library when it cannot be loaded or lacks a symbol.
const Hdf5Api& Hdf5();

}  // namespace suspsim::detail

#undef H5P_FILE_CREATE
#undef H5P_FILE_ACCESS
#undef H5P_GROUP_CREATE
#undef H5P_DATASET_CREATE
#undef H5P_DATASET_ACCESS
#undef H5T_C_S1
#undef H5T_IEEE_F64LE
#undef H5T_STD_I64LE
#undef H5T_NATIVE_DOUBLE
#undef H5T_NATIVE_INT64
#undef H5F_ACC_TRUNC
// H5Fpublic.h's value, without its check of the library's version (which would link it): the
// loaded library is the one whose headers the build used (src/CMakeLists.txt)
#define H5F_ACC_TRUNC 0x0002u
#define H5P_FILE_CREATE (*::suspsim::detail::Hdf5().file_create)
#define H5P_FILE_ACCESS (*::suspsim::detail::Hdf5().file_access)
#define H5P_GROUP_CREATE (*::suspsim::detail::Hdf5().group_create)
#define H5P_DATASET_CREATE (*::suspsim::detail::Hdf5().dataset_create)
#define H5P_DATASET_ACCESS (*::suspsim::detail::Hdf5().dataset_access)
#define H5T_C_S1 (*::suspsim::detail::Hdf5().c_s1)
#define H5T_IEEE_F64LE (*::suspsim::detail::Hdf5().ieee_f64le)
#define H5T_STD_I64LE (*::suspsim::detail::Hdf5().std_i64le)
#define H5T_NATIVE_DOUBLE (*::suspsim::detail::Hdf5().native_double)
#define H5T_NATIVE_INT64 (*::suspsim::detail::Hdf5().native_int64)
