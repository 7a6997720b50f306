"""Fixtures shared by the raster.gl tests."""

import numpy as np
import pytest

import raster.gl as gl
from raster import pipeline


@pytest.fixture
def ctx():
    """A small current raster.gl context."""
    with gl.Context(8, 6) as c:
        yield c


@pytest.fixture
def drawn(monkeypatch):
    """Replace pipeline.draw by a recorder; yields the list of recorded calls."""
    calls = []

    def record(fb, state, positions, triangles, colors=None, normals=None, texcoords=None):
        calls.append(dict(state=state, positions=np.array(positions), triangles=np.array(triangles),
                          colors=None if colors is None else np.array(colors),
                          normals=None if normals is None else np.array(normals),
                          texcoords=None if texcoords is None else np.array(texcoords)))

    monkeypatch.setattr(pipeline, "draw", record)
    return calls
