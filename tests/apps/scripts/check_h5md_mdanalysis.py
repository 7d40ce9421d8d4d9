"""Opens a thicken trajectory with MDAnalysis' H5MD reader and checks it against the file itself.

Usage: check_h5md_mdanalysis.py FILE.h5 N FRAMES
Exit 0 when MDAnalysis sees N atoms, FRAMES frames, the stored positions (float32 precision) and the
Lees-Edwards box as the triclinic cell; and when position + image . edges is a continuous
trajectory (frame to frame, particles move by less than 0.5 d apart from the affine flow).
"""
import sys

import h5py
import MDAnalysis as mda
import numpy as np
from MDAnalysis.coordinates.H5MD import H5MDReader


def main(path, n, frames):
    # Reduced units (d = m = kT = 1) have no MDAnalysis unit: read them as they are.
    r = H5MDReader(path, convert_units=False)
    assert r.n_atoms == n, f"n_atoms {r.n_atoms} != {n}"
    assert r.n_frames == frames, f"n_frames {r.n_frames} != {frames}"
    with h5py.File(path, "r") as f:
        pos = f["particles/all/position/value"][()]
        img = f["particles/all/image/value"][()]
        edges = f["particles/all/box/edges/value"][()]
        strain = f["observables/strain/value"][()]
        vel = f["particles/all/velocity/value"][()]
    for k, ts in enumerate(r):
        assert np.allclose(ts.positions, pos[k], atol=1e-4), f"frame {k}: positions differ"
        assert np.allclose(ts.velocities, vel[k], atol=1e-3 * max(1.0, np.abs(vel[k]).max())), f"frame {k}: velocities"
        assert np.allclose(ts.triclinic_dimensions, edges[k], atol=1e-4), f"frame {k}: box {ts.triclinic_dimensions} != {edges[k]}"
    # Unwrapped positions: the displacement between frames less the affine flow is small.
    unwrapped = pos + np.einsum("fnk,fkd->fnd", img.astype(float), edges)
    worst = 0.0
    for k in range(1, frames):
        d = unwrapped[k] - unwrapped[k - 1]
        z_mid = 0.5 * (unwrapped[k, :, 2] + unwrapped[k - 1, :, 2])
        d[:, 0] -= (strain[k] - strain[k - 1]) * z_mid
        worst = max(worst, np.abs(d).max())
    u = mda.Universe.empty(n, trajectory=False)
    u.load_new(path, format="H5MD", convert_units=False)
    assert len(u.trajectory) == frames and np.allclose(u.atoms.positions, pos[0], atol=1e-4), "Universe.load_new"
    assert worst < 0.5, f"unwrapped trajectory jumps by {worst} d between frames"
    crossed = np.abs(img[-1]).sum(axis=1) > 0
    assert crossed.any(), "no particle crossed a boundary: the image check checked nothing"
    print(f"ok: {n} atoms, {frames} frames, largest non-affine step {worst:.3f} d, {crossed.sum()} particles crossed")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
