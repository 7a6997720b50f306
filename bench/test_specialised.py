"""Specialised against generic kernel: the cost of features a scene does not use.

Issue 6 asks for a pair of benchmarks: the same scene drawn by the kernel
variant compiled for its feature set (``kernels.key``), and by one with
every feature compiled in and switched off at run time.  That second kernel
does not exist yet; when it does, time both here with ``compare`` (group
"specialised") on the unlit Gouraud torus and the fill layers.
"""

import pytest


@pytest.mark.quick
def test_specialised_vs_generic():
    pytest.skip("needs a generic kernel variant (issue 6)")
