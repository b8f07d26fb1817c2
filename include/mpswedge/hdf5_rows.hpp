// The HDF5 calls the snapshots are made of: collective row transfers of (n x ncomp)
// datasets and scalar attributes, with handles closed by scope. A failed call returns a
// negative value (or false) for the caller to turn into a message naming the file.
#pragma once

#include <hdf5.h>

#include <string>

namespace mpswedge {

// Closes an HDF5 handle when it goes out of scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t h, herr_t (*c)(hid_t)) : id(h), close(c) {}
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle &) = delete;
  Handle &operator=(const Handle &) = delete;
  operator hid_t() const { return id; }
  bool ok() const { return id >= 0; }
};

// Collective write of this rank's rows [first, first + count) of a new (n x ncomp) dataset
// (ncomp 1: a 1-D dataset). Every rank takes part, with count 0 if it has no rows.
herr_t writeRows(hid_t file, const char *name, hid_t type, hsize_t n, hsize_t ncomp, hsize_t first, hsize_t count,
                 const void *buf);
// Collective read of rows [first, first + count); the dataset must have n rows of ncomp.
// Returns -2 when it is absent, -3 when its shape differs, -4 when the read fails.
herr_t readRows(hid_t file, const char *name, hid_t type, hsize_t n, hsize_t ncomp, hsize_t first, hsize_t count,
                void *buf);
// Length of a 1-D dataset, -1 when absent.
long datasetLength(hid_t file, const char *name);

// Scalar attributes of a file, group or dataset. readAttr is false when absent or unreadable.
herr_t writeAttr(hid_t obj, const char *name, double v);
herr_t writeAttr(hid_t obj, const char *name, long v);
herr_t writeAttr(hid_t obj, const char *name, const std::string &v);
bool readAttr(hid_t obj, const char *name, double &v);
bool readAttr(hid_t obj, const char *name, long &v);
bool readAttr(hid_t obj, const char *name, std::string &v);

}  // namespace mpswedge
