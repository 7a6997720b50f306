"""raster.gl: the fixed-function OpenGL front end, with PyOpenGL's names.

A scene written against ``OpenGL.GL`` and ``OpenGL.GLU`` runs on raster by
handing it this module for both::

    import raster.gl as gl

    def scene(GL, GLU, w, h):
        GL.glClearColor(0, 0, 0, 1)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        ...

    with gl.Context(320, 240) as ctx:
        scene(gl, gl, 320, 240)
        image = ctx.read_color()  # (240, 320, 4) uint8, row 0 at the top

Names, argument orders and enumerant values are those of PyOpenGL; errors
are recorded as GL records them and raised as :class:`GLError` as
PyOpenGL's error checking raises them.  ``docs/gl.md`` lists the subset.
This package never imports PyOpenGL (``raster.gl.mesa``, the reference
renderer for the tests, is the one module that drives it).
"""

from .constants import *  # noqa: F401,F403
from .constants import __all__ as _constants
from .context import Context, current_context
from .errors import Error, GLError, NoContext, gluErrorString
from .geometry import *  # noqa: F401,F403
from .geometry import __all__ as _geometry
from .glu import gluLookAt, gluOrtho2D, gluPerspective
from .lighting import *  # noqa: F401,F403
from .lighting import __all__ as _lighting
from .matrices import *  # noqa: F401,F403
from .matrices import __all__ as _matrices
from .pixels import *  # noqa: F401,F403
from .pixels import __all__ as _pixels
from .settings import *  # noqa: F401,F403
from .settings import __all__ as _settings
from .textures import *  # noqa: F401,F403
from .textures import __all__ as _textures
from .constants import GL_PHONG_RASTER  # noqa: F401 - raster's extension, not in __all__ (docs/gl.md)

__all__ = [
    "Context", "current_context", "Error", "GLError", "NoContext",
    "gluLookAt", "gluPerspective", "gluOrtho2D", "gluErrorString",
    *_constants, *_geometry, *_lighting, *_matrices, *_pixels, *_settings, *_textures,
]
