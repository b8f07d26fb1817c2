#include "mpswedge/hdf5_rows.hpp"

#include <vector>

namespace mpswedge {

namespace {

// Collective transfer of this rank's rows [first, first + count) of a dataset (none when
// count is 0: every rank must take part).
herr_t transferRows(hid_t dset, hid_t space, hid_t type, int rank, hsize_t first, hsize_t count, hsize_t ncomp,
                    void *buf, bool write) {
  hsize_t start[2] = {first, 0}, cnt[2] = {count, ncomp};
  Handle mem(H5Screate_simple(rank, cnt, NULL), H5Sclose);
  if (count > 0) {
    if (H5Sselect_hyperslab(space, H5S_SELECT_SET, start, NULL, cnt, NULL) < 0) return -1;
  } else {
    H5Sselect_none(space);
    H5Sselect_none(mem);
  }
  Handle xfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  return write ? H5Dwrite(dset, type, mem, space, xfer, buf) : H5Dread(dset, type, mem, space, xfer, buf);
}

}  // namespace

// Collective write of rows [first, first + count) of an (n x ncomp) dataset.
herr_t writeRows(hid_t file, const char *name, hid_t type, hsize_t n, hsize_t ncomp, hsize_t first, hsize_t count,
                 const void *buf) {
  const int rank = ncomp > 1 ? 2 : 1;
  hsize_t dims[2] = {n, ncomp};
  Handle space(H5Screate_simple(rank, dims, NULL), H5Sclose);
  Handle dset(H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!space.ok() || !dset.ok()) return -1;
  if (n == 0) return 0;  // an empty dataset has no storage to write (the history at step 0)
  return transferRows(dset, space, type, rank, first, count, ncomp, const_cast<void *>(buf), true);
}

// Collective read of rows [first, first + count); the dataset must have n rows of ncomp.
herr_t readRows(hid_t file, const char *name, hid_t type, hsize_t n, hsize_t ncomp, hsize_t first, hsize_t count,
                void *buf) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return -2;
  Handle dset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (!dset.ok()) return -2;
  Handle space(H5Dget_space(dset), H5Sclose);
  const int rank = ncomp > 1 ? 2 : 1;
  hsize_t dims[2] = {0, 1};
  if (H5Sget_simple_extent_ndims(space) != rank) return -3;
  H5Sget_simple_extent_dims(space, dims, NULL);
  if (dims[0] != n || (rank == 2 && dims[1] != ncomp)) return -3;
  if (n == 0) return 0;
  return transferRows(dset, space, type, rank, first, count, ncomp, buf, false) < 0 ? -4 : 0;
}

// Length of a 1-D dataset, -1 when absent.
long datasetLength(hid_t file, const char *name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return -1;
  Handle dset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(dset), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space) != 1) return -1;
  H5Sget_simple_extent_dims(space, dims, NULL);
  return static_cast<long>(dims[0]);
}

herr_t writeAttr(hid_t obj, const char *name, double v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return a.ok() ? H5Awrite(a, H5T_NATIVE_DOUBLE, &v) : -1;
}
herr_t writeAttr(hid_t obj, const char *name, long v) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, H5T_NATIVE_LONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return a.ok() ? H5Awrite(a, H5T_NATIVE_LONG, &v) : -1;
}
herr_t writeAttr(hid_t obj, const char *name, const std::string &v) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, v.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return a.ok() ? H5Awrite(a, type, v.c_str()) : -1;
}
bool readAttr(hid_t obj, const char *name, double &v) {
  if (H5Aexists(obj, name) <= 0) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
}
bool readAttr(hid_t obj, const char *name, long &v) {
  if (H5Aexists(obj, name) <= 0) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  return H5Aread(a, H5T_NATIVE_LONG, &v) >= 0;
}
bool readAttr(hid_t obj, const char *name, std::string &v) {
  if (H5Aexists(obj, name) <= 0) return false;
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a), H5Tclose);
  std::vector<char> buf(H5Tget_size(type) + 1, 0);
  Handle mtype(H5Tcopy(type), H5Tclose);
  if (H5Aread(a, mtype, buf.data()) < 0) return false;
  v = buf.data();
  return true;
}

}  // namespace mpswedge
