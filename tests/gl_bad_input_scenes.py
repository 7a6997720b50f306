"""GL scenes of bad input for tests/test_bad_input.py, drawn by raster.gl and by Mesa.

``error_of_call`` reports the error one call raises in the colour it clears to, so that raster.gl's
error codes are compared with Mesa's through the image; ``nan_in_arrays`` draws from client arrays
holding non-finite coordinates.
"""


def _arg(GL, a):
    if isinstance(a, str) and a.startswith("GL_"):
        return getattr(GL, a)
    if isinstance(a, tuple) and a and a[0] == "GL+":  # ("GL+", "GL_LIGHT0", 8): an enum plus an offset
        return getattr(GL, a[1]) + a[2]
    return a


def error_of_call(GL, GLU, w, h, setup, call):
    """Run ``setup`` (a list of (name, args) calls), then ``call``; clear to a colour that encodes the
    GL error ``call`` raised (0 for none): red = code & 255, green = code >> 8, blue = 1 if raised."""
    for name, args in setup:
        getattr(GL, name)(*[_arg(GL, a) for a in args])
    name, args = call
    code, raised = 0, 0
    try:
        getattr(GL, name)(*[_arg(GL, a) for a in args])
        code = GL.glGetError()
    except Exception as e:  # PyOpenGL's and raster.gl's GLError carry the code as ``err``
        code, raised = int(getattr(e, "err", 0xFFFF)), 1
    GL.glClearColor((code & 255) / 255.0, ((code >> 8) & 255) / 255.0, float(raised), 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)


def nan_in_arrays(GL, GLU, w, h):
    """Indexed triangles from client arrays with a NaN and an infinite coordinate among the vertices:
    the triangles that use them are dropped (as Mesa drops them), the others drawn."""
    import numpy as np

    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    x = np.linspace(-0.9, 0.9, 6)
    verts = np.array([(xi, y, 0.1 * xi) for xi in x for y in (-0.6, 0.6)], np.float32)
    verts[5, 1] = np.nan
    verts[8, 2] = np.inf
    colors = np.array([(0.2 + 0.13 * k % 0.8, 0.9 - 0.07 * k, 0.4) for k in range(len(verts))], np.float32)
    strip = np.array([(k, k + 1, k + 2) if k % 2 == 0 else (k + 1, k, k + 2) for k in range(len(verts) - 2)],
                     np.uint32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, verts)
    GL.glColorPointer(3, GL.GL_FLOAT, 0, colors)
    GL.glDrawElements(GL.GL_TRIANGLES, strip.size, GL.GL_UNSIGNED_INT, strip)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)
