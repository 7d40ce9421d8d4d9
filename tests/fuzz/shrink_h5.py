#!/usr/bin/python3
"""Copies groups of a thicken HDF5 file into a small new file, for fuzz seeds (docs/fuzzing.md).

thicken writes extendible datasets in ~16 KiB chunks, so even a 20-particle checkpoint takes half a
megabyte; libFuzzer mutates small inputs far faster. The copy keeps every group, dataset (values,
dtype, shape) and attribute; datasets are contiguous, or chunked by whole rows with --chunked.

  shrink_h5.py IN OUT [--chunked] [GROUP ...]    (default: everything)
"""
import sys

import h5py


def copy(src, dst, chunked):
    for k, v in src.attrs.items():
        dst.attrs[k] = v
    for name, obj in src.items():
        if isinstance(obj, h5py.Group):
            copy(obj, dst.create_group(name), chunked)
        else:
            data = obj[()]
            if chunked and obj.ndim >= 1 and obj.shape[0] > 0:
                maxshape = (None,) + obj.shape[1:]
                d = dst.create_dataset(name, data=data, maxshape=maxshape, chunks=(1,) + obj.shape[1:])
            else:
                d = dst.create_dataset(name, data=data)
            for k, a in obj.attrs.items():
                d.attrs[k] = a


def main(argv):
    chunked = "--chunked" in argv
    args = [a for a in argv if a != "--chunked"]
    src_path, dst_path, groups = args[0], args[1], args[2:]
    with h5py.File(src_path, "r") as src, h5py.File(dst_path, "w", libver="earliest") as dst:
        if not groups:
            copy(src, dst, chunked)
        for g in groups:
            copy(src[g], dst.require_group(g), chunked)


if __name__ == "__main__":
    main(sys.argv[1:])
