"""rotors: the rotation library behind the Rotors course book.

Modules, one idea each, in the order the book introduces them:

- :mod:`rotors.planar`: unit complex numbers as rotors of the plane (chapter 1);
- :mod:`rotors.rodrigues`: axis-angle rotation of 3-vectors by Rodrigues' formula (chapter 2);
- :mod:`rotors.quaternion`: Hamilton quaternions as (..., 4) arrays, scalar first (chapters 3-10);
- :mod:`rotors.compare`: measuring representations against each other: cost, drift, repair,
  singularities (chapter 10);
- :mod:`rotors.symbolic`: :func:`~rotors.symbolic.is_identity`, the checker behind every theorem;
- :mod:`rotors.plotting`: the book's figures.

:class:`GimbalLockWarning` is the warning of :func:`rotors.quaternion.to_euler` at gimbal lock.

Input: arrays, lists and scalars of integers or floats; booleans, strings, complex and object
arrays are refused. float32 input is computed, and returned, in float64, so that every result
meets the float64 accuracy bound its docstring states.

Conventions: scalar-first quaternions ``[s, x, y, z]``, Hamilton product (ij = k), active
rotations v' = q v q^-1, right-handed axes, radians.
"""

from . import compare, planar, quaternion, rodrigues
from ._euler import GimbalLockWarning

__all__ = ["planar", "rodrigues", "quaternion", "compare", "GimbalLockWarning"]
__version__ = "0.1.0"
