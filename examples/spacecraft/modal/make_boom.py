"""Writes boom_nodes.csv: a node/shape table of a cantilevered boom as a finite-element
post-processor would (docs/modal.md, "node table"), for examples/spacecraft/boom_spinner.toml.

The boom: length 3 m along +z from its root, EI = 600 N m^2 in both bending planes, 0.6 kg/m,
a 1.5 kg tip body; 20 lumped nodes (each carries 0.15 m of boom; the tip node also the tip
body); stiffness by inverting the exact cantilever flexibility f_ij = z_i^2 (3 z_j - z_i)/(6 EI)
(z_i <= z_j) of point loads at the nodes. The three lowest modes of each bending plane (x and
y: equal frequencies, orthogonal shapes) are written, shapes mass-normalised. Run with numpy:
python3 make_boom.py
"""
import numpy as np

L, EI, MU, TIP, N = 3.0, 600.0, 0.6, 1.5, 20
z = L * np.arange(1, N + 1) / N
m = np.full(N, MU * L / N)
m[-1] = MU * L / N / 2 + TIP  # the last node carries half a segment and the tip body
zi, zj = np.meshgrid(z, z, indexing="ij")
lo, hi = np.minimum(zi, zj), np.maximum(zi, zj)
F = lo**2 * (3 * hi - lo) / (6 * EI)
K = np.linalg.inv(F)
K = 0.5 * (K + K.T)
Mh = np.diag(1 / np.sqrt(m))
w2, v = np.linalg.eigh(Mh @ K @ Mh)
shapes = Mh @ v  # mass-normalised: phi^T M phi = 1
lines = ["[nodes]", "id,x_m,y_m,z_m,mass_kg"]
lines += [f"n{i + 1},0,0,{float(z[i])!r},{float(m[i])!r}" for i in range(N)]
lines += ["[frequencies]", "mode,frequency_hz"]
modes = []
for k in range(3):
    f = float(np.sqrt(w2[k]) / (2 * np.pi))
    for plane in ("x", "y"):
        modes.append((f"bend{k + 1}{plane}", f, plane, shapes[:, k]))
lines += [f"{name},{f!r}" for name, f, _, _ in modes]
lines += ["[shapes]", "mode,node,dx_m,dy_m,dz_m"]
for name, _, plane, s in modes:
    for i in range(N):
        dx, dy = (float(s[i]), 0.0) if plane == "x" else (0.0, float(s[i]))
        lines.append(f"{name},n{i + 1},{dx!r},{dy!r},0")
open("boom_nodes.csv", "w").write("\n".join(lines) + "\n")
print("first bending frequency", modes[0][1], "Hz")
