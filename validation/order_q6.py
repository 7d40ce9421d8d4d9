#!/usr/bin/python3
"""Crystalline order of thicken checkpoints: the fraction of solid-like particles and the mean local q6.

    /usr/bin/python3 validation/order_q6.py RUN.h5.ckpt [...]

Steinhardt's q6 per particle over its neighbours within 1.35 d, and ten Wolde-Frenkel's solid-like
test: a bond is solid-like when the normalised q6 vectors of its two particles have a real dot
product above 0.7, a particle when it has at least 8 such bonds. A random dense packing gives a
solid-like fraction of a few 1e-3, a crystal 1. The box is periodic in x and y; particles within
1.5 d of the Lees-Edwards faces (z) are not scored, so that no image offset enters. model.md §7
(pitfall 1): phi = 0.56 is above the monodisperse melting point (0.545), and slow shear can order it.
"""
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree
from scipy.special import sph_harm


def load(path):
    with h5py.File(path, "r") as f:
        p = f["checkpoint/particles"]
        x = np.stack([p["x"][()], p["y"][()], p["z"][()]], 1)
        scene = f["checkpoint"].attrs["scene_toml"]
    L = next(float(line.split("=")[1]) for line in scene.splitlines() if line.startswith("L ="))
    return x, L


def order(x, L, rc=1.35, margin=1.5):
    x = x % L
    tree = cKDTree(x, boxsize=[L, L, 1e12])  # z not periodic: the faces are left out below
    i, j = tree.query_pairs(rc, output_type="ndarray").T
    d = x[j] - x[i]
    d[:, :2] -= L * np.round(d[:, :2] / L)
    r = np.linalg.norm(d, axis=1)
    theta, phi = np.arccos(np.clip(d[:, 2] / r, -1, 1)), np.arctan2(d[:, 1], d[:, 0])
    n = len(x)
    q = np.zeros((n, 13), complex)
    for k, m in enumerate(range(-6, 7)):
        y = sph_harm(m, 6, phi, theta)
        np.add.at(q[:, k], i, y)
        np.add.at(q[:, k], j, y)  # Y_6m(-r) = Y_6m(r): l = 6 is even
    nb = np.bincount(np.concatenate([i, j]), minlength=n)
    q /= np.maximum(nb, 1)[:, None]
    q6 = np.sqrt(4 * np.pi / 13 * np.sum(np.abs(q) ** 2, axis=1))
    qn = q / np.maximum(np.linalg.norm(q, axis=1), 1e-300)[:, None]
    solid = np.real(np.sum(qn[i] * np.conj(qn[j]), axis=1)) > 0.7
    bonds = np.bincount(i[solid], minlength=n) + np.bincount(j[solid], minlength=n)
    inner = (x[:, 2] > margin) & (x[:, 2] < L - margin)
    return float(np.mean(bonds[inner] >= 8)), float(np.mean(q6[inner]))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        x, L = load(path)
        solid, q6 = order(x, L)
        print(f"{path}: solid-like fraction {solid:.3f}, mean local q6 {q6:.3f}")


if __name__ == "__main__":
    main()
