"""Lighting state lowered to the packed arrays of ``kernels.lighting``.

Also the normals of meshes that have none: per face, or the area- or
angle-weighted average of the faces around each vertex.
"""

from __future__ import annotations

import numpy as np

from kernels import lighting as L
from kernels import vertex

from .state import LightingState, MaterialState

_CM_BITS = {"emission": L.CM_EMISSION, "ambient": L.CM_AMBIENT, "diffuse": L.CM_DIFFUSE,
            "specular": L.CM_SPECULAR, "ambient_and_diffuse": L.CM_AMBIENT | L.CM_DIFFUSE}
_NORMAL_MODES = {"as_given": vertex.NORMALS_AS_GIVEN, "normalize": vertex.NORMALS_NORMALIZE,
                 "rescale": vertex.NORMALS_RESCALE}


def pack_lights(lighting: LightingState) -> np.ndarray:
    rows = np.zeros((len(lighting.lights), L.LIGHT_WIDTH))
    for i, light in enumerate(lighting.lights):
        row = rows[i]
        row[L.L_POS:L.L_POS + 4] = light.position
        row[L.L_AMB:L.L_AMB + 3] = light.ambient[:3]
        row[L.L_DIF:L.L_DIF + 3] = light.diffuse[:3]
        row[L.L_SPE:L.L_SPE + 3] = light.specular[:3]
        d = np.asarray(light.spot_direction[:3], dtype=np.float64)
        norm = np.linalg.norm(d)
        row[L.L_SDIR:L.L_SDIR + 3] = d / norm if norm > 0 else d
        row[L.L_SEXP] = light.spot_exponent
        row[L.L_SCOS] = L.NO_SPOT if light.spot_cutoff == 180.0 else np.cos(np.radians(light.spot_cutoff))
        row[L.L_ATT:L.L_ATT + 3] = light.attenuation
    return rows


def _pack_material(m: MaterialState, row: np.ndarray) -> None:
    row[L.M_EMI:L.M_EMI + 4] = m.emission
    row[L.M_AMB:L.M_AMB + 4] = m.ambient
    row[L.M_DIF:L.M_DIF + 4] = m.diffuse
    row[L.M_SPE:L.M_SPE + 4] = m.specular
    row[L.M_SHI] = m.shininess


def pack_material(lighting: LightingState) -> np.ndarray:
    rows = np.zeros((2, L.MATERIAL_WIDTH))
    _pack_material(lighting.front, rows[0])
    _pack_material(lighting.back, rows[1])
    return rows


def pack_model(lighting: LightingState) -> np.ndarray:
    model = np.zeros(L.MODEL_WIDTH)
    model[L.MODEL_AMBIENT:L.MODEL_AMBIENT + 4] = lighting.model_ambient
    model[L.MODEL_LOCAL_VIEWER] = 1.0 if lighting.local_viewer else 0.0
    return model


def color_material_masks(lighting: LightingState) -> np.ndarray:
    cm = np.zeros(2, dtype=np.int64)
    if lighting.color_material is not None:
        face, mode = lighting.color_material
        bits = _CM_BITS[mode]
        if face in ("front", "front_and_back"):
            cm[0] = bits
        if face in ("back", "front_and_back"):
            cm[1] = bits
    return cm


def normal_transform(eye_from_object: np.ndarray, mode: str):
    """(normal matrix (3, 3), normal mode code, GL_RESCALE_NORMAL's factor)."""
    m3 = eye_from_object[:3, :3]
    try:
        inv = np.linalg.inv(m3)
    except np.linalg.LinAlgError:
        # A singular modelview flattens the scene; GL's normals are then undefined: use zeros.
        return np.zeros((3, 3)), _NORMAL_MODES[mode], 0.0
    row = np.linalg.norm(inv[2])
    rescale = 1.0 / row if row > 0 else 0.0
    return np.ascontiguousarray(inv.T), _NORMAL_MODES[mode], rescale


def face_normals(positions: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """(M, 3) unit normals of counter-clockwise triangles (zero for degenerate ones)."""
    p = positions[:, :3]
    n = np.cross(p[indices[:, 1]] - p[indices[:, 0]], p[indices[:, 2]] - p[indices[:, 0]])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def vertex_normals(positions: np.ndarray, indices: np.ndarray, weighting: str = "angle") -> np.ndarray:
    """(N, 3) unit vertex normals, the area- or angle-weighted average of the faces around each vertex."""
    if weighting not in ("area", "angle"):
        raise ValueError(f"weighting must be 'area' or 'angle', got {weighting!r}")
    p = positions[:, :3]
    corners = p[indices]  # (M, 3, 3)
    cross = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    if weighting == "area":
        weights = np.repeat(cross[:, None, :], 3, axis=1) * 0.5  # |cross| / 2 times the unit normal
    else:
        unit = face_normals(positions, indices)
        angles = np.empty((len(indices), 3))
        for k in range(3):
            a = corners[:, (k + 1) % 3] - corners[:, k]
            b = corners[:, (k + 2) % 3] - corners[:, k]
            na, nb = np.linalg.norm(a, axis=1), np.linalg.norm(b, axis=1)
            cos = np.einsum("ij,ij->i", a, b) / np.maximum(na * nb, 1e-300)
            angles[:, k] = np.arccos(np.clip(cos, -1.0, 1.0))
        weights = unit[:, None, :] * angles[:, :, None]
    out = np.zeros((len(p), 3))
    for k in range(3):
        np.add.at(out, indices[:, k], weights[:, k])
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return np.divide(out, length, out=np.zeros_like(out), where=length > 0)
