#!/usr/bin/python3
"""Checks an XDMF index: it parses as XML, has the expected number of time steps, and every
HDF5 dataset it names exists with the dimensions it declares. Usage: check_xdmf.py FILE STEPS"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

path, steps = sys.argv[1], int(sys.argv[2])
root = ET.parse(path).getroot()
grids = root.findall("./Domain/Grid/Grid")
assert len(grids) == steps, f"{len(grids)} time steps, expected {steps}"
times = [float(g.find("Time").get("Value")) for g in grids]
assert times == sorted(times), "times out of order"
checked = 0
for g in grids:
    n = int(g.find("Topology").get("NumberOfElements"))
    for item in g.iter("DataItem"):
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        assert dims[0] == n, f"{item.text}: {dims[0]} rows for {n} particles"
        fname, dset = item.text.strip().split(":")
        with h5py.File(os.path.join(os.path.dirname(path), fname), "r") as f:
            assert dset in f, f"{fname} has no dataset {dset}"
            assert f[dset].shape == dims, f"{fname}:{dset} has shape {f[dset].shape}, XDMF says {dims}"
        checked += 1
print(f"{path}: {len(grids)} time steps, {checked} datasets exist with the declared shapes")
